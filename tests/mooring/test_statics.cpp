// Statics: analytic tangent vs central finite differences, condensation, equilibrium, pretension
// inverse problem, hydrostatics, natural periods, and the Withnell Bay reconstruction vs Table B.1.
#include <catch2/catch.hpp>

#include <fstream>

#include <nlohmann/json.hpp>

#include "moorspec/mooring/statics.hpp"
#include "small_design.hpp"
#include "test_paths.hpp"

using namespace moorspec;

namespace {

// Tolerances, each with where it comes from.
/// Analytic vs central-difference tangent, relative to the column scale: steps 1e-5 m / 1e-7 rad give
/// a truncation error O(h^2) ~ 1e-10 and round-off ~ 1e-16 F / h; 1e-5 leaves room for the
/// Hermite-spline kinks of the line characteristics.
constexpr double kTangentRelTol = 1e-5;
/// Linear tension prediction for ship motions of ~1 cm / 0.02 deg: the neglected second-order term is
/// (dT/dD)'' dD^2 / 2, below 0.2 % of the tension for these lines.
constexpr double kJacobianPredictionRelTol = 2e-3;
/// Displacement under a 5 kN / 200 kN m load against K^-1 F: the line characteristics stiffen over the
/// displacement (non-linear by design); 5 %.
constexpr double kSmallLoadLinearRelTol = 0.05;
/// Report figures quoted as round numbers ("about 100 GN m/rad", "~40 t/m", "~270 t/m", report 8.2.2,
/// 8.3 and App. B): the reconstruction of docs/withnell-bay.md is held to them within 15, 30 and 25 %.
constexpr double kReportK66RelTol = 0.15;
constexpr double kReportLineStiffnessRelTol = 0.30;
constexpr double kReportFenderStiffnessRelTol = 0.25;
/// Ship position with every line at its pretension target: the targets are met to 1 N and the
/// fenders take ~2.7e6 N/m, so the position is fixed to ~1e-6 m; 1 mm / 1e-5 rad leaves room
/// for the equilibrium's own force tolerance (0.5 N, moments / 100 m) over the softer DOFs.
constexpr double kPositionAtTargetsTol_m = 1e-3;
constexpr double kAngleAtTargetsTol_rad = 1e-5;
// Measured values below: build/test_statics -s on 2026-12-25.
/// Newton on the dolphin DOFs inside the finite-difference helper stops at this step: far below
/// the 1e-4 m / 1e-6 rad differencing steps, so it adds nothing visible to the differences.
constexpr double kDolphinRelaxationStep_m = 1e-13;
/// Condensed 6x6 stiffness against central differences (h = 1e-4 m, 1e-6 rad) with the dolphins
/// re-equilibrated: truncation O(h^2) over the Hermite characteristics plus the dolphins' own
/// convergence; relative to the column's largest entry, with a 1 N/m floor for columns near zero.
/// Measured 1.3e-3 of the bound; 1e-4 not derived.
constexpr double kCondensedStiffnessRel = 1e-4;
constexpr double kCondensedStiffnessFloor_N_m = 1.0;
/// The pretension inverse stops at max |T - target| < 1 N (set_lengths_from_pretension); measured
/// 0.31 N (Withnell Bay) to 0.92 N (small design).
constexpr double kPretensionInverseError_N = 1.0;
/// A line at its target after a fresh equilibrium: the inverse's 1 N plus the equilibrium's own
/// force tolerance (0.5 N, StaticOptions); measured 0.92 N.
constexpr double kPretensionTargetAbs_N = 2.0;
/// Residual forces and moments of the solved equilibrium: the force tolerance 0.5 N per component,
/// moments compared at a 100 m lever arm, i.e. 50 N m (statics.cpp); measured 0.11 N, 0.037 N m.
constexpr double kEquilibriumForceResidual_N = 1.0;
constexpr double kEquilibriumMomentResidual_Nm = 100.0;
/// Report eq. 8.8 prints the yaw natural frequency as 0.382 rad/s (three digits: half a unit is
/// 0.13 %); measured 2.1e-4 off. 1 % not derived.
constexpr double kReportEq88YawFrequencyRel = 0.01;
/// The Table B.1 reconstruction's rms error: a guard on the calibration of docs/withnell-bay.md
/// (rms 0.70 t documented; measured 0.70 t), not an error bound.
constexpr double kTableB1RmsGuard_t = 2.0;
/// GML from the Cwp estimate against the box ship's exact I_L: the estimate's own error for
/// Cwp = 1, "within ~10 %" (measured 9.3 %); 12 % not derived.
constexpr double kGmlEstimateRel = 0.12;

Design small_design_with_lengths() {
  Design d = design_from_json(test::small_design_json(), "small.json");
  set_lengths_from_pretension(d);
  return d;
}

// Central differences of the generalised forces (K = -dF/du).
Eigen::MatrixXd fd_tangent(const MooringModel& m, const Eigen::VectorXd& u, bool hydro) {
  const int n = m.dof_count();
  Eigen::MatrixXd K(n, n);
  for (int j = 0; j < n; ++j) {
    const double h = (j >= 3 && j < 6) ? 1e-7 : 1e-5;
    Eigen::VectorXd up = u, um = u;
    up[j] += h;
    um[j] -= h;
    K.col(j) = -(m.forces(up, nullptr, hydro) - m.forces(um, nullptr, hydro)) / (2 * h);
  }
  return K;
}

void check_tangent(const MooringModel& model, const Eigen::VectorXd& u) {
  Eigen::SparseMatrix<double> K;
  model.forces(u, &K, true);
  const Eigen::MatrixXd Ka = Eigen::MatrixXd(K);
  const Eigen::MatrixXd Kf = fd_tangent(model, u, true);
  // Compare column by column relative to the column scale.
  for (int j = 0; j < Ka.cols(); ++j) {
    const double scale = std::max(Kf.col(j).cwiseAbs().maxCoeff(), 1.0);
    INFO("column " << j);
    CHECK((Ka.col(j) - Kf.col(j)).cwiseAbs().maxCoeff() / scale < kTangentRelTol);
  }
}

}  // namespace

TEST_CASE("analytic tangent stiffness matches central differences (small berth, rotated state)", "[statics]") {
  const Design d = small_design_with_lengths();
  const MooringModel model(d, BerthCondition{0.3, 60.0, Vec6::Zero()});
  Eigen::VectorXd u = Eigen::VectorXd::Zero(model.dof_count());
  // A general state with rotations, fenders in contact and dolphins deflected.
  u << 0.12, -0.15, 0.05, 0.004, -0.003, 0.002, 0.01, -0.02, -0.015, 0.01, 0.003, -0.002, -0.001, 0.004;
  check_tangent(model, u);
}

TEST_CASE("analytic tangent matches central differences on the Withnell Bay design at equilibrium", "[statics]") {
  Design d = load_design(test::source_path("designs/withnell-bay/design.json"));
  set_lengths_from_pretension(d);
  const MooringModel model(d, BerthCondition{1.0, 30.0, Vec6::Zero()});
  const Equilibrium eq = solve_equilibrium(model);
  check_tangent(model, eq.state);
  // The geometric (tension) terms make the rotational block non-symmetric only through the
  // moment of the line forces; the translational block must be symmetric.
  CHECK((eq.mooring_stiffness.topLeftCorner<3, 3>() - eq.mooring_stiffness.topLeftCorner<3, 3>().transpose()).norm() <
        1e-6 * eq.mooring_stiffness.topLeftCorner<3, 3>().norm());
}

TEST_CASE("condensed 6x6 mooring stiffness equals the derivative with re-equilibrated dolphins", "[statics]") {
  const Design d = small_design_with_lengths();
  const MooringModel model(d, BerthCondition{0.0, 50.0, Vec6::Zero()});
  const Equilibrium eq = solve_equilibrium(model);
  // Finite differences: displace the ship, let the dolphins find their own equilibrium (Newton on the
  // dolphin DOFs only), difference the ship forces.
  const int n = model.dof_count();
  auto ship_force_with_relaxed_dolphins = [&](Eigen::VectorXd u) {
    for (int it = 0; it < 50; ++it) {
      Eigen::SparseMatrix<double> K;
      const Eigen::VectorXd F = model.forces(u, &K, false);
      const Eigen::MatrixXd Kd = Eigen::MatrixXd(K).bottomRightCorner(n - 6, n - 6);
      const Eigen::VectorXd du = Kd.ldlt().solve(F.tail(n - 6));
      u.tail(n - 6) += du;
      if (du.norm() < kDolphinRelaxationStep_m) break;
    }
    return Vec6(model.forces(u, nullptr, false).head<6>());
  };
  Mat6 Kfd;
  for (int j = 0; j < 6; ++j) {
    const double h = j >= 3 ? 1e-6 : 1e-4;
    Eigen::VectorXd up = eq.state, um = eq.state;
    up[j] += h;
    um[j] -= h;
    Kfd.col(j) = -(ship_force_with_relaxed_dolphins(up) - ship_force_with_relaxed_dolphins(um)) / (2 * h);
  }
  for (int j = 0; j < 6; ++j) {
    INFO("column " << j);
    CHECK((eq.mooring_stiffness.col(j) - Kfd.col(j)).cwiseAbs().maxCoeff() < kCondensedStiffnessRel * Kfd.col(j).cwiseAbs().maxCoeff() + kCondensedStiffnessFloor_N_m);
  }
}

TEST_CASE("line tension Jacobians predict tension changes for small ship motions", "[statics]") {
  const Design d = small_design_with_lengths();
  const MooringModel model(d, BerthCondition{0.0, 50.0, Vec6::Zero()});
  const Equilibrium eq = solve_equilibrium(model);
  Vec6 dq;
  dq << 0.01, -0.005, 0.002, 0.0003, -0.0002, 0.0004;
  // Perturbed state with the dolphins re-equilibrated through the linear dolphin response.
  Eigen::SparseMatrix<double> K;
  model.forces(eq.state, &K, false);
  Eigen::MatrixXd T;
  condense_dolphins(K, &T);
  Eigen::VectorXd u = eq.state;
  u.head<6>() += dq;
  u.tail(u.size() - 6) += T * dq;
  const auto states = model.line_states(u);
  for (std::size_t i = 0; i < states.size(); ++i) {
    const double predicted = eq.lines[i].tension_N + eq.lines[i].tension_jacobian.dot(dq);
    CHECK(states[i].tension_N == Approx(predicted).epsilon(kJacobianPredictionRelTol));
  }
}

TEST_CASE("pretension inverse problem reaches its targets and equilibrium balances", "[statics]") {
  Design d = design_from_json(test::small_design_json(), "small.json");
  const PretensionResult r = set_lengths_from_pretension(d);
  CHECK(r.max_error_N < kPretensionInverseError_N);
  const Equilibrium eq = solve_equilibrium(MooringModel(d, BerthCondition{0.0, 50.0, Vec6::Zero()}));
  for (std::size_t i = 0; i < d.lines.size(); ++i) CHECK(eq.lines[i].tension_N == Approx(*d.lines[i].pretension_N).margin(kPretensionTargetAbs_N));
  // Force balance: sum of line, fender, hydrostatic forces ~ 0.
  const Eigen::VectorXd F = MooringModel(d, BerthCondition{0.0, 50.0, Vec6::Zero()}).forces(eq.state);
  CHECK(F.head<3>().cwiseAbs().maxCoeff() < kEquilibriumForceResidual_N);
  CHECK(F.segment<3>(3).cwiseAbs().maxCoeff() < kEquilibriumMomentResidual_Nm);
  for (const auto& f : eq.fenders) CHECK(f.in_contact);
}

TEST_CASE("constant external force: equilibrium displacement matches the linear stiffness for small loads", "[statics]") {
  const Design d = small_design_with_lengths();
  const MooringModel m0(d, BerthCondition{0.0, 50.0, Vec6::Zero()});
  const Equilibrium eq0 = solve_equilibrium(m0);
  Vec6 load = Vec6::Zero();
  load[0] = 5e3;   // 5 kN surge
  load[5] = 2e5;   // 200 kN m yaw
  const Equilibrium eq1 = solve_equilibrium(MooringModel(d, BerthCondition{0.0, 50.0, load}));
  const Vec6 predicted = (eq0.mooring_stiffness + eq0.hydrostatic_stiffness).fullPivLu().solve(load);
  const Vec6 actual = eq1.displacement - eq0.displacement;
  CHECK(actual[0] == Approx(predicted[0]).epsilon(kSmallLoadLinearRelTol));
  CHECK(actual[5] == Approx(predicted[5]).epsilon(kSmallLoadLinearRelTol));
}

TEST_CASE("hydrostatic stiffness: g included, C55 from GML, coupling sign", "[statics][hydrostatics]") {
  LoadingCondition c;
  c.displacement_kg = 1.025e8;
  c.waterplane_area_m2 = 9000;
  c.gm_m = 3.0;
  c.gml_m = 400;
  c.lcg_m = 1.0;
  c.lcf_m = -4.0;
  c.kyy_m = 62;
  const Mat6 C = hydrostatic_stiffness(c, 1025.0, 9.80665);
  CHECK(C(2, 2) == Approx(1025 * 9.80665 * 9000));
  CHECK(C(3, 3) == Approx(1025 * 9.80665 * 1e5 * 3.0));
  CHECK(C(4, 4) == Approx(1025 * 9.80665 * 1e5 * 400));
  CHECK(C(2, 4) == Approx(1025 * 9.80665 * 9000 * 5.0));  // LCF 5 m aft of the CoG
  const Mat6 B3 = hydrostatic_stiffness_report_b3(c, 1025.0);
  // The report's B.3 misses g (factor 9.81 on C33) and replaces GML by kyy^2 A / V.
  CHECK(C(2, 2) / B3(2, 2) == Approx(9.80665));
  CHECK(B3(4, 4) == Approx(62.0 * 62.0 * 1025 * 9000));
}

TEST_CASE("natural periods: single-degree-of-freedom limit", "[statics]") {
  Mat6 M = Mat6::Identity() * 1e6, K = Mat6::Zero();
  K(0, 0) = 4e5;   // surge
  K(5, 5) = 1e11;  // yaw with I = 1e6... scaled below
  M(5, 5) = 6.85e11;
  const Vec6 T = natural_periods_s(M, K);
  CHECK(T[0] == Approx(2 * units::pi * std::sqrt(1e6 / 4e5)));
  CHECK(T[5] == Approx(2 * units::pi / 0.382).epsilon(kReportEq88YawFrequencyRel));  // report eq. 8.8: 16.4 s
  CHECK(std::isinf(T[1]));
}

TEST_CASE("Withnell Bay reconstruction reproduces the report's stiffness figures and Table B.1", "[statics][withnell]") {
  Design d = load_design(test::source_path("designs/withnell-bay/design.json"));
  const PretensionResult pre = set_lengths_from_pretension(d);
  CHECK(pre.max_error_N < kPretensionInverseError_N);
  const TideReferenceTable b1 = load_tide_reference(test::source_path("designs/withnell-bay/report-table-b1.json"));
  const TideComparison cmp = compare_tide_table(d, b1);
  // Documented in docs/withnell-bay.md; these bounds guard the calibration from regressions.
  CHECK(cmp.rms_error_t < kTableB1RmsGuard_t);
  // Every leg changes in the same sense as the report (tension up at high water and in ballast).
  for (std::size_t r = 0; r < cmp.model.size(); ++r)
    for (std::size_t i = 0; i < cmp.model[r].delta_tension_N.size(); ++i)
      CHECK(cmp.model[r].delta_tension_N[i] * cmp.reference[r].delta_tension_N[i] > 0);
  // 8.2.2: k66 ~ 100 GN m/rad; 8.3: breast-line lateral stiffness ~47 t/m; App. B: lines ~40 t/m,
  // fenders ~270 t/m.
  const Equilibrium eq = solve_equilibrium(MooringModel(d, BerthCondition{0.0, 50.0, Vec6::Zero()}));
  CHECK(eq.mooring_stiffness(5, 5) == Approx(1e11).epsilon(kReportK66RelTol));
  double mean_k = 0;
  for (const auto& l : eq.lines) mean_k += l.axial_stiffness_N_m / eq.lines.size();
  CHECK(units::N_to_tonnef(mean_k) == Approx(40.0).epsilon(kReportLineStiffnessRelTol));
  for (const auto& f : eq.fenders) CHECK(units::N_to_tonnef(f.stiffness_N_m) == Approx(270.0).epsilon(kReportFenderStiffnessRelTol));
}

TEST_CASE("GML from the waterplane's longitudinal inertia, or estimated", "[statics][design]") {
  auto j = test::small_design_json();
  // Box ship: I_L = B L^3 / 12 about the LCF, KB = T/2.
  j["ship"]["laden"]["waterplane_area_m2"] = 200.0 * 32.0;
  j["ship"]["laden"]["waterplane_il_m4"] = 32.0 * 200.0 * 200.0 * 200.0 / 12.0;
  j["ship"]["laden"]["kb_m"] = 10.5 / 2;
  const Design d = design_from_json(j, "box.json");
  const double volume = 60000e3 / 1025.0;
  CHECK(d.ship.laden.gml_m == Approx(10.5 / 2 + 32.0 * 8e6 / 12.0 / volume - 11.0));
  // Without I_L, the Cwp estimate is within ~10 % of the box value for Cwp = 1.
  auto k = test::small_design_json();
  k["ship"]["laden"]["waterplane_area_m2"] = 200.0 * 32.0;
  k["ship"]["block_coefficient"] = 1.0;
  const Design e = design_from_json(k, "box2.json");
  CHECK(e.ship.laden.gml_m == Approx(d.ship.laden.gml_m).epsilon(kGmlEstimateRel));
  j["ship"]["laden"]["gml_m"] = 300.0;
  CHECK_THROWS_AS(design_from_json(j, "both.json"), InputError);
}

TEST_CASE("tide study keeps a failing case (draft deeper than the water) and the good ones", "[statics][tide]") {
  const Design d = small_design_with_lengths();
  // Bottom at -15 m, 50 % draft 9 m: at -7 m the water is 8 m deep, the ship cannot float.
  const auto rows = tide_study(d, {-0.5, -7.0, 0.5}, {50.0});
  REQUIRE(rows.size() == 3);
  CHECK(rows[0].ok());
  CHECK(rows[2].ok());
  REQUIRE_FALSE(rows[1].ok());
  CHECK(rows[1].failure->code == "bad_input");
  CHECK(rows[1].failure->subject == "water level -7.00 m, loading 50 %");
  CHECK(rows[1].failure->message.find("water depth") != std::string::npos);
  // The good rows are the same as in a study without the bad level.
  const auto clean = tide_study(d, {-0.5, 0.5}, {50.0});
  REQUIRE(clean.size() == 2);
  for (std::size_t i = 0; i < rows[0].value->delta_tension_N.size(); ++i) {
    CHECK(rows[0].value->delta_tension_N[i] == clean[0].value->delta_tension_N[i]);
    CHECK(rows[2].value->delta_tension_N[i] == clean[1].value->delta_tension_N[i]);
  }
}

TEST_CASE("a copied Design is independent: changing the copy leaves the original's results unchanged", "[statics][design]") {
  const Design original = small_design_with_lengths();
  const BerthCondition c;
  const Equilibrium before = solve_equilibrium(MooringModel(original, c));
  const double wire_mbl_N = original.line_types.at("wire")->mbl_N;
  const double length_m = original.lines[0].segments.back().unstretched_length_m;

  Design copy = original;  // plain value: no clone() needed
  copy.lines[0].segments.back().unstretched_length_m -= 0.5;  // shorten one line
  LineType stiffer = *copy.line_types.at("wire");
  stiffer.mbl_N *= 2.0;
  copy.replace_line_type("wire", stiffer);
  FenderType softer = *copy.fender_types.at("cell");
  softer.rated_reaction_N = 1.0;
  copy.replace_fender_type("cell", softer);

  const Equilibrium changed = solve_equilibrium(MooringModel(copy, c));
  const Equilibrium after = solve_equilibrium(MooringModel(original, c));
  // The copy's change is real (the shortened line pulls harder) ...
  CHECK(changed.lines[0].tension_N > before.lines[0].tension_N + 1.0);
  CHECK(copy.lines[0].segments[0].type->mbl_N == 2.0 * wire_mbl_N);
  // ... and the original is untouched, bit for bit.
  CHECK(original.line_types.at("wire")->mbl_N == wire_mbl_N);
  CHECK(original.lines[0].segments[0].type->mbl_N == wire_mbl_N);
  CHECK(original.lines[0].segments.back().unstretched_length_m == length_m);
  for (std::size_t i = 0; i < before.lines.size(); ++i) CHECK(after.lines[i].tension_N == before.lines[i].tension_N);
  CHECK(after.displacement == before.displacement);
  CHECK(original.fender_types.at("cell")->rated_reaction_N != 1.0);
  // clone() is a thin alias of the copy.
  CHECK(original.clone().lines[0].segments.back().unstretched_length_m ==
        original.lines[0].segments.back().unstretched_length_m);
}

TEST_CASE("fender reaction above its rating is a structured statics warning with its source", "[statics][fender]") {
  Design d = small_design_with_lengths();
  FenderType low = *d.fender_types.at("cell");
  low.rated_reaction_N = 1.0;  // 1 N: any contact exceeds it
  low.rating_source = "test rating";
  d.replace_fender_type("cell", low);
  const Equilibrium eq = solve_equilibrium(MooringModel(d, BerthCondition{}));
  bool found = false;
  for (const auto& w : eq.warnings)
    if (w.code == "fender_over_rated_reaction") {
      found = true;
      CHECK(w.limit == 1.0);
      CHECK(w.value > w.limit);
      CHECK(w.unit == "N");
      CHECK(w.message.find("test rating") != std::string::npos);
    }
  bool any_contact = false;
  for (const auto& f : eq.fenders) any_contact |= f.in_contact && f.force_N > 1.0;
  CHECK(found == any_contact);
  CHECK(any_contact);
}

TEST_CASE("stiff lines: the pretension lengths hold their targets although the lines cannot reach from the reference position",
          "[statics][pretension]") {
  // Every line characteristic k x stiffer (strain / k). With every line at its target tension the
  // ship's equilibrium position is where the targets balance the fenders and hydrostatics, which
  // does not depend on the line stiffness: the same position for every k is an independent check.
  // Two failures found here (issue 9): the reach check at the reference position rejected the
  // converged lengths (x 1.8: at MBL the wire stretches less than the ship's offset moves it), and a
  // targeted line going slack during the iteration stalled it (x 4 and 8: 127 kN missed).
  const nlohmann::json base = nlohmann::json::parse(std::ifstream(test::source_path("designs/withnell-bay/design.json")));
  auto solved = [&](double k, bool* unreachable_from_reference) {
    nlohmann::json j = base;
    for (auto& [name, type] : j["line_types"].items())
      for (auto& strain : type["strain_pct"]) strain = strain.get<double>() / k;
    Design d = design_from_json(j, "stiff.json");
    const PretensionResult pre = set_lengths_from_pretension(d);
    INFO("stiffness x " << k);
    CHECK(pre.max_error_N < kPretensionInverseError_N);
    const MooringModel model(d, BerthCondition{d.pretension_reference.water_level_m, d.pretension_reference.loading_pct, Vec6::Zero()});
    try {
      model.check_line_lengths();
      *unreachable_from_reference = false;
    } catch (const InputError&) {
      *unreachable_from_reference = true;
    }
    const Equilibrium eq = solve_equilibrium(model);  // checked at the equilibrium
    for (std::size_t i = 0; i < d.lines.size(); ++i)
      if (d.lines[i].pretension_N) CHECK(eq.lines[i].tension_N == Approx(*d.lines[i].pretension_N).margin(kPretensionTargetAbs_N));
    return eq.displacement;
  };
  bool unreachable = false;
  const Vec6 reference = solved(1.0, &unreachable);
  CHECK_FALSE(unreachable);
  for (double k : {1.8, 4.0, 8.0}) {
    const Vec6 u = solved(k, &unreachable);
    INFO("stiffness x " << k << ": displacement " << u.transpose() << " vs " << reference.transpose());
    if (k >= 4.0) CHECK(unreachable);  // the converged lengths the old check refused (x 1.8: an iterate)
    CHECK((u.head<3>() - reference.head<3>()).cwiseAbs().maxCoeff() < kPositionAtTargetsTol_m);
    CHECK((u.tail<3>() - reference.tail<3>()).cwiseAbs().maxCoeff() < kAngleAtTargetsTol_rad);
  }
}

TEST_CASE("a line far too short for its hook is still refused, at the equilibrium", "[statics][pretension]") {
  Design d = small_design_with_lengths();
  d.lines[0].segments.back().unstretched_length_m *= 0.5;  // needs ~100 % strain
  CHECK_THROWS_WITH(solve_equilibrium(MooringModel(d, BerthCondition{0.0, 50.0, Vec6::Zero()})),
                    Catch::Contains("too short"));
}
