// The statics and yaw commands print the documented JSON keys (SI units, units in the keys).
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "run_cli.hpp"

using moorspec::test::run_cli;
using moorspec::test::source_path;

TEST_CASE("moorspec static --json prints equilibrium, lines, fenders, stiffness and periods", "[cli]") {
  std::string out, err;
  REQUIRE(run_cli("static " + source_path("designs/withnell-bay/design.json") + " --water-level 0.45 --loading 50 --json", &out, &err) == 0);
  const auto j = nlohmann::json::parse(out);
  for (const char* key : {"equilibrium", "lines", "fenders", "mooring_stiffness", "mooring_stiffness_b4",
                          "hydrostatic_stiffness", "natural_periods_s", "warnings"})
    CHECK(j.contains(key));
  REQUIRE(j["lines"].size() == 16);
  for (const char* key : {"id", "tension_kN", "tension_t", "utilisation_pct_mbl", "horizontal_angle_deg", "vertical_angle_deg"})
    CHECK(j["lines"][0].contains(key));
  CHECK(j["lines"][0]["tension_kN"].get<double>() == Approx(9.80665 * j["lines"][0]["tension_t"].get<double>()));
  for (const char* key : {"force_kN", "deflection_m", "in_contact"}) CHECK(j["fenders"][0].contains(key));
  CHECK(j["mooring_stiffness"].size() == 6);
  // The same shape as in `response`: an object by mode.
  REQUIRE(j["natural_periods_s"].is_object());
  for (const char* mode : {"surge", "sway", "heave", "roll", "pitch", "yaw"}) CHECK(j["natural_periods_s"].contains(mode));
  // The condition and where the added mass came from are stated.
  for (const char* key : {"water_level_m", "loading_pct", "draft_m", "water_depth_m", "added_mass_source", "diagnostics"})
    CHECK(j.contains(key));
  for (const char* key : {"surge_m", "sway_m", "heave_m", "roll_deg", "pitch_deg", "yaw_deg"}) CHECK(j["equilibrium"].contains(key));
}

TEST_CASE("moorspec tide --json reproduces the Table B.1 layout", "[cli]") {
  std::string out, err;
  REQUIRE(run_cli("tide " + source_path("designs/withnell-bay/design.json") + " --levels=-0.52,0.45 --loadings 50 --json", &out, &err) == 0);
  const auto j = nlohmann::json::parse(out);
  REQUIRE(j["table"].size() == 2);
  CHECK(j["table"][0]["delta_tension_t"].size() == 16);
  CHECK(j["table"][0]["water_level_m"].get<double>() == Approx(-0.52));
  // Falling water slackens every line, rising water tightens it (Table B.1 signs).
  for (double d : j["table"][0]["delta_tension_t"]) CHECK(d < 0);
  for (double d : j["table"][1]["delta_tension_t"]) CHECK(d > 0);
}

TEST_CASE("moorspec yaw-estimate --json with and without a design", "[cli]") {
  // The report's factor 1.44 (eq. 8.13, N = 35 at Tz = 17 s) is printed to two decimals: half a
  // unit of the last digit (docs/waves-and-statistics.md derives 1.4375 from the asymptotic
  // form; measured 1.4389, 2026-12-25).
  constexpr double kReportEq813FactorAbs = 0.005;
  std::string out, err;
  REQUIRE(run_cli("yaw-estimate --depth 17.6 --direction 198 --tp 16.8 --hs 0.24 --tz 17 --json", &out, &err) == 0);
  auto j = nlohmann::json::parse(out);
  CHECK(j["yaw_significant_deg"].get<double>() == Approx(7.5e-6 * 17.6 * 18 * 16.8 * 8.8 * 0.24));
  CHECK(j["yaw_mean_max_10min_deg"].get<double>() / j["yaw_significant_deg"].get<double>() == Approx(1.44).margin(kReportEq813FactorAbs));
  CHECK(j["warnings"].is_array());
  REQUIRE(run_cli("yaw-estimate --depth 17.6 --direction 198 --tp 16.8 --hs 0.24 --design " +
                      source_path("designs/withnell-bay/design.json") + " --loading 100 --json", &out, &err) == 0);
  j = nlohmann::json::parse(out);
  REQUIRE(j["breast_lines"].size() == 6);
  for (const char* key : {"id", "force_significant_t", "mean_max_10min_t"}) CHECK(j["breast_lines"][0].contains(key));
  CHECK(j["natural_yaw_period_s"].get<double>() > 10.0);
}
