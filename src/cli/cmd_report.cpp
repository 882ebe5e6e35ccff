// moorspec report RESULT.json --out DIR: one self-contained HTML page (inline SVG) for a result of
// kind response, static, tide, batch or operability (docs/report.md).
#include <iostream>

#include "moorspec/core/json_input.hpp"
#include "moorspec/report/report.hpp"
#include "registry.hpp"
#include "source_dir.hpp"

namespace moorspec::cli {
namespace {

struct ReportArgs {
  std::string result, out, criteria, title, design;
};

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<ReportArgs>();
  CLI::App* sub = app.add_subcommand("report", "HTML report (inline SVG, no network) of a result file");
  sub->add_option("result", a->result, "result JSON (kind response, static, tide, batch, operability)")->required();
  sub->add_option("--out", a->out, "output directory (report.html is written there)")->required();
  sub->add_option("--criteria", a->criteria, "criteria file: motions and lines against these limits");
  sub->add_option("--title", a->title, "page title");
  sub->add_option("--design-file", a->design, "design file to draw and check against (default: the one the result names)");
  sub->callback([a] {
    const nlohmann::json j = parse_json_file(a->result);
    report::ReportOptions o;
    o.criteria_file = a->criteria;
    o.title = a->title;
    o.design_file = a->design;
    o.design_search_dirs = {moorspec::configured_source_dir()};
    std::cout << report::write_report(j, a->result, a->out, o) << "\n";
  });
});

}  // namespace
}  // namespace moorspec::cli
