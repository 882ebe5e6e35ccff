// Batch result files (CSV or JSON, one row per case, failed cases with their reason) and the merge
// of shard files. Columns and keys: docs/batch.md. Numbers are printed with 9 significant digits
// in CSV and as shortest round-trip doubles in JSON, so a run does not depend on the thread
// count, the shard split or the MPI rank count: merged shards are byte-identical to a serial run.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "moorspec/batch/batch.hpp"

namespace moorspec::batch {

/// Where the results came from (for the file header).
struct ResultContext {
  std::string design_file;
  std::string cases_file;
  Shard shard;
  Diagnostics warnings;  ///< the session's: pretension, the database found
};

/// The berth conditions of a run: water level, loading, line tending, database, the set-up
/// failure of a condition ("error", its cases fail with it) and its warnings.
nlohmann::json conditions_json(const BatchRunner& runner);

/// The CSV text: a header line, then one line per outcome (in the given order).
std::string results_csv(const BatchRunner& runner, const std::vector<CaseOutcome>& outcomes);
/// The JSON document (kind "batch"): context, model, criteria with sources, lines with their WLL
/// and its source, conditions, one object per case, summary counts.
nlohmann::json results_json(const BatchRunner& runner, const ResultContext& context,
                            const std::vector<CaseOutcome>& outcomes);
/// One case as it appears in results_json()["cases"] (for the MPI gather).
nlohmann::json case_json(const BatchRunner& runner, const CaseOutcome& outcome);
/// One case as a CSV line without the newline.
std::string case_csv(const BatchRunner& runner, const CaseOutcome& outcome);

/// Writes `text` to `path` (InputError naming it when it cannot be written).
void write_text_file(const std::string& path, const std::string& text);
/// Writes results as CSV or JSON by the extension of `path` (.csv or .json; InputError otherwise).
void write_results(const std::string& path, const BatchRunner& runner, const ResultContext& context,
                   const std::vector<CaseOutcome>& outcomes);
/// JSON text as written by write_results (indent 1, trailing newline).
std::string json_text(const nlohmann::json& document);

/// Merges shard result files (all CSV or all JSON, same header/design/model) into one sorted by
/// row. JSON shards must be k/N for every k of one N exactly once; the merged file says 1/1. The
/// result equals the serial run's file byte for byte. InputError for mismatched or missing shards.
std::string merge_result_files(const std::vector<std::string>& paths);
/// Same on texts already in memory: (name for messages, text) pairs, names ending .csv or .json.
std::string merge_result_texts(const std::vector<std::pair<std::string, std::string>>& named_texts);

/// Recomputes the summary counts of a batch JSON document from its cases.
void update_summary(nlohmann::json& document);

}  // namespace moorspec::batch
