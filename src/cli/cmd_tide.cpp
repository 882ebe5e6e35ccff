// moorspec tide DESIGN --levels ... --loadings ...: the method of the report's Table B.1.
#include <iostream>

#include "common.hpp"
#include "moorspec/mooring/statics.hpp"
#include "moorspec/mooring/tide_report.hpp"
#include "registry.hpp"

namespace moorspec::cli {
namespace {

struct TideArgs {
  std::string design;
  std::string levels = "-1.89,-0.52,0,0.45,1.78";
  std::string loadings = "0,50,100";
  std::string compare;
  bool json = false;
};

CommandRegistration reg([](CLI::App& app) {
  auto args = std::make_shared<TideArgs>();
  CLI::App* sub = app.add_subcommand("tide", "Line-force changes for water-level and loading changes (Table B.1 method)");
  sub->add_option("design", args->design, "berth design file (JSON)")->required();
  sub->add_option("--levels", args->levels, "water levels relative to datum [m], comma separated");
  sub->add_option("--loadings", args->loadings, "loading conditions [%], comma separated");
  sub->add_option("--compare", args->compare, "reference table (JSON, e.g. designs/withnell-bay/report-table-b1.json): run its cases and compare per leg");
  sub->add_flag("--json", args->json, "print one JSON object (SI units plus tonnes-force)");
  sub->callback([args] {
    Design design = load_design(args->design);
    const PretensionResult pre = set_lengths_from_pretension(design);
    if (!args->compare.empty()) {
      const TideReferenceTable table = load_tide_reference(args->compare);
      const TideComparison cmp = compare_tide_table(design, table);
      if (args->json) print_json(to_json(design, args->compare, table, cmp));
      else std::cout << full_report(design, args->compare, cmp);
      return;
    }
    TideStudyReport report = run_tide_study(design, parse_number_list(args->levels, "--levels"),
                                            parse_number_list(args->loadings, "--loadings"));
    report.warnings = pre.warnings;
    if (args->json) print_json(to_json(design, report));
    else std::cout << full_report(design, report);
  });
});

}  // namespace
}  // namespace moorspec::cli
