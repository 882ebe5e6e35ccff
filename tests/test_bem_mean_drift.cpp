// Mean drift force and yaw moment (bem/mean_drift.hpp): far field (momentum and angular-momentum
// flux) against near field (pressure integration) on a fixed body in finite and infinite depth,
// the translation identity of the yaw moment, axisymmetric bodies, and the body-flow evaluation
// against the solver's own potentials.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <memory>

#include "moorspec/bem/database_builder.hpp"
#include "moorspec/bem/gdf.hpp"
#include "moorspec/bem/green_deep_water.hpp"
#include "moorspec/bem/green_finite_depth.hpp"
#include "moorspec/bem/mean_drift.hpp"
#include "moorspec/bem/panel_solver.hpp"
#include "support/bem_test_meshes.hpp"
#include "support/test_paths.hpp"

using namespace moorspec;
using namespace moorspec::bem;

namespace {

constexpr double kRho = units::rho_seawater_kg_m3, kG = units::gravity_m_s2;

// Half-immersed prolate spheroid x^2/a^2 + (y^2 + z^2)/b^2 = 1, z <= 0: the hemisphere mesh of
// radius b stretched along x, shifted by `offset` (x, y). Smooth, ship-like (a/b = 4) and not
// axisymmetric about z, so oblique seas give a yaw moment.
Mesh spheroid_mesh(double a, double b, int n_theta, int n_phi, bool half_y, const Vec3& offset = Vec3::Zero()) {
  Mesh mesh = test::hemisphere_mesh(b, n_theta, n_phi, half_y);
  for (auto& p : mesh.panels) {
    for (auto& v : p.vertices) {
      v.x() *= a / b;
      v += offset;
    }
    const FlatPanel flat = make_flat_panel(p.vertices);
    p.centroid = flat.centroid;
    p.normal = flat.normal;
    p.area_m2 = flat.area_m2;
  }
  mesh.name = "spheroid";
  return mesh;
}

double wavenumber_for_kh(double kh, double h) { return kh / h; }
double omega_for_k(double k, double h) { return std::sqrt(kG * k * (std::isinf(h) ? 1.0 : std::tanh(k * h))); }

}  // namespace

TEST_CASE("body flow reproduces the solver's potentials and the Neumann condition", "[bem][drift]") {
  PanelSolverOptions options;
  options.headings_rad = {0.5};
  const PanelSolver solver(spheroid_mesh(4.0, 1.0, 8, 16, true), options);
  const double h = 2.0, omega = omega_for_k(0.4, h);
  const FiniteDepthGreenFunction green(omega, h);
  const FrequencyResult r = solver.solve(green);
  for (int j : {0, 1, 5}) {
    Eigen::VectorXcd w = Eigen::VectorXcd::Zero(r.source_strength.cols());
    w[j] = 1.0;
    const PanelSolver::BodyFlow flow = solver.body_flow(green, r, w);
    const auto& gn = solver.full_generalised_normals();
    const std::vector<FlatPanel> panels = solver.full_body_panels();
    double worst_phi = 0.0, worst_vn = 0.0;
    for (int p = 0; p < solver.full_panel_count(); ++p) {
      worst_phi = std::max(worst_phi, std::abs(flow.potential[p] - r.radiation_potential_m(p, j)));
      const Complex vn = flow.velocity.row(p).dot(panels[p].normal.cast<Complex>());
      worst_vn = std::max(worst_vn, std::abs(vn - gn[p][j]));
    }
    INFO("mode " << j + 1 << " potential " << worst_phi << " normal velocity " << worst_vn);
    CHECK(worst_phi < 1e-9 * r.radiation_potential_m.col(j).cwiseAbs().maxCoeff());
    CHECK(worst_vn < 1e-9 * (j < 3 ? 1.0 : 4.0));
  }
}

TEST_CASE("mean drift, fixed spheroid: far field equals near field in finite and deep water", "[bem][drift]") {
  // Two independent evaluations of the same second-order theory. The near field (velocity at
  // panel centroids, waterline elevation extrapolated from the top panels) converges slowly:
  // between the 8 x 24 and 12 x 36 half meshes the near/far gap shrank from <= 5 % to <= 3.5 % of
  // |F| (docs/mean-drift.md), hence the 5 % tolerance on the finer mesh. The finite depth h = 2 m
  // (h/T = 2, as the LNG carrier's 16-20 m at 9-11 m draft) and kh = 0.4-1.6 checks the
  // finite-depth momentum flux E c_g/c of the far-field formula.
  PanelSolverOptions options;
  options.headings_rad = {0.0, 67.5 * units::deg, units::pi / 2};
  const double a = 4.0;
  const PanelSolver solver(spheroid_mesh(a, 1.0, 12, 36, true), options);
  for (double h : {2.0, std::numeric_limits<double>::infinity()}) {
    for (double k : {0.2, 0.4, 0.8}) {
      if (std::isinf(h) && k < 0.4) continue;
      const double omega = omega_for_k(k, h);
      std::unique_ptr<GreenFunction> green;
      if (std::isinf(h))
        green = std::make_unique<DeepWaterGreenFunction>(omega);
      else
        green = std::make_unique<FiniteDepthGreenFunction>(omega, h);
      const FrequencyResult r = solver.solve(*green);
      for (std::size_t b = 0; b < options.headings_rad.size(); ++b) {
        const MeanDrift far = mean_drift_far_field(solver, r, b);
        const MeanDrift near = mean_drift_near_field_fixed(solver, *green, r, b);
        const double f = std::hypot(far.surge_N_m2, far.sway_N_m2);
        const double df = std::hypot(far.surge_N_m2 - near.surge_N_m2, far.sway_N_m2 - near.sway_N_m2);
        const double s = kRho * kG;
        INFO("h " << h << " k " << k << " beta " << options.headings_rad[b] / units::deg << ": far (" << far.surge_N_m2 / s
                  << ", " << far.sway_N_m2 / s << ", " << far.yaw_Nm_m2 / s << ") near (" << near.surge_N_m2 / s << ", "
                  << near.sway_N_m2 / s << ", " << near.yaw_Nm_m2 / s << ") rho g A^2 [m, m, m^2]");
        CHECK(f > 0.0);
        CHECK(df < 0.05 * f);
        // Yaw: the near-field moment sums lever-arm contributions of size |F| a; its discretisation
        // error is of order 1 % of |F| a (it moved by 0.2-0.8 % of |F| a between the two meshes,
        // towards the far field). Within 5 % of the moment, or 1 % of |F| a where it is small.
        CHECK(std::abs(far.yaw_Nm_m2 - near.yaw_Nm_m2) < std::max(0.05 * std::abs(far.yaw_Nm_m2), 0.01 * f * a));
        if (b == 0 || b == 2) CHECK(std::abs(far.yaw_Nm_m2) < 1e-9 * f * a);  // symmetric incidence
        if (b == 0) CHECK(std::abs(far.sway_N_m2) < 1e-9 * f);
        if (b == 2) CHECK(std::abs(far.surge_N_m2) < 1e-9 * f);
      }
    }
  }
}

TEST_CASE("mean drift yaw moment: translating the body adds d x F (far field and near field)", "[bem][drift]") {
  // The far-field moment is taken about x = y = 0; for the body moved by d the incident-wave
  // phase at the body and the pattern's phase centre change, and the cross term of the moment
  // must combine with the force exactly as M(origin) = M(body) + (d x F)_z. Any slip in the
  // moment's cross term or its normalisation breaks this identity.
  const Vec3 d(1.5, -0.7, 0.0);
  PanelSolverOptions options;
  options.headings_rad = {40.0 * units::deg};
  const double h = 2.0, omega = omega_for_k(0.5, h);
  const FiniteDepthGreenFunction green(omega, h);
  const PanelSolver centred(spheroid_mesh(4.0, 1.0, 8, 48, false), options);
  const PanelSolver moved(spheroid_mesh(4.0, 1.0, 8, 48, false, d), options);
  const FrequencyResult r0 = centred.solve(green), r1 = moved.solve(green);
  const MeanDrift m0 = mean_drift_far_field(centred, r0, 0), m1 = mean_drift_far_field(moved, r1, 0);
  const double f = std::hypot(m0.surge_N_m2, m0.sway_N_m2);
  INFO("centred " << m0.surge_N_m2 << " " << m0.sway_N_m2 << " " << m0.yaw_Nm_m2 << " moved " << m1.surge_N_m2 << " "
                  << m1.sway_N_m2 << " " << m1.yaw_Nm_m2);
  CHECK(m1.surge_N_m2 == Approx(m0.surge_N_m2).epsilon(1e-6));
  CHECK(m1.sway_N_m2 == Approx(m0.sway_N_m2).epsilon(1e-6));
  const double expected = m0.yaw_Nm_m2 + d.x() * m0.sway_N_m2 - d.y() * m0.surge_N_m2;
  CHECK(std::abs(m1.yaw_Nm_m2 - expected) < 1e-6 * f * 4.0);
  const MeanDrift n0 = mean_drift_near_field_fixed(centred, green, r0, 0);
  const MeanDrift n1 = mean_drift_near_field_fixed(moved, green, r1, 0);
  CHECK(std::abs(n1.yaw_Nm_m2 - (n0.yaw_Nm_m2 + d.x() * n0.sway_N_m2 - d.y() * n0.surge_N_m2)) < 1e-6 * f * 4.0);
}

TEST_CASE("mean drift of a body of revolution: same for every heading, along it, no yaw", "[bem][drift]") {
  PanelSolverOptions options;
  options.reference_point_m = Vec3(0.3, 0.0, -0.2);
  options.headings_rad = {0.0, 1.0};
  const PanelSolver solver(test::truncated_cylinder_mesh(1.0, 0.5, 48, 12, 12, true), options);
  for (double period : {2.5, 4.0}) {
    const FrequencyResult r = solver.solve(FiniteDepthGreenFunction(2 * units::pi / period, 10.0));
    const MeanDrift f0 = mean_drift_far_field(solver, r, 0), f1 = mean_drift_far_field(solver, r, 1);
    const double n0 = std::hypot(f0.surge_N_m2, f0.sway_N_m2), n1 = std::hypot(f1.surge_N_m2, f1.sway_N_m2);
    CHECK(f0.surge_N_m2 > 0.0);  // pushed along the wave direction
    CHECK(std::abs(f0.sway_N_m2) < 1e-9 * n0);
    CHECK(n1 == Approx(n0).epsilon(1e-3));
    CHECK(std::atan2(f1.sway_N_m2, f1.surge_N_m2) == Approx(1.0).epsilon(1e-3));
    CHECK(std::abs(f0.yaw_Nm_m2) < 1e-3 * n0);
    CHECK(std::abs(f1.yaw_Nm_m2) < 1e-3 * n0);
  }
}

TEST_CASE("mean drift: bad requests are named", "[bem][drift]") {
  PanelSolverOptions options;
  options.headings_rad = {0.0};
  const PanelSolver solver(test::hemisphere_mesh(1.0, 4, 8, true), options);
  const FiniteDepthGreenFunction green(2.0, 5.0);
  const FrequencyResult r = solver.solve(green);
  CHECK_THROWS_WITH(mean_drift_far_field(solver, r, 3), Catch::Contains("heading index 3"));
  FarFieldDriftOptions few;
  few.n_theta = 4;
  CHECK_THROWS_WITH(mean_drift_far_field(solver, r, 0, nullptr, few), Catch::Contains("n_theta"));
  CHECK_THROWS_WITH(mean_drift_near_field_fixed(solver, FiniteDepthGreenFunction(2.5, 5.0), r, 0),
                    Catch::Contains("not the one"));
}

TEST_CASE("waterline edges of a real (warped) mesh are all found", "[bem][drift]") {
  // The MSS tanker mesh: every panel edge with both raw vertices at z = 0 is a waterline edge
  // (counted from the file, both halves). FlatPanel projection moves warped panels' vertices off
  // z = 0; a too-tight tolerance silently dropped 62 % of the waterline term (docs/mean-drift.md).
  const Mesh mesh = read_gdf(test::shared_data("hydro/mss_tanker_wamit_deep/tanker.gdf"));
  int raw = 0;
  double raw_length = 0.0;
  for (const auto& p : mesh.panels)
    for (int e = 0; e < 4; ++e) {
      const Vec3& a = p.vertices[e];
      const Vec3& b = p.vertices[(e + 1) % 4];
      if (a.z() == 0.0 && b.z() == 0.0 && (a - b).norm() > 1e-9) ++raw, raw_length += (a - b).norm();
    }
  PanelSolverOptions options;
  options.headings_rad = {0.0};
  const PanelSolver solver(mesh, options);
  const std::vector<WaterlineEdge> edges = waterline_edges(solver);
  CHECK(raw > 100);
  CHECK(static_cast<int>(edges.size()) == 2 * raw);
  double length = 0.0;
  for (const auto& e : edges) length += e.length_m;
  CHECK(length == Approx(2 * raw_length).epsilon(1e-3));  // both sides of the hull
}

TEST_CASE("free-floating drift through the builder: translating the body adds d x F to the yaw moment", "[bem][drift]") {
  // The builder's free-floating motions (mass, hydrostatics and radiation about the frame origin)
  // change completely when the body is moved away from the origin, while the physics does not:
  // the drift force must be unchanged and the moment about the origin must gain (d x F)_z. This
  // checks the motion terms of the far-field moment (radiated waves of every mode, rotational
  // modes about the right point) beyond the fixed-body checks above.
  const Vec3 d(2.0, -1.2, 0.0);
  DatabaseBuildOptions o;
  o.water_depth_m = 2.0;
  o.periods_s = {2 * units::pi / omega_for_k(0.4, 2.0), 2 * units::pi / omega_for_k(0.8, 2.0)};
  o.headings_rad = {0.0, 40 * units::deg, 90 * units::deg, 150 * units::deg, 200 * units::deg, 300 * units::deg};
  o.mass.kg_m = 0.9;  // CoG 0.1 m below the waterline (keel at -1 m)
  o.mass.kxx_m = 0.5;
  o.mass.kyy_m = o.mass.kzz_m = 1.5;
  o.external_damping(3, 3) = 200.0;  // bound the roll resonance
  const DatabaseBuildResult a = build_database(spheroid_mesh(4.0, 1.0, 8, 48, false), o);
  const DatabaseBuildResult b = build_database(spheroid_mesh(4.0, 1.0, 8, 48, false, d), o);
  const ModeTable& ta = a.database.mean_drift_momentum;
  const ModeTable& tb = b.database.mean_drift_momentum;
  REQUIRE(ta.values.size() == tb.values.size());
  for (std::size_t i = 0; i < ta.values.size(); ++i) {
    const double fx = ta.values[i][0].real(), fy = ta.values[i][1].real(), mz = ta.values[i][5].real();
    const double f = std::hypot(fx, fy);
    INFO("entry " << i << ": centred (" << fx << ", " << fy << ", " << mz << ") moved (" << tb.values[i][0].real() << ", "
                  << tb.values[i][1].real() << ", " << tb.values[i][5].real() << ")");
    CHECK(std::abs(tb.values[i][0].real() - fx) < 1e-5 * f + 1e-9);
    CHECK(std::abs(tb.values[i][1].real() - fy) < 1e-5 * f + 1e-9);
    CHECK(std::abs(tb.values[i][5].real() - (mz + d.x() * fy - d.y() * fx)) < 1e-5 * f * 4.0 + 1e-9);
  }
  // And the motions matter: free-floating drift differs from the fixed body's.
  PanelSolverOptions so;
  so.headings_rad = {40 * units::deg};
  const PanelSolver fixed_solver(spheroid_mesh(4.0, 1.0, 8, 48, false), so);
  const FrequencyResult r = fixed_solver.solve(FiniteDepthGreenFunction(omega_for_k(0.4, 2.0), 2.0));
  const MeanDrift fixed = mean_drift_far_field(fixed_solver, r, 0);
  std::size_t i_omega = a.database.omega_rad_s[0] < a.database.omega_rad_s[1] ? 0 : 1;  // omega of k = 0.4
  const Vec6c free40 = ta.values[a.database.flat_index(i_omega, 1)];
  INFO("fixed sway " << fixed.sway_N_m2 << " free " << free40[1].real());
  CHECK(std::abs(free40[1].real() - fixed.sway_N_m2) > 0.05 * std::abs(fixed.sway_N_m2));
}
