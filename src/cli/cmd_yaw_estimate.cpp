// moorspec yaw-estimate: the report's C_yaw expression (eq. 8.6) with eq. 8.7, 8.10 and 8.12.
#include <iostream>

#include "common.hpp"
#include "moorspec/mooring/statics.hpp"
#include "moorspec/response/yaw.hpp"
#include "registry.hpp"

namespace moorspec::cli {
namespace {

struct YawArgs {
  double depth_m = 0, direction_deg = 0, tp_s = 0, hs_m = 0;
  std::optional<double> tz_s;
  std::string design;
  double loading_pct = 50.0;
  double c_yaw = yaw::kCyawReport;
  bool json = false;
};

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<YawArgs>();
  CLI::App* sub = app.add_subcommand("yaw-estimate", "Quick upper-limit yaw and breast-line estimate (report eq. 8.6-8.13)");
  sub->add_option("--depth", a->depth_m, "water depth [m]")->required();
  sub->add_option("--direction", a->direction_deg, "wave direction (travelling to; stern-on 0, head-on 180) [deg]")->required();
  sub->add_option("--tp", a->tp_s, "JONSWAP swell peak period [s]")->required();
  sub->add_option("--hs", a->hs_m, "JONSWAP swell significant wave height [m]")->required();
  sub->add_option("--tz", a->tz_s, "zero-crossing period of the yaw response [s] (default: Tp)");
  sub->add_option("--design", a->design, "berth design: adds breast-line estimates (eq. 8.10) and the mass-spring yaw period");
  sub->add_option("--loading", a->loading_pct, "loading condition with --design [%]");
  sub->add_option("--c-yaw", a->c_yaw, "empirical constant [m^-2 s^-2] (report: 7.5e-6)");
  sub->add_flag("--json", a->json, "print one JSON object");
  sub->callback([a] {
    yaw::EstimateInputs in;
    in.depth_m = a->depth_m;
    in.direction_deg = a->direction_deg;
    in.tp_s = a->tp_s;
    in.hs_m = a->hs_m;
    in.tz_s = a->tz_s;
    in.c_yaw = a->c_yaw;
    nlohmann::json out;
    std::vector<yaw::BreastLineEstimate> breast;
    std::optional<double> yaw_period;
    Design design;
    if (!a->design.empty()) {
      design = load_design(a->design);
      in.draft_m = design.ship.at_loading(a->loading_pct).draft_m;
      in.lpp_m = design.ship.lpp_m;
    }
    const yaw::Estimate e = yaw::estimate_yaw(in);
    std::vector<std::string> warnings = e.warnings;
    if (!a->design.empty()) {
      set_lengths_from_pretension(design);
      BerthCondition c;
      c.water_level_m = design.jetty.bottom_level_m + a->depth_m;  // depth -> water level
      c.loading_pct = a->loading_pct;
      const Equilibrium eq = solve_equilibrium(MooringModel(design, c));
      breast = yaw::breast_line_estimates(design, eq, e);
      const double i66 = eq.mass(5, 5), a66 = eq.added_mass_estimate(5, 5);
      yaw_period = 2 * units::pi / yaw::natural_frequency_rad_s(eq.mooring_stiffness(5, 5), i66, a66);
      out["k66_N_m_per_rad"] = eq.mooring_stiffness(5, 5);
      out["i66_kg_m2"] = i66;
      out["a66_kg_m2"] = a66;
      out["natural_yaw_period_s"] = *yaw_period;
      out["water_level_m"] = c.water_level_m;
      for (const auto& w : eq.warnings) warnings.push_back(w);
    }
    out["yaw_significant_deg"] = e.yaw_significant_deg;
    out["yaw_std_deg"] = e.yaw_std_deg;
    out["yaw_mean_max_10min_deg"] = e.yaw_mean_max_10min_deg;
    out["cycles_per_10min"] = e.cycles;
    out["tz_used_s"] = e.tz_used_s;
    out["mean_max_factor"] = e.mean_max_factor;
    out["aft_factor"] = e.aft_factor;
    out["c_yaw"] = in.c_yaw;
    if (!a->design.empty()) {
      nlohmann::json bl = nlohmann::json::array();
      for (const auto& b : breast)
        bl.push_back({{"id", b.id}, {"group", b.group}, {"pretension_t", units::N_to_tonnef(b.pretension_N)},
                      {"lateral_stiffness_t_per_m", units::N_to_tonnef(b.lateral_stiffness_N_m)},
                      {"fairlead_x_m", b.fairlead_x_m},
                      {"force_significant_t", units::N_to_tonnef(b.force_significant_N)},
                      {"dynamic_significant_t", units::N_to_tonnef(b.dynamic_significant_N)},
                      {"mean_max_10min_variation_t", units::N_to_tonnef(b.mean_max_10min_variation_N)},
                      {"mean_max_10min_t", units::N_to_tonnef(b.mean_max_10min_N)},
                      {"jacobian_dynamic_significant_t", units::N_to_tonnef(b.jacobian_dynamic_significant_N)}});
      out["breast_lines"] = bl;
    }
    out["warnings"] = warnings;
    if (a->json) {
      print_json(out);
      return;
    }
    std::cout << "significant yaw X6,s (eq. 8.6): " << fixed(e.yaw_significant_deg, 4) << " deg\n"
              << "mean 10-min maximum (eq. 8.12, N = " << fixed(e.cycles, 1) << ", factor " << fixed(e.mean_max_factor, 3)
              << "): " << fixed(e.yaw_mean_max_10min_deg, 4) << " deg\n";
    if (yaw_period) std::cout << "mass-spring natural yaw period (eq. 8.5): " << fixed(*yaw_period, 2) << " s\n";
    if (!breast.empty()) {
      std::cout << " line  group        pretension_t  k_lat_t/m  x_m     F_s_t   maxvar10_t\n";
      for (const auto& b : breast)
        std::cout << std::setw(5) << b.id << "  " << std::left << std::setw(12) << b.group << std::right << std::setw(12)
                  << fixed(units::N_to_tonnef(b.pretension_N), 2) << std::setw(11)
                  << fixed(units::N_to_tonnef(b.lateral_stiffness_N_m), 1) << std::setw(8) << fixed(b.fairlead_x_m, 1)
                  << std::setw(9) << fixed(units::N_to_tonnef(b.force_significant_N), 2) << std::setw(12)
                  << fixed(units::N_to_tonnef(b.mean_max_10min_variation_N), 2) << "\n";
    }
    for (const auto& w : warnings) std::cout << " warning: " << w << "\n";
  });
});

}  // namespace
}  // namespace moorspec::cli
