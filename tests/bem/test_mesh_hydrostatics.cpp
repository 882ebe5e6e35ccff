// Mesh hydrostatics against analytic bodies and WAMIT's hydrostatics of the MSS tanker.
#include <catch2/catch.hpp>
#include <cmath>

#include "moorspec/bem/gdf.hpp"
#include "moorspec/bem/hull_generator.hpp"
#include "moorspec/bem/mesh_hydrostatics.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::bem;

namespace {
const MeshHydrostaticsOptions kExact{PanelQuadrature::exact_flat};
const double kPi = units::pi;
}  // namespace

TEST_CASE("box barge: exact flat-panel integration reproduces the analytic values") {
  const double L = 20, B = 8, T = 3;
  for (bool half : {false, true}) {
    const Mesh box = make_box_mesh(L, B, T, 10, 4, 3, half);
    const MeshHydrostatics h = compute_mesh_hydrostatics(box, kExact);
    CHECK(h.volume_x_m3 == Approx(L * B * T).epsilon(1e-12));
    CHECK(h.volume_y_m3 == Approx(L * B * T).epsilon(1e-12));
    CHECK(h.volume_z_m3 == Approx(L * B * T).epsilon(1e-12));
    CHECK(h.centre_of_buoyancy_m.z() == Approx(-T / 2).epsilon(1e-12));
    CHECK(h.centre_of_buoyancy_m.x() == Approx(0.0).margin(1e-12));
    CHECK(h.waterplane_area_m2 == Approx(L * B).epsilon(1e-12));
    CHECK(h.waterplane_i_transverse_m4 == Approx(L * B * B * B / 12).epsilon(1e-12));
    CHECK(h.waterplane_i_longitudinal_m4 == Approx(B * L * L * L / 12).epsilon(1e-12));
    CHECK(h.bm_transverse_m == Approx(B * B / (12 * T)).epsilon(1e-12));
    CHECK(h.kb_m == Approx(T / 2).epsilon(1e-12));
    CHECK(h.wetted_area_m2 == Approx(L * B + 2 * (L + B) * T).epsilon(1e-12));
  }
}

TEST_CASE("box barge: the one-point (WAMIT) rule converges to the second moments as h^2") {
  const double L = 20, B = 8, T = 3;
  const double exact = L * B * B * B / 12;
  double previous_error = 0.0;
  for (int n : {2, 4, 8}) {
    const MeshHydrostatics h = compute_mesh_hydrostatics(make_box_mesh(L, B, T, 2 * n, n, n, true));
    const double error = std::abs(h.waterplane_i_transverse_m4 / exact - 1.0);
    // The centroid rule misses each bottom panel's own moment, (B/n)^2/12 per unit area: the
    // relative error of I_T is exactly 1/n^2 for a flat bottom.
    CHECK(error == Approx(1.0 / (n * n)).epsilon(1e-9));
    if (previous_error > 0.0) CHECK(previous_error / error == Approx(4.0).epsilon(1e-6));
    previous_error = error;
  }
}

TEST_CASE("vertical cylinder: inscribed polygon values and convergence to the circle") {
  const double R = 1.0, T = 0.5;
  for (int n : {16, 64}) {
    const MeshHydrostatics h = compute_mesh_hydrostatics(make_vertical_cylinder_mesh(R, T, n, 4, 4, true), kExact);
    // Regular n-gon of circumradius R: area n/2 R^2 sin(2 pi/n), I = A/24 (6 R^2 - a^2), side a.
    const double area = 0.5 * n * R * R * std::sin(2 * kPi / n);
    const double side = 2 * R * std::sin(kPi / n);
    CHECK(h.waterplane_area_m2 == Approx(area).epsilon(1e-12));
    CHECK(h.volume_m3 == Approx(area * T).epsilon(1e-12));
    CHECK(h.waterplane_i_transverse_m4 == Approx(area / 24 * (6 * R * R - side * side)).epsilon(1e-12));
    CHECK(h.waterplane_i_longitudinal_m4 == Approx(area / 24 * (6 * R * R - side * side)).epsilon(1e-12));
    CHECK(h.centre_of_buoyancy_m.z() == Approx(-T / 2).epsilon(1e-12));
  }
  // 256 sides: the polygon misses (2 pi/n)^2/6 = 1.0e-4 of the circle's area, twice that of I.
  const MeshHydrostatics fine = compute_mesh_hydrostatics(make_vertical_cylinder_mesh(R, T, 256, 8, 4), kExact);
  CHECK(fine.volume_m3 == Approx(kPi * R * R * T).epsilon(1.2e-4));
  CHECK(fine.waterplane_i_transverse_m4 == Approx(kPi * std::pow(R, 4) / 4).epsilon(2.4e-4));
}

TEST_CASE("hemisphere and submerged sphere converge to the analytic values") {
  const double R = 5.0;
  double previous = 1.0;
  for (int n : {8, 16, 32}) {
    const MeshHydrostatics h = compute_mesh_hydrostatics(make_sphere_mesh(R, 0.0, n, 4 * n, true, true), kExact);
    const double v_exact = 2.0 / 3.0 * kPi * R * R * R;
    const double error = std::abs(h.volume_m3 / v_exact - 1.0);
    CHECK(error < 3.0 / (n * n));  // inscribed polyhedron: O(h^2)
    CHECK(error < previous / 3.0);
    previous = error;
    CHECK(h.centre_of_buoyancy_m.z() == Approx(-3.0 * R / 8.0).epsilon(3.0 / (n * n)));
    CHECK(h.waterplane_area_m2 == Approx(kPi * R * R).epsilon(3.0 / (n * n)));
    CHECK(h.waterplane_i_transverse_m4 == Approx(kPi * std::pow(R, 4) / 4).epsilon(6.0 / (n * n)));
  }
  // A fully submerged sphere: no waterplane, centre of buoyancy at the centre.
  const MeshHydrostatics s = compute_mesh_hydrostatics(make_sphere_mesh(2.0, -10.0, 32, 64, false, true), kExact);
  // Inscribed polyhedron with d_theta = d_phi = pi/32: volume deficit ~ d_theta^2 / 3 (bound 1/2).
  const double d_theta = kPi / 32;
  CHECK(s.volume_m3 == Approx(4.0 / 3.0 * kPi * 8.0).epsilon(0.5 * d_theta * d_theta));
  CHECK(s.volume_m3 < 4.0 / 3.0 * kPi * 8.0);
  CHECK(s.waterplane_area_m2 == Approx(0.0).margin(1e-9));
  CHECK(s.centre_of_buoyancy_m.z() == Approx(-10.0).epsilon(1e-9));
  const Mat6 c = hydrostatic_restoring_matrix(s, {Vec3(0, 0, -10.5)});
  // Submerged body with G below B: C44 = C55 = rho g V (z_b - z_g) (Newman 1977, 6.16).
  CHECK(c(3, 3) == Approx(units::rho_seawater_kg_m3 * units::gravity_m_s2 * s.volume_m3 * 0.5).epsilon(1e-9));
  CHECK(c(2, 2) == Approx(0.0).margin(1e-6));
}

TEST_CASE("MSS tanker: volumes, CoB and .hst restoring reproduce WAMIT 6.3") {
  const Mesh tanker = read_gdf(test::shared_data("hydro/mss_tanker_wamit_deep/tanker.gdf"));
  const MeshHydrostatics h = compute_mesh_hydrostatics(tanker);  // panel-centroid rule, as WAMIT
  // tanker_out_head.txt: VOLX, VOLY, VOLZ 92309.5 92313.2 92314.5; CoB (3.925910, 0, -4.815541).
  CHECK(h.volume_x_m3 == Approx(92309.5).margin(0.1));
  CHECK(h.volume_y_m3 == Approx(92313.2).margin(0.1));
  CHECK(h.volume_z_m3 == Approx(92314.5).margin(0.1));
  CHECK(h.centre_of_buoyancy_m.x() == Approx(3.925910).margin(5e-4));
  CHECK(h.centre_of_buoyancy_m.y() == Approx(0.0).margin(1e-9));
  CHECK(h.centre_of_buoyancy_m.z() == Approx(-4.815541).margin(5e-4));

  // tanker.hst with the CoG (3.93, 0, 2.5) of tanker.frc; mass 94 620 210 kg (= rho * mean volume).
  RestoringOptions o;
  o.centre_of_gravity_m = Vec3(3.93, 0.0, 2.5);
  o.mass_kg = 94620210.0;
  const Mat6 c = hydrostatic_restoring_matrix(h, o) / (units::rho_seawater_kg_m3 * units::gravity_m_s2);
  CHECK(c(2, 2) == Approx(10221.5).epsilon(2e-5));
  CHECK(c(2, 4) == Approx(31916.31).epsilon(2e-5));
  CHECK(c(4, 2) == Approx(31916.31).epsilon(2e-5));
  CHECK(c(3, 3) == Approx(921490.6).epsilon(2e-5));
  CHECK(c(4, 4) == Approx(4.347174e7).epsilon(2e-5));
  // C46 = rho g (m/rho x_g - int x dV) is a difference of two 3.6e5 terms: 5 units = 1.4e-5 of them.
  CHECK(c(3, 5) == Approx(374.607).margin(5.0));
  CHECK(c(5, 3) == 0.0);
  CHECK(c(2, 3) == Approx(0.0).margin(1e-6));

  // The exact flat-panel rule differs from WAMIT's only by the panels' own second moments.
  const MeshHydrostatics e = compute_mesh_hydrostatics(tanker, kExact);
  CHECK(e.volume_z_m3 == Approx(h.volume_z_m3).epsilon(1e-12));
  CHECK(e.waterplane_area_m2 == Approx(h.waterplane_area_m2).epsilon(1e-12));
  CHECK(e.waterplane_i_transverse_m4 == Approx(h.waterplane_i_transverse_m4).epsilon(5e-3));
}

TEST_CASE("inward normals: hydrostatics refuses a mesh with no positive volume") {
  Mesh box = make_box_mesh(10, 4, 2, 4, 2, 2);
  for (Panel& p : box.panels) std::swap(p.vertices[1], p.vertices[3]);
  box.update_geometry();
  CHECK_THROWS_AS(compute_mesh_hydrostatics(box), ModelError);
}
