// Wind and current on the command line (issue 11): `ocimf` JSON, `response` with wind, and bad
// input (unknown height, bad tables, missing loading condition, negative areas): exit 2, one line.
#include <catch2/catch.hpp>

#include <fstream>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"

using namespace moorspec;

namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/moorspec_env_" + name;
  std::ofstream(path) << text;
  return path;
}

std::string exits_2(const std::string& args) {
  std::string out, err;
  const int status = test::run_cli(args, &out, &err);
  CHECK(status == 2);
  CHECK(err.find("moorspec:") != std::string::npos);
  CHECK(std::count(err.begin(), err.end(), '\n') == 1);
  return err;
}

const std::string kDesign = "designs/withnell-bay/design.json";

}  // namespace

TEST_CASE("ocimf: every case, criteria with sources, worst case", "[cli][environment]") {
  std::string out, err;
  const int status = test::run_cli("ocimf " + test::source_path(kDesign) + " --loading 100 --water-level 1.3 --json", &out, &err);
  REQUIRE(status == 0);
  const auto j = nlohmann::json::parse(out);
  CHECK(j["cases"].size() == 24u * 8u);  // 24 wind directions x 8 current cases
  for (const auto& c : j["criteria"]) CHECK(!c["source"].get<std::string>().empty());
  double worst = 0;
  for (const auto& c : j["cases"])
    if (c["converged"].get<bool>()) worst = std::max(worst, c["worst_line"]["utilisation_pct_wll"].get<double>());
  CHECK(j["worst_case"]["worst_line"]["utilisation_pct_wll"].get<double>() == Approx(worst));
  CHECK_THAT(j["wind_coefficients"].get<std::string>(), Catch::Contains("Isherwood"));
  CHECK_THAT(j["current_coefficients"].get<std::string>(), Catch::Contains("UFC 4-159-03"));
}

TEST_CASE("ocimf: the condition defaults to the design's pretension reference", "[cli][environment]") {
  // The product tanker's pretension reference is laden (100 %) at 0 m: without --loading the check
  // runs laden, as static and response do (it used to run at 50 % whatever the design said).
  std::string out, err;
  REQUIRE(test::run_cli("ocimf " + test::source_path("designs/product-tanker/design.json") + " --wind-step 90 --json", &out,
                        &err) == 0);
  const auto j = nlohmann::json::parse(out);
  CHECK(j["loading_pct"].get<double>() == Approx(100.0));
  CHECK(j["water_level_m"].get<double>() == Approx(0.0));
  CHECK(j["line_tending"] == "held");
  REQUIRE(test::run_cli("ocimf " + test::source_path(kDesign) + " --wind-step 90 --water-level 1.0 --tending retensioned --json",
                        &out, &err) == 0);
  const auto r = nlohmann::json::parse(out);
  CHECK(r["loading_pct"].get<double>() == Approx(50.0));  // Withnell Bay's reference
  CHECK(r["water_level_m"].get<double>() == Approx(1.0));
  CHECK(r["line_tending"] == "retensioned");
}

TEST_CASE("response with wind: wind std in the lines, mean wind load in the JSON", "[cli][environment]") {
  const std::string sea = write_temp("sea.json", R"({"hs_m": 0.12, "tm01_s": 13.0, "gamma": 3.3, "direction_deg": 192,
    "wind": {"speed_m_s": 11.6, "direction_deg": 273, "height_m": 10, "spectrum": "harris"}})");
  std::string out, err;
  REQUIRE(test::run_cli("response " + test::source_path(kDesign) + " --sea " + sea +
                            " --water-level 1.3 --loading 100 --json", &out, &err) == 0);
  const auto j = nlohmann::json::parse(out);
  CHECK(j["environment"]["wind"].get<bool>());
  CHECK(j["environment"]["mean_wind_load"]["sway_kN"].get<double>() < 0);  // blows to starboard (273 deg)
  for (const auto& l : j["lines"]) CHECK(l["std_wind_kN"].get<double>() > 0);
  // The command line overrides the file: no gusts, no wind std.
  REQUIRE(test::run_cli("response " + test::source_path(kDesign) + " --sea " + sea +
                            " --water-level 1.3 --loading 100 --wind-spectrum none --json", &out, &err) == 0);
  const auto steady = nlohmann::json::parse(out);  // named: a range-for over a temporary's member dangles
  for (const auto& l : steady["lines"]) CHECK(l["std_wind_kN"].get<double>() == 0.0);
}

TEST_CASE("bad wind and current input exits 2 with one clear line", "[cli][environment][errors]") {
  const std::string d = test::source_path(kDesign);
  CHECK_THAT(exits_2("response " + d + " --hs 0.2 --tp 12 --wind-speed 10"), Catch::Contains("unknown height"));
  const std::string no_height = write_temp("noheight.json", R"({"hs_m": 0.2, "tp_s": 12, "direction_deg": 180,
    "wind": {"speed_m_s": 10, "direction_deg": 90}})");
  CHECK_THAT(exits_2("response " + d + " --sea " + no_height), Catch::Contains("unknown height"));
  CHECK_THAT(exits_2("response " + d + " --hs 0.2 --tp 12 --wind-speed 10 --wind-height 10 --wind-spectrum kaimal"),
             Catch::Contains("--wind-spectrum"));
  CHECK_THAT(exits_2("response " + d + " --hs 0.2 --tp 12 --wind-speed 10 --wind-height 10 --wind-spectrum harris "
                     "--wind-admittance davenport"),
             Catch::Contains("--wind-admittance"));
  const std::string bad_admittance = write_temp("admittance.json", R"({"hs_m": 0.2, "tp_s": 12, "direction_deg": 180,
    "wind": {"speed_m_s": 10, "direction_deg": 90, "height_m": 10, "spectrum": "harris", "admittance": "plate"}})");
  CHECK_THAT(exits_2("response " + d + " --sea " + bad_admittance), Catch::Contains("/wind/admittance"));
  // The time domain has one coherent gust record: an admittance is refused, not ignored.
  CHECK_THAT(exits_2("simulate " + d + " --hs 0.2 --tp 12 --duration 1200 --wind-speed 10 --wind-height 10 "
                     "--wind-spectrum harris --wind-admittance vickery"),
             Catch::Contains("no aerodynamic admittance"));
  const std::string gap = write_temp("gap.csv", "# medium: wind\n# source: test\nloading,angle_deg,surge,sway,yaw\n"
                                                "laden,0,1,0,0\nladen,90,0,1,0\nladen,180,-1,0,0\n");
  CHECK_THAT(exits_2("ocimf " + d + " --loading 100 --wind-coefficients " + gap), Catch::Contains("gap in angle"));
  std::string laden = "# medium: current\n# source: test\nloading,angle_deg,surge,sway,yaw\n";
  for (int a = 0; a <= 180; a += 30)
    laden += "laden," + std::to_string(a) + "," + std::to_string(a < 90 ? 0.05 : -0.05) + "," +
             (a == 0 || a == 180 ? "0" : "0.8") + ",0\n";
  const std::string laden_only = write_temp("laden.csv", laden);
  CHECK_THAT(exits_2("ocimf " + d + " --loading 50 --current-coefficients " + laden_only),
             Catch::Contains("ballast loading condition are missing"));
  // A wind table where a current table is needed.
  CHECK_THAT(exits_2("ocimf " + d + " --loading 100 --current-coefficients " + gap), Catch::Contains("current coefficients are needed"));
  // Negative windage area in the design.
  std::ifstream in(d);
  nlohmann::json design = nlohmann::json::parse(in);
  design["ship"]["laden"]["lateral_windage_m2"] = -10;
  const std::string bad_design = write_temp("design.json", design.dump());
  CHECK_THAT(exits_2("ocimf " + bad_design + " --loading 100"), Catch::Contains("lateral_windage_m2"));
}
