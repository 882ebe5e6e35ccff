// End-to-end checks of HydroDatabase + WAMIT readers on the public MSS tanker files
// (notes/wamit-format.md §7): free-floating RAOs against WAMIT's own tanker.4, the phase
// convention (conjugated X must fail), the .frc damping, and natural periods.
#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>

#include "moorspec/hydro/hydro.hpp"
#include "moorspec/hydro/wamit.hpp"
#include "test_paths.hpp"

using namespace moorspec;

namespace {

// Tolerances from notes §7 ("median < 0.5 %"); the measured value is printed by the test.
constexpr double kMedianTolerance = 0.005;
constexpr double kP90Tolerance = 0.02;
// The broken variants must fail clearly: notes §7 computed ~190 % median with X conjugated and
// 142 % p99 without B_ext (measured 190 % and 142 %); the bounds have no derivation.
constexpr double kConjugatedMedianMin = 0.5;
constexpr double kNoExternalDampingP99Min = 0.3;
// Natural periods derived in notes §7.2 (9.67, 12.85, 9.11 s; IEA-15 ~20.7 s): compared loosely,
// they depend on interpolation details (measured 2.9e-4; IEA-15 1.6e-3).
constexpr double kNotesNaturalPeriodRel = 0.01;
// The fixed point T = 2 pi sqrt((M + A(T))/C) stops at a step of 1e-9 T (hydro_response.cpp);
// re-evaluated here (measured 1.1e-11).
constexpr double kFixedPointRel = 1e-6;

const HydroDatabase& tanker() {
  static const HydroDatabase db = [] {
    wamit::ReadOptions o;
    o.water_depth_m = INFINITY;  // MSS README: HBOT = -1
    return wamit::read_database(test::shared_data("wamit/mss-tanker/tanker"), o);
  }();
  return db;
}

}  // namespace

TEST_CASE("tanker RAOs reproduce WAMIT tanker.4 (periods >= 5 s)", "[hydro][rao][tanker]") {
  const HydroDatabase& db = tanker();
  REQUIRE(db.mass_matrix.has_value());
  REQUIRE(db.external_damping.has_value());
  REQUIRE_FALSE(db.reference_rao.empty());
  const ModeTable xi = free_floating_raos(db);
  const RaoComparison c = compare_raos(db, xi, db.reference_rao, 5.0, 0.01);
  std::cout << "tanker RAO vs .4: n=" << c.component_count << " median=" << 100 * c.median_relative_error
            << "% p90=" << 100 * c.p90_relative_error << "% p99=" << 100 * c.p99_relative_error
            << "% max=" << 100 * c.max_relative_error << "%\n";
  CHECK(c.component_count > 2000);
  CHECK(c.median_relative_error < kMedianTolerance);
  CHECK(c.p90_relative_error < kP90Tolerance);
}

TEST_CASE("conjugated excitation or missing .frc damping breaks the tanker RAOs", "[hydro][rao][tanker]") {
  HydroDatabase conj = tanker();
  for (Vec6c& v : conj.excitation.values) v = v.conjugate().eval();
  const RaoComparison c_conj = compare_raos(conj, free_floating_raos(conj), conj.reference_rao, 5.0, 0.01);
  std::cout << "conjugated X: median=" << 100 * c_conj.median_relative_error << "%\n";
  CHECK(c_conj.median_relative_error > kConjugatedMedianMin);

  FreeFloatingOptions no_ext;
  no_ext.include_external_damping = false;
  const HydroDatabase& db = tanker();
  const RaoComparison c_nodamp = compare_raos(db, free_floating_raos(db, no_ext), db.reference_rao, 5.0, 0.01);
  std::cout << "without B_ext: p99=" << 100 * c_nodamp.p99_relative_error << "%\n";
  CHECK(c_nodamp.p99_relative_error > kNoExternalDampingP99Min);
}

TEST_CASE("tanker natural periods from the fixed point T = 2 pi sqrt((M+A)/C)", "[hydro][tanker]") {
  const auto np = natural_periods(tanker());
  std::cout << "tanker natural periods: heave " << np[2].period_s << " s, roll " << np[3].period_s
            << " s, pitch " << np[4].period_s << " s\n";
  // Derived values of notes §7.2 (9.67, 12.85, 9.11 s): compared loosely, they depend only on
  // interpolation details.
  CHECK(np[2].converged);
  CHECK(np[2].period_s == Approx(9.67).epsilon(kNotesNaturalPeriodRel));
  CHECK(np[3].period_s == Approx(12.85).epsilon(kNotesNaturalPeriodRel));
  CHECK(np[4].period_s == Approx(9.11).epsilon(kNotesNaturalPeriodRel));
  // Surge, sway and yaw have no restoring: no period, and the note says why.
  CHECK(std::isnan(np[0].period_s));
  CHECK(np[0].note.find("no restoring") != std::string::npos);
  // Independent check of the heave fixed point: at T_n the residual vanishes.
  const double t = np[2].period_s, w = 2 * units::pi / t;
  const HydroDatabase& db = tanker();
  const double m = (*db.mass_matrix)(2, 2) + db.added_mass_at(w)(2, 2);
  CHECK(2 * units::pi * std::sqrt(m / db.hydrostatic_stiffness(2, 2)) == Approx(t).epsilon(kFixedPointRel));
}

TEST_CASE("IEA-15 semi heave natural period in finite depth with m = rho V", "[hydro][iea]") {
  // notes §7: heave T_n ~ 20.7 s with m = rho V (V = 20 148.4 m^3, README), mooring neglected.
  wamit::ReadOptions o;
  o.water_depth_m = 200.0;
  HydroDatabase db = wamit::read_database(test::shared_data("wamit/iea15-umainesemi/IEA-15-240-RWT-UMaineSemi"), o);
  const double mass = db.rho_kg_m3 * 20148.4;
  db.mass_matrix = Mat6::Identity() * mass;  // only the heave diagonal matters here
  const auto np = natural_periods(db);
  std::cout << "IEA-15 heave natural period " << np[2].period_s << " s\n";
  REQUIRE(np[2].converged);
  CHECK(np[2].period_s == Approx(20.7).epsilon(kNotesNaturalPeriodRel));
  // The fixed point lies inside the table, so no extrapolation note.
  CHECK(np[2].note.empty());
}
