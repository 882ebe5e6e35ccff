// Pure-Rankine Green functions: the omega -> infinity and omega -> 0 limits of the free-surface
// problem, made only of images of 1/r (no regular part), for A(inf), A(0) and solver verification.
//
//   omega -> inf : phi = 0 on z = 0        -> G = 1/r - 1/r'       (r' to the image at -zeta)
//   omega -> 0   : d phi/dz = 0 on z = 0   -> G = 1/r + 1/r'       (rigid lid)
// In finite depth the bed adds d phi/dz = 0 on z = -h. For omega -> inf the images repeat with
// period 4h with alternating signs, a convergent series (truncated at n_periods on each side; the
// omitted tail is a quadrupole-like sum decaying like 1/(4 h n)^3). For omega -> 0 in finite depth
// the image series diverges (all signs equal: heave has no finite limit, notes sec. 5), so only the
// deep-water rigid lid is offered.
#pragma once

#include <vector>

#include "moorspec/bem/green_function.hpp"

namespace moorspec::bem {

class RankineLimitGreenFunction final : public GreenFunction {
 public:
  /// omega -> inf, deep water: 1/r - 1/r'.
  static RankineLimitGreenFunction infinite_frequency_deep();
  /// omega -> 0, deep water: 1/r + 1/r'.
  static RankineLimitGreenFunction zero_frequency_deep();
  /// omega -> inf in water of depth h [m] > 0: images at zeta + 4hn (+1), -zeta + 4hn (-1),
  /// -2h - zeta + 4hn (+1), -2h + zeta + 4hn (-1), |n| <= n_periods (>= 0).
  static RankineLimitGreenFunction infinite_frequency_finite_depth(double depth_m, int n_periods = 4);

  const std::vector<RankineImage>& rankine_images() const override { return images_; }
  bool has_regular_part() const override { return false; }
  void regular_part(const Vec3&, const Vec3&, Complex& value, Vec3c& gradient_x) const override {
    value = 0.0;
    gradient_x.setZero();
  }
  double wavenumber_rad_m() const override { return 0.0; }
  double depth_m() const override { return depth_m_; }
  /// 0 or +inf.
  double omega_rad_s() const override { return omega_; }

 private:
  RankineLimitGreenFunction(std::vector<RankineImage> images, double depth_m, double omega)
      : images_(std::move(images)), depth_m_(depth_m), omega_(omega) {}
  std::vector<RankineImage> images_;
  double depth_m_;
  double omega_;
};

}  // namespace moorspec::bem
