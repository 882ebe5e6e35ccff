// Parametric LNG-carrier hulls: the generated MESHES (hydrostatics recomputed from the panels,
// not from the generator's bookkeeping) hit the report's particulars.
#include <catch2/catch.hpp>
#include <cmath>

#include "moorspec/bem/hull_generator.hpp"
#include "moorspec/bem/mesh_checks.hpp"
#include "moorspec/bem/mesh_hydrostatics.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::bem;

namespace {
const double kRhoTonnePerM3 = 1.025;  // report: displacement [t] = 1.025 t/m^3 x volume

// Measured values below: build/test_hull_generator -s on 2026-12-18.
// C_M from the bilge radius: a closed-form inversion, round-off only (measured 0).
constexpr double kClosedFormRoundOffRelTol = 1e-12;
// C_M of the surface hydrostatics at the design draft: measured 9.0e-7 off 0.99, only x1.1 inside
// the bound. No derivation found (the section area is integrated numerically).
constexpr double kSurfaceMidshipCoefRelTol = 1e-6;
// Flat panels inscribed in the surface lose O(h^2) volume: measured 2.8e-4 (NW, 120 x 40) and
// 3.4e-4 (S125) off Table 6.1; the test's claim "within 0.05 %".
constexpr double kInscribedMeshVolumeRelTol = 5e-4;
// Halving the panels should cut the error x4 (second order); measured 3.59. No derivation of 25 %.
constexpr double kSecondOrderRatioRelTol = 0.25;
// Table 6.1 prints LCB and GM to 0.01 m: one unit of the last digit (measured 0.0012 / 0.0015 m for
// the NW hull, 2.9e-5 / 0.0029 m for the S125).
constexpr double kReportTwoDecimalsAbs_m = 0.01;
// V_x and V_z of a closed mesh agree up to round-off (measured 1.2e-8 relative); no derivation of 1e-6.
constexpr double kClosedMeshVolumeRelTol = 1e-6;
// Appendix E displacements from the 9.5 m fit: documented bound 1 % (measured -0.16 % ballast,
// +0.71 % laden on 18 Dec 2026).
constexpr double kAppendixEDisplacementRelTol = 0.01;
// fit_hull stops at HullFitOptions::volume_tolerance = waterplane_tolerance = 1e-6 and
// lcb_tolerance_m = 1e-4 m: the bounds are x10 (C_WP, C_B: measured 0 and 2.9e-10), x100 (full
// ships' C_B: measured 6.7e-7) and x100 (LCB: measured 1.9e-5 m) of those.
constexpr double kFitCoefficientRelTol = 1e-5;
constexpr double kFullShipFitCoefficientRelTol = 1e-4;
constexpr double kFitLcbAbs_m = 0.01;

MeshHydrostatics mesh_hydrostatics_at(const ParametricHull& hull, double draft_m, int nl, int ng) {
  HullMeshOptions o;
  o.draft_m = draft_m;
  o.panels_length = nl;
  o.panels_girth = ng;
  const Mesh mesh = mesh_hull(hull, o);
  REQUIRE_FALSE(check_mesh(mesh).has_errors());
  return compute_mesh_hydrostatics(mesh, {PanelQuadrature::exact_flat});
}
double km(const MeshHydrostatics& h) { return h.kb_m + h.bm_transverse_m; }
}  // namespace

TEST_CASE("hull surface: midship section, closed ends, midship coefficient") {
  const HullParticulars p = read_hull_particulars(test::source_path("designs/withnell-bay/hull-northwest.json"));
  const HullFitResult fit = fit_hull(p);
  const ParametricHull& hull = fit.hull;
  const double R = hull.shape().bilge_radius_m;
  // C_M = 1 - 2 (1 - pi/4) R^2 / (B T) inverted for the bilge radius.
  const double c_m = 1.0 - 2.0 * (1.0 - units::pi / 4.0) * R * R / (p.beam_m * p.design_draft_m);
  CHECK(c_m == Approx(0.99).epsilon(kClosedFormRoundOffRelTol));
  CHECK(fit.at_design_draft.midship_coefficient == Approx(0.99).epsilon(kSurfaceMidshipCoefRelTol));
  CHECK(hull.half_breadth_m(0.0, 5.0) == Approx(p.beam_m / 2));
  CHECK(hull.half_breadth_m(0.0, 0.0) == Approx(p.beam_m / 2 - R));
  CHECK(hull.half_breadth_m(0.0, R) == Approx(p.beam_m / 2));
  CHECK(hull.half_breadth_m(p.lpp_m / 2, 5.0) == 0.0);
  CHECK(hull.half_breadth_m(-p.lpp_m / 2, 5.0) == 0.0);
  // Finer at the keel than at the waterline in the entrance (keel_fullness < 1).
  const double x = p.lpp_m / 2 - 0.3 * hull.shape().entrance_length_m;
  CHECK(hull.half_breadth_m(x, R) / hull.half_breadth_m(0.0, R) <
        hull.half_breadth_m(x, p.design_draft_m) / hull.half_breadth_m(0.0, p.design_draft_m));
}

TEST_CASE("Northwest hull: NWSandp condition (T 9.5 m) and the Appendix E drafts from one shape") {
  const HullParticulars p = read_hull_particulars(test::source_path("designs/withnell-bay/hull-northwest.json"));
  const HullFitResult fit = fit_hull(p);
  REQUIRE(fit.converged);
  const MeshHydrostatics coarse = mesh_hydrostatics_at(fit.hull, 9.5, 60, 20);
  const MeshHydrostatics fine = mesh_hydrostatics_at(fit.hull, 9.5, 120, 40);
  // Table 6.1: volume 79,015 m^3, LCG 1.77 m forward of station 10 (= LCB floating level),
  // GM 4.70 m with KG 16.00 m. Flat panels inscribed in the surface lose volume as h^2: the
  // 120 x 40 mesh is within 0.05 %, and halving the panel size cuts the error about 4 times.
  CHECK(fine.volume_m3 == Approx(79015.0).epsilon(kInscribedMeshVolumeRelTol));
  const double err_coarse = std::abs(coarse.volume_m3 / 79015.0 - 1.0);
  const double err_fine = std::abs(fine.volume_m3 / 79015.0 - 1.0);
  CHECK(err_coarse / err_fine == Approx(4.0).epsilon(kSecondOrderRatioRelTol));
  CHECK(fine.centre_of_buoyancy_m.x() == Approx(1.77).margin(kReportTwoDecimalsAbs_m));
  CHECK(km(fine) - 16.00 == Approx(4.70).margin(kReportTwoDecimalsAbs_m));
  CHECK(fine.volume_x_m3 == Approx(fine.volume_z_m3).epsilon(kClosedMeshVolumeRelTol));  // closed (watertight) mesh

  // Appendix E: ballast 9.00 m / 76,636 t, laden 10.95 m / 93,240 t. The shape fitted at 9.5 m gives
  // -0.16 % and +0.71 % (the report's numbers imply a waterplane of 8,240 m^2 between 9.5 and
  // 10.95 m, less than at 9.5 m; this wall-sided family keeps 8,707 m^2): documented, bound 1 %.
  const double ballast_t = kRhoTonnePerM3 * mesh_hydrostatics_at(fit.hull, 9.0, 120, 40).volume_m3;
  const double laden_t = kRhoTonnePerM3 * mesh_hydrostatics_at(fit.hull, 10.95, 120, 40).volume_m3;
  CHECK(ballast_t == Approx(76636.0).epsilon(kAppendixEDisplacementRelTol));
  CHECK(laden_t == Approx(93240.0).epsilon(kAppendixEDisplacementRelTol));
  CHECK(ballast_t < laden_t);
}

TEST_CASE("S125 hull: volume, LCB and GM at T 11.3 m") {
  const HullParticulars p = read_hull_particulars(test::source_path("designs/withnell-bay/hull-s125.json"));
  const HullFitResult fit = fit_hull(p);
  REQUIRE(fit.converged);
  const MeshHydrostatics h = mesh_hydrostatics_at(fit.hull, 11.3, 120, 40);
  CHECK(h.volume_m3 == Approx(103858.0).epsilon(kInscribedMeshVolumeRelTol));
  CHECK(h.centre_of_buoyancy_m.x() == Approx(0.41).margin(kReportTwoDecimalsAbs_m));
  CHECK(km(h) - 18.94 == Approx(3.09).margin(kReportTwoDecimalsAbs_m));
}

TEST_CASE("hull mesh: structure, symmetry, resolution controls") {
  const HullParticulars p = read_hull_particulars(test::source_path("designs/withnell-bay/hull-s125.json"));
  const HullFitResult fit = fit_hull(p);
  HullMeshOptions o;
  o.draft_m = 11.3;
  o.panels_length = 40;
  o.panels_girth = 12;
  const Mesh mesh = mesh_hull(fit.hull, o);
  CHECK(mesh.symmetric_y);
  CHECK(mesh.size() <= 40u * 12u);
  CHECK(mesh.size() >= 40u * 12u - 2u * 12u);  // only rows collapsing at the posts may drop
  double max_y = -1, min_z = 1, max_z = -1;
  for (const Panel& panel : mesh.panels)
    for (const Vec3& v : panel.vertices) {
      max_y = std::max(max_y, v.y());
      min_z = std::min(min_z, v.z());
      max_z = std::max(max_z, v.z());
    }
  CHECK(max_y <= 0.0);
  CHECK(min_z == Approx(-11.3));
  CHECK(max_z == 0.0);
  // End clustering: the station spacing at the posts is finer than at midship.
  MeshCheckOptions co;
  co.min_wave_period_s = 5.0;
  co.water_depth_m = 16.0;
  const MeshCheckReport r = check_mesh(mesh, co);
  CHECK_FALSE(r.has_errors());
  REQUIRE(r.panels_per_wavelength);
  o.panels_length = 160;
  o.panels_girth = 30;
  const MeshCheckReport fine = check_mesh(mesh_hull(fit.hull, o), co);
  CHECK(*fine.panels_per_wavelength > *r.panels_per_wavelength);

  o.draft_m = 30.0;  // deeper than depth_m 27
  CHECK_THROWS_AS(mesh_hull(fit.hull, o), InputError);
}

TEST_CASE("hull JSON: precise errors") {
  const std::string base =
      R"({"lpp_m": 100, "beam_m": 20, "depth_m": 10, "design_draft_m": 5, "block_coefficient": 0.7,)"
      R"( "midship_coefficient": 0.98, "target_lcb_m": 0.5, "target_waterplane_coefficient": 0.76)";
  const HullParticulars ok = parse_hull_particulars(base + "}", "ok.json");
  CHECK(ok.lpp_m == 100.0);
  const HullFitResult fit = fit_hull(ok);
  CHECK(fit.at_design_draft.waterplane_coefficient == Approx(0.76).epsilon(kFitCoefficientRelTol));
  CHECK(fit.at_design_draft.block_coefficient == Approx(0.7).epsilon(kFitCoefficientRelTol));
  CHECK_THROWS_WITH(parse_hull_particulars(base + R"(, "bilge_radius_m": 2})", "both.json"),
                    Catch::Contains("both.json") && Catch::Contains("exactly one of midship_coefficient"));
  CHECK_THROWS_WITH(parse_hull_particulars(base + R"(, "lcb_typo": 2})", "typo.json"), Catch::Contains("lcb_typo"));
  CHECK_THROWS_WITH(parse_hull_particulars(R"({"lpp_m": 100})", "short.json"), Catch::Contains("short.json"));
  CHECK_THROWS_WITH(parse_hull_particulars(base + R"(, "target_km_transverse_m": 9})", "two.json"),
                    Catch::Contains("exactly one of target_waterplane_coefficient"));
  // Infeasible targets: C_WP below C_B / C_M cannot be met by this family.
  HullParticulars bad = ok;
  bad.target_waterplane_coefficient = 0.55;
  CHECK_THROWS_AS(fit_hull(bad), ModelError);
}

TEST_CASE("full-bodied ships (C_B 0.78-0.85) fit, changing the section exponent with a note", "[hull]") {
  // A 180 m product tanker: C_B 0.80, C_WP 0.88 (C_B / C_WP = 0.91). The LNG carriers' end shape
  // (section exponent 0.5) cannot reach it; the fit tries exponents 1-4 and says which it took.
  for (const double cb : {0.78, 0.80, 0.85}) {
    const std::string text =
        R"({"lpp_m": 180, "beam_m": 32.2, "depth_m": 18.5, "design_draft_m": 11, "block_coefficient": )" +
        std::to_string(cb) +
        R"(, "midship_coefficient": 0.99, "target_lcb_m": 3.0, "target_waterplane_coefficient": )" +
        std::to_string(std::min(0.95, cb + 0.08)) +
        R"(, "bow": {"keel_fullness": 0.7, "section_exponent": 0.5}, "stern": {"keel_fullness": 0.5, "section_exponent": 0.5}})";
    INFO("C_B " << cb);
    const HullFitResult fit = fit_hull(parse_hull_particulars(text, "tanker.json"));
    CHECK(fit.at_design_draft.block_coefficient == Approx(cb).epsilon(kFullShipFitCoefficientRelTol));
    CHECK(fit.at_design_draft.lcb_m == Approx(3.0).margin(kFitLcbAbs_m));
    CHECK(fit.message.find("section_exponent changed") != std::string::npos);
  }
}

TEST_CASE("unreachable hull targets name the parameter to change", "[hull][bad-input]") {
  const std::string head =
      R"({"lpp_m": 180, "beam_m": 32.2, "depth_m": 18.5, "design_draft_m": 11, "block_coefficient": 0.80,)"
      R"( "midship_coefficient": 0.99, "target_lcb_m": 3.0, "target_waterplane_coefficient": )";
  // C_WP 0.99: the hull is too full for its waterplane even with the finest sections.
  CHECK_THROWS_WITH(fit_hull(parse_hull_particulars(head + "0.99}", "full.json")),
                    Catch::Contains("too full") && Catch::Contains("lower target_waterplane_coefficient"));
  // C_WP 0.805: nearly wall-sided sections are needed, fuller than the family allows here.
  CHECK_THROWS_WITH(fit_hull(parse_hull_particulars(head + "0.805}", "fine.json")),
                    Catch::Contains("too fine") && Catch::Contains("raise keel_fullness"));
}
