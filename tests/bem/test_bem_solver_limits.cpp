// Panel solver with pure-Rankine kernels (omega -> inf and omega -> 0): exact hemisphere limits,
// WAMIT's hemisphere in 50 m, mesh convergence, y-symmetry against the full mesh.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "bem_test_meshes.hpp"
#include "moorspec/bem/panel_solver.hpp"
#include "moorspec/bem/rankine_limits.hpp"

using namespace moorspec;
using namespace moorspec::bem;

namespace {
// Measured values below: build/test_bem_solver_limits -s on 2026-12-18.
// Couplings that vanish for a body of revolution: round-off (-s prints 0 to 10 decimals). No
// derivation of 1e-6 and 1e-9.
constexpr double kSurgeHeaveCouplingRel = 1e-6;
constexpr double kSwaySurgeCouplingRel = 1e-9;
// A22 vs A11 on discrete azimuths: measured 0 to 10 decimals; no derivation of 2 %.
constexpr double kDiscreteAzimuthRelTol = 2e-2;
// First-order convergence: the error ratio per halving tends to 1/2. Measured e1/e0 <= 0.70,
// e2/e1 in 0.54-0.56; the bands have no derivation.
constexpr double kFirstHalvingRatioMax = 0.8;
constexpr double kSecondHalvingRatioMin = 0.35;
constexpr double kSecondHalvingRatioMax = 0.65;
// 2304 panels: within 1.2 % of the exact 1/2 (measured 0.95 %); Richardson limit within 0.5 %
// of 1/2 = 2.5e-3 (measured 1.7e-3).
constexpr double kFinestMeshLimitAbs = 0.012;
constexpr double kRichardsonLimitAbs = 2.5e-3;
// Half vs full mesh: the same linear system up to round-off (measured 0); symmetry of A on the
// full mesh: discretisation (measured 2.5e-6 of the largest term). No derivation of either.
constexpr double kHalfVersusFullRoundOffRel = 1e-10;
constexpr double kAddedMassSymmetryRel = 1e-3;
// WAMIT A(inf) of the hemisphere (printed to 0.01 rho): Richardson measured 0.16 % (A11) and
// 0.91 % (A33, x1.1 inside the bound), 16-level mesh 2.2 %. No derivation of 1 % and 3 %.
constexpr double kWamitRichardsonRelTol = 0.01;
constexpr double kWamitFineMeshRelTol = 0.03;
// The bed at h/R = 10 changes A33 by "< 1 %" (measured 0.07 %).
constexpr double kBedEffectAtTenRadiiMax = 0.01;
// Spheroid: A66 = A55 by axial symmetry up to the azimuthal discretisation (measured 0.69 %);
// Lamb's coefficients: Richardson measured 1.8 % (x1.1 inside), 32-level mesh 2.8 %. No derivation.
constexpr double kSpheroidAxisymmetryRelTol = 1e-2;
constexpr double kLambRichardsonRelTol = 0.02;
constexpr double kLambFineMeshRelTol = 0.04;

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
    CHECK(std::abs(inf.added_mass(0, 2)) < kSurgeHeaveCouplingRel * rhoV);
    CHECK(std::abs(inf.added_mass(1, 0)) < kSwaySurgeCouplingRel * rhoV);
    CHECK(inf.added_mass(1, 1) == Approx(inf.added_mass(0, 0)).epsilon(kDiscreteAzimuthRelTol));
    CHECK(inf.damping.isZero());
  }
  for (const auto* series : {&a33, &a11}) {
    const auto& v = *series;
    INFO("A/(rho V) at 3 levels: " << v[0] << " " << v[1] << " " << v[2]);
    const double e0 = v[0] - 0.5, e1 = v[1] - 0.5, e2 = v[2] - 0.5;
    CHECK(e1 / e0 < kFirstHalvingRatioMax);
    CHECK(e2 / e1 > kSecondHalvingRatioMin);
    CHECK(e2 / e1 < kSecondHalvingRatioMax);
    CHECK(std::abs(e2) < kFinestMeshLimitAbs);
    CHECK(std::abs(2.0 * v[2] - v[1] - 0.5) < kRichardsonLimitAbs);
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
  CHECK((a.added_mass - b.added_mass).cwiseAbs().maxCoeff() < kHalfVersusFullRoundOffRel * scale);
  CHECK((a.added_mass - a.added_mass.transpose()).cwiseAbs().maxCoeff() < kAddedMassSymmetryRel * scale);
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
  CHECK(a11_extrapolated == Approx(71.70).epsilon(kWamitRichardsonRelTol));
  CHECK(a33_extrapolated == Approx(130.91).epsilon(kWamitRichardsonRelTol));
  CHECK(a33[1] == Approx(130.91).epsilon(kWamitFineMeshRelTol));
  // The bed barely matters at h/R = 10 (< 1 %), and it increases the heave added mass.
  CHECK(a33[1] > deep33);
  CHECK(a33[1] / deep33 - 1.0 < kBedEffectAtTenRadiiMax);
}

namespace {
// The unbounded-fluid kernel 1/r alone: a body far from any boundary.
class UnboundedRankine final : public GreenFunction {
 public:
  const std::vector<RankineImage>& rankine_images() const override { return images_; }
  bool has_regular_part() const override { return false; }
  void regular_part(const Vec3&, const Vec3&, Complex& value, Vec3c& gradient_x) const override {
    value = 0.0;
    gradient_x.setZero();
  }
  double wavenumber_rad_m() const override { return 0.0; }
  double depth_m() const override { return std::numeric_limits<double>::infinity(); }
  double omega_rad_s() const override { return 0.0; }

 private:
  std::vector<RankineImage> images_{{1.0, 1.0, 0.0}};
};
}  // namespace

TEST_CASE("prolate spheroid in unbounded fluid: Lamb's translational and rotational added mass", "[bem]") {
  // Lamb (1932) Hydrodynamics sec. 373, semi-axes a > b = c, eccentricity e:
  //   alpha0 = 2(1-e^2)/e^3 (ln((1+e)/(1-e))/2 - e),  beta0 = 1/e^2 - (1-e^2)/(2e^3) ln((1+e)/(1-e)),
  //   k1 = alpha0/(2 - alpha0) (axial), k2 = beta0/(2 - beta0) (transverse),
  //   k' = e^4 (beta0 - alpha0) / ((2 - e^2)(2e^2 - (2 - e^2)(beta0 - alpha0))) (rotation about a
  //   transverse axis, relative to the displaced fluid's moment of inertia rho V (a^2 + b^2)/5).
  // An independent check of the rotational modes n_4..n_6 = x x n.
  const double a = 2.0, b = 1.0, e = std::sqrt(1.0 - b * b / (a * a));
  const double L = std::log((1 + e) / (1 - e));
  const double alpha0 = 2 * (1 - e * e) / (e * e * e) * (0.5 * L - e);
  const double beta0 = 1 / (e * e) - (1 - e * e) / (2 * e * e * e) * L;
  const double k1 = alpha0 / (2 - alpha0), k2 = beta0 / (2 - beta0);
  const double kr = std::pow(e, 4) * (beta0 - alpha0) / ((2 - e * e) * (2 * e * e - (2 - e * e) * (beta0 - alpha0)));
  const double rho = units::rho_seawater_kg_m3, V = 4.0 / 3.0 * units::pi * a * b * b;
  const UnboundedRankine green;
  double c[2][3];
  for (int l = 0; l < 2; ++l) {
    const int level = l == 0 ? 16 : 32;
    Mesh mesh;
    mesh.symmetric_y = true;
    test::add_sphere_patch(mesh, 1.0, units::pi, level, units::pi, 2 * units::pi, level);
    for (auto& p : mesh.panels) {
      for (auto& v : p.vertices) v.x() *= a;  // stretch the sphere into the spheroid
      const FlatPanel f = make_flat_panel(p.vertices);
      p.centroid = f.centroid;
      p.normal = f.normal;
      p.area_m2 = f.area_m2;
    }
    const FrequencyResult r = PanelSolver(mesh, {}).solve(green);
    c[l][0] = r.added_mass(0, 0) / (rho * V);
    c[l][1] = r.added_mass(1, 1) / (rho * V);
    c[l][2] = r.added_mass(4, 4) / (rho * V * (a * a + b * b) / 5);
    CHECK(r.added_mass(5, 5) == Approx(r.added_mass(4, 4)).epsilon(kSpheroidAxisymmetryRelTol));  // axisymmetric
  }
  const double exact[3] = {k1, k2, kr};
  for (int m = 0; m < 3; ++m) {
    const double extrapolated = 2 * c[1][m] - c[0][m];
    INFO("coefficient " << m << ": " << c[0][m] << " " << c[1][m] << " -> " << extrapolated << " Lamb " << exact[m]);
    CHECK(extrapolated == Approx(exact[m]).epsilon(kLambRichardsonRelTol));
    CHECK(c[1][m] == Approx(exact[m]).epsilon(kLambFineMeshRelTol));
  }
}

TEST_CASE("panel solver rejects invalid options and degenerate meshes with precise errors", "[bem]") {
  PanelSolverOptions options;
  std::string why;
  CHECK(options.is_valid(&why));
  options.rho_kg_m3 = -1.0;
  CHECK_FALSE(options.is_valid(&why));
  CHECK(why.find("rho_kg_m3") != std::string::npos);
  options = {};
  options.integrals.quadrature_within_diameters = 1.0;  // below exact_within_diameters
  CHECK_FALSE(options.is_valid(&why));
  CHECK(why.find("quadrature_within_diameters") != std::string::npos);
  CHECK_THROWS_AS(PanelSolver(test::hemisphere_mesh(1.0, 4, 8, true), options), InputError);

  Mesh empty;
  empty.name = "empty";
  CHECK_THROWS_WITH(PanelSolver(empty, {}), Catch::Contains("no panels"));
  Mesh bad = test::hemisphere_mesh(1.0, 4, 8, true);
  bad.name = "bad";
  bad.panels[3].vertices = {Vec3(0, 0, -1), Vec3(0, 0, -1), Vec3(0, 0, -1), Vec3(0, 0, -1)};
  CHECK_THROWS_WITH(PanelSolver(bad, {}), Catch::Contains("panel 4"));
}
