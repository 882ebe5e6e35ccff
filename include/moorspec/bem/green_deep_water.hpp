// Deep-water free-surface Green function (Havelock/Newman form) for the panel method.
//
// Conventions of green_function.hpp: G ~ 1/r, e^{+i omega t}, z up, free surface z = 0,
// nu = omega^2/g. With R the horizontal distance, Z = z + zeta <= 0 and the dimensionless
// X = nu R, Y = -nu Z:
//   G = 1/r + 1/r' + 2 nu [F(X, Y) - i pi e^{-Y} J0(X)],
//   F(X, Y) = PV int_0^inf e^{-tY} J0(tX) / (t - 1) dt          (Newman 1985, J. Eng. Math. 19)
// rankine_images() = { 1/r, 1/r' (image at -zeta) }, regular_part() = 2 nu [F - i pi e^{-Y} J0].
// F is evaluated three ways (docs/green-function.md):
//   rho = sqrt(X^2 + Y^2) < 2 : exact series from the ODE dF/dY + F = -1/rho with
//                               F(X, 0) = -(pi/2) [H0(X) + Y0(X)] (Struve, Neumann),
//   2 <= rho, X, Y <= 32      : universal bicubic table (built once, on first use, by quadrature),
//   rho >= 32 (or outside)    : -pi e^{-Y} Y0(X) - sum_m m! P_m(Y/rho) / rho^{m+1} (asymptotic).
#pragma once

#include <vector>

#include "moorspec/bem/green_function.hpp"
#include "moorspec/core/core.hpp"

namespace moorspec::bem {

/// F(X, Y) and its derivatives dF/dX, dF/dY (dimensionless), X >= 0, Y >= 0, not both 0.
void deep_water_wave_function(double X, double Y, double& F, double& F_X, double& F_Y);

class DeepWaterGreenFunction final : public GreenFunction {
 public:
  /// omega [rad/s] > 0 (finite); gravity [m/s^2]. Throws ModelError otherwise.
  explicit DeepWaterGreenFunction(double omega_rad_s, double gravity_m_s2 = units::gravity_m_s2);

  const std::vector<RankineImage>& rankine_images() const override { return images_; }
  /// 2 nu [F - i pi e^{-Y} J0(X)] [1/m] and its gradient w.r.t. x [1/m^2]; z, zeta <= 0 (clamped).
  /// Logarithmically singular when both points approach the free surface at R -> 0.
  void regular_part(const Vec3& x, const Vec3& xi, Complex& value, Vec3c& gradient_x) const override;
  double wavenumber_rad_m() const override { return nu_; }
  double depth_m() const override;
  double omega_rad_s() const override { return omega_; }

  /// The complete G (images + regular part) and its gradient (tests, field points).
  void evaluate(const Vec3& x, const Vec3& xi, Complex& value, Vec3c& gradient_x) const;

 private:
  double omega_ = 0.0, nu_ = 0.0;
  std::vector<RankineImage> images_;
};

}  // namespace moorspec::bem
