// Panel geometry (area, centroid, outward normal, warp) for the flat-panel mesh of the bem module.
#include "moorspec/bem/mesh.hpp"

#include <cmath>

namespace moorspec::bem {

void update_panel_geometry(Panel& panel) {
  const auto& v = panel.vertices;
  // Vector area of the (possibly warped) quad: half the cross product of its diagonals. For a
  // triangle (v[3] == v[2]) this is 0.5 (v2 - v0) x (v2 - v1), the triangle's vector area.
  const Vec3 diagonal_cross = (v[2] - v[0]).cross(v[3] - v[1]);
  const double twice_area = diagonal_cross.norm();
  const Vec3 vertex_mean = 0.25 * (v[0] + v[1] + v[2] + v[3]);

  // Size scale to decide what "zero area" means: the longest edge (a collapsed panel has
  // twice_area ~ 0 relative to edge^2; rounding gives ~1e-16 edge^2).
  double longest_edge_m = 0.0;
  for (int i = 0; i < 4; ++i) longest_edge_m = std::max(longest_edge_m, (v[(i + 1) % 4] - v[i]).norm());
  if (!(twice_area > 1e-14 * longest_edge_m * longest_edge_m) || !std::isfinite(twice_area)) {
    panel.area_m2 = 0.0;
    panel.normal = Vec3::Zero();
    panel.centroid = vertex_mean;
    panel.warp_m = 0.0;
    return;
  }
  const Vec3 n = diagonal_cross / twice_area;
  panel.normal = n;
  panel.area_m2 = 0.5 * twice_area;

  // The mean plane passes through the vertex mean; with the diagonal-cross normal the four
  // vertices lie alternately +w and -w from it (w = warp), because (v0 - v2) and (v1 - v3) are
  // both perpendicular to n.
  panel.warp_m = std::abs((v[0] - vertex_mean).dot(n));

  // Area centroid of the projection on the mean plane: split into the triangles (0,1,2) and
  // (0,2,3), weight each triangle centroid by its signed projected area, and average with the
  // other split (1,2,3)+(1,3,0) so that the result does not depend on the choice of diagonal.
  auto projected = [&](const Vec3& p) -> Vec3 { return p - (p - vertex_mean).dot(n) * n; };
  const std::array<Vec3, 4> q = {projected(v[0]), projected(v[1]), projected(v[2]), projected(v[3])};
  auto split_centroid = [&](int a, int b, int c, int d) -> Vec3 {
    const double area1 = 0.5 * (q[b] - q[a]).cross(q[c] - q[a]).dot(n);
    const double area2 = 0.5 * (q[c] - q[a]).cross(q[d] - q[a]).dot(n);
    const double total = area1 + area2;
    if (std::abs(total) < 1e-300) return vertex_mean;
    return (area1 * (q[a] + q[b] + q[c]) + area2 * (q[a] + q[c] + q[d])) / (3.0 * total);
  };
  panel.centroid = 0.5 * (split_centroid(0, 1, 2, 3) + split_centroid(1, 2, 3, 0));
}

void Mesh::update_geometry() {
  for (Panel& panel : panels) update_panel_geometry(panel);
}

namespace {
Panel mirrored(const Panel& panel, int axis) {
  Panel out;
  // A mirror image flips orientation, so the vertex order is reversed to keep the normal
  // outward. A triangle (v0 v1 v2 v2) becomes (v2 v1 v0 v0), keeping the repeated vertex last.
  const auto& v = panel.vertices;
  const bool triangle = (v[3] - v[2]).squaredNorm() == 0.0;
  if (triangle) {
    out.vertices = {v[2], v[1], v[0], v[0]};
  } else {
    out.vertices = {v[3], v[2], v[1], v[0]};
  }
  for (Vec3& p : out.vertices) p[axis] = -p[axis];
  update_panel_geometry(out);
  return out;
}
}  // namespace

Panel mirror_panel_y(const Panel& panel) { return mirrored(panel, 1); }
Panel mirror_panel_x(const Panel& panel) { return mirrored(panel, 0); }

Mesh Mesh::full_body() const {
  Mesh out;
  out.name = name;
  out.symmetric_y = false;
  out.panels = panels;
  for (Panel& panel : out.panels) update_panel_geometry(panel);
  if (symmetric_y) {
    out.panels.reserve(2 * panels.size());
    for (const Panel& panel : panels) out.panels.push_back(mirror_panel_y(panel));
  }
  return out;
}

}  // namespace moorspec::bem
