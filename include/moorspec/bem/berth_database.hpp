// The hydrodynamic databases one berth needs, for any design: its loading range (drafts and mass
// models from the design's own loading conditions) times its tide range (water depths from the
// jetty's sea bed and the water levels), with a period set and mesh recommended for the ship's
// length, built into one directory that `static` and `response` choose from by draft and depth.
//
// What comes from the design (no retyping): draft, KG and radii of gyration at each loading (the
// design's ballast and laden conditions interpolated, Ship::at_loading), the sea bed level
// (Jetty::bottom_level_m), the additional roll damping (Design::viscous_damping[3], which also
// bounds the roll resonance in the builder's free-floating drift motions). What does not: the hull
// surface (a hull JSON for the parametric generator, bem/hull_generator.hpp).
//
// Recommended periods: the shortest period is the one whose wavelength at the shallowest depth is
// `min_panels_per_wavelength` times the largest panel of the mesh (the builder's own pre-run check,
// bem/mesh_checks.hpp: 6 panels per wavelength), rounded up to 0.5 s; then every 0.5 s up to 22 s
// (wind sea and swell, where the moored natural periods of ships of 150-300 m also lie), and
// 24, 27, 30, 35, 40, 60, 100, 150 s for the low-frequency behaviour (finite depth has no omega -> 0
// row). Default mesh 60 x 20 panels on the half hull, the resolution verified for the default
// database (docs/default-database.md: energy identity <= 2 % in the swell band).
#pragma once

#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "moorspec/bem/database_builder.hpp"
#include "moorspec/mooring/design.hpp"

namespace moorspec::bem {

struct BerthDatabaseRequest {
  std::string hull_file;                          ///< hull JSON for the parametric generator
  std::vector<double> loadings_pct = {0.0, 100.0};  ///< 0 = ballast, 100 = laden [%]
  /// Water levels above chart datum spanning the tide [m]; empty: the design's pretension
  /// reference level only (one depth).
  std::vector<double> water_levels_m;
  double max_depth_step_m = 1.5;   ///< stored depths at most this far apart across the range [m]
  int panels_length = 60, panels_girth = 20;
  bool irregular_frequency_lid = true;
  std::optional<double> shortest_period_s;        ///< overrides the recommended shortest period [s]
  double min_panels_per_wavelength = 6.0;         ///< the builder's mesh check [-]
  double headings_step_deg = 10.0;                ///< 0-180 deg (port/starboard symmetric hulls)
  bool infinite_frequency_limit = true;

  /// Checks every field; `why` names the field, its value and the rule.
  bool is_valid(std::string* why) const;
};

/// The set of databases for the berth: conditions, depths, periods, headings, mesh, roll damping.
/// `largest_panel_m` is the longest panel edge of the deepest-draft mesh [m] (sets the shortest
/// period). InputError (file = "hydro build request") for an invalid request, or for water levels
/// at or below the sea bed.
DefaultDatabaseSpec berth_database_spec(const Design& design, const BerthDatabaseRequest& request,
                                        double largest_panel_m);

/// Shortest period [s] whose wavelength at depth_m is panels_per_wavelength x panel_m, rounded up
/// to 0.5 s.
double recommended_shortest_period_s(double panel_m, double depth_m, double panels_per_wavelength);

/// One database of a set, as built.
struct BuiltDatabaseEntry {
  std::string stem;
  std::string hull_file, condition;
  double draft_m = 0.0, water_depth_m = 0.0;
  int stored_panels = 0;
  double wall_time_s = 0.0;
  std::vector<std::string> warnings;
  double energy_identity_worst = 0.0;  ///< excluding roll and irregular periods [-]
  double haskind_worst = 0.0;          ///< Haskind vs diffraction, excluding irregular periods [-]
  std::string failure;                 ///< non-empty: this database could not be built (why)
};

struct DatabaseSetOptions {
  std::string hull_base_dir;   ///< prefix for relative hull_file paths ("" = as given)
  std::string only;            ///< build only stems containing this text
  bool parallel_frequencies = false;
  std::function<void(const std::string&)> progress;  ///< one line per step (may be empty)
};

/// Builds every database of `spec` into out_dir (STEM.1 .2 .3 .8 .hst .frc .json .build.json) and
/// writes out_dir/manifest.json (unless `only` is set). A database that fails is recorded with
/// its reason and the others are still built. Returns the manifest.
nlohmann::json build_database_set(const DefaultDatabaseSpec& spec, const std::string& out_dir,
                                  const DatabaseSetOptions& options, const std::string& generated_by,
                                  std::vector<BuiltDatabaseEntry>* entries = nullptr);

}  // namespace moorspec::bem
