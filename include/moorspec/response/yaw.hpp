// Quick yaw estimator (report chapter 8): the linear mass-spring yaw model (eq. 8.3-8.5) and the
// empirical C_yaw expression (eq. 8.6) with the breast-line force estimate (eq. 8.10) and the
// 10-minute mean maximum (eq. 8.11-8.13).
//
// Eq. 8.6: X6,s = C_yaw * d * |theta - 180 deg| * Tp (Tp - 8 s) * Hs, with X6,s in degrees when
// |theta - 180| is in degrees, d and Hs in m, Tp in s, C_yaw = 7.5e-6 m^-2 s^-2. An upper-limit
// estimate for ~125,000 m3 LNG carriers in swell (stiffness of the mooring "most unfavourable").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "moorspec/core/core.hpp"
#include "moorspec/core/diagnostics.hpp"

namespace moorspec {

struct Equilibrium;
struct Design;

namespace yaw {

inline constexpr double kCyawReport = 7.5e-6;  // [m^-2 s^-2], report 8.2.2

struct EstimateInputs {
  double depth_m = 0.0;
  double direction_deg = 0.0;    // where waves travel to, stern-on 0, head-on 180
  double tp_s = 0.0;             // JONSWAP swell peak period
  double hs_m = 0.0;             // JONSWAP swell significant height
  std::optional<double> tz_s;    // zero-crossing period of the yaw response (for N in eq. 8.12)
  std::optional<double> draft_m; // for the depth validity range (1.25 T .. 2 T)
  std::optional<double> lpp_m;   // for the ship-size validity check
  double c_yaw = kCyawReport;
  double duration_s = 600.0;     // 10-minute intervals
};

struct Estimate {
  double yaw_significant_deg = 0.0;   // X6,s (eq. 8.6), = 2 sigma (eq. 8.7)
  double yaw_std_deg = 0.0;           // sigma = X6,s / 2
  double cycles = 0.0;                // N = duration / Tz
  double tz_used_s = 0.0;
  double mean_max_factor = 0.0;       // X6,max,rms / X6,s from eq. 8.12 with N (1.44 for N = 35)
  double yaw_mean_max_10min_deg = 0.0;
  double aft_factor = 1.0;            // 1.2 when waves come from aft (report: 10-20 % more)
  Diagnostics warnings;
};

/// Eq. 8.6 with the validity checks of 8.2.3, eq. 8.7 and eq. 8.12 (N from the zero-crossing
/// period; when no Tz is given, Tz = Tp is assumed — the yaw response of a ship whose natural period
/// is near the swell peak is narrow-banded at the peak: run 4e-2 had yaw T2 = 17.0 s at Tp = 16.8 s).
Estimate estimate_yaw(const EstimateInputs& in);

/// The factor X6,max,rms / X6,s of eq. 8.12 with X6,s = 2 sigma: sqrt(2 ln N + 2 * 0.5772) / 2.
double mean_max_factor_eq812(double cycles);

/// Wave period Tp [s] for which eq. 8.6 gives X6,s with the other inputs fixed (the positive root
/// of Tp (Tp - 8) = X6,s / (C d |theta - 180| Hs)); used to check the report's Table 8.6.
double tp_for_yaw(double yaw_significant_deg, double depth_m, double direction_deg, double hs_m,
                  double c_yaw = kCyawReport);

/// Natural yaw frequency of the mass-spring model (eq. 8.5) [rad/s]: sqrt(k66 / (I66 + a66)) with
/// k66 [N m/rad], I66 = rho V kzz^2 [kg m^2], a66 [kg m^2].
double natural_frequency_rad_s(double k66_N_m_rad, double i66_kg_m2, double a66_kg_m2);

struct BreastLineEstimate {
  int id = 0;
  std::string group;
  double pretension_N = 0.0;
  double lateral_stiffness_N_m = 0.0;    // k_i of eq. 8.10: axial stiffness times |e_y| at the fairlead
  double fairlead_x_m = 0.0;             // x_i: fairlead x from the CoG
  double dynamic_significant_N = 0.0;    // k_i X6,s x_i
  double force_significant_N = 0.0;      // eq. 8.10: pretension + k_i X6,s x_i
  double mean_max_10min_variation_N = 0.0;  // factor of eq. 8.12/8.13 times the dynamic part
  double mean_max_10min_N = 0.0;
  double jacobian_dynamic_significant_N = 0.0;  // |dT/dyaw| X6,s from the full tangent (for comparison)
};

/// Eq. 8.10 for the lines of an equilibrium whose group contains "breast".
std::vector<BreastLineEstimate> breast_line_estimates(const Design& design, const Equilibrium& eq,
                                                      const Estimate& yaw);

}  // namespace yaw
}  // namespace moorspec
