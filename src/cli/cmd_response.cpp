// moorspec response DESIGN --hydro STEM|DIR --sea SEA.json: spectral response of the moored ship
// (motions, manifold, line tensions, fender forces; WF + slow drift; report eq. 6.3-6.5 statistics).
#include <iostream>

#include "common.hpp"
#include "moorspec/response/csv_export.hpp"
#include "moorspec/response/response.hpp"
#include "registry.hpp"
#include "response_args.hpp"

namespace moorspec::cli {
namespace {

using namespace moorspec::response;

struct ResponseCommandArgs {
  std::string design;
  ResponseArgs response;
  bool spectra = false, json = false;
  std::string csv_spectra;
};

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<ResponseCommandArgs>();
  CLI::App* sub = app.add_subcommand("response", "Spectral response: motions, manifold, line and fender forces, statistics");
  sub->add_option("design", a->design, "berth design file (JSON)")->required();
  a->response.add_options(sub);
  sub->add_flag("--spectra", a->spectra, "include the response spectra in the JSON");
  sub->add_flag("--json", a->json, "print one JSON object (units in the keys)");
  sub->add_option("--csv-spectra", a->csv_spectra,
                  "also write the response spectra as CSV here (wave- and low-frequency bands, SI units in the header)");
  map_option_to_field(sub, "--lf-damping-pct", "DriftOptions::extra_damping_ratio");
  sub->callback([a, sub] {
    const waves::DirectionalSeaState sea = a->response.sea_state(*sub);
    const ResponseOptions o = a->response.options(*sub, sea);
    const BerthCase c = prepare_case(a->response.request(*sub, a->design));
    const ResponseResult r = run_response_case(c, sea, o);
    if (!a->csv_spectra.empty()) write_text_file(a->csv_spectra, "--csv-spectra", spectra_csv(c, r));
    if (a->json) print_json(to_json(c, sea, r, a->spectra));
    else std::cout << full_report(c, r);
  });
});

}  // namespace
}  // namespace moorspec::cli
