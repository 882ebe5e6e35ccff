// Waterplane lid meshes (see lid_mesh.hpp).
#include "moorspec/bem/lid_mesh.hpp"
#include "moorspec/core/option_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace moorspec::bem {

Mesh make_lid_mesh(const Mesh& hull, const LidMeshOptions& options) {
  require_valid(options, "bem::make_lid_mesh options");
  if (!(options.panel_size_m >= 0.0) || !(options.waterline_tolerance_m >= 0.0))
    throw ModelError("make_lid_mesh: panel_size_m and waterline_tolerance_m must be >= 0");
  const double tol = options.waterline_tolerance_m;
  // Waterline edges (pairs of consecutive distinct vertices on z = 0).
  std::vector<std::pair<Vec3, Vec3>> edges;
  double length_sum = 0.0;
  for (const Panel& p : hull.panels) {
    const int nv = (p.vertices[3] - p.vertices[2]).norm() == 0.0 ? 3 : 4;
    for (int v = 0; v < nv; ++v) {
      const Vec3& a = p.vertices[v];
      const Vec3& b = p.vertices[(v + 1) % nv];
      if (std::abs(a.z()) <= tol && std::abs(b.z()) <= tol && (a - b).norm() > 0.0) {
        edges.emplace_back(a, b);
        length_sum += (a - b).norm();
      }
    }
  }
  if (edges.empty()) throw ModelError("make_lid_mesh: mesh '" + hull.name + "' has no waterline edges on z = 0");
  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min;
  for (const auto& [a, b] : edges) {
    x_min = std::min({x_min, a.x(), b.x()});
    x_max = std::max({x_max, a.x(), b.x()});
  }
  const double length = x_max - x_min;
  if (!(length > 0.0)) throw ModelError("make_lid_mesh: degenerate waterline of mesh '" + hull.name + "'");
  const double size = options.panel_size_m > 0.0 ? options.panel_size_m : length_sum / edges.size();

  // Breadth interval [y_lo, y_hi] of the waterplane at x.
  const double eps = 1e-9 * length;
  auto interval = [&](double x) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& [a, b] : edges) {
      const double xa = a.x(), xb = b.x();
      if (std::abs(xb - xa) <= eps) {
        if (std::abs(x - xa) <= eps) lo = std::min({lo, a.y(), b.y()}), hi = std::max({hi, a.y(), b.y()});
        continue;
      }
      if (x < std::min(xa, xb) - eps || x > std::max(xa, xb) + eps) continue;
      const double t = std::clamp((x - xa) / (xb - xa), 0.0, 1.0);
      const double y = a.y() + t * (b.y() - a.y());
      lo = std::min(lo, y);
      hi = std::max(hi, y);
    }
    if (hull.symmetric_y) hi = 0.0, lo = std::min(lo, 0.0);
    if (!std::isfinite(lo)) lo = hi = 0.0;
    return std::pair<double, double>(lo, hi);
  };

  const int nx = std::max(2, static_cast<int>(std::ceil(units::pi * 0.5 * length / size)));
  std::vector<double> xs(nx + 1);
  std::vector<std::pair<double, double>> ys(nx + 1);
  double max_breadth = 0.0;
  for (int i = 0; i <= nx; ++i) {
    xs[i] = 0.5 * (x_min + x_max) - 0.5 * length * std::cos(units::pi * i / nx);
    if (i == 0) xs[i] = x_min;
    if (i == nx) xs[i] = x_max;
    ys[i] = interval(xs[i]);
    max_breadth = std::max(max_breadth, ys[i].second - ys[i].first);
  }
  const int ny = std::max(1, static_cast<int>(std::ceil(max_breadth / size)));

  Mesh lid;
  lid.name = hull.name + " lid";
  lid.symmetric_y = hull.symmetric_y;
  const double same = 1e-9 * std::max(length, max_breadth);
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      auto at = [&](int ii, int jj) {
        const auto [lo, hi] = ys[ii];
        return Vec3(xs[ii], lo + (hi - lo) * jj / ny, 0.0);
      };
      // Counter-clockwise seen from above: normal +z.
      const Vec3 quad[4] = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
      std::vector<Vec3> unique;
      for (int v = 0; v < 4; ++v) {
        const Vec3& q = quad[v];
        if (unique.empty() || (q - unique.back()).norm() > same) unique.push_back(q);
      }
      if (unique.size() > 1 && (unique.front() - unique.back()).norm() <= same) unique.pop_back();
      if (unique.size() < 3) continue;
      Panel p;
      p.vertices = {unique[0], unique[1], unique[2], unique.size() == 4 ? unique[3] : unique[2]};
      update_panel_geometry(p);
      if (!(p.area_m2 > 1e-12 * size * size)) continue;
      lid.panels.push_back(p);
    }
  return lid;
}

}  // namespace moorspec::bem

namespace moorspec::bem {

bool LidMeshOptions::is_valid(std::string* why) const {
  return OptionCheck("LidMeshOptions", why)
      .at_least("panel_size_m", panel_size_m, 0.0)
      .greater("waterline_tolerance_m", waterline_tolerance_m, 0.0);
}

}  // namespace moorspec::bem
