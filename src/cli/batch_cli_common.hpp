// Options shared by `moorspec batch`, `moorspec operability` and `moorspec report --design`:
// the database (the search path of every command), line tending, the fast/full path, threads,
// progress.
#pragma once

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>

#include "case_args.hpp"
#include "moorspec/batch/session.hpp"
#include "case_request.hpp"

namespace moorspec::cli::batchcli {

struct RunArgs {
  std::string design, hydro, criteria, shard = "1/1";
  int threads = 1;
  bool full = false, quiet = false, progress = false, no_drift = false, force_hydro = false;
  std::string tending;  ///< held | retensioned; empty: held
  double omega_step_rad_s = 0.01;
  std::string linearisation, maxima;  ///< case_args.hpp; empty: response's default (linearisation: --full only)
};

inline void add_run_options(CLI::App* sub, const std::shared_ptr<RunArgs>& a) {
  sub->add_option("design", a->design, "berth design file (JSON)")->required();
  sub->add_option("--hydro", a->hydro, kHydroHelp);
  sub->add_flag("--force-hydro", a->force_hydro, kForceHydroHelp);
  sub->add_option("--tending", a->tending,
                  "held | retensioned: the lines keep the lengths set at the design's pretension_reference in every "
                  "condition (default) or are re-tensioned to their pretensions at each case's water level and loading");
  sub->add_option("--threads", a->threads, "worker threads (default 1)");
  sub->add_option("--omega-step", a->omega_step_rad_s, "fast path: uniform frequency step [rad/s] (default 0.01)");
  sub->add_flag("--full", a->full, "run the full response per case (slow drift included; about 1000x slower)");
  sub->add_flag("--no-drift", a->no_drift, "fast path: wave-frequency response only (no mean or slow drift)");
  sub->add_option("--linearisation", a->linearisation,
                  "with --full: tangent | equivalent stiffness of the lines and fenders (docs/linearisation.md)");
  sub->add_option("--maxima", a->maxima,
                  "element-law (default, as `response`) | gaussian-force: maxima of the line and fender forces through "
                  "their laws or of the linearised force taken Gaussian (fast and full path; docs/linearisation.md §8)");
  sub->add_flag("--quiet", a->quiet, "no progress on stderr");
  sub->add_flag("--progress", a->progress, "progress on stderr even when it is not a terminal");
}

inline batch::BatchJob make_job(const RunArgs& a, const std::string& cases_file) {
  batch::BatchJob job;
  job.design_file = a.design;
  job.cases_file = cases_file;
  job.criteria_file = a.criteria;
  job.shard = batch::parse_shard(a.shard);
  job.options.hydro = a.hydro;  // empty: the search path (BatchJob::options)
  job.options.match.force = a.force_hydro;
  if (a.tending == "retensioned") job.options.tending = response::LineTending::retensioned;
  else if (!a.tending.empty() && a.tending != "held")
    throw InputError("<command line>", "--tending", "expected held or retensioned, got \"" + a.tending + "\"");
  job.options.threads = a.threads;
  job.options.full_response = a.full;
  job.options.slow_drift = !a.no_drift;
  job.options.omega_step_rad_s = a.omega_step_rad_s;
  // The fast path reuses one linear system per condition: the sea-dependent equivalent
  // stiffness is an option of the full path only; the maxima are chosen on both paths.
  CaseArgs lin;  // defaults: those of `response`
  if (!a.linearisation.empty()) lin.linearisation = a.linearisation;
  if (!a.maxima.empty()) lin.maxima = a.maxima;
  check_linearisation_options(lin);
  if (!a.full && !a.linearisation.empty())
    throw InputError("<command line>", "--linearisation",
                     "needs --full (the fast path keeps one tangent system per condition)");
  set_linearisation_options(lin, job.options.response.linearisation);
  return job;
}

/// "hydro database: PATH (found by ...)" (the line the text outputs end with).
inline std::string database_line(const batch::BatchSession& session) {
  return "hydro database: " + session.hydro() + " (found by " + session.hydro_found_by() + ")";
}

/// On stderr: each condition that could not be set up (once: its cases fail with it), then the
/// other failed cases (the first 20, then a count).
inline void report_failures(const char* command, const batch::BatchSession& session,
                            const std::vector<batch::CaseOutcome>& outcomes) {
  const batch::BatchRunner& runner = session.runner();
  for (const batch::ConditionModel* m : runner.conditions())
    if (!m->error.empty()) std::cerr << "moorspec " << command << ": every case of this condition fails: " << m->error << "\n";
  std::size_t shown = 0, more = 0;
  for (const auto& o : outcomes) {
    // A readable row was prepared: its condition says whether that is why it failed.
    if (o.ok || (o.input.error.empty() && !runner.condition(o.input).error.empty())) continue;
    if (shown < 20) {
      std::cerr << "moorspec " << command << ": failed case: " << o.reason << "\n";
      ++shown;
    } else {
      ++more;
    }
  }
  if (more > 0) std::cerr << "moorspec " << command << ": ... and " << more << " more failed cases (reasons in the result file)\n";
}

}  // namespace moorspec::cli::batchcli
