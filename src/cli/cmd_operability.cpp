// moorspec operability DESIGN --scatter TABLE.json | --hindcast SERIES.csv --criteria CRIT.json:
// downtime per criterion and overall, per direction sector and month.
#include <iomanip>
#include <iostream>

#include "batch_cli_common.hpp"
#include "common.hpp"
#include "moorspec/batch/operability.hpp"
#include "moorspec/batch/progress.hpp"
#include "registry.hpp"

namespace moorspec::cli {
namespace {

struct OperabilityArgs : batchcli::RunArgs {
  std::string scatter, hindcast, out;
  int sectors = 12;
  bool json = false;
};

void print_table(const batch::Operability& r) {
  std::cout << "downtime [%]          analysed";
  for (const auto& id : r.criterion_ids) std::cout << std::setw(22) << id;
  std::cout << std::setw(10) << "overall\n";
  auto row = [&](const batch::DowntimeRow& d) {
    if (d.cases == 0) return;
    std::cout << "  " << std::left << std::setw(18) << d.label << std::right << std::setw(8) << d.cases;
    for (double v : d.downtime_pct) std::cout << std::setw(22) << fixed(v, 2);
    std::cout << std::setw(9) << fixed(d.overall_pct, 2) << "\n";
  };
  row(r.total);
  for (const auto& s : r.sectors) row(s);
  for (const auto& m : r.months) row(m);
  if (r.failed_cases) std::cout << "  " << r.failed_cases << " cases failed (left out; weight " << r.failed_weight << ")\n";
}

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<OperabilityArgs>();
  CLI::App* sub = app.add_subcommand("operability", "Downtime over a scatter table or hindcast against criteria with sources");
  batchcli::add_run_options(sub, a);
  sub->add_option("--scatter", a->scatter, "scatter table (JSON cases with weights = probabilities), docs/batch.md");
  sub->add_option("--hindcast", a->hindcast, "hindcast series (CSV, one row per sea state, time or month column)");
  sub->add_option("--criteria", a->criteria, "criteria file (docs/criteria.md)")->required();
  sub->add_option("--sectors", a->sectors, "direction sectors (default 12 of 30 deg)");
  sub->add_option("--out", a->out, "also write the JSON result to this file");
  sub->add_flag("--json", a->json, "print one JSON object");
  sub->callback([a] {
    if (a->scatter.empty() == a->hindcast.empty())
      throw InputError("<command line>", "--scatter", "give either --scatter TABLE.json or --hindcast SERIES.csv");
    const std::string input = a->scatter.empty() ? a->hindcast : a->scatter;
    const batch::BatchSession session(batchcli::make_job(*a, input));
    batch::ProgressReporter progress("operability", batch::progress_enabled(a->quiet, a->progress));
    const auto outcomes = session.run([&](std::size_t done, std::size_t total) { progress.update(done, total); });
    progress.finish();
    batch::OperabilityOptions o;
    o.direction_sectors = a->sectors;
    const batch::Operability r = batch::operability(session.runner(), outcomes, o);
    const nlohmann::json doc = batch::operability_json(session.runner(), r, a->design, input, session.warnings());
    if (!a->quiet) batchcli::report_failures("operability", session, outcomes);
    if (!a->out.empty()) batch::write_text_file(a->out, batch::json_text(doc));
    if (a->json) print_json(doc);
    else {
      print_table(r);
      std::cout << batchcli::database_line(session) << "\n";
    }
  });
});

}  // namespace
}  // namespace moorspec::cli
