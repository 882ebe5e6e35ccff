// Mean (second-order, time-averaged) wave drift force and yaw moment in regular waves, finite or
// infinite depth, from a solved panel-method frequency (bem module; docs/mean-drift.md).
//
// Two independent evaluations of the same second-order potential theory (mean pressure
// p = -rho/2 |grad Phi|^2 - rho g z, mean free surface at z = 0, no second-order potential):
//
// Far field (momentum and angular-momentum balance on a control cylinder r -> inf; Maruo 1960,
// Newman 1967, extended here to finite depth). With a(theta) the far-field elevation of the
// total disturbance (scattered + radiated, per unit incident amplitude),
//     eta_d ~ a(theta) e^{-ikr} / sqrt(kr),     n = c_g / c,
//   F   = -(rho g n / (2k))  [ int |a|^2 e_r dtheta + 2 sqrt(2 pi) Re(e^{i pi/4} a*(beta)) e_beta ]
//   M_z = -(rho g n / k^2)   [ 1/2 int Im(a a'*) dtheta + sqrt(2 pi) Re(e^{-i pi/4} a'*(beta)) ]
// (a' = da/dtheta; moment about the vertical axis through x = y = 0 of the mesh frame). The
// depth enters only through n and a: the depth-integrated mean momentum flux of a plane wave in
// this theory is E n along its direction with no isotropic part (the -rho/2 |grad Phi|^2 pressure
// and the rho g eta^2/2 free-surface term cancel the transverse flux exactly; docs/mean-drift.md).
// The cross terms come from stationary phase at theta = beta.
//
// Near field (direct pressure integration) for a FIXED body, the independent check:
//   F_k = (rho/4) int_S |grad phi|^2 n_k dS  -  (rho g/4) oint_WL |zeta|^2 N_k dl ,
// phi = phi_0 + phi_7 (incident + scattered), zeta = -(i omega/g) phi on the waterline, n the
// normal into the fluid, N_k the horizontal unit normal at the waterline (k = 1, 2) and its
// moment arm (x N_y - y N_x) for k = 6. Low-order panels converge slowly here (velocity at
// centroids, waterline from the top panels), so this is a verification tool, not the default.
//
// Units: per unit incident wave amplitude squared: force [N/m^2], moment [N m/m^2].
#pragma once

#include <cstddef>
#include <vector>

#include "moorspec/bem/green_function.hpp"
#include "moorspec/bem/panel_solver.hpp"
#include "moorspec/core.hpp"

namespace moorspec::bem {

/// Mean drift per unit amplitude squared: surge and sway force [N/m^2] and yaw moment about the
/// z-axis through x = y = 0 of the mesh frame [N m/m^2].
struct MeanDrift {
  double surge_N_m2 = 0.0;
  double sway_N_m2 = 0.0;
  double yaw_Nm_m2 = 0.0;
};

struct FarFieldDriftOptions {
  /// Angles of the periodic trapezoidal rule over [0, 2 pi) (spectrally accurate; must resolve
  /// the far-field pattern, whose angular bandwidth is about k times the body length).
  int n_theta = 360;
};

/// Far-field mean drift of heading index `heading_index` of `result` (solved by `solver` with
/// diffraction). `motion_per_amplitude`: body motions per unit amplitude [m/m, rad/m] about the
/// solver's reference point (their radiated waves are added), nullptr: fixed body. ModelError for
/// a result without diffraction, an index out of range or n_theta < 8.
MeanDrift mean_drift_far_field(const PanelSolver& solver, const FrequencyResult& result, std::size_t heading_index,
                               const Vec6c* motion_per_amplitude = nullptr, const FarFieldDriftOptions& options = {});

/// One edge of the mean waterline: a hull panel edge with both ends on z = 0.
struct WaterlineEdge {
  int panel = 0;               ///< index into PanelSolver::full_body_panels()
  Vec3 midpoint_m = Vec3::Zero();
  double length_m = 0.0;
  Eigen::Vector2d normal = Eigen::Vector2d::Zero();  ///< horizontal unit normal into the fluid
};

/// Waterline edges of the full body. Vertices count as on z = 0 within 1 % of the panel size
/// (FlatPanel projects warped quadrilaterals onto their mean plane). ModelError for a waterline
/// edge on a horizontal panel.
std::vector<WaterlineEdge> waterline_edges(const PanelSolver& solver);

/// Near-field (pressure-integration) mean drift of the FIXED body for heading index
/// `heading_index`; `green` is the Green function `result` was solved with. Costs one
/// N_full^2 velocity evaluation (PanelSolver::body_velocity). ModelError when the mesh has no
/// waterline edges (a submerged body is fine: then there is no waterline term, but say so by
/// passing allow_no_waterline = true).
MeanDrift mean_drift_near_field_fixed(const PanelSolver& solver, const GreenFunction& green,
                                      const FrequencyResult& result, std::size_t heading_index,
                                      bool allow_no_waterline = false);

}  // namespace moorspec::bem
