// The interface between free-surface Green functions and the panel solver.
//
// Normalisation (Newman 1985, WAMIT): G(x, xi) ~ 1/|x - xi| as x -> xi, satisfying the linear
// free-surface condition G_z - nu G = 0 on z = 0 (nu = omega^2/g), the bed condition G_z = 0 on
// z = -h (finite depth) and the radiation condition for the time factor e^{+i omega t} (WAMIT, the
// convention of all of moorspec): far away G ~ ... H0^(2)(kR), i.e. outgoing waves e^{i(omega t - kR)}.
//
// A Green function is split into
//   G(x, xi) = sum_i c_i / |x - image_i(xi)|   (Rankine terms, integrated ANALYTICALLY over panels by
//                                                the panel integrator, exact for near/self influence)
//            + G_regular(x, xi)                  (smooth remainder, evaluated by the Green function,
//                                                integrated by a low-order quadrature)
// where image_i(xi) = (xi_x, xi_y, z_factor_i * xi_z + z_offset_i). The direct term 1/|x - xi| is the
// first image {1, +1, 0}; the free-surface image is {c, -1, 0}; the sea-bed image is {1, -1, -2h}.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "moorspec/core/core.hpp"

namespace moorspec::bem {

using Vec3c = Eigen::Matrix<Complex, 3, 1>;

struct RankineImage {
  double coefficient = 1.0;  // c_i
  double z_factor = 1.0;     // +1 (translation) or -1 (mirror)
  double z_offset_m = 0.0;   // image z = z_factor * xi_z + z_offset
  Vec3 image_of(const Vec3& xi) const { return {xi.x(), xi.y(), z_factor * xi.z() + z_offset_m}; }
};

class GreenFunction {
 public:
  virtual ~GreenFunction() = default;

  /// Rankine terms (including the direct 1/r) the panel integrator must integrate analytically.
  virtual const std::vector<RankineImage>& rankine_images() const = 0;

  /// Whether regular_part() is identically zero (pure Rankine kernels, e.g. omega -> 0 or inf limits).
  virtual bool has_regular_part() const { return true; }

  /// G_regular(x, xi) and its gradient with respect to the FIELD point x [1/m, 1/m^2].
  /// Must be thread-safe (called concurrently from several threads).
  virtual void regular_part(const Vec3& x, const Vec3& xi, Complex& value, Vec3c& gradient_x) const = 0;

  /// Wave number k [rad/m] of the propagating mode (0 for the limits).
  virtual double wavenumber_rad_m() const = 0;
  /// Water depth h [m]; +infinity for deep water.
  virtual double depth_m() const = 0;
  /// Angular frequency omega [rad/s] (0 or +inf for the limits).
  virtual double omega_rad_s() const = 0;
};

}  // namespace moorspec::bem
