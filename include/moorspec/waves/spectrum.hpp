// One-sided wave elevation spectra S(omega) [m^2 s/rad] of angular frequency omega [rad/s]:
// m0 = integral_0^inf S(omega) d omega = sigma_eta^2 [m^2], Hs = 4 sqrt(m0).
//
// Spectra are immutable objects shared by pointer (`SpectrumPtr`): a sea state holds several
// components that refer to the same shape with different weights, and a solver evaluates them
// many times. Constructors validate their parameters and throw moorspec::ModelError with the
// parameter name, unit and admissible range (the sea-state file reader reports file/JSON path).
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "moorspec/core/core.hpp"

namespace moorspec::waves {

/// Closed frequency interval [rad/s]; `max_rad_s` may be +infinity.
struct FrequencyRange {
  double min_rad_s = 0.0;
  double max_rad_s = 0.0;
};

/// A one-sided wave spectrum S(omega) [m^2 s/rad].
class WaveSpectrum {
 public:
  virtual ~WaveSpectrum() = default;
  /// Spectral density S(omega) [m^2 s/rad]; 0 for omega <= 0.
  virtual double density_m2s_rad(double omega_rad_s) const = 0;
  /// Frequency of the spectral maximum [rad/s] (for grids and reports).
  virtual double peak_frequency_rad_s() const = 0;
  /// Interval that holds all the energy or, for infinite tails, all but a negligible part; the
  /// integrators split here. The density may be nonzero outside (power-law tails).
  virtual FrequencyRange support_rad_s() const = 0;
  /// One line for reports, e.g. "JONSWAP Hs=1.10 m Tp=6.30 s gamma=3.3".
  virtual std::string describe() const = 0;
};
using SpectrumPtr = std::shared_ptr<const WaveSpectrum>;

/// JONSWAP parameters (Hasselmann et al. 1973), peak-enhanced Pierson-Moskowitz shape.
struct JonswapParameters {
  double hs_m = 1.0;      ///< significant wave height Hs = 4 sqrt(m0) [m], > 0
  double tp_s = 10.0;     ///< peak period [s], > 0
  double gamma = 3.3;     ///< peak enhancement factor [-], in [1, 20]; 1 gives Pierson-Moskowitz
  double sigma_a = 0.07;  ///< peak width below the peak (omega <= omega_p) [-], in (0, 1)
  double sigma_b = 0.09;  ///< peak width above the peak [-], in (0, 1)
};

/// JONSWAP:  S(w) = alpha (5/16) Hs^2 wp^4 w^-5 exp(-1.25 (w/wp)^-4)
///                  gamma^exp(-(w - wp)^2 / (2 sigma^2 wp^2)),
/// with the scale alpha computed numerically (adaptive Gauss-Kronrod on [0, inf)) so that
/// 4 sqrt(m0) = Hs exactly, instead of the approximation alpha ~ 1 - 0.287 ln gamma.
class JonswapSpectrum final : public WaveSpectrum {
 public:
  explicit JonswapSpectrum(const JonswapParameters& parameters);
  double density_m2s_rad(double omega_rad_s) const override;
  double peak_frequency_rad_s() const override { return omega_p_; }
  FrequencyRange support_rad_s() const override;
  std::string describe() const override;
  const JonswapParameters& parameters() const { return parameters_; }
  /// The numerical normalisation alpha (close to 1 - 0.287 ln gamma; exactly 1 for gamma = 1).
  double normalisation() const { return alpha_; }

 private:
  double shape(double omega_rad_s) const;  // without alpha
  JonswapParameters parameters_;
  double omega_p_ = 0.0;
  double alpha_ = 1.0;
};

/// Pierson-Moskowitz (two-parameter Bretschneider form, ITTC/ISSC) from Hs [m] and Tp [s]:
/// S(w) = (5/16) Hs^2 wp^4 w^-5 exp(-1.25 (wp/w)^4); m0 = Hs^2/16 analytically.
SpectrumPtr make_pierson_moskowitz(double hs_m, double tp_s);

/// JONSWAP spectrum (see JonswapSpectrum).
SpectrumPtr make_jonswap(const JonswapParameters& parameters);

/// Frequency unit of a tabulated spectrum.
enum class FrequencyUnit {
  rad_per_s,  ///< frequencies in rad/s, density in m^2 s/rad
  hertz,      ///< frequencies in Hz, density in m^2/Hz (converted: S_w = S_f / 2pi at w = 2pi f)
};

/// A measured (tabulated) spectrum: piecewise-linear in the density between the given points,
/// zero outside [first, last] frequency. Frequencies strictly increasing and >= 0, densities >= 0
/// and finite, at least two points, some energy (else ModelError).
class TabulatedSpectrum final : public WaveSpectrum {
 public:
  TabulatedSpectrum(std::vector<double> frequencies, std::vector<double> densities,
                    FrequencyUnit unit, std::string label = "tabulated");
  double density_m2s_rad(double omega_rad_s) const override;
  double peak_frequency_rad_s() const override;
  FrequencyRange support_rad_s() const override;
  std::string describe() const override;
  const std::vector<double>& omega_rad_s() const { return omega_; }
  const std::vector<double>& density_m2s_rad_samples() const { return density_; }

 private:
  std::vector<double> omega_, density_;
  std::string label_;
};

/// weight * S(omega): a directional component's share of energy, or a shoaling factor K_s^2.
class ScaledSpectrum final : public WaveSpectrum {
 public:
  ScaledSpectrum(SpectrumPtr base, double factor);  // factor >= 0
  double density_m2s_rad(double omega_rad_s) const override;
  double peak_frequency_rad_s() const override { return base_->peak_frequency_rad_s(); }
  FrequencyRange support_rad_s() const override { return base_->support_rad_s(); }
  std::string describe() const override;
  const SpectrumPtr& base() const { return base_; }
  double factor() const { return factor_; }

 private:
  SpectrumPtr base_;
  double factor_;
};

/// Sum of spectra (e.g. the omnidirectional total of sea + swell). Peak = argmax over the parts'
/// peaks; support = union hull.
class SpectrumSum final : public WaveSpectrum {
 public:
  explicit SpectrumSum(std::vector<SpectrumPtr> parts);  // at least one part
  double density_m2s_rad(double omega_rad_s) const override;
  double peak_frequency_rad_s() const override;
  FrequencyRange support_rad_s() const override;
  std::string describe() const override;
  const std::vector<SpectrumPtr>& parts() const { return parts_; }

 private:
  std::vector<SpectrumPtr> parts_;
};

/// Spectral moment m_k = integral omega^k S(omega) d omega over [omega_min, omega_max] [m^2 (rad/s)^k],
/// by adaptive Gauss-Kronrod (7/15) quadrature, split at the support and the peak; omega_max may be
/// +infinity (mapped to a finite interval). Note m_4 of an omega^-5 tail diverges on [0, inf):
/// give a finite omega_max for k >= 4. Relative accuracy ~1e-10.
double spectral_moment(const WaveSpectrum& spectrum, int order, double omega_min_rad_s = 0.0,
                       double omega_max_rad_s = std::numeric_limits<double>::infinity());

/// Significant wave height 4 sqrt(m0) [m] over [omega_min, omega_max].
double significant_wave_height_m(const WaveSpectrum& spectrum, double omega_min_rad_s = 0.0,
                                 double omega_max_rad_s = std::numeric_limits<double>::infinity());

/// Characteristic periods from the moments on [0, inf): Tm01 = 2pi m0/m1, Tm02 = Tz = 2pi sqrt(m0/m2)
/// [s], and Tp = 2 pi / peak frequency.
struct SpectralPeriods {
  double tp_s = 0.0;
  double tm01_s = 0.0;
  double tz_s = 0.0;  ///< = Tm02, mean zero-upcrossing period (Rice)
};
SpectralPeriods spectral_periods(const WaveSpectrum& spectrum);

/// JONSWAP period ratios as functions of gamma alone (shape is self-similar in omega/omega_p),
/// computed from the numerically integrated moments (not from fitted polynomials).
struct JonswapPeriodRatios {
  double tm01_over_tp = 0.0;
  double tz_over_tp = 0.0;
};
JonswapPeriodRatios jonswap_period_ratios(double gamma, double sigma_a = 0.07,
                                          double sigma_b = 0.09);

/// Peak period [s] of the JONSWAP spectrum with the given mean zero-crossing period Tz [s].
double jonswap_tp_from_tz(double tz_s, double gamma);
/// Peak period [s] of the JONSWAP spectrum with the given mean period Tm01 [s].
double jonswap_tp_from_tm01(double tm01_s, double gamma);

}  // namespace moorspec::waves
