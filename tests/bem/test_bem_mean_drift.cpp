// Mean drift force and yaw moment (bem/mean_drift.hpp): far field (momentum and angular-momentum
// flux) against near field (pressure integration) on a fixed body in finite and infinite depth,
// the translation identity of the yaw moment, axisymmetric bodies, and the body-flow evaluation
// against the solver's own potentials.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <cstdio>
#include <memory>

#include "moorspec/bem/database_builder.hpp"
#include "moorspec/bem/gdf.hpp"
#include "moorspec/bem/green_deep_water.hpp"
#include "moorspec/bem/green_finite_depth.hpp"
#include "moorspec/bem/mean_drift.hpp"
#include "moorspec/bem/mesh_hydrostatics.hpp"
#include "moorspec/bem/panel_solver.hpp"
#include "bem_test_meshes.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::bem;

namespace {

constexpr double kRho = units::rho_seawater_kg_m3, kG = units::gravity_m_s2;

// Measured values below: build/test_bem_mean_drift -s on 2026-12-25 (worst over each loop).
// body_flow re-evaluates the solver's own influence integrals from its source strengths: round-off
// and the dense solve's residual (measured 1.8e-15 of max |phi| and 3.5e-11 in normal velocity per
// unit body velocity).
constexpr double kBodyFlowPotentialRel = 1e-9;
constexpr double kNeumannResidualAbs = 1e-9;
// Fixed spheroid, 12 x 36 half mesh, near vs far field (docs/mean-drift.md sec. 3): the force gap
// shrank from <= 5 % (8 x 24) to <= 3.5 % of |F| (measured 3.7 % here); yaw within 5 % of the
// moment or 1 % of |F| a where the moment is small (measured at 0.65 of that bound). Discretisation
// residuals; the bounds are the coarser mesh's level.
constexpr double kFixedNearFarForceRel = 0.05;
constexpr double kFixedNearFarYawRel = 0.05;
constexpr double kFixedNearFarYawLeverRel = 0.01;
// Zero by symmetric incidence (head/beam seas, body of revolution in head seas): round-off only
// (measured 3.0e-14 of |F| a, 1e-14 of |F|).
constexpr double kSymmetricIncidenceZeroRel = 1e-9;
// Fixed body moved by d: the far and near fields obey M(origin) = M(body) + (d x F)_z and keep F.
// Measured 2.5e-12 in F and 1.7e-12 of 4 |F| in M: round-off, far inside the 1e-6 quoted in
// docs/mean-drift.md, which has no derivation.
constexpr double kFixedTranslationIdentityRel = 1e-6;
// Body of revolution (48-gon cylinder, 12 x 12): the drift is the same for every heading, along it
// and without yaw. Measured 2.4e-13 in |F|, 1.6e-15 in direction and 1e-13 of |F| in yaw (the
// polygon's departure from a circle does not show at headings 0 and 1 rad); no derivation of 1e-3.
constexpr double kRevolutionHeadingInvarianceRel = 1e-3;
constexpr double kRevolutionDirectionRel = 1e-3;
constexpr double kRevolutionYawRel = 1e-3;
// Waterline length after FlatPanel projection against the raw .gdf edges: projection moves warped
// vertices by up to ~1 % of a panel (docs/mean-drift.md sec. 3), the length much less (measured
// 1.6e-5). No derivation of 1e-3.
constexpr double kWaterlineLengthRel = 1e-3;
// Builder's free-floating far field, body moved by d (every matrix about the origin changes):
// measured 5.4e-11 of |F| (docs/mean-drift.md quotes 1e-5, no derivation). The absolute floor only
// matters where |F| vanishes (none of these entries: smallest |F| 55 N/m^2); origin not recorded.
constexpr double kBuilderTranslationIdentityRel = 1e-5;
constexpr double kSymmetryZeroFloor_N_m2 = 1e-9;
// The motions must matter: free-floating sway drift differs from the fixed body's by more than
// this (measured 99.5 %). No derivation of 5 %.
constexpr double kFreeVersusFixedMinRel = 0.05;
// xi = 0: the free near field adds exact zeros to the fixed one; round-off only (measured 0).
constexpr double kZeroMotionRoundOffRel = 1e-12;
// Free motions of the moved body against the rigid-body transformation of the centred body's:
// two 6 x 6 solves with different conditioning (measured 2.8e-13).
constexpr double kMotionTransformRel = 1e-6;
// Free-floating near field, body moved by d: measured 1.1e-11 of |F| (docs/mean-drift.md quotes
// 1e-5, no derivation).
constexpr double kFreeNearTranslationIdentityRel = 1e-5;
// Free-floating spheroid, near vs far field (docs/mean-drift.md sec. 3: worst over 15 cases
// 2.7 % force and 2.4 % yaw on the 12 x 36 mesh, 1.0 % and 0.55 % after 1/n extrapolation;
// measured here 2.74 %, 1.04 %, 2.36 %, 0.55 %). No derivation of the bounds beyond these.
constexpr double kFreeFineMeshForceGapRel = 0.035;
constexpr double kFreeExtrapolatedForceGapRel = 0.015;
constexpr double kFreeFineMeshYawGapRel = 0.03;
constexpr double kFreeExtrapolatedYawGapRel = 0.008;
// "Converging (or already at the noise level)": the finer mesh may not be worse by more than 0.1 %
// of |F_fixed| (measured: force always improved, yaw worse by at most 0.045 %). No derivation.
constexpr double kConvergenceNoiseRel = 1e-3;
// Yaw "well above the noise" (5 % of |F_fixed| a, docs/mean-drift.md): there the extrapolated near
// field is within 10 % of the far field (measured 8.1 %; a wrong lever arm or phase misses by far
// more: the terms are 5x the total).
constexpr double kYawAboveNoiseLeverRel = 0.05;
constexpr double kExtrapolatedYawRel = 0.1;
// Pinkster's arrangement vs the total: hydrostatic discretisation (mesh divergence forms, waterline
// sums at edge midpoints), measured 0.25 % in docs/mean-drift.md and 0.23 % (yaw) here.
constexpr double kPinksterVersusTotalRel = 4e-3;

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

std::unique_ptr<GreenFunction> wave_green(double omega, double h) {
  if (std::isinf(h)) return std::make_unique<DeepWaterGreenFunction>(omega);
  return std::make_unique<FiniteDepthGreenFunction>(omega, h);
}

// A freely floating spheroid as the database builder sets it up (mass rho V, centre of gravity
// above the centre of buoyancy at z_G = -0.1 m, radii of gyration 0.5/1.5/1.5 m), mass and
// hydrostatics about the frame origin, so a translated mesh changes every matrix.
struct FreeBody {
  Mat6 mass = Mat6::Zero(), restoring = Mat6::Zero(), external_damping = Mat6::Zero();
};
FreeBody free_body(const Mesh& mesh) {
  const MeshHydrostatics hs = compute_mesh_hydrostatics(mesh);
  const double m = kRho * hs.volume_m3;
  const Vec3 cog(hs.centre_of_buoyancy_m.x(), mesh.symmetric_y ? 0.0 : hs.centre_of_buoyancy_m.y(), -0.1);
  FreeBody body;
  body.mass.topLeftCorner<3, 3>() = m * Mat3::Identity();
  body.mass.topRightCorner<3, 3>() = -m * skew(cog);
  body.mass.bottomLeftCorner<3, 3>() = m * skew(cog);
  body.mass.bottomRightCorner<3, 3>() = m * Vec3(0.25, 2.25, 2.25).asDiagonal().toDenseMatrix() +
                                        m * (cog.squaredNorm() * Mat3::Identity() - cog * cog.transpose());
  RestoringOptions ro;
  ro.centre_of_gravity_m = cog;
  ro.mass_kg = m;
  body.restoring = hydrostatic_restoring_matrix(hs, ro);
  body.external_damping(3, 3) = 200.0;  // bound the roll resonance (GM ~ 0.05 m)
  return body;
}
// Free-floating motions [-w^2 (M + A) + i w (B + B_ext) + C] xi = X about the origin.
Vec6c free_motion(const FreeBody& body, const FrequencyResult& r, std::size_t b) {
  const double w = r.omega_rad_s;
  const Mat6c Z = (-w * w * (body.mass + r.added_mass) + body.restoring).cast<Complex>() +
                  Complex(0.0, w) * (r.damping + body.external_damping).cast<Complex>();
  return Z.fullPivLu().solve(r.excitation_diffraction[b]);
}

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
    CHECK(worst_phi < kBodyFlowPotentialRel * r.radiation_potential_m.col(j).cwiseAbs().maxCoeff());
    CHECK(worst_vn < kNeumannResidualAbs * (j < 3 ? 1.0 : 4.0));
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
        CHECK(df < kFixedNearFarForceRel * f);
        // Yaw: the near-field moment sums lever-arm contributions of size |F| a; its discretisation
        // error is of order 1 % of |F| a (it moved by 0.2-0.8 % of |F| a between the two meshes,
        // towards the far field). Within 5 % of the moment, or 1 % of |F| a where it is small.
        CHECK(std::abs(far.yaw_Nm_m2 - near.yaw_Nm_m2) < std::max(kFixedNearFarYawRel * std::abs(far.yaw_Nm_m2), kFixedNearFarYawLeverRel * f * a));
        if (b == 0 || b == 2) CHECK(std::abs(far.yaw_Nm_m2) < kSymmetricIncidenceZeroRel * f * a);  // symmetric incidence
        if (b == 0) CHECK(std::abs(far.sway_N_m2) < kSymmetricIncidenceZeroRel * f);
        if (b == 2) CHECK(std::abs(far.surge_N_m2) < kSymmetricIncidenceZeroRel * f);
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
  CHECK(m1.surge_N_m2 == Approx(m0.surge_N_m2).epsilon(kFixedTranslationIdentityRel));
  CHECK(m1.sway_N_m2 == Approx(m0.sway_N_m2).epsilon(kFixedTranslationIdentityRel));
  const double expected = m0.yaw_Nm_m2 + d.x() * m0.sway_N_m2 - d.y() * m0.surge_N_m2;
  CHECK(std::abs(m1.yaw_Nm_m2 - expected) < kFixedTranslationIdentityRel * f * 4.0);
  const MeanDrift n0 = mean_drift_near_field_fixed(centred, green, r0, 0);
  const MeanDrift n1 = mean_drift_near_field_fixed(moved, green, r1, 0);
  CHECK(std::abs(n1.yaw_Nm_m2 - (n0.yaw_Nm_m2 + d.x() * n0.sway_N_m2 - d.y() * n0.surge_N_m2)) < kFixedTranslationIdentityRel * f * 4.0);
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
    CHECK(std::abs(f0.sway_N_m2) < kSymmetricIncidenceZeroRel * n0);
    CHECK(n1 == Approx(n0).epsilon(kRevolutionHeadingInvarianceRel));
    CHECK(std::atan2(f1.sway_N_m2, f1.surge_N_m2) == Approx(1.0).epsilon(kRevolutionDirectionRel));
    CHECK(std::abs(f0.yaw_Nm_m2) < kRevolutionYawRel * n0);
    CHECK(std::abs(f1.yaw_Nm_m2) < kRevolutionYawRel * n0);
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
  CHECK(length == Approx(2 * raw_length).epsilon(kWaterlineLengthRel));  // both sides of the hull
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
    CHECK(std::abs(tb.values[i][0].real() - fx) < kBuilderTranslationIdentityRel * f + kSymmetryZeroFloor_N_m2);
    CHECK(std::abs(tb.values[i][1].real() - fy) < kBuilderTranslationIdentityRel * f + kSymmetryZeroFloor_N_m2);
    CHECK(std::abs(tb.values[i][5].real() - (mz + d.x() * fy - d.y() * fx)) < kBuilderTranslationIdentityRel * f * 4.0 + kSymmetryZeroFloor_N_m2);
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
  CHECK(std::abs(free40[1].real() - fixed.sway_N_m2) > kFreeVersusFixedMinRel * std::abs(fixed.sway_N_m2));
}

TEST_CASE("free near field with no motion is the fixed near field", "[bem][drift]") {
  PanelSolverOptions options;
  options.headings_rad = {0.0, 67.5 * units::deg};
  const PanelSolver solver(spheroid_mesh(4.0, 1.0, 8, 24, true), options);
  for (double h : {2.0, std::numeric_limits<double>::infinity()}) {
    const auto green = wave_green(omega_for_k(0.5, h), h);
    const FrequencyResult r = solver.solve(*green);
    for (std::size_t b = 0; b < 2; ++b) {
      NearFieldDriftTerms t;
      const MeanDrift free = mean_drift_near_field_free(solver, *green, r, b, Vec6c::Zero(), Mat6::Identity(), &t);
      const MeanDrift fixed = mean_drift_near_field_fixed(solver, *green, r, b);
      const double f = std::hypot(fixed.surge_N_m2, fixed.sway_N_m2);
      CHECK(std::abs(free.surge_N_m2 - fixed.surge_N_m2) < kZeroMotionRoundOffRel * f);
      CHECK(std::abs(free.sway_N_m2 - fixed.sway_N_m2) < kZeroMotionRoundOffRel * f);
      CHECK(std::abs(free.yaw_Nm_m2 - fixed.yaw_Nm_m2) < kZeroMotionRoundOffRel * f * 4.0);
      CHECK(t.displacement.sway_N_m2 == 0.0);
      CHECK(t.rotation.yaw_Nm_m2 == 0.0);
      CHECK(t.waterline_motion.surge_N_m2 == 0.0);
      CHECK(std::abs(t.pinkster.yaw_Nm_m2 - free.yaw_Nm_m2) < kZeroMotionRoundOffRel * f * 4.0);
    }
  }
  PanelSolverOptions off = options;
  off.reference_point_m = Vec3(0.0, 0.0, -0.2);
  const PanelSolver offset(spheroid_mesh(4.0, 1.0, 4, 8, true), off);
  const auto green = wave_green(omega_for_k(0.5, 2.0), 2.0);
  const FrequencyResult r = offset.solve(*green);
  CHECK_THROWS_WITH(mean_drift_near_field_free(offset, *green, r, 0, Vec6c::Zero(), Mat6::Identity()),
                    Catch::Contains("reference point must be the origin"));
}

TEST_CASE("free-floating near field: translating the body adds d x F to the yaw moment", "[bem][drift]") {
  // Same physical motion, but mass, hydrostatics, motions and rotational radiation all about an
  // origin 2.3 m away from the body: the lever-arm terms (xi x F1, alpha x M1, X . grad Phi_t
  // with X = xi + alpha x x) must recombine into M(origin) = M(body) + (d x F)_z.
  const Vec3 d(2.0, -1.2, 0.0);
  PanelSolverOptions options;
  options.headings_rad = {40 * units::deg, 150 * units::deg};
  const Mesh mesh0 = spheroid_mesh(4.0, 1.0, 8, 48, false), mesh1 = spheroid_mesh(4.0, 1.0, 8, 48, false, d);
  const PanelSolver s0(mesh0, options), s1(mesh1, options);
  const FreeBody b0 = free_body(mesh0), b1 = free_body(mesh1);
  for (double h : {2.0, std::numeric_limits<double>::infinity()}) {
    const auto green = wave_green(omega_for_k(0.6, h), h);
    const FrequencyResult r0 = s0.solve(*green), r1 = s1.solve(*green);
    for (std::size_t b = 0; b < 2; ++b) {
      const Vec6c xi0 = free_motion(b0, r0, b), xi1 = free_motion(b1, r1, b);
      // The motions themselves obey the rigid-body transformation xi1 = xi0 - alpha x d.
      // The motions obey the rigid-body transformation xi1 = xi0 - alpha x d, times the
      // incident-wave phase at the moved body, e^{-i k d . e_beta}.
      const double beta = options.headings_rad[b];
      const Complex phase = std::polar(1.0, -r0.wavenumber_rad_m * (d.x() * std::cos(beta) + d.y() * std::sin(beta)));
      const Vec3c alpha = xi0.tail<3>();  // alpha x d written out: Eigen's complex cross() conjugates
      const Vec3c shift(alpha.y() * d.z() - alpha.z() * d.y(), alpha.z() * d.x() - alpha.x() * d.z(),
                        alpha.x() * d.y() - alpha.y() * d.x());
      CHECK((xi1.head<3>() - phase * (xi0.head<3>() - shift)).norm() < kMotionTransformRel * xi0.norm());
      CHECK((xi1.tail<3>() - phase * xi0.tail<3>()).norm() < kMotionTransformRel * xi0.norm());
      const MeanDrift n0 = mean_drift_near_field_free(s0, *green, r0, b, xi0, b0.mass);
      const MeanDrift n1 = mean_drift_near_field_free(s1, *green, r1, b, xi1, b1.mass);
      const double f = std::hypot(n0.surge_N_m2, n0.sway_N_m2);
      INFO("h " << h << " beta " << options.headings_rad[b] / units::deg << ": centred (" << n0.surge_N_m2 << ", "
                << n0.sway_N_m2 << ", " << n0.yaw_Nm_m2 << ") moved (" << n1.surge_N_m2 << ", " << n1.sway_N_m2 << ", "
                << n1.yaw_Nm_m2 << ")");
      CHECK(std::abs(n1.surge_N_m2 - n0.surge_N_m2) < kFreeNearTranslationIdentityRel * f);
      CHECK(std::abs(n1.sway_N_m2 - n0.sway_N_m2) < kFreeNearTranslationIdentityRel * f);
      CHECK(std::abs(n1.yaw_Nm_m2 - (n0.yaw_Nm_m2 + d.x() * n0.sway_N_m2 - d.y() * n0.surge_N_m2)) < kFreeNearTranslationIdentityRel * f * 4.0);
    }
  }
}

TEST_CASE("free-floating spheroid: near field equals far field (surge, sway, yaw)", "[bem][drift]") {
  // The independent check of the far field's motion terms: free motions (builder's set-up,
  // roll-damped) in h = 2 m (kh 0.8, 1.6) and deep water (k a = 2), head to stern-quartering
  // seas. The free body follows these waves closely, so its drift is a small remainder (a few %
  // to 25 % of the fixed body's) of near-field terms of order the fixed drift (W2 and R reach 5
  // rho g A^2 m^2 in yaw where the total is 0.1-1): a demanding check of every motion term.
  // Measured (docs/mean-drift.md): the near/far gap shrinks like 1/n between the 8 x 24 and
  // 12 x 36 half meshes (ratio ~ 0.67-0.7 in sway and yaw), and the 1/n Richardson extrapolation
  // of the near field lands on the far field.
  const double a = 4.0, s = kRho * kG;
  PanelSolverOptions options;
  options.headings_rad = {0.0, 40 * units::deg, 67.5 * units::deg, 90 * units::deg, 150 * units::deg};
  struct Case {
    double h, k;
  };
  const Case cases[] = {{2.0, 0.4}, {2.0, 0.8}, {std::numeric_limits<double>::infinity(), 0.5}};
  const int meshes[] = {8, 12};
  const std::size_t nb = options.headings_rad.size();
  struct Row {
    MeanDrift near, far, fixed, pinkster;
  };
  std::vector<Row> rows[2];
  for (int m = 0; m < 2; ++m) {
    const Mesh mesh = spheroid_mesh(a, 1.0, meshes[m], 3 * meshes[m], true);
    const PanelSolver solver(mesh, options);
    const FreeBody body = free_body(mesh);
    for (const Case& c : cases) {
      const auto green = wave_green(omega_for_k(c.k, c.h), c.h);
      const FrequencyResult r = solver.solve(*green);
      for (std::size_t b = 0; b < nb; ++b) {
        const Vec6c xi = free_motion(body, r, b);
        NearFieldDriftTerms t;
        Row row;
        row.near = mean_drift_near_field_free(solver, *green, r, b, xi, body.mass, &t);
        row.far = mean_drift_far_field(solver, r, b, &xi);
        row.fixed = mean_drift_far_field(solver, r, b);
        // Pinkster's arrangement with -omega^2 M xi differs by the roll damper's moment
        // <alpha x M_ext>_z, M_ext = -i omega B44 alpha_1 e_x (and by hydrostatic discretisation).
        const Complex m_ext = Complex(0.0, -r.omega_rad_s) * body.external_damping(3, 3) * xi[3];
        row.pinkster = t.pinkster;
        row.pinkster.yaw_Nm_m2 -= 0.5 * (-xi[4] * std::conj(m_ext)).real();
        rows[m].push_back(row);
        std::printf("free-drift n %2d h %4g k %.1f beta %5.1f | far %8.4f %8.4f %8.4f | near %8.4f %8.4f %8.4f | "
                    "fixed %7.4f %7.4f %7.4f | yaw W1 %7.3f W2 %7.3f B %7.3f D %7.3f R %7.3f | Pinkster-ext %8.4f\n",
                    meshes[m], c.h, c.k, options.headings_rad[b] / units::deg, row.far.surge_N_m2 / s,
                    row.far.sway_N_m2 / s, row.far.yaw_Nm_m2 / s, row.near.surge_N_m2 / s, row.near.sway_N_m2 / s,
                    row.near.yaw_Nm_m2 / s, row.fixed.surge_N_m2 / s, row.fixed.sway_N_m2 / s, row.fixed.yaw_Nm_m2 / s,
                    t.waterline.yaw_Nm_m2 / s, t.waterline_motion.yaw_Nm_m2 / s, t.bernoulli.yaw_Nm_m2 / s,
                    t.displacement.yaw_Nm_m2 / s, t.rotation.yaw_Nm_m2 / s, row.pinkster.yaw_Nm_m2 / s);
      }
    }
  }
  double worst[6] = {0, 0, 0, 0, 0, 0};  // coarse force, fine force, extrapolated force, same for yaw
  for (std::size_t i = 0; i < rows[0].size(); ++i) {
    const Row &c = rows[0][i], &f = rows[1][i];
    const double scale = std::hypot(f.fixed.surge_N_m2, f.fixed.sway_N_m2);  // the fixed body's drift
    auto extrapolate = [&](double coarse, double fine) {  // error ~ 1/n
      return (meshes[1] * fine - meshes[0] * coarse) / (meshes[1] - meshes[0]);
    };
    const double gap_c = std::hypot(c.near.surge_N_m2 - c.far.surge_N_m2, c.near.sway_N_m2 - c.far.sway_N_m2) / scale;
    const double gap_f = std::hypot(f.near.surge_N_m2 - f.far.surge_N_m2, f.near.sway_N_m2 - f.far.sway_N_m2) / scale;
    const double gap_x = std::hypot(extrapolate(c.near.surge_N_m2, f.near.surge_N_m2) - f.far.surge_N_m2,
                                    extrapolate(c.near.sway_N_m2, f.near.sway_N_m2) - f.far.sway_N_m2) / scale;
    const double yaw_c = std::abs(c.near.yaw_Nm_m2 - c.far.yaw_Nm_m2) / (scale * a);
    const double yaw_f = std::abs(f.near.yaw_Nm_m2 - f.far.yaw_Nm_m2) / (scale * a);
    const double yaw_x = std::abs(extrapolate(c.near.yaw_Nm_m2, f.near.yaw_Nm_m2) - f.far.yaw_Nm_m2) / (scale * a);
    const double g[6] = {gap_c, gap_f, gap_x, yaw_c, yaw_f, yaw_x};
    for (int q = 0; q < 6; ++q) worst[q] = std::max(worst[q], g[q]);
    INFO("case " << i << ": force gap / |F_fixed| " << gap_c << " -> " << gap_f << " (extrapolated " << gap_x
                 << "), yaw gap / (|F_fixed| a) " << yaw_c << " -> " << yaw_f << " (extrapolated " << yaw_x << ")");
    CHECK(gap_f < kFreeFineMeshForceGapRel);
    CHECK(gap_x < kFreeExtrapolatedForceGapRel);
    CHECK(yaw_f < kFreeFineMeshYawGapRel);
    CHECK(yaw_x < kFreeExtrapolatedYawGapRel);
    CHECK(gap_f < gap_c + kConvergenceNoiseRel);  // converging (or already at the noise level)
    CHECK(yaw_f < yaw_c + kConvergenceNoiseRel);
    // Where the free-floating yaw is well above that noise, near and far agree in sign and the
    // extrapolated near field is within 10 % of the far field (measured <= 8 %; a wrong lever
    // arm or phase would miss by far more: the terms are 5x the total).
    if (std::abs(f.far.yaw_Nm_m2) > kYawAboveNoiseLeverRel * scale * a) {
      CHECK(f.near.yaw_Nm_m2 * f.far.yaw_Nm_m2 > 0.0);
      CHECK(std::abs(extrapolate(c.near.yaw_Nm_m2, f.near.yaw_Nm_m2) - f.far.yaw_Nm_m2) < kExtrapolatedYawRel * std::abs(f.far.yaw_Nm_m2));
    }
    // Pinkster's arrangement (zeta_r, -omega^2 M xi) is the same load up to the hydrostatic
    // discretisation.
    CHECK(std::abs(f.pinkster.yaw_Nm_m2 - f.near.yaw_Nm_m2) < kPinksterVersusTotalRel * scale * a);
    CHECK(std::abs(f.pinkster.sway_N_m2 - f.near.sway_N_m2) < kPinksterVersusTotalRel * scale);
  }
  std::printf("free-drift worst: force gap/|F_fixed| %.4f -> %.4f (extrapolated %.4f); yaw gap/(|F_fixed| a) %.4f -> %.4f "
              "(extrapolated %.4f)\n", worst[0], worst[1], worst[2], worst[3], worst[4], worst[5]);
}
