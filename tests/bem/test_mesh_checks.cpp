// Mesh checks: every bad-input case is detected and named; good meshes pass.
#include <catch2/catch.hpp>
#include <cmath>

#include "moorspec/bem/gdf.hpp"
#include "moorspec/bem/hull_generator.hpp"
#include "moorspec/bem/mesh_checks.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::bem;

namespace {
// The MSS tanker's warp stays below MeshCheckOptions::warp_ratio_warning = 0.05 (mesh_checks.hpp);
// measured 0.047 (-s on 2026-12-18), 5 % inside.
constexpr double kTankerWarpRatioMax = 0.05;
// Closed-form warp ratios and wavelengths: round-off only (dispersion Newton stops at 4 eps);
// measured 0 to 10 decimals. No derivation of 1e-9 and 1e-12.
constexpr double kWarpRatioRoundOffRelTol = 1e-9;
constexpr double kWavelengthRoundOffRelTol = 1e-12;
// Deep-water wavelength at 5 s, g T^2 / (2 pi) = 39.03 m, rounded down: finite depth must shorten it
// (measured 38.6 m at 16 m).
constexpr double kDeepWaterWavelengthAt5s_m = 39.0;
const MeshIssue* find_issue(const MeshCheckReport& r, const std::string& code) {
  for (const MeshIssue& i : r.issues)
    if (i.code == code) return &i;
  return nullptr;
}
std::string codes(const MeshCheckReport& r) {
  std::string s;
  for (const MeshIssue& i : r.issues) s += i.code + "; ";
  return s;
}
void reverse(Panel& p) {
  std::swap(p.vertices[1], p.vertices[3]);
  update_panel_geometry(p);
}
}  // namespace

TEST_CASE("good meshes pass: box, cylinder, hemisphere, the HAMS cylinder, the MSS tanker") {
  for (const Mesh& m : {make_box_mesh(20, 8, 3, 10, 4, 3, true), make_box_mesh(20, 8, 3, 10, 4, 3, false),
                        make_vertical_cylinder_mesh(1, 0.5, 32, 4, 4, false), make_sphere_mesh(5, 0, 8, 32, true, true),
                        read_hams_pnl(test::shared_data("hydro/hams_cylinder_h10/Input/HullMesh.pnl"))}) {
    const MeshCheckReport r = check_mesh(m);
    INFO(m.name << ": " << codes(r));
    CHECK(r.issues.empty());
    CHECK(r.open_edges_hole == 0);
    CHECK(r.open_edges_waterline > 0);
  }
  // The tanker mesh joins blocks with T-junctions (accepted) and a few millimetre slivers (warned).
  const Mesh tanker = read_gdf(test::shared_data("hydro/mss_tanker_wamit_deep/tanker.gdf"));
  MeshCheckOptions o;
  o.water_depth_m = 16.0;
  const MeshCheckReport r = check_mesh(tanker, o);
  INFO(codes(r));
  CHECK_FALSE(r.has_errors());
  CHECK(r.open_edges_symmetry > 0);
  const MeshIssue* sliver = find_issue(r, "sliver_gap");
  REQUIRE(sliver);
  CHECK(sliver->severity == MeshIssueSeverity::warning);
  CHECK(r.max_warp_ratio < kTankerWarpRatioMax);
}

TEST_CASE("inward normals: all panels reversed") {
  Mesh box = make_box_mesh(20, 8, 3, 10, 4, 3, true);
  for (Panel& p : box.panels) reverse(p);
  const MeshCheckReport r = check_mesh(box);
  const MeshIssue* i = find_issue(r, "inward_normals");
  REQUIRE(i);
  CHECK(r.signed_volume_m3 == Approx(-20 * 8 * 3));
  CHECK_THROWS_WITH(require_valid_mesh(box, "box.gdf"), Catch::Contains("box.gdf") && Catch::Contains("inward_normals"));
}

TEST_CASE("mixed orientation: one reversed panel is named") {
  Mesh box = make_box_mesh(20, 8, 3, 10, 4, 3, false);
  reverse(box.panels[7]);
  const MeshCheckReport r = check_mesh(box);
  const MeshIssue* i = find_issue(r, "mixed_orientation");
  REQUIRE(i);
  CHECK(i->panel_index == 7u);
  CHECK(i->panel_count == 1);
  CHECK_THAT(i->message, Catch::Contains("panel 8"));
  CHECK(find_issue(r, "hole") == nullptr);
}

TEST_CASE("hole: a missing bottom panel; the same open edge on y = 0 is fine only with symmetry") {
  Mesh box = make_box_mesh(20, 8, 3, 10, 4, 3, false);
  box.panels.erase(box.panels.begin() + 5);  // a bottom panel away from the edges
  const MeshCheckReport r = check_mesh(box);
  const MeshIssue* i = find_issue(r, "hole");
  REQUIRE(i);
  CHECK(i->panel_count == 4);  // the four edges around the missing panel
  CHECK(r.open_edges_hole == 4);
  CHECK_THROWS_WITH(require_valid_mesh(box, "holey.gdf"), Catch::Contains("holey.gdf") && Catch::Contains("hole"));

  // A half box declared as full (symmetric_y false): its y = 0 boundary is a hole.
  Mesh half = make_box_mesh(20, 8, 3, 10, 4, 3, true);
  half.symmetric_y = false;
  CHECK(find_issue(check_mesh(half), "hole") != nullptr);
}

TEST_CASE("panel above the waterline") {
  Mesh box = make_box_mesh(20, 8, 3, 10, 4, 3, true);
  box.panels[3].vertices[2].z() = 0.4;
  const MeshCheckReport r = check_mesh(box);
  const MeshIssue* i = find_issue(r, "above_waterline");
  REQUIRE(i);
  CHECK(i->panel_index == 3u);
  CHECK_THAT(i->message, Catch::Contains("panel 4") && Catch::Contains("z = 0.4"));
}

TEST_CASE("degenerate panels: zero area, collapsed vertices; warped quads") {
  Mesh box = make_box_mesh(20, 8, 3, 10, 4, 3, true);
  Panel sliver;
  sliver.vertices = {Vec3(0, -1, -3), Vec3(1, -1, -3), Vec3(2, -1, -3), Vec3(2, -1, -3)};  // collinear
  update_panel_geometry(sliver);
  box.panels.push_back(sliver);
  const MeshCheckReport r = check_mesh(box);
  const MeshIssue* i = find_issue(r, "degenerate_panel");
  REQUIRE(i);
  CHECK(i->panel_index == box.panels.size() - 1);

  Mesh point_panel = make_box_mesh(20, 8, 3, 10, 4, 3, true);
  for (Vec3& v : point_panel.panels[0].vertices) v = point_panel.panels[0].vertices[0];
  CHECK(find_issue(check_mesh(point_panel), "degenerate_panel") != nullptr);

  // Strong warp: the vertices of a 4 x 4 m bottom panel alternately 1 m above and below its
  // plane: the mean plane stays horizontal, warp 1 m, ratio 1 / (half-diagonal 2.83 m) = 0.354.
  auto warp_first_panel = [](double w) {
    Mesh m = make_box_mesh(20, 8, 5, 5, 2, 3, true);
    for (int k = 0; k < 4; ++k) m.panels[0].vertices[k].z() += (k % 2 == 0 ? w : -w);
    return m;
  };
  const MeshCheckReport rw = check_mesh(warp_first_panel(1.0));
  const MeshIssue* w = find_issue(rw, "warped_panel");
  REQUIRE(w);
  CHECK(w->severity == MeshIssueSeverity::error);
  CHECK(w->panel_index == 0u);
  CHECK(rw.max_warp_ratio == Approx(1.0 / std::sqrt(8.0)).epsilon(kWarpRatioRoundOffRelTol));
  // A mild warp (0.2 m: ratio 0.071) is only a warning.
  const MeshCheckReport rm = check_mesh(warp_first_panel(0.2));
  const MeshIssue* wm = find_issue(rm, "warped_panel");
  REQUIRE(wm);
  CHECK(wm->severity == MeshIssueSeverity::warning);
  CHECK(rm.max_warp_ratio == Approx(0.2 / std::sqrt(8.0)).epsilon(kWarpRatioRoundOffRelTol));
}

TEST_CASE("draft deeper than the water") {
  const Mesh box = make_box_mesh(20, 8, 12, 10, 4, 6, true);
  MeshCheckOptions o;
  o.water_depth_m = 10.0;
  const MeshCheckReport r = check_mesh(box, o);
  const MeshIssue* i = find_issue(r, "deeper_than_water");
  REQUIRE(i);
  CHECK_THAT(i->message, Catch::Contains("z = -12") && Catch::Contains("z = -10"));
  o.water_depth_m = 12.5;
  CHECK(find_issue(check_mesh(box, o), "deeper_than_water") == nullptr);
  o.water_depth_m = -1.0;
  CHECK_THROWS_AS(check_mesh(box, o), InputError);
}

TEST_CASE("coarse panels for the shortest wave: warning with panels per wavelength") {
  // Deep water, T = 5 s: lambda = g T^2 / (2 pi) = 39.0 m. 10 m panels give 3.9 per wavelength.
  const Mesh coarse = make_box_mesh(100, 20, 10, 10, 2, 1, true);
  MeshCheckOptions o;
  o.min_wave_period_s = 5.0;
  const MeshCheckReport r = check_mesh(coarse, o);
  REQUIRE(r.shortest_wavelength_m);
  const double deep_wavelength_m = units::gravity_m_s2 * 25.0 / (2 * units::pi);
  CHECK(*r.shortest_wavelength_m == Approx(deep_wavelength_m).epsilon(kWavelengthRoundOffRelTol));
  const MeshIssue* i = find_issue(r, "coarse_panels");
  REQUIRE(i);
  CHECK(i->severity == MeshIssueSeverity::warning);
  CHECK(*r.panels_per_wavelength == Approx(*r.shortest_wavelength_m / 10.0));
  CHECK_FALSE(r.has_errors());
  // Finite depth shortens the wave: lambda(5 s, 16 m) from omega^2 = g k tanh(k h).
  o.water_depth_m = 16.0;
  const double lambda = wavelength_m(5.0, 16.0);
  const double k = 2 * units::pi / lambda, omega = 2 * units::pi / 5.0;
  CHECK(units::gravity_m_s2 * k * std::tanh(k * 16.0) == Approx(omega * omega).epsilon(kWavelengthRoundOffRelTol));
  CHECK(lambda < kDeepWaterWavelengthAt5s_m);
  // Fine enough: 2 m panels.
  o.water_depth_m.reset();
  CHECK(find_issue(check_mesh(make_box_mesh(100, 20, 10, 50, 10, 5, true), o), "coarse_panels") == nullptr);
}
