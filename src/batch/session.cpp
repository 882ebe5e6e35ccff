// A batch job from files (see session.hpp).
#include "moorspec/batch/session.hpp"

#include "moorspec/core/diagnostics.hpp"
#include "moorspec/response/berth_case.hpp"

namespace moorspec::batch {

Design load_prepared_design(const std::string& path, Diagnostics* warnings) {
  Design design = load_design(path);
  const PretensionResult pre = set_lengths_from_pretension(design);
  if (warnings) append(*warnings, pre.warnings, "pretension: ");
  return design;
}

BatchSession::BatchSession(const BatchJob& job) : job_(job) {
  if (job_.cases_file.empty()) throw InputError("<command line>", "--cases", "a case file (.csv or .json) is required");
  cases_ = read_cases_file(job_.cases_file);
  start();
}

BatchSession::BatchSession(const BatchJob& job, std::vector<SeaCase> cases) : job_(job), cases_(std::move(cases)) { start(); }

void BatchSession::start() {
  design_ = load_prepared_design(job_.design_file, &warnings_);
  // The database: the search path of every command (response/berth_case.hpp) when none is given.
  if (job_.options.hydro.empty()) {
    std::string found_by;
    job_.options.hydro = response::default_hydro_path(job_.design_file, design_.hydro_path, &found_by);
    if (job_.options.hydro.empty())
      throw InputError("<command line>", "--hydro",
                       "no hydro database found: give --hydro STEM|DIR, set MOORSPEC_HYDRO, add \"hydro\" to the "
                       "design file, or install one in <prefix>/share/moorspec/hydro");
    hydro_found_by_ = found_by;
  } else {
    hydro_found_by_ = "--hydro";
  }
  warnings_.push_back(note("hydro_database_used", "database",
                           "hydro database: " + job_.options.hydro + " (found by " + hydro_found_by_ + ")"));
  if (!job_.criteria_file.empty()) {
    criteria_ = criteria::read_criteria_file(job_.criteria_file);
    criteria::check_points(*criteria_, design_);  // a point the design lacks: before any case runs
  }
  runner_ = std::make_unique<BatchRunner>(design_, job_.options, criteria_ ? &*criteria_ : nullptr);
  std::vector<SeaCase> mine;
  for (std::size_t i = 0; i < cases_.size(); ++i)
    if (job_.shard.contains(i)) mine.push_back(cases_[i]);
  runner_->prepare(mine);
}

std::vector<CaseOutcome> BatchSession::run(const ProgressCallback& progress) const {
  return runner_->run(cases_, job_.shard, progress);
}

}  // namespace moorspec::batch
