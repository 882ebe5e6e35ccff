// The OCIMF standard environment check of a berth: static equilibrium under a 60 kn wind from
// every direction together with each standard current case, the worst line utilisation against
// the MEG4 working load limits and the fender loads per case (docs/wind-current.md).
//
// Standard environmental criteria (OCIMF Mooring Equipment Guidelines, 2nd ed. 1997, para 2.2, as
// summarised by INTERTANKO, "Explanation of OCIMF mooring guidelines", 2000): 60 knots wind from any
// direction simultaneously with either 3 knots current at 0 or 180 deg, or 2 knots current at 10 or
// 170 deg, or 0.75 knots current from the direction of maximum current loading. Angles there are
// measured from the bow (0 = from ahead); here they are converted to moorspec's alpha (direction
// the flow goes to, 0 = from astern): alpha = 180 - theta, both sides of the ship.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "moorspec/environment/coefficients.hpp"
#include "moorspec/environment/loads.hpp"
#include "moorspec/mooring/statics.hpp"

namespace moorspec::environment {

struct OcimfCurrentCase {
  std::string name;        ///< e.g. "3 kn from ahead"
  double speed_m_s = 0;
  double alpha_deg = 0;    ///< direction the current flows to (moorspec convention)
};

struct OcimfOptions {
  double wind_speed_kn = 60.0;   ///< at the 10 m reference height of the coefficients
  double wind_step_deg = 15.0;   ///< wind directions 0, step, ..., < 360
  /// Current cases; empty: the standard ones (3 kn 0/180, 2 kn 10/170 both sides, 0.75 kn at the
  /// angle of the largest |sway force| on either side).
  std::vector<OcimfCurrentCase> current_cases;
  StaticOptions statics;
};

struct OcimfCase {
  double wind_alpha_deg = 0;        ///< direction the wind blows to
  std::string current;              ///< current case name
  double current_alpha_deg = 0;
  Vec6 load = Vec6::Zero();         ///< wind + current about the CoG [N, N m]
  bool converged = false;
  std::string failure;              ///< why there is no equilibrium (e.g. lines cannot hold)
  Vec6 displacement = Vec6::Zero();
  int worst_line_id = 0;
  double worst_line_tension_N = 0, worst_line_wll_pct = 0, worst_line_mbl_pct = 0;
  std::vector<double> fender_force_N;
  std::string worst_fender;
  double worst_fender_force_N = 0, worst_fender_rated_pct = 0;
  bool passes = false;              ///< converged, every line <= 100 % WLL and fender <= 100 % rated
};

struct OcimfCriterion {
  std::string name, limit, source;
};

struct OcimfResult {
  std::vector<OcimfCase> cases;
  std::vector<OcimfCriterion> criteria;
  std::vector<std::string> fender_ids;
  std::string wind_source, current_source;
  double water_depth_m = 0;
  std::size_t worst_case = 0;  ///< index of the largest line utilisation (non-converged counts worst)
  bool passes = false;
};

/// The standard current cases for a current coefficient table (0.75 kn direction from its
/// largest |F2|, scanned per degree).
std::vector<OcimfCurrentCase> standard_current_cases(const CoefficientTable& current, const ShipLoadGeometry& ship);

/// Runs the check. `design` must have its line lengths set (set_lengths_from_pretension).
OcimfResult ocimf_check(const Design& design, const BerthCondition& condition, const CoefficientTable& wind,
                        const CoefficientTable& current, const OcimfOptions& options = {});

/// The results part of the `ocimf --json` object (units in the keys): water depth, wind speed,
/// coefficient sources, the direction convention, the criteria with sources, every case, the
/// worst case, and whether the berth passes. The caller adds the design, condition and warnings.
nlohmann::json to_json(const OcimfResult& r, const OcimfOptions& options);

/// The `ocimf` text table: criteria, one row per case, the worst case.
std::string full_report(const OcimfResult& r);

}  // namespace moorspec::environment
