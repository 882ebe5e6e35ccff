// Panel meshes of the mean wetted hull for the panel method (bem module).
//
// Flat quadrilateral (or triangular: fourth vertex repeated) panels, vertices ordered so that the
// normal computed by the right-hand rule points OUT of the body into the fluid. Coordinates in
// metres in the body frame of the hydrodynamic database: x forward, y to port, z up, z = 0 on the
// still waterline (WAMIT convention). When `symmetric_y` is true only the half with y <= 0 is
// stored and the other half is its mirror image y -> -y.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "moorspec/core/core.hpp"

namespace moorspec::bem {

struct Panel {
  std::array<Vec3, 4> vertices;  // [m]; triangle: vertices[3] == vertices[2]
  Vec3 centroid = Vec3::Zero();  // [m] area centroid
  Vec3 normal = Vec3::UnitZ();   // unit outward normal (into the fluid)
  double area_m2 = 0.0;
  /// Out-of-plane distance of the vertices from the mean plane [m] (0 for triangles and flat
  /// quads). Set by Mesh::update_geometry; mesh checks reject panels whose warp is large
  /// compared with their size.
  double warp_m = 0.0;
};

struct Mesh {
  std::string name;
  std::vector<Panel> panels;
  bool symmetric_y = false;  // stored half is y <= 0, mirrored about y = 0
  /// Recomputes centroid, normal, area and warp of every panel from its vertices.
  ///
  /// A quadrilateral is replaced by its mean plane (Hess & Smith 1964): the normal is the unit
  /// vector of the cross product of the diagonals (v3 - v1) x (v4 - v2), which for a flat quad is
  /// the right-hand-rule normal and for a warped quad is the normal of the plane equidistant
  /// from all four vertices; the area is half the length of that cross product (the exact vector
  /// area of the quad, i.e. its projection on the mean plane); the centroid is the area centroid
  /// of the projection on the mean plane. A triangle (vertices[3] == vertices[2]) is handled by
  /// the same formulas exactly. A degenerate panel (zero vector area) gets area 0 and a zero
  /// normal; check_mesh() (mesh_checks.hpp) reports it, the panel solver must not be given one.
  void update_geometry();

  /// Number of panels actually stored (the y <= 0 half when symmetric_y).
  std::size_t size() const { return panels.size(); }

  /// The full body: for a symmetric_y mesh, the stored half plus its mirror image y -> -y with
  /// the vertex order reversed so that normals stay outward; otherwise a copy. Geometry updated.
  Mesh full_body() const;
};

/// Updates one panel's centroid, normal, area and warp (see Mesh::update_geometry).
void update_panel_geometry(Panel& panel);

/// The mirror image of a panel in the plane y = 0 (vertex order reversed: normal stays outward).
Panel mirror_panel_y(const Panel& panel);
/// The mirror image of a panel in the plane x = 0 (vertex order reversed: normal stays outward).
Panel mirror_panel_x(const Panel& panel);

}  // namespace moorspec::bem
