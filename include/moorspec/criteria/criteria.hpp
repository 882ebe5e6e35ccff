// Acceptance criteria of a berth (issue 12): line loads against the MEG4 working load limit,
// fender reactions against their rated reaction, manifold and ship motions against PIANC-style
// limits. Every criterion carries its limit with a unit, its statistic, and the publication and
// clause it comes from: a criterion without a source is bad input (a limit nobody can trace is not
// a criterion).
//
// A case's measures are computed once from the response statistics (`CaseMeasures`), then every
// criterion reads one measure. Statistics (notes/mooring-and-statistics.md §5: PIANC does not say
// which statistic it means, so each criterion states it):
//   - line utilisation [% WLL] = (mean + expected 3-h maximum) / WLL (report eq. 6.4/6.5 for the
//     maximum; WLL of the governing segment, MooringLine::working_load_limit_N);
//   - fender reaction [% rated] = (mean + expected 3-h maximum) / rated reaction;
//   - peak-to-peak motion = 2 x expected 3-h maximum (deviation from the mean);
//   - zero-to-peak motion = expected 3-h maximum (deviation from the mean).
// Criteria file format: docs/criteria.md.
#pragma once

#include <string>
#include <vector>

#include "moorspec/core/json_input.hpp"
#include "moorspec/response/response.hpp"

namespace moorspec::criteria {

/// What a criterion measures (one number per case).
enum class Measure {
  line_utilisation_pct_wll,       ///< worst line: (mean + E max 3 h) / WLL [%]
  line_utilisation_pct_mbl,       ///< worst line: (mean + E max 3 h) / MBL [%]
  fender_reaction_pct_rated,      ///< worst fender: (mean + E max 3 h) / rated reaction [%]
  manifold_surge_peak_to_peak_m,  ///< 2 x E max 3 h of the manifold's x translation [m]
  manifold_sway_zero_to_peak_m,   ///< E max 3 h of the manifold's y translation [m]
  manifold_heave_peak_to_peak_m,  ///< 2 x E max 3 h of the manifold's z translation [m]
  roll_peak_to_peak_deg,          ///< 2 x E max 3 h of roll [deg]
  pitch_peak_to_peak_deg,         ///< 2 x E max 3 h of pitch [deg]
  yaw_peak_to_peak_deg,           ///< 2 x E max 3 h of yaw [deg]
};
constexpr int kMeasureCount = 9;

/// The file spelling of a measure, e.g. "line_utilisation_pct_wll".
const char* to_string(Measure measure);
/// The unit a criterion on this measure must state: "%", "m" or "deg".
const char* unit_of(Measure measure);
/// One line saying which statistic the measure is (printed in reports).
const char* statistic_of(Measure measure);
/// Parses the file spelling; false for an unknown word.
bool parse_measure(const std::string& word, Measure* measure);

/// One acceptance criterion: measure <= limit.
struct Criterion {
  std::string id;          ///< unique within its set, e.g. "lines-meg4"
  Measure measure = Measure::line_utilisation_pct_wll;
  double limit = 0.0;      ///< in `unit`
  std::string unit;        ///< equals unit_of(measure)
  std::string source;      ///< publication (required, non-empty)
  std::string clause;      ///< table, section or clause in it (required, non-empty)
  std::string note;        ///< e.g. "unconfirmed: check the standard"
};

struct CriteriaSet {
  std::string name;
  std::string file;        ///< where it was read from
  std::vector<Criterion> criteria;
};

/// Reads a criteria file (docs/criteria.md). InputError naming the file, JSON path and rule for a
/// missing source or clause, a unit that does not match the measure, an unknown measure, a
/// non-finite or non-positive limit, duplicate ids, unknown keys.
CriteriaSet read_criteria_file(const std::string& path);
CriteriaSet read_criteria(const JsonView& view);

/// The measures of one case [units of unit_of()], plus per line and per fender values for tables.
struct CaseMeasures {
  std::vector<double> value = std::vector<double>(kMeasureCount, 0.0);
  std::vector<double> line_utilisation_pct_wll;  ///< per line (design order)
  std::vector<double> line_wll_N;                ///< per line [N]
  std::vector<double> fender_reaction_pct_rated; ///< per fender (design order)
  std::vector<double> fender_max_reaction_N;     ///< mean + E max 3 h [N]
  int worst_line = -1;    ///< index in the design's lines (-1 without lines)
  int worst_fender = -1;  ///< index in the design's fenders
  double at(Measure m) const { return value[static_cast<int>(m)]; }
};

/// Per quantity of `standard_quantities` (same order): the static mean and the expected 3-h
/// maximum deviation [SI unit of the quantity]. The batch fills this without ResponseResult.
struct QuantityExtreme {
  double mean = 0.0;
  double max_3h = 0.0;
};

/// Measures from the quantities and their extremes (same order as `quantities`). Lines read the
/// design's WLL (MooringLine::working_load_limit_N) and MBL; fenders the rated reaction x units.
CaseMeasures case_measures(const Design& design, const std::vector<response::Quantity>& quantities,
                           const std::vector<QuantityExtreme>& extremes);
/// Same from a full response analysis (combined WF + LF statistics).
CaseMeasures case_measures(const Design& design, const response::ResponseResult& result);

struct CriterionResult {
  double value = 0.0;  ///< the measure [criterion unit]
  bool pass = true;    ///< value <= limit
};

/// Evaluates every criterion of the set: results in the set's order.
std::vector<CriterionResult> evaluate(const CriteriaSet& set, const CaseMeasures& measures);

}  // namespace moorspec::criteria
