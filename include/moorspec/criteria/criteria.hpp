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
//   - zero-to-peak motion = expected 3-h maximum (deviation from the mean);
//   - a named point's translation (point_translation_m: the manifold or any ship.points entry,
//     component x, y, z or horizontal, statistic peak_to_peak or zero_to_peak). Horizontal is the
//     resultant sqrt(x^2 + y^2), whose maximum is not that of either axis: the criterion reads an
//     upper bound of its expected 3-h maximum (PointMeasure::horizontal_bound_m).
// Criteria file format: docs/criteria.md.
#pragma once

#include <map>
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
  point_translation_m,            ///< a named point's translation: component and statistic in the criterion [m]
};
constexpr int kMeasureCount = 10;

/// Which translation of a point a point_translation_m criterion reads (ship axes).
enum class PointComponent { x, y, z, horizontal };
/// Which statistic (both deviations from the mean): 2 x or 1 x the expected 3-h maximum.
enum class PointStatistic { peak_to_peak, zero_to_peak };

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
  /// point_translation_m only: the point ("manifold" or a ship.points name), its component and
  /// statistic (horizontal: zero_to_peak only, a radius).
  std::string point;
  PointComponent component = PointComponent::x;
  PointStatistic statistic = PointStatistic::zero_to_peak;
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

/// Translation extremes of one named point over the duration (deviations from the mean) [m].
///
/// Horizontal resultant r(t) = sqrt(x^2 + y^2): its expected maximum is bracketed, not computed
/// (response::horizontal_maximum_bounds).
struct PointMeasure {
  double max_3h_m[3] = {0, 0, 0};  ///< expected maximum of x, y, z (eq. 6.4/6.5, as the quantity)
  double horizontal_lower_m = 0;   ///< max(E max x, E max y): a lower bound of E max r
  double horizontal_bound_m = 0;   ///< sqrt(E[X^2] + E[Y^2]): an upper bound of E max r
};

/// The measures of one case [units of unit_of()], plus per line and per fender values for tables.
struct CaseMeasures {
  std::vector<double> value = std::vector<double>(kMeasureCount, 0.0);
  std::vector<double> line_utilisation_pct_wll;  ///< per line (design order)
  std::vector<double> line_wll_N;                ///< per line [N]
  std::vector<double> fender_reaction_pct_rated; ///< per fender (design order)
  std::vector<double> fender_max_reaction_N;     ///< mean + E max 3 h [N]
  int worst_line = -1;    ///< index in the design's lines (-1 without lines)
  int worst_fender = -1;  ///< index in the design's fenders
  /// Per named point (the quantities' points: the manifold and ship.points), by name.
  std::map<std::string, PointMeasure> points;
  /// The case-wide measures (not point_translation_m, which needs its criterion: value_of).
  double at(Measure m) const { return value[static_cast<int>(m)]; }
};

/// Per quantity of `standard_quantities` (same order): the static mean and the expected 3-h
/// maximum deviation [SI unit of the quantity]. The batch fills this without ResponseResult.
struct QuantityExtreme {
  double mean = 0.0;
  double max_3h = 0.0;
  double std = 0.0;              ///< sigma of the dynamic part (points: the horizontal bound)
  double tz_s = 0.0;             ///< zero-crossing period [s] (points: the horizontal bound)
  double duration_s = 10800.0;   ///< duration of max_3h [s]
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

/// The value of one criterion's measure in a case [criterion unit]. A point_translation_m criterion
/// on a point the case does not have is an InputError naming `file`, /criteria/INDEX/point and the
/// case's point names.
double value_of(const Criterion& criterion, const CaseMeasures& measures, const std::string& file, std::size_t index);

/// InputError (as value_of) when a point_translation_m criterion names a point that is neither
/// "manifold" nor one of the design's ship.points: call it where the design is known, before a run.
void check_points(const CriteriaSet& set, const Design& design);

/// Evaluates every criterion of the set: results in the set's order.
std::vector<CriterionResult> evaluate(const CriteriaSet& set, const CaseMeasures& measures);

}  // namespace moorspec::criteria
