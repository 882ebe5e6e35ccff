// Checks of a wetted-hull panel mesh before it is given to the panel solver or hydrostatics.
//
// Errors (the results would be wrong): normals pointing into the body (negative divergence
// volume), mixed orientations (an edge traversed in the same direction by two panels), holes
// (open edges that are neither on the waterline z = 0 nor, for symmetric_y meshes, on the plane
// y = 0; T-junctions whose open edges are covered by collinear edges are not holes), panels above
// the waterline, degenerate panels (zero area, fewer than three distinct vertices), strongly
// warped quads, a draft deeper than the water. Warnings: sliver gaps (open edges enclosing a
// gap only millimetres wide, as between the blocks of the MSS tanker mesh), moderately warped
// quads, triangles written with collapsed vertices in an unusual slot, edges shared by more than
// two panels, panels too coarse for the shortest wavelength.
//
// Panel numbers in messages are 1-based (as in the file); MeshIssue::panel_index is 0-based.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "moorspec/bem/mesh.hpp"

namespace moorspec::bem {

enum class MeshIssueSeverity { warning, error };

struct MeshIssue {
  MeshIssueSeverity severity = MeshIssueSeverity::error;
  /// Stable identifier: "inward_normals", "mixed_orientation", "hole", "above_waterline",
  /// "sliver_gap", "degenerate_panel", "collapsed_vertices", "warped_panel", "non_manifold_edge",
  /// "deeper_than_water", "coarse_panels", "empty_mesh".
  std::string code;
  std::optional<std::size_t> panel_index;  // 0-based, the first panel concerned
  std::size_t panel_count = 0;             // how many panels (or edges, for holes) are concerned
  std::string message;                     // one line, names the panel (1-based) and the rule
};

struct MeshCheckOptions {
  std::optional<double> water_depth_m;        // flat sea bed at z = -depth; none: deep water
  std::optional<double> min_wave_period_s;    // shortest period of interest, for the resolution check
  double gravity_m_s2 = units::gravity_m_s2;
  /// Panels per wavelength below which a warning is issued. Low-order panel methods need about
  /// 6-8 panels per wavelength for force coefficients within a few per cent (Newman & Lee 2002,
  /// "Boundary-element methods in offshore structure analysis", J. OMAE 124; WAMIT manual ch. 14).
  double min_panels_per_wavelength = 6.0;
  /// Geometric tolerance relative to the largest body dimension (vertex welding, z = 0 and y = 0).
  double relative_tolerance = 1e-6;
  /// Open edges along a common line with opposite directions (T-junctions between non-conforming
  /// mesh blocks) are not holes if they cover each other to within this fraction of the edge
  /// length (a 2 m edge: 4 mm, below the 3-decimal printing of many .gdf files).
  double t_junction_relative_tolerance = 2e-3;
  /// A boundary of open edges whose mean width (|vector area| / half perimeter) is below this
  /// fraction of the median panel size is a sliver gap (warning), otherwise a hole (error).
  double gap_width_fraction = 0.01;
  /// Warp / half-diagonal of a quad: a warning above the first, an error above the second.
  double warp_ratio_warning = 0.05;
  double warp_ratio_error = 0.25;
  /// Area / (longest edge)^2 below which a panel is degenerate.
  double degenerate_area_ratio = 1e-6;
  /// True when every field is usable; otherwise false with "Struct::field = value: rule" in
  /// *why (if non-null). The entry points taking these options call it (core/option_check.hpp).
  bool is_valid(std::string* why) const;
};

struct MeshCheckReport {
  std::vector<MeshIssue> issues;
  std::size_t panel_count = 0;             // stored panels
  double min_z_m = 0.0, max_z_m = 0.0;
  double largest_panel_size_m = 0.0;       // longest edge of any panel
  double median_panel_size_m = 0.0;
  double max_warp_ratio = 0.0;
  std::size_t open_edges_waterline = 0, open_edges_symmetry = 0;
  std::size_t open_edges_hole = 0;    // bounding holes (errors)
  std::size_t open_edges_sliver = 0;  // bounding narrow gaps (warnings)
  double signed_volume_m3 = 0.0;           // VOLZ of the full body (negative: inward normals)
  std::optional<double> shortest_wavelength_m;
  std::optional<double> panels_per_wavelength;  // shortest wavelength / largest panel size

  bool has_errors() const;
  std::size_t error_count() const;
  std::size_t warning_count() const;
};

/// Runs all checks; never throws for a bad mesh (issues are collected in the report).
/// Throws InputError only for invalid options (e.g. depth <= 0).
MeshCheckReport check_mesh(const Mesh& mesh, const MeshCheckOptions& options = {});

/// Runs check_mesh and throws InputError(file, "panel N", message) for the first error.
/// Returns the report (with any warnings) when there is none.
MeshCheckReport require_valid_mesh(const Mesh& mesh, const std::string& file,
                                   const MeshCheckOptions& options = {});

/// Wavelength [m] of a linear wave of period `period_s` in water of depth `depth_m` (none: deep
/// water) from the dispersion relation omega^2 = g k tanh(k h).
double wavelength_m(double period_s, std::optional<double> depth_m, double gravity_m_s2 = units::gravity_m_s2);

}  // namespace moorspec::bem
