// Wind and current in the spectral analysis (issue 11): mean loads for the statics, the
// coefficient-slope yaw stiffness and current damping for the linear system, and the linearised
// wind-gust force spectrum for the low-frequency solve (docs/wind-current.md).
#include <cmath>
#include <sstream>

#include "moorspec/response/response.hpp"
#include "core/format.hpp"

namespace moorspec::response {

namespace {

std::string num(double v, int precision = 4) { return format::significant(v, precision); }

}  // namespace

EnvironmentSetup prepare_environment(const Design& design, const BerthCondition& condition, const EnvironmentOptions& o) {
  using namespace environment;
  EnvironmentSetup env;
  env.wind = o.wind.speed_m_s > 0;
  env.current = o.current.speed_m_s > 0;
  check_wind(o.wind, "<wind>", "");
  check_current(o.current, "<current>", "");
  if (!env.wind && !env.current) return env;
  const LoadingCondition loading = design.ship.at_loading(condition.loading_pct);
  env.ship = load_geometry(design, loading, env.wind);
  EnvironmentLoadCase& c = env.load_case;
  c.wind = o.wind;
  c.current = o.current;
  if (env.wind) {
    c.wind_coefficients = o.wind_coefficients ? o.wind_coefficients->at_loading(condition.loading_pct)
                                              : isherwood_wind(design.ship, loading);
    env.wind_speed_10m_m_s = o.wind.speed_at_reference_m_s();
    env.wind_load = coefficient_load(Medium::wind, c.wind_coefficients, env.ship, env.wind_speed_10m_m_s,
                                     o.wind.direction_rad);
    env.notes.push_back("wind coefficients: " + c.wind_coefficients.source);
    if (o.wind.height_m != reference_height_m)
      env.notes.push_back("wind " + num(o.wind.speed_m_s) + " m/s at " + num(o.wind.height_m) + " m is " +
                          num(env.wind_speed_10m_m_s) + " m/s at 10 m (power law, exponent " +
                          num(o.wind.power_law_exponent, 3) + ")");
    env.gusts = o.wind.spectrum != GustSpectrumKind::none;
    if (o.yaw_stiffness_from_coefficient_slope)
      env.stiffness.col(5) -= coefficient_load_yaw_derivative(Medium::wind, c.wind_coefficients, env.ship,
                                                              env.wind_speed_10m_m_s, o.wind.direction_rad);
  }
  if (env.current) {
    const double depth = condition.water_level_m - design.jetty.bottom_level_m;
    c.current_coefficients = o.current_coefficients ? o.current_coefficients->at_loading(condition.loading_pct)
                                                    : ufc_current(design.ship, loading, depth);
    env.current_load = coefficient_load(Medium::current, c.current_coefficients, env.ship, o.current.speed_m_s,
                                        o.current.direction_rad);
    env.notes.push_back("current coefficients: " + c.current_coefficients.source);
    if (o.yaw_stiffness_from_coefficient_slope)
      env.stiffness.col(5) -= coefficient_load_yaw_derivative(Medium::current, c.current_coefficients, env.ship,
                                                              o.current.speed_m_s, o.current.direction_rad);
    if (o.current.linear_damping)
      env.damping = coefficient_damping(Medium::current, c.current_coefficients, env.ship, o.current.speed_m_s,
                                        o.current.direction_rad);
  }
  env.mean_load = env.wind_load + env.current_load;
  return env;
}

DriftForceSpectrum wind_force_spectrum(const EnvironmentSetup& env, double step, std::size_t count) {
  DriftForceSpectrum out;
  out.mu_step_rad_s = step;
  out.s.assign(count, Eigen::Matrix3d::Zero());
  out.method = SlowDriftMethod::newman;  // real co-spectrum only (the layout is shared)
  if (!env.gusts || !(env.wind_speed_10m_m_s > 0)) return out;
  environment::GustSpectrum g;
  g.kind = env.load_case.wind.spectrum;
  g.mean_speed_10m_m_s = env.wind_speed_10m_m_s;
  g.height_m = environment::reference_height_m;
  g.power_law_exponent = env.load_case.wind.power_law_exponent;
  // Quasi-steady linearisation: F' = (2 F / U) u' (gust.hpp), times the aerodynamic admittance
  // chi of the area facing each force (frontal: surge; lateral: sway and yaw).
  const double u10 = env.wind_speed_10m_m_s;
  const environment::GustAdmittance adm = env.load_case.wind.admittance;
  const Eigen::Vector3d a(2.0 * env.wind_load[0] / u10, 2.0 * env.wind_load[1] / u10, 2.0 * env.wind_load[5] / u10);
  for (std::size_t j = 0; j < count; ++j) {
    const double w = step * static_cast<double>(j);
    const double cf = std::sqrt(environment::admittance_squared(adm, w, env.ship.frontal_windage_m2, u10));
    const double cl = std::sqrt(environment::admittance_squared(adm, w, env.ship.lateral_windage_m2, u10));
    const Eigen::Vector3d b(a[0] * cf, a[1] * cl, a[2] * cl);
    out.s[j] = b * b.transpose() * g.density(w);
  }
  out.notes.push_back(std::string("wind gusts: ") + environment::gust_spectrum_name(g.kind) + " spectrum at 10 m, U10 " +
                      num(u10) + " m/s, gust std " + num(std::sqrt(g.variance()), 3) +
                      " m/s; quasi-steady forces 2 F u/U, full coherence" +
                      (adm == environment::GustAdmittance::none
                           ? std::string(", no aerodynamic admittance")
                           : std::string(", aerodynamic admittance ") + environment::gust_admittance_name(adm) +
                                 " (frontal " + num(env.ship.frontal_windage_m2, 4) + " m^2 for surge, lateral " +
                                 num(env.ship.lateral_windage_m2, 4) + " m^2 for sway and yaw)"));
  return out;
}

}  // namespace moorspec::response
