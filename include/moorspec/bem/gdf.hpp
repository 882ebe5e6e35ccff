// Reading and writing panel meshes: WAMIT low-order geometry files (.gdf) and HAMS hull meshes
// (.pnl).
//
// WAMIT .gdf (low order, WAMIT v7 manual ch. 6.1): line 1 a title; line 2 ULEN and GRAV; line 3
// ISX and ISY; line 4 NPAN; then 4 vertices (12 numbers x y z) per panel in free format, possibly
// split over lines in any way. Vertices are ordered counter-clockwise seen from the fluid, so the
// right-hand-rule normal points out of the body (the Mesh convention). Coordinates are
// dimensional [m]; ULEN is WAMIT's length scale for non-dimensional outputs and does NOT scale
// them. ISY = 1: the body is symmetric about y = 0 and only one half is stored; ISX = 1 likewise
// about x = 0.
//
// HAMS .pnl (HAMS SourceCode input, certification-test files): "# Number of Panels, Nodes,
// X-Symmetry and Y-Symmetry" then one line "NPAN NNODE ISX ISY"; a node block "node x y z" and a
// panel block "panel nvert n1 n2 n3 [n4]", each between "#Start Definition ..." and
// "#End Definition ..." lines; normals outward by the right-hand rule.
//
// Both readers return the moorspec normal form: symmetric_y meshes store the y <= 0 half
// (a file holding the y >= 0 half is mirrored, vertex order reversed so normals stay outward),
// x-symmetric files are expanded to the full length, and geometry is updated. Malformed files
// raise InputError naming the file, the line (or panel) and the rule broken.
#pragma once

#include <string>

#include "moorspec/bem/mesh.hpp"

namespace moorspec::bem {

/// What a mesh file said about itself, beyond the panels.
struct MeshFileInfo {
  std::string title;                            // .gdf line 1 / .pnl first line, trimmed
  double ulen_m = 1.0;                          // WAMIT length scale (1 for .pnl)
  double gravity_m_s2 = units::gravity_m_s2;    // GRAV from the .gdf
  bool x_symmetry_in_file = false;              // ISX = 1 (expanded by the reader)
  bool y_symmetry_in_file = false;              // ISY = 1 (mesh.symmetric_y)
  bool mirrored_from_positive_y = false;        // stored half was y >= 0, mirrored to y <= 0
  std::size_t panels_in_file = 0;               // NPAN as stored (before x expansion)
};

/// Reads a WAMIT low-order .gdf file. Throws InputError (file, "line N" or "panel N", rule).
Mesh read_gdf(const std::string& path, MeshFileInfo* info = nullptr);

/// Parses .gdf text; `source_name` is used in error messages.
Mesh parse_gdf(const std::string& text, const std::string& source_name, MeshFileInfo* info = nullptr);

struct GdfWriteOptions {
  std::string title;                            // default: mesh.name or "moorspec mesh"
  double ulen_m = 1.0;
  double gravity_m_s2 = units::gravity_m_s2;
  /// Symmetric meshes are written with ISY = 1 as the y >= 0 half (the half used by the WAMIT
  /// files in the verification data, e.g. the MSS tanker); set false to write the y <= 0 half
  /// as stored.
  bool write_positive_y_half = true;
  /// True when every field is usable; otherwise false with "Struct::field = value: rule" in
  /// *why (if non-null). The entry points taking these options call it (core/option_check.hpp).
  bool is_valid(std::string* why) const;
};

/// The .gdf text of a mesh (ISX = 0; ISY = 1 when mesh.symmetric_y).
std::string format_gdf(const Mesh& mesh, const GdfWriteOptions& options = {});

/// Writes a .gdf file; InputError if the file cannot be written.
void write_gdf(const Mesh& mesh, const std::string& path, const GdfWriteOptions& options = {});

/// Reads a HAMS .pnl hull mesh (triangles and quads). Throws InputError naming file and line.
Mesh read_hams_pnl(const std::string& path, MeshFileInfo* info = nullptr);

/// Parses .pnl text; `source_name` is used in error messages.
Mesh parse_hams_pnl(const std::string& text, const std::string& source_name,
                    MeshFileInfo* info = nullptr);

/// Reads a mesh by extension: ".gdf" (WAMIT) or ".pnl" (HAMS), case-insensitive.
Mesh read_mesh_file(const std::string& path, MeshFileInfo* info = nullptr);

}  // namespace moorspec::bem
