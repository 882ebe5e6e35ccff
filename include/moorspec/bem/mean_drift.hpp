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
// Near field for a body in first-order rigid motion (freely floating, or any prescribed motion),
// mean_drift_near_field_free (Pinkster 1980, Ogilvie 1983; derived again here because the split
// of the hydrostatic pressure is where lever-arm and sign errors live; docs/mean-drift.md sec. 2):
// a body point at rest at x moves to x + X, X = xi + alpha x x (xi, alpha: translation of the
// origin and small rotation, complex amplitudes about the origin = the solver's reference
// point); the normal becomes n + alpha x n. Total first-order potential
// phi = phi_0 + phi_7 + sum_j (i omega xi_j) phi_j, Phi = Re(phi e^{i omega t}),
// p = -rho Phi_t - rho/2 |grad Phi|^2 - rho g z, load on the body F = -int_{S(t)} p n dS,
// M = -int_{S(t)} p (x_t x n) dS about the FIXED origin. Split S(t) at the FIXED plane z = 0:
//  1. Hydrostatic -rho g z over the part S_-(t) of the hull now below z = 0: closed by its cut
//     with z = 0 (where that pressure vanishes) it is Archimedes' rho g V(t) e_z through x_B(t),
//     exactly, at every order: no surge, sway or yaw. Hence no second-order rotation matrix, no
//     mean second-order motion and no hydrostatic "lid" term enters these three components.
//  2. The strip between z = 0 and the free surface zeta at the waterline: p = rho g (zeta - z)
//     to first order, and on any ruled strip the horizontal part of n dS is N dl dz:
//       W1 = -(rho g/2) oint zeta^2 N dl                 mean -(rho g/4) oint |zeta|^2 N dl.
//  3. Dynamic pressure p_d = -rho Phi_t - rho/2 |grad Phi|^2 over S_-(t). In body-fixed terms
//     S_-(t) is the moved mean surface S plus the signed strip of hull points whose rest height
//     lies between 0 and -X_3, where p_d = p_1 = rho g zeta (linear free-surface condition):
//       W2 = +rho g oint zeta X_3 N dl                   mean (rho g/2) oint Re(zeta X_3*) N dl.
//     On the moved S: p_d(x + X) = p_1 - rho X . grad Phi_t - rho/2 |grad Phi|^2 + p_2 (the
//     second-order potential has a zero mean Phi_2t), normal n + alpha x n, lever arm x + X:
//       B = (rho/2) int |grad Phi|^2 (n, x x n) dS          mean (rho/4) |grad phi|^2
//       D = rho int (X . grad Phi_t) (n, x x n) dS          mean (rho/2) Re(X . (i omega grad phi)*)
//       R = alpha x F1 (force),  xi x F1 + alpha x M1 (moment; X x n + x x (alpha x n) =
//           xi x n + alpha x (x x n), Jacobi), with the HYDRODYNAMIC first-order load only:
//           F1 = i omega rho int phi n dS, M1 = i omega rho int phi (x x n) dS (incident +
//           scattered + radiated; = X_exc + (omega^2 A - i omega B) xi).
//     Means <a x b> = Re(a x b*)/2. The yaw lever arm of W1, W2 is x N_y - y N_x.
//  Total = W1 + W2 + B + D + R: the potential-flow pressure load for ANY prescribed motion, the
//  quantity the far-field momentum balance gives; it needs no mass or hydrostatic matrix.
//  Pinkster's form is the same load rearranged: zeta^2 - 2 zeta X_3 = zeta_r^2 - X_3^2 with the
//  relative elevation zeta_r = zeta - X_3, and by the 2-D divergence theorem over the waterplane
//  (rho g/2) oint X_3^2 (N, x N_y - y N_x) dl equals alpha x F_hs and (alpha x M_hs)_z, the
//  first-order buoyancy-plus-gravity load (F_hs = -rho g (int X_3 dA) e_z, M_hs = -(C xi)_{4,5}),
//  so Total = -(rho g/4) oint |zeta_r|^2 N dl + B + D + <alpha x F1t> (+ <xi x F1t + alpha x M1t>
//  for yaw) with the TOTAL first-order load (F1t, M1t) = -omega^2 M xi of a free body. The two
//  agree only when xi solves the free-floating equation with M and C consistent with the mesh
//  (m = rho V) and no external load (an external roll damper B_ext adds its <alpha x M_ext>);
//  the Pinkster form is reported in NearFieldDriftTerms as that check.
//
// Units: per unit incident wave amplitude squared: force [N/m^2], moment [N m/m^2].
#pragma once

#include <string>

#include <cstddef>
#include <vector>

#include "moorspec/bem/green_function.hpp"
#include "moorspec/bem/panel_solver.hpp"
#include "moorspec/core/core.hpp"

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
  /// True when every field is usable; otherwise false with "Struct::field = value: rule" in
  /// *why (if non-null). The entry points taking these options call it (core/option_check.hpp).
  bool is_valid(std::string* why) const;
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

/// Term-by-term breakdown of mean_drift_near_field_free (labels as in the derivation above), per
/// unit amplitude squared [N/m^2, N m/m^2].
struct NearFieldDriftTerms {
  MeanDrift waterline;         ///< W1 = -(rho g/4) oint |zeta|^2 N dl (zeta: wave elevation, not relative)
  MeanDrift waterline_motion;  ///< W2 = (rho g/2) oint Re(zeta X_3*) N dl
  MeanDrift bernoulli;         ///< B = (rho/4) int |grad phi|^2 (n, x x n) dS
  MeanDrift displacement;      ///< D = (rho/2) int Re(X . (i omega grad phi)*) (n, x x n) dS
  MeanDrift rotation;          ///< R = <alpha x F1> (force), <xi x F1 + alpha x M1>_z (yaw), hydrodynamic F1, M1
  MeanDrift total;             ///< W1 + W2 + B + D + R (the returned value)
  /// Pinkster's arrangement: -(rho g/4) oint |zeta - X_3|^2 N dl + B + D + <alpha x F1t>
  /// (+ <xi x F1t + alpha x M1t>_z) with (F1t, M1t) = -omega^2 M xi. Equals `total` for a free
  /// body with mesh-consistent M, C and no external load.
  MeanDrift pinkster;
  /// The parts of `pinkster` that differ from `total`: relative-elevation waterline term and
  /// the rotation term with -omega^2 M xi.
  MeanDrift pinkster_waterline, pinkster_rotation;
};

/// Near-field (pressure-integration) mean drift of a body in first-order rigid motion
/// `motion_per_amplitude` (xi per unit wave amplitude [m/m, rad/m] about the origin, phase as
/// the excitation; e.g. the free-floating RAO) for heading index `heading_index`: surge, sway
/// [N/m^2] and yaw moment about the z-axis through x = y = 0 [N m/m^2] (derivation above).
/// `mass_matrix_about_origin` [kg, kg m, kg m^2] is used only for the Pinkster-form check in
/// `terms`. With xi = 0 this is mean_drift_near_field_fixed. Costs one N_full^2 body-flow pass.
/// ModelError when the solver's reference point is not the origin (xi and the rotational
/// radiation potentials must be about the point the moment is taken about), for a result
/// without diffraction or a bad index, or when the mesh has no waterline edges.
MeanDrift mean_drift_near_field_free(const PanelSolver& solver, const GreenFunction& green,
                                     const FrequencyResult& result, std::size_t heading_index,
                                     const Vec6c& motion_per_amplitude, const Mat6& mass_matrix_about_origin,
                                     NearFieldDriftTerms* terms = nullptr);

}  // namespace moorspec::bem
