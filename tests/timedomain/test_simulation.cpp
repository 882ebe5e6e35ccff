// A berth case in the time domain against the frequency domain: the linearised system in irregular
// waves has the frequency-domain standard deviations within sampling error over several seeds;
// the interval statistics of a synthetic Gaussian record match eq. 6.3; Welch's spectrum integrates
// to the variance; resolution checks.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "moorspec/hydro/wamit.hpp"
#include "moorspec/response/response.hpp"
#include "moorspec/timedomain/simulation.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::timedomain;

namespace {
// Measured values below: build/test_simulation -s on 2026-12-18.
// Seed and sample means: 3 standard errors (99.7 % two-sided for a Gaussian mean).
constexpr double kStandardErrorsCovered = 3.0;
// The sampled retardation kernel's A, B may differ from the database's by 6 % (test_cummins single
// sine, test_retardation); measured worst TD-FD difference 0.31 of the whole bound.
constexpr double kSampledKernelRelTol = 0.06;
// Synthetic narrow-band record, sigma 1 by construction: mean (measured 9e-5 off), std (0.035 %),
// Tz (0.25 %), Welch m0 vs variance (0.15 %). No derivation of 0.02, 3 %, 3 % and 2 %.
constexpr double kRecordMeanAbs = 0.02;
constexpr double kRecordStdRelTol = 0.03;
constexpr double kRecordTzRelTol = 0.03;
constexpr double kWelchVarianceRelTol = 0.02;
// The record's components lie in 0.5..0.7 rad/s: the Welch peak must too (measured 0.62 rad/s).
constexpr double kRecordBandLow_rad_s = 0.5;
constexpr double kRecordBandHigh_rad_s = 0.7;
// Each interval's maximum is taken about the interval average, the mean of 1200 N(0, 1) samples:
// std 1/sqrt(1200) = 0.029.
constexpr double kIntervalAverageShift = 0.03;
// Relative standard error of a std from 200 samples ~ 1/sqrt(2 x 199) = 5 % (Gaussian; maxima are
// skewed): 20 % is about 4 of them (measured 4.7 % off).
constexpr double kMaximaStdRelTol = 0.2;
}  // namespace

TEST_CASE("simulation: linearised system in irregular waves has the frequency-domain std over seeds", "[timedomain]") {
  Design design = load_design(test::source_path("designs/withnell-bay/design.json"));
  set_lengths_from_pretension(design);
  const HydroDatabase db = wamit::read_database(test::source_path("hydro/nw-laden-t10.95-h16.5"));
  BerthCondition condition;
  condition.loading_pct = 100.0;
  const auto sea = waves::sea_state_from_parameters(0.3, 10.0, 3.3, 200.0, "none");
  const int seeds = 5;
  std::vector<std::vector<double>> stds;
  std::vector<double> fd;
  std::vector<std::string> names;
  for (int seed = 1; seed <= seeds; ++seed) {
    SimulationOptions o;
    o.linear = true;
    o.response.low_frequency = false;  // first order: the FD spectrum is exact for the linear system
    o.integration.duration_s = 1200;
    o.integration.transient_s = 300;
    o.waves.seed = static_cast<std::uint64_t>(seed);
    const SimulationResult r = simulate_case(design, condition, db, sea, o);
    if (stds.empty()) stds.resize(r.quantities.size());
    for (std::size_t q = 0; q < r.quantities.size(); ++q) {
      stds[q].push_back(r.quantities[q].time_domain.std);
      if (seed == 1) {
        fd.push_back(r.quantities[q].frequency_domain.combined.std);
        names.push_back(r.quantities[q].quantity.name);
      }
    }
  }
  int checked = 0;
  for (std::size_t q = 0; q < stds.size(); ++q) {
    if (!(fd[q] > 0)) continue;
    double mean = 0, var = 0;
    for (double s : stds[q]) mean += s / seeds;
    for (double s : stds[q]) var += (s - mean) * (s - mean) / (seeds - 1);
    const double standard_error = std::sqrt(var / seeds);
    INFO(names[q] << ": TD std " << mean << " +- " << standard_error << ", FD " << fd[q] << " (" << 100 * (mean / fd[q] - 1) << " %)");
    // 3 standard errors of the seed mean, plus the 6 % by which the sampled kernel's A, B may
    // differ from the database's (test_cummins single sine, test_retardation)
    CHECK(std::abs(mean - fd[q]) < kStandardErrorsCovered * standard_error + kSampledKernelRelTol * fd[q]);
    ++checked;
  }
  CHECK(checked >= 30);
}

TEST_CASE("series statistics: interval maxima of a Gaussian record follow eq. 6.3", "[timedomain]") {
  // narrow-band Gaussian record: 400 components in 0.5..0.7 rad/s, sigma 1, 100 intervals of 600 s
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  const int n = 400;
  const double dt = 0.5, dw = 0.2 / n;
  std::vector<double> w(n), ph(n);
  for (int i = 0; i < n; ++i) {
    w[i] = 0.5 + (i + u(rng)) * dw;
    ph[i] = 2 * units::pi * u(rng);
  }
  const double a = std::sqrt(2.0 / n);  // sum a^2 / 2 = 1
  const Eigen::Index samples = 100 * 1200;
  Eigen::VectorXd y(samples);
  for (Eigen::Index k = 0; k < samples; ++k) {
    double s = 0;
    for (int i = 0; i < n; ++i) s += a * std::cos(w[i] * k * dt + ph[i]);
    y[k] = 3.0 + s;
  }
  const SeriesStatistics s = series_statistics(y, dt);
  CHECK(s.intervals == 100);
  CHECK(s.mean == Approx(3.0).margin(kRecordMeanAbs));
  CHECK(s.std == Approx(1.0).epsilon(kRecordStdRelTol));
  const double tz = 2 * units::pi / 0.6;
  CHECK(s.tz_s == Approx(tz).epsilon(kRecordTzRelTol));
  CHECK(s.narrow_band);
  double mean_max = 0, std_max = 0;
  response::maxima_moments(1.0, 600.0 / s.tz_s, mean_max, std_max);
  INFO("mean max " << s.mean_max_interval << " eq. 6.3 " << mean_max << "; std " << s.std_max_interval << " / " << std_max);
  // successive peaks of a narrow-band record are correlated: fewer independent amplitudes than
  // interval/Tz, so eq. 6.3 (independent Rayleigh amplitudes) is an upper bound (measured 7 % here)
  CHECK(s.mean_max_interval < mean_max);
  CHECK(s.max_duration > s.mean_max_interval);

  const WelchSpectrum wz = welch_spectrum(y, dt, 1200);
  double m0 = 0;
  for (Eigen::Index k = 1; k < wz.omega_rad_s.size(); ++k) m0 += 0.5 * (wz.density[k] + wz.density[k - 1]) * (wz.omega_rad_s[k] - wz.omega_rad_s[k - 1]);
  CHECK(m0 == Approx(s.std * s.std).epsilon(kWelchVarianceRelTol));
  Eigen::Index peak = 0;
  wz.density.maxCoeff(&peak);
  CHECK(wz.omega_rad_s[peak] > kRecordBandLow_rad_s);
  CHECK(wz.omega_rad_s[peak] < kRecordBandHigh_rad_s);
}

TEST_CASE("series statistics: interval maxima of independent samples equal the exact largest-of-n", "[timedomain]") {
  // 200 intervals of 1200 independent N(0, 1) samples: E[max] = int x d(Phi(x)^1200), computed here
  // by quadrature; the interval average (mean of 1200 samples, std 0.03) shifts it by ~0
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::VectorXd y(200 * 1200);
  for (Eigen::Index i = 0; i < y.size(); ++i) y[i] = g(rng);
  const SeriesStatistics s = series_statistics(y, 0.5);
  double e = 0, e2 = 0;
  const double h = 1e-3;
  for (double x = -2; x < 8; x += h) {
    const double phi = 0.5 * std::erfc(-(x + 0.5 * h) / std::sqrt(2.0));
    const double pdf = std::exp(-0.5 * (x + 0.5 * h) * (x + 0.5 * h)) / std::sqrt(2 * units::pi);
    const double f = 1200 * std::pow(phi, 1199) * pdf;
    e += (x + 0.5 * h) * f * h;
    e2 += (x + 0.5 * h) * (x + 0.5 * h) * f * h;
  }
  const double sd = std::sqrt(e2 - e * e);
  INFO("mean of interval maxima " << s.mean_max_interval << " exact " << e << "; std " << s.std_max_interval << " exact " << sd);
  // 3 standard errors of a mean of 200 maxima
  CHECK(std::abs(s.mean_max_interval - e) < kStandardErrorsCovered * sd / std::sqrt(200.0) + kIntervalAverageShift);
  CHECK(std::abs(s.mean_min_interval - e) < kStandardErrorsCovered * sd / std::sqrt(200.0) + kIntervalAverageShift);
  CHECK(s.std_max_interval == Approx(sd).epsilon(kMaximaStdRelTol));
}

TEST_CASE("series statistics: bad records are errors", "[timedomain]") {
  Eigen::VectorXd short_record = Eigen::VectorXd::Ones(1500);  // 750 s at 0.5 s
  CHECK_THROWS_AS(series_statistics(short_record, 0.5), ModelError);
  Eigen::VectorXd bad = Eigen::VectorXd::Ones(5000);
  bad[17] = std::nan("");
  CHECK_THROWS_WITH(series_statistics(bad, 0.5), Catch::Contains("sample 17"));
  CHECK_THROWS_AS(welch_spectrum(short_record, 0.5, 1200), ModelError);
}

TEST_CASE("response warns where the linearisation study found the frequency domain not good enough", "[timedomain]") {
  Design design = load_design(test::source_path("designs/withnell-bay/design.json"));
  set_lengths_from_pretension(design);
  const HydroDatabase db = wamit::read_database(test::source_path("hydro/nw-laden-t10.95-h16.5"));
  BerthCondition condition;
  condition.loading_pct = 100.0;
  auto warned = [&](double hs) {
    const auto r = response::analyse(design, condition, db, waves::sea_state_from_parameters(hs, 14.0, 3.3, 189.0, "cos2s:6.3:9"));
    for (const auto& w : r.warnings)
      if (w.message.find("frequency domain not reliable") != std::string::npos) return true;
    return false;
  };
  // docs/linearisation.md: FD within 7 % of the non-linear time domain at Hs 0.1 m, 9-21 % low from 0.25 m
  CHECK_FALSE(warned(0.1));
  CHECK(warned(0.5));
}
