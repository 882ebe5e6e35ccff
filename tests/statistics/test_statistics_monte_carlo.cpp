// Monte-Carlo check of the extreme-value formulas: Gaussian records are synthesised from a response
// spectrum by random phases (report eq. 4.3/4.4), cut into 10-minute windows (eq. 6.1), and the
// sample of window maxima is compared with eq. 6.3 and the 3-hour estimates of eq. 6.4/6.5.
//
// Tolerances are sampling errors, not tuned constants: 3 standard errors of the mean (s/sqrt n),
// of the standard deviation (s sqrt((kurtosis - 1)/(4n)), from the sample kurtosis) and, for the
// 3-hour estimates, of the difference estimate - simulated mean by a block bootstrap.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <cstdio>
#include <random>
#include <unsupported/Eigen/FFT>
#include <vector>

#include "moorspec/statistics/statistics.hpp"

using namespace moorspec;
using namespace moorspec::statistics;

namespace {
constexpr double pi = units::pi;

// Sampling errors (header): 3 standard errors, a 0.27 % two-sided false-alarm rate per check for a
// normal estimate (measured at most 1.3 standard errors, build/test_statistics_monte_carlo -s).
constexpr double kSamplingStandardErrors = 3.0;
// The narrow-band over-prediction must stand out of the sampling noise by 5 standard errors
// (measured 56).
constexpr double kClusteringBiasStandardErrors = 5.0;

struct Simulation {
  SpectralMoments moments;
  std::vector<double> window_maxima;  // 18 per block, block-major
  std::vector<double> block_maxima;   // one 3-hour maximum per block
};

// Gaussian-shaped response spectrum around omega_0 = 2 pi / 12 s with std rel_width * omega_0,
// unit variance. Each 3-hour block is one independent realisation of eq. 4.3 with amplitudes
// sqrt(2 S dw) (eq. 4.4) on the harmonics of the block length (dw = 2 pi / 3 h), evaluated by one
// inverse FFT per block (dt = 0.5 s as in TERMSIM, eq. 6.1); window maxima are refined by a parabola
// through the largest sample and its neighbours (removes the O((omega dt)^2) sampling bias).
Simulation simulate(double rel_width, int blocks, unsigned seed) {
  const double dt = 0.5, block_s = 10800.0;
  const int n = static_cast<int>(block_s / dt), per_window = 1200;
  const double dw = 2 * pi / block_s, w0 = 2 * pi / 12.0, sw = rel_width * w0;
  auto density = [&](double w) {
    return std::exp(-0.5 * (w - w0) * (w - w0) / (sw * sw)) / (sw * std::sqrt(2 * pi));
  };
  const int k_lo = std::max(1, static_cast<int>((w0 - 6 * sw) / dw));
  const int k_hi = static_cast<int>((w0 + 6 * sw) / dw) + 1;
  Simulation sim;
  {
    Eigen::VectorXd w(k_hi - k_lo + 1), s(k_hi - k_lo + 1);
    for (int k = k_lo; k <= k_hi; ++k) {
      w[k - k_lo] = k * dw;
      s[k - k_lo] = density(k * dw);
    }
    sim.moments = spectral_moments(w, s);  // what the synthesised record actually contains
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> phase(0.0, 2 * pi);
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> coefficients(n), record(n);
  for (int b = 0; b < blocks; ++b) {
    std::fill(coefficients.begin(), coefficients.end(), std::complex<double>(0, 0));
    for (int k = k_lo; k <= k_hi; ++k)
      coefficients[k] = std::polar(std::sqrt(2 * density(k * dw) * dw), phase(rng));
    // x_j = Re sum_k c_k exp(i 2 pi j k / n); Eigen's inverse divides by n.
    fft.inv(record, coefficients);
    double block_max = -1e300;
    for (int window = 0; window < n / per_window; ++window) {
      const int j0 = window * per_window;
      int jm = j0;
      for (int j = j0; j < j0 + per_window; ++j)
        if (record[j].real() > record[jm].real()) jm = j;
      double peak = record[jm].real() * n;
      if (jm > j0 && jm < j0 + per_window - 1) {
        const double a = record[jm - 1].real() * n, c = record[jm + 1].real() * n;
        const double curvature = a - 2 * peak + c;
        if (curvature < 0) peak -= 0.125 * (c - a) * (c - a) / curvature;
      }
      sim.window_maxima.push_back(peak);
      block_max = std::max(block_max, peak);
    }
    sim.block_maxima.push_back(block_max);
  }
  return sim;
}

struct SampleMoments {
  double mean = 0, std = 0, se_mean = 0, se_std = 0;
};
SampleMoments sample_moments(const std::vector<double>& x) {
  const double n = static_cast<double>(x.size());
  SampleMoments m;
  for (double v : x) m.mean += v / n;
  double m2 = 0, m4 = 0;
  for (double v : x) {
    m2 += (v - m.mean) * (v - m.mean) / n;
    m4 += std::pow(v - m.mean, 4) / n;
  }
  m.std = std::sqrt(m2 * n / (n - 1));
  m.se_mean = m.std / std::sqrt(n);
  const double kurtosis = m4 / (m2 * m2);
  m.se_std = m.std * std::sqrt((kurtosis - 1) / (4 * n));
  return m;
}

// Block bootstrap of (eq. 6.x estimate from the 10-min maxima) - (mean of the 3-hour maxima).
double bootstrap_se_of_difference(const Simulation& sim, bool narrow_band, unsigned seed) {
  const std::size_t blocks = sim.block_maxima.size();
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, blocks - 1);
  std::vector<double> differences;
  std::vector<double> maxima;
  maxima.reserve(sim.window_maxima.size());
  for (int r = 0; r < 200; ++r) {
    maxima.clear();
    double block_mean = 0;
    for (std::size_t b = 0; b < blocks; ++b) {
      const std::size_t chosen = pick(rng);
      for (int w = 0; w < 18; ++w) maxima.push_back(sim.window_maxima[chosen * 18 + w]);
      block_mean += sim.block_maxima[chosen] / blocks;
    }
    const auto s = summarise_maxima(maxima, 18);
    differences.push_back((narrow_band ? s.expected_max_eq_6_4 : s.expected_max_eq_6_5) - block_mean);
  }
  return sample_moments(differences).std;
}
}  // namespace

TEST_CASE("10-minute maxima of a moderately narrow Gaussian response follow eq. 6.3", "[statistics][montecarlo]") {
  // rel_width 0.25: bandwidth epsilon ~ 0.45, typical of a moored-ship response to swell.
  const Simulation sim = simulate(0.25, 400, 20240611u);
  const ResponseStatistics st = response_statistics(sim.moments);
  const double n_cycles = number_of_cycles(600.0, st.tz_s);
  const RayleighMaximaDistribution theory(st.sigma, n_cycles);
  const SampleMoments ten = sample_moments(sim.window_maxima);
  std::printf("  rel width 0.25: eps = %.3f, N = %.1f, %zu windows\n", st.bandwidth_epsilon, n_cycles,
              sim.window_maxima.size());
  std::printf("  10-min maxima: simulated mean %.4f +- %.4f std %.4f +- %.4f | eq. 6.3 mean %.4f std %.4f"
              " | Gumbel form mean %.4f std %.4f\n",
              ten.mean, ten.se_mean, ten.std, ten.se_std, theory.mean_exact(), theory.std_exact(),
              theory.mean_gumbel(), theory.std_gumbel());
  CHECK(std::abs(ten.mean - theory.mean_exact()) < kSamplingStandardErrors * ten.se_mean);
  CHECK(std::abs(ten.std - theory.std_exact()) < kSamplingStandardErrors * ten.se_std);

  // 3 hours: the exact expected maximum of 18 N cycles and the eq. 6.4/6.5 estimates from the
  // simulated 10-minute maxima, against the mean of the simulated 3-hour maxima.
  const SampleMoments three = sample_moments(sim.block_maxima);
  const auto summary = summarise_maxima(sim.window_maxima, 18);
  const double se64 = bootstrap_se_of_difference(sim, true, 7u);
  const double se65 = bootstrap_se_of_difference(sim, false, 8u);
  std::printf("  3-h maxima: simulated mean %.4f +- %.4f | eq. 6.3 (18 N) %.4f | eq. 6.4 %.4f (+- %.4f)"
              " | eq. 6.5 %.4f (+- %.4f)\n",
              three.mean, three.se_mean, theory.expected_max_of_intervals_exact(18), summary.expected_max_eq_6_4,
              se64, summary.expected_max_eq_6_5, se65);
  CHECK(std::abs(three.mean - theory.expected_max_of_intervals_exact(18)) < kSamplingStandardErrors * three.se_mean);
  CHECK(std::abs(summary.expected_max_eq_6_4 - three.mean) < kSamplingStandardErrors * se64);
  // Eq. 6.5 assumes the maxima themselves are Gumbel; for Rayleigh amplitudes it is a^2 that is
  // Gumbel, so eq. 6.5 is conservative here. Its expected bias follows from eq. 6.3 alone (exact
  // mean and std of the 10-min maxima put into eq. 6.5, minus the exact 3-h expectation):
  const double bias_65 = expected_max_eq_6_5(theory.mean_exact(), theory.std_exact(), 18) -
                         theory.expected_max_of_intervals_exact(18);
  std::printf("  eq. 6.5 bias for Rayleigh amplitudes: predicted %+.4f, simulated %+.4f\n", bias_65,
              summary.expected_max_eq_6_5 - three.mean);
  CHECK(bias_65 > 0.0);
  CHECK(std::abs((summary.expected_max_eq_6_5 - three.mean) - bias_65) < kSamplingStandardErrors * se65);
}

TEST_CASE("very narrow band: eq. 6.3 with N = T/Tz over-predicts (wave-group clustering), eq. 6.4 on the sample does not",
          "[statistics][montecarlo]") {
  // rel_width 0.05 (epsilon ~ 0.1): successive amplitudes are strongly correlated, so the 10-minute
  // window holds far fewer than N independent amplitudes (Vanmarcke 1975). The report's empirical
  // route (Gumbel fit of the observed squared maxima, eq. 6.4) is unaffected.
  const Simulation sim = simulate(0.05, 300, 777u);
  const ResponseStatistics st = response_statistics(sim.moments);
  const RayleighMaximaDistribution theory(st.sigma, number_of_cycles(600.0, st.tz_s));
  const SampleMoments ten = sample_moments(sim.window_maxima);
  const SampleMoments three = sample_moments(sim.block_maxima);
  const auto summary = summarise_maxima(sim.window_maxima, 18);
  const double se64 = bootstrap_se_of_difference(sim, true, 9u);
  std::printf("  rel width 0.05: eps = %.3f, 10-min mean %.4f +- %.4f vs eq. 6.3 %.4f; 3-h mean %.4f +- %.4f"
              " vs eq. 6.4 on the sample %.4f (+- %.4f)\n",
              st.bandwidth_epsilon, ten.mean, ten.se_mean, theory.mean_exact(), three.mean, three.se_mean,
              summary.expected_max_eq_6_4, se64);
  CHECK(theory.mean_exact() - ten.mean > kClusteringBiasStandardErrors * ten.se_mean);
  CHECK(std::abs(summary.expected_max_eq_6_4 - three.mean) < kSamplingStandardErrors * se64);
}
