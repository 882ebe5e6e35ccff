// moorspec batch DESIGN --cases CASES.(csv|json) [--shard k/N] --out RESULTS.(csv|json): one
// result row per case (a bad row is kept as failed with its reason; the batch never stops).
#include <iostream>

#include "batch_cli_common.hpp"
#include "moorspec/batch/progress.hpp"
#include "registry.hpp"

namespace moorspec::cli {
namespace {

struct BatchArgs : batchcli::RunArgs {
  std::string cases, out;
};

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<BatchArgs>();
  CLI::App* sub = app.add_subcommand("batch", "Many sea states on one berth: one result row per case (CSV or JSON)");
  batchcli::add_run_options(sub, a);
  sub->add_option("--cases", a->cases, "case file: .csv (hindcast) or .json (scatter/cases), docs/batch.md")->required();
  sub->add_option("--criteria", a->criteria, "criteria file (docs/criteria.md): pass/fail per case");
  sub->add_option("--shard", a->shard, "run shard k of N (1-based): cases at positions p with p % N == k - 1");
  sub->add_option("--out", a->out, "result file .csv or .json")->required();
  sub->callback([a] {
    const batch::BatchSession session(batchcli::make_job(*a, a->cases));
    batch::ProgressReporter progress("batch", batch::progress_enabled(a->quiet, a->progress));
    const auto outcomes = session.run([&](std::size_t done, std::size_t total) { progress.update(done, total); });
    progress.finish();
    batch::write_results(a->out, session.runner(), session.context(), outcomes);
    std::size_t failed = 0, passed = 0;
    for (const auto& o : outcomes) {
      if (!o.ok) ++failed;
      else if (o.pass) ++passed;
    }
    std::cout << outcomes.size() << " cases (shard " << a->shard << "), " << failed << " failed";
    if (session.runner().criteria()) std::cout << ", " << passed << " pass every criterion";
    std::cout << "; results in " << a->out << "\n" << batchcli::database_line(session) << "\n";
    if (!a->quiet) batchcli::report_failures("batch", session, outcomes);
  });
});

CommandRegistration reg_merge([](CLI::App& app) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("batch-merge", "Merge the shard result files of one batch (sorted by row; equals the serial run)");
  sub->add_option("shards", *files, "shard result files (all .csv or all .json)")->required();
  sub->add_option("--out", *out, "merged result file")->required();
  sub->callback([files, out] {
    batch::write_text_file(*out, batch::merge_result_files(*files));
    std::cout << "merged " << files->size() << " shard files into " << *out << "\n";
  });
});

}  // namespace
}  // namespace moorspec::cli
