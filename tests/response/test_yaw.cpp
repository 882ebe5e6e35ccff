// Quick yaw estimator (report chapter 8): eq. 8.6 inputs, Table 8.6/8.7 row 4b-8, eq. 8.12/8.13.
#include <catch2/catch.hpp>

#include "moorspec/mooring/statics.hpp"
#include "moorspec/response/yaw.hpp"
#include "test_paths.hpp"

using namespace moorspec;

namespace {
// Measured values below: build/test_yaw -s on 2026-12-18.
// The report prints the eq. 8.12 factor 1.44 to two decimals: half a unit of the last digit
// (measured 0.0025 and 0.0011 off).
constexpr double kReportTwoDecimalsHalfUnit = 0.005;
// Eq. 8.12 must depend on N: bounds with no derivation (measured 1.61 at N = 100 and 1.336 at
// N = 20, the latter 1 % inside its bound).
constexpr double kFactorAtN100Min = 1.55;
constexpr double kFactorAtN20Max = 1.35;
// Eq. 8.6 and its closed-form inverse tp_for_yaw: the same arithmetic, round-off only (measured 0).
constexpr double kEq86RoundOffRelTol = 1e-12;
constexpr double kEq86InverseRoundOffRelTol = 1e-9;
// Table 8.6 vs eq. 8.6 from its own inputs: measured 16.6 % apart; 15 % has no derivation.
constexpr double kTable86InconsistencyMin = 0.15;
// Tp implied by the printed 0.0723 deg, quoted as 15.95 s to 0.05 s (measured 5.8e-4 s off).
constexpr double kImpliedTpAbs_s = 0.05;
// Table 8.7's 10.6 t with the report's "about 120 m" eccentricity: measured 3.5 % off (10.25 t);
// 5 % has no derivation. With x = 124 m the printed 10.6 t (0.5 % rounding) is met to 0.09 %.
constexpr double kTable87EccentricityRelTol = 0.05;
constexpr double kTable87RoundingRelTol = 0.01;
// kzz = 58.6 m printed to 0.1 m; the margin is two units (measured 0.022 m off).
constexpr double kKzzAbs_m = 0.2;
// Report 8.3's "~47 t/m" and "~120 m" for the breast lines of this design: measured up to 11 % and
// 14 % off; eq. 8.10 vs the full tangent differ up to 29 %, close to the 30 % bound. No derivation.
constexpr double kBreastStiffnessRelTol = 0.25;
constexpr double kBreastEccentricityRelTol = 0.15;
constexpr double kEq810VersusTangentRelTol = 0.3;
}  // namespace

TEST_CASE("eq. 8.12 with X6,s = 2 sigma gives the report's 1.44 for N = 35 and depends on N", "[yaw]") {
  CHECK(yaw::mean_max_factor_eq812(35.0) == Approx(1.44).margin(kReportTwoDecimalsHalfUnit));
  // Run 4e-2: T2 = 17.0 s.
  CHECK(yaw::mean_max_factor_eq812(600.0 / 17.0) == Approx(1.44).margin(kReportTwoDecimalsHalfUnit));
  CHECK(yaw::mean_max_factor_eq812(100.0) > kFactorAtN100Min);
  CHECK(yaw::mean_max_factor_eq812(20.0) < kFactorAtN20Max);
}

TEST_CASE("Table 8.6 row 4b-8: eq. 8.6 from the printed inputs vs the printed result", "[yaw]") {
  yaw::EstimateInputs in;
  in.depth_m = 17.6;
  in.direction_deg = 198.0;
  in.tp_s = 16.8;
  in.hs_m = 0.24;
  const yaw::Estimate e = yaw::estimate_yaw(in);
  // Eq. 8.6 with the printed inputs: 7.5e-6 * 17.6 * 18 * 16.8 * 8.8 * 0.24 = 0.0843 deg, not the
  // printed 0.0723 deg: Table 8.6 is not consistent with its own inputs.
  CHECK(e.yaw_significant_deg == Approx(7.5e-6 * 17.6 * 18.0 * 16.8 * 8.8 * 0.24).epsilon(kEq86RoundOffRelTol));
  CHECK(std::abs(e.yaw_significant_deg - 0.0723) / 0.0723 > kTable86InconsistencyMin);
  // The printed value follows from Tp ~ 16 s (omega_p ~ 0.39 rad/s) with the other inputs kept.
  const double tp = yaw::tp_for_yaw(0.0723, 17.6, 198.0, 0.24);
  CHECK(tp == Approx(15.95).margin(kImpliedTpAbs_s));
  in.tp_s = tp;
  CHECK(yaw::estimate_yaw(in).yaw_significant_deg == Approx(0.0723).epsilon(kEq86InverseRoundOffRelTol));
  CHECK(e.warnings.size() >= 1);
}

TEST_CASE("Table 8.7 row 4b-8: breast-line mean 10-min maximum variation from eq. 8.10 and 8.13", "[yaw]") {
  // Report inputs: X6,s = 0.0723 deg (Table 8.6), lateral stiffness 47 t/m, eccentricity about 120 m,
  // factor 1.44 (N = 35): estimation 10.6 t in Table 8.7.
  const double x6s = units::to_rad(0.0723);
  const double variation_t = yaw::mean_max_factor_eq812(35.0) * 47.0 * x6s * 120.0;
  // 10.25 t: the printed 10.6 t implies x ~ 124 m.
  CHECK(variation_t == Approx(10.6).epsilon(kTable87EccentricityRelTol));
  CHECK(1.44 * 47.0 * x6s * 124.0 == Approx(10.6).epsilon(kTable87RoundingRelTol));
}

TEST_CASE("yaw estimate validity warnings", "[yaw]") {
  yaw::EstimateInputs in;
  in.depth_m = 25.0;       // > 2 T
  in.direction_deg = 90;   // beam seas: outside 130-170 / 190-225
  in.tp_s = 25.0;          // > 22 s
  in.hs_m = 0.5;
  in.draft_m = 10.0;
  const yaw::Estimate e = yaw::estimate_yaw(in);
  auto has = [&](const std::string& s) {
    for (const auto& w : messages(e.warnings))
      if (w.find(s) != std::string::npos) return true;
    return false;
  };
  CHECK(has("depth"));
  CHECK(has("Tp"));
  CHECK(has("validity range"));
  // From aft: 20 % more (report: 10-20 %).
  yaw::EstimateInputs fwd;
  fwd.depth_m = 17;
  fwd.direction_deg = 200;
  fwd.tp_s = 16;
  fwd.hs_m = 0.3;
  yaw::EstimateInputs aft = fwd;
  aft.direction_deg = 20;
  CHECK(yaw::estimate_yaw(aft).yaw_significant_deg == Approx(1.2 * yaw::estimate_yaw(fwd).yaw_significant_deg));
  CHECK_THROWS_AS(yaw::estimate_yaw(yaw::EstimateInputs{17, 200, 7.0, 0.3}), InputError);
}

TEST_CASE("mass-spring yaw model: report eq. 8.8", "[yaw]") {
  // k66 = 100e6 kN m/rad, a66 = 3.2e11 kg m^2, omega_e = 0.382 rad/s => I66 = k66/w^2 - a66.
  const double i66 = 1e11 / (0.382 * 0.382) - 3.2e11;
  CHECK(yaw::natural_frequency_rad_s(1e11, i66, 3.2e11) == Approx(0.382));
  // I66 = rho V kzz^2 for the S125 hydro file mass (106,454 t) implies kzz ~ 58.6 m (0.226 Lpp).
  CHECK(std::sqrt(i66 / 1.06454e8) == Approx(58.6).margin(kKzzAbs_m));
}

TEST_CASE("breast-line estimates with the Withnell Bay design", "[yaw][withnell]") {
  Design d = load_design(test::source_path("designs/withnell-bay/design.json"));
  set_lengths_from_pretension(d);
  const Equilibrium eq = solve_equilibrium(MooringModel(d, BerthCondition{1.1, 100.0, Vec6::Zero()}));
  yaw::EstimateInputs in{17.6, 198.0, 16.0, 0.24};
  const yaw::Estimate e = yaw::estimate_yaw(in);
  const auto breast = yaw::breast_line_estimates(d, eq, e);
  REQUIRE(breast.size() == 6);
  for (const auto& b : breast) {
    // Report 8.3: lateral stiffness of a breast line ~47 t/m, eccentricity ~120 m.
    CHECK(units::N_to_tonnef(b.lateral_stiffness_N_m) == Approx(47.0).epsilon(kBreastStiffnessRelTol));
    CHECK(std::abs(b.fairlead_x_m) == Approx(120.0).epsilon(kBreastEccentricityRelTol));
    // Eq. 8.10 uses the lateral stiffness times the lever arm; the full tangent gives the tension
    // change per unit yaw directly: they agree for near-transverse lines.
    CHECK(b.dynamic_significant_N == Approx(b.jacobian_dynamic_significant_N).epsilon(kEq810VersusTangentRelTol));
    CHECK(b.force_significant_N > b.pretension_N);
  }
}
