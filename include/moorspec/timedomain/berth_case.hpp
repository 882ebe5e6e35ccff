// The set-up every berth-case command repeats (`response` did it inline in its CLI file): read
// the design, set the line lengths from the pretension targets, take the loading condition and
// the berth depth at the water level, and choose the hydro database for that draft and depth.
// `simulate` and `compare` use it; `response` could (left to the foundations' case layer).
#pragma once

#include <string>
#include <vector>

#include "moorspec/mooring/design.hpp"
#include "moorspec/mooring/statics.hpp"
#include "moorspec/response/response.hpp"

namespace moorspec::timedomain {

struct BerthCase {
  Design design;                       ///< line lengths set from the pretension targets
  BerthCondition condition;
  LoadingCondition loading;
  double water_depth_m = 0;            ///< water level - bed level [m]
  response::DatabaseChoice database;
  /// "hydro database used: ...", the database choice's and the pretension's warnings, in the
  /// wording of `response`.
  std::vector<std::string> warnings;
};

/// InputError for a bad design file or database path (from the readers), as `response`.
BerthCase load_berth_case(const std::string& design_path, const std::string& hydro_stem_or_directory,
                          double water_level_m, double loading_pct);

}  // namespace moorspec::timedomain
