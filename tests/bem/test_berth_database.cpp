// hydro build: the databases a berth needs, from the design (drafts, mass models, roll damping, sea
// bed) and the tide range; recommended shortest period from the mesh; built into one directory that
// static and response choose from; failures kept per database.
#include <catch2/catch.hpp>

#include <filesystem>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "moorspec/bem/berth_database.hpp"
#include "moorspec/waves/dispersion.hpp"
#include "run_cli.hpp"
#include "test_paths.hpp"

using namespace moorspec;

namespace {

const std::string kTankerDesign = "designs/product-tanker/design.json";
const std::string kTankerHull = "designs/product-tanker/hull.json";
// Depths are rounded to 0.1 m (berth_database.cpp): a step of at most 1.5 m may print 0.05 m
// wider (half the rounding unit; measured spacing 1.2 m).
constexpr double kDepthRoundingAbs_m = 0.05;

}  // namespace

TEST_CASE("berth database spec takes drafts, mass models, roll damping and depths from the design", "[bem][hydro-build]") {
  const Design d = load_design(test::source_path(kTankerDesign));
  bem::BerthDatabaseRequest req;
  req.hull_file = test::source_path(kTankerHull);
  req.loadings_pct = {100.0, 0.0, 50.0};
  req.water_levels_m = {-1.2, 2.4};  // depths 13.3 .. 16.9 m over the -14.5 m sea bed
  const bem::DefaultDatabaseSpec s = bem::berth_database_spec(d, req, 4.0);
  REQUIRE(s.conditions.size() == 3);
  // Sorted by loading; each the design's own condition at that loading.
  for (std::size_t i = 0; i < 3; ++i) {
    const LoadingCondition c = d.ship.at_loading(50.0 * i);
    CHECK(s.conditions[i].draft_m == c.draft_m);
    CHECK(s.conditions[i].kg_m == c.kg_m);
    CHECK(s.conditions[i].kxx_m == c.kxx_m);
    CHECK(s.conditions[i].kzz_m == c.kzz_m);
  }
  CHECK(s.roll_damping_Nms_rad == Approx(4.0e8));
  // Depths span the tide, endpoints included, no gap wider than 1.5 m.
  REQUIRE(s.water_depths_m.size() >= 2);
  CHECK(s.water_depths_m.front() == Approx(13.3));
  CHECK(s.water_depths_m.back() == Approx(16.9));
  for (std::size_t i = 1; i < s.water_depths_m.size(); ++i)
    CHECK(s.water_depths_m[i] - s.water_depths_m[i - 1] <= 1.5 + kDepthRoundingAbs_m);
  // Shortest period: 6 panels of 4 m per wavelength at the shallowest depth.
  CHECK(s.periods_s.front() == bem::recommended_shortest_period_s(4.0, 13.3, 6.0));
  CHECK(s.periods_s.back() == 150.0);
  CHECK(s.headings_deg.size() == 19);
}

TEST_CASE("recommended shortest period resolves the wavelength with the requested panels", "[bem][hydro-build]") {
  for (const double panel : {2.0, 4.0, 6.15, 15.0})
    for (const double depth : {10.0, 16.5, 40.0}) {
      const double t = bem::recommended_shortest_period_s(panel, depth, 6.0);
      INFO("panel " << panel << " m, depth " << depth << " m: T " << t << " s");
      CHECK(waves::wave_length_m(t, depth) >= 6.0 * panel);
      CHECK(waves::wave_length_m(t - 0.5, depth) < 6.0 * panel);  // rounded up to 0.5 s, not more
    }
}

TEST_CASE("berth database request: bad input names the field and the rule", "[bem][hydro-build][bad-input]") {
  const Design d = load_design(test::source_path(kTankerDesign));
  bem::BerthDatabaseRequest req;
  req.hull_file = test::source_path(kTankerHull);
  std::string why;
  req.loadings_pct = {120.0};
  CHECK_FALSE(req.is_valid(&why));
  CHECK(why.find("loadings_pct") != std::string::npos);
  req.loadings_pct = {0.0};
  req.max_depth_step_m = 0.0;
  CHECK_FALSE(req.is_valid(&why));
  CHECK(why.find("max_depth_step_m") != std::string::npos);
  req.max_depth_step_m = 1.5;
  req.headings_step_deg = 7.0;
  CHECK_FALSE(req.is_valid(&why));
  CHECK(why.find("headings_step_deg") != std::string::npos);
  req.headings_step_deg = 10.0;
  req.water_levels_m = {-15.0};  // below the -14.5 m sea bed
  CHECK_THROWS_WITH(bem::berth_database_spec(d, req, 4.0), Catch::Contains("sea bed"));
  req.water_levels_m = {-5.0};   // 9.5 m of water: ballast 6.5 m floats, laden 11 m is aground
  req.loadings_pct = {0.0, 100.0};
  CHECK_THROWS_WITH(bem::berth_database_spec(d, req, 4.0), Catch::Contains("aground"));
}

TEST_CASE("hydro build end to end on a coarse mesh: static and response choose from the directory", "[bem][hydro-build][cli]") {
  const std::string dir = (std::filesystem::temp_directory_path() / ("moorspec_test_hydro_build_" + std::to_string(getpid()))).string();
  std::filesystem::remove_all(dir);
  std::string out, err;
  // 16 x 6 panels (largest ~15 m): a test resolution; 5 s shortest period by hand.
  const std::string args = "hydro build " + test::source_path(kTankerDesign) + " --hull " +
                           test::source_path(kTankerHull) +
                           " --loadings 100 --levels=-0.5,0.5 --panels-length 16 --panels-girth 6 --shortest-period 5"
                           " --out-dir " + dir + " --quiet --json";
  REQUIRE(test::run_cli(args, &out, &err) == 0);
  const nlohmann::json manifest = nlohmann::json::parse(out);
  REQUIRE(manifest["databases"].size() == 2);
  for (const auto& e : manifest["databases"]) CHECK_FALSE(e.contains("failure"));
  CHECK(std::filesystem::exists(dir + "/manifest.json"));
  CHECK(std::filesystem::exists(dir + "/load100-t11.00-h14.0.8"));
  // static picks the database from the directory for the natural periods.
  REQUIRE(test::run_cli("static " + test::source_path(kTankerDesign) + " --hydro " + dir +
                            " --loading 100 --water-level 0 --json",
                        &out, &err) == 0);
  const nlohmann::json st = nlohmann::json::parse(out);
  CHECK(st.dump().find("load100-t11.00") != std::string::npos);
  // response runs a swell on it.
  REQUIRE(test::run_cli("response " + test::source_path(kTankerDesign) + " --hydro " + dir +
                            " --hs 0.8 --tp 13 --direction 160 --loading 100 --water-level 0 --json",
                        &out, &err) == 0);
  const nlohmann::json r = nlohmann::json::parse(out);
  CHECK(r.dump().find("load100-t11.00") != std::string::npos);
  std::filesystem::remove_all(dir);
}
