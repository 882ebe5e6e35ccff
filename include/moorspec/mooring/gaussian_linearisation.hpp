// Equivalent (statistical, Gaussian) linearisation of a one-dimensional force law F(x) of a
// mooring element (line: tension of the fairlead-hook distance; fender: reaction of the
// deflection) when x is Gaussian, x ~ N(mu, sigma^2) (Booton 1954, Kazakov 1956; Roberts &
// Spanos, Random Vibration and Statistical Linearization, Wiley 1990, ch. 5):
//
//     F(x) ~ E[F(x)] + k_eq (x - mu),   k_eq = E[dF/dx] = E[(x - mu) F(x)] / sigma^2,
//
// the coefficient that minimises the mean-square error E[(F(x) - E[F] - k (x - mu))^2]; the two
// forms of k_eq agree by Gaussian integration by parts (Stein's lemma; Roberts & Spanos §5.4). The
// mean E[F(x)] differs from F(mu) for a non-linear law: that is the mean offset shift. Note
// d E[F(mu + sigma z)] / d mu = E[F'(mu + sigma z)] = k_eq: the equivalent stiffness is the tangent
// of the Gaussian-smoothed law, so a static equilibrium solved with E[F] has k_eq as its
// Newton tangent.
//
// Elements here are one-sided: F = 0 below a threshold (a line's unstretched length, a fender's
// zero deflection) and F continuous there (no jump), so E[F'] has no delta term. For a linear
// spring with a gap, F = k (x - g)^+, it is k P(x > g) = k Phi((mu - g) / sigma). A tabulated
// law (MooringLine::expected_tension, Fender::expected_reaction) passes its knots as breakpoints.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace moorspec {

struct GaussianLinearisation {
  double expected_force = 0.0;        ///< E[F(x)] [N]
  double equivalent_stiffness = 0.0;  ///< E[dF/dx] [N/m]
};

namespace detail {
// 8-point Gauss-Legendre on [-1, 1] (abscissae +-, weights).
inline constexpr double kGl8Nodes[4] = {0.183434642495649804939476142360184, 0.525532409916328985817739049189254,
                                        0.796666477413626739591553936475830, 0.960289856497536231683560868569473};
inline constexpr double kGl8Weights[4] = {0.362683783378361982965150449277196, 0.313706645877887287337962201986601,
                                          0.222381034453374470544355994426241, 0.101228536290376259152011525881596};
}  // namespace detail

/// Number of standard deviations the Gaussian is integrated over on each side [-]; the omitted
/// tail mass is 2 Phi(-8) = 1.2e-15.
inline constexpr double kGaussianLinearisationSpan = 8.0;

/// E[F(x)] and E[F'(x)] for x ~ N(mean, std^2) of a law that is zero for x <= threshold.
/// `law(x, &slope)` returns F(x) [N] and its slope dF/dx [N/m] for x > threshold. Composite
/// 8-point Gauss-Legendre over z = (x - mean) / std in [max(z0, -8), 8], z0 the threshold's z,
/// with panel ends at the threshold and at the law's `breakpoints` [same unit as x] (optional: the
/// knots of a tabulated curve, where F'' jumps; ascending; up to 62 are used) and panels at most
/// 0.5 wide: every panel is smooth, so the result is accurate to ~1e-9 relative
/// (tests/mooring/test_gaussian_linearisation.cpp). No breakpoints: the plain law with its kink
/// at the threshold only. std <= 0 returns the law at the mean (tangent linearisation). No
/// allocation.
template <class Law>
GaussianLinearisation gaussian_linearisation(const Law& law, double mean, double std, double threshold,
                                             const double* breakpoints = nullptr, std::size_t breakpoint_count = 0) {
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
  // Piece ends: z_lo, the breakpoints inside (z_lo, z_hi) in ascending order, z_hi.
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
