// Interior free-surface ("lid") meshes for irregular-frequency removal (bem module).
//
// The lid covers the waterplane of a hull mesh: flat panels on z = 0 inside the waterline, for
// PanelSolverOptions::lid (panel_solver.hpp, docs/panel-method.md "Irregular-frequency removal").
#pragma once

#include <string>

#include "moorspec/bem/mesh.hpp"

namespace moorspec::bem {

struct LidMeshOptions {
  /// Target panel size [m]; 0: the mean length of the hull's waterline edges.
  double panel_size_m = 0.0;
  /// Hull vertices with |z| <= this are on the waterline [m].
  double waterline_tolerance_m = 1e-6;
  /// True when every field is usable; otherwise false with "Struct::field = value: rule" in
  /// *why (if non-null). The entry points taking these options call it (core/option_check.hpp).
  bool is_valid(std::string* why) const;
};

/// A lid for `hull`: the waterline is taken as the hull panel edges with both ends on z = 0; the
/// waterplane must be x-monotone (every line x = const crosses it in one interval, true for ships
/// and bodies of revolution). The lid is a structured grid of quadrilaterals (triangles at the
/// pointed ends), cosine-spaced in x (fine at the ends), uniform across the local breadth.
/// Normals point up (+z). For a symmetric_y hull only the y <= 0 half is meshed (symmetric_y set).
/// Throws ModelError when the hull has no waterline.
Mesh make_lid_mesh(const Mesh& hull, const LidMeshOptions& options = {});

}  // namespace moorspec::bem
