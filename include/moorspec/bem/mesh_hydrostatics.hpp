// Hydrostatics of a wetted-hull panel mesh (open at the waterline z = 0).
//
// All quantities follow from surface integrals over the wetted panels by the divergence theorem,
// the waterplane lid z = 0 being implicit (WAMIT v7 manual ch. 3.1 uses the same identities):
//   V = int x n_x dS = int y n_y dS = int z n_z dS          (n outward; the three "forms")
//   int_V x dV = 1/2 int x^2 n_x dS (and likewise y, z)      (centre of buoyancy)
//   int_WP f(x, y) dA = -int_S f(x, y) n_z dS                 (waterplane moments)
// Panels are the flat mean-plane polygons of Mesh::update_geometry. Two quadratures: the
// one-point panel-centroid rule of low-order panel codes (WAMIT's .out/.hst values are reproduced
// by it to ~1e-6 on the MSS tanker, and it is consistent with a solver that evaluates pressure at
// panel centroids), or the exact integral of the degree-2 integrands over each flat panel. Both
// give identical volumes and waterplane area (linear integrands); they differ by O(panel size^2)
// in the second moments (0.25 % in I_T on the tanker). A symmetric_y mesh is integrated as the
// full body. Units SI: m, m^2, m^3, m^4; restoring coefficients N/m, N, N m (per rad).
#pragma once

#include <string>

#include <optional>

#include "moorspec/bem/mesh.hpp"

namespace moorspec::bem {

struct MeshHydrostatics {
  double volume_x_m3 = 0.0;  // int x n_x dS  (WAMIT VOLX)
  double volume_y_m3 = 0.0;  // int y n_y dS  (WAMIT VOLY)
  double volume_z_m3 = 0.0;  // int z n_z dS  (WAMIT VOLZ)
  double volume_m3 = 0.0;    // mean of the three forms (their spread measures mesh closure)
  /// Centre of buoyancy [m]: x_b = int x^2 n_x dS / (2 VOLX), y_b from the y form with VOLY,
  /// z_b from the z form with VOLZ (each coordinate from its own divergence form).
  Vec3 centre_of_buoyancy_m = Vec3::Zero();
  double wetted_area_m2 = 0.0;
  double waterplane_area_m2 = 0.0;                 // A_w
  Vec3 waterplane_centroid_m = Vec3::Zero();       // (LCF x, y_f, 0)
  double waterplane_i_transverse_m4 = 0.0;         // int (y - y_f)^2 dA, about the centroid's x axis
  double waterplane_i_longitudinal_m4 = 0.0;       // int (x - x_f)^2 dA, about the centroid's y axis
  double waterplane_ixy_m4 = 0.0;                  // int (x - x_f)(y - y_f) dA
  /// Waterplane moments about the origin: int y dA, int x dA, int y^2 dA, int x^2 dA, int x y dA.
  double waterplane_sy_m3 = 0.0, waterplane_sx_m3 = 0.0;
  double waterplane_iyy_origin_m4 = 0.0, waterplane_ixx_origin_m4 = 0.0, waterplane_ixy_origin_m4 = 0.0;
  /// Buoyancy moments about the origin: int x dV, int y dV, int z dV [m^4] (each from its form).
  Vec3 buoyancy_moment_m4 = Vec3::Zero();
  double bm_transverse_m = 0.0;     // I_T / V
  double bm_longitudinal_m = 0.0;   // I_L / V
  double keel_z_m = 0.0;            // lowest vertex z [m] (draft = -keel_z_m)
  double kb_m = 0.0;                // z_b - keel_z
  Vec3 min_corner_m = Vec3::Zero(), max_corner_m = Vec3::Zero();  // bounding box of the full body
};

enum class PanelQuadrature {
  panel_centroid,  // f(centroid) * area per panel (WAMIT low-order convention)
  exact_flat,      // exact for polynomials of degree <= 2 on each flat panel (mid-edge rule)
};

struct MeshHydrostaticsOptions {
  PanelQuadrature quadrature = PanelQuadrature::panel_centroid;
  /// True when every field is usable; otherwise false with "Struct::field = value: rule" in
  /// *why (if non-null). The entry points taking these options call it (core/option_check.hpp).
  bool is_valid(std::string* why) const;
};

/// Hydrostatics of the wetted mesh. Throws ModelError if the mesh encloses no positive volume
/// (e.g. inward normals; run check_mesh for a precise diagnosis).
MeshHydrostatics compute_mesh_hydrostatics(const Mesh& mesh, const MeshHydrostaticsOptions& options = {});

struct RestoringOptions {
  Vec3 centre_of_gravity_m = Vec3::Zero();   // in the mesh frame [m]
  double rho_kg_m3 = units::rho_seawater_kg_m3;
  double gravity_m_s2 = units::gravity_m_s2;
  /// Body mass [kg]; default rho * volume_m3 (a freely floating body: weight = buoyancy).
  std::optional<double> mass_kg;
  /// Include the gravity terms -m g z_g (C44, C55) and m g x_g, m g y_g (C46, C56), as WAMIT
  /// does when the .frc gives a centre of gravity. False: pure hydrostatic (buoyancy) part.
  bool include_gravity = true;
  /// True when every field is usable; otherwise false with "Struct::field = value: rule" in
  /// *why (if non-null). The entry points taking these options call it (core/option_check.hpp).
  bool is_valid(std::string* why) const;
};

/// The 6x6 hydrostatic (and gravitational) restoring matrix about the mesh origin, WAMIT's .hst
/// definition (v7 manual eq. 3.6-3.7), dimensional [N/m, N, N m]. Not symmetric in general:
/// C46 = -rho g int x dV + m g x_g while C64 = 0. Divide by rho g (ULEN = 1) to compare with .hst.
Mat6 hydrostatic_restoring_matrix(const MeshHydrostatics& hydrostatics, const RestoringOptions& options = {});

}  // namespace moorspec::bem
