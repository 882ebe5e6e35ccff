// .gdf / .pnl reading and writing, and the panel geometry of Mesh::update_geometry.
#include <catch2/catch.hpp>
#include <cmath>

#include "moorspec/bem/gdf.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::bem;

namespace {
// Bare Approx(x) and Eigen isApprox use the libraries' defaults (Catch2 1.2e-5 relative, Eigen 1e-12):
// exact geometry, round-off only; left as they are.

// A flat quad has zero warp up to round-off of the cross products of O(1) edges.
constexpr double kFlatWarpRoundOffAbs_m = 1e-15;
// tanker.gdf volume vs WAMIT's VOLZ (same centroid rule, printed to 0.1 m^3): measured 7.1e-7
// relative; 2e-3 has no derivation.
constexpr double kWamitVolzRelTol = 2e-3;
// format_gdf writes vertices with 10 significant digits (gdf.cpp): coordinates <= 130 m round to
// <= 1.3e-7 m (measured 0 at 10 decimals), and the volume to ~1e-10 relative.
constexpr double kGdfRoundTripVertexAbs_m = 1e-6;
constexpr double kGdfRoundTripVolumeRelTol = 1e-9;
// HAMS cylinder: the polygonal section misses part of pi R^2 T; measured 0.37 %, no derivation of 1 %.
constexpr double kCylinderPolygonVolumeRelTol = 0.01;
// HAMS half hull vs tanker.gdf, the same hull: measured 0 difference (10 decimals); 1e-3 no derivation.
constexpr double kSameHullVolumeRelTol = 1e-3;

// Divergence-theorem volume V = sum z n_z A (exact for flat panels: z is linear on the panel and
// the waterplane lid z = 0 contributes nothing). Doubled for a y-symmetric half.
double volume_z(const Mesh& mesh) {
  double v = 0.0;
  for (const Panel& p : mesh.panels) v += p.centroid.z() * p.normal.z() * p.area_m2;
  return mesh.symmetric_y ? 2.0 * v : v;
}

std::string expect_input_error(const std::string& text, const std::string& name = "bad.gdf") {
  try {
    parse_gdf(text, name);
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("no InputError for " << name);
  return "";
}
}  // namespace

TEST_CASE("update_geometry: flat quad, triangle and warped quad") {
  Panel quad;
  quad.vertices = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 1, 0), Vec3(0, 1, 0)};
  update_panel_geometry(quad);
  CHECK(quad.area_m2 == Approx(2.0));
  CHECK(quad.normal.isApprox(Vec3(0, 0, 1)));
  CHECK(quad.centroid.isApprox(Vec3(1, 0.5, 0)));
  CHECK(quad.warp_m == Approx(0.0).margin(kFlatWarpRoundOffAbs_m));

  // Trapezoid: area centroid differs from the vertex mean (x_c = (b^2+bc+c^2)/(3(b+c)) style).
  Panel trapezoid;
  trapezoid.vertices = {Vec3(0, 0, 0), Vec3(3, 0, 0), Vec3(2, 1, 0), Vec3(1, 1, 0)};
  update_panel_geometry(trapezoid);
  CHECK(trapezoid.area_m2 == Approx(2.0));
  // Centroid height of a trapezoid with parallel sides a (at y=0) and b (at y=1): (a + 2b)/(3(a+b)).
  CHECK(trapezoid.centroid.y() == Approx((3.0 + 2.0 * 1.0) / (3.0 * 4.0)));
  CHECK(trapezoid.centroid.x() == Approx(1.5));

  Panel triangle;
  triangle.vertices = {Vec3(0, 0, 0), Vec3(0, 0, -3), Vec3(0, 2, -3), Vec3(0, 2, -3)};
  update_panel_geometry(triangle);
  CHECK(triangle.area_m2 == Approx(3.0));
  CHECK(triangle.normal.isApprox(Vec3(1, 0, 0)));  // (0,0,-3) x (0,2,0) = (6,0,0)
  CHECK(triangle.centroid.isApprox(Vec3(0, 2.0 / 3.0, -2.0)));

  // Warped unit square: vertices alternately +/- h out of the plane z = 0.
  const double h = 0.05;
  Panel warped;
  warped.vertices = {Vec3(0, 0, h), Vec3(1, 0, -h), Vec3(1, 1, h), Vec3(0, 1, -h)};
  update_panel_geometry(warped);
  CHECK(warped.normal.isApprox(Vec3(0, 0, 1)));
  CHECK(warped.warp_m == Approx(h));
  CHECK(warped.area_m2 == Approx(1.0));
  CHECK(warped.centroid.isApprox(Vec3(0.5, 0.5, 0.0)));

  Panel collapsed;
  collapsed.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(2, 0, 0)};
  update_panel_geometry(collapsed);
  CHECK(collapsed.area_m2 == 0.0);
  CHECK(collapsed.normal.norm() == 0.0);
}

TEST_CASE("tanker.gdf: WAMIT file with ISY = 1 on the y >= 0 half is normalised to y <= 0") {
  MeshFileInfo info;
  const Mesh mesh = read_gdf(test::shared_data("hydro/mss_tanker_wamit_deep/tanker.gdf"), &info);
  CHECK(mesh.panels.size() == 2375);
  CHECK(mesh.symmetric_y);
  CHECK(info.y_symmetry_in_file);
  CHECK_FALSE(info.x_symmetry_in_file);
  CHECK(info.mirrored_from_positive_y);
  CHECK(info.ulen_m == 1.0);
  CHECK(info.gravity_m_s2 == Approx(9.80665));
  double max_y = -1e9;
  for (const Panel& p : mesh.panels)
    for (const Vec3& v : p.vertices) max_y = std::max(max_y, v.y());
  CHECK(max_y <= 0.0);
  // Outward normals survive the mirror: positive volume near WAMIT's VOLZ 92314.5 m^3.
  CHECK(volume_z(mesh) == Approx(92314.5).epsilon(kWamitVolzRelTol));
}

TEST_CASE("gdf round trip, free format, x-symmetry expansion") {
  const Mesh tanker = read_gdf(test::shared_data("hydro/mss_tanker_wamit_deep/tanker.gdf"));
  const Mesh again = parse_gdf(format_gdf(tanker), "roundtrip.gdf");
  REQUIRE(again.panels.size() == tanker.panels.size());
  CHECK(again.symmetric_y);
  for (std::size_t i = 0; i < tanker.panels.size(); i += 97)
    for (int k = 0; k < 4; ++k)
      CHECK((again.panels[i].vertices[k] - tanker.panels[i].vertices[k]).norm() < kGdfRoundTripVertexAbs_m);
  CHECK(volume_z(again) == Approx(volume_z(tanker)).epsilon(kGdfRoundTripVolumeRelTol));

  // One box quarter-face pair given with ISX = 1, numbers split over lines arbitrarily: the x < 0
  // half is generated by mirroring and keeps outward normals.
  const std::string text =
      "half bottom\n1 9.80665 ULEN GRAV\n1 0 ISX ISY\n1\n"
      "0 -1 -2   0 1\n -2 1 1 -2 1\n-1 -2\n";
  const Mesh expanded = parse_gdf(text, "xsym.gdf");
  REQUIRE(expanded.panels.size() == 2);
  for (const Panel& p : expanded.panels) {
    CHECK(p.normal.isApprox(Vec3(0, 0, -1)));
    CHECK(p.area_m2 == Approx(2.0));
  }
  CHECK(expanded.panels[1].centroid.x() == Approx(-0.5));
}

TEST_CASE("gdf errors name the file, line or panel and the rule") {
  CHECK_THAT(expect_input_error("t\n1 9.8\n0 0\n2\n0 0 0 1 0 0 1 1 0 0 1 0\n0 0 0\n", "short.gdf"),
             Catch::Contains("short.gdf") && Catch::Contains("panel 2 incomplete"));
  CHECK_THAT(expect_input_error("t\n1 9.8\n0 0\n1\n0 0 0 1 0 x 1 1 0 0 1 0\n", "nan.gdf"),
             Catch::Contains("line 5") && Catch::Contains("'x' is not a number"));
  CHECK_THAT(expect_input_error("t\n1 9.8\n0 2\n1\n0 0 0 1 0 0 1 1 0 0 1 0\n", "isy.gdf"),
             Catch::Contains("line 3") && Catch::Contains("ISY must be 0 or 1"));
  CHECK_THAT(expect_input_error("t\n1 9.8\n0 1\n2\n0 -1 -1 1 -1 -1 1 -2 -1 0 -2 -1\n"
                                "0 1 -1 1 1 -1 1 2 -1 0 2 -1\n",
                                "sides.gdf"),
             Catch::Contains("both sides"));
  CHECK_THAT(expect_input_error("t\n1 9.8\n0 0\n1\n0 0 0 1 0 0 1 1 0 0 1 0 5 5 5\n", "extra.gdf"),
             Catch::Contains("NPAN does not match"));
  CHECK_THAT(expect_input_error("t\n1 9.8\n0 0\n-3\n", "npan.gdf"), Catch::Contains("NPAN"));
  CHECK_THROWS_AS(read_gdf("/nonexistent/none.gdf"), InputError);
}

TEST_CASE("HAMS .pnl meshes: cylinder hull and waterplane, tanker half hull") {
  const Mesh cylinder = read_hams_pnl(test::shared_data("hydro/hams_cylinder_h10/Input/HullMesh.pnl"));
  CHECK(cylinder.panels.size() == 276);
  CHECK_FALSE(cylinder.symmetric_y);
  // R = 1, T = 0.5: pi R^2 T = 1.5708 m^3; the polygonal section (chord panels) is slightly smaller.
  CHECK(volume_z(cylinder) == Approx(units::pi * 0.5).epsilon(kCylinderPolygonVolumeRelTol));
  CHECK(volume_z(cylinder) < units::pi * 0.5);

  const Mesh lid = read_hams_pnl(test::shared_data("hydro/hams_cylinder_h10/Input/WaterplaneMesh.pnl"));
  CHECK(lid.panels.size() == 132);

  MeshFileInfo info;
  const Mesh tanker = read_mesh_file(
      test::shared_data("hydro/tanker246_shallow_hams_capytaine/HullMesh_hams_halfhull_yneg.pnl"), &info);
  CHECK(tanker.panels.size() == 2375);
  CHECK(tanker.symmetric_y);
  CHECK_FALSE(info.mirrored_from_positive_y);
  // Same hull as tanker.gdf (the README: 92,281 m^3 recomputed from this mesh).
  const Mesh gdf = read_gdf(test::shared_data("hydro/mss_tanker_wamit_deep/tanker.gdf"));
  CHECK(volume_z(tanker) == Approx(volume_z(gdf)).epsilon(kSameHullVolumeRelTol));

  CHECK_THROWS_WITH(parse_hams_pnl("# Number of Panels, Nodes, X-Symmetry and Y-Symmetry\n 1 3 0 0\n"
                                   "#Start Definition of Node Coordinates\n1 0 0 0\n2 1 0 0\n3 1 1 0\n"
                                   "#End Definition of Node Coordinates\n#Start Definition of Node Relations\n"
                                   "1 3 1 2 7\n#End Definition of Node Relations\n",
                                   "bad.pnl"),
                    Catch::Contains("bad.pnl") && Catch::Contains("line 9") && Catch::Contains("node 7"));
}
