// Stiffness sweeps (report figure 8.5): yaw, sway, manifold and line-force maxima and the natural
// periods against the yaw stiffness k66, a line group's stiffness scale or its pretension, so that
// the resonance of a moored mode with the swell peak shows.
//
// "k66" changes only the (yaw, yaw) entry of the condensed mooring stiffness of the design's
// equilibrium (the other entries, the static tensions and the tension Jacobians stay): the
// single-degree-of-freedom reading of figure 8.5's abscissa. Group variables rebuild the design
// (design_optimiser's apply_design_point), so everything follows physically.
#pragma once

#include <string>
#include <vector>

#include "moorspec/response/berth_case.hpp"
#include "moorspec/optimise/spectral_evaluator.hpp"

namespace moorspec::optimise {

struct SweepPoint {
  double value = 0;                 ///< the varied quantity (GN m/rad for k66, t, or the scale)
  std::string failure;              ///< non-empty: the design at this value cannot be solved (why)
  double k66_GN_m_rad = 0;
  Vec6 natural_periods_s = Vec6::Zero();
  Vec6 damping_ratio = Vec6::Zero();
  double yaw_significant_deg = 0, yaw_max_3h_deg = 0;
  double sway_significant_m = 0, sway_max_3h_m = 0;      ///< CoG
  double manifold_surge_max_3h_m = 0, manifold_sway_max_3h_m = 0;
  std::vector<double> line_max_3h_t;                     ///< per line, dynamic part
  std::vector<double> line_total_max_3h_t;               ///< per line, mean + dynamic
  double breast_max_3h_t = 0;                            ///< worst line whose group contains "breast"
};

struct SweepResult {
  std::string vary, unit;
  std::vector<SweepPoint> points;
  std::vector<int> line_ids;
  std::vector<std::string> line_groups;
  int yaw_peak = -1, sway_peak = -1, breast_peak = -1;  ///< indices of the maxima
  double sea_peak_period_s = 0;                          ///< spectral peak of the (first) sea state
  /// Line and fender maxima of the evaluator (EvaluatorOptions::linearisation.maxima, docs/linearisation.md §8).
  response::ElementMaxima maxima = response::ElementMaxima::element_law;
  /// Linearisation of the lines and fenders (EvaluatorOptions::linearisation.method).
  response::MooringLinearisation linearisation = response::MooringLinearisation::tangent;
  int linearisation_not_converged = 0;  ///< points whose equivalent linearisation stopped unconverged
  std::vector<std::string> notes;
};

/// Runs `steps` evaluations from `from` to `to` (inclusive, uniform) of `vary`: "k66" [GN m/rad],
/// "group:NAME.stiffness_scale", "group:NAME.pretension" (= pretension_t [t]),
/// "group:NAME.pretension_t", "group:NAME.pretension_scale", "group:NAME.tail_length_m". Statistics
/// are those of the evaluator's first sea state. A value whose design cannot be solved (e.g. lines
/// too stiff to take their pretension) is kept as a failed point with the reason. InputError for an unknown variable or group, a
/// step count below 2 or a non-finite range, and for "k66" with the equivalent linearisation (k66 is
/// set directly; the equivalent stiffness comes from the element laws).
SweepResult run_sweep(const response::BerthCase& berth, const SpectralEvaluator& evaluator, const std::string& vary, double from,
                      double to, int steps);

/// The `sweep --json` object: the case, the sea state, and per point the value, k66, natural periods,
/// damping ratios and the maxima (or the point's failure), the peaks, notes and the case warnings.
nlohmann::json to_json(const SweepResult& r, const response::BerthCase& berth, const waves::DirectionalSeaState& sea);

}  // namespace moorspec::optimise
