// Image systems of the omega -> 0 / omega -> inf limits (see rankine_limits.hpp).
#include "moorspec/bem/rankine_limits.hpp"

#include <cmath>
#include <limits>
#include <string>

namespace moorspec::bem {

RankineLimitGreenFunction RankineLimitGreenFunction::infinite_frequency_deep() {
  return RankineLimitGreenFunction({{1.0, 1.0, 0.0}, {-1.0, -1.0, 0.0}}, std::numeric_limits<double>::infinity(),
                                   std::numeric_limits<double>::infinity());
}

RankineLimitGreenFunction RankineLimitGreenFunction::zero_frequency_deep() {
  return RankineLimitGreenFunction({{1.0, 1.0, 0.0}, {1.0, -1.0, 0.0}}, std::numeric_limits<double>::infinity(), 0.0);
}

RankineLimitGreenFunction RankineLimitGreenFunction::infinite_frequency_finite_depth(double h, int n_periods) {
  if (!(h > 0.0) || !std::isfinite(h)) throw ModelError("bem rankine limit: depth must be positive and finite");
  if (n_periods < 0) throw ModelError("bem rankine limit: n_periods must be >= 0");
  // Antisymmetric about z = 0 (phi = 0) and symmetric about z = -h (phi_z = 0): period 4h.
  std::vector<RankineImage> images{{1.0, 1.0, 0.0}};  // direct term first
  for (int n = -n_periods; n <= n_periods; ++n) {
    const double shift = 4.0 * h * n;
    if (n != 0) images.push_back({1.0, 1.0, shift});
    images.push_back({-1.0, -1.0, shift});
    images.push_back({1.0, -1.0, -2.0 * h + shift});
    images.push_back({-1.0, 1.0, -2.0 * h + shift});
  }
  return RankineLimitGreenFunction(std::move(images), h, std::numeric_limits<double>::infinity());
}

}  // namespace moorspec::bem
