// moorspec rao DESIGN --hydro STEM: moored transfer functions (CoG motions, manifold, line
// tensions) per heading at the database frequencies, Z(w) xi = X with the mooring stiffness of the
// static equilibrium (docs/response.md).
#include <iostream>

#include "case_request.hpp"
#include "common.hpp"
#include "moorspec/response/csv_export.hpp"
#include "moorspec/response/response.hpp"
#include "registry.hpp"

namespace moorspec::cli {
namespace {

using namespace moorspec::response;

struct RaoArgs {
  std::string design, hydro, hydrostatics = "design";
  double water_level_m = 0.0, loading_pct = 50.0;
  std::vector<double> headings_deg;
  std::string csv;
  bool json = false;
  bool force_hydro = false;
};

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<RaoArgs>();
  CLI::App* sub = app.add_subcommand("rao", "Moored transfer functions (motions, manifold, line tensions) per heading");
  sub->add_option("design", a->design, "berth design file (JSON)")->required();
  sub->add_option("--hydro", a->hydro, kHydroHelp);
  sub->add_option("--water-level", a->water_level_m, "water level relative to chart datum [m]");
  sub->add_option("--loading", a->loading_pct, "loading condition [%]");
  add_tending_option(sub);
  sub->add_option("--heading", a->headings_deg, "wave direction(s) relative to the ship [deg] (default: the database's)");
  sub->add_option("--hydrostatics", a->hydrostatics, "design | database");
  sub->add_flag("--json", a->json, "print one JSON object");
  sub->add_option("--csv", a->csv, "also write the RAOs as CSV here (amplitude and phase per quantity, units in the header)");
  sub->add_flag("--force-hydro", a->force_hydro, kForceHydroHelp);
  sub->callback([a, sub] {
    if (a->hydrostatics != "design" && a->hydrostatics != "database")
      throw InputError("<command line>", "--hydrostatics", "expected design or database");
    for (double h : a->headings_deg)
      if (!std::isfinite(h)) throw InputError("<command line>", "--heading", "heading must be finite [deg]");
    const BerthCase c = prepare_case(
        case_request(*sub, a->design, a->water_level_m, a->loading_pct, a->hydro, a->force_hydro, true));
    SystemOptions so;
    so.hydrostatics = a->hydrostatics == "database" ? HydrostaticsSource::database : HydrostaticsSource::design;
    for (double h : a->headings_deg)
      if (!(std::abs(h) <= 720.0))
        throw InputError("<command line>", "--heading", "heading must be in [-720, 720] deg, got " + std::to_string(h).substr(0, 12));
    const MooredRaos raos = run_rao_case(c, a->headings_deg, so);
    if (!a->csv.empty()) write_text_file(a->csv, "--csv", rao_csv(c, raos));
    if (a->json) {
      nlohmann::json j = to_json(c, raos);
      j["kind"] = "rao";  // for `moorspec report`
      print_json(j);
    }
    else {
      std::cout << full_report(c, raos);
    }
  });
});

}  // namespace
}  // namespace moorspec::cli
