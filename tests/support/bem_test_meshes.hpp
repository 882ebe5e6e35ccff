// Analytic panel meshes for the panel-method tests: hemisphere / sphere, truncated vertical cylinder.
//
// Panels are built from exact surface points; vertex order is fixed so that the right-hand normal
// points out of the body (into the fluid), as moorspec::bem::Mesh requires. Geometry (centroid,
// normal, area) is filled from the flat projection of moorspec::bem::make_flat_panel, so these
// meshes do not depend on Mesh::update_geometry.
#pragma once

#include <cmath>
#include <string>

#include "moorspec/bem/mesh.hpp"
#include "moorspec/bem/panel_integrals.hpp"

namespace moorspec::test {

/// Appends the panel (a, b, c, d) oriented so that its normal has a positive component along
/// `outward` (a triangle repeats a vertex).
inline void add_oriented_panel(bem::Mesh& mesh, Vec3 a, Vec3 b, Vec3 c, Vec3 d, const Vec3& outward) {
  std::array<Vec3, 4> v{a, b, c, d};
  bem::FlatPanel flat = bem::make_flat_panel(v);
  if (flat.normal.dot(outward) < 0.0) {
    v = {d, c, b, a};
    flat = bem::make_flat_panel(v);
  }
  bem::Panel p;
  p.vertices = v;
  p.centroid = flat.centroid;
  p.normal = flat.normal;
  p.area_m2 = flat.area_m2;
  mesh.panels.push_back(p);
}

/// Sphere-segment surface of radius R centred at the origin, polar angle theta measured from the
/// bottom pole (theta = 0 at z = -R) up to theta_max (pi/2: hemisphere z <= 0, pi: full sphere),
/// azimuth phi from phi0 to phi1. n_theta x n_phi panels (triangles at the pole).
inline void add_sphere_patch(bem::Mesh& mesh, double radius_m, double theta_max, int n_theta, double phi0,
                             double phi1, int n_phi) {
  auto point = [&](double theta, double phi) {
    return Vec3(radius_m * std::sin(theta) * std::cos(phi), radius_m * std::sin(theta) * std::sin(phi),
                -radius_m * std::cos(theta));
  };
  for (int i = 0; i < n_theta; ++i) {
    const double t0 = theta_max * i / n_theta, t1 = theta_max * (i + 1) / n_theta;
    for (int j = 0; j < n_phi; ++j) {
      const double p0 = phi0 + (phi1 - phi0) * j / n_phi, p1 = phi0 + (phi1 - phi0) * (j + 1) / n_phi;
      const Vec3 a = point(t0, p0), b = point(t0, p1), c = point(t1, p1), d = point(t1, p0);
      const Vec3 mid = point(0.5 * (t0 + t1), 0.5 * (p0 + p1));
      if (i == 0 && t0 == 0.0)
        add_oriented_panel(mesh, a, c, d, d, mid);  // pole: triangle
      else if (std::abs(t1 - units::pi) < 1e-12)
        add_oriented_panel(mesh, a, b, c, c, mid);  // top pole of a full sphere
      else
        add_oriented_panel(mesh, a, b, c, d, mid);
    }
  }
}

/// Floating hemisphere (z <= 0) of radius R. half_y: store only y <= 0 (phi in [pi, 2 pi]) and set
/// symmetric_y. n_phi counts panels on the stored azimuth range.
inline bem::Mesh hemisphere_mesh(double radius_m, int n_theta, int n_phi, bool half_y) {
  bem::Mesh mesh;
  mesh.name = "hemisphere";
  mesh.symmetric_y = half_y;
  if (half_y)
    add_sphere_patch(mesh, radius_m, units::pi / 2, n_theta, units::pi, 2 * units::pi, n_phi);
  else
    add_sphere_patch(mesh, radius_m, units::pi / 2, n_theta, 0.0, 2 * units::pi, n_phi);
  return mesh;
}

/// Closed sphere (for solid-angle identities).
inline bem::Mesh sphere_mesh(double radius_m, int n_theta, int n_phi) {
  bem::Mesh mesh;
  mesh.name = "sphere";
  add_sphere_patch(mesh, radius_m, units::pi, n_theta, 0.0, 2 * units::pi, n_phi);
  return mesh;
}

/// Truncated vertical cylinder of radius R and draft T (side z in [-T, 0] and flat bottom).
/// n_phi panels around the stored azimuth range, n_z over the draft, n_r rings on the bottom
/// (the inner ring is triangles). Cosine grading towards the waterline and the bottom corner.
inline bem::Mesh truncated_cylinder_mesh(double radius_m, double draft_m, int n_phi, int n_z, int n_r,
                                         bool half_y) {
  bem::Mesh mesh;
  mesh.name = "cylinder";
  mesh.symmetric_y = half_y;
  const double phi0 = half_y ? units::pi : 0.0;
  const double phi1 = 2 * units::pi;
  // Cosine spacing: panels shrink towards the waterline and towards the bottom corner, where the
  // source strength varies fastest (edge singularity of the flow round the corner).
  auto zeta = [&](int k) {  // k = 0 at the waterline, n_z at the bottom
    const double s = static_cast<double>(k) / n_z;
    return -0.5 * draft_m * (1.0 - std::cos(units::pi * s));
  };
  auto radius = [&](int k) {  // k = 0 at the axis, n_r at the rim; finer towards the rim
    return radius_m * std::sin(0.5 * units::pi * static_cast<double>(k) / n_r);
  };
  auto on_circle = [&](double r, double phi, double z) { return Vec3(r * std::cos(phi), r * std::sin(phi), z); };
  for (int j = 0; j < n_phi; ++j) {
    const double p0 = phi0 + (phi1 - phi0) * j / n_phi, p1 = phi0 + (phi1 - phi0) * (j + 1) / n_phi;
    const double pm = 0.5 * (p0 + p1);
    const Vec3 radial(std::cos(pm), std::sin(pm), 0.0);
    for (int k = 0; k < n_z; ++k) {
      const double za = zeta(k), zb = zeta(k + 1);
      add_oriented_panel(mesh, on_circle(radius_m, p0, za), on_circle(radius_m, p1, za), on_circle(radius_m, p1, zb),
                         on_circle(radius_m, p0, zb), radial);
    }
    for (int k = 0; k < n_r; ++k) {
      const double r0 = radius(k), r1 = radius(k + 1);
      const Vec3 down(0, 0, -1);
      if (k == 0)
        add_oriented_panel(mesh, Vec3(0, 0, -draft_m), on_circle(r1, p0, -draft_m), on_circle(r1, p1, -draft_m),
                           on_circle(r1, p1, -draft_m), down);
      else
        add_oriented_panel(mesh, on_circle(r0, p0, -draft_m), on_circle(r1, p0, -draft_m),
                           on_circle(r1, p1, -draft_m), on_circle(r0, p1, -draft_m), down);
    }
  }
  return mesh;
}

/// Submerged volume from the divergence theorem, V = int z n_z dS over the wetted surface
/// (outward normal; the waterplane z = 0 contributes nothing). Counts the mirror half.
inline double mesh_volume_m3(const bem::Mesh& mesh) {
  double v = 0.0;
  for (const auto& p : mesh.panels) v += p.centroid.z() * p.normal.z() * p.area_m2;  // exact for flat panels
  return mesh.symmetric_y ? 2.0 * v : v;
}

}  // namespace moorspec::test
