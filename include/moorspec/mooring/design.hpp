// Berth designs: the ship and its loading conditions, the jetty (dolphins, fenders) and the
// mooring lines, read from a JSON design file (format: docs/design-format.md).
//
// Plain objects: everything the statics and response modules use is a public field in SI units.
// A Design is a regular value: copy it freely (optimisation trials, threaded batches).
#pragma once

#include <map>
#include <nlohmann/json_fwd.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "moorspec/core/core.hpp"
#include "moorspec/mooring/mooring.hpp"

namespace moorspec {

/// Mass and hydrostatic properties of the ship in one loading condition.
struct LoadingCondition {
  double displacement_kg = 0.0;
  double draft_m = 0.0;             // mean draft (even keel assumed)
  double kg_m = 0.0;                // centre of gravity above keel
  double lcg_m = 0.0;               // centre of gravity forward of midship (station 10)
  double gm_m = 0.0;                // transverse metacentric height (solid, incl. free-surface correction)
  double gml_m = 0.0;               // longitudinal metacentric height
  double kxx_m = 0.0, kyy_m = 0.0, kzz_m = 0.0;  // radii of gyration in air about the CoG
  double waterplane_area_m2 = 0.0;
  double lcf_m = 0.0;               // centre of flotation forward of midship
  double frontal_windage_m2 = 0.0, lateral_windage_m2 = 0.0;
  // Wind-load geometry (Isherwood 1972 estimate, docs/wind-current.md); <= 0 / -1: not given.
  double lateral_windage_centroid_from_bow_m = 0.0;  // C: centroid of the lateral projection aft of the bow
  double windage_perimeter_m = 0.0;                  // S: perimeter of the lateral projection without waterline
  double superstructure_lateral_area_m2 = 0.0;       // A_SS
  double mast_groups = -1.0;                         // M: distinct groups of masts or king posts
  std::vector<std::string> estimates;  // which values were estimated (and how), for the record
};

/// A point of the ship named by the user (bow, stern, manifold flange, loading-arm envelope corner)
/// whose translations are reported and may carry motion criteria (docs/design-format.md "points").
/// Fixed to the hull: its vector from the CoG follows the loading condition's KG and LCG.
struct ShipPoint {
  std::string name;
  double x_from_midship_m = 0.0;      ///< forward of midship [m]
  double y_from_centreline_m = 0.0;   ///< to port of the centreline [m]
  double z_above_keel_m = 0.0;        ///< above the keel [m]
};

struct Ship {
  std::string name;
  double lpp_m = 0.0, beam_m = 0.0, depth_m = 0.0, loa_m = 0.0;
  double block_coefficient = 0.0, waterplane_coefficient = 0.0;
  LoadingCondition ballast;  // loading 0 %
  LoadingCondition laden;    // loading 100 %
  double manifold_from_midship_m = 0.0;  // manifold forward of midship
  std::vector<ShipPoint> points;         // user-named points (ship.points), besides the manifold

  /// Condition at a loading percentage (0 = ballast, 100 = laden), interpolating every property
  /// linearly in the loading fraction (displacement and draft vary nearly linearly between the two).
  LoadingCondition at_loading(double loading_pct) const;
};

/// Where the ship lies at the berth at zero displacement (the reference position).
struct BerthPlacement {
  double midship_X1_m = 0.0;      // earth X1 of the midship section
  double centreline_X2_m = 0.0;   // earth X2 of the centreline (the hull side touches the fenders)
  std::string side = "starboard";  // side alongside the jetty
};

/// Added mass estimates used for natural periods when no hydrodynamic database is given:
/// a_ii = factor_i * rigid-body inertia M_ii (dimensionless factors).
struct AddedMassEstimate {
  Vec6 factors = Vec6::Zero();
  std::string note;
};

struct PretensionReference {
  double water_level_m = 0.0;  // relative to chart datum
  double loading_pct = 50.0;
};

struct Jetty {
  std::string name;
  double bottom_level_m = 0.0;  // sea bed relative to chart datum (negative below)
  std::vector<Dolphin> dolphins;
  std::vector<Fender> fenders;
};

struct Design {
  std::string file;  // where it was read from (for messages)
  /// The design file's "hydro" field (a database stem or directory), resolved relative to the
  /// design file; "" when absent. One step of the database search path (response/berth_case.hpp).
  std::string hydro_path;
  std::string name;
  double water_density_kg_m3 = units::rho_seawater_kg_m3;
  Ship ship;
  BerthPlacement berth;
  Jetty jetty;
  /// Line and fender types, shared immutably by the segments and fenders that use them: a copy of
  /// the design is independent (nothing reachable from it can be changed through another copy);
  /// change a type with replace_line_type / replace_fender_type, which re-point this design only.
  std::map<std::string, std::shared_ptr<const LineType>> line_types;
  std::map<std::string, std::shared_ptr<const FenderType>> fender_types;
  std::vector<MooringLine> lines;
  PretensionReference pretension_reference;
  AddedMassEstimate added_mass;
  Vec6 viscous_damping = Vec6::Zero();  // additional linear damping per mode [N s/m, N m s/rad]

  int dolphin_index(const std::string& id) const;  // -1 when absent
  /// Replaces the line type `name` (InputError when absent) in this design's table and in every
  /// segment of this design that uses it; other copies keep theirs.
  void replace_line_type(const std::string& name, LineType type);
  /// Same for a fender type.
  void replace_fender_type(const std::string& name, FenderType type);
  /// A copy (kept for callers written before Design became a plain copyable value).
  Design clone() const { return *this; }
};

/// Reads and validates a design file. Every error is an InputError naming the file, the JSON path,
/// and the expected unit or range.
Design load_design(const std::string& path);

/// Same from already parsed JSON (tests); `source` names it in messages.
Design design_from_json(const nlohmann::json& j, const std::string& source);

}  // namespace moorspec
