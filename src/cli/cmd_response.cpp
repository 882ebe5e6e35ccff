// moorspec response DESIGN --hydro STEM|DIR --sea SEA.json: spectral response of the moored ship
// (motions, manifold, line tensions, fender forces; WF + slow drift; report eq. 6.3-6.5 statistics).
#include <iostream>

#include "case_request.hpp"
#include "common.hpp"
#include "environment_args.hpp"
#include "moorspec/response/response.hpp"
#include "registry.hpp"

namespace moorspec::cli {
namespace {

using namespace moorspec::response;

struct ResponseArgs {
  std::string design, hydro, sea;
  double water_level_m = 0.0, loading_pct = 50.0;
  double hs_m = 0, tp_s = 0, gamma = 3.3, direction_deg = 180.0;
  std::string spreading = "none";
  std::string hydrostatics = "design";
  std::string slow_drift = "auto";
  double lf_damping_pct = 0.0;
  bool no_drift = false, spectra = false, json = false;
  bool force_hydro = false;
  EnvironmentArgs environment;
};

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<ResponseArgs>();
  CLI::App* sub = app.add_subcommand("response", "Spectral response: motions, manifold, line and fender forces, statistics");
  sub->add_option("design", a->design, "berth design file (JSON)")->required();
  sub->add_option("--hydro", a->hydro, kHydroHelp);
  sub->add_option("--sea", a->sea, "sea-state JSON file (docs/waves-and-statistics.md)");
  sub->add_option("--hs", a->hs_m, "single system: significant wave height [m]");
  sub->add_option("--tp", a->tp_s, "single system: peak period [s]");
  sub->add_option("--gamma", a->gamma, "single system: JONSWAP gamma [-] (1 = Pierson-Moskowitz)");
  sub->add_option("--direction", a->direction_deg, "single system: direction waves travel to, relative to the ship [deg] (head-on 180)");
  sub->add_option("--spreading", a->spreading, "single system: none | two-direction:D | cos2s:S[:N] | cosn:N[:N] | wrapped-normal:SIG[:N]");
  sub->add_option("--water-level", a->water_level_m, "water level relative to chart datum [m]");
  sub->add_option("--loading", a->loading_pct, "loading condition [%]: 0 ballast .. 100 laden");
  sub->add_option("--hydrostatics", a->hydrostatics, "design | database (default design)");
  sub->add_option("--lf-damping-pct", a->lf_damping_pct, "extra low-frequency damping in surge, sway, yaw [% critical]");
  sub->add_flag("--no-drift", a->no_drift, "omit the second-order slow drift");
  sub->add_option("--slow-drift", a->slow_drift,
                  "auto | newman | qtf: slow-drift force spectrum (auto: full difference QTF when the database "
                  "has one for the wave headings, else Newman)");
  a->environment.add_options(sub);
  sub->add_flag("--spectra", a->spectra, "include the response spectra in the JSON");
  sub->add_flag("--json", a->json, "print one JSON object (units in the keys)");
  sub->add_flag("--force-hydro", a->force_hydro, kForceHydroHelp);
  map_option_to_field(sub, "--lf-damping-pct", "DriftOptions::extra_damping_ratio");
  sub->callback([a, sub] {
    const bool parametric = sub->count("--hs") > 0 || sub->count("--tp") > 0;
    if (a->sea.empty() == !parametric)
      throw InputError("<command line>", "--sea", "give either --sea FILE or --hs, --tp (--gamma, --direction, --spreading)");
    if (parametric && (sub->count("--hs") == 0 || sub->count("--tp") == 0))
      throw InputError("<command line>", sub->count("--hs") ? "--tp" : "--hs", "both --hs [m] and --tp [s] are required");
    if (a->hydrostatics != "design" && a->hydrostatics != "database")
      throw InputError("<command line>", "--hydrostatics", "expected design or database, got \"" + a->hydrostatics + "\"");
    if (a->slow_drift != "auto" && a->slow_drift != "newman" && a->slow_drift != "qtf")
      throw InputError("<command line>", "--slow-drift", "expected auto, newman or qtf, got \"" + a->slow_drift + "\"");
    const waves::DirectionalSeaState sea =
        parametric ? waves::sea_state_from_parameters(a->hs_m, a->tp_s, a->gamma, a->direction_deg, a->spreading)
                   : waves::read_sea_state_file(a->sea);
    const EnvironmentOptions environment = a->environment.options(sub, sea);
    const BerthCase c = prepare_case(
        case_request(*sub, a->design, a->water_level_m, a->loading_pct, a->hydro, a->force_hydro, true));
    ResponseOptions o;
    o.system.hydrostatics = a->hydrostatics == "database" ? HydrostaticsSource::database : HydrostaticsSource::design;
    o.low_frequency = !a->no_drift;
    o.drift.extra_damping_ratio = a->lf_damping_pct / 100.0;
    o.drift.slow_drift_method = a->slow_drift == "newman" ? SlowDriftMethod::newman
                                : a->slow_drift == "qtf"  ? SlowDriftMethod::full_qtf
                                                          : SlowDriftMethod::automatic;
    o.environment = environment;
    const ResponseResult r = run_response_case(c, sea, o);
    if (a->json) print_json(to_json(c, sea, r, a->spectra));
    else std::cout << full_report(c, r);
  });
});

}  // namespace
}  // namespace moorspec::cli
