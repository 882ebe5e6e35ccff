#include "moorspec/environment/ocimf.hpp"

#include <cmath>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/format.hpp"

namespace moorspec::environment {

namespace {

std::string fmt(double v, int precision = 3) { return format::significant(v, precision); }

}  // namespace

std::vector<OcimfCurrentCase> standard_current_cases(const CoefficientTable& current, const ShipLoadGeometry& ship) {
  std::vector<OcimfCurrentCase> cases;
  const double kn3 = 3.0 * knot_m_s, kn2 = 2.0 * knot_m_s, kn075 = 0.75 * knot_m_s;
  // OCIMF angles are from the bow (0 = from ahead): alpha = 180 - theta, and both sides for 10/170.
  cases.push_back({"3 kn from ahead (0 deg)", kn3, 180.0});
  cases.push_back({"3 kn from astern (180 deg)", kn3, 0.0});
  cases.push_back({"2 kn 10 deg off the starboard bow", kn2, 170.0});
  cases.push_back({"2 kn 10 deg off the port bow", kn2, 190.0});
  cases.push_back({"2 kn 10 deg off the starboard quarter (170 deg)", kn2, 10.0});
  cases.push_back({"2 kn 10 deg off the port quarter (170 deg)", kn2, 350.0});
  // 0.75 kn from the direction of maximum current loading: the largest |F2| on each side.
  for (int side : {+1, -1}) {
    double best = -1, best_alpha = 90;
    for (int a = 1; a < 180; ++a) {
      const double alpha = side > 0 ? a : 360 - a;
      const double f2 = std::abs(coefficient_load(Medium::current, current, ship, kn075, units::to_rad(alpha))[1]);
      if (f2 > best) {
        best = f2;
        best_alpha = alpha;
      }
    }
    cases.push_back({std::string("0.75 kn, largest sway load, towards ") + (side > 0 ? "port" : "starboard") + " (alpha " +
                         fmt(best_alpha) + " deg)",
                     kn075, best_alpha});
  }
  return cases;
}

OcimfResult ocimf_check(const Design& design, const BerthCondition& condition, const CoefficientTable& wind,
                        const CoefficientTable& current, const OcimfOptions& o) {
  if (!(o.wind_step_deg > 0 && o.wind_step_deg <= 90))
    throw InputError("<command line>", "--wind-step", "wind direction step must be in (0, 90] deg");
  if (!(o.wind_speed_kn >= 0 && o.wind_speed_kn < 200))
    throw InputError("<command line>", "--wind-speed-kn", "wind speed must be in [0, 200) kn");
  OcimfResult r;
  const LoadingCondition loading = design.ship.at_loading(condition.loading_pct);
  const ShipLoadGeometry ship = load_geometry(design, loading, true);
  r.water_depth_m = condition.water_level_m - design.jetty.bottom_level_m;
  r.wind_source = wind.source;
  r.current_source = current.source;
  for (const auto& f : design.jetty.fenders) r.fender_ids.push_back(f.id);
  const std::vector<OcimfCurrentCase> currents =
      o.current_cases.empty() ? standard_current_cases(current, ship) : o.current_cases;
  r.criteria = {
      {"environment", fmt(o.wind_speed_kn) + " kn wind at 10 m from every direction (step " + fmt(o.wind_step_deg) +
                          " deg) with each current case",
       "OCIMF MEG 2nd ed. (1997) para 2.2 standard environmental criteria, as summarised by INTERTANKO (2000); "
       "retained in MEG3/MEG4 (not checked here against the MEG4 text)"},
      {"line tension", "<= 100 % of the working load limit of the line's governing segment",
       "OCIMF MEG4 (2018): WLL = 55 % MBL steel wire, 50 % synthetic (moorspec/mooring/working_load_limit.hpp)"},
      {"fender reaction", "<= 100 % of the rated reaction of the fender type", "design file (fender_types rated_reaction)"},
      {"equilibrium", "a static equilibrium exists (no line parts, no unrestrained motion)", "moorspec statics"}};
  const MooringModel unloaded(design, condition);
  const Equilibrium e0 = solve_equilibrium(unloaded, o.statics);
  const double wind_m_s = o.wind_speed_kn * knot_m_s;
  double worst = -1;
  for (const auto& c : currents) {
    for (double a = 0; a < 360.0 - 1e-9; a += o.wind_step_deg) {
      OcimfCase k;
      k.wind_alpha_deg = a;
      k.current = c.name;
      k.current_alpha_deg = c.alpha_deg;
      k.load = coefficient_load(Medium::wind, wind, ship, wind_m_s, units::to_rad(a)) +
               coefficient_load(Medium::current, current, ship, c.speed_m_s, units::to_rad(c.alpha_deg));
      BerthCondition bc = condition;
      bc.external_force += k.load;
      try {
        const Equilibrium e = solve_equilibrium(MooringModel(design, bc), o.statics, &e0.state);
        k.converged = true;
        k.displacement = e.displacement;
        for (std::size_t i = 0; i < e.lines.size(); ++i) {
          const LineState& l = e.lines[i];
          if (l.utilisation_pct_wll > k.worst_line_wll_pct || i == 0) {
            k.worst_line_wll_pct = l.utilisation_pct_wll;
            k.worst_line_mbl_pct = l.utilisation_pct_mbl;
            k.worst_line_tension_N = l.tension_N;
            k.worst_line_id = l.id;
          }
        }
        for (const auto& f : e.fenders) {
          k.fender_force_N.push_back(f.force_N);
          if (f.force_N > k.worst_fender_force_N) {
            k.worst_fender_force_N = f.force_N;
            k.worst_fender = f.id;
            k.worst_fender_rated_pct = f.utilisation_pct_rated;
          }
        }
        k.passes = k.worst_line_wll_pct <= 100.0 && k.worst_fender_rated_pct <= 100.0;
      } catch (const ModelError& ex) {
        k.failure = ex.what();
      }
      const double score = k.converged ? k.worst_line_wll_pct : std::numeric_limits<double>::infinity();
      if (score > worst) {
        worst = score;
        r.worst_case = r.cases.size();
      }
      r.cases.push_back(std::move(k));
    }
  }
  r.passes = true;
  for (const auto& k : r.cases) r.passes = r.passes && k.passes;
  return r;
}

namespace {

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

}  // namespace

nlohmann::json to_json(const OcimfResult& r, const OcimfOptions& o) {
  nlohmann::json out;
  out["water_depth_m"] = r.water_depth_m;
  out["wind_speed_kn"] = o.wind_speed_kn;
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
  return out;
}

std::string full_report(const OcimfResult& r) {
  std::ostringstream o;
  o << "OCIMF standard environment, water depth " << format::fixed(r.water_depth_m, 2) << " m\n";
  o << " wind: " << r.wind_source << "\n current: " << r.current_source << "\n";
  for (const auto& c : r.criteria) o << " criterion " << c.name << ": " << c.limit << " [" << c.source << "]\n";
  o << "\n wind_to_deg  current                                                         line  %WLL    fender  kN      %rated  pass\n";
  for (const auto& k : r.cases) {
    o << "  " << std::setw(8) << format::fixed(k.wind_alpha_deg, 0) << "   " << std::left << std::setw(62) << k.current
              << std::right;
    if (!k.converged) {
      o << "  no equilibrium: " << k.failure << "\n";
      continue;
    }
    o << std::setw(5) << k.worst_line_id << std::setw(7) << format::fixed(k.worst_line_wll_pct, 1) << "   " << std::setw(6)
              << k.worst_fender << std::setw(9) << format::fixed(k.worst_fender_force_N / units::kN, 0) << std::setw(8)
              << format::fixed(k.worst_fender_rated_pct, 1) << "   " << (k.passes ? "yes" : "NO") << "\n";
  }
  const OcimfCase& w = r.cases[r.worst_case];
  o << "\n worst: wind to " << format::fixed(w.wind_alpha_deg, 0) << " deg with " << w.current << ": "
            << (w.converged ? "line " + std::to_string(w.worst_line_id) + " at " + format::fixed(w.worst_line_wll_pct, 1) + " % WLL"
                            : "no equilibrium")
            << "; berth " << (r.passes ? "passes" : "does NOT pass") << "\n";
  return o.str();
}

}  // namespace moorspec::environment
