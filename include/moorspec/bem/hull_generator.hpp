// Panel meshes of simple bodies (box, vertical cylinder, sphere) and a parametric hull for the
// LNG carriers of the source report (Table 6.1, Appendix E), tuned to their particulars.
//
// All meshes are the mean wetted surface in the WAMIT body frame: x forward, y to port, z up,
// z = 0 on the still waterline, origin on the centreline; hulls have their origin at midship
// (station 10 of 20, half-way between the perpendiculars). Outward normals, flat quads
// (triangles where a row of vertices collapses). symmetric_y meshes store the y <= 0 half.
//
// The hull surface is the half-breadth y(x, z), z above the keel [m]:
//   y(x, z) = B/2 * M(z) * A(x, z)
// M(z): the midship section, a rectangle with a circular bilge of radius R_b (from the midship
//       coefficient, C_M = 1 - 2 (1 - pi/4) R_b^2 / (B T_design));
// A(x, z) = 1 in the parallel midbody and 1 - u^p(z) in the entrance and run, u in [0, 1] the
//       distance from the shoulder divided by the entrance (run) length, so the waterlines are
//       tangent to the midbody at the shoulders and close on the centreplane at the
//       perpendiculars (stem and stern post);
// p(z) = p_wl * (k + (1 - k) * min(z / T_design, 1)^e): the waterline fullness exponent p_wl at
//       and above the design waterline, smaller near the keel (k = keel_fullness in (0, 1]),
//       giving U/V-shaped end sections (e = section_exponent).
// fit_hull() tunes the entrance length, run length and p_wl so that the displacement volume
// (C_B), LCB and either the waterplane coefficient or the transverse metacentre KM_T (hence GM_T
// for a given KG, through BM_T = I_T / V and KB) match the targets at the design draft; the other
// drafts follow from the same surface. Not modelled: bulbous bow, transom immersion, stern
// cut-up, flare above the waterline (the hull is wall-sided above the design waterline).
#pragma once

#include <optional>
#include <string>

#include "moorspec/bem/mesh.hpp"

namespace moorspec::bem {

// ---------------------------------------------------------------- simple bodies (tests, checks)

/// Rectangular barge L x B x T [m], centred on the origin, open at z = 0. n_length, n_beam,
/// n_draft: panels along each edge (>= 1). symmetric_y stores the y <= 0 half.
Mesh make_box_mesh(double length_m, double beam_m, double draft_m, int n_length, int n_beam, int n_draft,
                   bool symmetric_y = false);

/// Truncated vertical circular cylinder of radius R and draft T [m] (axis z, bottom disk),
/// vertices on the circle (inscribed polygon of n_around sides over the full circle).
Mesh make_vertical_cylinder_mesh(double radius_m, double draft_m, int n_around, int n_radial, int n_draft,
                                 bool symmetric_y = false);

/// Sphere of radius R centred at (0, 0, centre_z) [m], vertices on the sphere; n_polar panels
/// from pole to pole, n_around around the z axis (full circle). With lower_half_only the mesh is
/// the hemisphere below the equator (a floating hemisphere when centre_z = 0); otherwise the
/// whole sphere (submerged when centre_z < -R).
Mesh make_sphere_mesh(double radius_m, double centre_z_m, int n_polar, int n_around, bool lower_half_only,
                      bool symmetric_y = false);

// ---------------------------------------------------------------- parametric ship hull

struct HullEndShape {
  double keel_fullness = 0.6;     // k = p(keel) / p_wl in (0, 1]: smaller -> finer near the keel
  double section_exponent = 0.5;  // e > 0: how fast the fullness rises from keel to waterline
};

/// Principal particulars and targets of a ship (read from a hull JSON file).
struct HullParticulars {
  std::string name;
  std::string source;           // where the numbers come from (free text)
  double lpp_m = 0.0;
  double beam_m = 0.0;
  double depth_m = 0.0;         // moulded depth (the hull is generated up to it)
  double design_draft_m = 0.0;  // targets apply at this draft
  double block_coefficient = 0.0;                // V / (Lpp B T) at the design draft
  std::optional<double> midship_coefficient;     // exactly one of these two
  std::optional<double> bilge_radius_m;
  double target_lcb_m = 0.0;                     // LCB forward of midship [m]
  std::optional<double> target_waterplane_coefficient;  // exactly one of these two
  std::optional<double> target_km_transverse_m;          // KM_T above keel [m]
  HullEndShape bow, stern;
};

/// Reads and validates a hull JSON file (keys: see docs/hull-and-mesh.md). InputError with the
/// JSON path and rule for anything missing, unknown or out of range.
HullParticulars read_hull_particulars(const std::string& path);
/// The same from JSON text; `source_name` is used in messages.
HullParticulars parse_hull_particulars(const std::string& json_text, const std::string& source_name);

/// The shape parameters tuned by fit_hull.
struct HullShape {
  double entrance_length_m = 0.0;   // forward shoulder to FP
  double run_length_m = 0.0;        // AP to aft shoulder
  double waterline_exponent = 2.0;  // p_wl
  double bilge_radius_m = 0.0;
};

/// Hydrostatics of the exact (smooth) hull surface at a draft, by Gauss-Legendre quadrature of
/// the sections (independent of any panel mesh). Lengths from midship (+ forward) and the keel.
struct HullSurfaceHydrostatics {
  double draft_m = 0.0;
  double volume_m3 = 0.0;
  double lcb_m = 0.0;          // forward of midship
  double kb_m = 0.0;           // above keel
  double waterplane_area_m2 = 0.0;
  double lcf_m = 0.0;          // forward of midship
  double i_transverse_m4 = 0.0;
  double i_longitudinal_m4 = 0.0;  // about the centre of flotation
  double bm_transverse_m = 0.0;
  double km_transverse_m = 0.0;
  double block_coefficient = 0.0;
  double waterplane_coefficient = 0.0;
  double midship_coefficient = 0.0;
};

class ParametricHull {
 public:
  ParametricHull(HullParticulars particulars, HullShape shape);

  /// Half-breadth y(x, z) [m] at x forward of midship [m], z above the keel [m] (0 outside the
  /// hull length); z above the moulded depth is clamped to it.
  double half_breadth_m(double x_m, double z_above_keel_m) const;

  HullSurfaceHydrostatics surface_hydrostatics(double draft_m) const;

  const HullParticulars& particulars() const { return particulars_; }
  const HullShape& shape() const { return shape_; }

 private:
  double fullness_exponent(double z_above_keel_m, const HullEndShape& end) const;
  HullParticulars particulars_;
  HullShape shape_;
};

struct HullFitOptions {
  int max_iterations = 60;
  double volume_tolerance = 1e-6;   // relative
  double lcb_tolerance_m = 1e-4;
  double waterplane_tolerance = 1e-6;  // on C_WP, or KM_T / B
  /// True when every field is usable; otherwise false with "Struct::field = value: rule" in
  /// *why (if non-null). The entry points taking these options call it (core/option_check.hpp).
  bool is_valid(std::string* why) const;
};

struct HullFitResult {
  ParametricHull hull;
  bool converged = false;
  int iterations = 0;
  HullSurfaceHydrostatics at_design_draft;
  std::string message;  // why it stopped (targets met, or which bound / residual limited it)
};

/// Tunes entrance and run lengths and the waterline exponent to the targets (Levenberg-Marquardt
/// on the surface hydrostatics from a few starts, bounded: each end 3-60 % of Lpp, together at
/// most 98 %, 1 <= p_wl <= 12). If the given end-section fullness makes the targets unreachable,
/// the keel fullness of both ends is scaled as a fourth unknown (reported in `message`; the
/// hull's particulars() then hold the values used). Throws ModelError if the targets cannot be
/// met within 1e-3 (relative).
HullFitResult fit_hull(const HullParticulars& particulars, const HullFitOptions& options = {});

struct HullMeshOptions {
  double draft_m = 0.0;
  int panels_length = 60;    // stations along the Lpp (>= 4)
  int panels_girth = 20;     // around the half girth, keel to waterline (>= 3)
  /// 0: uniform stations; 1: full cosine spacing (finest at the perpendiculars).
  double end_clustering = 0.6;
  /// Relative weight of the bilge arc when girth panels are shared out by length (> 1: finer).
  double bilge_refinement = 2.0;
  /// True when every field is usable; otherwise false with "Struct::field = value: rule" in
  /// *why (if non-null). The entry points taking these options call it (core/option_check.hpp).
  bool is_valid(std::string* why) const;
};

/// Structured quad mesh of the wetted half hull (symmetric_y) at a draft, z = 0 on the waterline,
/// x from midship. Rows of vertices that collapse at the stem/stern post become triangles.
Mesh mesh_hull(const ParametricHull& hull, const HullMeshOptions& options);

}  // namespace moorspec::bem
