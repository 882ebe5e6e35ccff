// Campaign files (issue 8): the 1996 campaign against the report's parsed tables, the 5.3.2
// reduction of raw intervals, bad input.
#include <catch2/catch.hpp>

#include <fstream>

#include "moorspec/core/json_input.hpp"
#include "moorspec/statistics/statistics.hpp"
#include "moorspec/validation/campaign.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::validation;

namespace {
std::string campaign_1996() { return test::source_path("designs/withnell-bay/campaign-1996.json"); }
std::string tables() { return test::source_path("../shared/reference/report-appendix-tables.json"); }
double t(double n) { return units::N_to_tonnef(n); }
// The campaign holds the tables' tonnes as N (x 9806.65) and t() converts back: round-off only,
// ~1e-13 t for values below 1000 t (measured 0 at 10 decimals, -s on 2026-12-18). No derivation
// of 1e-9. Bare Approx(x) below uses Catch2's default (1.2e-5 relative) on hand-computed values.
constexpr double kTonneRoundTripAbs_t = 1e-9;
}  // namespace

TEST_CASE("campaign-1996 carries every Appendix F period and Appendix G run of the reference tables") {
  const Campaign c = read_campaign(campaign_1996());
  const nlohmann::json tab = parse_json_file(tables());
  REQUIRE(c.groups.size() == 6);
  // Appendix F: every measured table is one period, every leg and statistic the same number.
  std::size_t matched = 0;
  for (const auto& m : tab["measured"]) {
    const Period* found = nullptr;
    for (const auto& p : c.periods)
      if (p.lines_source.find(m["header"]["time"].get<std::string>()) != std::string::npos &&
          p.lines_source.find(m["header"]["date"].get<std::string>()) != std::string::npos)
        found = &p;
    REQUIRE(found != nullptr);
    ++matched;
    for (int k = 1; k <= 16; ++k) {
      const auto& s = m["stats"]["mooring leg " + std::to_string(k)];
      const LineStatistics* l = found->find_line(k);
      REQUIRE(l != nullptr);
      CHECK(t(l->max_mean_N) == Approx(s["max_mean"].get<double>()).margin(kTonneRoundTripAbs_t));
      CHECK(t(l->max_std_N) == Approx(s["max_std"].get<double>()).margin(kTonneRoundTripAbs_t));
      CHECK(t(l->max_3h_N) == Approx(s["max3h"].get<double>()).margin(kTonneRoundTripAbs_t));
      CHECK(t(l->min_mean_N) == Approx(s["min_mean"].get<double>()).margin(kTonneRoundTripAbs_t));
    }
  }
  CHECK(matched == tab["measured"].size());
  // Appendix G: every run is in its period with the same 10-min mean maxima.
  std::size_t runs = 0;
  for (const auto& s : tab["simulated"]) {
    const std::string no = s["header"]["No."];
    const ReferenceRun* run = nullptr;
    for (const auto& p : c.periods)
      if (const ReferenceRun* r = p.find_run(no)) run = r;
    REQUIRE(run != nullptr);
    REQUIRE(run->lines.size() == 16);
    ++runs;
    for (int k = 1; k <= 16; ++k) {
      const double printed_t = s["stats"]["mooring leg " + std::to_string(k)]["max_mean"].get<double>();
      CHECK(t(run->lines[k - 1].max_mean_N) == Approx(printed_t).margin(kTonneRoundTripAbs_t));
    }
  }
  CHECK(runs == tab["simulated"].size());
  // Table 6.2 periods without Appendix F tables are kept (and will be reported as skipped).
  int without = 0;
  for (const auto& p : c.periods) without += p.lines.empty() ? 1 : 0;
  CHECK(without == 2);
  // The wind period is marked; wind and current are read and carried.
  bool wind_marked = false;
  for (const auto& p : c.periods)
    if (p.id == "dec01") wind_marked = p.dominant_load == "wind" && p.wind && p.wind->speed_m_s == 11.6;
  CHECK(wind_marked);
}

TEST_CASE("raw 10-minute records reduce as report 5.3.2 and round-trip through CSV") {
  // Hand-computed: 3 intervals of one line.
  std::vector<IntervalRecord> r = {{1, 1, 100e3, 90e3, 112e3}, {2, 1, 102e3, 95e3, 110e3}, {3, 1, 98e3, 85e3, 114e3}};
  const LineStatistics s = reduce_intervals(1, r, false);
  CHECK(s.avg_mean_N == Approx(100e3));
  CHECK(s.avg_std_N == Approx(2e3));
  // (max - avg) = 12, 8, 16 kN: mean 12, std 4
  CHECK(s.max_mean_N == Approx(12e3));
  CHECK(s.max_std_N == Approx(4e3));
  // (min - avg) = -10, -7, -13 kN: mean -10, std 3
  CHECK(s.min_mean_N == Approx(-10e3));
  CHECK(s.min_std_N == Approx(3e3));
  const auto sum = statistics::summarise_maxima({12e3, 8e3, 16e3}, 18);
  CHECK(s.max_3h_N == Approx(sum.expected_max_eq_6_4));
  const LineStatistics g = reduce_intervals(1, r, true);
  CHECK(g.max_3h_N == Approx(statistics::expected_max_eq_6_5(12e3, 4e3, 18)));
  // Tide case: deviations from the overall mean instead of the interval average.
  const LineStatistics tide = reduce_intervals(1, r, false, 100e3);
  CHECK(tide.max_mean_N == Approx((12e3 + 10e3 + 14e3) / 3));

  const std::string csv = "/tmp/moorspec_test_campaign_raw.csv";
  {
    std::ofstream f(csv);
    f << "interval,line,avg_kN,min_kN,max_kN\n1,1,100,90,112\n2,1,102,95,110\n3,1,98,85,114\n";
  }
  const auto back = read_interval_csv(csv);
  REQUIRE(back.size() == 3);
  CHECK(reduce_intervals(1, back, false).max_mean_N == Approx(12e3));
  {
    std::ofstream f(csv);
    f << "interval,line,avg_kN,min_kN,max_kN\n1,1,100,101,112\n";
  }
  CHECK_THROWS_AS(read_interval_csv(csv), InputError);
}

TEST_CASE("campaign bad input: inconsistent units, duplicates, missing values kept missing") {
  nlohmann::json j = parse_json_file(campaign_1996());
  j["design"] = test::source_path("designs/withnell-bay/design.json");
  {
    auto k = j;
    k["periods"][4]["lines"][0]["max_mean_kN"] = 10.0;  // both _t and _kN
    CHECK_THROWS_AS(campaign_from_json(k, "k.json"), InputError);
  }
  {
    auto k = j;
    k["periods"][4]["lines"][0].erase("max_mean_t");
    k["periods"][4]["lines"][0]["max_mean_kN"] = 10.0;  // kN in a file declaring t
    try {
      campaign_from_json(k, "k.json");
      FAIL("expected an error");
    } catch (const InputError& e) {
      CHECK(std::string(e.what()).find("inconsistent units") != std::string::npos);
    }
  }
  {
    auto k = j;
    k["periods"][4]["lines"][1]["id"] = 1;
    CHECK_THROWS_AS(campaign_from_json(k, "k.json"), InputError);
  }
  {
    auto k = j;
    k["periods"][4]["lines"][2]["max_mean_t"] = nullptr;
    const Campaign c = campaign_from_json(k, "k.json");
    CHECK_FALSE(present(c.periods[4].lines[2].max_mean_N));
  }
  {
    auto k = j;
    k["periods"][4]["waves"][0]["hs_m"] = "0.2";
    CHECK_THROWS_AS(campaign_from_json(k, "k.json"), InputError);
  }
}
