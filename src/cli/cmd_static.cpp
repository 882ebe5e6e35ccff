// moorspec static DESIGN: non-linear equilibrium, line and fender forces, stiffness, natural periods.
#include <iostream>

#include "case_request.hpp"
#include "common.hpp"
#include "registry.hpp"

namespace moorspec::cli {
namespace {

struct StaticArgs {
  std::string design;
  double water_level_m = 0.0;
  double loading_pct = 50.0;
  std::string force;
  std::string hydro;
  bool json = false;
  bool force_hydro = false;
};

CommandRegistration reg([](CLI::App& app) {
  auto args = std::make_shared<StaticArgs>();
  CLI::App* sub = app.add_subcommand("static", "Static equilibrium, line/fender forces, 6x6 stiffness, natural periods");
  sub->add_option("design", args->design, "berth design file (JSON)")->required();
  sub->add_option("--water-level", args->water_level_m, "water level relative to chart datum [m]");
  sub->add_option("--loading", args->loading_pct, "loading condition [%]: 0 ballast .. 100 laden");
  add_tending_option(sub);
  sub->add_option("--external-force", args->force, "constant external load Fx,Fy,Fz,Mx,My,Mz [N, N m] (earth axes, about the CoG)");
  sub->add_option("--hydro", args->hydro, kHydroHelp);
  sub->add_flag("--json", args->json, "print one JSON object (SI units)");
  sub->add_flag("--force-hydro", args->force_hydro, kForceHydroHelp);
  sub->callback([args, sub] {
    response::CaseRequest request = case_request(*sub, args->design, args->water_level_m, args->loading_pct,
                                                 args->hydro, args->force_hydro, false);
    if (!args->force.empty()) {
      const auto f = parse_number_list(args->force, "--external-force");
      if (f.size() != 6) throw InputError("<command line>", "--external-force", "expected 6 numbers [N, N m]");
      for (int k = 0; k < 6; ++k) request.external_force[k] = f[k];
    }
    const response::BerthCase c = response::prepare_case(request);
    const response::StaticCaseResult r = response::run_static_case(c);
    if (args->json) print_json(response::to_json(c, r));
    else std::cout << response::full_report(c, r);
  });
});

}  // namespace
}  // namespace moorspec::cli
