// Panel integrals of 1/r: exact formulas against brute-force adaptive quadrature, analytic values,
// finite differences and the solid-angle identity of a closed surface.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <random>

#include "bem_test_meshes.hpp"
#include "moorspec/bem/panel_integrals.hpp"

using moorspec::Vec3;
using namespace moorspec::bem;

namespace {

// Requested accuracy of the brute-force reference (adaptive 4x4 Gauss, see below): its absolute
// error target per cell, scaled by |S| + |grad S| + 1.
constexpr double kBruteForceRelTol = 1e-10;
// Closed form vs brute force over 230 points per panel, 1e-3 to 3 diameters off the plane and in
// it: measured worst < 5e-11 (value) and < 5e-11 (gradient; -s prints 0 to 10 decimals) on
// 2026-12-18. The bounds are the reference's own 1e-10 target with x1000 / x10000 margin for its
// error accumulation over the cells; no sharper derivation.
constexpr double kExactVsBruteValueRelTol = 1e-7;
constexpr double kExactVsBruteGradientRelTol = 1e-6;
// Closed forms against closed forms (Hess & Smith square, -2 pi jump, polar sum, mirror images):
// only floating-point round-off separates them (measured 0 at 10 decimals).
constexpr double kClosedFormRoundOffRelTol = 1e-12;
constexpr double kSquareSelfValueRoundOffRelTol = 1e-13;
constexpr double kSquareSelfJumpRoundOffRelTol = 1e-14;
constexpr double kSquareSelfInPlaneRoundOffAbs = 1e-12;  // in-plane gradient at the centre: 0 by symmetry
// Points 1e-9 off the plane: the normal derivative differs from its one-sided limit by O(1e-9 / D)
// (measured 2.4e-9 relative); 1e-6 bounds it with x400 margin.
constexpr double kOneSidedLimitRelTol = 1e-6;
// Central differences, step h: truncation O(h^2 S''') plus round-off O(eps S / h). h = 1e-6 m gives
// round-off ~1e-10 (measured 7.5e-10 relative); h = 1e-5 D gives truncation ~1e-10 and round-off
// ~1e-11. No derivation of the bounds beyond these orders.
constexpr double kInPlaneFiniteDifferenceRelTol = 1e-6;
constexpr double kGradientFiniteDifferenceAbs = 1e-6;
// panel_integrals.hpp: quadrature at 3 D is good to ~(D/R)^4/40 = 3.1e-4 (measured 1.1e-4 quad,
// 2.5e-4 triangle); for the monopole at 8 D it quotes 1.2e-3 (measured 1.6e-3 quad, 1.2e-3
// triangle: the header understates the quad by x1.3; left alone).
constexpr double kQuadratureAt3DRelTol = 3e-4;
constexpr double kMonopoleAt8DRelTol = 2e-3;
// Solid-angle identity on a closed flat-panel polyhedron is exact (Gauss); what remains is
// round-off of the sum over 288 panels (measured 0 at 10 decimals). No derivation of the values.
constexpr double kSolidAngleRoundOffRelTol = 1e-10;
constexpr double kSolidAngleOutsideRoundOffAbs = 1e-10;
constexpr double kSolidAngleNearSurfaceRoundOffAbs = 1e-9;  // 0.01 R outside the pole
constexpr double kSolidAngleOnSurfaceRoundOffAbs = 1e-9;    // at every collocation point

// Adaptive Gauss-Legendre (4x4) quadrature on the bilinear map of the quadrilateral (a triangle is
// a quadrilateral with a collapsed edge): a cell is split in four until the children's sum agrees
// with the parent to `tol` (absolute, scaled by the cell's share of the area). Independent of the
// closed-form integrals.
struct Brute {
  double value = 0.0;
  Vec3 gradient = Vec3::Zero();
};

Brute brute_cell(const std::array<Vec3, 4>& v, const Vec3& x, double s0, double s1, double t0, double t1) {
  static const double gp[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
  static const double gw[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
  Brute out;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double s = 0.5 * (s0 + s1) + 0.5 * (s1 - s0) * gp[i];
      const double t = 0.5 * (t0 + t1) + 0.5 * (t1 - t0) * gp[j];
      const Vec3 y = 0.25 * ((1 - s) * (1 - t) * v[0] + (1 + s) * (1 - t) * v[1] + (1 + s) * (1 + t) * v[2] +
                             (1 - s) * (1 + t) * v[3]);
      const Vec3 xs = 0.25 * ((1 - t) * (v[1] - v[0]) + (1 + t) * (v[2] - v[3]));
      const Vec3 xt = 0.25 * ((1 - s) * (v[3] - v[0]) + (1 + s) * (v[2] - v[1]));
      const double jac = xs.cross(xt).norm() * 0.25 * (s1 - s0) * (t1 - t0) * gw[i] * gw[j];
      const Vec3 r = x - y;
      const double R = r.norm();
      out.value += jac / R;
      out.gradient -= jac * r / (R * R * R);
    }
  return out;
}

Brute brute_adaptive(const std::array<Vec3, 4>& v, const Vec3& x, double s0, double s1, double t0, double t1,
                     const Brute& parent, double tol, int depth) {
  const double sm = 0.5 * (s0 + s1), tm = 0.5 * (t0 + t1);
  const Brute c[4] = {brute_cell(v, x, s0, sm, t0, tm), brute_cell(v, x, sm, s1, t0, tm),
                      brute_cell(v, x, s0, sm, tm, t1), brute_cell(v, x, sm, s1, tm, t1)};
  Brute sum;
  for (const auto& ci : c) {
    sum.value += ci.value;
    sum.gradient += ci.gradient;
  }
  const double err = std::abs(sum.value - parent.value) + (sum.gradient - parent.gradient).norm();
  if (err < tol || depth > 14) return sum;
  Brute out;
  const double b[4][4] = {{s0, sm, t0, tm}, {sm, s1, t0, tm}, {s0, sm, tm, t1}, {sm, s1, tm, t1}};
  for (int k = 0; k < 4; ++k) {
    const Brute r = brute_adaptive(v, x, b[k][0], b[k][1], b[k][2], b[k][3], c[k], 0.25 * tol, depth + 1);
    out.value += r.value;
    out.gradient += r.gradient;
  }
  return out;
}

Brute brute_force(const std::array<Vec3, 4>& v, const Vec3& x, double rel_tol) {
  const Brute first = brute_cell(v, x, -1, 1, -1, 1);
  const double scale = std::abs(first.value) + first.gradient.norm() + 1.0;
  return brute_adaptive(v, x, -1, 1, -1, 1, first, rel_tol * scale, 0);
}

// A skewed, slightly non-rectangular flat quadrilateral and a triangle, not aligned with the axes.
std::array<Vec3, 4> skew_quad() {
  const Vec3 e1 = Vec3(1.0, 0.3, -0.2).normalized();
  const Vec3 e2 = e1.cross(Vec3(0.1, -0.4, 1.0)).normalized();
  const Vec3 o(0.3, -0.5, -1.2);
  return {o, o + 1.4 * e1, o + 1.1 * e1 + 0.9 * e2, o - 0.2 * e1 + 1.0 * e2};
}
std::array<Vec3, 4> skew_triangle() {
  const Vec3 a(0.2, 0.1, -0.4), b(1.5, -0.2, -0.9), c(0.6, 0.9, -1.3);
  return {a, b, c, c};
}

}  // namespace

TEST_CASE("exact panel integrals match adaptive quadrature near and far", "[panel]") {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const auto& verts : {skew_quad(), skew_triangle()}) {
    const FlatPanel p = make_flat_panel(verts);
    std::array<Vec3, 4> pv = p.vertices;
    if (p.n_vertices == 3) pv[3] = pv[2];
    double max_value_err = 0.0, max_grad_err = 0.0;
    int n_points = 0;
    for (int k = 0; k < 150; ++k) {
      // Points at heights 1e-3 .. 3 diameters above/below, spread over and beyond the panel.
      const double height = p.diameter_m * std::pow(10.0, -3.0 + 3.5 * (0.5 + 0.5 * u(rng))) * (u(rng) > 0 ? 1 : -1);
      Vec3 in_plane = p.centroid + 0.8 * p.diameter_m * Vec3(u(rng), u(rng), u(rng));
      in_plane -= (in_plane - p.centroid).dot(p.normal) * p.normal;
      const Vec3 x = in_plane + height * p.normal;
      const RankineIntegral exact = rankine_integral_exact(p, x);
      const Brute ref = brute_force(pv, x, kBruteForceRelTol);
      max_value_err = std::max(max_value_err, std::abs(exact.value_m - ref.value) / std::abs(ref.value));
      max_grad_err = std::max(max_grad_err, (exact.gradient - ref.gradient).norm() / (1.0 + ref.gradient.norm()));
      ++n_points;
    }
    // Points in the panel plane outside the panel, and on the extensions of the edges.
    for (int k = 0; k < 40; ++k) {
      const Vec3 dir = Vec3(u(rng), u(rng), u(rng)).cross(p.normal).normalized();
      const Vec3 x = p.centroid + (0.75 + 1.5 * (0.5 + 0.5 * u(rng))) * p.diameter_m * dir;
      const Vec3 e = p.vertices[1] - p.vertices[0];
      const Vec3 on_edge_line = p.vertices[0] - (0.05 + 0.5 * (1.0 + u(rng))) * e;  // beyond the vertex
      for (const Vec3& y : {x, on_edge_line}) {
        const RankineIntegral exact = rankine_integral_exact(p, y);
        const Brute ref = brute_force(pv, y, kBruteForceRelTol);
        max_value_err = std::max(max_value_err, std::abs(exact.value_m - ref.value) / std::abs(ref.value));
        max_grad_err = std::max(max_grad_err, (exact.gradient - ref.gradient).norm() / (1.0 + ref.gradient.norm()));
        ++n_points;
      }
    }
    INFO("vertices " << p.n_vertices << " points " << n_points);
    CHECK(max_value_err < kExactVsBruteValueRelTol);
    CHECK(max_grad_err < kExactVsBruteGradientRelTol);
  }
}

TEST_CASE("self influence: analytic square value and the one-sided normal-derivative jump", "[panel]") {
  // Square of side s, centre: S = 4 s ln(1 + sqrt 2) (e.g. Hess & Smith 1964).
  const double s = 2.5;
  const FlatPanel sq = make_flat_panel({Vec3(0, 0, 0), Vec3(s, 0, 0), Vec3(s, s, 0), Vec3(0, s, 0)});
  const RankineIntegral self = rankine_integral_exact(sq, sq.centroid, true);
  CHECK(self.value_m == Approx(4.0 * s * std::log(1.0 + std::sqrt(2.0))).epsilon(kSquareSelfValueRoundOffRelTol));
  CHECK(self.gradient.z() == Approx(-2.0 * moorspec::units::pi).epsilon(kSquareSelfJumpRoundOffRelTol));
  CHECK(std::abs(self.gradient.x()) < kSquareSelfInPlaneRoundOffAbs);

  // On a skew triangle at an off-centre point: value continuous, the normal component is the limit
  // from the normal side, the in-plane gradient matches the value's in-plane finite difference.
  const FlatPanel tri = make_flat_panel(skew_triangle());
  const Vec3 x = 0.5 * tri.vertices[0] + 0.3 * tri.vertices[1] + 0.2 * tri.vertices[2];
  const RankineIntegral on = rankine_integral_exact(tri, x, true);
  const RankineIntegral above = rankine_integral_exact(tri, x + 1e-9 * tri.normal);
  const RankineIntegral below = rankine_integral_exact(tri, x - 1e-9 * tri.normal);
  // Independent value: polar integration about x, sum over edges of p (asinh(l_b/p) - asinh(l_a/p))
  // with p the distance from x to the edge line and l the tangential coordinates of the ends.
  double polar = 0.0;
  for (int i = 0; i < 3; ++i) {
    const Vec3 a = tri.vertices[i], b = tri.vertices[(i + 1) % 3];
    const Vec3 t = (b - a).normalized();
    const Vec3 foot = a + (x - a).dot(t) * t;
    const double dist = (x - foot).norm();
    polar += dist * (std::asinh((b - foot).dot(t) / dist) - std::asinh((a - foot).dot(t) / dist));
  }
  CHECK(on.value_m == Approx(polar).epsilon(kClosedFormRoundOffRelTol));
  CHECK(on.gradient.dot(tri.normal) == Approx(above.gradient.dot(tri.normal)).epsilon(kOneSidedLimitRelTol));
  CHECK(below.gradient.dot(tri.normal) == Approx(2.0 * moorspec::units::pi).epsilon(kOneSidedLimitRelTol));
  const Vec3 t = (tri.vertices[1] - tri.vertices[0]).normalized();
  const double h = 1e-6;
  const double fd = (rankine_integral_exact(tri, x + h * t, true).value_m -
                     rankine_integral_exact(tri, x - h * t, true).value_m) / (2 * h);
  CHECK(on.gradient.dot(t) == Approx(fd).epsilon(kInPlaneFiniteDifferenceRelTol));
}

TEST_CASE("gradient is the derivative of the value (finite differences)", "[panel]") {
  const FlatPanel p = make_flat_panel(skew_quad());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 50; ++k) {
    const Vec3 x = p.centroid + p.diameter_m * Vec3(u(rng), u(rng), u(rng));
    const RankineIntegral r = rankine_integral_exact(p, x);
    const double h = 1e-5 * p.diameter_m;
    for (int a = 0; a < 3; ++a) {
      const Vec3 e = Vec3::Unit(a) * h;
      const double fd = (rankine_integral_exact(p, x + e).value_m - rankine_integral_exact(p, x - e).value_m) / (2 * h);
      CHECK(r.gradient[a] == Approx(fd).margin(kGradientFiniteDifferenceAbs));
    }
  }
}

TEST_CASE("images of panels: mirrored panels give mirrored integrals", "[panel]") {
  const FlatPanel p = make_flat_panel(skew_quad());
  const FlatPanel pz = image_panel_z(p, -1.0, -20.0);  // sea-bed image about z = -10
  const FlatPanel py = mirror_panel_y(p);
  CHECK(pz.area_m2 == Approx(p.area_m2));
  CHECK(pz.normal.z() == Approx(-p.normal.z()));
  CHECK(py.normal.y() == Approx(-p.normal.y()));
  const Vec3 x(0.9, 0.4, -0.7);
  const RankineIntegral a = rankine_integral_exact(p, x);
  const RankineIntegral bz = rankine_integral_exact(pz, Vec3(x.x(), x.y(), -20.0 - x.z()));
  const RankineIntegral by = rankine_integral_exact(py, Vec3(x.x(), -x.y(), x.z()));
  CHECK(bz.value_m == Approx(a.value_m).epsilon(kClosedFormRoundOffRelTol));
  CHECK(bz.gradient.z() == Approx(-a.gradient.z()).epsilon(kClosedFormRoundOffRelTol));
  CHECK(bz.gradient.x() == Approx(a.gradient.x()).epsilon(kClosedFormRoundOffRelTol));
  CHECK(by.value_m == Approx(a.value_m).epsilon(kClosedFormRoundOffRelTol));
  CHECK(by.gradient.y() == Approx(-a.gradient.y()).epsilon(kClosedFormRoundOffRelTol));
  CHECK(by.gradient.z() == Approx(a.gradient.z()).epsilon(kClosedFormRoundOffRelTol));
}

TEST_CASE("far-field shortcuts are accurate where they are used", "[panel]") {
  PanelIntegralOptions options;
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const auto& verts : {skew_quad(), skew_triangle()}) {
    const FlatPanel p = make_flat_panel(verts);
    double q_err = 0.0, m_err = 0.0;
    for (int k = 0; k < 200; ++k) {
      const Vec3 dir = Vec3(u(rng), u(rng), u(rng)).normalized();
      const RankineIntegral eq = rankine_integral_exact(p, p.centroid + options.exact_within_diameters * p.diameter_m * dir);
      const RankineIntegral q =
          rankine_integral_quadrature(p, p.centroid + options.exact_within_diameters * p.diameter_m * dir);
      const Vec3 xm = p.centroid + options.quadrature_within_diameters * p.diameter_m * dir;
      const RankineIntegral em = rankine_integral_exact(p, xm);
      const RankineIntegral m = rankine_integral_monopole(p, xm);
      q_err = std::max({q_err, std::abs(q.value_m / eq.value_m - 1), (q.gradient - eq.gradient).norm() / eq.gradient.norm()});
      m_err = std::max({m_err, std::abs(m.value_m / em.value_m - 1), (m.gradient - em.gradient).norm() / em.gradient.norm()});
    }
    INFO("quadrature at " << options.exact_within_diameters << " D: " << q_err << ", monopole at "
                          << options.quadrature_within_diameters << " D: " << m_err);
    CHECK(q_err < kQuadratureAt3DRelTol);
    CHECK(m_err < kMonopoleAt8DRelTol);
  }
}

TEST_CASE("solid-angle identity: double layer of a closed surface is -4pi, -2pi, 0", "[panel]") {
  // int_S d/dn_y (1/|x - y|) dS = int (x - y).n / r^3 = -n . grad_x S over each panel (outward n).
  const Mesh sphere = moorspec::test::sphere_mesh(1.0, 12, 24);
  std::vector<FlatPanel> panels;
  for (const auto& q : sphere.panels) panels.push_back(make_flat_panel(q.vertices));
  auto double_layer = [&](const Vec3& x, int skip) {
    double sum = 0.0;
    for (int j = 0; j < static_cast<int>(panels.size()); ++j) {
      if (j == skip) continue;  // principal value: a flat panel adds nothing to its own double layer
      sum -= panels[j].normal.dot(rankine_integral_exact(panels[j], x).gradient);
    }
    return sum;
  };
  const double pi = moorspec::units::pi;
  CHECK(double_layer(Vec3(0.1, -0.2, 0.3), -1) == Approx(-4 * pi).epsilon(kSolidAngleRoundOffRelTol));
  CHECK(double_layer(Vec3(0.0, 0.0, 0.0), -1) == Approx(-4 * pi).epsilon(kSolidAngleRoundOffRelTol));
  CHECK(std::abs(double_layer(Vec3(1.5, 0.4, -0.9), -1)) < kSolidAngleOutsideRoundOffAbs);
  CHECK(std::abs(double_layer(Vec3(0.0, 0.0, 1.01), -1)) < kSolidAngleNearSurfaceRoundOffAbs);
  // On the surface at every panel centroid (collocation point): -2 pi, up to the polyhedral
  // curvature of the own panel's neighbourhood, exact for a flat-panel closed polyhedron.
  double worst = 0.0;
  for (int i = 0; i < static_cast<int>(panels.size()); ++i)
    worst = std::max(worst, std::abs(double_layer(panels[i].centroid, i) + 2 * pi));
  CHECK(worst < kSolidAngleOnSurfaceRoundOffAbs);
}
