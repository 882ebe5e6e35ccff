// One berth case, set up once for every command, study and program that needs it: load the design,
// set the line lengths from the pretension targets, take the berth condition (default: the
// design's pretension reference, the state the design describes), find the hydrodynamic database
// by a documented search path, check that it is of this ship, and record where the added mass
// comes from. The CLI commands (static, response, rao, yaw-estimate, simulate, compare, optimise,
// sweep, yaw-fit), batch, optimisation and validation all start here, so none of them repeats the
// set-up.
//
// Hydro database search (first that applies; docs/design-format.md "hydro"):
//   1. the explicit path (`--hydro STEM|DIR`); "none" means no database (the design's added-mass
//      estimate for natural periods; commands that need excitation refuse it),
//   2. the environment variable MOORSPEC_HYDRO,
//   3. the design file's "hydro" field, relative to the design file,
//   4. share/moorspec/hydro beside the installed executable (<prefix>/bin/../share/moorspec/hydro).
// Nothing is compiled in: a binary finds the same database wherever it was built.
//
// Ship match: the database's sidecar states the ship it was computed for; its displacement and
// draft (and, when the sidecar states them, Lpp and beam) are compared with the design's at the
// condition. A relative difference above `DatabaseMatchOptions::refuse_fraction` is a ModelError
// (code database_mismatch) unless forced; above `warn_fraction` it is a warning.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "moorspec/core/diagnostics.hpp"
#include "moorspec/mooring/design.hpp"
#include "moorspec/mooring/statics.hpp"
#include "moorspec/response/response.hpp"

namespace moorspec::response {

/// Tolerances of the database-to-ship comparison (relative differences [-]).
struct DatabaseMatchOptions {
  /// Above this the database is refused (ModelError database_mismatch) unless `force`. 10 %: a
  /// 10 % larger displacement or draft changes heave/roll added mass and excitation by about as
  /// much, beyond what a preliminary design accepts without saying so.
  double refuse_fraction = 0.10;
  /// Above this a warning names the quantity (the draft interpolation of a database directory
  /// matches the draft exactly; displacement differs by the hull model's form).
  double warn_fraction = 0.03;
  bool force = false;  ///< accept a database beyond refuse_fraction (warned)
  /// The command can run without a database (`--hydro none`: static, the added-mass estimate);
  /// false (batch, response): the refusal message does not offer it.
  bool database_optional = true;
};

/// How the lines meet a condition other than their pretension reference (issue 15).
enum class LineTending {
  /// The lengths set at the design's pretension_reference are kept: tide and loading change the
  /// tensions (the Table B.1 check; what happens between two tending rounds). The default.
  held,
  /// The crew re-tensions: the free segment lengths follow from the pretension targets at the
  /// case's own water level and loading (the tensions are the targets there, up to the reach
  /// limits).
  retensioned,
};

/// "held" or "retensioned".
const char* to_string(LineTending tending);

/// What a case needs to be set up.
struct CaseRequest {
  /// The design file; with `design_json` it only names the design in messages and anchors the
  /// design's relative "hydro" field.
  std::string design_path;
  /// The design document already parsed, possibly modified (an optimisation variant, a yaw-fit
  /// depth): used instead of reading design_path.
  std::optional<nlohmann::json> design_json;
  std::optional<double> water_level_m;  ///< [m] chart datum; default: the pretension reference
  std::optional<double> loading_pct;    ///< [%] 0 ballast .. 100 laden; default: the reference
  /// [m] water depth instead of a water level (level = jetty bottom level + depth); not with water_level_m
  std::optional<double> water_depth_m;
  Vec6 external_force = Vec6::Zero();   ///< [N, N m] earth axes, about the CoG
  /// Database stem or directory; "" = the search path; "none" = no database.
  std::string hydro;
  /// True: a database is required (response, rao): InputError when none is found.
  bool require_database = false;
  /// Pretension lengths: true checks that every line reaches its hook only at the converged
  /// lengths (set_lengths_from_pretension_checked; optimisation variants with stiff lines), false at
  /// every Gauss-Newton iterate (set_lengths_from_pretension's default).
  bool check_reach_at_converged_lengths_only = false;
  /// Lines held at the reference lengths (default) or re-tensioned at the case's condition.
  LineTending tending = LineTending::held;
  DatabaseMatchOptions match;
};

/// A case ready to run.
struct BerthCase {
  nlohmann::json design_json;    ///< the design document as read (optimisation writes variants of it)
  /// Line lengths set from the pretension targets at the design's pretension_reference (held)
  /// or at `condition` (retensioned; design.pretension_reference is then the condition).
  Design design;
  PretensionResult pretension;
  LineTending tending = LineTending::held;
  BerthCondition condition;
  LoadingCondition loading;      ///< at condition.loading_pct
  double water_depth_m = 0.0;    ///< water level - bottom level [m]
  std::optional<DatabaseChoice> database;  ///< empty: no database (added-mass estimate)
  std::string hydro_path;        ///< the stem or directory used ("" without a database)
  std::string hydro_found_by;    ///< "--hydro", "MOORSPEC_HYDRO", "design file", "installed", ""
  /// "hydro database: <description>" or "design estimate (added_mass_factors)".
  std::string added_mass_source;
  Diagnostics warnings;          ///< pretension, database choice and ship match
  /// One line: loading, water level, draft and depth of the case.
  std::string condition_summary() const;
};

/// Sets up a case (see the file comment). InputError for bad files, a level not above the sea bed
/// (the database choice; a draft not less than the depth: the statics' model when run, at /ship);
/// ModelError database_mismatch for a database of another ship (unless forced).
BerthCase prepare_case(const CaseRequest& request);

/// "hydro database used: <description>; berth depth D m, ship draft T m" (code hydro_database_used,
/// severity info) followed by the case's warnings: what a command that runs the case lists first.
Diagnostics case_warnings(const BerthCase& c);

/// Free segment lengths from the pretension targets (set_lengths_from_pretension) without the
/// line-reach check inside the Gauss-Newton iterations (for stiff lines its first guesses can
/// overstretch a line that the converged lengths do not), then the check on the converged lengths
/// at the pretension reference state (InputError naming the line, as load_design).
PretensionResult set_lengths_from_pretension_checked(Design& design);

/// The database search path for a design file (step 2-4 above) ("" when nothing is found);
/// `found_by` receives which step gave it.
std::string default_hydro_path(const std::string& design_path, const std::string& design_hydro_field,
                               std::string* found_by = nullptr);

/// Compares the database's ship with the design at a loading (see the file comment): warnings
/// below the refusal limit; ModelError(database_mismatch) above it unless options.force.
Diagnostics check_database_matches_ship(const DatabaseChoice& choice, const std::string& hydro_path,
                                        const Design& design, const LoadingCondition& loading,
                                        const DatabaseMatchOptions& options = {});

// --- the static case ---------------------------------------------------------------------------

struct StaticCaseResult {
  Equilibrium equilibrium;
  /// Natural periods [s] per mode (inf without restoring): with the database's A(2 pi/T) when the
  /// case has a database, else with the design's added-mass estimate.
  Vec6 natural_periods_s = Vec6::Zero();
  std::optional<NaturalModes> modes;  ///< with a database: periods and damping ratios
  Diagnostics warnings;               ///< the case's, the equilibrium's and the natural periods'
};

/// Equilibrium at the case's condition and the natural periods.
StaticCaseResult run_static_case(const BerthCase& c, const StaticOptions& options = {});

/// The `static --json` object (units in the keys; natural_periods_s an object by mode).
nlohmann::json to_json(const BerthCase& c, const StaticCaseResult& r);
/// The `static` text report (condition line, tables, periods, warnings).
std::string full_report(const BerthCase& c, const StaticCaseResult& r);

// --- the response case -------------------------------------------------------------------------

/// analyse() at the case's condition with its database (InputError when it has none).
ResponseResult run_response_case(const BerthCase& c, const waves::DirectionalSeaState& sea,
                                 const ResponseOptions& options = {});

/// Case warnings followed by the analysis's ("pretension: " and database prefixes kept).
Diagnostics response_case_warnings(const BerthCase& c, const ResponseResult& r);

/// The `response --json` object; `spectra` adds the response spectra.
nlohmann::json to_json(const BerthCase& c, const waves::DirectionalSeaState& sea, const ResponseResult& r,
                       bool spectra = false);
/// The linearisation used: {"method": tangent|equivalent, "maxima": gaussian_force|element_law,
/// "iterations", "converged"} (the `linearisation` key of the response JSON).
nlohmann::json linearisation_json(const LinearisationReport& l);
/// The "environment" object of to_json (wind/current flags, U10, directions, gust spectrum name,
/// coefficient sources, mean loads in kN and kN m, slope stiffness); `simulate --json` reuses it.
nlohmann::json environment_json(const EnvironmentSetup& e);
/// The `response` text report.
std::string full_report(const BerthCase& c, const ResponseResult& r);

// --- moored transfer functions -------------------------------------------------------------------

/// Moored RAOs at the database frequencies: CoG motions, manifold, line tensions and fender forces.
struct MooredRaos {
  Equilibrium equilibrium;
  MotionSystem system;
  NaturalModes modes;
  std::vector<Quantity> quantities;
  Eigen::VectorXd omega_rad_s;           ///< the database's frequencies [rad/s]
  std::vector<double> headings_deg;      ///< the headings reported [deg]
  /// value[h](q, f): complex transfer function of quantity q at omega f for heading h [unit/m]
  std::vector<Eigen::MatrixXcd> value;
  Diagnostics warnings;
};

/// Transfer functions at `headings_deg` (empty: the database's headings) (InputError without a
/// database; ModelError for a heading outside the database's).
MooredRaos run_rao_case(const BerthCase& c, const std::vector<double>& headings_deg,
                        const SystemOptions& options = {});
/// The `rao --json` object (amplitudes m/m, deg/m, kN/m; phases in deg).
nlohmann::json to_json(const BerthCase& c, const MooredRaos& r);
/// The `rao` text report (motion amplitudes per heading, by period).
std::string full_report(const BerthCase& c, const MooredRaos& r);

/// Natural periods as {"surge": T, ...} [s] (null where infinite): the one shape every output uses.
nlohmann::json natural_periods_json(const Vec6& period_s);

/// {"warnings": [messages], "diagnostics": [structured]} merged into `out`.
void add_diagnostics(nlohmann::json& out, const Diagnostics& diagnostics);

}  // namespace moorspec::response
