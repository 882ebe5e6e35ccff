// Output of the tide study (Table B.1 method, mooring/statics.hpp): the JSON object and the text
// table of `moorspec tide`, in the library so that batch and validation share them.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "moorspec/mooring/statics.hpp"

namespace moorspec {

/// A tide study with its inputs: outcomes in tide_study order (levels outermost).
struct TideStudyReport {
  std::vector<double> levels_m, loadings_pct;
  std::vector<CaseOutcome<TideRow>> cases;
  Diagnostics warnings;  ///< of the set-up (pretension)
  std::size_t failed_count() const;
};

/// Runs tide_study and keeps the inputs. ModelError (code of the first failure) when every case
/// fails: a study with no result is not a result. A study with some good rows returns normally.
TideStudyReport run_tide_study(const Design& design_with_lengths, const std::vector<double>& levels_m,
                               const std::vector<double>& loadings_pct, const StaticOptions& options = {});

/// {"design", "reference", "line_ids", "table": [{water_level_m, loading_pct, delta_tension_t,
/// delta_tension_kN, displacement, warnings} or {water_level_m, loading_pct, failure}],
/// "failed_cases", "warnings", "diagnostics"}.
nlohmann::json to_json(const Design& design, const TideStudyReport& report);
/// Text table [t] with one line per case; a failed case prints "FAILED" and its message.
std::string full_report(const Design& design, const TideStudyReport& report);

/// The `tide --compare` JSON and text.
nlohmann::json to_json(const Design& design, const std::string& table_path, const TideReferenceTable& table,
                       const TideComparison& comparison);
std::string full_report(const Design& design, const std::string& table_path, const TideComparison& comparison);

}  // namespace moorspec
