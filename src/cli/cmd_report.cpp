// moorspec report RESULT.json --out DIR: one self-contained HTML page (inline SVG) for a result of
// kind response, static, tide, batch, operability, validate, sweep, optimise or rao; or
// moorspec report --design DESIGN [response options] --out DIR: runs the response (and the moored
// RAOs at the sea's directions) through the library's case layer and reports it (docs/report.md).
#include <fstream>
#include <iostream>

#include "moorspec/core/json_input.hpp"
#include "moorspec/report/report.hpp"
#include "registry.hpp"
#include "case_args.hpp"
#include "environment_args.hpp"
#include "source_dir.hpp"

namespace moorspec::cli {
namespace {

struct ReportArgs {
  std::string result, out, criteria, title, design_file, design, raos, save;
  CaseArgs response;  // the options of `moorspec response` but the design (--design here) and --json
  EnvironmentArgs environment;
};

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<ReportArgs>();
  CLI::App* sub = app.add_subcommand("report", "HTML report (inline SVG, no network) of a result file, or of a response run here");
  sub->add_option("result", a->result,
                  "result JSON (kind response, static, tide, batch, operability, validate, sweep, optimise, rao); "
                  "not with --design");
  sub->add_option("--out", a->out, "output directory (report.html is written there)")->required();
  sub->add_option("--criteria", a->criteria, "criteria file: motions and lines against these limits");
  sub->add_option("--title", a->title, "page title");
  sub->add_option("--design-file", a->design_file, "design file to draw and check against (default: the one the result names)");
  sub->add_option("--raos", a->raos, "a `moorspec rao --json` file: the RAO section of a response report");
  sub->add_option("--design", a->design,
                  "run the response of this design here (with the options of `moorspec response`) and report it");
  sub->add_option("--save-result", a->save, "with --design: also write the response document (JSON) here");
  add_case_condition_options(sub, a->response, CaseCommand::response);
  a->environment.add_options(sub);
  sub->callback([a, sub] {
    report::ReportOptions o;
    o.criteria_file = a->criteria;
    o.title = a->title;
    o.design_file = a->design_file;
    o.raos_file = a->raos;
    o.design_search_dirs = {moorspec::configured_source_dir()};
    if (a->design.empty()) {
      if (a->result.empty()) throw InputError("<command line>", "result", "give a result file, or --design DESIGN with the response options");
      for (const char* opt : {"--sea", "--hs", "--tp", "--save-result"})
        if (sub->count(opt)) throw InputError("<command line>", opt, std::string(opt) + " goes with --design DESIGN, not with a result file");
      const nlohmann::json j = parse_json_file(a->result);
      std::cout << report::write_report(j, a->result, a->out, o) << "\n";
      return;
    }
    if (!a->result.empty())
      throw InputError("<command line>", "--design", "give either a result file or --design DESIGN, not both");
    a->response.design = a->design;
    const waves::DirectionalSeaState sea = case_sea_state(a->response, *sub);
    response::ResponseOptions ro = case_response_options(a->response);
    ro.environment = a->environment.options(sub, sea);
    const response::BerthCase c = prepare_response_case(a->response, *sub);
    const nlohmann::json doc = report::response_document(c, sea, ro);
    std::string source = "moorspec report --design " + a->design;
    if (!a->save.empty()) {
      std::ofstream f(a->save);
      if (!f) throw InputError(a->save, "", "cannot write the response document");
      f << doc.dump(1) << "\n";
      source = a->save;
    }
    if (o.design_file.empty()) o.design_file = a->design;
    std::cout << report::write_report(doc, source, a->out, o) << "\n";
  });
});

}  // namespace
}  // namespace moorspec::cli
