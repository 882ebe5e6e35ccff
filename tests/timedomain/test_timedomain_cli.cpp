// `moorspec simulate` and `moorspec compare`: a short run writes a CSV that `compare` reads back
// (same statistics both ways), the keys of `response`, and bad input: exit 2 with a message naming
// the file, column or option.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_cli.hpp"
#include "test_paths.hpp"

using namespace moorspec;

namespace {

// Tolerances, each with where it comes from (measured: build/test_timedomain_cli -s, 2026-12-25).
/// simulate's statistics against compare's of the CSV it wrote: the CSV holds 9 significant
/// digits, so the two differ by their rounding (measured 1.7e-8); 1e-6 not derived.
constexpr double kCsvRoundTripRel = 1e-6;
/// The std of a 1200 s sine record (0.45 rad/s, 85.9 periods, printed with 6 digits) against
/// amplitude / sqrt(2): the non-integer number of periods and the printing (measured 2.6e-4);
/// 1 % not derived.
constexpr double kFiniteSineRecordStdRel = 0.01;
/// Mean wind and current loads: the same statics computed and printed by both commands (measured
/// exactly equal).
constexpr double kSameStaticsPrintedRel = 1e-9;
/// The time domain's applied mean sway wind load against the statics': E(U + u)^2 = U^2 + sigma_u^2
/// plus the record mean of u over 1400 s, "a few %" (measured 8.0 %); 15 % not derived.
constexpr double kGustMeanLoadShiftRel = 0.15;

const std::string kCase = " --hs 0.3 --tp 14 --gamma 5 --direction 189 --loading 100 --no-drift";

std::string design() { return test::source_path("designs/withnell-bay/design.json"); }

/// A CSV of `rows` samples at `dt` with the given header and a generator per cell.
std::string write_csv(const std::string& name, const std::string& header, int rows, double dt,
                      const std::function<std::string(int, int)>& cell) {
  const std::string path = "/tmp/moorspec_td_" + name + ".csv";
  std::ofstream out(path);
  out << header << "\n";
  const int cols = static_cast<int>(std::count(header.begin(), header.end(), ',')) + 1;
  for (int r = 0; r < rows; ++r) {
    out << r * dt;
    for (int c = 1; c < cols; ++c) out << "," << cell(r, c);
    out << "\n";
  }
  return path;
}

std::string sine(int r, int c) {
  std::ostringstream o;
  o << 0.1 * c * std::sin(0.45 * r * 0.5 + c);
  return o.str();
}

}  // namespace

TEST_CASE("simulate writes a series that compare reads back with the same statistics", "[timedomain][cli]") {
  const std::string csv = "/tmp/moorspec_td_roundtrip.csv";
  std::string out, err;
  REQUIRE(test::run_cli("simulate " + design() + kCase + " --duration 1200 --transient 200 --csv " + csv + " --json", &out, &err) == 0);
  const auto sim = nlohmann::json::parse(out);
  REQUIRE(sim["lines"].size() == 16);
  for (const char* key : {"mean_kN", "std_kN", "mean_max_10min_t", "std_max_10min_t", "max_3h_t", "max_3h_form"})
    CHECK(sim["lines"][0].contains(key));
  for (const char* key : {"mean", "std", "mean_max_10min", "max_3h", "unit"}) CHECK(sim["motions"]["yaw"].contains(key));
  CHECK(sim["motions"]["yaw"]["unit"] == "deg");
  REQUIRE(test::run_cli("compare " + design() + kCase + " --timeseries " + csv + " --json", &out, &err) == 0);
  const auto cmp = nlohmann::json::parse(out);
  // the record's statistics are the same computed by either command (CSV has 9 digits)
  CHECK(cmp["lines"][2]["time_domain"]["mean_max_10min_t"].get<double>() ==
        Approx(sim["lines"][2]["mean_max_10min_t"].get<double>()).epsilon(kCsvRoundTripRel));
  CHECK(cmp["motions"]["roll"]["time_domain"]["std"].get<double>() ==
        Approx(sim["motions"]["roll"]["std"].get<double>()).epsilon(kCsvRoundTripRel));
  CHECK(cmp["lines"][2]["frequency_domain"]["std"].get<double>() > 0);
  CHECK(cmp["lines"][2]["spectra"]["welch"].size() == cmp["lines"][2]["spectra"]["omega_rad_s"].size());
  std::remove(csv.c_str());
}

TEST_CASE("compare reads another tool's record through a mapping file", "[timedomain][cli]") {
  const std::string csv = write_csv("mapped", "t,X,T3", 2400, 0.5, sine);
  const std::string map = "/tmp/moorspec_td_map.json";
  std::ofstream(map) << R"({"time": {"column": "t", "unit": "s"},
    "quantities": {"surge": {"column": "X", "unit": "cm"}, "line 3": {"column": "T3", "unit": "t"}}})";
  std::string out, err;
  REQUIRE(test::run_cli("compare " + design() + kCase + " --timeseries " + csv + " --map " + map + " --json", &out, &err) == 0);
  const auto j = nlohmann::json::parse(out);
  // surge column = 0.1 * 1 * sin(...) cm: std 0.1/sqrt(2) cm = 7.07e-4 m
  CHECK(j["motions"]["surge"]["time_domain"]["std"].get<double>() == Approx(0.1 / std::sqrt(2.0) * 0.01).epsilon(kFiniteSineRecordStdRel));
  CHECK(j["lines"][0]["name"] == "line 3");
  CHECK(j["lines"][0]["time_domain"]["std_t"].get<double>() == Approx(0.2 / std::sqrt(2.0)).epsilon(kFiniteSineRecordStdRel));
}

TEST_CASE("simulate and compare: bad input exits 2 with a clear message", "[timedomain][cli]") {
  std::string out, err;
  auto compare_err = [&](const std::string& csv, const std::string& extra = "") {
    const int rc = test::run_cli("compare " + design() + kCase + " --timeseries " + csv + extra, &out, &err);
    CHECK(rc == 2);
    return err;
  };
  // missing column (the time column) and a mapping that names a missing column
  CHECK_THAT(compare_err(write_csv("notime", "t,surge_m", 2400, 0.5, sine)), Catch::Contains("time_s"));
  const std::string map = "/tmp/moorspec_td_badmap.json";
  std::ofstream(map) << R"({"time": {"column": "t", "unit": "s"}, "quantities": {"surge": {"column": "X", "unit": "m"}}})";
  CHECK_THAT(compare_err(write_csv("mapmissing", "t,Y", 2400, 0.5, sine), " --map " + map), Catch::Contains("\"X\" is missing"));
  // unit mismatch: surge in kN
  CHECK_THAT(compare_err(write_csv("unit", "time_s,surge_kN", 2400, 0.5, sine)), Catch::Contains("does not match"));
  // NaN
  CHECK_THAT(compare_err(write_csv("nan", "time_s,surge_m", 2400, 0.5, [](int r, int c) { return r == 100 ? std::string("nan") : sine(r, c); })),
             Catch::Contains("row 102"));
  // non-uniform step
  {
    const std::string path = "/tmp/moorspec_td_nonuniform.csv";
    std::ofstream o(path);
    o << "time_s,surge_m\n";
    for (int r = 0; r < 2400; ++r) o << (r < 1000 ? r * 0.5 : r * 0.5 + 0.1) << "," << sine(r, 1) << "\n";
    o.close();
    CHECK_THAT(compare_err(path), Catch::Contains("non-uniform time step"));
  }
  // too short for the 10-minute statistics
  CHECK_THAT(compare_err(write_csv("short", "time_s,surge_m", 1000, 0.5, sine)), Catch::Contains("too short"));
  // simulate: a step that cannot resolve the spectrum, a too short duration
  CHECK(test::run_cli("simulate " + design() + kCase + " --duration 1200 --output-step 5 --time-step 0.5", &out, &err) == 2);
  CHECK_THAT(err, Catch::Contains("cannot resolve"));
  CHECK(test::run_cli("simulate " + design() + kCase + " --duration 600", &out, &err) == 2);
  CHECK_THAT(err, Catch::Contains("--duration"));
  CHECK(test::run_cli("simulate " + design() + kCase + " --duration 1200 --time-step 0.3", &out, &err) == 2);
  CHECK_THAT(err, Catch::Contains("multiple"));
}

TEST_CASE("simulate takes the wind and current of response (sea-state file and options)", "[timedomain][cli][wind]") {
  // December 1 (docs/wind-current.md §6): the sea-state file's wind object, as `response` reads it
  const std::string sea = "/tmp/moorspec_td_wind_sea.json";
  std::ofstream(sea) << R"({"name": "December 1", "spectrum": "jonswap", "hs_m": 0.12, "tm01_s": 13.0, "gamma": 3.3,
    "direction_deg": 192, "wind": {"speed_m_s": 11.6, "direction_deg": 273, "height_m": 10, "spectrum": "harris"}})";
  const std::string c = " --sea " + sea + " --water-level 1.3 --loading 100 --current-speed 0.3 --current-direction 20";
  std::string out, err;
  REQUIRE(test::run_cli("response " + design() + c + " --json", &out, &err) == 0);
  const auto fd = nlohmann::json::parse(out)["environment"];
  REQUIRE(test::run_cli("simulate " + design() + c + " --duration 1200 --transient 200 --json", &out, &err) == 0);
  const auto td = nlohmann::json::parse(out)["environment"];
  CHECK(td["gust_spectrum"] == "harris");
  CHECK(td["wind"] == true);
  CHECK(td["current"] == true);
  // the statics' mean loads are response's (same options, same case)
  for (const char* mode : {"surge_kN", "sway_kN", "yaw_kNm"}) {
    CHECK(td["mean_wind_load"][mode].get<double>() == Approx(fd["mean_wind_load"][mode].get<double>()).epsilon(kSameStaticsPrintedRel));
    CHECK(td["mean_current_load"][mode].get<double>() == Approx(fd["mean_current_load"][mode].get<double>()).epsilon(kSameStaticsPrintedRel));
  }
  // what the time domain applied: the quadratic law's mean is within the gusts' effect of the
  // statics' (E (U + u)^2 = U^2 + sigma_u^2 plus the record mean of u, a few % over 1400 s)
  const double applied = td["time_domain"]["mean_wind_load"]["sway_kN"].get<double>();
  const double statics = fd["mean_wind_load"]["sway_kN"].get<double>();
  CHECK(std::abs(applied / statics - 1) < kGustMeanLoadShiftRel);
  CHECK(td["time_domain"]["gust_realisation"]["components"].get<int>() > 100);
  CHECK(td["time_domain"]["wind_relative_velocity"] == true);
  // bad input: the checks of response
  CHECK(test::run_cli("simulate " + design() + kCase + " --duration 1200 --wind-speed 10", &out, &err) == 2);
  CHECK_THAT(err, Catch::Contains("--wind-height"));
  CHECK(test::run_cli("simulate " + design() + kCase + " --duration 1200 --current-speed -1", &out, &err) == 2);
  CHECK_THAT(err, Catch::Contains("current"));
  const std::string csv = write_csv("wind", "time_s,surge_m", 2400, 0.5, sine);
  CHECK(test::run_cli("compare " + design() + kCase + " --timeseries " + csv + " --wind-speed 10 --wind-height 10 "
                      "--wind-spectrum gale", &out, &err) == 2);
  CHECK_THAT(err, Catch::Contains("--wind-spectrum"));
  std::remove(sea.c_str());
}
