// Hydrodynamic database builder: mesh + water depth + periods + headings -> panel-solver runs at
// every frequency -> HydroDatabase (A, B, diffraction X as the .3, Haskind X as the .2,
// hydrostatics, mass) -> WAMIT files (.1 .2 .3 .hst .frc) with a JSON sidecar (stem.json) and a
// build record (stem.build.json: mesh, solver options, wall time, invariant checks, warnings).
//
// Units: SI throughout (m, s, rad, kg, N). The mesh frame is the database frame (WAMIT body
// axes: x forward, y to port, z up, z = 0 on the still waterline); moments and rotational modes
// are about the frame origin (midship on the waterline for the parametric hulls).
//
// Finite depth has no omega -> 0 added-mass limit for heave, roll and pitch (a33 grows like
// ln(1/kh), notes/finite-depth-bem.md sec. 5), so the builder never writes a "PER = -1" row: the
// longest tabulated period (e.g. 150 s) is the low-frequency information. The omega -> inf row
// (PER = 0) can be added from the pure-Rankine finite-depth limit kernel (rankine_limits.hpp).
//
// Invariant checks run on every database built (reported in the build record and as warnings):
// reciprocity of A and B, the Haskind-Newman energy identity
//     B_jj = k / (8 pi rho g c_g) int_0^2pi |X_j(theta)|^2 d theta
// over the full heading circle (diffraction X), and Haskind vs diffraction X. Pre-run checks:
// draft deeper than the water (error), panels per wavelength at the shortest period (mesh
// checks), periods within a few per cent of an interior (irregular) frequency of the
// equivalent box L x B x T: omega^2/g = k_mn coth(k_mn T), k_mn = pi sqrt((m/L)^2 + (n/B)^2).
#pragma once

#include <array>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "moorspec/bem/hull_generator.hpp"
#include "moorspec/bem/mesh.hpp"
#include "moorspec/bem/mesh_hydrostatics.hpp"
#include "moorspec/bem/panel_solver.hpp"
#include "moorspec/hydro/hydro.hpp"
#include "moorspec/hydro/wamit.hpp"

namespace moorspec::bem {

/// Version string of the builder + panel solver combination written to every sidecar.
inline constexpr const char* kDatabaseBuilderVersion = "moorspec-bem database builder 1.0";

/// Rigid-body mass model. Defaults: free floating (mass = rho V), centre of gravity above the
/// centre of buoyancy (x_G = x_B, y_G = y_B) at the height given by kg or z_g.
struct MassModel {
  std::optional<double> mass_kg;                 ///< [kg]; default rho * displaced volume
  std::optional<Vec3> centre_of_gravity_m;       ///< full CoG in the mesh frame [m]; overrides kg_m
  std::optional<double> kg_m;                    ///< CoG above the keel [m] (z_G = kg - draft)
  /// Radii of gyration about the CoG, axes parallel to the mesh frame [m]. Missing ones default
  /// to 0.35 B (roll), 0.25 L (pitch, yaw) of the mesh bounding box (noted as a warning).
  std::optional<double> kxx_m, kyy_m, kzz_m;
};

struct DatabaseBuildOptions {
  double water_depth_m = std::numeric_limits<double>::infinity();  ///< [m]; +inf: deep water
  std::vector<double> periods_s;       ///< wave periods [s], > 0, any order, no duplicates
  std::vector<double> headings_rad;    ///< wave headings beta [rad] (WAMIT convention)
  double rho_kg_m3 = units::rho_seawater_kg_m3;
  double gravity_m_s2 = units::gravity_m_s2;
  MassModel mass;
  /// Also compute the omega -> inf added mass (finite-depth or deep Rankine limit kernel).
  bool infinite_frequency_limit = false;
  /// Free-floating mean drift at every period and heading (far field: surge, sway, yaw about the
  /// frame origin; mean_drift.hpp), written as stem.8. The motions come from M, C, A(w), B(w)
  /// plus external_damping, as WAMIT's .8 does with its .frc.
  bool mean_drift = true;
  /// Linear external damping for the free-floating motions (e.g. viscous roll damping, which
  /// bounds the roll resonance and with it the sway/yaw drift near it); written to the .frc [SI].
  Mat6 external_damping = Mat6::Zero();
  /// Irregular-frequency removal by a waterplane lid (make_lid_mesh, PanelSolverOptions::lid):
  /// 2-3x the solve time on the default ship meshes (1104 lid unknowns beside 1200 hull ones
  /// per parity); makes periods near the hull's interior eigenfrequencies usable.
  bool irregular_frequency_lid = false;
  /// Solve several frequencies concurrently (one thread each; the solver's own parallel loops
  /// then run serially) instead of one frequency at a time with the solver's parallel assembly.
  bool parallel_frequencies = false;
  /// Relative distance |T - T_irr| / T_irr below which a period is flagged as near an
  /// irregular frequency of the equivalent box [-].
  double irregular_frequency_tolerance = 0.03;
  /// Relative tolerance of the Haskind-Newman energy identity [-].
  double energy_identity_tolerance = 0.02;
  /// Tolerance of Haskind vs diffraction X, relative to max over headings of |X_j| [-].
  double haskind_tolerance = 0.05;
  /// Tolerance of the reciprocity checks, |M_ij - M_ji| / sqrt(S_i S_j) [-].
  double asymmetry_tolerance = 0.02;
  // Descriptive metadata written to the sidecar / build record.
  std::string hull_name;               ///< e.g. the hull JSON "name"
  std::string hull_source;             ///< hull JSON path or mesh file path
  std::string mesh_description;        ///< e.g. "parametric hull 60 x 20"
  /// Progress callback (one line per solved frequency); may be empty.
  std::function<void(const std::string&)> progress;
  /// True when every field is usable; otherwise false with "Struct::field = value: rule" in
  /// *why (if non-null). The entry points taking these options call it (core/option_check.hpp).
  bool is_valid(std::string* why) const;
};

/// Result of the invariant checks over all frequencies (maxima; mode indices 1..6).
struct DatabaseInvariants {
  double max_asymmetry_added_mass = 0.0;   ///< max |A_ij - A_ji| / sqrt(S_i S_j) [-]
  double max_asymmetry_damping = 0.0;      ///< same for B [-]
  /// Energy identity: per mode j, max over frequencies of |B_jj - E_jj| / max(B_jj, 0.05 max_w B_jj),
  /// E_jj = k/(8 pi rho g c_g) int |X_j|^2 dtheta from the diffraction X [-]. NaN: not checked
  /// (heading set does not cover the circle).
  std::array<double, 6> energy_identity_max_relative_error{};
  std::array<double, 6> energy_identity_worst_period_s{};
  /// Haskind vs diffraction: per mode, max over (omega, beta) of |X_H - X_D| / max_beta |X_D| [-].
  std::array<double, 6> haskind_max_relative_difference{};
  bool energy_identity_checked = false;
  /// Per frequency (ascending omega): the energy-identity error of every mode, and whether the
  /// period was flagged as near an irregular frequency.
  std::vector<std::array<double, 6>> energy_identity_relative_error;
  std::vector<bool> near_irregular_frequency;
  /// The same identity with the Haskind X of the radiation solution on a fine heading circle
  /// (fine_heading_count equal steps over 360 deg), independent of the stored heading step, which
  /// undersamples |X(theta)|^2 once kL exceeds ~30 (5 s for a 260 m hull at 10 deg steps):
  /// per frequency (ascending omega) and per mode, and the maxima over frequencies [-].
  std::vector<std::array<double, 6>> energy_identity_fine_haskind_relative_error;
  std::array<double, 6> energy_identity_fine_haskind_max_relative_error{};
  std::array<double, 6> energy_identity_fine_haskind_worst_period_s{};
  int fine_heading_count = 0;
  /// The maxima above restricted to the periods NOT flagged as near an irregular frequency.
  double max_asymmetry_added_mass_regular = 0.0, max_asymmetry_damping_regular = 0.0;
  std::array<double, 6> energy_identity_max_relative_error_regular{};
  std::array<double, 6> haskind_max_relative_difference_regular{};
};

/// Timing and size of one solved frequency.
struct FrequencyTiming {
  double period_s = 0.0;
  double omega_rad_s = 0.0;
  double wavenumber_rad_m = 0.0;
  double assembly_s = 0.0, factorization_s = 0.0, total_s = 0.0;  ///< solver wall times [s]
};

struct DatabaseBuildResult {
  HydroDatabase database;
  wamit::Sidecar sidecar;
  DatabaseInvariants invariants;
  MeshHydrostatics hydrostatics;
  Diagnostics warnings;                  ///< pre-run, invariant and check_database warnings
  /// Frequencies whose solve failed (code, "period T s", message): left out of the database, the
  /// others kept (the build throws only when every frequency fails).
  Diagnostics failed_frequencies;
  std::vector<double> irregular_periods_s;  ///< box estimate of the lowest interior periods [s]
  std::vector<FrequencyTiming> timings;  ///< per solved frequency, ascending omega
  int stored_panels = 0;                 ///< panels stored (half hull for symmetric meshes)
  int full_panels = 0;                   ///< panels of the full body
  int lid_panels = 0;                    ///< panels of the full irregular-frequency lid (0: none)
  double draft_m = 0.0;                  ///< -(lowest vertex z) [m]
  Vec3 radii_of_gyration_m = Vec3::Zero();  ///< kxx, kyy, kzz as used (given or defaulted) [m]
  double largest_panel_m = 0.0;          ///< longest panel edge [m]
  std::optional<double> panels_per_wavelength;  ///< shortest wavelength / largest panel [-]
  double wall_time_s = 0.0;              ///< whole build [s]
  int threads = 1;                       ///< OpenMP threads available
  DatabaseBuildOptions options;          ///< as used (progress callback cleared)
};

/// Periods [s] of the lowest interior Dirichlet eigenfrequencies of a box L x B x T [m]
/// (modes m, n = 1..max_mode), ascending in omega, i.e. descending in period; only periods
/// >= min_period_s are returned.
std::vector<double> box_irregular_periods_s(double length_m, double beam_m, double draft_m, double min_period_s,
                                            double gravity_m_s2 = units::gravity_m_s2, int max_mode = 40);

/// Parses "a,b,c" or "start:stop:step" (inclusive of stop within 1e-9 step) into numbers;
/// several comma-separated parts may be ranges ("5:12:1,12.5:22:0.5"). InputError naming
/// `option` for malformed text, a non-positive step or an empty list.
std::vector<double> parse_value_list(const std::string& text, const std::string& option);

/// Solves every frequency and assembles the database with hydrostatics and mass. Throws
/// InputError for an invalid mesh, a draft deeper than the water or invalid options (no periods,
/// no headings, non-positive periods, duplicate periods). A frequency whose solve fails is recorded in
/// failed_frequencies and left out; ModelError only when every frequency fails.
DatabaseBuildResult build_database(const Mesh& mesh, const DatabaseBuildOptions& options);

/// Mesh of a parametric hull (hull JSON, fit_hull) at a draft [m] with the given resolution.
/// `fitted` receives the fitted hull when non-null. InputError for a draft above the moulded depth.
Mesh hull_mesh_from_file(const std::string& hull_json_path, double draft_m, int panels_length, int panels_girth,
                         HullParticulars* particulars = nullptr);

/// Writes stem.1 .2 .3 .hst .frc (+ .json sidecar and stem.build.json record). InputError if a
/// file cannot be written.
void write_built_database(const std::string& stem, const DatabaseBuildResult& result);

/// The build record (everything in stem.build.json) as JSON text.
std::string build_record_json(const DatabaseBuildResult& result);

// --- the default database of the project (hydro/) ------------------------------------------

/// One loading condition of the default database.
struct DefaultCondition {
  std::string name;        ///< stem prefix, e.g. "nw-ballast-t9.00"
  std::string hull_file;   ///< hull JSON, relative to the source tree
  std::string description; ///< why this hull and mass model
  double draft_m = 0.0;
  double kg_m = 0.0;       ///< CoG above keel [m]
  double kxx_m = 0.0, kyy_m = 0.0, kzz_m = 0.0;  ///< radii of gyration about the CoG [m]
};

/// Everything that defines hydro/: conditions, depths, periods, headings, mesh resolution. The
/// single place where these numbers live (hydro/README.md repeats them).
struct DefaultDatabaseSpec {
  std::vector<DefaultCondition> conditions;
  std::vector<double> water_depths_m;
  std::vector<double> periods_s;       ///< descending order is irrelevant; no duplicates
  std::vector<double> headings_deg;    ///< 0-180 deg (symmetric hulls)
  int panels_length = 0, panels_girth = 0;
  bool infinite_frequency_limit = false;
  bool irregular_frequency_lid = false;
  /// Viscous roll damping for the free-floating drift motions [N m s/rad].
  double roll_damping_Nms_rad = 0.0;
  /// Stem (without directory) of one database, e.g. "nw-ballast-t9.00-h16.5".
  std::string stem(const DefaultCondition& c, double depth_m) const;
};

/// The default database specification.
DefaultDatabaseSpec default_database_spec();

}  // namespace moorspec::bem
