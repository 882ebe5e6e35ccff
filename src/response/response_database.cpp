// Choosing the hydrodynamic database of a berth condition: one file stem, or a directory of
// databases with JSON sidecars picked by draft and depth, interpolated linearly in draft and in
// depth between stored ones (bilinear when both bracket the ship's).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "moorspec/response/response.hpp"
#include "core/format.hpp"
#include "moorspec/core/option_check.hpp"
#include "moorspec/hydro/wamit.hpp"

namespace moorspec::response {

namespace {

namespace fs = std::filesystem;

std::string num(double v, int precision = 4) { return format::significant(v, precision); }

std::string depth_text(double d) {
  if (std::isnan(d)) return "unknown";
  return std::isfinite(d) ? num(d, 4) + " m" : std::string("deep water");
}

struct Entry {
  std::string stem;
  wamit::Sidecar sidecar;
};

// Distance between depths on a log scale; deep water against a finite depth counts as far.
double depth_distance(double a, double b) {
  if (!std::isfinite(a) && !std::isfinite(b)) return 0.0;
  if (!std::isfinite(a) || !std::isfinite(b)) return 1e3;
  return std::abs(std::log(a / b));
}

template <typename T>
void blend(T& a, const T& b, double t) {
  a = (1 - t) * a + t * b;
}

void blend_table(ModeTable& a, const ModeTable& b, double t) {
  if (a.empty() || b.empty() || a.values.size() != b.values.size()) {
    a = ModeTable{};
    return;
  }
  for (std::size_t i = 0; i < a.values.size(); ++i) blend(a.values[i], b.values[i], t);
}

template <typename T>
void blend_optional(std::optional<T>& a, const std::optional<T>& b, double t) {
  if (a && b)
    *a = (1 - t) * *a + t * *b;
  else
    a.reset();
}

// Same frequency grid (relative 1e-9) and heading grid (1e-9 rad): the tolerance of every blend.
bool same_grid(const std::vector<double>& omega_a, const std::vector<double>& omega_b,
               const std::vector<double>& heading_a, const std::vector<double>& heading_b) {
  if (omega_a.size() != omega_b.size() || heading_a.size() != heading_b.size()) return false;
  for (std::size_t i = 0; i < omega_a.size(); ++i)
    if (std::abs(omega_a[i] - omega_b[i]) > 1e-9 * omega_a[i]) return false;
  for (std::size_t i = 0; i < heading_a.size(); ++i)
    if (std::abs(heading_a[i] - heading_b[i]) > 1e-9) return false;
  return true;
}

bool same_grid(const HydroDatabase& a, const HydroDatabase& b) {
  return same_grid(a.omega_rad_s, b.omega_rad_s, a.heading_rad, b.heading_rad);
}

// QTFs blend only on identical (omega, heading-pair) grids; otherwise the blend drops them (the
// caller's slow drift then falls back to Newman's approximation from the blended mean drift).
void blend_qtf(QuadraticTransferFunction& a, const QuadraticTransferFunction& b, double t) {
  if (a.empty()) return;
  if (b.empty() || a.kind != b.kind || a.heading_pairs != b.heading_pairs || a.values.size() != b.values.size() ||
      !same_grid(a.omega_rad_s, b.omega_rad_s, a.heading_rad, b.heading_rad)) {
    a = QuadraticTransferFunction{};
    return;
  }
  for (std::size_t i = 0; i < a.values.size(); ++i) blend(a.values[i], b.values[i], t);
  for (int m = 0; m < 6; ++m) a.mode_present[m] = a.mode_present[m] && b.mode_present[m];
}

/// Linear interpolation of two databases on the same grid: (1 - t) a + t b.
HydroDatabase interpolate(HydroDatabase a, const HydroDatabase& b, double t) {
  for (std::size_t i = 0; i < a.added_mass.size(); ++i) {
    blend(a.added_mass[i], b.added_mass[i], t);
    blend(a.radiation_damping[i], b.radiation_damping[i], t);
  }
  blend_optional(a.added_mass_zero_frequency, b.added_mass_zero_frequency, t);
  blend_optional(a.added_mass_infinite_frequency, b.added_mass_infinite_frequency, t);
  blend_table(a.excitation, b.excitation, t);
  blend_table(a.excitation_haskind, b.excitation_haskind, t);
  blend_table(a.mean_drift_momentum, b.mean_drift_momentum, t);
  blend_table(a.mean_drift_pressure, b.mean_drift_pressure, t);
  blend_table(a.mean_drift_pressure_body, b.mean_drift_pressure_body, t);
  blend_table(a.mean_drift_control_surface, b.mean_drift_control_surface, t);
  blend_qtf(a.qtf_difference, b.qtf_difference, t);
  blend_qtf(a.qtf_sum, b.qtf_sum, t);
  a.reference_rao = ModeTable{};
  a.has_hydrostatics = a.has_hydrostatics && b.has_hydrostatics;
  blend(a.hydrostatic_stiffness, b.hydrostatic_stiffness, t);
  blend_optional(a.mass_matrix, b.mass_matrix, t);
  blend_optional(a.external_damping, b.external_damping, t);
  blend_optional(a.external_stiffness, b.external_stiffness, t);
  blend_optional(a.centre_of_gravity_m, b.centre_of_gravity_m, t);
  blend_optional(a.centre_of_buoyancy_m, b.centre_of_buoyancy_m, t);
  blend_optional(a.displaced_volume_m3, b.displaced_volume_m3, t);
  a.port_starboard_symmetric = a.port_starboard_symmetric && b.port_starboard_symmetric;
  a.zero_frequency_is_true_limit = a.zero_frequency_is_true_limit && b.zero_frequency_is_true_limit;
  a.source = a.source + " x " + num(1 - t, 3) + " + " + b.source + " x " + num(t, 3);
  return a;
}

void mismatch_warnings(DatabaseChoice& c, std::optional<double> db_draft, double db_depth, double draft_m,
                       double depth_m) {
  if (db_draft && std::abs(*db_draft - draft_m) > 0.05 * draft_m)
    c.warnings.push_back(warning("database_draft_mismatch", "database",
                                 "hydro database draft " + num(*db_draft, 4) + " m differs from the ship's " +
                                     num(draft_m, 4) + " m at this loading",
                                 *db_draft, draft_m, "m"));
  if (!db_draft)
    c.warnings.push_back(warning("database_draft_unknown", "database",
                                 "hydro database states no draft (no sidecar): draft match not checked"));
  if (std::isnan(db_depth))
    c.warnings.push_back(warning("database_depth_unknown", "database", "hydro database states no water depth"));
  else if (depth_distance(db_depth, depth_m) > 0.1)
    c.warnings.push_back(warning("database_depth_mismatch", "database",
                                 "hydro database water depth " + depth_text(db_depth) + " differs from the berth's " +
                                     depth_text(depth_m) + " (solver verification only: shallow-water added mass, "
                                     "damping and excitation differ strongly)",
                                 db_depth, depth_m, "m"));
}

}  // namespace

namespace {

/// The database of one stored depth at the ship's draft: the two drafts that bracket it
/// interpolated linearly when their grids agree, else the nearest draft.
struct AtDepth {
  HydroDatabase database;
  std::string description;
  std::optional<double> draft_m;  ///< the database's draft (the ship's when interpolated)
  double depth_m = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::string> stems;  ///< the stems read (for the ship-match check)
};

AtDepth database_at_depth(const std::vector<const Entry*>& group, double draft_m, Diagnostics& warnings) {
  const Entry* below = nullptr;
  const Entry* above = nullptr;
  const Entry* nearest = group.front();
  for (const Entry* e : group) {
    if (!e->sidecar.draft_m) continue;
    const double d = *e->sidecar.draft_m;
    if (d <= draft_m && (!below || d > *below->sidecar.draft_m)) below = e;
    if (d >= draft_m && (!above || d < *above->sidecar.draft_m)) above = e;
    if (!nearest->sidecar.draft_m || std::abs(d - draft_m) < std::abs(*nearest->sidecar.draft_m - draft_m))
      nearest = e;
  }
  AtDepth out;
  out.depth_m = nearest->sidecar.water_depth_m;
  if (below && above && below != above) {
    HydroDatabase a = wamit::read_database(below->stem), b = wamit::read_database(above->stem);
    if (same_grid(a, b)) {
      const double t = (draft_m - *below->sidecar.draft_m) / (*above->sidecar.draft_m - *below->sidecar.draft_m);
      out.database = interpolate(std::move(a), b, t);
      out.description = "interpolated in draft between " + below->stem + " (draft " + num(*below->sidecar.draft_m) +
                        " m) and " + above->stem + " (draft " + num(*above->sidecar.draft_m) + " m), weight " +
                        num(t, 3) + ", depth " + depth_text(below->sidecar.water_depth_m);
      out.draft_m = draft_m;
      out.stems = {below->stem, above->stem};
      return out;
    }
    warnings.push_back(warning("database_not_interpolated", "database",
                               "databases " + below->stem + " and " + above->stem +
                                   " have different grids: not interpolated, nearest draft used"));
  }
  out.database = wamit::read_database(nearest->stem);
  out.description = nearest->stem + " (draft " +
                    (nearest->sidecar.draft_m ? num(*nearest->sidecar.draft_m) + " m" : std::string("unknown")) +
                    ", depth " + depth_text(nearest->sidecar.water_depth_m) + ")";
  out.draft_m = nearest->sidecar.draft_m;
  out.stems = {nearest->stem};
  return out;
}

std::vector<const Entry*> entries_at_depth(const std::vector<Entry>& entries, double depth_m) {
  std::vector<const Entry*> group;
  auto same = [&](const Entry& e) { return depth_distance(e.sidecar.water_depth_m, depth_m) <= 1e-9; };
  for (const auto& e : entries)
    if (same(e) && e.sidecar.draft_m) group.push_back(&e);
  if (group.empty())
    for (const auto& e : entries)
      if (same(e)) group.push_back(&e);
  return group;
}

/// Picks from a directory: at a stored depth that depth; between two stored (finite) depths the
/// two, each at the ship's draft, interpolated linearly in depth when their grids agree; outside
/// the stored depths the nearest (log scale).
DatabaseChoice choose_from_directory(const std::string& path, const std::vector<Entry>& entries, double draft_m,
                                     double depth_m) {
  DatabaseChoice c;
  double best = std::numeric_limits<double>::infinity(), nearest_depth = std::numeric_limits<double>::quiet_NaN();
  double below = -std::numeric_limits<double>::infinity(), above = std::numeric_limits<double>::infinity();
  for (const auto& e : entries) {
    const double d = e.sidecar.water_depth_m;
    if (depth_distance(d, depth_m) < best) {
      best = depth_distance(d, depth_m);
      nearest_depth = d;
    }
    if (!std::isfinite(d) || !std::isfinite(depth_m)) continue;
    if (d <= depth_m) below = std::max(below, d);
    if (d >= depth_m) above = std::min(above, d);
  }
  const std::string of = ", of " + std::to_string(entries.size()) + " in " + path;
  if (best > 1e-9 && std::isfinite(below) && std::isfinite(above) && below < above) {
    AtDepth a = database_at_depth(entries_at_depth(entries, below), draft_m, c.warnings);
    AtDepth b = database_at_depth(entries_at_depth(entries, above), draft_m, c.warnings);
    if (same_grid(a.database, b.database) && a.draft_m && b.draft_m && std::abs(*a.draft_m - *b.draft_m) < 1e-9) {
      // Linear in depth, as in draft (hydro/ stores every depth on the same grid).
      const double t = (depth_m - below) / (above - below);
      c.database = interpolate(std::move(a.database), b.database, t);
      c.database.water_depth_m = depth_m;
      c.description = "interpolated in depth between " + num(below) + " m [" + a.description + "] and " + num(above) +
                      " m [" + b.description + "], weight " + num(t, 3) + " on the deeper" + of;
      c.stems = a.stems;
      c.stems.insert(c.stems.end(), b.stems.begin(), b.stems.end());
      mismatch_warnings(c, a.draft_m, depth_m, draft_m, depth_m);
      return c;
    }
    c.warnings.push_back(warning("database_not_interpolated", "database",
                                 "databases at depths " + num(below) + " and " + num(above) +
                                     " m have different grids or drafts: not interpolated in depth, nearest depth used"));
  }
  AtDepth n = database_at_depth(entries_at_depth(entries, nearest_depth), draft_m, c.warnings);
  c.database = std::move(n.database);
  c.stems = n.stems;
  c.description = n.description + ", nearest depth" + of;
  mismatch_warnings(c, n.draft_m, n.depth_m, draft_m, depth_m);
  return c;
}

}  // namespace

DatabaseChoice choose_database(const std::string& path, double draft_m, double depth_m) {
  // A water level at or below the sea bed (depth <= 0) used to reach the log of a negative depth
  // and the first element of an empty candidate list.
  if (!(std::isfinite(depth_m) && depth_m > 0.0))
    throw InputError(path, "", "berth water depth " + format_option_value(depth_m) +
                                   " m: the water level must be above the sea bed (depth > 0 m)");
  if (!(std::isfinite(draft_m) && draft_m > 0.0))
    throw InputError(path, "", "ship draft " + format_option_value(draft_m) + " m: must be > 0 m");
  DatabaseChoice c;
  if (fs::is_directory(path)) {
    std::vector<Entry> entries;
    for (const auto& e : fs::directory_iterator(path)) {
      if (e.path().extension() != ".json") continue;
      const std::string stem = (e.path().parent_path() / e.path().stem()).string();
      if (!fs::exists(stem + ".1")) continue;
      entries.push_back({stem, wamit::read_sidecar(e.path().string())});
    }
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.stem < b.stem; });
    if (entries.empty())
      throw InputError(path, "",
                       "no hydro databases in the directory (expected STEM.1 with a STEM.json sidecar); the berth "
                       "databases come from the panel method (moorspec hydro build, hydro solve, hydro build-default), or pass --hydro STEM");
    return choose_from_directory(path, entries, draft_m, depth_m);
  }
  if (!fs::exists(path + ".1"))
    throw InputError(path, "", "neither a directory of hydro databases nor a database stem (no " + path + ".1)");
  c.database = wamit::read_database(path);
  c.stems = {path};
  std::optional<double> draft;
  if (fs::exists(path + ".json")) draft = wamit::read_sidecar(path + ".json").draft_m;
  c.description = path + " (depth " + depth_text(c.database.water_depth_m) + ")";
  mismatch_warnings(c, draft, c.database.water_depth_m, draft_m, depth_m);
  return c;
}

}  // namespace moorspec::response
