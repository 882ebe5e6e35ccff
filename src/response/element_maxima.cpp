#include "moorspec/response/element_maxima.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "moorspec/core/option_check.hpp"
#include "moorspec/mooring/gaussian_linearisation.hpp"
#include "moorspec/statistics/maximum_quadrature.hpp"

namespace moorspec::response {

namespace {

/// Moments of the remainder D(A) = G(A) - F(x0) - k A over the eq. 6.3 distribution of A
/// (largest of N Rayleigh amplitudes of std sigma): F(a) = exp(-N exp(-a^2 / (2 sigma^2))),
/// density f(a) = F(a) N exp(-a^2 / (2 sigma^2)) a / sigma^2 on a > 0, an atom exp(-N) at a = 0
/// (where D = 0, so it adds nothing).
struct RemainderMoments {
  double mean_d = 0, mean_d2 = 0, mean_a = 0, mean_ad = 0;
};

// Panel widths [sigma]: 0.05 resolves the running maximum of a non-monotone law (node spacing <=
// 0.007 sigma); a non-decreasing law needs no running maximum, only the smooth integrand.
constexpr double kPanelSigma = 0.05;
constexpr double kPanelNonDecreasingSigma = 0.25;

/// The remainder moments for `count` cycle counts at once (the interval's N and the duration's):
/// one node set (panels <= 0.05 sigma up to 1 - F(a) ~ e^-40 for the largest count), so the law
/// and the running maximum are evaluated once per node for all of them.
template <int count>
void remainder_moments(const std::function<double(double)>& law, double x0, double slope, double sigma, double panel_sigma,
                       const double (&n_cycles)[count], RemainderMoments (&m)[count], double tail_exponent = 40.0) {
  const double f0 = law(x0);
  double n_max = n_cycles[0];
  for (double n : n_cycles) n_max = std::max(n_max, n);
  const double a_hi = sigma * std::sqrt(2.0 * (std::log(n_max) + tail_exponent));  // 1 - F(a_hi) ~ e^-tail
  const int panels = static_cast<int>(std::ceil(a_hi / (panel_sigma * sigma)));
  const double h = a_hi / panels;
  // The 8 Gauss-Legendre nodes of a panel in ascending order (offsets from the centre in h/2).
  double offsets[8], weights[8];
  for (int i = 0; i < 4; ++i) {
    offsets[3 - i] = -detail::kGl8Nodes[i];
    weights[3 - i] = detail::kGl8Weights[i];
    offsets[4 + i] = detail::kGl8Nodes[i];
    weights[4 + i] = detail::kGl8Weights[i];
  }
  double running_max = f0;  // G(a) = max over [0, a] of F(x0 + s), nodes ascending
  for (int p = 0; p < panels; ++p) {
    const double c = (p + 0.5) * h;
    for (int i = 0; i < 8; ++i) {
      const double a = c + 0.5 * h * offsets[i];
      const double e = std::exp(-0.5 * a * a / (sigma * sigma));
      running_max = std::max(running_max, law(x0 + a));
      const double d = running_max - f0 - slope * a;
      for (int k = 0; k < count; ++k) {
        const double density = std::exp(-n_cycles[k] * e) * n_cycles[k] * e * a / (sigma * sigma);
        const double w = 0.5 * h * weights[i] * density;
        m[k].mean_d += w * d;
        m[k].mean_d2 += w * d * d;
        m[k].mean_a += w * a;
        m[k].mean_ad += w * a * d;
      }
    }
  }
}

// The Gauss rule in the Gumbel variable t = ln(N exp(-a^2 / (2 sigma^2))) (statistics/
// maximum_quadrature.hpp): the same nodes for every N and sigma, no exponentials per node, and
// kGumbelRulePoints law evaluations per cycle count instead of ~300. It needs a smooth integrand:
// a law that never falls and N >= kGumbelMinCycles (below, the square-root point a = 0 of the
// integrand in t falls among the nodes). Its accuracy on laws with knots: element_maxima.hpp.
constexpr int kGumbelRulePoints = 32;
constexpr double kGumbelDropWeight = 1e-22;  // nodes beyond a ~ 11 sigma contribute nothing
constexpr double kGumbelMinCycles = 30.0;     // e^-30 ~ 9e-14
// gumbel_rule below kGumbelMinCycles: the interval's integral on coarser panels with a shorter
// tail (screening accuracy, measured in tests/response/test_element_maxima.cpp).
constexpr double kPanelScreeningSigma = 0.5;
constexpr double kScreeningTailExponent = 30.0;

const statistics::GumbelMinimumRule& gumbel_rule() {
  static const statistics::GumbelMinimumRule rule = statistics::gumbel_minimum_rule(kGumbelRulePoints, kGumbelDropWeight);
  return rule;
}

/// The remainder moments by the Gumbel rule, one node set per cycle count (nodes ascending in a,
/// so a line's Newton iteration starts from the previous node's tension).
template <int count>
void remainder_moments_gumbel(const std::function<double(double)>& law, double x0, double slope, double sigma,
                              const double (&n_cycles)[count], RemainderMoments (&m)[count]) {
  const statistics::GumbelMinimumRule& rule = gumbel_rule();
  const double f0 = law(x0);
  for (int k = 0; k < count; ++k) {
    const double log_n = std::log(n_cycles[k]);
    for (std::size_t i = rule.t.size(); i-- > 0;) {
      const double a = statistics::maximum_at_node(rule, i, sigma, log_n);
      if (a == 0.0) continue;  // the atom at a = 0: D = 0 there
      const double d = law(x0 + a) - f0 - slope * a;
      const double w = rule.weight[i];
      m[k].mean_d += w * d;
      m[k].mean_d2 += w * d * d;
      m[k].mean_a += w * a;
      m[k].mean_ad += w * a * d;
    }
  }
}

}  // namespace

ElementLawMaxima element_law_maxima(const std::function<double(double)>& law, double x0, double slope,
                                    const QuantityStatistics& x, const StatisticsOptions& o, bool non_decreasing,
                                    MaximaQuadrature quadrature, bool interval_maxima) {
  require_valid(o, "response::element_law_maxima options");
  if (!std::isfinite(x0) || !std::isfinite(slope))
    throw ModelError("element_law_maxima: coordinate mean " + std::to_string(x0) + " m and slope " +
                     std::to_string(slope) + " N/m must be finite");
  ElementLawMaxima r;
  const double f0 = law(x0);
  r.mean_max_interval_N = r.max_duration_N = r.max_duration_exact_N = f0;
  if (!(x.std > 0.0)) return r;
  const double n = std::max(2.0, x.cycles_per_interval);  // as quantity_statistics (eq. 6.3 below 2 cycles)
  const double intervals = o.duration_s / o.interval_s;
  // Control variate: the linear part k A carries the Gaussian statistics of x exactly as
  // quantity_statistics gives them; the quadrature carries only the law's departure from it.
  // One interval (N cycles) and the whole duration (duration/interval x N cycles, eq. 6.3 with that N).
  const double cycles[2] = {n, n * intervals};
  RemainderMoments moments[2];
  if (!interval_maxima) {
    // The duration's maxima only (the caller writes no interval statistics): one cycle count.
    const double all_count[1] = {cycles[1]};
    RemainderMoments all_m[1];
    if (quadrature == MaximaQuadrature::gumbel_rule && non_decreasing && all_count[0] >= kGumbelMinCycles)
      remainder_moments_gumbel(law, x0, slope, x.std, all_count, all_m);
    else
      remainder_moments(law, x0, slope, x.std, non_decreasing ? kPanelNonDecreasingSigma : kPanelSigma, all_count, all_m);
    r.mean_max_interval_N = r.std_max_interval_N = std::numeric_limits<double>::quiet_NaN();
    r.max_duration_N = f0 + slope * x.max_duration + all_m[0].mean_d;
    r.max_duration_exact_N = f0 + slope * x.max_duration_exact + all_m[0].mean_d;
    return r;
  }
  if (quadrature == MaximaQuadrature::gumbel_rule && non_decreasing && n >= kGumbelMinCycles) {
    remainder_moments_gumbel(law, x0, slope, x.std, cycles, moments);
  } else if (quadrature == MaximaQuadrature::gumbel_rule && non_decreasing) {
    // Fewer than 30 cycles per interval (a coordinate driven by the slow drift): the duration's
    // 18 N >= 36 cycles by the Gumbel rule, the interval by composite panels of 0.5 sigma to a
    // tail of e^-30 (the screening accuracy of gumbel_rule, element_maxima.hpp).
    const double one_count[1] = {cycles[0]}, all_count[1] = {cycles[1]};
    RemainderMoments one_m[1], all_m[1];
    remainder_moments(law, x0, slope, x.std, kPanelScreeningSigma, one_count, one_m, kScreeningTailExponent);
    remainder_moments_gumbel(law, x0, slope, x.std, all_count, all_m);
    moments[0] = one_m[0];
    moments[1] = all_m[0];
  } else {
    remainder_moments(law, x0, slope, x.std, non_decreasing ? kPanelNonDecreasingSigma : kPanelSigma, cycles, moments);
  }
  const RemainderMoments& one = moments[0];
  const RemainderMoments& all = moments[1];
  r.mean_max_interval_N = f0 + slope * x.mean_max_interval + one.mean_d;
  const double variance = slope * slope * x.std_max_interval * x.std_max_interval +
                          (one.mean_d2 - one.mean_d * one.mean_d) + 2.0 * slope * (one.mean_ad - one.mean_a * one.mean_d);
  r.std_max_interval_N = std::sqrt(std::max(0.0, variance));
  r.max_duration_N = f0 + slope * x.max_duration + all.mean_d;
  r.max_duration_exact_N = f0 + slope * x.max_duration_exact + all.mean_d;
  return r;
}

Eigen::MatrixXd element_coordinate_rows(const Equilibrium& eq) {
  Eigen::MatrixXd rows(static_cast<Eigen::Index>(eq.lines.size() + eq.fenders.size()), 6);
  Eigen::Index row = 0;
  for (const LineState& l : eq.lines) rows.row(row++) = l.distance_jacobian.transpose();
  for (const FenderState& f : eq.fenders) rows.row(row++) = f.deflection_jacobian.transpose();
  return rows;
}

QuantityStatistics apply_element_law_maxima(const std::vector<MooringLine>& lines, const std::vector<Fender>& fenders,
                                            const Equilibrium& eq, std::size_t element,
                                            const statistics::SpectralMoments& moments, const StatisticsOptions& o,
                                            QuantityStatistics& force, double mean_shift_m,
                                            const ElementLawEvaluation& evaluation) {
  const std::vector<LineLawTable>* line_laws = evaluation.line_laws;
  const std::size_t n_lines = eq.lines.size();
  const bool line = element < n_lines;
  if (line ? element >= lines.size() : (element - n_lines >= eq.fenders.size() || element - n_lines >= fenders.size()))
    throw ModelError("apply_element_law_maxima: element " + std::to_string(element) + " is not one of the " +
                     std::to_string(n_lines) + " lines and " + std::to_string(eq.fenders.size()) + " fenders");
  const std::size_t k = line ? element : element - n_lines;
  const double x0 = (line ? eq.lines[k].distance_m : eq.fenders[k].deflection_m) + mean_shift_m;
  const double slope = line ? eq.lines[k].axial_stiffness_N_m : eq.fenders[k].stiffness_N_m;
  const QuantityStatistics xs = quantity_statistics(moments, x0, o);
  // The quadrature sweeps x upwards in small steps: each line tension starts its Newton iteration
  // from the previous one (the same root to 1e-12 of the distance, in fewer iterations). One
  // reference captured, so the std::function keeps it without allocating (batch hot path).
  if (line && line_laws && line_laws->size() != lines.size())
    throw ModelError("apply_element_law_maxima: " + std::to_string(line_laws->size()) + " line laws for " +
                     std::to_string(lines.size()) + " lines");
  struct Law {
    const MooringLine* line;
    const Fender* fender;
    const LineLawTable* table;
    double previous_tension_N;
  } state{line ? &lines[k] : nullptr, line ? nullptr : &fenders[k], line && line_laws ? &(*line_laws)[k] : nullptr, 0.0};
  const auto law = [&state](double x) {
    if (!state.line) return state.fender->reaction(x);
    if (state.table) return state.table->tension(x);
    state.previous_tension_N = state.line->tension_from(x, state.previous_tension_N);
    return state.previous_tension_N;
  };
  // Lines never fall; a fender whose table never falls has a monotone (Fritsch-Carlson) curve; a
  // buckling fender needs the running maximum.
  const bool non_decreasing = line || (fenders[k].type && fenders[k].type->reaction_of_deflection.non_decreasing());
  const ElementLawMaxima m =
      element_law_maxima(law, x0, slope, xs, o, non_decreasing, evaluation.quadrature, evaluation.interval_maxima);
  force.mean_max_interval = m.mean_max_interval_N - force.mean;
  force.std_max_interval = m.std_max_interval_N;
  force.max_duration = m.max_duration_N - force.mean;
  force.max_duration_exact = m.max_duration_exact_N - force.mean;
  return xs;
}

}  // namespace moorspec::response
