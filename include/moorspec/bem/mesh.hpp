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

#include "moorspec/core.hpp"

namespace moorspec::bem {

struct Panel {
  std::array<Vec3, 4> vertices;  // [m]; triangle: vertices[3] == vertices[2]
  Vec3 centroid = Vec3::Zero();  // [m] area centroid
  Vec3 normal = Vec3::UnitZ();   // unit outward normal (into the fluid)
  double area_m2 = 0.0;
};

struct Mesh {
  std::string name;
  std::vector<Panel> panels;
  bool symmetric_y = false;  // stored half is y <= 0, mirrored about y = 0
  /// Recomputes centroid, normal and area of every panel from its vertices.
  void update_geometry();
};

}  // namespace moorspec::bem
