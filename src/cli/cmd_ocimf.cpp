// moorspec ocimf DESIGN: the OCIMF standard environment check (60 kn wind from every direction
// with the standard current cases), worst line utilisation against the MEG4 WLL and fender loads per
// case (library: environment/ocimf.hpp; docs/wind-current.md).
#include <iostream>

#include "common.hpp"
#include "environment_args.hpp"
#include "moorspec/environment/ocimf.hpp"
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

nlohmann::json case_json(const OcimfResult& r, const OcimfCase& k) {
  nlohmann::json j = {{"wind_direction_deg", k.wind_alpha_deg},
                      {"current", k.current},
                      {"current_direction_deg", k.current_alpha_deg},
                      {"load", {{"surge_kN", k.load[0] / units::kN}, {"sway_kN", k.load[1] / units::kN},
                                {"yaw_kNm", k.load[5] / units::kN}}},
                      {"converged", k.converged},
                      {"passes", k.passes}};
  if (!k.converged) {
    j["failure"] = k.failure;
    return j;
  }
  j["offset"] = {{"surge_m", k.displacement[0]}, {"sway_m", k.displacement[1]}, {"yaw_deg", units::to_deg(k.displacement[5])}};
  j["worst_line"] = {{"id", k.worst_line_id},
                     {"tension_kN", k.worst_line_tension_N / units::kN},
                     {"tension_t", units::N_to_tonnef(k.worst_line_tension_N)},
                     {"utilisation_pct_wll", k.worst_line_wll_pct},
                     {"utilisation_pct_mbl", k.worst_line_mbl_pct}};
  nlohmann::json f = nlohmann::json::object();
  for (std::size_t i = 0; i < k.fender_force_N.size() && i < r.fender_ids.size(); ++i)
    f[r.fender_ids[i]] = k.fender_force_N[i] / units::kN;
  j["fender_force_kN"] = f;
  j["worst_fender"] = {{"id", k.worst_fender}, {"force_kN", k.worst_fender_force_N / units::kN},
                       {"utilisation_pct_rated", k.worst_fender_rated_pct}};
  return j;
}

void print_table(const OcimfResult& r) {
  std::cout << "OCIMF standard environment, water depth " << fixed(r.water_depth_m, 2) << " m\n";
  std::cout << " wind: " << r.wind_source << "\n current: " << r.current_source << "\n";
  for (const auto& c : r.criteria) std::cout << " criterion " << c.name << ": " << c.limit << " [" << c.source << "]\n";
  std::cout << "\n wind_to_deg  current                                                         line  %WLL    fender  kN      %rated  pass\n";
  for (const auto& k : r.cases) {
    std::cout << "  " << std::setw(8) << fixed(k.wind_alpha_deg, 0) << "   " << std::left << std::setw(62) << k.current
              << std::right;
    if (!k.converged) {
      std::cout << "  no equilibrium: " << k.failure << "\n";
      continue;
    }
    std::cout << std::setw(5) << k.worst_line_id << std::setw(7) << fixed(k.worst_line_wll_pct, 1) << "   " << std::setw(6)
              << k.worst_fender << std::setw(9) << fixed(k.worst_fender_force_N / units::kN, 0) << std::setw(8)
              << fixed(k.worst_fender_rated_pct, 1) << "   " << (k.passes ? "yes" : "NO") << "\n";
  }
  const OcimfCase& w = r.cases[r.worst_case];
  std::cout << "\n worst: wind to " << fixed(w.wind_alpha_deg, 0) << " deg with " << w.current << ": "
            << (w.converged ? "line " + std::to_string(w.worst_line_id) + " at " + fixed(w.worst_line_wll_pct, 1) + " % WLL"
                            : "no equilibrium")
            << "; berth " << (r.passes ? "passes" : "does NOT pass") << "\n";
}

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<OcimfArgs>();
  CLI::App* sub = app.add_subcommand("ocimf", "OCIMF standard environment check: 60 kn wind from every direction with "
                                              "the standard currents; line %WLL (MEG4) and fender loads per case");
  sub->add_option("design", a->design, "berth design file (JSON)")->required();
  sub->add_option("--water-level", a->water_level_m, "water level relative to chart datum [m]");
  sub->add_option("--loading", a->loading_pct, "loading condition [%]: 0 ballast .. 100 laden");
  sub->add_option("--wind-speed-kn", a->wind_speed_kn, "wind speed at 10 m [kn] (OCIMF: 60)");
  sub->add_option("--wind-step", a->wind_step_deg, "wind direction step [deg] (default 15)");
  a->environment.add_coefficient_options(sub);
  sub->add_flag("--json", a->json, "print one JSON object (units in the keys)");
  sub->callback([a] {
    if (!(a->loading_pct >= 0 && a->loading_pct <= 100))
      throw InputError("<command line>", "--loading", "expected a loading condition in [0, 100] %");
    if (!std::isfinite(a->water_level_m)) throw InputError("<command line>", "--water-level", "expected a finite level [m]");
    response::EnvironmentOptions coefficients;
    a->environment.read_coefficients(coefficients);
    Design design = load_design(a->design);
    const PretensionResult pre = set_lengths_from_pretension(design);
    BerthCondition c;
    c.water_level_m = a->water_level_m;
    c.loading_pct = a->loading_pct;
    const LoadingCondition loading = design.ship.at_loading(a->loading_pct);
    const CoefficientTable wind =
        coefficients.wind_coefficients ? coefficients.wind_coefficients->at_loading(a->loading_pct) : isherwood_wind(design.ship, loading);
    const CoefficientTable current = coefficients.current_coefficients
                                         ? coefficients.current_coefficients->at_loading(a->loading_pct)
                                         : ufc_current(design.ship, loading, a->water_level_m - design.jetty.bottom_level_m);
    OcimfOptions o;
    o.wind_speed_kn = a->wind_speed_kn;
    o.wind_step_deg = a->wind_step_deg;
    const OcimfResult r = ocimf_check(design, c, wind, current, o);
    if (!a->json) {
      print_table(r);
      for (const auto& w : pre.warnings) std::cout << " warning: pretension: " << w.message << "\n";
      return;
    }
    nlohmann::json out;
    out["design"] = a->design;
    out["water_level_m"] = a->water_level_m;
    out["loading_pct"] = a->loading_pct;
    out["water_depth_m"] = r.water_depth_m;
    out["wind_speed_kn"] = a->wind_speed_kn;
    out["wind_coefficients"] = r.wind_source;
    out["current_coefficients"] = r.current_source;
    out["directions"] = "direction the wind/current goes to, relative to the ship: 0 from astern, 90 to port, 180 head-on";
    nlohmann::json criteria = nlohmann::json::array();
    for (const auto& k : r.criteria) criteria.push_back({{"criterion", k.name}, {"limit", k.limit}, {"source", k.source}});
    out["criteria"] = criteria;
    nlohmann::json cases = nlohmann::json::array();
    for (const auto& k : r.cases) cases.push_back(case_json(r, k));
    out["cases"] = cases;
    out["worst_case"] = case_json(r, r.cases[r.worst_case]);
    out["passes"] = r.passes;
    nlohmann::json warnings = nlohmann::json::array();
    for (const auto& w : pre.warnings) warnings.push_back("pretension: " + w.message);
    out["warnings"] = warnings;
    print_json(out);
  });
});

}  // namespace
}  // namespace moorspec::cli
