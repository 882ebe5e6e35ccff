// CLI: `moorspec hull mesh` and `moorspec mesh check` (needs the moorspec target built).
#include <catch2/catch.hpp>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "moorspec/bem/gdf.hpp"
#include "moorspec/bem/mesh_hydrostatics.hpp"
#include "run_cli.hpp"

using namespace moorspec;

namespace {
// Report Table 6.1 (S125): volume 103,858 m^3 and GM 3.09 m against the generated hull's fit
// (measured 0.08 % and 0.008 m off); GM is printed to 0.01 m, the margin is two units. No
// derivation of 0.2 %.
constexpr double kTable61VolumeRel = 2e-3;
constexpr double kTable61GmAbs_m = 0.02;
// The written .gdf read back (vertex digits of the file; measured 8.4e-12).
constexpr double kGdfRoundTripVolumeRel = 1e-6;
// mesh check's volume_z (centroid rule) against the exact flat-panel integral: z n_z is linear on a
// flat panel, where the centroid rule is exact (measured 2.7e-14). No derivation of 1e-3.
constexpr double kCentroidRuleRel = 1e-3;
}  // namespace

TEST_CASE("hull mesh writes a .gdf whose hydrostatics match the printed ones") {
  const std::string out = "/tmp/moorspec_test_hull_s125.gdf";
  std::string stdout_text, stderr_text;
  const int rc = test::run_cli("hull mesh --hull " + test::source_path("designs/withnell-bay/hull-s125.json") +
                                   " --draft 11.3 --panels-length 80 --panels-girth 24 --kg 18.94 --depth 16"
                                   " --min-period 5 --out " + out + " --json",
                               &stdout_text, &stderr_text);
  INFO(stderr_text);
  REQUIRE(rc == 0);
  const nlohmann::json j = nlohmann::json::parse(stdout_text);
  CHECK(j["fit"]["converged"].get<bool>());
  CHECK(j["hydrostatics"]["volume_m3"].get<double>() == Approx(103858.0).epsilon(kTable61VolumeRel));
  CHECK(j["hydrostatics"]["gm_transverse_m"].get<double>() == Approx(3.09).margin(kTable61GmAbs_m));
  CHECK(j["mesh"]["errors"].get<int>() == 0);
  CHECK(j["mesh"]["panels_per_wavelength"].get<double>() > 0.0);

  // Read the file back: an independent path from disk to hydrostatics.
  const bem::Mesh mesh = bem::read_gdf(out);
  CHECK(mesh.symmetric_y);
  CHECK(mesh.size() == j["mesh"]["panels"].get<std::size_t>());
  const auto h = bem::compute_mesh_hydrostatics(mesh, {bem::PanelQuadrature::exact_flat});
  CHECK(h.volume_m3 == Approx(j["hydrostatics"]["volume_m3"].get<double>()).epsilon(kGdfRoundTripVolumeRel));

  // mesh check on the written file: clean, exit 0, one JSON object.
  REQUIRE(test::run_cli("mesh check " + out + " --depth 16 --min-period 5 --json", &stdout_text, &stderr_text) == 0);
  const nlohmann::json c = nlohmann::json::parse(stdout_text);
  CHECK(c["ok"].get<bool>());
  CHECK(c["hydrostatics"]["volume_z_m3"].get<double>() == Approx(h.volume_z_m3).epsilon(kCentroidRuleRel));
  std::remove(out.c_str());
}

TEST_CASE("mesh check exits 2 with one line naming the file and panel for bad meshes") {
  std::string out, err;
  const std::string tanker = test::shared_data("hydro/mss_tanker_wamit_deep/tanker.gdf");
  CHECK(test::run_cli("mesh check " + tanker, &out, &err) == 0);
  CHECK_THAT(out, Catch::Contains("92314"));  // VOLZ
  CHECK(test::run_cli("mesh check " + tanker + " --depth 9", &out, &err) == 2);
  CHECK_THAT(err, Catch::Contains("tanker.gdf") && Catch::Contains("deeper_than_water") && Catch::Contains("panel "));

  // A box with one panel reversed (written by hand: 5 faces of a 2 x 2 x 1 box, bottom reversed).
  const std::string bad = "/tmp/moorspec_test_bad_box.gdf";
  {
    std::FILE* f = std::fopen(bad.c_str(), "w");
    std::fputs("box with a reversed bottom\n1 9.80665\n0 0\n5\n"
               "-1 -1 -1  1 -1 -1  1 1 -1  -1 1 -1\n"          // bottom, normal +z: inward
               "-1 -1 -1  1 -1 -1  1 -1 0  -1 -1 0\n"          // y = -1, normal -y
               "-1 1 -1  -1 1 0  1 1 0  1 1 -1\n"              // y = +1, normal +y
               "1 -1 -1  1 1 -1  1 1 0  1 -1 0\n"              // x = +1, normal +x
               "-1 -1 -1  -1 -1 0  -1 1 0  -1 1 -1\n", f);     // x = -1, normal -x
    std::fclose(f);
  }
  CHECK(test::run_cli("mesh check " + bad + " --json", &out, &err) == 2);
  const nlohmann::json c = nlohmann::json::parse(out);
  CHECK_FALSE(c["ok"].get<bool>());
  CHECK_THAT(err, Catch::Contains("moorspec_test_bad_box.gdf") && Catch::Contains("mixed_orientation") &&
                      Catch::Contains("panel 1"));
  std::remove(bad.c_str());

  CHECK(test::run_cli("mesh check /nonexistent/mesh.gdf", &out, &err) == 2);
  CHECK(test::run_cli("hull mesh --hull " + test::source_path("designs/withnell-bay/hull-s125.json") +
                          " --draft 40 --out /tmp/x.gdf",
                      &out, &err) == 2);
  CHECK_THAT(err, Catch::Contains("--draft"));
}
