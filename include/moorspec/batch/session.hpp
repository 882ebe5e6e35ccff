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
  BatchOptions options;        ///< options.hydro must be set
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
  ResultContext context() const { return {job_.design_file, job_.cases_file, job_.shard}; }
  const Diagnostics& warnings() const { return warnings_; }  ///< the pretension's

 private:
  void start();
  BatchJob job_;
  Design design_;
  std::optional<criteria::CriteriaSet> criteria_;
  std::vector<SeaCase> cases_;
  std::unique_ptr<BatchRunner> runner_;
  Diagnostics warnings_;
};

}  // namespace moorspec::batch
