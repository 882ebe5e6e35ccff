// One batch job from files (the set-up shared by `moorspec batch`, `operability`, the MPI driver
// and `report --design`): the design with its line lengths from the pretension targets, the
// criteria, the cases, the runner prepared for the cases of one shard.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "moorspec/batch/batch.hpp"
#include "moorspec/batch/results.hpp"

namespace moorspec::batch {

struct BatchJob {
  std::string design_file;
  std::string cases_file;      ///< .csv or .json (may be empty when cases are given directly)
  std::string criteria_file;   ///< optional
  Shard shard;
  /// options.hydro empty: the database search path of every command (MOORSPEC_HYDRO, the design's
  /// "hydro" field, the installed share/moorspec/hydro; response/berth_case.hpp).
  BatchOptions options;
};

/// The design read from `path` with the free segment lengths set from the pretension targets;
/// the pretension warnings go to `warnings` (may be null).
Design load_prepared_design(const std::string& path, Diagnostics* warnings = nullptr);

class BatchSession {
 public:
  /// Reads everything and prepares the conditions of the shard's cases. InputError for files that
  /// cannot be read (bad rows are kept as failed cases).
  explicit BatchSession(const BatchJob& job);
  /// Same with cases given directly (scatter tables built in code, tests).
  BatchSession(const BatchJob& job, std::vector<SeaCase> cases);
  BatchSession(const BatchSession&) = delete;
  BatchSession& operator=(const BatchSession&) = delete;

  std::vector<CaseOutcome> run(const ProgressCallback& progress = {}) const;
  const BatchRunner& runner() const { return *runner_; }
  const std::vector<SeaCase>& cases() const { return cases_; }
  const Design& design() const { return design_; }
  ResultContext context() const { return {job_.design_file, job_.cases_file, job_.shard, warnings_}; }
  const Diagnostics& warnings() const { return warnings_; }  ///< the pretension's and the database found
  /// The database stem or directory used and how it was found ("--hydro", "MOORSPEC_HYDRO", ...).
  const std::string& hydro() const { return job_.options.hydro; }
  const std::string& hydro_found_by() const { return hydro_found_by_; }

 private:
  void start();
  BatchJob job_;
  Design design_;
  std::optional<criteria::CriteriaSet> criteria_;
  std::vector<SeaCase> cases_;
  std::unique_ptr<BatchRunner> runner_;
  Diagnostics warnings_;
  std::string hydro_found_by_;
};

}  // namespace moorspec::batch
