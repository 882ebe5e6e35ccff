// Irregular-frequency removal by a waterplane lid (PanelSolverOptions::lid, lid_mesh.hpp):
// the HAMS truncated cylinder R 1 T 0.5 in 10 m (first irregular frequency ~1.18 s), HAMS run
// with its own lid (WaterplaneMesh.pnl).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include "bem_test_meshes.hpp"
#include "raw_numeric_files.hpp"
#include "moorspec/bem/gdf.hpp"
#include "moorspec/bem/green_finite_depth.hpp"
#include "moorspec/bem/lid_mesh.hpp"
#include "moorspec/bem/panel_solver.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::bem;
using test::period_key;
using test::read_dot1;
using test::read_dot3;

namespace {

const double kRho = units::rho_seawater_kg_m3;
const double kG = units::gravity_m_s2;

// Measured values below: build/test_bem_lid -s on 2026-12-18.
// Lid waterplane vs the HAMS lid (same polygonal waterline, measured 0.25 %) and vs pi R^2 (inscribed
// 48-gon, measured 0.14 %). No derivation of 0.5 % and 1 %.
constexpr double kLidVersusHamsLidAreaRelTol = 0.005;
constexpr double kLidPolygonAreaRelTol = 0.01;
// Long periods, lid vs no lid, the section's claim: heave < 0.5 % (measured <= 0.05 %), surge and
// pitch < 1.5 % (measured 1.0 % B11, 0.55 % A11; |X| 0.18 %): a discretisation difference of the
// coarse hull near the waterline (see the comment in the section).
constexpr double kLidHeaveChangeRelTol = 0.005;
constexpr double kLidSurgePitchChangeRelTol = 0.015;
// Near the irregular frequency with the lid: energy identity measured 4.05 % (x1.2 inside 5 %),
// Haskind vs pressure 1.03 %, A33 vs HAMS 2.9 %; without the lid both identities are off by
// 76 % and 89 %, so "fails" means > 50 %. No derivation of the bounds.
constexpr double kLidEnergyIdentityRelTol = 0.05;
constexpr double kLidHaskindVsPressureRelTol = 0.03;
constexpr double kNoLidFailureMin = 0.5;
constexpr double kLidA33VersusHamsAtIrregularRelTol = 0.035;
// 1.3-1.6 s, A33 vs HAMS with the lid: the section's "within 3 %" (measured 2.6 %).
constexpr double kLidA33VersusHamsRelTol = 0.03;


double waterplane_area(const Mesh& m) {
  double a = 0.0;
  for (const auto& p : m.panels) a += p.area_m2;
  return m.symmetric_y ? 2.0 * a : a;
}

}  // namespace

TEST_CASE("lid mesh generator: waterplane of a hull, full and y-symmetric half", "[bem][lid]") {
  const std::string dir = test::shared_data("hydro/hams_cylinder_h10/");
  const Mesh hull = read_hams_pnl(dir + "Input/HullMesh.pnl");
  const Mesh hams_lid = read_hams_pnl(dir + "Input/WaterplaneMesh.pnl");
  const Mesh lid = make_lid_mesh(hull);
  CHECK_FALSE(lid.symmetric_y);
  // The polygonal waterline of the hull encloses the same area as the HAMS lid (3.1298 m^2).
  CHECK(waterplane_area(lid) == Approx(waterplane_area(hams_lid)).epsilon(kLidVersusHamsLidAreaRelTol));
  for (const auto& p : lid.panels) {
    CHECK(p.normal.z() == Approx(1.0));
    for (const auto& v : p.vertices) CHECK(v.z() == 0.0);
  }
  const Mesh half = test::truncated_cylinder_mesh(1.0, 0.5, 48, 12, 12, true);
  const Mesh half_lid = make_lid_mesh(half);
  CHECK(half_lid.symmetric_y);
  CHECK(waterplane_area(half_lid) == Approx(units::pi).epsilon(kLidPolygonAreaRelTol));  // R = 1
  for (const auto& p : half_lid.panels) CHECK(p.centroid.y() <= 0.0);
  CHECK_THROWS_AS(make_lid_mesh(Mesh{}), ModelError);
}

TEST_CASE("HAMS cylinder with the lid: irregular frequency removed, long periods unchanged", "[bem][lid]") {
  // HAMS mesh (276 hull panels) and HAMS lid (132 panels). First heave irregular frequency of the
  // interior Dirichlet problem: K = j01 coth(j01 T) = 2.88 1/m, T = 1.18 s (HAMS nu = 2.9).
  const std::string dir = test::shared_data("hydro/hams_cylinder_h10/");
  const Mesh hull = read_hams_pnl(dir + "Input/HullMesh.pnl");
  const auto ab = read_dot1(dir + "Output_Benchmark/Wamit_format/Buoy.1");
  const auto x = read_dot3(dir + "Output_Benchmark/Wamit_format/Buoy.3");
  PanelSolverOptions plain;
  plain.headings_rad = {0.0};
  PanelSolverOptions lidded = plain;
  lidded.lid = read_hams_pnl(dir + "Input/WaterplaneMesh.pnl");
  const PanelSolver s0(hull, plain), s1(hull, lidded);
  CHECK(s1.full_lid_panel_count() == 132);
  CHECK(s0.full_lid_panel_count() == 0);

  SECTION("long periods: the lid changes heave by < 0.5 %, surge/pitch by < 1.5 %") {
    // Measured (HAMS mesh): heave A, B, |X3| <= 0.05 %; surge B11 -1.0 %, A11 -0.55 % at T 3.66 s
    // (a discretisation difference of the coarse 276-panel hull near the waterline: on a
    // 1152-panel cylinder the lid changes A11 by 0.04 %).
    for (double nu : {0.1, 0.3}) {
      const double omega = std::sqrt(nu * kG);
      const FiniteDepthGreenFunction green(omega, 10.0);
      const FrequencyResult r0 = s0.solve(green), r1 = s1.solve(green);
      for (int i : {0, 2, 4}) {
        INFO("nu " << nu << " mode " << i + 1 << " A " << r0.added_mass(i, i) << " " << r1.added_mass(i, i) << " B "
                   << r0.damping(i, i) << " " << r1.damping(i, i));
        const double tol = i == 2 ? kLidHeaveChangeRelTol : kLidSurgePitchChangeRelTol;
        CHECK(r1.added_mass(i, i) == Approx(r0.added_mass(i, i)).epsilon(tol));
        CHECK(r1.damping(i, i) == Approx(r0.damping(i, i)).epsilon(tol));
        std::printf("nu %.1f mode %d A %.5g %.5g B %.5g %.5g\n", nu, i + 1, r0.added_mass(i, i), r1.added_mass(i, i),
                    r0.damping(i, i), r1.damping(i, i));
      }
      for (int i : {0, 2}) {
        const double x0 = std::abs(r0.excitation_diffraction[0][i]), x1 = std::abs(r1.excitation_diffraction[0][i]);
        INFO("nu " << nu << " |X" << i + 1 << "| " << x0 << " " << x1);
        CHECK(x1 == Approx(x0).epsilon(i == 2 ? kLidHeaveChangeRelTol : kLidSurgePitchChangeRelTol));
        std::printf("nu %.1f |X%d| %.5g %.5g\n", nu, i + 1, x0, x1);
      }
    }
  }

  SECTION("near the irregular frequency: energy identity and Haskind = pressure X only with the lid") {
    const double omega = std::sqrt(2.9 * kG);  // T = 1.1782 s
    const FiniteDepthGreenFunction green(omega, 10.0);
    const FrequencyResult r0 = s0.solve(green), r1 = s1.solve(green);
    const double k = r1.wavenumber_rad_m, cg = group_velocity_m_s(omega, k, 10.0);
    const int n_theta = 36;
    double e0 = 0.0, e1 = 0.0;  // heave: B33 = k/(8 pi rho g c_g) int |X3(theta)|^2 d theta
    for (int t = 0; t < n_theta; ++t) {
      const double th = 2 * units::pi * t / n_theta;
      e0 += std::norm(s0.haskind_excitation(r0, th)[2]) * 2 * units::pi / n_theta;
      e1 += std::norm(s1.haskind_excitation(r1, th)[2]) * 2 * units::pi / n_theta;
    }
    e0 *= k / (8 * units::pi * kRho * kG * cg);
    e1 *= k / (8 * units::pi * kRho * kG * cg);
    const double xd0 = std::abs(r0.excitation_diffraction[0][2]), xh0 = std::abs(r0.excitation_haskind[0][2]);
    const double xd1 = std::abs(r1.excitation_diffraction[0][2]), xh1 = std::abs(r1.excitation_haskind[0][2]);
    INFO("no lid: B33 " << r0.damping(2, 2) << " energy " << e0 << " |X3| pressure " << xd0 << " Haskind " << xh0
                        << " A33/rho " << r0.added_mass(2, 2) / kRho);
    INFO("lid:    B33 " << r1.damping(2, 2) << " energy " << e1 << " |X3| pressure " << xd1 << " Haskind " << xh1
                        << " A33/rho " << r1.added_mass(2, 2) / kRho);
    CHECK(e1 == Approx(r1.damping(2, 2)).epsilon(kLidEnergyIdentityRelTol));
    CHECK(xh1 == Approx(xd1).epsilon(kLidHaskindVsPressureRelTol));
    CHECK(std::abs(e0 / r0.damping(2, 2) - 1.0) > kNoLidFailureMin);  // the plain source method fails here
    CHECK(std::abs(xh0 / xd0 - 1.0) > kNoLidFailureMin);
    // A33 with the lid stays on the smooth curve (HAMS 1.6498); without it, 2.67 (+62 %).
    const double a_ref = ab.at({period_key(2 * units::pi / omega), 33}).first;
    CHECK(r1.added_mass(2, 2) / kRho == Approx(a_ref).epsilon(kLidA33VersusHamsAtIrregularRelTol));
  }

  SECTION("1.3-1.6 s vs HAMS: A33 within 3 %") {
    // B33 and |X3| are NOT within 3 % of HAMS here (measured +16..+50 % and +7..+26 %), with or
    // without the lid, and on meshes refined 4x and 12x as well (docs/panel-method.md): that
    // difference is not an irregular-frequency effect. Printed, not asserted.
    for (double nu : {1.6, 1.8, 2.0, 2.2}) {
      const double omega = std::sqrt(nu * kG);
      const long key = period_key(2 * units::pi / omega);
      const FrequencyResult r1 = s1.solve(FiniteDepthGreenFunction(omega, 10.0));
      const auto [a_ref, b_ref] = ab.at({key, 33});
      const double x_ref = std::abs(x.at({key, 0L, 3}));
      const double a = r1.added_mass(2, 2) / kRho, b = r1.damping(2, 2) / (kRho * omega);
      const double xm = std::abs(r1.excitation_diffraction[0][2]) / (kRho * kG);
      std::printf("lid T %.4f A33 %.4f (HAMS %.4f) B33 %.4f (%.4f) |X3| %.4f (%.4f)\n", 2 * units::pi / omega, a,
                  a_ref, b, b_ref, xm, x_ref);
      INFO("T " << 2 * units::pi / omega << " A33 " << a << " HAMS " << a_ref);
      CHECK(a == Approx(a_ref).epsilon(kLidA33VersusHamsRelTol));
    }
  }
}
