// Equivalent (Gaussian) linearisation of a tabulated element law with knots: the integrals of
// gaussian_linearisation.hpp split at the knots, where the tangent stiffness of a cubic Hermite
// curve has a kink in its slope (Roberts & Spanos 1990, ch. 5). Used by MooringLine::expected_tension
// and Fender::expected_reaction.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "moorspec/mooring/gaussian_linearisation.hpp"

namespace moorspec {

/// E[F(x)] and E[F'(x)] for x ~ N(mean, std^2) of a law that is zero for x <= threshold.
/// `law(x, &slope)` returns F(x) [N] and its slope dF/dx [N/m] for x > threshold. Composite
/// 8-point Gauss-Legendre over z = (x - mean) / std in [max(z0, -8), 8], z0 the threshold's z,
/// with panel ends at the threshold and at the law's `breakpoints` (the knots of a tabulated
/// curve, where F'' jumps; up to 62 are used) and panels at most 0.5 wide: every panel is smooth,
/// so the result is accurate to ~1e-9 relative (tests/mooring/test_gaussian_linearisation.cpp).
/// std <= 0 returns the law at the mean (tangent linearisation).
template <class Law>
GaussianLinearisation gaussian_linearisation_piecewise(const Law& law, double mean, double std, double threshold,
                                             const double* breakpoints, std::size_t breakpoint_count) {
  GaussianLinearisation g;
  if (!(std > 0.0)) {
    if (mean > threshold) {
      double k = 0.0;
      g.expected_force = law(mean, &k);
      g.equivalent_stiffness = k;
    }
    return g;
  }
  const double z_lo = std::max((threshold - mean) / std, -kGaussianLinearisationSpan);
  const double z_hi = kGaussianLinearisationSpan;
  if (!(z_lo < z_hi)) return g;
  // Piece ends: z_lo, the breakpoints inside (z_lo, z_hi) in ascending order, z_hi (no allocation).
  double ends[64];
  std::size_t n_ends = 0;
  ends[n_ends++] = z_lo;
  for (std::size_t b = 0; b < breakpoint_count && n_ends < 63; ++b) {
    const double z = (breakpoints[b] - mean) / std;
    if (z > ends[n_ends - 1] && z < z_hi) ends[n_ends++] = z;  // breakpoints ascending
  }
  ends[n_ends++] = z_hi;
  const double inv_sqrt_2pi = 0.398942280401432677939946059934;
  for (std::size_t piece = 0; piece + 1 < n_ends; ++piece) {
    const double a = ends[piece], b = ends[piece + 1];
    const int panels = std::max(1, static_cast<int>(std::ceil((b - a) / 0.5)));
    const double h = (b - a) / panels;
    for (int p = 0; p < panels; ++p) {
      const double c = a + (p + 0.5) * h;
      for (int i = 0; i < 4; ++i)
        for (int sgn = -1; sgn <= 1; sgn += 2) {
          const double z = c + sgn * 0.5 * h * detail::kGl8Nodes[i];
          const double w = 0.5 * h * detail::kGl8Weights[i] * inv_sqrt_2pi * std::exp(-0.5 * z * z);
          double k = 0.0;
          const double f = law(mean + std * z, &k);
          g.expected_force += w * f;
          g.equivalent_stiffness += w * k;
        }
    }
  }
  return g;
}

}  // namespace moorspec
