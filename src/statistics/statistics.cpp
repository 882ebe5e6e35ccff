#include "moorspec/statistics/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/quadrature.hpp"

// The message is built only when a check fails: these functions run in the per-sea-state loop,
// which must not allocate (tests/response/test_response_no_allocation.cpp found one std::string
// per check, 12 allocations per sea state, when the message was a function argument).
#define MOORSPEC_REQUIRE(ok, message) \
  do {                                 \
    if (!(ok)) throw ModelError(message); \
  } while (0)

namespace moorspec::statistics {

namespace {
constexpr double kPi = units::pi;
// sqrt(6)/pi: Gumbel scale beta per unit standard deviation.
const double kGumbelScalePerStd = std::sqrt(6.0) / kPi;

}  // namespace

// ---------------------------------------------------------------------------------------------
SpectralMoments spectral_moments(const Eigen::VectorXd& omega, const Eigen::VectorXd& density) {
  MOORSPEC_REQUIRE(omega.size() == density.size(),
          "spectral_moments: " + std::to_string(omega.size()) + " frequencies but " +
              std::to_string(density.size()) + " densities");
  MOORSPEC_REQUIRE(omega.size() >= 2, "spectral_moments: needs at least 2 frequencies");
  for (Eigen::Index i = 0; i < omega.size(); ++i) {
    if (!std::isfinite(omega[i]) || omega[i] < 0.0 || (i > 0 && !(omega[i] > omega[i - 1]))) {
      std::ostringstream o;
      o << "spectral_moments: frequency " << i << " = " << omega[i]
        << " rad/s (must be finite, >= 0 and strictly increasing)";
      throw ModelError(o.str());
    }
    if (!std::isfinite(density[i]) || density[i] < 0.0) {
      std::ostringstream o;
      o << "spectral_moments: density " << i << " = " << density[i] << " at " << omega[i]
        << " rad/s (must be finite and >= 0)";
      throw ModelError(o.str());
    }
  }
  // Trapezoidal rule on each interval, for each integrand w^k S(w).
  SpectralMoments m;
  for (Eigen::Index i = 1; i < omega.size(); ++i) {
    const double w0 = omega[i - 1], w1 = omega[i], s0 = density[i - 1], s1 = density[i];
    const double h = 0.5 * (w1 - w0);
    m.m0 += h * (s0 + s1);
    m.m1 += h * (w0 * s0 + w1 * s1);
    m.m2 += h * (w0 * w0 * s0 + w1 * w1 * s1);
    m.m4 += h * (w0 * w0 * w0 * w0 * s0 + w1 * w1 * w1 * w1 * s1);
  }
  return m;
}

ResponseStatistics response_statistics(const SpectralMoments& m) {
  MOORSPEC_REQUIRE(m.m0 >= 0.0 && m.m1 >= 0.0 && m.m2 >= 0.0 && m.m4 >= 0.0 && std::isfinite(m.m0) &&
              std::isfinite(m.m1) && std::isfinite(m.m2) && std::isfinite(m.m4),
          "response_statistics: spectral moments must be finite and >= 0");
  ResponseStatistics r;
  if (m.m0 == 0.0) return r;
  MOORSPEC_REQUIRE(m.m2 > 0.0 && m.m1 > 0.0,
          "response_statistics: m0 > 0 but m1 or m2 = 0 (all energy at zero frequency): no period");
  r.sigma = std::sqrt(m.m0);
  r.significant_amplitude = 2.0 * r.sigma;         // eq. 8.7
  r.significant_double_amplitude = 4.0 * r.sigma;  // the Hs analogue
  r.tz_s = 2.0 * kPi * std::sqrt(m.m0 / m.m2);
  r.tm01_s = 2.0 * kPi * m.m0 / m.m1;
  if (m.m4 > 0.0) {
    r.tc_s = 2.0 * kPi * std::sqrt(m.m2 / m.m4);
    // m2^2 <= m0 m4 by Cauchy-Schwarz (the trapezoid is a positive rule): clip rounding only.
    r.bandwidth_epsilon = std::sqrt(std::max(0.0, 1.0 - m.m2 * m.m2 / (m.m0 * m.m4)));
  }
  return r;
}

nlohmann::json to_json(const ResponseStatistics& r) {
  return {{"sigma", r.sigma},
          {"significant_amplitude", r.significant_amplitude},
          {"significant_double_amplitude", r.significant_double_amplitude},
          {"tz_s", r.tz_s},
          {"tm01_s", r.tm01_s},
          {"tc_s", r.tc_s},
          {"bandwidth_epsilon", r.bandwidth_epsilon}};
}

double number_of_cycles(double duration_s, double tz_s) {
  MOORSPEC_REQUIRE(duration_s > 0.0 && std::isfinite(duration_s),
          "number_of_cycles: duration_s must be > 0 [s]");
  MOORSPEC_REQUIRE(tz_s > 0.0 && std::isfinite(tz_s), "number_of_cycles: tz_s must be > 0 [s]");
  return duration_s / tz_s;
}

double most_probable_maximum(double sigma, double n_cycles) {
  MOORSPEC_REQUIRE(sigma >= 0.0 && std::isfinite(sigma), "most_probable_maximum: sigma must be >= 0");
  MOORSPEC_REQUIRE(n_cycles >= 1.0 && std::isfinite(n_cycles),
          "most_probable_maximum: the number of cycles must be >= 1, got " + std::to_string(n_cycles));
  return sigma * std::sqrt(2.0 * std::log(n_cycles));
}

// ---------------------------------------------------------------------------------------------
RayleighMaximaDistribution::RayleighMaximaDistribution(double sigma, double n_cycles)
    : sigma_(sigma), n_(n_cycles) {
  MOORSPEC_REQUIRE(sigma > 0.0 && std::isfinite(sigma), "RayleighMaximaDistribution: sigma must be > 0");
  MOORSPEC_REQUIRE(n_cycles >= 2.0 && std::isfinite(n_cycles),
          "RayleighMaximaDistribution: the number of cycles must be >= 2 (eq. 6.3 is an asymptotic "
          "form for many cycles), got " + std::to_string(n_cycles));
}

double RayleighMaximaDistribution::cdf(double a) const {
  if (a < 0.0) return 0.0;
  // eq. 6.3 with a_rms^2 = 2 sigma^2 (mean square of Rayleigh amplitudes, eq. 6.2).
  return std::exp(-n_ * std::exp(-a * a / (2.0 * sigma_ * sigma_)));
}

double RayleighMaximaDistribution::pdf(double a) const {
  if (a < 0.0) return 0.0;
  const double e = n_ * std::exp(-a * a / (2.0 * sigma_ * sigma_));
  return std::exp(-e) * e * a / (sigma_ * sigma_);
}

double RayleighMaximaDistribution::quantile(double p) const {
  MOORSPEC_REQUIRE(p > std::exp(-n_) && p < 1.0,
          "RayleighMaximaDistribution::quantile: p must be in (exp(-N), 1)");
  return sigma_ * std::sqrt(2.0 * std::log(n_ / -std::log(p)));
}

double RayleighMaximaDistribution::mode() const { return most_probable_maximum(sigma_, n_); }

namespace {
// integral_0^inf a^power (1 - F(a)) da, F from eq. 6.3. 1 - F = -expm1(-N e^{-y}) keeps full
// precision in the upper tail. Above a_hi = sigma sqrt(2 (ln N + 60)), 1 - F < e^-60.
double survival_moment(double sigma, double n, int power) {
  auto survival = [&](double a) {
    const double e = n * std::exp(-a * a / (2.0 * sigma * sigma));
    const double s = -std::expm1(-e);
    return power == 0 ? s : 2.0 * a * s;  // d(a^2) = 2 a da
  };
  const double mode = sigma * std::sqrt(2.0 * std::log(n));
  const double width = sigma / std::sqrt(2.0 * std::log(n));  // Gumbel scale beta
  const double a_hi = sigma * std::sqrt(2.0 * (std::log(n) + 60.0));
  const double lo = std::max(0.0, mode - 8.0 * width);
  return detail::integrate(survival, 0.0, lo, 1e-13) +
         detail::integrate(survival, lo, mode + 8.0 * width, 1e-13) +
         detail::integrate(survival, mode + 8.0 * width, std::max(a_hi, mode + 9.0 * width), 1e-13);
}
}  // namespace

double RayleighMaximaDistribution::mean_exact() const { return survival_moment(sigma_, n_, 0); }

double RayleighMaximaDistribution::rms_exact() const { return std::sqrt(survival_moment(sigma_, n_, 1)); }

double RayleighMaximaDistribution::std_exact() const {
  const double mean = mean_exact();
  return std::sqrt(std::max(0.0, survival_moment(sigma_, n_, 1) - mean * mean));
}

double RayleighMaximaDistribution::rms_eq_8_12() const {
  // eq. 8.12: a^2/(2 sigma^2) is Gumbel(ln N, 1) (eq. 8.11), whose mean is ln N + 0.5772.
  return std::sqrt(2.0 * sigma_ * sigma_ * std::log(n_) + kEulerGamma * 2.0 * sigma_ * sigma_);
}

double RayleighMaximaDistribution::mean_gumbel() const {
  // Linearising a^2 = 2 sigma^2 (ln N + z) about z = 0: a ~ u + beta z, z standard Gumbel.
  const double u = mode();
  const double beta = sigma_ / std::sqrt(2.0 * std::log(n_));
  return u + kEulerGamma * beta;
}

double RayleighMaximaDistribution::std_gumbel() const {
  const double beta = sigma_ / std::sqrt(2.0 * std::log(n_));
  return kPi * beta / std::sqrt(6.0);
}

double RayleighMaximaDistribution::expected_max_of_intervals_exact(double intervals) const {
  MOORSPEC_REQUIRE(intervals >= 1.0 && std::isfinite(intervals),
          "expected_max_of_intervals_exact: intervals must be >= 1");
  // max over m intervals = max over m N amplitudes: same form with N -> m N.
  return RayleighMaximaDistribution(sigma_, n_ * intervals).mean_exact();
}

double max_rms_over_significant_amplitude(double n_cycles) {
  MOORSPEC_REQUIRE(n_cycles >= 1.0 && std::isfinite(n_cycles),
          "max_rms_over_significant_amplitude: N must be >= 1");
  // eq. 8.12 over eq. 8.7 (X_s = 2 sigma); sigma cancels.
  return std::sqrt(2.0 * std::log(n_cycles) + 2.0 * kEulerGamma) / 2.0;
}

// ---------------------------------------------------------------------------------------------
double gumbel_expected_max_of_intervals(double mean, double std, double intervals) {
  MOORSPEC_REQUIRE(std::isfinite(mean) && std >= 0.0 && std::isfinite(std),
          "gumbel_expected_max_of_intervals: mean must be finite and std >= 0");
  MOORSPEC_REQUIRE(intervals >= 1.0 && std::isfinite(intervals),
          "gumbel_expected_max_of_intervals: intervals must be >= 1");
  // Y ~ Gumbel(u, beta) => max of n iid ~ Gumbel(u + beta ln n, beta): the mean shifts by beta ln n.
  return mean + std * kGumbelScalePerStd * std::log(intervals);
}

double expected_max_eq_6_5(double mean_of_maxima, double std_of_maxima, double intervals) {
  return gumbel_expected_max_of_intervals(mean_of_maxima, std_of_maxima, intervals);
}

double expected_max_eq_6_4(double mean_sq, double std_sq, double intervals) {
  MOORSPEC_REQUIRE(mean_sq >= 0.0, "expected_max_eq_6_4: the mean of squared maxima must be >= 0");
  return std::sqrt(std::max(0.0, gumbel_expected_max_of_intervals(mean_sq, std_sq, intervals)));
}

namespace as_printed {
double eq_6_4(double mean_of_maxima, double variance_of_squared_maxima, double intervals) {
  // As printed: (mu_max)^2 + sigma_max(F^2) * 6/pi * ln 18, sigma printed as a variance.
  return mean_of_maxima * mean_of_maxima + variance_of_squared_maxima * 6.0 / kPi * std::log(intervals);
}
double eq_6_5(double mean_of_maxima, double variance_of_squared_maxima, double intervals) {
  return mean_of_maxima + variance_of_squared_maxima * 6.0 / kPi * std::log(intervals);
}
}  // namespace as_printed

MaximaSampleSummary summarise_maxima(const std::vector<double>& maxima, double intervals) {
  MOORSPEC_REQUIRE(maxima.size() >= 2, "summarise_maxima: needs at least 2 interval maxima, got " +
                                  std::to_string(maxima.size()));
  for (std::size_t i = 0; i < maxima.size(); ++i)
    if (!std::isfinite(maxima[i]))
      throw ModelError("summarise_maxima: maximum " + std::to_string(i) + " is not finite");
  MaximaSampleSummary s;
  s.count = maxima.size();
  s.intervals_in_target = intervals;
  const double n = static_cast<double>(s.count);
  for (double x : maxima) {
    s.mean += x / n;
    s.mean_of_squares += x * x / n;
  }
  double var = 0.0, var_sq = 0.0;
  for (double x : maxima) {
    var += (x - s.mean) * (x - s.mean);
    var_sq += (x * x - s.mean_of_squares) * (x * x - s.mean_of_squares);
  }
  s.std = std::sqrt(var / (n - 1.0));
  s.std_of_squares = std::sqrt(var_sq / (n - 1.0));
  s.expected_max_eq_6_4 = expected_max_eq_6_4(s.mean_of_squares, s.std_of_squares, intervals);
  s.expected_max_eq_6_5 = expected_max_eq_6_5(s.mean, s.std, intervals);
  return s;
}

double expected_max_eq_6_4_from_summary(double mean, double std, double intervals) {
  MOORSPEC_REQUIRE(mean >= 0.0 && std >= 0.0, "expected_max_eq_6_4_from_summary: mean and std must be >= 0");
  // E[a^2] = mu^2 + s^2; std(a^2) ~ |d(a^2)/da| s = 2 mu s (first-order delta method).
  return expected_max_eq_6_4(mean * mean + std * std, 2.0 * mean * std, intervals);
}

// ---------------------------------------------------------------------------------------------
MeanPlusDynamic mean_plus_dynamic(double mean, double sigma, double tz_s, double duration_s,
                                  double threshold) {
  MOORSPEC_REQUIRE(std::isfinite(mean) && std::isfinite(threshold), "mean_plus_dynamic: mean must be finite");
  MOORSPEC_REQUIRE(sigma >= 0.0 && std::isfinite(sigma), "mean_plus_dynamic: sigma must be >= 0");
  MeanPlusDynamic r;
  r.mean = mean;
  r.sigma = sigma;
  r.significant_max = mean + 2.0 * sigma;
  if (sigma > 0.0) {
    r.n_cycles = number_of_cycles(duration_s, tz_s);
    const double mpm = r.n_cycles >= 1.0 ? most_probable_maximum(sigma, r.n_cycles) : 0.0;
    r.most_probable_max = mean + mpm;
    r.most_probable_min = mean - mpm;
  } else {
    r.most_probable_max = r.most_probable_min = mean;
  }
  // Notes §6: mean - 3 sigma beyond a slack/contact threshold makes the response non-Gaussian.
  r.crosses_zero = std::abs(mean - threshold) < 3.0 * sigma;
  return r;
}

CombinedExtreme combine_lf_wf(const SpectralMoments& wf, const SpectralMoments& lf, double duration_s,
                              LfWfCombination method) {
  const ResponseStatistics swf = response_statistics(wf), slf = response_statistics(lf);
  CombinedExtreme c;
  c.method = method;
  c.sigma_total = std::sqrt(wf.m0 + lf.m0);
  if (wf.m2 + lf.m2 > 0.0) c.tz_total_s = 2.0 * kPi * std::sqrt((wf.m0 + lf.m0) / (wf.m2 + lf.m2));
  auto mpm = [&](const ResponseStatistics& s) {
    if (s.sigma == 0.0) return 0.0;
    const double n = number_of_cycles(duration_s, s.tz_s);
    return n >= 1.0 ? most_probable_maximum(s.sigma, n) : 0.0;
  };
  switch (method) {
    case LfWfCombination::dnv_max_of_pairs:
      c.method_name = "max(MPM_wf + 2 sigma_lf, 2 sigma_wf + MPM_lf) (DNV-OS-E301 form)";
      c.extreme = std::max(mpm(swf) + 2.0 * slf.sigma, 2.0 * swf.sigma + mpm(slf));
      break;
    case LfWfCombination::root_sum_square:
      c.method_name = "sigma_tot = sqrt(sigma_wf^2 + sigma_lf^2), MPM with combined Tz";
      if (c.sigma_total > 0.0) {
        const double n = number_of_cycles(duration_s, c.tz_total_s);
        c.extreme = n >= 1.0 ? most_probable_maximum(c.sigma_total, n) : 0.0;
      }
      break;
  }
  return c;
}

}  // namespace moorspec::statistics
