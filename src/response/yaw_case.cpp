// The yaw estimate of a berth case (include/moorspec/response/yaw_case.hpp).
#include "moorspec/response/yaw_case.hpp"

#include <nlohmann/json.hpp>
#include <sstream>

#include "core/format.hpp"

namespace moorspec::yaw {

namespace {

using format::fixed;
using format::pad;

}  // namespace

YawCaseResult run_yaw_case(EstimateInputs in, const response::BerthCase* berth) {
  YawCaseResult r;
  if (berth) {
    in.draft_m = berth->loading.draft_m;
    in.lpp_m = berth->design.ship.lpp_m;
  }
  r.inputs = in;
  r.estimate = estimate_yaw(in);
  r.warnings = r.estimate.warnings;
  if (berth) {
    append(r.warnings, berth->warnings);
    r.equilibrium = solve_equilibrium(MooringModel(berth->design, berth->condition));
    r.breast = breast_line_estimates(berth->design, *r.equilibrium, r.estimate);
    const Equilibrium& eq = *r.equilibrium;
    r.natural_yaw_period_s =
        2 * units::pi / natural_frequency_rad_s(eq.mooring_stiffness(5, 5), eq.mass(5, 5), eq.added_mass_estimate(5, 5));
    append(r.warnings, eq.warnings);
  }
  return r;
}

nlohmann::json to_json(const YawCaseResult& r, const response::BerthCase* berth) {
  nlohmann::json out;
  const Estimate& e = r.estimate;
  if (berth && r.equilibrium) {
    const Equilibrium& eq = *r.equilibrium;
    out["design"] = berth->design.file;
    out["loading_pct"] = berth->condition.loading_pct;
    out["draft_m"] = berth->loading.draft_m;
    out["water_depth_m"] = berth->water_depth_m;
    out["k66_N_m_per_rad"] = eq.mooring_stiffness(5, 5);
    out["i66_kg_m2"] = eq.mass(5, 5);
    out["a66_kg_m2"] = eq.added_mass_estimate(5, 5);
    out["natural_yaw_period_s"] = *r.natural_yaw_period_s;
    out["water_level_m"] = berth->condition.water_level_m;
    out["added_mass_source"] = berth->added_mass_source;
  }
  out["yaw_significant_deg"] = e.yaw_significant_deg;
  out["yaw_std_deg"] = e.yaw_std_deg;
  out["yaw_mean_max_10min_deg"] = e.yaw_mean_max_10min_deg;
  out["cycles_per_10min"] = e.cycles;
  out["tz_used_s"] = e.tz_used_s;
  out["mean_max_factor"] = e.mean_max_factor;
  out["aft_factor"] = e.aft_factor;
  out["c_yaw"] = r.inputs.c_yaw;
  if (berth) {
    nlohmann::json bl = nlohmann::json::array();
    for (const auto& b : r.breast)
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
  response::add_diagnostics(out, r.warnings);
  return out;
}

std::string full_report(const YawCaseResult& r, const response::BerthCase* berth) {
  std::ostringstream o;
  const Estimate& e = r.estimate;
  if (berth) o << "Yaw estimate at " << berth->condition_summary() << "\n";
  o << "significant yaw X6,s (eq. 8.6): " << fixed(e.yaw_significant_deg, 4) << " deg\n"
    << "mean 10-min maximum (eq. 8.12, N = " << fixed(e.cycles, 1) << ", factor " << fixed(e.mean_max_factor, 3)
    << "): " << fixed(e.yaw_mean_max_10min_deg, 4) << " deg\n";
  if (r.natural_yaw_period_s)
    o << "mass-spring natural yaw period (eq. 8.5): " << fixed(*r.natural_yaw_period_s, 2) << " s\n";
  if (!r.breast.empty()) {
    o << " line  group        pretension_t  k_lat_t/m  x_m     F_s_t   maxvar10_t\n";
    for (const auto& b : r.breast) {
      pad(o, std::to_string(b.id), 5);
      o << "  ";
      pad(o, b.group, 12, true);
      pad(o, fixed(units::N_to_tonnef(b.pretension_N), 2), 12);
      pad(o, fixed(units::N_to_tonnef(b.lateral_stiffness_N_m), 1), 11);
      pad(o, fixed(b.fairlead_x_m, 1), 8);
      pad(o, fixed(units::N_to_tonnef(b.force_significant_N), 2), 9);
      pad(o, fixed(units::N_to_tonnef(b.mean_max_10min_variation_N), 2), 12);
      o << "\n";
    }
  }
  for (const auto& w : r.warnings) o << " warning: " << w.message << "\n";
  return o.str();
}

}  // namespace moorspec::yaw
