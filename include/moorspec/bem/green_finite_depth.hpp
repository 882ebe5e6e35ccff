// Finite-depth free-surface Green function (John 1950) for the panel method.
//
// Conventions are those of green_function.hpp: Newman (1985) normalisation G ~ 1/r, time factor
// e^{+i omega t} (WAMIT; the conjugate of the e^{-i omega t} form printed by John, Newman 1985 and
// FinGreen3D), z up, free surface z = 0, flat bed z = -h, nu = omega^2/g.
//
// Decomposition returned to the panel solver (see docs/green-function.md):
//   rankine_images() = { 1/r (direct), 1/r_bed (image at -2h - zeta), 1/r' (image at -zeta) }
//   regular_part()   = G - (1/r + 1/r_bed + 1/r')
// The regular part is bounded except for the integrable logarithm -2 nu ln(r' + |z + zeta|) of
// every free-surface Green function when BOTH points approach the free surface (gradient ~ 1/r').
//
// Evaluation: John's eigenfunction series (propagating + evanescent modes) for R >= R_switch
// (default 1.0 h), with the evanescent sum tabulated per frequency on a 2-D grid in
// (R, z + zeta) and (R, z - zeta); below R_switch the integral form with the Rankine terms,
// the pole and the 1/kappa^j large-wavenumber behaviour subtracted analytically, its smooth
// remainder tabulated per frequency. Tables are built in the constructor (tens of ms); the object
// is immutable afterwards and regular_part() is thread-safe.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "moorspec/bem/green_function.hpp"
#include "moorspec/core/core.hpp"

namespace moorspec::bem {

/// Propagating root k [rad/m] of k tanh(k h) = nu for nu [1/m] > 0, h [m] > 0 (safeguarded
/// Newton in x = k h; accurate to machine precision from nu h ~ 1e-8 to 1e3).
double propagating_wavenumber_rad_m(double nu_1pm, double depth_m);

/// Evanescent root m_n [rad/m], n >= 1, of m tan(m h) = -nu, with m_n h in ((n - 1/2) pi, n pi).
double evanescent_wavenumber_rad_m(double nu_1pm, double depth_m, int n);

struct FiniteDepthGreenOptions {
  /// Gravity used for nu = omega^2/g [m/s^2].
  double gravity_m_s2 = units::gravity_m_s2;
  /// Horizontal distance, as a fraction of the depth, from which John's series is used; below it
  /// the tabulated near-field integral. At 1.0 the evanescent modes of the series table are
  /// already smooth (e^{-pi R/h}), which keeps its gradients accurate to ~1e-6.
  double series_min_R_over_h = 1.0;
  /// Table nodes per length scale L = min(h, 1/k) (both directions). Bicubic Hermite error
  /// scales like (1/points)^4 for values, ^3 for gradients (measured vs a plain series, kh <= 3:
  /// 16 -> 1e-7 / 3e-6, 24 -> 5e-8 / 1.5e-6 relative; build 3-30 ms per frequency at h = 16 m).
  int table_points_per_length = 24;
  /// Number of evanescent modes kept in John's series (terms decay like e^{-(n-1/2) pi R/h}).
  int evanescent_modes = 40;

  /// True when every field is usable; otherwise false with "Struct::field = value: rule" in
  /// *why (if non-null). The entry points taking these options call it (core/option_check.hpp).
  bool is_valid(std::string* why) const;
};

class FiniteDepthGreenFunction final : public GreenFunction {
 public:
  /// omega [rad/s] > 0, depth h [m] > 0. Builds the per-frequency tables. Throws ModelError
  /// for invalid arguments or options.
  FiniteDepthGreenFunction(double omega_rad_s, double depth_m, const FiniteDepthGreenOptions& options = {});
  ~FiniteDepthGreenFunction() override;
  FiniteDepthGreenFunction(FiniteDepthGreenFunction&&) noexcept;
  FiniteDepthGreenFunction& operator=(FiniteDepthGreenFunction&&) noexcept;

  const std::vector<RankineImage>& rankine_images() const override { return images_; }
  /// G - (1/r + 1/r_bed + 1/r') [1/m] and its gradient w.r.t. the field point x [1/m^2].
  /// Points must lie in the fluid, -h <= z <= 0 (z slightly outside is clamped to the boundary).
  void regular_part(const Vec3& x, const Vec3& xi, Complex& value, Vec3c& gradient_x) const override;
  double wavenumber_rad_m() const override { return k_; }
  double depth_m() const override { return h_; }
  double omega_rad_s() const override { return omega_; }

  /// The complete G (images + regular part) [1/m] and its gradient w.r.t. x [1/m^2]; singular
  /// at x = xi. For tests and field-point evaluation, not for panel influence integrals.
  void evaluate(const Vec3& x, const Vec3& xi, Complex& value, Vec3c& gradient_x) const;

  /// nu = omega^2 / g [1/m].
  double nu_1pm() const { return nu_; }
  /// Evanescent wavenumbers m_1..m_N [rad/m] used by the series.
  const std::vector<double>& evanescent_wavenumbers_rad_m() const { return m_; }

  struct Tables;  // implementation detail (src/bem/green_finite_depth.cpp)

 private:
  double omega_ = 0.0, h_ = 0.0, nu_ = 0.0, k_ = 0.0;
  std::vector<double> m_;
  std::vector<RankineImage> images_;
  std::unique_ptr<const Tables> tables_;
};

}  // namespace moorspec::bem
