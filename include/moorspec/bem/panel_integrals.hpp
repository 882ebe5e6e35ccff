// Integrals of the Rankine kernel 1/|x - y| and of its gradient over one flat polygonal panel.
//
//   S(x)      = int_P 1/|x - y| dA(y)                [m]
//   grad_x S  = int_P -(x - y)/|x - y|^3 dA(y)        [1] (dimensionless)
//
// Exact evaluation (Hess & Smith 1964; Newman 1986, J. Eng. Math. 20:113-126): with nu the unit
// normal of the panel plane (right-hand rule on the vertex order), w = (x - y0).nu the height of x
// above the plane, and for every edge i (from a to b, length d_i, in-plane outward edge normal m_i)
//   L_i      = int_edge dl / |x - y| = ln((r_a + r_b + d_i)/(r_a + r_b - d_i))
//   Omega    = int_P (y - x).nu / |x - y|^3 dA     (signed solid angle, > 0 seen from the back side)
//   S        = sum_i ((a_i - x).m_i) L_i + w Omega
//   grad_x S = -sum_i m_i L_i + nu Omega            (in-plane part by the divergence theorem)
// Omega is summed over a fan of triangles with the Van Oosterom & Strackee (1983) formula, robust
// for points close to the panel plane. On the panel itself (self influence) the normal derivative
// is discontinuous; `self = true` returns the one-sided limit on the side nu points to, where
// Omega -> -2 pi (so the normal derivative of a source sheet of density sigma jumps by -2 pi sigma).
//
// Far from the panel the integrals are replaced by quadrature (2x2 Gauss on a quadrilateral, 3-point
// rule on a triangle; exact through the quadrupole moment) and, further out, by the one-point
// monopole A/|x - c|. Measured worst relative errors (value and gradient, tests/test_panel_integrals):
// 2.5e-4 for quadrature at R = 3 D (~ (D/R)^4/40) and 1.6e-3 for the monopole at R = 8 D on the
// quadrilateral (D diameter; 18 Dec 2026, the test bounds it by 2e-3).
#pragma once

#include <string>

#include <array>

#include "moorspec/core/core.hpp"

namespace moorspec::bem {

/// A flat panel prepared for integration. Vertices are projected onto the mean plane (through the
/// vertex centroid, normal from the cross product of the diagonals) so that slightly warped
/// quadrilaterals of real meshes are integrated consistently.
struct FlatPanel {
  std::array<Vec3, 4> vertices;       // [m] (n_vertices used)
  int n_vertices = 4;                 // 3 or 4
  Vec3 normal = Vec3::UnitZ();        // unit normal, right-hand rule on the vertex order
  Vec3 centroid = Vec3::Zero();       // [m] area centroid
  double area_m2 = 0.0;
  double diameter_m = 0.0;            // largest distance from the centroid to a vertex, times 2
  std::array<Vec3, 4> gauss_points;   // [m] quadrature points (n_gauss used)
  std::array<double, 4> gauss_weights_m2{};  // area weights, sum = area
  int n_gauss = 4;
};

/// Builds a FlatPanel from 4 vertices (a triangle repeats its third vertex; degenerate edges are
/// removed). Throws ModelError for a panel of (near) zero area.
FlatPanel make_flat_panel(const std::array<Vec3, 4>& vertices_m);

/// The image of a panel under z -> z_factor * z + z_offset_m (z_factor = +1 or -1). A mirror image
/// (z_factor = -1) has its vertex order reversed so that its normal is the mirrored normal.
FlatPanel image_panel_z(const FlatPanel& panel, double z_factor, double z_offset_m);

/// The mirror image y -> -y (vertex order reversed, normal mirrored).
FlatPanel mirror_panel_y(const FlatPanel& panel);

struct RankineIntegral {
  double value_m = 0.0;                 // S [m]
  Vec3 gradient = Vec3::Zero();         // grad_x S [-]
};

/// Exact S and grad_x S. `self`: x lies on the panel (centroid collocation); the gradient is the
/// one-sided limit on the normal side.
RankineIntegral rankine_integral_exact(const FlatPanel& panel, const Vec3& x_m, bool self = false);

/// Quadrature (Gauss points of the panel) and monopole (centroid) approximations.
RankineIntegral rankine_integral_quadrature(const FlatPanel& panel, const Vec3& x_m);
RankineIntegral rankine_integral_monopole(const FlatPanel& panel, const Vec3& x_m);

/// Where the shortcuts take over, measured from the panel centroid in panel diameters.
struct PanelIntegralOptions {
  double exact_within_diameters = 3.0;       // exact below this distance
  double quadrature_within_diameters = 8.0;  // Gauss quadrature below this, monopole beyond
  /// True when every field is usable; otherwise false with "Struct::field = value: rule" in
  /// *why (if non-null). The entry points taking these options call it (core/option_check.hpp).
  bool is_valid(std::string* why) const;
};

/// S and grad_x S with the distance-based choice of method.
RankineIntegral rankine_integral(const FlatPanel& panel, const Vec3& x_m, const PanelIntegralOptions& options,
                                 bool self = false);

}  // namespace moorspec::bem
