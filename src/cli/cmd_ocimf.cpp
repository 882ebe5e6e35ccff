// moorspec ocimf DESIGN: the OCIMF standard environment check (60 kn wind from every direction
// with the standard current cases), worst line utilisation against the MEG4 WLL and fender loads per
// case (library: environment/ocimf.hpp; docs/wind-current.md).
#include <iostream>

#include "case_request.hpp"
#include "common.hpp"
#include "environment_args.hpp"
#include "moorspec/environment/ocimf.hpp"
#include "moorspec/response/berth_case.hpp"
#include "registry.hpp"

namespace moorspec::cli {
namespace {

using namespace moorspec::environment;

struct OcimfArgs {
  std::string design;
  double water_level_m = 0.0, loading_pct = 50.0;
  double wind_speed_kn = 60.0, wind_step_deg = 15.0;
  bool json = false;
  EnvironmentArgs environment;
};

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<OcimfArgs>();
  CLI::App* sub = app.add_subcommand("ocimf", "OCIMF standard environment check: 60 kn wind from every direction with "
                                              "the standard currents; line %WLL (MEG4) and fender loads per case");
  sub->add_option("design", a->design, "berth design file (JSON)")->required();
  sub->add_option("--water-level", a->water_level_m, "water level relative to chart datum [m]");
  sub->add_option("--loading", a->loading_pct, "loading condition [%]: 0 ballast .. 100 laden");
  add_tending_option(sub);
  sub->add_option("--wind-speed-kn", a->wind_speed_kn, "wind speed at 10 m [kn] (OCIMF: 60)");
  sub->add_option("--wind-step", a->wind_step_deg, "wind direction step [deg] (default 15)");
  a->environment.add_coefficient_options(sub);
  sub->add_flag("--json", a->json, "print one JSON object (units in the keys)");
  sub->callback([a, sub] {
    if (!(a->loading_pct >= 0 && a->loading_pct <= 100))
      throw InputError("<command line>", "--loading", "expected a loading condition in [0, 100] %");
    if (!std::isfinite(a->water_level_m)) throw InputError("<command line>", "--water-level", "expected a finite level [m]");
    response::EnvironmentOptions coefficients;
    a->environment.read_coefficients(coefficients);
    // The condition defaults to the design's pretension reference, as every case command.
    const response::BerthCase bc =
        response::prepare_case(case_request(*sub, a->design, a->water_level_m, a->loading_pct, "none", false, false));
    const Design& design = bc.design;
    const BerthCondition& c = bc.condition;
    const LoadingCondition& loading = bc.loading;
    const CoefficientTable wind = coefficients.wind_coefficients ? coefficients.wind_coefficients->at_loading(c.loading_pct)
                                                                 : isherwood_wind(design.ship, loading);
    const CoefficientTable current = coefficients.current_coefficients
                                         ? coefficients.current_coefficients->at_loading(c.loading_pct)
                                         : ufc_current(design.ship, loading, bc.water_depth_m);
    OcimfOptions o;
    o.wind_speed_kn = a->wind_speed_kn;
    o.wind_step_deg = a->wind_step_deg;
    const OcimfResult r = ocimf_check(design, c, wind, current, o);
    if (!a->json) {
      std::cout << full_report(r);
      for (const auto& w : bc.warnings) std::cout << " warning: " << w.message << "\n";
      return;
    }
    nlohmann::json out = to_json(r, o);
    out["design"] = a->design;
    out["water_level_m"] = c.water_level_m;
    out["loading_pct"] = c.loading_pct;
    out["line_tending"] = response::to_string(bc.tending);
    response::add_diagnostics(out, bc.warnings);
    print_json(out);
  });
});

}  // namespace
}  // namespace moorspec::cli
