// Every options struct checks itself: the defaults are valid, and for every field that can hold a
// bad value, one bad value is rejected with "Struct::field = value: rule" (core/option_check.hpp).
// Bools, enums set through their names, strings and callbacks have no bad value and are not listed.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <limits>

#include "moorspec/bem/bem_to_hydro.hpp"
#include "moorspec/bem/database_builder.hpp"
#include "moorspec/bem/gdf.hpp"
#include "moorspec/bem/green_finite_depth.hpp"
#include "moorspec/bem/hull_generator.hpp"
#include "moorspec/bem/lid_mesh.hpp"
#include "moorspec/bem/mean_drift.hpp"
#include "moorspec/bem/mesh_checks.hpp"
#include "moorspec/bem/mesh_hydrostatics.hpp"
#include "moorspec/bem/panel_integrals.hpp"
#include "moorspec/bem/panel_solver.hpp"
#include "moorspec/core/option_check.hpp"
#include "moorspec/hydro/hydro.hpp"
#include "moorspec/hydro/wamit.hpp"
#include "moorspec/mooring/statics.hpp"
#include "moorspec/response/response.hpp"
#include "moorspec/waves/sea_state.hpp"

using namespace moorspec;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// A bad value of one field: `spoil` sets it on a default-constructed struct; the message must
/// start with `expected` ("Struct::field = value").
template <typename Options>
struct Case {
  std::string expected;
  std::function<void(Options&)> spoil;
};

template <typename Options>
void check_cases(const std::vector<Case<Options>>& cases, Options defaults = {}) {
  std::string why = "untouched";
  CHECK(defaults.is_valid(&why));
  CHECK(why == "untouched");
  CHECK(defaults.is_valid(nullptr));
  for (const auto& c : cases) {
    Options o = defaults;
    c.spoil(o);
    why.clear();
    INFO(c.expected);
    CHECK_FALSE(o.is_valid(&why));
    CHECK_FALSE(o.is_valid(nullptr));
    CHECK(why.rfind(c.expected, 0) == 0);
    CHECK(why.find("must") != std::string::npos);  // the rule
  }
}

}  // namespace

TEST_CASE("option messages name the struct, the field, the value and the rule", "[options]") {
  std::string why;
  CHECK_FALSE(OptionCheck("DriftOptions", &why).greater("omega_step_rad_s", 0.0, 0.0));
  CHECK(why == "DriftOptions::omega_step_rad_s = 0: must be > 0");
  CHECK(format_option_value(1e300) == "1e+300");  // not 301 digits
  CHECK(format_option_value(kNaN) == "nan");
  CHECK(format_option_value(-kInf) == "-inf");
  // The first failure is kept.
  CHECK_FALSE(OptionCheck("X", &why).at_least("a", -1.0, 0.0).at_least("b", -2.0, 0.0));
  CHECK(why == "X::a = -1: must be >= 0");
  // Range checks reject NaN (a comparison `v < lo` alone would let it through).
  CHECK_FALSE(OptionCheck("X", &why).in_range("c", kNaN, 0.0, 1.0));
  CHECK(why == "X::c = nan: must be in [0, 1]");
  // require_valid throws InputError naming the entry point.
  response::DriftOptions d;
  d.omega_step_rad_s = 0.0;
  CHECK_THROWS_WITH(require_valid(d, "response::analyse options"),
                    "response::analyse options: DriftOptions::omega_step_rad_s = 0: must be in [1e-06, 0.1]");
}

TEST_CASE("StaticOptions rejects bad fields", "[options]") {
  check_cases<StaticOptions>({
      {"StaticOptions::max_iterations = 0", [](auto& o) { o.max_iterations = 0; }},
      {"StaticOptions::force_tolerance_N = nan", [](auto& o) { o.force_tolerance_N = kNaN; }},
      {"StaticOptions::step_tolerance_m = 0", [](auto& o) { o.step_tolerance_m = 0; }},
  });
}

TEST_CASE("response options reject bad fields", "[options]") {
  using namespace response;
  check_cases<SystemOptions>({
      {"SystemOptions::hydrostatics = 7", [](auto& o) { o.hydrostatics = static_cast<HydrostaticsSource>(7); }},
      {"SystemOptions::database_origin_from_midship_waterline_m", [](auto& o) { o.database_origin_from_midship_waterline_m.x() = kInf; }},
      {"SystemOptions::hydrostatics_tolerance = -1", [](auto& o) { o.hydrostatics_tolerance = -1; }},
      {"SystemOptions::mass_tolerance = nan", [](auto& o) { o.mass_tolerance = kNaN; }},
      {"SystemOptions::cog_tolerance_m = 0", [](auto& o) { o.cog_tolerance_m = 0; }},
  });
  check_cases<TransferOptions>({
      {"TransferOptions::interpolation = 9", [](auto& o) { o.interpolation = static_cast<ExcitationInterpolation>(9); }},
      {"TransferOptions::min_rcond = 0", [](auto& o) { o.min_rcond = 0; }},
  });
  check_cases<StatisticsOptions>({
      {"StatisticsOptions::interval_s = 0", [](auto& o) { o.interval_s = 0; }},
      {"StatisticsOptions::duration_s = 60", [](auto& o) { o.duration_s = 60; }},
      {"StatisticsOptions::narrow_band_epsilon = 1.5", [](auto& o) { o.narrow_band_epsilon = 1.5; }},
  });
  // omega_step_rad_s = 0 made the step count infinite (cast to int); low_frequency_points = 1
  // divided by zero: both rejected here, and by analyse() below.
  check_cases<DriftOptions>({
      {"DriftOptions::omega_step_rad_s = 0", [](auto& o) { o.omega_step_rad_s = 0; }},
      {"DriftOptions::energy_tail = 0.5", [](auto& o) { o.energy_tail = 0.5; }},
      {"DriftOptions::low_frequency_points = 1", [](auto& o) { o.low_frequency_points = 1; }},
      {"DriftOptions::extra_damping_ratio = -0.01", [](auto& o) { o.extra_damping_ratio = -0.01; }},
      {"DriftOptions::slow_drift_method = 5", [](auto& o) { o.slow_drift_method = static_cast<SlowDriftMethod>(5); }},
  });
  check_cases<ResponseOptions>({
      {"SystemOptions::cog_tolerance_m = nan", [](auto& o) { o.system.cog_tolerance_m = kNaN; }},
      {"TransferOptions::min_rcond = 2", [](auto& o) { o.transfer.min_rcond = 2; }},
      {"StatisticsOptions::interval_s = inf", [](auto& o) { o.statistics.interval_s = kInf; }},
      {"DriftOptions::low_frequency_points = 1", [](auto& o) { o.drift.low_frequency_points = 1; }},
      {"FrequencyGridOptions::base_points = 1", [](auto& o) { o.grid.base_points = 1; }},
      {"ResponseOptions::min_energy_fraction = 0", [](auto& o) { o.min_energy_fraction = 0; }},
      {"ResponseOptions::clip_warning_fraction = 0.5", [](auto& o) { o.clip_warning_fraction = 0.5; }},
      {"ResponseOptions::points = \"\"", [](auto& o) { o.points.push_back({"", moorspec::Vec3::Zero()}); }},
      {"ResponseOptions::points = (non-finite entry)", [](auto& o) { o.points.push_back({"p", moorspec::Vec3(kNaN, 0, 0)}); }},
      {"ResponseOptions::combination = 4", [](auto& o) { o.combination = static_cast<statistics::LfWfCombination>(4); }},
  });
}

TEST_CASE("FrequencyGridOptions rejects bad fields", "[options]") {
  check_cases<waves::FrequencyGridOptions>({
      {"FrequencyGridOptions::omega_min_rad_s = -1", [](auto& o) { o.omega_min_rad_s = -1; }},
      {"FrequencyGridOptions::omega_max_rad_s = nan", [](auto& o) { o.omega_max_rad_s = kNaN; }},
      {"FrequencyGridOptions::base_points = 1", [](auto& o) { o.base_points = 1; }},
      {"FrequencyGridOptions::energy_tail = 0", [](auto& o) { o.energy_tail = 0; }},
      {"FrequencyGridOptions::points_per_peak = -1", [](auto& o) { o.points_per_peak = -1; }},
      {"FrequencyGridOptions::resonance_frequencies_rad_s = -0.1", [](auto& o) { o.resonance_frequencies_rad_s = {-0.1}; }},
      {"FrequencyGridOptions::resonance_damping_ratios = 2 values", [](auto& o) { o.resonance_frequencies_rad_s = {0.1}; o.resonance_damping_ratios = {0.1, 0.2}; }},
      {"FrequencyGridOptions::resonance_damping_ratios = 0", [](auto& o) { o.resonance_frequencies_rad_s = {0.1}; o.resonance_damping_ratios = {0.0}; }},
      {"FrequencyGridOptions::points_per_bandwidth = 0", [](auto& o) { o.points_per_bandwidth = 0; }},
      {"FrequencyGridOptions::bandwidths_each_side = inf", [](auto& o) { o.bandwidths_each_side = kInf; }},
  });
}

TEST_CASE("hydro and WAMIT options reject bad fields", "[options]") {
  check_cases<HydroCheckOptions>({
      {"HydroCheckOptions::asymmetry_tolerance = 0", [](auto& o) { o.asymmetry_tolerance = 0; }},
      {"HydroCheckOptions::damping_eigen_tolerance = nan", [](auto& o) { o.damping_eigen_tolerance = kNaN; }},
      {"HydroCheckOptions::symmetric_excitation_tolerance = -1", [](auto& o) { o.symmetric_excitation_tolerance = -1; }},
      {"HydroCheckOptions::haskind_tolerance = inf", [](auto& o) { o.haskind_tolerance = kInf; }},
      {"HydroCheckOptions::qtf_diagonal_tolerance = 0", [](auto& o) { o.qtf_diagonal_tolerance = 0; }},
  });
  check_cases<FreeFloatingOptions>({
      {"FreeFloatingOptions::additional_stiffness", [](auto& o) { o.additional_stiffness(2, 2) = kNaN; }},
      {"FreeFloatingOptions::additional_damping", [](auto& o) { o.additional_damping(5, 5) = kInf; }},
  });
  check_cases<wamit::ReadOptions>({
      {"ReadOptions::ulen_m = 0", [](auto& o) { o.ulen_m = 0; }},
      {"ReadOptions::rho_kg_m3 = -1025", [](auto& o) { o.rho_kg_m3 = -1025; }},
      {"ReadOptions::g_m_s2 = nan", [](auto& o) { o.g_m_s2 = kNaN; }},
      {"ReadOptions::water_depth_m = -15", [](auto& o) { o.water_depth_m = -15; }},
      {"ReadOptions::body = 0", [](auto& o) { o.body = 0; }},
  });
  check_cases<wamit::WriteOptions>({
      {"WriteOptions::significant_digits = 0", [](auto& o) { o.significant_digits = 0; }},
  });
}

TEST_CASE("BEM and mesh options reject bad fields", "[options]") {
  using namespace bem;
  check_cases<FiniteDepthGreenOptions>({
      {"FiniteDepthGreenOptions::gravity_m_s2 = 0", [](auto& o) { o.gravity_m_s2 = 0; }},
      {"FiniteDepthGreenOptions::series_min_R_over_h = 3", [](auto& o) { o.series_min_R_over_h = 3; }},
      {"FiniteDepthGreenOptions::table_points_per_length = 2", [](auto& o) { o.table_points_per_length = 2; }},
      {"FiniteDepthGreenOptions::evanescent_modes = 5", [](auto& o) { o.evanescent_modes = 5; }},
  });
  check_cases<MeshHydrostaticsOptions>({
      {"MeshHydrostaticsOptions::quadrature = 3", [](auto& o) { o.quadrature = static_cast<PanelQuadrature>(3); }},
  });
  check_cases<RestoringOptions>({
      {"RestoringOptions::centre_of_gravity_m", [](auto& o) { o.centre_of_gravity_m.z() = kNaN; }},
      {"RestoringOptions::rho_kg_m3 = 0", [](auto& o) { o.rho_kg_m3 = 0; }},
      {"RestoringOptions::gravity_m_s2 = inf", [](auto& o) { o.gravity_m_s2 = kInf; }},
      {"RestoringOptions::mass_kg = -1", [](auto& o) { o.mass_kg = -1.0; }},
  });
  check_cases<LidMeshOptions>({
      {"LidMeshOptions::panel_size_m = -1", [](auto& o) { o.panel_size_m = -1; }},
      {"LidMeshOptions::waterline_tolerance_m = 0", [](auto& o) { o.waterline_tolerance_m = 0; }},
  });
  check_cases<MeshCheckOptions>({
      {"MeshCheckOptions::water_depth_m = 0", [](auto& o) { o.water_depth_m = 0.0; }},
      {"MeshCheckOptions::min_wave_period_s = 1e-300", [](auto& o) { o.min_wave_period_s = 1e-300; }},
      {"MeshCheckOptions::gravity_m_s2 = nan", [](auto& o) { o.gravity_m_s2 = kNaN; }},
      {"MeshCheckOptions::min_panels_per_wavelength = 0", [](auto& o) { o.min_panels_per_wavelength = 0; }},
      {"MeshCheckOptions::relative_tolerance = 0", [](auto& o) { o.relative_tolerance = 0; }},
      {"MeshCheckOptions::t_junction_relative_tolerance = 1", [](auto& o) { o.t_junction_relative_tolerance = 1; }},
      {"MeshCheckOptions::gap_width_fraction = -0.1", [](auto& o) { o.gap_width_fraction = -0.1; }},
      {"MeshCheckOptions::warp_ratio_warning = 0", [](auto& o) { o.warp_ratio_warning = 0; }},
      {"MeshCheckOptions::warp_ratio_error = 0.01", [](auto& o) { o.warp_ratio_error = 0.01; }},
      {"MeshCheckOptions::degenerate_area_ratio = 0.9", [](auto& o) { o.degenerate_area_ratio = 0.9; }},
  });
  check_cases<PanelIntegralOptions>({
      {"PanelIntegralOptions::exact_within_diameters = 0.5", [](auto& o) { o.exact_within_diameters = 0.5; }},
      {"PanelIntegralOptions::quadrature_within_diameters = 2", [](auto& o) { o.quadrature_within_diameters = 2; }},
  });
  check_cases<BemToHydroOptions>({
      {"BemToHydroOptions::rho_kg_m3 = 0", [](auto& o) { o.rho_kg_m3 = 0; }},
      {"BemToHydroOptions::gravity_m_s2 = nan", [](auto& o) { o.gravity_m_s2 = kNaN; }},
  });
  check_cases<PanelSolverOptions>({
      {"PanelSolverOptions::rho_kg_m3 = inf", [](auto& o) { o.rho_kg_m3 = kInf; }},
      {"PanelSolverOptions::gravity_m_s2 = -9.8", [](auto& o) { o.gravity_m_s2 = -9.8; }},
      {"PanelSolverOptions::reference_point_m", [](auto& o) { o.reference_point_m.y() = kNaN; }},
      {"PanelSolverOptions::headings_rad = 1e+300", [](auto& o) { o.headings_rad = {0.0, 1e300}; }},
      {"PanelIntegralOptions::exact_within_diameters = 0", [](auto& o) { o.integrals.exact_within_diameters = 0; }},
      {"PanelSolverOptions::regular_quadrature_within_diameters = -1", [](auto& o) { o.regular_quadrature_within_diameters = -1; }},
  });
  check_cases<GdfWriteOptions>({
      {"GdfWriteOptions::ulen_m = 0", [](auto& o) { o.ulen_m = 0; }},
      {"GdfWriteOptions::gravity_m_s2 = nan", [](auto& o) { o.gravity_m_s2 = kNaN; }},
  });
  check_cases<FarFieldDriftOptions>({
      {"FarFieldDriftOptions::n_theta = 4", [](auto& o) { o.n_theta = 4; }},
  });
  check_cases<HullFitOptions>({
      {"HullFitOptions::max_iterations = 0", [](auto& o) { o.max_iterations = 0; }},
      {"HullFitOptions::volume_tolerance = 0", [](auto& o) { o.volume_tolerance = 0; }},
      {"HullFitOptions::lcb_tolerance_m = nan", [](auto& o) { o.lcb_tolerance_m = kNaN; }},
      {"HullFitOptions::waterplane_tolerance = -1", [](auto& o) { o.waterplane_tolerance = -1; }},
  });
  HullMeshOptions hull_mesh;
  hull_mesh.draft_m = 10.0;
  check_cases<HullMeshOptions>({
      {"HullMeshOptions::draft_m = nan", [](auto& o) { o.draft_m = kNaN; }},
      {"HullMeshOptions::panels_length = 3", [](auto& o) { o.panels_length = 3; }},
      {"HullMeshOptions::panels_girth = 2", [](auto& o) { o.panels_girth = 2; }},
      {"HullMeshOptions::end_clustering = 1.5", [](auto& o) { o.end_clustering = 1.5; }},
      {"HullMeshOptions::bilge_refinement = 0", [](auto& o) { o.bilge_refinement = 0; }},
  }, hull_mesh);
  DatabaseBuildOptions build;
  build.periods_s = {8.0, 12.0};
  build.headings_rad = {0.0, units::pi};
  check_cases<DatabaseBuildOptions>({
      {"DatabaseBuildOptions::water_depth_m = -1", [](auto& o) { o.water_depth_m = -1; }},
      {"DatabaseBuildOptions::water_depth_m = 100000", [](auto& o) { o.water_depth_m = 1e5; }},  // k h > 300
      {"DatabaseBuildOptions::periods_s = []", [](auto& o) { o.periods_s.clear(); }},
      {"DatabaseBuildOptions::headings_rad = []", [](auto& o) { o.headings_rad.clear(); }},
      {"DatabaseBuildOptions::periods_s = nan", [](auto& o) { o.periods_s.push_back(kNaN); }},
      {"DatabaseBuildOptions::headings_rad = 1e+300", [](auto& o) { o.headings_rad.push_back(1e300); }},
      {"DatabaseBuildOptions::rho_kg_m3 = 0", [](auto& o) { o.rho_kg_m3 = 0; }},
      {"DatabaseBuildOptions::gravity_m_s2 = inf", [](auto& o) { o.gravity_m_s2 = kInf; }},
      {"DatabaseBuildOptions::mass.mass_kg = 0", [](auto& o) { o.mass.mass_kg = 0.0; }},
      {"DatabaseBuildOptions::mass.centre_of_gravity_m", [](auto& o) { o.mass.centre_of_gravity_m = moorspec::Vec3(0, 0, kNaN); }},
      {"DatabaseBuildOptions::mass.kg_m = inf", [](auto& o) { o.mass.kg_m = kInf; }},
      {"DatabaseBuildOptions::mass.kxx_m = nan", [](auto& o) { o.mass.kxx_m = kNaN; }},
      {"DatabaseBuildOptions::mass.kyy_m = -1", [](auto& o) { o.mass.kyy_m = -1.0; }},
      {"DatabaseBuildOptions::mass.kzz_m = 0", [](auto& o) { o.mass.kzz_m = 0.0; }},
      {"DatabaseBuildOptions::external_damping", [](auto& o) { o.external_damping(3, 3) = kNaN; }},
      {"DatabaseBuildOptions::external_damping = -1", [](auto& o) { o.external_damping(3, 3) = -1; }},
      {"DatabaseBuildOptions::irregular_frequency_tolerance = 0", [](auto& o) { o.irregular_frequency_tolerance = 0; }},
      {"DatabaseBuildOptions::energy_identity_tolerance = nan", [](auto& o) { o.energy_identity_tolerance = kNaN; }},
      {"DatabaseBuildOptions::haskind_tolerance = -1", [](auto& o) { o.haskind_tolerance = -1; }},
      {"DatabaseBuildOptions::asymmetry_tolerance = 0", [](auto& o) { o.asymmetry_tolerance = 0; }},
  }, build);
}
