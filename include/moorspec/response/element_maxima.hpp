// Maxima of a mooring element's force through its own law (docs/linearisation.md §8).
//
// The element coordinate x(t) (a line's fairlead-hook distance D, a fender's deflection) is a
// linear function of the ship motions, so in the linear model it is exactly Gaussian, with the
// static mean x0 and the spectral moments of its coordinate row. The force F(x) is not (a
// tension-only line, a compression-only fender, a stiffening or buckling curve). For a
// non-decreasing law the force's largest value in an interval is the law at the coordinate's
// largest value, max_t F(x(t)) = F(max_t x(t)); the Rayleigh maxima of eq. 6.3 are those of x,
// not of F. So the interval maxima of F are F(x0 + A), A the eq. 6.3 maximum of x - x0 over the
// interval's N cycles, and the statistics of F(x0 + A) (mean, std; E[F(A)] != F(E[A]) for a curved
// law) are integrals of F over the distribution of A.
//
// Non-monotone laws (a buckling fender's plateau and dip): as x sweeps [x0, x0 + A] the force
// passes every value of F there, so the interval maximum is the running maximum
// G(a) = max over 0 <= s <= a of F(x0 + s) (the part of the sweep below x0 is left out: it only
// matters if F falls through x0, a mean on the falling branch, which the statics flag unstable).
// Lines going slack: F = 0 below the slack threshold changes nothing above x0, so the maxima are
// unaffected by slackness (the mean and std are; see the equivalent linearisation).
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <vector>

#include "moorspec/mooring/line_law_table.hpp"
#include "moorspec/mooring/mooring.hpp"
#include "moorspec/mooring/statics.hpp"
#include "moorspec/response/response.hpp"

namespace moorspec::response {

/// Statistics of the maxima of F(x(t)) [N] (absolute values, not deviations from a mean).
struct ElementLawMaxima {
  double mean_max_interval_N = 0;   ///< E[G(A)], A the eq. 6.3 maximum over one interval
  double std_max_interval_N = 0;    ///< std of G(A) over the intervals
  double max_duration_N = 0;        ///< expected maximum over the duration (see element_law_maxima)
  double max_duration_exact_N = 0;  ///< E[G(A_T)], A_T the eq. 6.3 maximum over the whole duration
};

/// The quadrature of element_law_maxima's remainder integrals.
enum class MaximaQuadrature {
  /// Composite 8-point Gauss-Legendre panels in the maximum A (the reference; every command's
  /// default): converged to < 1e-6 relative on the Withnell Bay laws.
  composite_legendre,
  /// The 32-point Gauss rule in the Gumbel variable (statistics/maximum_quadrature.hpp: no
  /// exponentials, <= 32 law evaluations per cycle count instead of ~300) for a non-decreasing law
  /// with at least 30 cycles per interval, the composite rule otherwise. Exact to ~1e-9 for smooth
  /// laws, but a law with curvature jumps (the knots of a rope's load-elongation table) inside the
  /// distribution's bulk converges only algebraically: on the 16 Withnell Bay lines (wire with
  /// nylon tails, knots every 10 % MBL), coordinate sigma 0.02-0.2 m, N = 33 and 67, the 10-minute
  /// mean maximum moves by <= 2.6e-5, its std by <= 1.7e-4 and the 3-hour maximum by <= 1.3e-5
  /// against the composite rule (tests/response/test_element_maxima.cpp "Gumbel rule on the
  /// Withnell Bay lines"; 24 points gave 2.3e-4 on the std). For screening many sea states where
  /// the grid error is ~1e-3: the batch fast path's default.
  gumbel_rule,
};

/// Maxima of the force `law(x)` [N] of an element coordinate x [m] that is Gaussian with mean
/// `coordinate_mean_m` and the statistics `coordinate` (quantity_statistics of the coordinate's
/// combined moments, with the same `options`). `slope_N_m` is the stiffness the linear model gives
/// the force (tangent or equivalent): the integrals are taken as a control variate around it,
///     E[G(A)] = F(x0) + k E[A] + E[G(A) - F(x0) - k A],
/// with E[A], std A and the duration maximum of A from the Gaussian statistics (eq. 6.3-6.5, as
/// quantity_statistics) and the remainder by composite 8-point Gauss-Legendre over the eq. 6.3
/// density of A (panels <= 0.05 sigma, up to 1 - F(a) ~ e^-40). A law that is linear with slope k
/// therefore reproduces the Gaussian maxima of the force k x to rounding. The duration maximum is
/// F(x0) + k E[A_T](eq. 6.4 or 6.5 as chosen for x) + the remainder over the eq. 6.3 distribution
/// with duration/interval x N cycles. sigma = 0: every field is F(x0). The running maximum G is
/// taken over the quadrature nodes (spacing <= 0.007 sigma). `non_decreasing` (the caller knows the
/// law never falls, e.g. a line's tension): no running maximum is needed, the panels are 0.25 sigma
/// (5x fewer law evaluations; against 0.05 sigma the maxima differ by < 1e-6 relative: 5.6e-10 on a
/// stiffening law with a knot in tests/response/test_element_maxima, <= 5.5e-7 on the Withnell Bay
/// lines and fenders in `response`). `interval_maxima` false: only the duration maxima are
/// integrated (half the law evaluations), the interval fields are NaN (not computed).
ElementLawMaxima element_law_maxima(const std::function<double(double)>& law, double coordinate_mean_m, double slope_N_m,
                                    const QuantityStatistics& coordinate, const StatisticsOptions& options = {},
                                    bool non_decreasing = false,
                                    MaximaQuadrature quadrature = MaximaQuadrature::composite_legendre,
                                    bool interval_maxima = true);

/// How apply_element_law_maxima evaluates, for callers that run many sea states of one mooring.
struct ElementLawEvaluation {
  /// One per line in the order of `lines`: the lines' laws tabulated (LineLawTable, within 1e-10
  /// MBL of the Newton solution) instead of a Newton iteration per evaluation; nullptr: Newton.
  const std::vector<LineLawTable>* line_laws = nullptr;
  MaximaQuadrature quadrature = MaximaQuadrature::composite_legendre;
  /// false: the 10-minute (interval) maxima of the force are not integrated through the law and
  /// are left NaN in the force's statistics (a caller that writes only the duration maximum, as
  /// the batch: half the law evaluations); the duration maxima are unchanged.
  bool interval_maxima = true;
};

// --- the elements of one equilibrium: their coordinate rows and laws ---------------------------------
// Every command that reports line or fender maxima (response::analyse, the optimiser's evaluator,
// the batch fast path) takes the coordinates and laws from here, so that they judge the same case
// the same way.

/// Rows of the element coordinates per unit ship motion about the CoG, (n_lines + n_fenders) x 6
/// [m/m, m/rad]: each line's fairlead-hook distance (LineState::distance_jacobian), then each
/// fender's deflection (FenderState::deflection_jacobian), dolphins condensed, in the order of
/// `equilibrium.lines` and `equilibrium.fenders` (the element index of the functions below).
/// Appended to the output rows of a transfer computation, their spectra give the coordinate
/// moments that element_law_maxima needs.
Eigen::MatrixXd element_coordinate_rows(const Equilibrium& equilibrium);

/// Element-law maxima of element `element` (lines first, then fenders, as element_coordinate_rows)
/// written into the statistics of its force: the law is `lines[i].tension` (MooringModel::lines(),
/// the lengths the statics used) or `fenders[j].reaction`, the coordinate mean is the
/// equilibrium's distance or deflection plus `coordinate_mean_shift_m` [m] (a linearised mean
/// drift offset; 0 when the statics carry it), the slope of the control variate the
/// equilibrium's (tangent or equivalent) stiffness [N/m], the coordinate's statistics those of
/// `coordinate_moments` (combined wave + low frequency, [m^2 (rad/s)^k]). Sets
/// force.mean_max_interval, std_max_interval, max_duration and max_duration_exact as deviations
/// from force.mean [N] (the force mean the caller reports); the force's std, Tz and form stay
/// those of the linearisation. Returns the coordinate's statistics (its max_duration is the 3-hour
/// maximum of the deflection above its mean). Lines, and fenders whose reaction table never falls,
/// are non-decreasing laws (element_law_maxima's coarser panels); a buckling fender keeps the
/// running maximum. `evaluation`: how the integrals are evaluated (defaults: the Newton law, the
/// composite rule). ModelError for an element index out of range.
QuantityStatistics apply_element_law_maxima(const std::vector<MooringLine>& lines, const std::vector<Fender>& fenders,
                                            const Equilibrium& equilibrium, std::size_t element,
                                            const statistics::SpectralMoments& coordinate_moments,
                                            const StatisticsOptions& options, QuantityStatistics& force,
                                            double coordinate_mean_shift_m = 0.0,
                                            const ElementLawEvaluation& evaluation = {});

}  // namespace moorspec::response
