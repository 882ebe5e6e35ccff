// Panel solver with pure-Rankine kernels (omega -> inf and omega -> 0): exact hemisphere limits,
// WAMIT's hemisphere in 50 m, mesh convergence, y-symmetry against the full mesh.
#include <catch2/catch.hpp>

#include <cmath>

#include "bem_test_meshes.hpp"
#include "moorspec/bem/panel_solver.hpp"
#include "moorspec/bem/rankine_limits.hpp"

using namespace moorspec;
using namespace moorspec::bem;

namespace {
double hemisphere_volume(double R) { return 2.0 / 3.0 * units::pi * R * R * R; }
}  // namespace

TEST_CASE("hemisphere omega -> inf: A33/(rho V) -> 1/2, omega -> 0: A11/(rho V) -> 1/2", "[bem]") {
  // Both limits are half of the sphere's added mass rho V_sphere / 2: the hemisphere plus its
  // free-surface image is a sphere translating along z (antisymmetric image, phi = 0 on z = 0) or
  // along x (symmetric image, rigid lid). Constant source panels converge at first order in the
  // panel size; the check is the convergence rate and the Richardson-extrapolated limit.
  const double R = 1.0;
  const double rhoV = units::rho_seawater_kg_m3 * hemisphere_volume(R);
  const auto g_inf = RankineLimitGreenFunction::infinite_frequency_deep();
  const auto g_zero = RankineLimitGreenFunction::zero_frequency_deep();
  std::vector<double> a33, a11;
  for (int level : {6, 12, 24}) {
    const Mesh mesh = test::hemisphere_mesh(R, level, 2 * level, true);
    PanelSolver solver(mesh, {});
    const FrequencyResult inf = solver.solve(g_inf);
    const FrequencyResult zero = solver.solve(g_zero);
    a33.push_back(inf.added_mass(2, 2) / rhoV);
    a11.push_back(zero.added_mass(0, 0) / rhoV);
    INFO("level " << level << " panels " << 2 * mesh.panels.size() << " A33(inf)/rhoV " << a33.back()
                  << " A11(0)/rhoV " << a11.back());
    // Mode decoupling of a body of revolution: surge-heave, sway-roll-free couplings vanish.
    CHECK(std::abs(inf.added_mass(0, 2)) < 1e-6 * rhoV);
    CHECK(std::abs(inf.added_mass(1, 0)) < 1e-9 * rhoV);
    CHECK(inf.added_mass(1, 1) == Approx(inf.added_mass(0, 0)).epsilon(2e-2));  // discrete azimuths
    CHECK(inf.damping.isZero());
  }
  for (const auto* series : {&a33, &a11}) {
    const auto& v = *series;
    INFO("A/(rho V) at 3 levels: " << v[0] << " " << v[1] << " " << v[2]);
    const double e0 = v[0] - 0.5, e1 = v[1] - 0.5, e2 = v[2] - 0.5;
    CHECK(e1 / e0 < 0.8);  // first order: error ratio -> 1/2 per halving of the panel size
    CHECK(e2 / e1 > 0.35);
    CHECK(e2 / e1 < 0.65);
    CHECK(std::abs(e2) < 0.012);                        // 2304 panels: within 1.2 %
    CHECK(std::abs(2.0 * v[2] - v[1] - 0.5) < 2.5e-3);  // Richardson limit within 0.5 %
  }
}

TEST_CASE("y-symmetric half mesh gives the same result as the full mesh", "[bem]") {
  const Mesh half = test::hemisphere_mesh(1.0, 8, 12, true);
  const Mesh full = test::hemisphere_mesh(1.0, 8, 24, false);
  const auto g_inf = RankineLimitGreenFunction::infinite_frequency_deep();
  PanelSolverOptions options;
  options.reference_point_m = Vec3(0.1, 0.0, -0.2);  // couples translations and rotations
  const FrequencyResult a = PanelSolver(half, options).solve(g_inf);
  const FrequencyResult b = PanelSolver(full, options).solve(g_inf);
  const double scale = a.added_mass.cwiseAbs().maxCoeff();
  CHECK((a.added_mass - b.added_mass).cwiseAbs().maxCoeff() < 1e-10 * scale);
  CHECK((a.added_mass - a.added_mass.transpose()).cwiseAbs().maxCoeff() < 1e-3 * scale);
}

TEST_CASE("WAMIT hemisphere R 5 m in 50 m: infinite-frequency added mass", "[bem]") {
  // wamit_hemisphere_h50/sphere.out: A33(inf) = 130.91 rho (0.5006 rho V), A11(inf) = 71.70 rho
  // (0.274 rho V), 3943 panels. The bed at 50 m enters through the 4h-periodic image series.
  // Two meshes and first-order Richardson extrapolation (see the convergence test above).
  const double R = 5.0;
  const double rho = units::rho_seawater_kg_m3;
  double a11[2], a33[2], deep33 = 0.0;
  for (int l = 0; l < 2; ++l) {
    const int level = l == 0 ? 8 : 16;
    PanelSolver solver(test::hemisphere_mesh(R, level, 2 * level, true), {});
    const FrequencyResult h50 = solver.solve(RankineLimitGreenFunction::infinite_frequency_finite_depth(50.0, 4));
    a11[l] = h50.added_mass(0, 0) / rho;
    a33[l] = h50.added_mass(2, 2) / rho;
    if (l == 1) deep33 = solver.solve(RankineLimitGreenFunction::infinite_frequency_deep()).added_mass(2, 2) / rho;
  }
  const double a11_extrapolated = 2.0 * a11[1] - a11[0], a33_extrapolated = 2.0 * a33[1] - a33[0];
  INFO("A11(inf)/rho " << a11[0] << " " << a11[1] << " -> " << a11_extrapolated << "; A33(inf)/rho " << a33[0]
                       << " " << a33[1] << " -> " << a33_extrapolated << "; deep A33 " << deep33);
  CHECK(a11_extrapolated == Approx(71.70).epsilon(0.01));
  CHECK(a33_extrapolated == Approx(130.91).epsilon(0.01));
  CHECK(a33[1] == Approx(130.91).epsilon(0.03));
  // The bed barely matters at h/R = 10 (< 1 %), and it increases the heave added mass.
  CHECK(a33[1] > deep33);
  CHECK(a33[1] / deep33 - 1.0 < 0.01);
}
