// Operability of a berth over a hindcast or a scatter table (issue 12): the share of time (or of
// probability) in which a criterion is exceeded, per criterion and overall (any criterion), per
// direction sector and per month where the input has months.
//
//     downtime_i = sum_{cases exceeding i} weight / sum_{analysed cases} weight  [%]
//
// Weights are hours (a hindcast row is one hour unless it says otherwise) or probabilities (a
// scatter cell). Failed cases are left out of both sums and counted apart (their weight too), so
// the downtime is that of the analysed time; the result says how much was left out. No
// persistence (length of windows) analysis yet.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "moorspec/batch/batch.hpp"

namespace moorspec::batch {

struct OperabilityOptions {
  int direction_sectors = 12;  ///< sectors of 360/n deg centred on 0 deg (stern-on), [1, 360]
};

struct DowntimeRow {
  std::string label;                 ///< "all", "sector 180 deg", "month 3"
  double weight = 0.0;               ///< analysed weight in this group
  std::size_t cases = 0;             ///< analysed cases in this group
  std::vector<double> downtime_pct;  ///< per criterion
  double overall_pct = 0.0;          ///< any criterion exceeded
};

struct Operability {
  std::vector<std::string> criterion_ids;
  DowntimeRow total;
  std::vector<DowntimeRow> sectors;  ///< every sector (empty groups have weight 0)
  std::vector<double> sector_centre_deg;
  std::vector<DowntimeRow> months;   ///< 12 rows when the input has months, else empty
  std::size_t failed_cases = 0;
  double failed_weight = 0.0;
  std::vector<std::string> failed_reasons;  ///< the first 20
  double worst_line_pct_wll = 0.0;   ///< over the analysed cases
  int worst_line_row = 0;            ///< its row in the input
};

/// Downtime from batch outcomes (criteria must have been evaluated). ModelError without criteria.
Operability operability(const BatchRunner& runner, const std::vector<CaseOutcome>& outcomes,
                        const OperabilityOptions& options = {});

/// The JSON document (kind "operability") with the criteria and their sources.
nlohmann::json operability_json(const BatchRunner& runner, const Operability& result, const std::string& design_file,
                                const std::string& input_file,
                                const Diagnostics& warnings = {});

}  // namespace moorspec::batch
