// Database builder: list parsing, box irregular frequencies, the whole chain (mesh -> solver ->
// HydroDatabase -> WAMIT files -> reader) on the HAMS truncated cylinder in 10 m against HAMS,
// bad input, and a subset check of the committed default database in hydro/.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "moorspec/bem/database_builder.hpp"
#include "moorspec/bem/gdf.hpp"
#include "moorspec/bem/green_finite_depth.hpp"
#include "moorspec/waves/dispersion.hpp"
#include "moorspec/hydro/hydro.hpp"
#include "moorspec/hydro/wamit.hpp"
#include "run_cli.hpp"
#include "bem_test_meshes.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::bem;

namespace {

// Measured values below: build/test_database_builder -s on 2026-12-18, current hydro/ files.

// notes/finite-depth-bem.md sec. 1 quotes the box estimate to 0.1 s (half a unit = 0.9 % of 5.7 s);
// measured 0.25 % and 0.18 %. No derivation of 2 % beyond that rounding.
constexpr double kNotesIrregularPeriodRelTol = 0.02;
// HAMS periods are picked from targets printed to 1e-4 s; measured 2.3e-5 s off.
constexpr double kHamsPeriodPickAbs_s = 1e-3;
// Values that only pass through arithmetic or through text written with >= 7 significant digits
// (wamit_write.cpp: 7 by default, the mass matrix 10): round-off / print rounding only (measured 0
// for the draft, the mass and the sidecar draft; 1.3e-15 for I66; 0 for z_G).
constexpr double kRoundTripRelTol = 1e-6;
constexpr double kRoundTripAbs_m = 1e-6;
constexpr double kCentreOfGravityRoundOffAbs_m = 1e-9;
// Rows of the written .1 file are found by omega printed to 7 significant digits (5e-7 relative).
constexpr double kOmegaRowMatchRelTol = 1e-5;
// HAMS cylinder, coarse 276-panel mesh: energy identity residual, measured 2.0 % surge, 1.0 % heave,
// 5.4 % pitch (stored headings) and 2.0 / 1.0 / 4.3 % (fine Haskind circle); the bounds sit above
// these (discretisation error of this mesh, no derivation of the margins).
constexpr double kCylinderEnergySurgeRelTol = 0.025;
constexpr double kCylinderEnergyHeaveRelTol = 0.015;
constexpr double kCylinderEnergyPitchRelTol = 0.06;
// Symmetry of A and Haskind vs direct X on the same mesh: measured 0.23 % and 0.08 % / 0.12 %.
// No derivation of 2 %.
constexpr double kCylinderAddedMassAsymmetryRel = 0.02;
constexpr double kCylinderHaskindVsDirectRel = 0.02;
// Heave restoring vs the circle rho g pi R^2: the inscribed polygon's deficit, measured 0.37 %.
constexpr double kCylinderPolygonWaterplaneRelTol = 0.01;
// Against HAMS on the same mesh (the test's name: "within 2 %"): measured 1.65 % (A), 1.9 % (B),
// 1.8 % (|X|). Two codes, same panels: no derivation beyond the measurement.
constexpr double kVersusHamsRelTol = 0.02;
// Mean drift of a body of revolution: magnitude independent of heading and direction along the
// wave, discretisation only (measured 0.37 % and 0.11 % of the drift); yaw moment 3.6e-4 rho g R^2
// (see the comment at the check). No derivation of the bounds.
constexpr double kDriftAxisymmetryRelTol = 0.01;
constexpr double kDriftYawOverRhoGR2 = 1e-3;
// .8 round trip: 7 significant digits; the margin covers printed zeros (measured 4.9e-7 N/m^2).
constexpr double kDriftRoundTripRelTol = 1e-5;
constexpr double kDriftRoundTripMarginRel = 1e-6;
// Lid vs exact eigenfunction solution: within the first-order discretisation error of a few
// per cent (4 %), or no worse than 1.25x the plain solver's error. Measured up to 0.79 of the bound.
constexpr double kLidDiscretisationRel = 0.04;
constexpr double kLidNoWorseFactor = 1.25;
// Default database: the longest period is 150 s up to the round-off of 2 pi / omega.
constexpr double kPeriodRoundOffAbs_s = 1e-6;
// Yaw added mass at omega -> inf vs 16 s: notes sec. 9 give 0.38 for the deep tanker; measured
// 0.30 here. 0.6 is a loose upper bound, no derivation.
constexpr double kA66InfinityOver16sMax = 0.6;
// Reciprocity of A and B on the NW hull above 7.5 s: measured up to 1.5 % (A) and 1.8 % (B) of
// the diagonals' geometric mean; the absolute floor is round-off of the largest coefficient.
// No derivation of 2 % and 3 %.
constexpr double kReciprocityAddedMassRel = 0.02;
constexpr double kReciprocityDampingRel = 0.03;
constexpr double kReciprocityRoundOffRel = 1e-6;
// Energy identity on the NW hull above 7.5 s: measured up to 1.7 %; in the lid band 5.5-7.5 s the
// docs quote 3.5 % (measured 0.39 of the 4 % bound), with a floor of 5 % of the largest diagonal
// for modes whose damping is near zero. No derivation of 2 %, 4 % and 5 %.
constexpr double kHullEnergyIdentityRelTol = 0.02;
constexpr double kHullEnergyIdentityLidBandRelTol = 0.04;
constexpr double kHullEnergyIdentityFloorRel = 0.05;
// Heading lookup: headings are stored in degrees and converted; round-off only.
constexpr double kHeadingMatchAbs_rad = 1e-6;
// Head seas on a symmetric hull: sway and yaw drift vanish by symmetry (measured 7e-16 and 4e-15
// relative to the beam-sea drift): round-off, no derivation of 1e-6.
constexpr double kHeadSeaSymmetryRel = 1e-6;
// Beam-sea drift below total reflection on a 2-D wall, rho g n L, + 20 % for 3-D focusing
// (docs/mean-drift.md); measured 0.89 rho g n L.
constexpr double kTotalReflectionFactor = 1.2;
// Yaw added inertia at 16 s of order the report's 3.2e11 kg m^2 (sec. 8.2.2): measured 2.74e11;
// the band 2.0e11-4.5e11 has no derivation.
constexpr double kReportA66Min_kg_m2 = 2.0e11;
constexpr double kReportA66Max_kg_m2 = 4.5e11;
// Shallow-water yaw damping at 16 s "of order 1e10-1e11" (notes sec. 9); measured 6.0e10.
constexpr double kShallowB66Min = 1e10;

std::string temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("moorspec_test_db_" + name);
  std::filesystem::create_directories(dir);
  return dir.string();
}

// Energy identity recomputed here from a database as read back: B_jj vs
// k/(8 pi rho g c_g) int_0^2pi |X_j|^2 dtheta (periodic trapezoid on the symmetry-completed set).
double energy_integral(const HydroDatabase& full, std::size_t w, int j) {
  const double omega = full.omega_rad_s[w];
  const double k = propagating_wavenumber_rad_m(omega * omega / full.g_m_s2, full.water_depth_m);
  const double cg = group_velocity_m_s(omega, k, full.water_depth_m);
  const std::size_t nb = full.heading_count();
  double sum = 0.0;
  for (std::size_t b = 0; b < nb; ++b) {
    const std::size_t c = (b + 1) % nb;
    double dt = full.heading_rad[c] - full.heading_rad[b];
    if (c == 0) dt += 2 * units::pi;
    sum += 0.5 * dt * (std::norm(full.excitation.values[full.flat_index(w, b)][j]) +
                       std::norm(full.excitation.values[full.flat_index(w, c)][j]));
  }
  return k / (8 * units::pi * full.rho_kg_m3 * full.g_m_s2 * cg) * sum;
}

}  // namespace

TEST_CASE("period and heading lists: values, ranges, errors", "[builder]") {
  CHECK(parse_value_list("5,6.5,8", "--periods") == std::vector<double>{5, 6.5, 8});
  const auto r = parse_value_list("0:180:45", "--headings");
  REQUIRE(r.size() == 5);
  CHECK(r.back() == Approx(180));
  const auto mixed = parse_value_list("5:7:1, 12:13:0.5,40", "--periods");
  CHECK(mixed == std::vector<double>{5, 6, 7, 12, 12.5, 13, 40});
  CHECK_THROWS_AS(parse_value_list("5:x:1", "--periods"), InputError);
  CHECK_THROWS_AS(parse_value_list("5:7:0", "--periods"), InputError);
  CHECK_THROWS_AS(parse_value_list("7:5:1", "--periods"), InputError);
  CHECK_THROWS_AS(parse_value_list("5:7", "--periods"), InputError);
  CHECK_THROWS_AS(parse_value_list("", "--periods"), InputError);
}

TEST_CASE("box estimate of the irregular frequencies matches notes sec. 1", "[builder]") {
  // notes/finite-depth-bem.md sec. 1: first irregular period ~5.7 s at T 9 m, ~6.2 s at T 11.3 m
  // (L 259 m, B 47.2 m).
  const auto t9 = box_irregular_periods_s(259.0, 47.2, 9.0, 3.0);
  const auto t11 = box_irregular_periods_s(259.0, 47.2, 11.3, 3.0);
  REQUIRE(!t9.empty());
  CHECK(t9.front() == Approx(5.7).epsilon(kNotesIrregularPeriodRelTol));
  CHECK(t11.front() == Approx(6.2).epsilon(kNotesIrregularPeriodRelTol));
  // Descending in period, all above the floor.
  for (std::size_t i = 1; i < t9.size(); ++i) CHECK(t9[i] <= t9[i - 1]);
  CHECK(t9.back() >= 3.0);
}

TEST_CASE("builder on the HAMS cylinder mesh in 10 m: files round-trip and match HAMS within 2 %", "[builder][bem]") {
  const std::string dir = test::shared_data("hydro/hams_cylinder_h10/");
  wamit::ReadOptions ro;
  ro.producer = wamit::Producer::hams;
  ro.water_depth_m = 10.0;
  const HydroDatabase hams = wamit::read_database(dir + "Output_Benchmark/Wamit_format/Buoy", ro);
  // Three HAMS periods well above the first irregular frequency (~1.2 s): ~6.3, 3.7, 2.8 s.
  std::vector<std::size_t> picks;
  for (double target : {6.3448, 3.6632, 2.8375}) {
    std::size_t best = 0;
    for (std::size_t i = 0; i < hams.frequency_count(); ++i)
      if (std::abs(2 * units::pi / hams.omega_rad_s[i] - target) < std::abs(2 * units::pi / hams.omega_rad_s[best] - target))
        best = i;
    REQUIRE(std::abs(2 * units::pi / hams.omega_rad_s[best] - target) < kHamsPeriodPickAbs_s);
    picks.push_back(best);
  }
  DatabaseBuildOptions o;
  o.water_depth_m = 10.0;
  for (std::size_t i : picks) o.periods_s.push_back(2 * units::pi / hams.omega_rad_s[i]);
  for (int b = 0; b < 360; b += 30) o.headings_rad.push_back(b * units::deg);
  o.mass.kg_m = 0.5;  // CoG on the waterline of the 0.5 m draft cylinder (irrelevant to A, B, X)
  o.mass.kxx_m = o.mass.kyy_m = o.mass.kzz_m = 0.5;
  o.hull_name = "HAMS cylinder R 1 T 0.5";
  const Mesh mesh = read_hams_pnl(dir + "Input/HullMesh.pnl");
  const DatabaseBuildResult r = build_database(mesh, o);
  CHECK(r.draft_m == Approx(0.5).epsilon(kRoundTripRelTol));
  CHECK(r.full_panels == (mesh.symmetric_y ? 2 : 1) * r.stored_panels);
  REQUIRE(r.database.frequency_count() == 3);
  // Invariants of the build itself. The HAMS mesh is coarse (276 panels): the energy identity
  // holds to 1 % in heave, 2.1 % in surge and 5.5 % in pitch at 2.8 s (12 headings integrate
  // these cos^2 patterns exactly, so the residual is discretisation); yaw is ~0 (axisymmetric).
  CHECK(r.invariants.energy_identity_checked);
  CHECK(r.invariants.energy_identity_max_relative_error[0] < kCylinderEnergySurgeRelTol);
  CHECK(r.invariants.energy_identity_max_relative_error[2] < kCylinderEnergyHeaveRelTol);
  CHECK(r.invariants.energy_identity_max_relative_error[4] < kCylinderEnergyPitchRelTol);
  // The same identity with Haskind X on a 1-degree circle (independent of the stored headings).
  CHECK(r.invariants.fine_heading_count == 360);
  REQUIRE(r.invariants.energy_identity_fine_haskind_relative_error.size() == 3);
  CHECK(r.invariants.energy_identity_fine_haskind_max_relative_error[0] < kCylinderEnergySurgeRelTol);
  CHECK(r.invariants.energy_identity_fine_haskind_max_relative_error[2] < kCylinderEnergyHeaveRelTol);
  CHECK(r.invariants.energy_identity_fine_haskind_max_relative_error[4] < kCylinderEnergyPitchRelTol);
  CHECK(r.invariants.max_asymmetry_added_mass < kCylinderAddedMassAsymmetryRel);
  CHECK(r.invariants.haskind_max_relative_difference[0] < kCylinderHaskindVsDirectRel);
  CHECK(r.invariants.haskind_max_relative_difference[2] < kCylinderHaskindVsDirectRel);

  const std::string stem = temp_dir("cylinder") + "/cyl";
  write_built_database(stem, r);
  for (const char* ext : {".1", ".2", ".3", ".hst", ".frc", ".json", ".build.json"})
    CHECK(std::filesystem::exists(stem + ext));
  const HydroDatabase back = wamit::read_database(stem);
  REQUIRE(back.frequency_count() == 3);
  CHECK(back.water_depth_m == Approx(10.0));
  CHECK(back.port_starboard_symmetric);
  REQUIRE(back.mass_matrix.has_value());
  CHECK((*back.mass_matrix)(0, 0) ==
        Approx(units::rho_seawater_kg_m3 * *r.database.displaced_volume_m3).epsilon(kRoundTripRelTol));
  CHECK(back.has_hydrostatics);
  // Heave restoring of the cylinder: rho g A_wp, A_wp of the inscribed polygon ~ pi R^2 (1 %).
  CHECK(back.hydrostatic_stiffness(2, 2) ==
        Approx(units::rho_seawater_kg_m3 * units::gravity_m_s2 * units::pi).epsilon(kCylinderPolygonWaterplaneRelTol));
  CHECK(back.excitation_haskind.values.size() == back.excitation.values.size());

  const double rho = units::rho_seawater_kg_m3;
  for (std::size_t n = 0; n < picks.size(); ++n) {
    const std::size_t h = picks[n];
    const double omega = hams.omega_rad_s[h];
    // Our table is ascending in omega; find the matching row.
    std::size_t w = 0;
    while (w < 3 && std::abs(back.omega_rad_s[w] - omega) > kOmegaRowMatchRelTol * omega) ++w;
    REQUIRE(w < 3);
    for (int i : {0, 1, 2}) {
      INFO("T " << 2 * units::pi / omega << " mode " << i + 1 << " A " << back.added_mass[w](i, i) / rho << " HAMS "
                << hams.added_mass[h](i, i) / rho << "; B " << back.radiation_damping[w](i, i) << " HAMS "
                << hams.radiation_damping[h](i, i));
      CHECK(back.added_mass[w](i, i) == Approx(hams.added_mass[h](i, i)).epsilon(kVersusHamsRelTol));
      CHECK(back.radiation_damping[w](i, i) == Approx(hams.radiation_damping[h](i, i)).epsilon(kVersusHamsRelTol));
    }
    for (double beta_deg : {0.0, 30.0}) {
      const Vec6c x = back.excitation_at(omega, beta_deg * units::deg);
      const Vec6c xh = hams.excitation_at(omega, beta_deg * units::deg);
      for (int i : {0, 2}) {
        INFO("T " << 2 * units::pi / omega << " beta " << beta_deg << " |X" << i + 1 << "| " << std::abs(x[i]) << " HAMS "
                  << std::abs(xh[i]));
        CHECK(std::abs(x[i]) == Approx(std::abs(xh[i])).epsilon(kVersusHamsRelTol));
      }
    }
  }
  // Sidecar and record.
  const wamit::Sidecar sc = wamit::read_sidecar(stem + ".json");
  CHECK(sc.solver == "moorspec-bem");
  CHECK(sc.draft_m.value() == Approx(0.5));
  std::ifstream rec(stem + ".build.json");
  const nlohmann::json j = nlohmann::json::parse(rec);
  CHECK(j["mesh"]["stored_panels"].get<int>() == r.stored_panels);
  CHECK(j["periods_s"].size() == 3);
  CHECK(j["invariants"].contains("energy_identity_fine_haskind"));
  CHECK(j["timing"]["per_frequency"][0].contains("energy_identity_fine_haskind_relative_error"));
  CHECK(j["timing"]["wall_time_s"].get<double>() > 0.0);

  // Free-floating mean drift (.8): a body of revolution is pushed along the wave direction with
  // the same magnitude for every heading and feels no yaw moment; the .8 round trip is exact to
  // print precision.
  CHECK(std::filesystem::exists(stem + ".8"));
  REQUIRE(!back.mean_drift_momentum.empty());
  CHECK(back.mean_drift_momentum.mode_present[0]);
  CHECK(back.mean_drift_momentum.mode_present[5]);
  for (std::size_t w = 0; w < back.frequency_count(); ++w) {
    const Vec6c d0 = back.mean_drift_momentum.values[back.flat_index(w, 0)];
    CHECK(d0[0].real() > 0.0);
    for (std::size_t b = 0; b < back.heading_count(); ++b) {
      const Vec6c d = back.mean_drift_momentum.values[back.flat_index(w, b)];
      const Vec6c built = r.database.mean_drift_momentum.values[r.database.flat_index(w, b)];
      const double beta = back.heading_rad[b];
      INFO("T " << 2 * units::pi / back.omega_rad_s[w] << " beta " << beta / units::deg);
      CHECK(std::hypot(d[0].real(), d[1].real()) == Approx(d0[0].real()).epsilon(kDriftAxisymmetryRelTol));
      const double across_wave = d[0].real() * std::sin(beta) - d[1].real() * std::cos(beta);
      CHECK(std::abs(across_wave) < kDriftAxisymmetryRelTol * d0[0].real());
      // No yaw for a body of revolution. The free-floating disturbance is a small residual of
      // scattered and radiated waves (drift 4 N/m^2 against 1376 N/m^2 fixed at 2.84 s), so the
      // 276-panel polygon leaves up to 3.6e-4 rho g R^2 (R = 1 m); the fixed body 1e-5.
      CHECK(std::abs(d[5].real()) < kDriftYawOverRhoGR2 * units::rho_seawater_kg_m3 * units::gravity_m_s2);
      CHECK(d[1].real() ==
            Approx(built[1].real()).epsilon(kDriftRoundTripRelTol).margin(kDriftRoundTripMarginRel * d0[0].real()));
    }
  }
}

TEST_CASE("builder with the irregular-frequency lid: same A, B, X away from irregular frequencies", "[builder][bem]") {
  // HAMS cylinder (first irregular frequency 1.18 s): at 6.3 and 2.8 s the lid must not change
  // the answer beyond the discretisation level (docs/panel-method.md sec. 8: < 1 % below 7 rad/s).
  const Mesh mesh = read_hams_pnl(test::shared_data("hydro/hams_cylinder_h10/Input/HullMesh.pnl"));
  DatabaseBuildOptions o;
  o.water_depth_m = 10.0;
  o.periods_s = {6.3448, 2.8375};
  o.headings_rad = {0.0, 90 * units::deg};
  o.mass.kg_m = 0.5;
  o.mass.kxx_m = o.mass.kyy_m = o.mass.kzz_m = 0.5;
  const DatabaseBuildResult plain = build_database(mesh, o);
  o.irregular_frequency_lid = true;
  const DatabaseBuildResult lid = build_database(mesh, o);
  CHECK(plain.lid_panels == 0);
  CHECK(lid.lid_panels > 0);
  // Judged against the exact eigenfunction-expansion solution of this cylinder
  // (tests/support/bem_test_meshes.hpp): on this coarse 276-panel mesh both are within the
  // first-order discretisation error of a few per cent, and the lid must not make it worse.
  const test::CylinderEigenfunctionSolution exact(1.0, 0.5, 10.0, 60);
  const double rho = units::rho_seawater_kg_m3;
  for (std::size_t w = 0; w < 2; ++w) {
    const double omega = plain.database.omega_rad_s[w];
    const test::EigenfunctionResult e = exact.solve(omega, units::gravity_m_s2);
    for (int i : {0, 2, 4}) {
      const double a_exact = rho * e.added_mass_over_rho(i, i), b_exact = rho * omega * e.damping_over_rho_omega(i, i);
      const double a_plain = plain.database.added_mass[w](i, i), a_lid = lid.database.added_mass[w](i, i);
      const double b_plain = plain.database.radiation_damping[w](i, i), b_lid = lid.database.radiation_damping[w](i, i);
      INFO("T " << 2 * units::pi / omega << " mode " << i + 1 << ": A exact " << a_exact << " plain " << a_plain << " lid "
                << a_lid << "; B exact " << b_exact << " plain " << b_plain << " lid " << b_lid);
      CHECK(std::abs(a_lid - a_exact) <
            std::max(kLidDiscretisationRel * a_exact, kLidNoWorseFactor * std::abs(a_plain - a_exact)));
      CHECK(std::abs(b_lid - b_exact) <
            std::max(kLidDiscretisationRel * b_exact, kLidNoWorseFactor * std::abs(b_plain - b_exact)));
    }
  }
  const nlohmann::json j = nlohmann::json::parse(build_record_json(lid));
  CHECK(j["mesh"]["full_lid_panels"].get<int>() == lid.lid_panels);
  CHECK(j["solver"]["irregular_frequency_removal"].get<std::string>().find("lid") != std::string::npos);
}

TEST_CASE("builder rejects bad input", "[builder]") {
  const Mesh box = make_box_mesh(20.0, 8.0, 4.0, 6, 3, 2, true);
  DatabaseBuildOptions o;
  o.water_depth_m = 10.0;
  o.periods_s = {8.0};
  o.headings_rad = {0.0};
  SECTION("draft deeper than the water") {
    o.water_depth_m = 3.5;
    CHECK_THROWS_AS(build_database(box, o), InputError);
  }
  SECTION("no periods") {
    o.periods_s.clear();
    CHECK_THROWS_AS(build_database(box, o), InputError);
  }
  SECTION("duplicate periods") {
    o.periods_s = {8.0, 8.0};
    CHECK_THROWS_AS(build_database(box, o), InputError);
  }
  SECTION("non-positive period") {
    o.periods_s = {-1.0};
    CHECK_THROWS_AS(build_database(box, o), InputError);
  }
  SECTION("duplicate heading modulo 360") {
    o.headings_rad = {0.0, 2 * units::pi};
    CHECK_THROWS_AS(build_database(box, o), InputError);
  }
  SECTION("draft above the hull depth") {
    CHECK_THROWS_AS(hull_mesh_from_file(test::source_path("designs/withnell-bay/hull-northwest.json"), 30.0, 20, 8),
                    InputError);
  }
}

TEST_CASE("hydro solve CLI: bad input exits 2 with one line", "[builder][cli]") {
  std::string out, err;
  const std::string hull = test::source_path("designs/withnell-bay/hull-northwest.json");
  CHECK(test::run_cli("hydro solve --hull " + hull + " --draft 9 --depth 8 --periods 10 --headings 0 --out /tmp/x_db",
                      &out, &err) == 2);
  CHECK(err.find("sea bed") != std::string::npos);
  CHECK(test::run_cli("hydro solve --hull " + hull + " --draft 9 --depth 16 --periods 10:5:1 --headings 0 --out /tmp/x_db",
                      &out, &err) == 2);
  CHECK(test::run_cli("hydro solve --depth 16 --periods 10 --headings 0 --out /tmp/x_db", &out, &err) == 2);
}

TEST_CASE("default database hydro/: spec, sidecar, symmetry, energy identity, yaw added inertia", "[builder][hydro]") {
  const DefaultDatabaseSpec spec = default_database_spec();
  // Every database of the spec is committed.
  for (const auto& c : spec.conditions)
    for (double h : spec.water_depths_m) {
      const std::string stem = test::source_path("hydro/" + spec.stem(c, h));
      INFO(stem);
      CHECK(std::filesystem::exists(stem + ".1"));
      CHECK(std::filesystem::exists(stem + ".3"));
      CHECK(std::filesystem::exists(stem + ".json"));
    }
  // Subset: ballast draft at 16.5 m.
  const DefaultCondition& ballast = spec.conditions.front();
  const std::string stem = test::source_path("hydro/" + spec.stem(ballast, 16.5));
  const HydroDatabase db = wamit::read_database(stem);
  const wamit::Sidecar sc = wamit::read_sidecar(stem + ".json");
  CHECK(sc.water_depth_m == Approx(16.5));
  CHECK(sc.draft_m.value() == Approx(ballast.draft_m).margin(kRoundTripAbs_m));
  CHECK(sc.solver == "moorspec-bem");
  CHECK(sc.port_starboard_symmetric);
  REQUIRE(db.frequency_count() == spec.periods_s.size());
  CHECK(db.heading_count() == spec.headings_deg.size());
  CHECK(!db.added_mass_zero_frequency.has_value());  // finite depth: no omega -> 0 row
  REQUIRE(db.added_mass_infinite_frequency.has_value());  // omega -> inf row from the Rankine limit
  // Yaw and sway added mass decrease from the swell band to omega -> inf (deep tanker: a66(inf) /
  // a66(16.9 s) = 0.38, notes sec. 9); here well below the 16 s value.
  CHECK((*db.added_mass_infinite_frequency)(5, 5) < kA66InfinityOver16sMax * db.added_mass_at(2 * units::pi / 16.0)(5, 5));
  CHECK((*db.added_mass_infinite_frequency)(5, 5) > 0.0);
  CHECK(2 * units::pi / db.omega_rad_s.front() >= 150.0 - kPeriodRoundOffAbs_s);
  REQUIRE(db.mass_matrix.has_value());
  // Mass matrix: yaw inertia about the CoG = m kzz^2 (CoG on the centreline above x_B).
  const double m = (*db.mass_matrix)(0, 0);
  const Vec3 cg = *db.centre_of_gravity_m;
  CHECK((*db.mass_matrix)(5, 5) - m * cg.x() * cg.x() ==
        Approx(m * ballast.kzz_m * ballast.kzz_m).epsilon(kRoundTripRelTol));
  CHECK(cg.z() == Approx(ballast.kg_m - ballast.draft_m).margin(kCentreOfGravityRoundOffAbs_m));

  const HydroDatabase full = complete_headings_by_symmetry(db);
  REQUIRE(full.headings_cover_circle());
  int checked = 0;
  for (std::size_t w = 0; w < db.frequency_count(); ++w) {
    const double period = 2 * units::pi / db.omega_rad_s[w];
    if (period < 7.5) continue;  // irregular-frequency band of this hull (no lid): not asserted
    const Mat6& A = db.added_mass[w];
    const Mat6& B = db.radiation_damping[w];
    // Reciprocity of the sway-roll-yaw and surge-heave-pitch couplings, relative to the diagonals.
    for (auto [i, j] : {std::pair{1, 3}, {1, 5}, {3, 5}, {0, 2}, {0, 4}, {2, 4}}) {
      INFO("T " << period << " A" << i + 1 << j + 1);
      CHECK(std::abs(A(i, j) - A(j, i)) < kReciprocityAddedMassRel * std::sqrt(std::abs(A(i, i) * A(j, j))));
      CHECK(std::abs(B(i, j) - B(j, i)) < kReciprocityDampingRel * std::sqrt(std::abs(B(i, i) * B(j, j))) +
                                              kReciprocityRoundOffRel * B.cwiseAbs().maxCoeff());
    }
    // Energy identity on sway, heave, yaw (the moored-ship modes; surge/pitch too above 8 s).
    for (int j : {0, 1, 2, 4, 5}) {
      const double e = energy_integral(full, w, j);
      INFO("T " << period << " mode " << j + 1 << " B " << B(j, j) << " energy " << e);
      CHECK(e == Approx(B(j, j)).epsilon(kHullEnergyIdentityRelTol));
    }
    ++checked;
  }
  CHECK(checked >= 25);
  // With the waterplane lid the irregular-frequency band (6-7 s for this hull) is usable: the
  // identity holds to 3.5 % there (without the lid it failed by 20-34 % at 6 s). 5 s stays
  // unreliable (6.3 panels per wavelength and the lid's own resolution).
  for (std::size_t w = 0; w < db.frequency_count(); ++w) {
    const double period = 2 * units::pi / db.omega_rad_s[w];
    if (period < 5.5 || period >= 7.5) continue;
    for (int j : {0, 1, 2, 4, 5}) {
      const double e = energy_integral(full, w, j);
      INFO("lid band: T " << period << " mode " << j + 1 << " B " << db.radiation_damping[w](j, j) << " energy " << e);
      const double largest_damping = db.radiation_damping[w].diagonal().cwiseAbs().maxCoeff();
      const double damping_floor = kHullEnergyIdentityFloorRel * largest_damping;
      CHECK(std::abs(e - db.radiation_damping[w](j, j)) <
            kHullEnergyIdentityLidBandRelTol * std::max(db.radiation_damping[w](j, j), damping_floor));
    }
  }

  // Mean drift (.8), free floating: head seas push the ship astern with no sway or yaw (symmetric
  // hull); beam seas push it along the wave, never beyond total reflection of a 2-D wall of the
  // waterline length, rho g n L (docs/mean-drift.md; 20 % margin for 3-D focusing).
  REQUIRE(!db.mean_drift_momentum.empty());
  const double rho_g = units::rho_seawater_kg_m3 * units::gravity_m_s2;
  std::size_t head = db.heading_count(), beam = db.heading_count();
  for (std::size_t b = 0; b < db.heading_count(); ++b) {
    if (std::abs(db.heading_rad[b] - units::pi) < kHeadingMatchAbs_rad) head = b;
    if (std::abs(db.heading_rad[b] - units::pi / 2) < kHeadingMatchAbs_rad) beam = b;
  }
  REQUIRE(head < db.heading_count());
  REQUIRE(beam < db.heading_count());
  const double length_wl = 259.0;  // Northwest hull Lpp (docs/withnell-bay.md); the waterline is about this
  for (std::size_t w = 0; w < db.frequency_count(); ++w) {
    const double period = 2 * units::pi / db.omega_rad_s[w];
    if (period < 7.5 || period > 25.0) continue;
    const Vec6c dh = db.mean_drift_momentum.values[db.flat_index(w, head)];
    const Vec6c db90 = db.mean_drift_momentum.values[db.flat_index(w, beam)];
    const double n = waves::group_velocity_m_s(db.omega_rad_s[w], 16.5) / waves::phase_velocity_m_s(db.omega_rad_s[w], 16.5);
    INFO("T " << period << " head (" << dh[0].real() / rho_g << ", " << dh[1].real() / rho_g << ", " << dh[5].real() / rho_g
              << ") beam (" << db90[0].real() / rho_g << ", " << db90[1].real() / rho_g << ", " << db90[5].real() / rho_g
              << ") rho g A^2");
    CHECK(dh[0].real() < 0.0);
    CHECK(std::abs(dh[1].real()) < kHeadSeaSymmetryRel * std::abs(db90[1].real()));
    CHECK(std::abs(dh[5].real()) < kHeadSeaSymmetryRel * std::abs(db90[1].real()) * length_wl);
    CHECK(db90[1].real() > 0.0);
    CHECK(db90[1].real() < kTotalReflectionFactor * rho_g * n * length_wl);
  }
  // Yaw added inertia near the 16.4 s natural period: of order the report's 3.2e11 kg m^2 (8.2.2).
  const double a66 = db.added_mass_at(2 * units::pi / 16.0)(5, 5);
  INFO("A66(16 s) " << a66);
  CHECK(a66 > kReportA66Min_kg_m2);
  CHECK(a66 < kReportA66Max_kg_m2);
  // Shallow water: yaw damping at 16 s much larger than deep-water values (~2.5e9 for the 246 m
  // tanker, notes sec. 9) -- of order 1e10-1e11.
  const double b66 = db.radiation_damping_at(2 * units::pi / 16.0)(5, 5);
  CHECK(b66 > kShallowB66Min);
}
