// Exact and approximate integrals of 1/r over flat panels (see panel_integrals.hpp for formulas).
#include "moorspec/bem/panel_integrals.hpp"
#include "moorspec/core/option_check.hpp"

#include <cmath>
#include <string>

namespace moorspec::bem {
namespace {

// Van Oosterom & Strackee (1983, IEEE Trans. Biomed. Eng. 30:125-126): solid angle of the triangle
// (a, b, c) given as vectors from the field point; signed, positive when (a, b, c) is
// counter-clockwise about the normal that points AWAY from the field point.
double triangle_solid_angle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double numerator = a.dot(b.cross(c));
  const double denominator = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
  return 2.0 * std::atan2(numerator, denominator);
}

void fill_quadrature(FlatPanel& p) {
  if (p.n_vertices == 3) {
    // Degree-2 rule, interior points (Strang & Fix): barycentric (2/3, 1/6, 1/6) and permutations.
    const Vec3& a = p.vertices[0];
    const Vec3& b = p.vertices[1];
    const Vec3& c = p.vertices[2];
    p.n_gauss = 3;
    p.gauss_points[0] = (4.0 * a + b + c) / 6.0;
    p.gauss_points[1] = (a + 4.0 * b + c) / 6.0;
    p.gauss_points[2] = (a + b + 4.0 * c) / 6.0;
    p.gauss_points[3] = p.centroid;
    for (int k = 0; k < 3; ++k) p.gauss_weights_m2[k] = p.area_m2 / 3.0;
    p.gauss_weights_m2[3] = 0.0;
    return;
  }
  // 2x2 Gauss-Legendre on the bilinear map X(s, t), s, t in [-1, 1]; weight = |X_s x X_t|. The
  // Jacobian of a flat bilinear quadrilateral is linear in (s, t), so the weights sum to the area.
  p.n_gauss = 4;
  const double g = 1.0 / std::sqrt(3.0);
  const double st[4][2] = {{-g, -g}, {g, -g}, {g, g}, {-g, g}};
  const auto& v = p.vertices;
  for (int k = 0; k < 4; ++k) {
    const double s = st[k][0], t = st[k][1];
    const double n0 = 0.25 * (1 - s) * (1 - t), n1 = 0.25 * (1 + s) * (1 - t), n2 = 0.25 * (1 + s) * (1 + t),
                 n3 = 0.25 * (1 - s) * (1 + t);
    p.gauss_points[k] = n0 * v[0] + n1 * v[1] + n2 * v[2] + n3 * v[3];
    const Vec3 xs = 0.25 * ((1 - t) * (v[1] - v[0]) + (1 + t) * (v[2] - v[3]));
    const Vec3 xt = 0.25 * ((1 - s) * (v[3] - v[0]) + (1 + s) * (v[2] - v[1]));
    p.gauss_weights_m2[k] = xs.cross(xt).norm();
  }
}

// Area, area centroid and diameter from the (projected) vertices; fan of triangles from vertex 0.
void fill_geometry(FlatPanel& p) {
  double area = 0.0;
  Vec3 moment = Vec3::Zero();
  for (int k = 1; k + 1 < p.n_vertices; ++k) {
    const double a = 0.5 * (p.vertices[k] - p.vertices[0]).cross(p.vertices[k + 1] - p.vertices[0]).dot(p.normal);
    area += a;
    moment += a * (p.vertices[0] + p.vertices[k] + p.vertices[k + 1]) / 3.0;
  }
  p.area_m2 = area;
  p.centroid = moment / area;
  double r = 0.0;
  for (int k = 0; k < p.n_vertices; ++k) r = std::max(r, (p.vertices[k] - p.centroid).norm());
  p.diameter_m = 2.0 * r;
  fill_quadrature(p);
}

}  // namespace

FlatPanel make_flat_panel(const std::array<Vec3, 4>& vertices_m) {
  // Remove repeated vertices (triangles stored as quadrilaterals, collapsed edges).
  double size = 0.0;
  for (int k = 0; k < 4; ++k) size = std::max(size, (vertices_m[k] - vertices_m[(k + 1) % 4]).norm());
  std::array<Vec3, 4> v;
  int n = 0;
  for (int k = 0; k < 4; ++k) {
    const Vec3& candidate = vertices_m[k];
    if (n > 0 && (candidate - v[n - 1]).norm() <= 1e-9 * size) continue;
    v[n++] = candidate;
  }
  if (n == 4 && (v[3] - v[0]).norm() <= 1e-9 * size) n = 3;
  if (n < 3 || size <= 0.0) throw ModelError("bem: degenerate panel (fewer than 3 distinct vertices)");

  FlatPanel p;
  p.n_vertices = n;
  Vec3 normal = (n == 4) ? Vec3((v[2] - v[0]).cross(v[3] - v[1])) : Vec3((v[1] - v[0]).cross(v[2] - v[0]));
  const double len = normal.norm();
  if (!(len > 1e-12 * size * size)) throw ModelError("bem: panel of zero area");
  p.normal = normal / len;
  Vec3 mean = Vec3::Zero();
  for (int k = 0; k < n; ++k) mean += v[k];
  mean /= n;
  for (int k = 0; k < n; ++k) p.vertices[k] = v[k] - (v[k] - mean).dot(p.normal) * p.normal;
  for (int k = n; k < 4; ++k) p.vertices[k] = p.vertices[n - 1];
  fill_geometry(p);
  if (!(p.area_m2 > 0.0)) throw ModelError("bem: panel with non-positive area (self-intersecting vertex order)");
  return p;
}

FlatPanel image_panel_z(const FlatPanel& panel, double z_factor, double z_offset_m) {
  FlatPanel q = panel;
  const int n = panel.n_vertices;
  auto map = [&](const Vec3& a) { return Vec3(a.x(), a.y(), z_factor * a.z() + z_offset_m); };
  if (z_factor < 0.0) {
    // A reflection reverses orientation: reverse the vertex order to keep the right-hand normal.
    for (int k = 0; k < n; ++k) q.vertices[k] = map(panel.vertices[n - 1 - k]);
  } else {
    for (int k = 0; k < n; ++k) q.vertices[k] = map(panel.vertices[k]);
  }
  for (int k = n; k < 4; ++k) q.vertices[k] = q.vertices[n - 1];
  q.normal = Vec3(panel.normal.x(), panel.normal.y(), z_factor * panel.normal.z());
  fill_geometry(q);
  return q;
}

FlatPanel mirror_panel_y(const FlatPanel& panel) {
  FlatPanel q = panel;
  const int n = panel.n_vertices;
  for (int k = 0; k < n; ++k) {
    const Vec3& a = panel.vertices[n - 1 - k];
    q.vertices[k] = Vec3(a.x(), -a.y(), a.z());
  }
  for (int k = n; k < 4; ++k) q.vertices[k] = q.vertices[n - 1];
  q.normal = Vec3(panel.normal.x(), -panel.normal.y(), panel.normal.z());
  fill_geometry(q);
  return q;
}

RankineIntegral rankine_integral_exact(const FlatPanel& p, const Vec3& x, bool self) {
  RankineIntegral out;
  const int n = p.n_vertices;
  const Vec3& nu = p.normal;
  const double w = (x - p.centroid).dot(nu);
  double s_value = 0.0;
  Vec3 grad = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    const Vec3& a = p.vertices[i];
    const Vec3& b = p.vertices[(i + 1) % n];
    const Vec3 edge = b - a;
    const double d = edge.norm();
    const Vec3 m = (edge / d).cross(nu);  // in-plane outward normal of the edge
    const double ra = (a - x).norm(), rb = (b - x).norm();
    const double sum = ra + rb;
    // ln((ra + rb + d)/(ra + rb - d)) = integral of 1/r along the edge (Newman 1986, eq. 2.7 form):
    // free of the cancellation of the (R+ + l+)/(R- + l-) form for points far along the edge line.
    const double denominator = std::max(sum - d, 1e-300 + 1e-15 * sum);
    const double L = std::log((sum + d) / denominator);
    s_value += (a - x).dot(m) * L;
    grad -= m * L;
  }
  double omega;
  if (self) {
    omega = -2.0 * units::pi;  // one-sided limit on the normal side
  } else if (std::abs(w) <= 1e-12 * p.diameter_m) {
    omega = 0.0;  // in the plane, outside the panel
  } else {
    omega = 0.0;
    const Vec3 a = p.vertices[0] - x;
    for (int k = 1; k + 1 < n; ++k) omega += triangle_solid_angle(a, p.vertices[k] - x, p.vertices[k + 1] - x);
  }
  out.value_m = s_value + w * omega;
  out.gradient = grad + nu * omega;
  return out;
}

RankineIntegral rankine_integral_quadrature(const FlatPanel& p, const Vec3& x) {
  RankineIntegral out;
  for (int k = 0; k < p.n_gauss; ++k) {
    const Vec3 r = x - p.gauss_points[k];
    const double inv = 1.0 / r.norm();
    const double wk = p.gauss_weights_m2[k] * inv;
    out.value_m += wk;
    out.gradient -= (wk * inv * inv) * r;
  }
  return out;
}

RankineIntegral rankine_integral_monopole(const FlatPanel& p, const Vec3& x) {
  RankineIntegral out;
  const Vec3 r = x - p.centroid;
  const double inv = 1.0 / r.norm();
  out.value_m = p.area_m2 * inv;
  out.gradient = -(p.area_m2 * inv * inv * inv) * r;
  return out;
}

RankineIntegral rankine_integral(const FlatPanel& p, const Vec3& x, const PanelIntegralOptions& o, bool self) {
  if (self) return rankine_integral_exact(p, x, true);
  const double dist2 = (x - p.centroid).squaredNorm();
  const double d2 = p.diameter_m * p.diameter_m;
  if (dist2 < o.exact_within_diameters * o.exact_within_diameters * d2) return rankine_integral_exact(p, x, false);
  if (dist2 < o.quadrature_within_diameters * o.quadrature_within_diameters * d2)
    return rankine_integral_quadrature(p, x);
  return rankine_integral_monopole(p, x);
}

}  // namespace moorspec::bem

namespace moorspec::bem {

bool PanelIntegralOptions::is_valid(std::string* why) const {
  return OptionCheck("PanelIntegralOptions", why)
      .at_least("exact_within_diameters", exact_within_diameters, 1.0)
      .at_least("quadrature_within_diameters", quadrature_within_diameters,
                std::isfinite(exact_within_diameters) ? exact_within_diameters : 1.0);
}

}  // namespace moorspec::bem
