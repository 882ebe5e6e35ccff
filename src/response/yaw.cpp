#include "moorspec/response/yaw.hpp"
#include "moorspec/core/option_check.hpp"

#include <cmath>
#include <sstream>

#include "moorspec/mooring/design.hpp"
#include "moorspec/mooring/statics.hpp"

namespace moorspec::yaw {

namespace {
std::string num(double v, int p = 2) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(p);
  o << v;
  return o.str();
}
}  // namespace

double mean_max_factor_eq812(double cycles) {
  // Eq. 8.12: X6,max,rms = sqrt(2 sigma^2 ln N + 0.577 * 2 sigma^2), divided by X6,s = 2 sigma (8.7).
  return std::sqrt(2.0 * std::log(cycles) + 2.0 * 0.5772156649) / 2.0;
}

double tp_for_yaw(double yaw_significant_deg, double depth_m, double direction_deg, double hs_m, double c_yaw) {
  const double angle = std::abs(direction_deg - 180.0);
  const double product = yaw_significant_deg / (c_yaw * depth_m * angle * hs_m);  // Tp (Tp - 8)
  return 4.0 + std::sqrt(16.0 + product);
}

double natural_frequency_rad_s(double k66, double i66, double a66) { return std::sqrt(k66 / (i66 + a66)); }

Estimate estimate_yaw(const EstimateInputs& in) {
  if (!(in.depth_m > 0) || !std::isfinite(in.depth_m))
    throw InputError("<command line>", "--depth", "expected a water depth > 0 [m]");
  if (!(in.tp_s > 8.0) || !std::isfinite(in.tp_s))
    throw InputError("<command line>", "--tp", "expected a peak period > 8 s (eq. 8.6 has the factor Tp - 8 s)");
  if (!(in.hs_m >= 0) || !std::isfinite(in.hs_m))
    throw InputError("<command line>", "--hs", "expected a significant wave height >= 0 [m]");
  if (!(std::abs(in.direction_deg) <= 720.0))
    throw InputError("<command line>", "--direction", "expected a direction in [-720, 720] deg, got " + format_option_value(in.direction_deg));
  if (!(in.c_yaw > 0.0 && in.c_yaw <= 1e-3))
    throw InputError("<command line>", "--c-yaw", "expected C_yaw in (0, 1e-3] m^-2 s^-2 (report 8.2.2: 7.5e-6), got " +
                                                    format_option_value(in.c_yaw));
  if (!std::isfinite(in.duration_s) || !(in.duration_s > 0.0))
    throw InputError("<command line>", "duration_s", "expected a duration > 0 s, got " + format_option_value(in.duration_s));
  if (in.tz_s && !(*in.tz_s > 0 && std::isfinite(*in.tz_s))) throw InputError("<command line>", "--tz", "expected a zero-crossing period > 0 [s]");
  Estimate e;
  const double dir = wrap_degrees_360(in.direction_deg);
  // Off-head angle for the head-on windows; waves from aft are mirrored onto them (report 8.2.2:
  // 10-20 % larger yaw from aft: the upper end is applied, in keeping with an upper-limit estimate).
  double off_head = std::abs(dir - 180.0);
  const double off_stern = std::min(dir, 360.0 - dir);
  if (off_stern < off_head) {
    off_head = off_stern;
    e.aft_factor = 1.2;
    e.warnings.push_back(warning("waves_from_aft", "yaw estimate", "waves from aft: eq. 8.6 was derived for waves from forward; the report finds 10-20 % larger "
                         "yaw from aft, 20 % applied (outside the validated range)"));
  }
  if (off_head < 10.0)
    e.warnings.push_back(warning("direction_near_head_on", "yaw estimate", "direction within 10 deg of head/stern-on (" + num(off_head, 1) +
                         " deg off): eq. 8.6 underestimates here because of directional spreading (report 8.2.3)"));
  else if (off_head > 50.0)
    e.warnings.push_back(warning("direction_outside_validity", "yaw estimate", "direction " + num(off_head, 1) + " deg off head-on is outside the validity range of eq. 8.6 "
                         "(130-170 deg and 190-225 deg)"));
  else if (e.aft_factor == 1.0 && dir > 225.0)
    e.warnings.push_back(warning("direction_outside_validity", "yaw estimate", "direction " + num(dir, 1) + " deg is outside the validity range 190-225 deg of eq. 8.6"));
  if (in.tp_s < 12.0 || in.tp_s > 22.0)
    e.warnings.push_back(warning("period_outside_validity", "yaw estimate", "Tp = " + num(in.tp_s, 1) + " s is outside the validity range 12-22 s of eq. 8.6"));
  const double dmin = in.draft_m ? 1.25 * *in.draft_m : 14.0, dmax = in.draft_m ? 2.0 * *in.draft_m : 22.0;
  if (in.depth_m < dmin || in.depth_m > dmax)
    e.warnings.push_back(warning("depth_outside_validity", "yaw estimate", "depth " + num(in.depth_m, 2) + " m is outside the validity range " + num(dmin, 1) + "-" +
                         num(dmax, 1) + " m (1.25 T to 2 T) of eq. 8.6"));
  if (in.lpp_m && (*in.lpp_m < 230.0 || *in.lpp_m > 290.0))
    e.warnings.push_back(warning("ship_outside_validity", "yaw estimate", "eq. 8.6 is valid for ~125,000 m3 LNG carriers (Lpp ~259 m); this ship has Lpp " +
                         num(*in.lpp_m, 1) + " m"));
  // Eq. 8.6
  e.yaw_significant_deg = e.aft_factor * in.c_yaw * in.depth_m * off_head * in.tp_s * (in.tp_s - 8.0) * in.hs_m;
  e.yaw_std_deg = e.yaw_significant_deg / 2.0;  // eq. 8.7
  e.tz_used_s = in.tz_s ? *in.tz_s : in.tp_s;
  if (!in.tz_s)
    e.warnings.push_back(note("tz_assumed", "yaw estimate", "no --tz given: the yaw response zero-crossing period is taken as Tp (narrow-banded yaw near "
                         "the swell peak); N = " + num(in.duration_s / e.tz_used_s, 1)));
  e.cycles = in.duration_s / e.tz_used_s;
  if (e.cycles <= 1.0)
    throw InputError("<command line>", "--tz", "fewer than one cycle per 10 minutes: eq. 8.12 needs N > 1");
  e.mean_max_factor = mean_max_factor_eq812(e.cycles);  // eq. 8.12 with 8.7 (8.13 is the N = 35 case)
  e.yaw_mean_max_10min_deg = e.mean_max_factor * e.yaw_significant_deg;
  e.warnings.push_back(note("upper_limit_estimate", "yaw estimate", "upper-limit estimate: a more favourable mooring stiffness can reduce yaw by 30-60 % (report 8.2.3)"));
  return e;
}

std::vector<BreastLineEstimate> breast_line_estimates(const Design& design, const Equilibrium& eq, const Estimate& y) {
  std::vector<BreastLineEstimate> out;
  const double x6s_rad = units::to_rad(y.yaw_significant_deg);
  for (std::size_t i = 0; i < eq.lines.size(); ++i) {
    const LineState& s = eq.lines[i];
    if (s.group.find("breast") == std::string::npos) continue;
    BreastLineEstimate b;
    b.id = s.id;
    b.group = s.group;
    b.pretension_N = s.tension_N;
    const Vec3 e = (s.hook_m - s.fairlead_m) / s.distance_m;
    b.lateral_stiffness_N_m = s.axial_stiffness_N_m * std::abs(e.y());
    const Vec3& f = design.lines[i].fairlead_from_keel_midship_m;
    b.fairlead_x_m = f.x() - eq.loading.lcg_m;
    b.dynamic_significant_N = b.lateral_stiffness_N_m * x6s_rad * std::abs(b.fairlead_x_m);
    b.force_significant_N = b.pretension_N + b.dynamic_significant_N;  // eq. 8.10
    b.mean_max_10min_variation_N = y.mean_max_factor * b.dynamic_significant_N;
    b.mean_max_10min_N = b.pretension_N + b.mean_max_10min_variation_N;
    b.jacobian_dynamic_significant_N = std::abs(s.tension_jacobian[5]) * x6s_rad;
    out.push_back(b);
  }
  return out;
}

}  // namespace moorspec::yaw
