// Coefficient tables: reading, completion by symmetry, bad input; mean loads against hand
// calculations from the tables (eq. 4.9, 4.10); the built-in estimates' limits.
#include <catch2/catch.hpp>

#include "moorspec/environment/coefficients.hpp"
#include "moorspec/environment/loads.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::environment;

namespace {

// The checks with a bare Approx(x) use Catch2's default, 100 float epsilons (1.2e-5 relative): hand
// calculations from the same table values, so round-off only; left as they are.

// Central differences (h = 1e-6 rad) across a linear stretch of the table: no truncation, round-off
// eps |F| / h ~ 2e-10 (measured 1.2e-10 relative). No derivation of 1e-6 beyond that.
constexpr double kYawDerivativeFiniteDifferenceRelTol = 1e-6;
// coefficient_damping differentiates the drag by central differences (h = 1e-4 V); F ~ V^2 in line
// makes them exact but for round-off eps / 1e-4 ~ 2e-12 (measured 6.4e-13). No derivation of 1e-6.
constexpr double kDampingFiniteDifferenceRelTol = 1e-6;
// Isherwood's beam-wind CY of merchant ships lies around 0.7-1.0 (Isherwood 1972); the band is that
// range widened by 0.1 each side, no sharper source.
constexpr double kIsherwoodBeamCyMin = 0.6;
constexpr double kIsherwoodBeamCyMax = 1.1;
// UFC shallow-water factor at h/T = 1.1 vs deep water: the formula gives 4.6 for this hull; 3 is a
// lower bound with no derivation.
constexpr double kUfcShallowOverDeepMin = 3.0;

const char* kWindJson = R"({
  "medium": "wind", "source": "test table",
  "loading": {
    "ballast": {"angle_deg": [0, 30, 60, 90, 120, 150, 180],
                "surge": [0.8, 0.7, 0.3, 0.0, -0.3, -0.7, -0.9],
                "sway": [0.0, 0.4, 0.8, 0.9, 0.8, 0.4, 0.0],
                "yaw": [0.0, -0.05, -0.06, 0.0, 0.06, 0.05, 0.0]},
    "laden": {"angle_deg": [0, 30, 60, 90, 120, 150, 180],
              "surge": [0.6, 0.5, 0.2, 0.0, -0.2, -0.5, -0.7],
              "sway": [0.0, 0.3, 0.6, 0.7, 0.6, 0.3, 0.0],
              "yaw": [0.0, -0.04, -0.05, 0.0, 0.05, 0.04, 0.0]}
  }})";

std::string expect_input_error(const std::string& text, bool json, Medium m = Medium::wind) {
  try {
    read_coefficient_text(text, "bad.table", json, m);
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("no InputError for:\n" << text);
  return "";
}

}  // namespace

TEST_CASE("a half-circle table is mirrored and interpolated linearly", "[environment]") {
  const CoefficientSet set = read_coefficient_text(kWindJson, "t.json", true, Medium::wind);
  const CoefficientTable b = set.at_loading(0.0);
  REQUIRE(b.alpha_deg.front() == 0.0);
  REQUIRE(b.alpha_deg.back() == 360.0);
  // 45 deg: halfway between 30 and 60.
  const CoefficientValues v = b.at(units::to_rad(45.0));
  CHECK(v.surge == Approx(0.5));
  CHECK(v.sway == Approx(0.6));
  CHECK(v.yaw == Approx(-0.055));
  // Mirror: 315 deg = -45 deg: surge equal, sway and yaw change sign.
  const CoefficientValues m = b.at(units::to_rad(315.0));
  CHECK(m.surge == Approx(0.5));
  CHECK(m.sway == Approx(-0.6));
  CHECK(m.yaw == Approx(0.055));
  // Periodic: -45 deg is 315.
  CHECK(b.at(units::to_rad(-45.0)).sway == Approx(-0.6));
  // Slope on [30, 60]: (0.8 - 0.4) / (30 deg in rad).
  CHECK(b.slope(units::to_rad(40.0)).sway == Approx(0.4 / units::to_rad(30.0)));
  // 50 % loading: the mean of ballast and laden.
  CHECK(set.at_loading(50.0).at(units::to_rad(90.0)).sway == Approx(0.8));
}

TEST_CASE("mean wind and current loads equal the hand calculation of eq. 4.9 and 4.10", "[environment]") {
  const CoefficientSet set = read_coefficient_text(kWindJson, "t.json", true, Medium::wind);
  const CoefficientTable t = set.at_loading(100.0);
  ShipLoadGeometry s;
  s.lpp_m = 259;
  s.beam_m = 47.2;
  s.depth_m = 25;
  s.draft_m = 11;
  s.frontal_windage_m2 = 1800;
  s.lateral_windage_m2 = 8200;
  s.lcg_m = 2.0;
  s.kg_m = 16.0;
  const double v = 20.0, alpha = units::to_rad(60.0);
  const Vec6 f = coefficient_load(Medium::wind, t, s, v, alpha);
  const double q = 0.5 * 1.225 * 400.0;  // 245 Pa
  CHECK(f[0] == Approx(q * 0.2 * 1800));           // 88.2 kN
  CHECK(f[1] == Approx(q * 0.6 * 8200));           // 1205 kN
  CHECK(f[5] == Approx(q * -0.05 * 8200 * 259 - 2.0 * q * 0.6 * 8200));  // about midship, then -lcg F2
  CHECK(f[3] == Approx((16.0 - 11.0) * q * 0.6 * 8200));                 // (KG - T) F2
  CHECK(f[2] == 0.0);
  CHECK(f[4] == 0.0);
  // Current with the same table read as current coefficients: eq. 4.9 areas T B, T Lpp, T Lpp^2.
  const Vec6 c = coefficient_load(Medium::current, t, s, 1.0, alpha);
  const double qw = 0.5 * 1025.0;
  CHECK(c[0] == Approx(qw * 0.2 * 11 * 47.2));
  CHECK(c[1] == Approx(qw * 0.6 * 11 * 259));
  CHECK(c[5] == Approx(qw * -0.05 * 11 * 259 * 259 - 2.0 * c[1]));
  // The yaw derivative is minus the slope times the normalisation: central differences in alpha.
  const double h = 1e-6;
  const Vec6 d = coefficient_load_yaw_derivative(Medium::wind, t, s, v, units::to_rad(45.0));
  const Vec6 fd = -(coefficient_load(Medium::wind, t, s, v, units::to_rad(45.0) + h) -
                    coefficient_load(Medium::wind, t, s, v, units::to_rad(45.0) - h)) / (2 * h);
  CHECK((d - fd).norm() < kYawDerivativeFiniteDifferenceRelTol * fd.norm());
}

TEST_CASE("current damping is the velocity derivative of the drag: 2 F / V in line", "[environment]") {
  const CoefficientSet set = read_coefficient_text(kWindJson, "t.json", true, Medium::wind);
  const CoefficientTable t = set.at_loading(100.0);
  ShipLoadGeometry s;
  s.lpp_m = 259;
  s.beam_m = 47.2;
  s.draft_m = 11;
  // Beam current (to port, 90 deg): F2 = q T L C2 with q ~ V^2: dF2/du2 = -2 F2 / V, so B22 = 2 F2 / V.
  const double v = 0.5;
  const Vec6 f = coefficient_load(Medium::current, t, s, v, units::to_rad(90.0));
  const Mat6 b = coefficient_damping(Medium::current, t, s, v, units::to_rad(90.0));
  CHECK(b(1, 1) == Approx(2.0 * f[1] / v).epsilon(kDampingFiniteDifferenceRelTol));
  CHECK(b(1, 1) > 0);
}

TEST_CASE("OCIMF-style tables (angle from the bow) convert to the towards convention", "[environment]") {
  // Flow from 30 deg off the starboard bow goes to alpha = 150 deg (to port, astern).
  const char* csv =
      "# medium: wind\n# source: test OCIMF-style\n# angle_convention: from_bow\n"
      "loading,angle_deg,surge,sway,yaw\n"
      "laden,0,-0.9,0,0\nladen,30,-0.7,0.4,0.05\nladen,60,-0.3,0.8,0.06\nladen,90,0,0.9,0\n"
      "laden,120,0.3,0.8,-0.06\nladen,150,0.7,0.4,-0.05\nladen,180,0.8,0,0\n";
  const CoefficientTable t = read_coefficient_text(csv, "t.csv", false, Medium::wind).at_loading(100.0);
  CHECK(t.at(units::to_rad(150.0)).surge == Approx(-0.7));
  CHECK(t.at(units::to_rad(150.0)).sway == Approx(0.4));
  CHECK(t.at(units::to_rad(0.0)).surge == Approx(0.8));
  CHECK(t.at(units::to_rad(210.0)).sway == Approx(-0.4));
}

TEST_CASE("bad coefficient tables: gaps, symmetry, missing loading, wrong medium", "[environment][errors]") {
  const std::string header = "# medium: wind\n# source: s\nloading,angle_deg,surge,sway,yaw\n";
  // Gap: 0 -> 90 deg.
  CHECK_THAT(expect_input_error(header + "laden,0,1,0,0\nladen,90,0,1,0\nladen,180,-1,0,0\n", false),
             Catch::Contains("gap in angle from 0 to 90"));
  // Wrong symmetry: sway at 0 deg of a half circle.
  CHECK_THAT(expect_input_error(header + "laden,0,1,0.5,0\nladen,30,1,0.5,0\nladen,60,1,0.5,0\nladen,90,0,1,0\n"
                                         "laden,120,0,1,0\nladen,150,0,1,0\nladen,180,-1,0,0\n", false),
             Catch::Contains("wrong symmetry"));
  // Full circle that is not port/starboard symmetric.
  std::string full = header;
  for (int a = 0; a <= 360; a += 30)
    full += "laden," + std::to_string(a) + "," + std::to_string(std::cos(units::to_rad(a))) + "," +
            std::to_string(std::sin(units::to_rad(a)) + (a == 90 ? 0.5 : 0.0)) + ",0\n";
  CHECK_THAT(expect_input_error(full, false), Catch::Contains("wrong symmetry at"));
  // Unsorted, out of range, non-numeric, wrong medium, missing source.
  CHECK_THAT(expect_input_error(header + "laden,0,1,0,0\nladen,30,1,0,0\nladen,20,1,0,0\n", false),
             Catch::Contains("ascending"));
  CHECK_THAT(expect_input_error(header + "laden,0,1,0,0\nladen,30,x,0,0\n", false), Catch::Contains("not a finite number"));
  CHECK_THAT(expect_input_error(header + "laden,0,1,0,0\nladen,30,1,0,0\n", false, Medium::current),
             Catch::Contains("current coefficients are needed"));
  CHECK_THAT(expect_input_error("# medium: wind\nloading,angle_deg,surge,sway,yaw\nladen,0,1,0,0\n", false),
             Catch::Contains("source"));
  CHECK_THAT(expect_input_error(header + "half,0,1,0,0\n", false), Catch::Contains("\"ballast\" or \"laden\""));
  // Missing loading condition: a laden-only set asked for 50 %.
  std::string laden_only = header;
  for (int a = 0; a <= 180; a += 30)
    laden_only += "laden," + std::to_string(a) + "," + std::to_string(std::cos(units::to_rad(a))) + "," +
                  std::to_string(a == 0 || a == 180 ? 0.0 : std::sin(units::to_rad(a))) + ",0\n";
  const CoefficientSet set = read_coefficient_text(laden_only, "laden.csv", false, Medium::wind);
  CHECK_NOTHROW(set.at_loading(100.0));
  try {
    set.at_loading(50.0);
    FAIL("no error for a missing loading condition");
  } catch (const InputError& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("ballast loading condition are missing"));
  }
  // JSON: unknown key, lengths differ.
  CHECK_THAT(expect_input_error(R"({"medium": "wind", "source": "s", "loading": {"laden": {"angle_deg": [0, 180],
             "surge": [1, -1], "sway": [0, 0], "yaw": [0]}}})", true), Catch::Contains("yaw"));
  CHECK_THAT(expect_input_error(R"({"medium": "wind", "source": "s", "loading": {"heavy": {}}})", true),
             Catch::Contains("heavy"));
}

TEST_CASE("Isherwood estimate: signs and magnitudes of a head and a beam wind", "[environment]") {
  Ship ship;
  ship.lpp_m = 259;
  ship.loa_m = 272;
  ship.beam_m = 47.2;
  LoadingCondition c;
  c.frontal_windage_m2 = 1800;
  c.lateral_windage_m2 = 8200;
  const CoefficientTable t = isherwood_wind(ship, c);
  CHECK_THAT(t.source, Catch::Contains("Isherwood (1972)"));
  CHECK_THAT(t.source, Catch::Contains("estimated"));
  // Head wind (alpha 180) pushes astern, following wind ahead; beam wind to port pushes to port.
  CHECK(t.at(units::pi).surge < 0);
  CHECK(t.at(0.0).surge > 0);
  const double cy_beam = t.at(units::pi / 2).sway;
  CHECK(cy_beam > kIsherwoodBeamCyMin);
  CHECK(cy_beam < kIsherwoodBeamCyMax);
  CHECK(t.at(-units::pi / 2).sway == Approx(-cy_beam));
  CHECK(t.at(0.0).sway == 0.0);
}

TEST_CASE("UFC current estimate: shallow-water increase at small under-keel clearance", "[environment]") {
  Ship ship;
  ship.lpp_m = 259;
  ship.loa_m = 272;
  ship.beam_m = 47.2;
  LoadingCondition c;
  c.draft_m = 11.0;
  c.displacement_kg = 1025.0 * 0.75 * 259 * 47.2 * 11.0;
  const double deep = ufc_current(ship, c, 200.0).at(units::pi / 2).sway;
  const double shallow = ufc_current(ship, c, 12.1).at(units::pi / 2).sway;  // h/T = 1.1
  // Deep: C0 = 0.22 sqrt(chi), chi = L^2 A_m / (B V) = L 0.98 / (0.75 * ... ) by hand:
  const double chi = 259.0 * 259.0 * 0.98 * 47.2 * 11.0 / (47.2 * 0.75 * 259 * 47.2 * 11.0);
  const double c0 = 0.22 * std::sqrt(chi);
  CHECK(deep == Approx(c0 + (3.2 - c0) * std::pow(11.0 / 200.0, 2)));
  CHECK(shallow == Approx(c0 + (3.2 - c0) * std::pow(11.0 / 12.1, 2)));
  CHECK(shallow / deep > kUfcShallowOverDeepMin);
  CHECK_THROWS_AS(ufc_current(ship, c, 10.0), ModelError);
}
