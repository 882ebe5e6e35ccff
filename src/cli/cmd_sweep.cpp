// moorspec sweep DESIGN --vary k66|group:NAME.stiffness_scale|group:NAME.pretension --from A --to B
// --steps N: the curve of the report's figure 8.5 (yaw, sway, line-force maxima, natural periods).
#include <iostream>

#include "common.hpp"
#include "moorspec/optimise/sweep.hpp"
#include "registry.hpp"
#include "source_dir.hpp"

namespace moorspec::cli {
namespace {

using namespace moorspec::optimise;

struct SweepArgs {
  std::string design, hydro, sea, vary;
  double from = 0, to = 0;
  int steps = 0;
  double water_level_m = 0.0, loading_pct = 50.0;
  double hs_m = 0, tp_s = 0, gamma = 3.3, direction_deg = 180.0;
  std::string spreading = "none";
  bool json = false, quiet = false;
};

nlohmann::json periods_json(const Vec6& p) {
  nlohmann::json j;
  for (int i = 0; i < 6; ++i) j[kModeNames[i]] = std::isfinite(p[i]) ? nlohmann::json(p[i]) : nlohmann::json(nullptr);
  return j;
}

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* sub = app.add_subcommand("sweep", "Response maxima and natural periods against k66, a group's stiffness or pretension (fig. 8.5)");
  sub->add_option("design", a->design, "berth design file (JSON)")->required();
  sub->add_option("--vary", a->vary, "k66 [GN m/rad] | group:NAME.stiffness_scale | lines.stiffness_scale (every line) | group:NAME.pretension [t] | group:NAME.pretension_scale | group:NAME.tail_length_m")->required();
  sub->add_option("--from", a->from, "first value")->required();
  sub->add_option("--to", a->to, "last value")->required();
  sub->add_option("--steps", a->steps, "number of values (>= 2)")->required();
  sub->add_option("--hydro", a->hydro, "hydro database stem or directory (default: hydro/ in the repository)");
  sub->add_option("--sea", a->sea, "sea-state JSON file");
  sub->add_option("--hs", a->hs_m, "single system: significant wave height [m]");
  sub->add_option("--tp", a->tp_s, "single system: peak period [s]");
  sub->add_option("--gamma", a->gamma, "single system: JONSWAP gamma [-]");
  sub->add_option("--direction", a->direction_deg, "single system: direction waves travel to [deg] (head-on 180)");
  sub->add_option("--spreading", a->spreading, "single system: none | two-direction:D | cos2s:S[:N] | cosn:N[:N] | wrapped-normal:SIG[:N]");
  sub->add_option("--water-level", a->water_level_m, "water level relative to chart datum [m]");
  sub->add_option("--loading", a->loading_pct, "loading condition [%]: 0 ballast .. 100 laden");
  sub->add_flag("--json", a->json, "print one JSON object (units in the keys)");
  sub->add_flag("--quiet", a->quiet, "no progress on stderr");
  sub->callback([a, sub] {
    const bool parametric = sub->count("--hs") > 0 || sub->count("--tp") > 0;
    if (a->sea.empty() == !parametric)
      throw InputError("<command line>", "--sea", "give either --sea FILE or --hs, --tp (--gamma, --direction, --spreading)");
    if (parametric && (sub->count("--hs") == 0 || sub->count("--tp") == 0))
      throw InputError("<command line>", sub->count("--hs") ? "--tp" : "--hs", "both --hs [m] and --tp [s] are required");
    std::vector<DesignSeaState> seas;
    seas.push_back({"sea state", 1.0,
                    parametric ? waves::sea_state_from_parameters(a->hs_m, a->tp_s, a->gamma, a->direction_deg, a->spreading)
                               : waves::read_sea_state_file(a->sea)});
    BerthCondition c;
    c.water_level_m = a->water_level_m;
    c.loading_pct = a->loading_pct;
    const std::string hydro = a->hydro.empty() ? std::string(moorspec::configured_source_dir()) + "/hydro" : a->hydro;
    const BerthCase berth = load_berth_case(a->design, hydro, c);
    const SpectralEvaluator ev(berth.design, c, berth.database.database, seas);
    if (!a->quiet && a->steps > 50) std::cerr << "sweep: " << a->steps << " evaluations of " << a->vary << "\n";
    const SweepResult r = run_sweep(berth, ev, a->vary, a->from, a->to, a->steps);
    if (a->json) {
      nlohmann::json out;
      out["kind"] = "sweep";  // for `moorspec report`
      out["design"] = a->design;
      out["hydro"] = berth.database.description;
      out["vary"] = r.vary;
      out["unit"] = r.unit;
      out["sea"] = waves::sea_state_summary_json(seas.front().sea);
      out["sea_peak_period_s"] = r.sea_peak_period_s;
      out["water_level_m"] = c.water_level_m;
      out["loading_pct"] = c.loading_pct;
      out["line_ids"] = r.line_ids;
      out["line_groups"] = r.line_groups;
      nlohmann::json pts = nlohmann::json::array();
      for (const auto& p : r.points)
        if (!p.failure.empty())
          pts.push_back({{"value", p.value}, {"failure", p.failure}});
        else
        pts.push_back({{"value", p.value}, {"k66_GN_m_rad", p.k66_GN_m_rad}, {"natural_periods_s", periods_json(p.natural_periods_s)},
                       {"damping_ratio", periods_json(p.damping_ratio)},
                       {"yaw_significant_deg", p.yaw_significant_deg}, {"yaw_max_3h_deg", p.yaw_max_3h_deg},
                       {"sway_significant_m", p.sway_significant_m}, {"sway_max_3h_m", p.sway_max_3h_m},
                       {"manifold_surge_max_3h_m", p.manifold_surge_max_3h_m}, {"manifold_sway_max_3h_m", p.manifold_sway_max_3h_m},
                       {"breast_max_3h_t", p.breast_max_3h_t}, {"line_max_3h_t", p.line_max_3h_t},
                       {"line_total_max_3h_t", p.line_total_max_3h_t}});
      out["points"] = pts;
      auto peak = [&](int i) {
        const auto& p = r.points[static_cast<std::size_t>(i)];
        return nlohmann::json{{"value", p.value}, {"yaw_period_s", p.natural_periods_s[5]}, {"sway_period_s", p.natural_periods_s[1]}};
      };
      out["yaw_peak"] = peak(r.yaw_peak);
      out["sway_peak"] = peak(r.sway_peak);
      out["breast_peak"] = peak(r.breast_peak);
      out["notes"] = r.notes;
      out["warnings"] = berth.warnings;
      out["first_order_only"] = "wave-frequency response (no slow drift)";
      print_json(out);
      return;
    }
    std::cout << "  " << r.vary << " [" << r.unit << "]   k66 [GN m/rad]  T_sway  T_yaw [s]  yaw 2s  yaw max3h [deg]  sway max3h [m]  breast max3h [t]\n";
    for (const auto& p : r.points)
      if (!p.failure.empty())
        std::cout << "  " << std::setw(10) << fixed(p.value, 3) << "  no solution: " << p.failure << "\n";
      else
      std::cout << "  " << std::setw(10) << fixed(p.value, 3) << std::setw(14) << fixed(p.k66_GN_m_rad, 1) << std::setw(9)
                << fixed(p.natural_periods_s[1], 2) << std::setw(9) << fixed(p.natural_periods_s[5], 2) << std::setw(9)
                << fixed(p.yaw_significant_deg, 4) << std::setw(12) << fixed(p.yaw_max_3h_deg, 4) << std::setw(14)
                << fixed(p.sway_max_3h_m, 3) << std::setw(16) << fixed(p.breast_max_3h_t, 2) << "\n";
    const auto& yp = r.points[static_cast<std::size_t>(r.yaw_peak)];
    std::cout << " yaw maximum at " << fixed(yp.value, 3) << " " << r.unit << ": yaw natural period " << fixed(yp.natural_periods_s[5], 2)
              << " s, sea peak period " << fixed(r.sea_peak_period_s, 2) << " s\n";
    for (const auto& n : r.notes) std::cout << " note: " << n << "\n";
    for (const auto& w : berth.warnings) std::cout << " warning: " << w << "\n";
  });
});

}  // namespace
}  // namespace moorspec::cli
