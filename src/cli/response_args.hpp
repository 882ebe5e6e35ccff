// The options of a response case (sea state, condition, database, drift, wind and current),
// shared by `moorspec response` and `moorspec report --design`: the options, their checks, and the
// conversion to the library's sea state, CaseRequest and ResponseOptions.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "case_request.hpp"
#include "environment_args.hpp"
#include "moorspec/response/berth_case.hpp"
#include "moorspec/waves/sea_state.hpp"

namespace moorspec::cli {

struct ResponseArgs {
  std::string hydro, sea;
  double water_level_m = 0.0, loading_pct = 50.0;
  double hs_m = 0, tp_s = 0, gamma = 3.3, direction_deg = 180.0;
  std::string spreading = "none";
  std::string hydrostatics = "design";
  std::string slow_drift = "auto";
  double lf_damping_pct = 0.0;
  bool no_drift = false;
  bool force_hydro = false;
  EnvironmentArgs environment;

  /// Every option but the design (the commands name it differently).
  void add_options(CLI::App* sub) {
    sub->add_option("--hydro", hydro, kHydroHelp);
    sub->add_option("--sea", sea, "sea-state JSON file (docs/waves-and-statistics.md)");
    sub->add_option("--hs", hs_m, "single system: significant wave height [m]");
    sub->add_option("--tp", tp_s, "single system: peak period [s]");
    sub->add_option("--gamma", gamma, "single system: JONSWAP gamma [-] (1 = Pierson-Moskowitz)");
    sub->add_option("--direction", direction_deg, "single system: direction waves travel to, relative to the ship [deg] (head-on 180)");
    sub->add_option("--spreading", spreading, "single system: none | two-direction:D | cos2s:S[:N] | cosn:N[:N] | wrapped-normal:SIG[:N]");
    sub->add_option("--water-level", water_level_m, "water level relative to chart datum [m]");
    sub->add_option("--loading", loading_pct, "loading condition [%]: 0 ballast .. 100 laden");
    sub->add_option("--hydrostatics", hydrostatics, "design | database (default design)");
    sub->add_option("--lf-damping-pct", lf_damping_pct, "extra low-frequency damping in surge, sway, yaw [% critical]");
    sub->add_flag("--no-drift", no_drift, "omit the second-order slow drift");
    sub->add_option("--slow-drift", slow_drift,
                    "auto | newman | qtf: slow-drift force spectrum (auto: full difference QTF when the database "
                    "has one for the wave headings, else Newman)");
    environment.add_options(sub);
    sub->add_flag("--force-hydro", force_hydro, kForceHydroHelp);
  }

  /// The sea state: --sea FILE or --hs/--tp (InputError naming the option otherwise).
  waves::DirectionalSeaState sea_state(const CLI::App& sub) const {
    const bool parametric = sub.count("--hs") > 0 || sub.count("--tp") > 0;
    if (sea.empty() == !parametric)
      throw InputError("<command line>", "--sea", "give either --sea FILE or --hs, --tp (--gamma, --direction, --spreading)");
    if (parametric && (sub.count("--hs") == 0 || sub.count("--tp") == 0))
      throw InputError("<command line>", sub.count("--hs") ? "--tp" : "--hs", "both --hs [m] and --tp [s] are required");
    return parametric ? waves::sea_state_from_parameters(hs_m, tp_s, gamma, direction_deg, spreading)
                      : waves::read_sea_state_file(sea);
  }

  /// The analysis options (InputError for a bad --hydrostatics or --slow-drift).
  response::ResponseOptions options(const CLI::App& sub, const waves::DirectionalSeaState& sea_state) const {
    if (hydrostatics != "design" && hydrostatics != "database")
      throw InputError("<command line>", "--hydrostatics", "expected design or database, got \"" + hydrostatics + "\"");
    if (slow_drift != "auto" && slow_drift != "newman" && slow_drift != "qtf")
      throw InputError("<command line>", "--slow-drift", "expected auto, newman or qtf, got \"" + slow_drift + "\"");
    response::ResponseOptions o;
    o.system.hydrostatics =
        hydrostatics == "database" ? response::HydrostaticsSource::database : response::HydrostaticsSource::design;
    o.low_frequency = !no_drift;
    o.drift.extra_damping_ratio = lf_damping_pct / 100.0;
    o.drift.slow_drift_method = slow_drift == "newman" ? response::SlowDriftMethod::newman
                                : slow_drift == "qtf"  ? response::SlowDriftMethod::full_qtf
                                                       : response::SlowDriftMethod::automatic;
    o.environment = environment.options(&sub, sea_state);
    return o;
  }

  /// The case (design, condition, database search path).
  response::CaseRequest request(const CLI::App& sub, const std::string& design) const {
    return case_request(sub, design, water_level_m, loading_pct, hydro, force_hydro, true);
  }
};

}  // namespace moorspec::cli
