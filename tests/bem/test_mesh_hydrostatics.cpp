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

// exact_flat integrates the degree <= 2 integrands exactly on flat panels, so against closed-form
// values (box, regular n-gon) only floating-point round-off of sums over <= 10^3 panels remains.
constexpr double kExactQuadratureRoundOffRelTol = 1e-12;
constexpr double kExactQuadratureRoundOffAbs_m = 1e-12;  // x_B of a symmetric box, same origin
// Box, centroid rule: the 1/n^2 error law is an identity; what is left is round-off of
// I/I_exact - 1 (about 1e-14 here). No derivation of the values; measured 0 difference on 2026-12-18.
constexpr double kErrorLawRoundOffRelTol = 1e-9;
constexpr double kErrorRatioRoundOffRelTol = 1e-6;
// 256-gon: it misses (2 pi/n)^2/6 = 1.0e-4 of the circle's area and 2.0e-4 of its I (measured
// 1.00e-4 and 2.01e-4); the bounds are those deficits x1.2.
constexpr double kPolygonAreaDeficitRelTol = 1.2e-4;
constexpr double kPolygonInertiaDeficitRelTol = 2.4e-4;
// Inscribed hemisphere, O(h^2): relative error <= C / n^2. Measured C = 1.03 (volume), 0.21 (z_B),
// 0.41 (A_wp), 0.82 (I_T) for n = 8, 16, 32; the bounds are 3 and 6.
constexpr double kSphereSecondOrderCoef = 3.0;
constexpr double kSphereInertiaSecondOrderCoef = 6.0;
// Second order means the error falls x4 per halving; x3 leaves room for the pre-asymptotic n = 8.
constexpr double kMinSecondOrderErrorRatio = 3.0;
// Submerged sphere, d_theta = d_phi = pi/32: deficit ~ d_theta^2 / 3; measured 0.42 d_theta^2, bound 1/2.
constexpr double kSphereVolumeDeficitCoef = 0.5;
// Submerged sphere: quantities that are zero or exact by symmetry, up to round-off (measured
// |A_wp| = 0, z_B exact). No derivation of the values.
constexpr double kSymmetryRoundOffAbs = 1e-9;
constexpr double kSymmetryRoundOffRelTol = 1e-9;
// Restoring terms that vanish by geometry (C33 of a submerged body, C34 of a symmetric hull), in
// units of rho g: round-off only (measured -5e-10 and -2e-10). No derivation of 1e-6.
constexpr double kZeroRestoringRoundOffAbs = 1e-6;
// WAMIT 6.3 tanker_out_head.txt prints volumes to 0.1 m^3: one unit of the last digit
// (measured 0.010 to 0.065 m^3).
constexpr double kWamitVolumePrintAbs_m3 = 0.1;
// CoB printed to 1e-6 m; measured 1.7e-4 m (x) and 7.5e-5 m (z) off. No derivation of 5e-4: x3 margin
// over the measured residual.
constexpr double kWamitCentreOfBuoyancyAbs_m = 5e-4;
constexpr double kWamitZeroByCentrePlaneAbs_m = 1e-9;  // y_B of a symmetric mesh: round-off
// tanker.hst prints 7 significant digits; measured up to 1.1e-5 (C35), 1.5e-6 (C55): x2 margin,
// no derivation beyond that.
constexpr double kWamitRestoringRelTol = 2e-5;
// C46 = rho g (m/rho x_g - int x dV) is a difference of two 3.6e5 terms: 5 units = 1.4e-5 of them
// (measured 0.95 off).
constexpr double kWamitC46CancellationAbs = 5.0;
// exact_flat vs centroid rule for I_T: the panels' own second moments, (dy)^2/12 per unit area;
// no derivation of 5e-3 for this mesh.
constexpr double kCentroidVsExactInertiaRelTol = 5e-3;
}  // namespace

TEST_CASE("box barge: exact flat-panel integration reproduces the analytic values") {
  const double L = 20, B = 8, T = 3;
  for (bool half : {false, true}) {
    const Mesh box = make_box_mesh(L, B, T, 10, 4, 3, half);
    const MeshHydrostatics h = compute_mesh_hydrostatics(box, kExact);
    CHECK(h.volume_x_m3 == Approx(L * B * T).epsilon(kExactQuadratureRoundOffRelTol));
    CHECK(h.volume_y_m3 == Approx(L * B * T).epsilon(kExactQuadratureRoundOffRelTol));
    CHECK(h.volume_z_m3 == Approx(L * B * T).epsilon(kExactQuadratureRoundOffRelTol));
    CHECK(h.centre_of_buoyancy_m.z() == Approx(-T / 2).epsilon(kExactQuadratureRoundOffRelTol));
    CHECK(h.centre_of_buoyancy_m.x() == Approx(0.0).margin(kExactQuadratureRoundOffAbs_m));
    CHECK(h.waterplane_area_m2 == Approx(L * B).epsilon(kExactQuadratureRoundOffRelTol));
    CHECK(h.waterplane_i_transverse_m4 == Approx(L * B * B * B / 12).epsilon(kExactQuadratureRoundOffRelTol));
    CHECK(h.waterplane_i_longitudinal_m4 == Approx(B * L * L * L / 12).epsilon(kExactQuadratureRoundOffRelTol));
    CHECK(h.bm_transverse_m == Approx(B * B / (12 * T)).epsilon(kExactQuadratureRoundOffRelTol));
    CHECK(h.kb_m == Approx(T / 2).epsilon(kExactQuadratureRoundOffRelTol));
    CHECK(h.wetted_area_m2 == Approx(L * B + 2 * (L + B) * T).epsilon(kExactQuadratureRoundOffRelTol));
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
    CHECK(error == Approx(1.0 / (n * n)).epsilon(kErrorLawRoundOffRelTol));
    if (previous_error > 0.0) CHECK(previous_error / error == Approx(4.0).epsilon(kErrorRatioRoundOffRelTol));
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
    CHECK(h.waterplane_area_m2 == Approx(area).epsilon(kExactQuadratureRoundOffRelTol));
    CHECK(h.volume_m3 == Approx(area * T).epsilon(kExactQuadratureRoundOffRelTol));
    const double polygon_i = area / 24 * (6 * R * R - side * side);
    CHECK(h.waterplane_i_transverse_m4 == Approx(polygon_i).epsilon(kExactQuadratureRoundOffRelTol));
    CHECK(h.waterplane_i_longitudinal_m4 == Approx(polygon_i).epsilon(kExactQuadratureRoundOffRelTol));
    CHECK(h.centre_of_buoyancy_m.z() == Approx(-T / 2).epsilon(kExactQuadratureRoundOffRelTol));
  }
  // 256 sides: the polygon misses (2 pi/n)^2/6 = 1.0e-4 of the circle's area, twice that of I.
  const MeshHydrostatics fine = compute_mesh_hydrostatics(make_vertical_cylinder_mesh(R, T, 256, 8, 4), kExact);
  CHECK(fine.volume_m3 == Approx(kPi * R * R * T).epsilon(kPolygonAreaDeficitRelTol));
  CHECK(fine.waterplane_i_transverse_m4 == Approx(kPi * std::pow(R, 4) / 4).epsilon(kPolygonInertiaDeficitRelTol));
}

TEST_CASE("hemisphere and submerged sphere converge to the analytic values") {
  const double R = 5.0;
  double previous = 1.0;
  for (int n : {8, 16, 32}) {
    const MeshHydrostatics h = compute_mesh_hydrostatics(make_sphere_mesh(R, 0.0, n, 4 * n, true, true), kExact);
    const double v_exact = 2.0 / 3.0 * kPi * R * R * R;
    const double error = std::abs(h.volume_m3 / v_exact - 1.0);
    CHECK(error < kSphereSecondOrderCoef / (n * n));  // inscribed polyhedron: O(h^2)
    CHECK(error < previous / kMinSecondOrderErrorRatio);
    previous = error;
    CHECK(h.centre_of_buoyancy_m.z() == Approx(-3.0 * R / 8.0).epsilon(kSphereSecondOrderCoef / (n * n)));
    CHECK(h.waterplane_area_m2 == Approx(kPi * R * R).epsilon(kSphereSecondOrderCoef / (n * n)));
    CHECK(h.waterplane_i_transverse_m4 ==
          Approx(kPi * std::pow(R, 4) / 4).epsilon(kSphereInertiaSecondOrderCoef / (n * n)));
  }
  // A fully submerged sphere: no waterplane, centre of buoyancy at the centre.
  const MeshHydrostatics s = compute_mesh_hydrostatics(make_sphere_mesh(2.0, -10.0, 32, 64, false, true), kExact);
  // Inscribed polyhedron with d_theta = d_phi = pi/32: volume deficit ~ d_theta^2 / 3 (bound 1/2).
  const double d_theta = kPi / 32;
  CHECK(s.volume_m3 == Approx(4.0 / 3.0 * kPi * 8.0).epsilon(kSphereVolumeDeficitCoef * d_theta * d_theta));
  CHECK(s.volume_m3 < 4.0 / 3.0 * kPi * 8.0);
  CHECK(s.waterplane_area_m2 == Approx(0.0).margin(kSymmetryRoundOffAbs));
  CHECK(s.centre_of_buoyancy_m.z() == Approx(-10.0).epsilon(kSymmetryRoundOffRelTol));
  const Mat6 c = hydrostatic_restoring_matrix(s, {Vec3(0, 0, -10.5)});
  // Submerged body with G below B: C44 = C55 = rho g V (z_b - z_g) (Newman 1977, 6.16).
  const double rho_g = units::rho_seawater_kg_m3 * units::gravity_m_s2;
  CHECK(c(3, 3) == Approx(rho_g * s.volume_m3 * 0.5).epsilon(kSymmetryRoundOffRelTol));
  CHECK(c(2, 2) == Approx(0.0).margin(kZeroRestoringRoundOffAbs));
}

TEST_CASE("MSS tanker: volumes, CoB and .hst restoring reproduce WAMIT 6.3") {
  const Mesh tanker = read_gdf(test::shared_data("hydro/mss_tanker_wamit_deep/tanker.gdf"));
  const MeshHydrostatics h = compute_mesh_hydrostatics(tanker);  // panel-centroid rule, as WAMIT
  // tanker_out_head.txt: VOLX, VOLY, VOLZ 92309.5 92313.2 92314.5; CoB (3.925910, 0, -4.815541).
  CHECK(h.volume_x_m3 == Approx(92309.5).margin(kWamitVolumePrintAbs_m3));
  CHECK(h.volume_y_m3 == Approx(92313.2).margin(kWamitVolumePrintAbs_m3));
  CHECK(h.volume_z_m3 == Approx(92314.5).margin(kWamitVolumePrintAbs_m3));
  CHECK(h.centre_of_buoyancy_m.x() == Approx(3.925910).margin(kWamitCentreOfBuoyancyAbs_m));
  CHECK(h.centre_of_buoyancy_m.y() == Approx(0.0).margin(kWamitZeroByCentrePlaneAbs_m));
  CHECK(h.centre_of_buoyancy_m.z() == Approx(-4.815541).margin(kWamitCentreOfBuoyancyAbs_m));

  // tanker.hst with the CoG (3.93, 0, 2.5) of tanker.frc; mass 94 620 210 kg (= rho * mean volume).
  RestoringOptions o;
  o.centre_of_gravity_m = Vec3(3.93, 0.0, 2.5);
  o.mass_kg = 94620210.0;
  const Mat6 c = hydrostatic_restoring_matrix(h, o) / (units::rho_seawater_kg_m3 * units::gravity_m_s2);
  CHECK(c(2, 2) == Approx(10221.5).epsilon(kWamitRestoringRelTol));
  CHECK(c(2, 4) == Approx(31916.31).epsilon(kWamitRestoringRelTol));
  CHECK(c(4, 2) == Approx(31916.31).epsilon(kWamitRestoringRelTol));
  CHECK(c(3, 3) == Approx(921490.6).epsilon(kWamitRestoringRelTol));
  CHECK(c(4, 4) == Approx(4.347174e7).epsilon(kWamitRestoringRelTol));
  CHECK(c(3, 5) == Approx(374.607).margin(kWamitC46CancellationAbs));
  CHECK(c(5, 3) == 0.0);
  CHECK(c(2, 3) == Approx(0.0).margin(kZeroRestoringRoundOffAbs));

  // The exact flat-panel rule differs from WAMIT's only by the panels' own second moments.
  const MeshHydrostatics e = compute_mesh_hydrostatics(tanker, kExact);
  CHECK(e.volume_z_m3 == Approx(h.volume_z_m3).epsilon(kExactQuadratureRoundOffRelTol));
  CHECK(e.waterplane_area_m2 == Approx(h.waterplane_area_m2).epsilon(kExactQuadratureRoundOffRelTol));
  CHECK(e.waterplane_i_transverse_m4 == Approx(h.waterplane_i_transverse_m4).epsilon(kCentroidVsExactInertiaRelTol));
}

TEST_CASE("inward normals: hydrostatics refuses a mesh with no positive volume") {
  Mesh box = make_box_mesh(10, 4, 2, 4, 2, 2);
  for (Panel& p : box.panels) std::swap(p.vertices[1], p.vertices[3]);
  box.update_geometry();
  CHECK_THROWS_AS(compute_mesh_hydrostatics(box), ModelError);
}
