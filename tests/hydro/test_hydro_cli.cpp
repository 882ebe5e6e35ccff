// `moorspec hydro info` and `moorspec hydro rao` end to end (the moorspec executable must be
// built): JSON contract, values against the library, and bad input -> one line, exit 2.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "moorspec/core/core.hpp"
#include "run_cli.hpp"

using namespace moorspec;

namespace {
std::string tanker() { return test::shared_data("wamit/mss-tanker/tanker"); }
bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// Heave natural period derived in notes §7.2 (9.67 s), compared loosely as in test_hydro_rao
// (measured 2.9e-4).
constexpr double kNotesNaturalPeriodRel = 0.01;
// A11 lengthens the surge period by less than a 20 % added-mass share (measured A11 = 4.4 % of M).
// No derivation of 20 %.
constexpr double kSurgeAddedMassShareMax = 1.2;
// RAOs vs WAMIT tanker.4: notes §7's suggested "median < 0.5 %" (measured 0.12 %).
constexpr double kMedianTolerance = 0.005;
}  // namespace

TEST_CASE("hydro info --json summarises the tanker", "[cli][hydro]") {
  std::string out, err;
  REQUIRE(test::run_cli("hydro info " + tanker() + " --depth inf --json", &out, &err) == 0);
  const auto j = nlohmann::json::parse(out);
  CHECK(j["frequency_count"] == 58);
  CHECK(j["headings_deg"].size() == 19);
  CHECK(j["water_depth_m"] == "infinite");
  CHECK(j["mass_kg"].get<double>() == Approx(94620210.0));
  CHECK(j["port_starboard_symmetric"] == true);
  CHECK(j["natural_periods"]["heave"]["period_s"].get<double>() == Approx(9.67).epsilon(kNotesNaturalPeriodRel));
  CHECK(j["natural_periods"]["surge"]["period_s"].is_null());
  // A surge spring k11 gives a surge period 2 pi sqrt((M + A11) / k11) (A11 at that period).
  REQUIRE(test::run_cli("hydro info " + tanker() + " --depth inf --json --stiffness-diag 1e6,0,0,0,0,0", &out, &err) == 0);
  const auto k = nlohmann::json::parse(out);
  const double t = k["natural_periods"]["surge"]["period_s"].get<double>();
  CHECK(t > 2 * units::pi * std::sqrt(94620210.0 / 1e6));  // added mass lengthens it
  CHECK(t < 2 * units::pi * std::sqrt(kSurgeAddedMassShareMax * 94620210.0 / 1e6));
  // Short periods of the tanker .1 have negative damping: the checks say so.
  bool psd = false;
  for (const auto& w : j["warnings"]) psd = psd || contains(w.get<std::string>(), "semi-definite");
  CHECK(psd);
}

TEST_CASE("hydro rao --json reproduces tanker.4 and interpolates headings", "[cli][hydro]") {
  std::string out, err;
  REQUIRE(test::run_cli("hydro rao " + tanker() + " --heading 180 --heading 200 --json", &out, &err) == 0);
  const auto j = nlohmann::json::parse(out);
  REQUIRE(j["headings"].size() == 2);
  CHECK(j["comparison_with_wamit_rao"]["median_relative_error"].get<double>() < kMedianTolerance);
  CHECK(j["comparison_with_wamit_rao"]["components"].get<int>() > 2000);
  // 200 deg is the mirror of 160 deg: heave amplitude equal, sway RAO sign-flipped.
  REQUIRE(test::run_cli("hydro rao " + tanker() + " --heading 160 --json", &out, &err) == 0);
  const auto m = nlohmann::json::parse(out);
  const auto& a200 = j["headings"][1]["modes"]["heave"]["amplitude"];
  const auto& a160 = m["headings"][0]["modes"]["heave"]["amplitude"];
  REQUIRE(a200.size() == a160.size());
  for (std::size_t n = 0; n < a200.size(); ++n) CHECK(a200[n].get<double>() == Approx(a160[n].get<double>()));
  // Text output has the comparison line.
  REQUIRE(test::run_cli("hydro rao " + tanker() + " --heading 180", &out, &err) == 0);
  CHECK(contains(out, "vs WAMIT .4"));
}

TEST_CASE("hydro commands: bad input is one line on stderr and exit 2", "[cli][hydro][bad-input]") {
  std::string out, err;
  CHECK(test::run_cli("hydro info /nonexistent/stem", &out, &err) == 2);
  CHECK(contains(err, "stem.1"));
  CHECK(std::count(err.begin(), err.end(), '\n') == 1);

  const auto dir = std::filesystem::temp_directory_path() / ("moorspec_hydro_cli_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "bad.1") << "  10.0  1  1  1.0  0.5\n  10.0  3  3  nan  0.5\n";
  CHECK(test::run_cli("hydro info " + (dir / "bad").string(), &out, &err) == 2);
  CHECK(contains(err, "bad.1"));
  CHECK(contains(err, "line 2"));
  CHECK(test::run_cli("hydro info " + tanker() + " --stiffness-diag 1,2,3", &out, &err) == 2);
  CHECK(contains(err, "--stiffness-diag"));
  CHECK(test::run_cli("hydro info " + tanker() + " --depth -3", &out, &err) == 2);
  CHECK(contains(err, "--depth"));
  // HAMS .4 rejected unless converted.
  const std::string hams = test::shared_data("wamit/hams-cylinder-h10/Buoy");
  CHECK(test::run_cli("hydro info " + hams + " --producer hams --depth 10", &out, &err) == 2);
  CHECK(contains(err, "HAMS"));
  CHECK(test::run_cli("hydro info " + hams + " --producer hams --hams-rao ignore --g 9.81 --depth 10", &out, &err) == 0);
  // No mass in the .frc: the RAO command says what is missing.
  CHECK(test::run_cli("hydro rao " + test::shared_data("wamit/wecsim-cylinder-h3/cyl"), &out, &err) == 2);
  CHECK(contains(err, "mass"));
  std::filesystem::remove_all(dir);
}
