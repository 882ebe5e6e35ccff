// Statistics of a zero-mean, stationary Gaussian response x(t) from its one-sided spectrum S(w),
// and of its extremes (report ch. 6.3 eq. 6.2-6.5, ch. 8.2 eq. 8.7, ch. 8.3 eq. 8.11-8.13;
// notes mooring-and-statistics.md §6). Units: whatever the response is in, say [u]; the spectrum
// is in [u^2 s/rad], frequencies in rad/s, durations and periods in s.
//
// Vocabulary (the report and PIANC mix them; say which one you print):
//   sigma                          = sqrt(m0), the standard deviation [u]
//   significant amplitude          = 2 sigma   (eq. 8.7, mean-to-crest, X_s)
//   significant double amplitude   = 4 sigma   (trough-to-crest, the analogue of Hs)
//   amplitude a (of a narrow-band process) is Rayleigh: P(A > a) = exp(-a^2 / (2 sigma^2)),
//   so its mean square a_rms^2 = 2 sigma^2 (eq. 6.2 with a_rms the rms AMPLITUDE, not sigma).
#pragma once

#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "moorspec/core/core.hpp"

namespace moorspec::statistics {

/// Euler-Mascheroni constant (mean of the standard Gumbel distribution).
inline constexpr double kEulerGamma = 0.57721566490153286061;

/// Spectral moments m_k = integral w^k S(w) dw [u^2 (rad/s)^k], k = 0, 1, 2, 4.
struct SpectralMoments {
  double m0 = 0, m1 = 0, m2 = 0, m4 = 0;
};

/// Moments by the trapezoidal rule on the given (strictly increasing, possibly non-uniform) grid;
/// nothing is added outside the grid. Exact for piecewise-linear w^k S(w): refine the grid (see
/// waves::integration_frequencies) rather than expect a correction. Throws ModelError for
/// mismatched sizes, fewer than 2 points, non-increasing frequencies, negative or NaN density.
SpectralMoments spectral_moments(const Eigen::VectorXd& omega_rad_s,
                                 const Eigen::VectorXd& density);

/// Short-term statistics derived from the moments.
struct ResponseStatistics {
  double sigma = 0;                         ///< sqrt(m0) [u]
  double significant_amplitude = 0;         ///< 2 sigma [u] (eq. 8.7)
  double significant_double_amplitude = 0;  ///< 4 sigma [u]
  double tz_s = 0;                          ///< 2 pi sqrt(m0/m2), mean zero-upcrossing period
  double tm01_s = 0;                        ///< 2 pi m0/m1, mean period
  double tc_s = 0;                          ///< 2 pi sqrt(m2/m4), mean crest period (0 if m4 = 0)
  double bandwidth_epsilon = 0;             ///< sqrt(1 - m2^2/(m0 m4)) (Cartwright & Longuet-Higgins)
};
/// From moments; m0 = 0 gives all zeros (no response), m0 > 0 with m2 = 0 throws ModelError.
ResponseStatistics response_statistics(const SpectralMoments& moments);

/// Number of response cycles N = duration / Tz [-].
double number_of_cycles(double duration_s, double tz_s);

/// Most probable maximum (mode of eq. 6.3) sigma sqrt(2 ln N) [u]; N >= 1.
double most_probable_maximum(double sigma, double n_cycles);

/// Distribution of the largest of N Rayleigh amplitudes (eq. 6.3):
///     F(a) = exp(-N exp(-a^2 / a_rms^2)),   a_rms^2 = 2 sigma^2,   a >= 0,
/// i.e. a^2 / (2 sigma^2) is Gumbel(ln N, 1) (eq. 8.11), truncated at a = 0 (mass exp(-N), negligible
/// for the N of interest). Mean and std are available exactly (numerical integration of 1 - F) and
/// in the asymptotic Gumbel form in a: u = sigma sqrt(2 ln N), beta = sigma / sqrt(2 ln N).
class RayleighMaximaDistribution {
 public:
  RayleighMaximaDistribution(double sigma, double n_cycles);  // sigma > 0, N >= 2
  double sigma() const { return sigma_; }
  double n_cycles() const { return n_; }
  double cdf(double a) const;         ///< F(a) (eq. 6.3)
  double pdf(double a) const;         ///< dF/da
  double quantile(double p) const;    ///< a with F(a) = p, p in (exp(-N), 1)
  /// Most probable maximum sigma sqrt(2 ln N): the mode of a^2's Gumbel distribution (eq. 8.11);
  /// the mode of the density in a itself is higher by a factor ~ 1 + 1/(4 ln^2 N).
  double mode() const;
  double mean_exact() const;          ///< E[a] = integral_0^inf (1 - F) da (Gauss-Legendre)
  double std_exact() const;           ///< sqrt(E[a^2] - E[a]^2), E[a^2] = int 2a (1 - F) da
  double rms_exact() const;           ///< sqrt(E[a^2])
  double rms_eq_8_12() const;         ///< sqrt(2 sigma^2 ln N + 0.5772 * 2 sigma^2) (eq. 8.12)
  double mean_gumbel() const;         ///< u + 0.5772 beta (asymptotic, Gumbel in a)
  double std_gumbel() const;          ///< pi beta / sqrt 6
  /// Expected largest of `intervals` independent maxima (e.g. 18 ten-minute maxima in 3 h):
  /// exact, since the max over m intervals of N cycles follows eq. 6.3 with m N cycles.
  double expected_max_of_intervals_exact(double intervals) const;

 private:
  double sigma_, n_;
};

/// The 10-min maxima ratio of eq. 8.13: X_max,rms / X_s = sqrt(2 ln N + 2 * 0.5772) / 2 for
/// X_s = 2 sigma (eq. 8.7) and X_max,rms from eq. 8.12. The report's 1.44 is N = 35.
double max_rms_over_significant_amplitude(double n_cycles);

/// Expected largest of `intervals` maxima from the mean and std of ONE interval's maxima, by the
/// Gumbel shift: if each interval max Y is Gumbel with std s, the max of n is Gumbel shifted by
/// beta ln n, beta = s sqrt(6)/pi, so E[max_n Y] = E[Y] + s sqrt(6)/pi ln n.
double gumbel_expected_max_of_intervals(double mean, double std, double intervals);

/// Report eq. 6.5, consistent form (Gumbel in a, for broad-band quantities such as spring lines):
///     E[max_3h] = mu(max) + sigma(max) sqrt(6)/pi ln 18.
double expected_max_eq_6_5(double mean_of_maxima, double std_of_maxima, double intervals = 18);

/// Report eq. 6.4, consistent form (narrow band, Gumbel in a^2):
///     E[max_3h] = sqrt( mu(max^2) + sigma(max^2) sqrt(6)/pi ln 18 ).
double expected_max_eq_6_4(double mean_of_squared_maxima, double std_of_squared_maxima,
                           double intervals = 18);

/// Eq. 6.4 and 6.5 exactly as printed in the report, for comparison only (see the docs:
/// they mix a squared mean with a std of squares, use 6/pi for sqrt(6)/pi and a variance for the
/// std). Do not use for design.
namespace as_printed {
double eq_6_4(double mean_of_maxima, double variance_of_squared_maxima, double intervals = 18);
double eq_6_5(double mean_of_maxima, double variance_of_squared_maxima, double intervals = 18);
}  // namespace as_printed

/// Which extreme model a 3-hour estimate uses.
enum class MaximaModel {
  narrow_band_eq_6_4,  ///< Gumbel in a^2 (Rayleigh amplitudes): head, breast, stern lines, yaw
  gumbel_eq_6_5,       ///< Gumbel in a: spring lines and other broad-band quantities
};

/// Summary of a sample of interval maxima (each measured from the interval average, as in eq. 6.1)
/// and the estimate of the expected maximum over `intervals_in_target` intervals (18 for 3 h of
/// 10-minute intervals), as the report processes measured and simulated records (ch. 5.3.2, 6.3).
struct MaximaSampleSummary {
  std::size_t count = 0;
  double mean = 0, std = 0;                  ///< of the maxima (std with n - 1)
  double mean_of_squares = 0, std_of_squares = 0;
  double intervals_in_target = 18;
  double expected_max_eq_6_4 = 0;            ///< narrow band (Gumbel in a^2)
  double expected_max_eq_6_5 = 0;            ///< Gumbel in a
};
/// At least 2 finite values; throws ModelError otherwise (the message names the bad index).
/// For minima (eq. 6.1 stores them as negative deviations) pass their magnitudes -min.
MaximaSampleSummary summarise_maxima(const std::vector<double>& maxima,
                                     double intervals_in_target = 18);

/// The same estimate when only the mean and std of the maxima are published (report appendix F):
/// eq. 6.5 is exact in those; eq. 6.4 needs the moments of a^2, approximated here by
/// mu(a^2) = mu^2 + s^2 and s(a^2) = 2 mu s (first-order delta method; documented error).
double expected_max_eq_6_4_from_summary(double mean_of_maxima, double std_of_maxima,
                                        double intervals = 18);

/// A quantity with a static mean and a zero-mean Gaussian dynamic part (e.g. line tension).
struct MeanPlusDynamic {
  double mean = 0;                ///< static mean [u]
  double sigma = 0;               ///< dynamic standard deviation [u]
  double significant_max = 0;     ///< mean + 2 sigma
  double most_probable_max = 0;   ///< mean + sigma sqrt(2 ln N)
  double most_probable_min = 0;   ///< mean - sigma sqrt(2 ln N)
  double n_cycles = 0;
  bool crosses_zero = false;      ///< mean - 3 sigma < threshold: linearisation suspect (notes §6)
};
/// `threshold` is the slack/contact level (0 for tension or compression); duration and Tz in s.
MeanPlusDynamic mean_plus_dynamic(double mean, double sigma, double tz_s, double duration_s,
                                  double threshold = 0.0);

/// Combination of a low-frequency (LF) and a wave-frequency (WF) response.
enum class LfWfCombination {
  /// DNV-OS-E301 style (unconfirmed: check the standard):
  /// max(MPM_wf + 2 sigma_lf, 2 sigma_wf + MPM_lf), each MPM over the duration with its own Tz.
  dnv_max_of_pairs,
  /// sigma_tot = sqrt(sigma_wf^2 + sigma_lf^2), Tz from the summed moments, MPM over the duration.
  root_sum_square,
};
struct CombinedExtreme {
  LfWfCombination method;
  std::string method_name;   ///< printable name for reports
  double sigma_total = 0;    ///< sqrt(sigma_wf^2 + sigma_lf^2) [u]
  double tz_total_s = 0;     ///< 2 pi sqrt((m0_wf + m0_lf)/(m2_wf + m2_lf))
  double extreme = 0;        ///< the dynamic extreme (add the mean yourself) [u]
};
/// The statistics as JSON (keys: sigma, significant_amplitude, significant_double_amplitude,
/// tz_s, tm01_s, tc_s, bandwidth_epsilon), for `--json` outputs; units of sigma are the response's.
nlohmann::json to_json(const ResponseStatistics& statistics);

CombinedExtreme combine_lf_wf(const SpectralMoments& wave_frequency,
                              const SpectralMoments& low_frequency, double duration_s,
                              LfWfCombination method);

}  // namespace moorspec::statistics
