#include "moorspec/environment/loads.hpp"

#include <cmath>
#include <sstream>

namespace moorspec::environment {

namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

// Normalising areas and lengths of eq. 4.9 / 4.10: q * (A_surge C1, A_sway C2, A_sway L C6, A_roll H C4).
struct Normalisation {
  double surge_m2, sway_m2, yaw_m3, roll_m3, density;
};

Normalisation normalisation(Medium m, const ShipLoadGeometry& s) {
  if (m == Medium::wind)  // eq. 4.10
    return {s.frontal_windage_m2, s.lateral_windage_m2, s.lateral_windage_m2 * s.lpp_m,
            s.lateral_windage_m2 * s.depth_m, s.air_density_kg_m3};
  // eq. 4.9
  return {s.draft_m * s.beam_m, s.draft_m * s.lpp_m, s.draft_m * s.lpp_m * s.lpp_m,
          s.draft_m * s.lpp_m * s.draft_m, s.water_density_kg_m3};
}

// Load from coefficient values: forces at midship/waterline, moments transported to the CoG.
Vec6 load_from(const CoefficientValues& c, const Normalisation& n, const ShipLoadGeometry& s, double q) {
  Vec6 f = Vec6::Zero();
  f[0] = q * n.surge_m2 * c.surge;
  f[1] = q * n.sway_m2 * c.sway;
  // M_G = M_P + (P - G) x F with P = (midship, centreline, waterline): z-component -lcg F2,
  // x-component -(z_P - z_G) F2 = (KG - T) F2.
  f[3] = q * n.roll_m3 * c.roll + (s.kg_m - s.draft_m) * f[1];
  f[5] = q * n.yaw_m3 * c.yaw - s.lcg_m * f[1];
  return f;
}

}  // namespace

double WindCondition::speed_at_reference_m_s() const {
  return speed_m_s * std::pow(reference_height_m / height_m, power_law_exponent);
}

void check_wind(const WindCondition& w, const std::string& source, const std::string& path) {
  if (!std::isfinite(w.speed_m_s) || w.speed_m_s < 0 || w.speed_m_s >= 100)
    throw InputError(source, path + "speed", "wind speed must be finite in [0, 100) m/s, got " + fmt(w.speed_m_s));
  if (!std::isfinite(w.direction_rad))
    throw InputError(source, path + "direction", "wind direction must be finite [deg, direction the wind blows to]");
  if (!std::isfinite(w.height_m) || !(w.height_m > 0) || w.height_m > 300)
    throw InputError(source, path + "height",
                     "the height of the wind speed above the water must be given in (0, 300] m (the coefficients "
                     "refer to the 10 m speed), got " + fmt(w.height_m));
  if (!std::isfinite(w.power_law_exponent) || w.power_law_exponent < 0 || w.power_law_exponent > 0.5)
    throw InputError(source, path + "profile_exponent", "power-law exponent must be in [0, 0.5]");
}

void check_current(const CurrentCondition& c, const std::string& source, const std::string& path) {
  if (!std::isfinite(c.speed_m_s) || c.speed_m_s < 0 || c.speed_m_s > 10)
    throw InputError(source, path + "speed", "current speed must be finite in [0, 10] m/s, got " + fmt(c.speed_m_s));
  if (!std::isfinite(c.direction_rad))
    throw InputError(source, path + "direction", "current direction must be finite [deg, direction it flows to]");
}

ShipLoadGeometry load_geometry(const Design& d, const LoadingCondition& c, bool need_windage) {
  ShipLoadGeometry g;
  g.lpp_m = d.ship.lpp_m;
  g.beam_m = d.ship.beam_m;
  g.depth_m = d.ship.depth_m;
  g.draft_m = c.draft_m;
  g.frontal_windage_m2 = c.frontal_windage_m2;
  g.lateral_windage_m2 = c.lateral_windage_m2;
  g.lcg_m = c.lcg_m;
  g.kg_m = c.kg_m;
  g.water_density_kg_m3 = d.water_density_kg_m3;
  if (need_windage && (!(g.frontal_windage_m2 > 0) || !(g.lateral_windage_m2 > 0)))
    throw InputError(d.file, "/ship/ballast|laden/frontal_windage_m2, lateral_windage_m2",
                     "wind loads need positive windage areas [m^2] in both loading conditions (found frontal " +
                         fmt(g.frontal_windage_m2) + ", lateral " + fmt(g.lateral_windage_m2) + " m^2 at this loading)");
  return g;
}

Vec6 coefficient_load(Medium m, const CoefficientTable& t, const ShipLoadGeometry& s, double v, double alpha) {
  const Normalisation n = normalisation(m, s);
  return load_from(t.at(alpha), n, s, 0.5 * n.density * v * v);
}

Vec6 coefficient_load_yaw_derivative(Medium m, const CoefficientTable& t, const ShipLoadGeometry& s, double v,
                                     double alpha) {
  // alpha = direction - psi: dF/dpsi = -q A dC/dalpha.
  const Normalisation n = normalisation(m, s);
  return -load_from(t.slope(alpha), n, s, 0.5 * n.density * v * v);
}

Mat6 coefficient_damping(Medium m, const CoefficientTable& t, const ShipLoadGeometry& s, double v, double alpha) {
  Mat6 b = Mat6::Zero();
  if (!(v > 0)) return b;
  const double h = 1e-4 * v;
  auto load_at = [&](double u1, double u2) {
    const double r1 = v * std::cos(alpha) - u1, r2 = v * std::sin(alpha) - u2;  // relative velocity
    return coefficient_load(m, t, s, std::hypot(r1, r2), std::atan2(r2, r1));
  };
  for (int j = 0; j < 2; ++j) {
    const Vec6 plus = j == 0 ? load_at(h, 0) : load_at(0, h);
    const Vec6 minus = j == 0 ? load_at(-h, 0) : load_at(0, -h);
    b.col(j) = -(plus - minus) / (2 * h);
  }
  return b;
}

Vec6 mean_environment_load(const EnvironmentLoadCase& c, const ShipLoadGeometry& s) {
  Vec6 f = Vec6::Zero();
  if (c.wind.speed_m_s > 0)
    f += coefficient_load(Medium::wind, c.wind_coefficients, s, c.wind.speed_at_reference_m_s(), c.wind.direction_rad);
  if (c.current.speed_m_s > 0)
    f += coefficient_load(Medium::current, c.current_coefficients, s, c.current.speed_m_s, c.current.direction_rad);
  return f;
}

}  // namespace moorspec::environment
