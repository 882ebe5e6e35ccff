#include "moorspec/environment/ocimf.hpp"

#include <cmath>
#include <sstream>

namespace moorspec::environment {

namespace {

std::string fmt(double v, int precision = 3) {
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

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

}  // namespace moorspec::environment
