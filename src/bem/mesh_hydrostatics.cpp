// Mesh hydrostatics by divergence-theorem surface integrals (see mesh_hydrostatics.hpp).
#include "moorspec/bem/mesh_hydrostatics.hpp"
#include "moorspec/core/option_check.hpp"

#include <cmath>
#include <limits>

namespace moorspec::bem {

namespace {

/// Surface integrals accumulated over the wetted surface, outward normal n.
struct SurfaceMoments {
  double area = 0;
  double x_nx = 0, y_ny = 0, z_nz = 0;       // volume forms
  double xx_nx = 0, yy_ny = 0, zz_nz = 0;    // 2 x first moments of volume
  double nz = 0, x_nz = 0, y_nz = 0;         // -waterplane area, -moments
  double xx_nz = 0, yy_nz = 0, xy_nz = 0;    // -waterplane second moments

  /// Adds a flat triangle a, b, c lying in the plane with unit normal n, of area `area`.
  /// The mid-edge rule integrates polynomials of degree <= 2 exactly on a triangle.
  void add_triangle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& n, double tri_area) {
    const Vec3 m[3] = {0.5 * (a + b), 0.5 * (b + c), 0.5 * (c + a)};
    for (const Vec3& p : m) add_point(p, n, tri_area / 3.0);
  }

  /// Adds the integrands at point p with normal n and weight w [m^2].
  void add_point(const Vec3& p, const Vec3& n, double w) {
    area += w;
    x_nx += w * p.x() * n.x();
    y_ny += w * p.y() * n.y();
    z_nz += w * p.z() * n.z();
    xx_nx += w * p.x() * p.x() * n.x();
    yy_ny += w * p.y() * p.y() * n.y();
    zz_nz += w * p.z() * p.z() * n.z();
    nz += w * n.z();
    x_nz += w * p.x() * n.z();
    y_nz += w * p.y() * n.z();
    xx_nz += w * p.x() * p.x() * n.z();
    yy_nz += w * p.y() * p.y() * n.z();
    xy_nz += w * p.x() * p.y() * n.z();
  }

  /// Adds a panel as the flat mean-plane polygon used by the panel method: its vertices are
  /// projected on the mean plane and the polygon is split along both diagonals (averaged), so the
  /// result does not depend on the vertex numbering.
  void add_panel(const Panel& panel, PanelQuadrature quadrature) {
    if (!(panel.area_m2 > 0.0)) return;
    if (quadrature == PanelQuadrature::panel_centroid) {
      add_point(panel.centroid, panel.normal, panel.area_m2);
      return;
    }
    const Vec3& n = panel.normal;
    const auto& v = panel.vertices;
    const Vec3 mean = 0.25 * (v[0] + v[1] + v[2] + v[3]);
    Vec3 q[4];
    for (int i = 0; i < 4; ++i) q[i] = v[i] - (v[i] - mean).dot(n) * n;
    auto tri = [&](int i, int j, int k, double weight) {
      const double signed_area = 0.5 * (q[j] - q[i]).cross(q[k] - q[i]).dot(n);
      if (signed_area == 0.0) return;
      add_triangle(q[i], q[j], q[k], n, weight * signed_area);
    };
    tri(0, 1, 2, 0.5);
    tri(0, 2, 3, 0.5);
    tri(1, 2, 3, 0.5);
    tri(1, 3, 0, 0.5);
  }
};

}  // namespace

MeshHydrostatics compute_mesh_hydrostatics(const Mesh& mesh, const MeshHydrostaticsOptions& options) {
  require_valid(options, "bem::compute_mesh_hydrostatics options");
  const Mesh body = mesh.full_body();
  SurfaceMoments s;
  MeshHydrostatics h;
  h.min_corner_m = Vec3::Constant(std::numeric_limits<double>::infinity());
  h.max_corner_m = -h.min_corner_m;
  for (const Panel& panel : body.panels) {
    s.add_panel(panel, options.quadrature);
    for (const Vec3& p : panel.vertices) {
      h.min_corner_m = h.min_corner_m.cwiseMin(p);
      h.max_corner_m = h.max_corner_m.cwiseMax(p);
    }
  }
  h.volume_x_m3 = s.x_nx;
  h.volume_y_m3 = s.y_ny;
  h.volume_z_m3 = s.z_nz;
  h.volume_m3 = (s.x_nx + s.y_ny + s.z_nz) / 3.0;
  if (body.panels.empty() || !(h.volume_m3 > 0.0) || !(h.volume_x_m3 > 0.0) || !(h.volume_y_m3 > 0.0) ||
      !(h.volume_z_m3 > 0.0))
    throw ModelError("mesh '" + mesh.name + "' encloses no positive volume (VOLX " + format_option_value(h.volume_x_m3) +
                     ", VOLY " + format_option_value(h.volume_y_m3) + ", VOLZ " + format_option_value(h.volume_z_m3) +
                     " m^3): normals inward or mesh not closed; run 'moorspec mesh check'");
  h.buoyancy_moment_m4 = Vec3(0.5 * s.xx_nx, 0.5 * s.yy_ny, 0.5 * s.zz_nz);
  h.centre_of_buoyancy_m =
      Vec3(h.buoyancy_moment_m4.x() / h.volume_x_m3, h.buoyancy_moment_m4.y() / h.volume_y_m3,
           h.buoyancy_moment_m4.z() / h.volume_z_m3);
  h.wetted_area_m2 = s.area;

  h.waterplane_area_m2 = -s.nz;
  h.waterplane_sx_m3 = -s.x_nz;
  h.waterplane_sy_m3 = -s.y_nz;
  h.waterplane_ixx_origin_m4 = -s.yy_nz;  // int y^2 dA: about the x axis
  h.waterplane_iyy_origin_m4 = -s.xx_nz;  // int x^2 dA: about the y axis
  h.waterplane_ixy_origin_m4 = -s.xy_nz;
  if (h.waterplane_area_m2 > 0.0) {
    const double xf = h.waterplane_sx_m3 / h.waterplane_area_m2;
    const double yf = h.waterplane_sy_m3 / h.waterplane_area_m2;
    h.waterplane_centroid_m = Vec3(xf, yf, 0.0);
    // Parallel-axis theorem to the centroid.
    h.waterplane_i_transverse_m4 = h.waterplane_ixx_origin_m4 - h.waterplane_area_m2 * yf * yf;
    h.waterplane_i_longitudinal_m4 = h.waterplane_iyy_origin_m4 - h.waterplane_area_m2 * xf * xf;
    h.waterplane_ixy_m4 = h.waterplane_ixy_origin_m4 - h.waterplane_area_m2 * xf * yf;
  }
  h.bm_transverse_m = h.waterplane_i_transverse_m4 / h.volume_m3;
  h.bm_longitudinal_m = h.waterplane_i_longitudinal_m4 / h.volume_m3;
  h.keel_z_m = h.min_corner_m.z();
  h.kb_m = h.centre_of_buoyancy_m.z() - h.keel_z_m;
  return h;
}

Mat6 hydrostatic_restoring_matrix(const MeshHydrostatics& h, const RestoringOptions& o) {
  require_valid(o, "bem::hydrostatic_restoring_matrix options");
  const double rho_g = o.rho_kg_m3 * o.gravity_m_s2;
  const double mass_kg = o.mass_kg.value_or(o.rho_kg_m3 * h.volume_m3);
  const double m_g = o.include_gravity ? mass_kg * o.gravity_m_s2 : 0.0;
  const Vec3& g = o.centre_of_gravity_m;
  const Vec3& b = h.buoyancy_moment_m4;  // int x dV, int y dV, int z dV
  Mat6 c = Mat6::Zero();
  // WAMIT v7 manual eq. (3.6)-(3.7) written with the waterplane integrals and buoyancy moments.
  c(2, 2) = rho_g * h.waterplane_area_m2;
  c(2, 3) = c(3, 2) = rho_g * h.waterplane_sy_m3;
  c(2, 4) = c(4, 2) = -rho_g * h.waterplane_sx_m3;
  c(3, 3) = rho_g * (h.waterplane_ixx_origin_m4 + b.z()) - m_g * g.z();
  c(3, 4) = c(4, 3) = -rho_g * h.waterplane_ixy_origin_m4;
  c(3, 5) = -rho_g * b.x() + m_g * g.x();
  c(4, 4) = rho_g * (h.waterplane_iyy_origin_m4 + b.z()) - m_g * g.z();
  c(4, 5) = -rho_g * b.y() + m_g * g.y();
  return c;
}

}  // namespace moorspec::bem

namespace moorspec::bem {

bool MeshHydrostaticsOptions::is_valid(std::string* why) const {
  return OptionCheck("MeshHydrostaticsOptions", why)
      .rule(quadrature == PanelQuadrature::panel_centroid || quadrature == PanelQuadrature::exact_flat, "quadrature",
            std::to_string(static_cast<int>(quadrature)), "must be panel_centroid or exact_flat");
}

bool RestoringOptions::is_valid(std::string* why) const {
  return OptionCheck("RestoringOptions", why)
      .finite("centre_of_gravity_m", centre_of_gravity_m)
      .greater("rho_kg_m3", rho_kg_m3, 0.0)
      .greater("gravity_m_s2", gravity_m_s2, 0.0)
      .greater("mass_kg", mass_kg.value_or(1.0), 0.0);
}

}  // namespace moorspec::bem
