// The optimisation file (JSON, docs/optimisation.md): design variables named against the design's
// own line groups, dolphins and fenders, the objective over a set of design sea states, the
// constraints with their limits and sources, and the NLopt algorithm settings.
//
// A design point is one number per variable: the value for a continuous variable, the index into
// `choices` for a discrete one. `apply_design_point` turns a point into a design file (JSON) that
// every other command reads, so the design evaluated is exactly the design written.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "moorspec/core/json_input.hpp"
#include "moorspec/mooring/statics.hpp"
#include "moorspec/optimise/spectral_evaluator.hpp"

namespace moorspec::optimise {

enum class VariableKind {
  stiffness_scale,   ///< group:G.stiffness_scale [-]: every segment type of the group's lines, strain / s
                     ///< ("lines.stiffness_scale": every line; likewise lines.pretension_scale)
  tail_length,       ///< group:G.tail_length_m [m]: the fixed-length segments (tails) of the group
  tail_type,         ///< group:G.tail_type (discrete): line type of the tails, from the design or the catalogue
  pretension_t,      ///< group:G.pretension_t [t]: every line of the group gets this target
  pretension_scale,  ///< group:G.pretension_scale [-]: the group's targets times s
  line_count,        ///< group:G.line_count (discrete): keep the first n lines; more copy the last line
  fender_type,       ///< fenders.type or fender:ID.type (discrete)
  dolphin_x,         ///< dolphin:ID.X1_m [m]: hook position along the berth
  dolphin_y,         ///< dolphin:ID.X2_m [m]: hook position off the berthing line
};

struct DesignVariable {
  std::string name;            ///< as written in the file, e.g. "group:breast fwd.stiffness_scale"
  VariableKind kind = VariableKind::stiffness_scale;
  std::string target;          ///< group, fender id ("" = all fenders) or dolphin id
  bool discrete = false;
  double lower = 0, upper = 0;  ///< continuous bounds [unit]
  double baseline = 0;          ///< the design's own value [unit] (discrete: index, -1 if not a choice)
  std::vector<std::string> choices;  ///< discrete: catalogue names or line counts
  std::string unit;
};

enum class ObjectiveQuantity {
  line_utilisation_pct_wll,  ///< (mean + expected 3-h max) / MEG4 WLL [%], worst line of the groups
  line_max_3h_t,             ///< expected 3-h maximum dynamic tension [t], worst line of the groups
  yaw_max_3h_deg,            ///< expected 3-h maximum yaw [deg]
  manifold_surge_max_3h_m,   ///< expected 3-h maximum manifold surge [m]
  manifold_sway_max_3h_m,    ///< expected 3-h maximum manifold sway [m]
};
const char* to_string(ObjectiveQuantity q);

enum class SeaAggregate { worst, expected };  ///< max over sea states / probability-weighted mean

struct ObjectiveTerm {
  ObjectiveQuantity quantity = ObjectiveQuantity::line_utilisation_pct_wll;
  std::vector<std::string> groups;  ///< line terms: these groups only (empty: all lines)
  double weight = 1.0;              ///< of the term divided by its baseline value (terms are made dimensionless)
  SeaAggregate over_sea_states = SeaAggregate::worst;
};

/// A limit with the document it comes from (carried into the output).
struct SourcedLimit {
  double value = 0;  ///< SI
  std::string source;
};

struct ConstraintSpec {
  bool working_load_limit = true;  ///< every line: mean + expected 3-h max <= MEG4 WLL, every sea state
  /// Fender reaction limit per fender [N]; `rated` uses each fender type's rated reaction x units.
  std::optional<SourcedLimit> fender_reaction;
  bool fender_reaction_rated = false;
  std::optional<SourcedLimit> manifold_surge, manifold_sway;  ///< |mean| + expected 3-h max [m]
  /// Table B.1 check: static manifold offsets from the pretension reference over these water
  /// levels and loadings (line lengths fixed), and the static tensions within the WLL.
  std::vector<double> static_water_levels_m, static_loadings_pct;
  std::optional<SourcedLimit> static_manifold_surge, static_manifold_sway;
  /// Natural-period margin: each listed mode's period at least `margin` outside the band holding
  /// `band_energy_fraction` of every sea state's energy.
  std::vector<int> margin_modes;  ///< 0 surge, 1 sway, 5 yaw ...
  double period_margin = 0.0;     ///< [-] (0.1 = 10 %)
  double band_energy_fraction = 0.9;
};

enum class GlobalAlgorithm { none, direct_l, crs2, isres };
enum class LocalAlgorithm { none, cobyla, bobyqa, slsqp };

struct AlgorithmSpec {
  GlobalAlgorithm global = GlobalAlgorithm::direct_l;
  LocalAlgorithm local = LocalAlgorithm::cobyla;
  int max_evaluations = 300;       ///< total over both stages and all discrete combinations
  double max_time_s = 600.0;       ///< wall-clock budget of the whole run
  double global_fraction = 0.6;    ///< share of the evaluations given to the global stage
  unsigned seed = 1;               ///< NLopt's random seed (CRS2, ISRES): same seed, same run
  double xtol_rel = 1e-4;          ///< local stage, on the normalised variables
  double ftol_rel = 1e-6;
  /// Exact (L1) penalty for algorithms without constraints (DIRECT-L, CRS2, BOBYQA): f/f0 +
  /// penalty * sum max(0, g_i), g_i = value/limit - 1.
  double penalty = 20.0;
  double fd_step = 1e-4;           ///< relative step of the finite-difference gradient (SLSQP)
  int max_discrete_combinations = 64;
};
const char* to_string(GlobalAlgorithm a);
const char* to_string(LocalAlgorithm a);
GlobalAlgorithm parse_global_algorithm(const std::string& word, const std::string& where);
LocalAlgorithm parse_local_algorithm(const std::string& word, const std::string& where);

struct OptimisationSpec {
  std::string file;
  BerthCondition berth;                  ///< water level, loading of the spectral runs
  std::vector<DesignSeaState> seas;      ///< may be empty here when given by --seas
  std::vector<DesignVariable> variables;
  std::vector<ObjectiveTerm> objective;
  ConstraintSpec constraints;
  AlgorithmSpec algorithm;
  double frequency_step_rad_s = 0.004;
  nlohmann::json catalogue_line_types = nlohmann::json::object();
  nlohmann::json catalogue_fender_types = nlohmann::json::object();
};

/// Reads and validates an optimisation file against the design (its JSON): unknown group, fender,
/// dolphin or variable name, missing catalogue entry, infeasible bounds (lower >= upper, or a
/// bound outside the variable's physical range) are InputErrors naming the JSON path.
OptimisationSpec read_optimisation_spec(const std::string& path, const nlohmann::json& design_json,
                                        const std::string& design_file);
OptimisationSpec optimisation_spec_from_json(const nlohmann::json& spec, const std::string& source,
                                             const nlohmann::json& design_json, const std::string& design_file);

/// Design sea states from {"sea_states": [...]} or {"scatter": {...}} (docs/optimisation.md).
/// InputError for an empty set or probabilities that do not sum to a positive number.
std::vector<DesignSeaState> read_design_sea_states(const JsonView& view);
std::vector<DesignSeaState> read_design_sea_states_file(const std::string& path);

/// Parses one variable name against the design ("group:G.stiffness_scale", "dolphin:B.X1_m", ...)
/// and fills kind, target, unit, discreteness and the design's baseline value. InputError (at
/// `where`) for an unknown name, group, dolphin or fender.
DesignVariable parse_variable_name(const std::string& name, const nlohmann::json& design_json,
                                   const std::string& file, const std::string& where);

/// The design point of the design itself (baseline values; a discrete variable whose design value
/// is not among its choices takes choice 0, reported by the caller).
std::vector<double> baseline_point(const OptimisationSpec& spec);

/// The design file for a design point: the catalogue entries used are copied into the design's
/// line_types / fender_types, scaled line types are added as "TYPE@GROUP", lines are removed or
/// copied for line counts. The result is read by load_design / design_from_json like any design.
nlohmann::json apply_design_point(const nlohmann::json& design_json, const OptimisationSpec& spec,
                                  const std::vector<double>& point);

/// Readable value of variable i at a point ("0.73", "tail-80mm", "3").
nlohmann::json variable_value_json(const DesignVariable& v, double value);

}  // namespace moorspec::optimise
