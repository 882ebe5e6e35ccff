// moorspec response DESIGN --hydro STEM|DIR --sea SEA.json: spectral response of the moored ship
// (motions, manifold, line tensions, fender forces; WF + slow drift; report eq. 6.3-6.5 statistics).
#include <iostream>

#include "case_args.hpp"
#include "environment_args.hpp"
#include "moorspec/response/csv_export.hpp"
#include "moorspec/response/response.hpp"
#include "registry.hpp"

namespace moorspec::cli {
namespace {

using namespace moorspec::response;

struct ResponseArgs {
  CaseArgs c;
  bool spectra = false;
  std::string csv_spectra;
  EnvironmentArgs environment;
};

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<ResponseArgs>();
  CLI::App* sub = app.add_subcommand("response", "Spectral response: motions, manifold, line and fender forces, statistics");
  add_case_options(sub, a->c, CaseCommand::response);
  a->environment.add_options(sub);
  sub->add_flag("--spectra", a->spectra, "include the response spectra in the JSON");
  sub->add_option("--csv-spectra", a->csv_spectra,
                  "also write the response spectra as CSV here (wave- and low-frequency bands, SI units in the header)");
  sub->callback([a, sub] {
    const waves::DirectionalSeaState sea = case_sea_state(a->c, *sub);
    ResponseOptions o = case_response_options(a->c);
    o.environment = a->environment.options(sub, sea);
    const BerthCase c = prepare_response_case(a->c, *sub);
    const ResponseResult r = run_response_case(c, sea, o);
    if (!a->csv_spectra.empty()) write_text_file(a->csv_spectra, "--csv-spectra", spectra_csv(c, r));
    if (a->c.json) print_json(to_json(c, sea, r, a->spectra));
    else std::cout << full_report(c, r);
  });
});

}  // namespace
}  // namespace moorspec::cli
