// The case layer through the CLI: studies keep failed cases, a database must match the ship, the
// hydro search path, the condition defaults and statements, one shape per key.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "run_cli.hpp"
#include "small_design.hpp"

using moorspec::test::run_cli;
using moorspec::test::source_path;

namespace {

std::string write_small_design(const std::string& name, const nlohmann::json& j) {
  const std::string path = "/tmp/moorspec_case_" + name + "_" + std::to_string(getpid()) + ".json";
  std::ofstream(path) << j.dump(1);
  return path;
}

bool any_contains(const nlohmann::json& list, const std::string& part) {
  for (const auto& w : list)
    if (w.get<std::string>().find(part) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("tide with one impossible level prints the good rows and the failure, exit 0", "[cli][tide]") {
  const std::string design = source_path("designs/withnell-bay/design.json");
  // Bottom -16.5 m, 50 % draft ~10 m: at -8 m the water is 8.5 m deep, the ship cannot float there.
  std::string out, err;
  REQUIRE(run_cli("tide " + design + " --levels=-0.52,-8,0.45 --loadings 50 --json", &out, &err) == 0);
  const auto j = nlohmann::json::parse(out);
  REQUIRE(j["table"].size() == 3);
  CHECK(j["failed_cases"] == 1);
  CHECK(j["table"][0]["delta_tension_t"].size() == 16);
  CHECK(j["table"][2]["delta_tension_t"].size() == 16);
  REQUIRE(j["table"][1].contains("failure"));
  CHECK(j["table"][1]["failure"]["code"] == "bad_input");
  CHECK(j["table"][1]["water_level_m"].get<double>() == Approx(-8.0));

  REQUIRE(run_cli("tide " + design + " --levels=-0.52,-8,0.45 --loadings 50", &out, &err) == 0);
  CHECK(out.find("FAILED (bad_input)") != std::string::npos);
  CHECK(out.find("1 of 3 cases failed") != std::string::npos);
  // A study without a single good case is an error (exit 2), not an empty table.
  REQUIRE(run_cli("tide " + design + " --levels=-8,-9 --loadings 50", &out, &err) == 2);
  CHECK(err.find("every case of the tide study failed") != std::string::npos);
}

TEST_CASE("a hydro database of another ship is refused, forced with a warning, or replaced by the estimate", "[cli][hydro]") {
  // The small test ship (40,000-60,000 t, 7.5-10.5 m) against the LNG carrier's hydro/ (MOORSPEC_HYDRO).
  const std::string design = write_small_design("mismatch", moorspec::test::small_design_json());
  std::string out, err;
  REQUIRE(run_cli("static " + design + " --json", &out, &err) == 2);
  CHECK(err.find("database") != std::string::npos);
  CHECK(err.find("another ship") != std::string::npos);

  REQUIRE(run_cli("static " + design + " --json --force-hydro", &out, &err) == 0);
  auto j = nlohmann::json::parse(out);
  bool mismatch = false;
  for (const auto& d : j["diagnostics"]) mismatch |= d["code"] == "database_mismatch";
  CHECK(mismatch);
  CHECK(j["added_mass_source"].get<std::string>().find("hydro database") == 0);

  REQUIRE(run_cli("static " + design + " --json --hydro none", &out, &err) == 0);
  j = nlohmann::json::parse(out);
  CHECK(j["added_mass_source"] == "design estimate (added_mass_factors)");
  CHECK(j["hydro"].is_null());
  std::remove(design.c_str());
}

TEST_CASE("conditions default to the design's pretension reference and every output states them", "[cli][case]") {
  const std::string design = source_path("designs/withnell-bay/design.json");
  std::string out, err;
  REQUIRE(run_cli("static " + design + " --json", &out, &err) == 0);
  auto j = nlohmann::json::parse(out);
  CHECK(j["loading_pct"].get<double>() == Approx(50.0));   // design.json pretension_reference
  CHECK(j["water_level_m"].get<double>() == Approx(0.0));
  CHECK(j["water_depth_m"].get<double>() == Approx(16.5));
  CHECK(j["hydro_found_by"] == "MOORSPEC_HYDRO");
  REQUIRE(run_cli("static " + design, &out, &err) == 0);
  for (const char* part : {"loading 50 %", "draft ", "water level 0.00 m", "depth 16.50 m", "added mass: hydro database"})
    CHECK(out.find(part) != std::string::npos);
  REQUIRE(run_cli("response " + design + " --hs 0.3 --tp 14 --direction 189", &out, &err) == 0);
  for (const char* part : {"loading 50 %", "water level 0.00 m", "depth 16.50 m"}) CHECK(out.find(part) != std::string::npos);
}

TEST_CASE("lines held at the reference lengths or re-tensioned at the condition (--tending)", "[cli][case]") {
  // Withnell Bay: pretension targets at AHD 0 m, 50 %. At +1.5 m, laden, held lines carry other
  // tensions; re-tensioned lines carry their targets again (the inverse problem converges to 1 N).
  constexpr double kPretensionSolverTol_t = 2.0e-4;  // 1 N of the inverse problem, twice, in t
  const std::string design = source_path("designs/withnell-bay/design.json");
  const nlohmann::json d = nlohmann::json::parse(std::ifstream(design));
  std::string out, err;
  REQUIRE(run_cli("static " + design + " --water-level 1.5 --loading 100 --json", &out, &err) == 0);
  const auto held = nlohmann::json::parse(out);
  REQUIRE(run_cli("static " + design + " --water-level 1.5 --loading 100 --tending retensioned --json", &out, &err) == 0);
  const auto retensioned = nlohmann::json::parse(out);
  CHECK(held["line_tending"] == "held");
  CHECK(held["pretension_reference"]["water_level_m"].get<double>() == Approx(0.0));
  CHECK(retensioned["line_tending"] == "retensioned");
  CHECK(retensioned["pretension_reference"]["water_level_m"].get<double>() == Approx(1.5));
  CHECK(retensioned["pretension_reference"]["loading_pct"].get<double>() == Approx(100.0));
  REQUIRE(held["lines"].size() == d["lines"].size());
  double worst_held = 0, worst_retensioned = 0;
  for (std::size_t i = 0; i < d["lines"].size(); ++i) {
    const double target = d["lines"][i]["pretension_t"].get<double>();
    worst_held = std::max(worst_held, std::abs(held["lines"][i]["tension_t"].get<double>() - target));
    worst_retensioned = std::max(worst_retensioned, std::abs(retensioned["lines"][i]["tension_t"].get<double>() - target));
  }
  CHECK(worst_retensioned < kPretensionSolverTol_t);
  CHECK(worst_held > 1.0);  // the tide and the draft change move the tensions by tonnes
  // The text output says which.
  REQUIRE(run_cli("static " + design + " --water-level 1.5 --tending retensioned", &out, &err) == 0);
  CHECK(out.find("lines re-tensioned to their pretensions at this condition") != std::string::npos);
  REQUIRE(run_cli("response " + design + " --hs 0.3 --tp 14 --direction 189 --water-level 1.5", &out, &err) == 0);
  CHECK(out.find("lines held at their lengths of the pretension reference (loading 50 %, water level 0.00 m)") !=
        std::string::npos);
  // A bad value names the option.
  REQUIRE(run_cli("static " + design + " --tending sometimes", &out, &err) == 2);
  CHECK(err.find("--tending") != std::string::npos);
}

TEST_CASE("without any database found, static falls back to the estimate and response refuses", "[cli][hydro]") {
  // The Withnell Bay design without its "hydro" field (and so without a database of its own).
  nlohmann::json withnell = nlohmann::json::parse(moorspec::test::slurp(source_path("designs/withnell-bay/design.json")));
  withnell.erase("hydro");
  const std::string design = write_small_design("nohydro_design", withnell);
  const std::string cli = moorspec::test::cli_path();
  // An empty MOORSPEC_HYDRO means "not set": nothing in the design file, nothing installed beside build/.
  const std::string env = "env MOORSPEC_HYDRO= ";
  std::string out;
  const std::string file = "/tmp/moorspec_case_nohydro_" + std::to_string(getpid());
  int rc = std::system((env + cli + " static " + design + " --json >" + file + " 2>&1").c_str());
  REQUIRE(WEXITSTATUS(rc) == 0);
  auto j = nlohmann::json::parse(moorspec::test::slurp(file));
  CHECK(j["added_mass_source"] == "design estimate (added_mass_factors)");
  bool no_database = false;
  for (const auto& d : j["diagnostics"]) no_database |= d["code"] == "no_database";
  CHECK(no_database);
  rc = std::system((env + cli + " response " + design + " --hs 0.3 --tp 14 >" + file + " 2>&1").c_str());
  CHECK(WEXITSTATUS(rc) == 2);
  CHECK(moorspec::test::slurp(file).find("no hydro database found") != std::string::npos);
  std::remove(file.c_str());
  std::remove(design.c_str());
}
