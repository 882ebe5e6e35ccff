// One berth case for every command and study (see include/moorspec/response/berth_case.hpp).
#include "moorspec/response/berth_case.hpp"

#include <array>
#include <cmath>
#include <map>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unistd.h>

#include "core/format.hpp"
#include "moorspec/core/json_input.hpp"
#include "moorspec/core/json_output.hpp"
#include "moorspec/environment/gust.hpp"
#include "moorspec/hydro/wamit.hpp"

namespace moorspec::response {

namespace {

namespace fs = std::filesystem;
using format::fixed;
using format::pad;
std::string num(double v, int precision = 4) { return format::significant(v, precision); }

bool holds_database(const std::string& path) {
  std::error_code ec;
  return !path.empty() && (fs::is_directory(path, ec) || fs::exists(path + ".1", ec));
}

// <prefix>/bin/moorspec -> <prefix>/share/moorspec/hydro (Linux: /proc/self/exe).
std::string installed_hydro_directory() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return (exe.parent_path().parent_path() / "share" / "moorspec" / "hydro").string();
}

double relative_difference(double a, double b) {
  const double s = std::max(std::abs(a), std::abs(b));
  return s > 0 ? std::abs(a - b) / s : 0.0;
}

double database_displacement_kg(const HydroDatabase& db) {
  if (db.mass_matrix) return (*db.mass_matrix)(0, 0);
  if (db.displaced_volume_m3) return db.rho_kg_m3 * *db.displaced_volume_m3;
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

std::string default_hydro_path(const std::string& design_path, const std::string& design_hydro_field,
                               std::string* found_by) {
  (void)design_path;  // the design's field is already resolved relative to its file
  auto found = [&](const std::string& path, const char* how) {
    if (found_by) *found_by = how;
    return path;
  };
  if (const char* env = std::getenv("MOORSPEC_HYDRO"); env && *env) return found(env, "MOORSPEC_HYDRO");
  if (!design_hydro_field.empty()) return found(design_hydro_field, "design file");
  const std::string installed = installed_hydro_directory();
  if (holds_database(installed)) return found(installed, "installed");
  if (found_by) found_by->clear();
  return {};
}

Diagnostics check_database_matches_ship(const DatabaseChoice& choice, const std::string& hydro_path,
                                        const Design& design, const LoadingCondition& loading,
                                        const DatabaseMatchOptions& o) {
  Diagnostics out;
  struct Compared {
    const char* quantity;
    double database, design;
    const char* unit;
  };
  std::vector<Compared> compared;
  const double m_db = database_displacement_kg(choice.database);
  if (std::isfinite(m_db)) compared.push_back({"displacement", m_db / 1000.0, loading.displacement_kg / 1000.0, "t"});
  // Draft (and Lpp, beam when stated) from the sidecars of the stems read (blended like the data).
  if (choice.stems.size() == 1) {
    std::error_code ec;
    if (fs::exists(choice.stems[0] + ".json", ec)) {
      const wamit::Sidecar sc = wamit::read_sidecar(choice.stems[0] + ".json");
      if (sc.draft_m) compared.push_back({"draft", *sc.draft_m, loading.draft_m, "m"});
    }
  }
  // (Blended stems bracket the ship's draft by construction: the draft matches.)
  for (const auto& c : compared) {
    const double d = relative_difference(c.database, c.design);
    const std::string text = std::string("hydro database ") + c.quantity + " " + num(c.database, 6) + " " + c.unit +
                             " differs from the design's " + num(c.design, 6) + " " + c.unit + " by " +
                             num(100 * d, 3) + " % (" + hydro_path + ")";
    if (d > o.refuse_fraction && !o.force)
      throw ModelError(ModelErrorCode::database_mismatch,
                       text + ": the database is of another ship or loading (refused above " +
                           num(100 * o.refuse_fraction, 3) +
                           " %); build one for this design (moorspec hydro build), " +
                           (o.database_optional ? "give --hydro none for the design's added-mass estimate, " : "") +
                           "or --force-hydro to use it anyway");
    if (d > o.refuse_fraction)
      out.push_back(warning("database_mismatch", "database", text + " (above the refusal limit, forced)", d,
                            o.refuse_fraction, "-"));
    else if (d > o.warn_fraction)
      out.push_back(warning("database_mismatch", "database", text, d, o.warn_fraction, "-"));
  }
  (void)design;
  return out;
}

const char* to_string(LineTending tending) { return tending == LineTending::held ? "held" : "retensioned"; }

std::string BerthCase::condition_summary() const {
  const std::string lines =
      tending == LineTending::retensioned
          ? "lines re-tensioned to their pretensions at this condition"
          : "lines held at their lengths of the pretension reference (loading " +
                fixed(design.pretension_reference.loading_pct, 0) + " %, water level " +
                fixed(design.pretension_reference.water_level_m, 2) + " m)";
  return "loading " + fixed(condition.loading_pct, 0) + " % (draft " + fixed(loading.draft_m, 2) +
         " m, displacement " + fixed(loading.displacement_kg / 1000.0, 0) + " t), water level " +
         fixed(condition.water_level_m, 2) + " m above chart datum, depth " + fixed(water_depth_m, 2) + " m; " + lines +
         "; added mass: " + added_mass_source;
}

PretensionResult set_lengths_from_pretension_checked(Design& design) {
  StaticOptions o;
  o.check_line_lengths = false;
  PretensionResult pre = set_lengths_from_pretension(design, o);
  BerthCondition ref;
  ref.water_level_m = design.pretension_reference.water_level_m;
  ref.loading_pct = design.pretension_reference.loading_pct;
  MooringModel(design, ref).check_line_lengths();
  return pre;
}

BerthCase prepare_case(const CaseRequest& request) {
  BerthCase c;
  c.design_json = request.design_json ? *request.design_json : parse_json_file(request.design_path);
  c.design = design_from_json(c.design_json, request.design_path);
  c.condition.water_level_m = request.water_level_m.value_or(c.design.pretension_reference.water_level_m);
  if (request.water_depth_m) {
    if (request.water_level_m)
      throw InputError("<command line>", "--depth", "give a water depth or a water level, not both");
    c.condition.water_level_m = c.design.jetty.bottom_level_m + *request.water_depth_m;
  }
  c.condition.loading_pct = request.loading_pct.value_or(c.design.pretension_reference.loading_pct);
  c.condition.external_force = request.external_force;
  // Re-tensioned lines: the pretension targets hold at this condition, so it is the reference of
  // the inverse problem (its reach checks and messages then name this condition).
  c.tending = request.tending;
  if (c.tending == LineTending::retensioned) {
    c.design.pretension_reference.water_level_m = c.condition.water_level_m;
    c.design.pretension_reference.loading_pct = c.condition.loading_pct;
    // The document too: what is rebuilt from it (sweep and optimisation variants, a written
    // optimised design) is re-tensioned at this condition as well.
    nlohmann::json& reference = c.design_json["pretension_reference"];
    if (!reference.is_object()) reference = nlohmann::json::object();
    reference["water_level_m"] = c.condition.water_level_m;
    reference["loading_pct"] = c.condition.loading_pct;
  }
  c.pretension = request.check_reach_at_converged_lengths_only ? set_lengths_from_pretension_checked(c.design)
                                                               : set_lengths_from_pretension(c.design);
  append(c.warnings, c.pretension.warnings, "pretension: ");
  c.loading = c.design.ship.at_loading(c.condition.loading_pct);
  c.water_depth_m = c.condition.water_level_m - c.design.jetty.bottom_level_m;
  c.added_mass_source = "design estimate (added_mass_factors)";

  std::string path;
  if (request.hydro == "none") {
    if (request.require_database)
      throw InputError("<command line>", "--hydro", "this command needs a hydro database (not \"none\")");
    return c;
  }
  if (!request.hydro.empty()) {
    path = request.hydro;
    c.hydro_found_by = "--hydro";
  } else {
    path = default_hydro_path(request.design_path, c.design.hydro_path, &c.hydro_found_by);
  }
  if (path.empty() || (!holds_database(path) && c.hydro_found_by != "--hydro" && !request.require_database)) {
    if (request.require_database)
      throw InputError("<command line>", "--hydro",
                       "no hydro database found: give --hydro STEM|DIR, set MOORSPEC_HYDRO, add \"hydro\" to the "
                       "design file, or install one in <prefix>/share/moorspec/hydro");
    c.warnings.push_back(warning("no_database", "database",
                                 path.empty() ? "no hydro database found (--hydro, MOORSPEC_HYDRO, the design's "
                                                "\"hydro\" field, share/moorspec/hydro): natural periods use the "
                                                "design's added-mass estimate"
                                              : "no hydro database in " + path + " (" + c.hydro_found_by +
                                                    "): natural periods use the design's added-mass estimate"));
    return c;
  }
  c.database = choose_database(path, c.loading.draft_m, c.water_depth_m);
  c.hydro_path = path;
  append(c.warnings, c.database->warnings);
  DatabaseMatchOptions match = request.match;
  if (request.require_database) match.database_optional = false;  // --hydro none is no way out here
  append(c.warnings, check_database_matches_ship(*c.database, path, c.design, c.loading, match));
  c.added_mass_source = "hydro database: " + c.database->description + " (found by " + c.hydro_found_by + ")";
  return c;
}

// --- static ----------------------------------------------------------------------------------------

StaticCaseResult run_static_case(const BerthCase& c, const StaticOptions& options) {
  StaticCaseResult r;
  const MooringModel model(c.design, c.condition);
  r.equilibrium = solve_equilibrium(model, options);
  r.warnings = c.warnings;
  append(r.warnings, r.equilibrium.warnings);
  std::vector<std::string> notes;
  if (c.database) {
    const MotionSystem system = make_motion_system(c.design, r.equilibrium, c.database->database);
    append(r.warnings, system.warnings);
    r.modes = natural_modes(c.database->database, system);
    r.natural_periods_s = r.modes->period_s;
    notes = r.modes->notes;
  } else {
    const Equilibrium& eq = r.equilibrium;
    r.natural_periods_s = natural_periods_s(eq.mass + eq.added_mass_estimate,
                                            eq.mooring_stiffness + eq.hydrostatic_stiffness, &notes);
  }
  for (const auto& n : notes) r.warnings.push_back(warning("natural_period", "natural periods", "natural periods: " + n));
  return r;
}

nlohmann::json natural_periods_json(const Vec6& period_s) {
  nlohmann::json per = nlohmann::json::object();
  for (int k = 0; k < 6; ++k)
    per[kModeNames[k]] = std::isfinite(period_s[k]) ? nlohmann::json(period_s[k]) : nlohmann::json(nullptr);
  return per;
}

void add_diagnostics(nlohmann::json& out, const Diagnostics& diagnostics) {
  out["warnings"] = messages(diagnostics);
  out["diagnostics"] = diagnostics_json(diagnostics);
}

namespace {

// The keys every case output starts with: the design, the condition, the added-mass source.
nlohmann::json case_json(const BerthCase& c) {
  nlohmann::json out;
  out["design"] = c.design.file;
  out["water_level_m"] = c.condition.water_level_m;
  out["loading_pct"] = c.condition.loading_pct;
  out["draft_m"] = c.loading.draft_m;
  out["water_depth_m"] = c.water_depth_m;
  out["displacement_t"] = c.loading.displacement_kg / 1000.0;
  out["line_tending"] = to_string(c.tending);
  out["pretension_reference"] = {{"water_level_m", c.design.pretension_reference.water_level_m},
                                 {"loading_pct", c.design.pretension_reference.loading_pct}};
  out["hydro"] = c.database ? nlohmann::json(c.database->description) : nlohmann::json(nullptr);
  out["hydro_found_by"] = c.hydro_found_by;
  out["added_mass_source"] = c.added_mass_source;
  return out;
}

}  // namespace

nlohmann::json to_json(const BerthCase& c, const StaticCaseResult& r) {
  const Equilibrium& eq = r.equilibrium;
  nlohmann::json out = case_json(c);
  nlohmann::json e;
  const char* keys[6] = {"surge_m", "sway_m", "heave_m", "roll_deg", "pitch_deg", "yaw_deg"};
  for (int k = 0; k < 6; ++k) e[keys[k]] = k < 3 ? eq.displacement[k] : units::to_deg(eq.displacement[k]);
  out["equilibrium"] = e;
  out["iterations"] = eq.iterations;
  nlohmann::json lines = nlohmann::json::array();
  for (const auto& s : eq.lines)
    lines.push_back({{"id", s.id}, {"group", s.group}, {"tension_kN", s.tension_N / units::kN},
                     {"tension_t", units::N_to_tonnef(s.tension_N)}, {"utilisation_pct_mbl", s.utilisation_pct_mbl},
                     {"utilisation_pct_wll", s.utilisation_pct_wll},
                     {"horizontal_angle_deg", s.horizontal_angle_deg}, {"vertical_angle_deg", s.vertical_angle_deg},
                     {"length_m", s.distance_m}, {"unstretched_length_m", s.unstretched_length_m},
                     {"axial_stiffness_kN_per_m", s.axial_stiffness_N_m / units::kN}, {"slack", s.slack}});
  out["lines"] = lines;
  nlohmann::json fenders = nlohmann::json::array();
  for (const auto& f : eq.fenders)
    fenders.push_back({{"id", f.id}, {"force_kN", f.force_N / units::kN}, {"force_t", units::N_to_tonnef(f.force_N)},
                       {"deflection_m", f.deflection_m}, {"in_contact", f.in_contact},
                       {"stiffness_kN_per_m", f.stiffness_N_m / units::kN},
                       {"friction_capacity_kN", f.friction_capacity_N / units::kN},
                       {"utilisation_pct_rated", f.utilisation_pct_rated}});
  out["fenders"] = fenders;
  out["mooring_stiffness"] = matrix_json(eq.mooring_stiffness);
  out["mooring_stiffness_b4"] = matrix_json(eq.mooring_stiffness_b4);
  out["hydrostatic_stiffness"] = matrix_json(eq.hydrostatic_stiffness);
  out["stiffness_units"] =
      "SI: N/m, N/rad (= N m/m), N m/rad; rows/cols surge, sway, heave, roll, pitch, yaw about the CoG";
  out["natural_periods_s"] = natural_periods_json(r.natural_periods_s);
  out["natural_periods_added_mass"] = c.added_mass_source;
  if (r.modes) {
    nlohmann::json zeta;
    for (int i = 0; i < 6; ++i) zeta[kModeNames[i]] = r.modes->damping_ratio[i];
    out["damping_ratio"] = zeta;
  }
  add_diagnostics(out, r.warnings);
  return out;
}

std::string full_report(const BerthCase& c, const StaticCaseResult& r) {
  const Equilibrium& eq = r.equilibrium;
  std::ostringstream o;
  o << "Equilibrium at " << c.condition_summary() << "\n";
  o << "  surge " << fixed(eq.displacement[0], 3) << " m  sway " << fixed(eq.displacement[1], 3) << " m  heave "
    << fixed(eq.displacement[2], 3) << " m  roll " << fixed(units::to_deg(eq.displacement[3]), 3) << " deg  pitch "
    << fixed(units::to_deg(eq.displacement[4]), 3) << " deg  yaw " << fixed(units::to_deg(eq.displacement[5]), 3)
    << " deg\n\n";
  o << " line  group         tension_t  tension_kN  %MBL   horiz_deg  vert_deg  k_kN/m\n";
  for (const auto& s : eq.lines) {
    pad(o, std::to_string(s.id), 5);
    o << "  ";
    pad(o, s.group, 12, true);
    pad(o, fixed(units::N_to_tonnef(s.tension_N), 2), 10);
    pad(o, fixed(s.tension_N / units::kN, 1), 12);
    pad(o, fixed(s.utilisation_pct_mbl, 1), 7);
    pad(o, fixed(s.horizontal_angle_deg, 1), 11);
    pad(o, fixed(s.vertical_angle_deg, 1), 10);
    pad(o, fixed(s.axial_stiffness_N_m / units::kN, 0), 9);
    o << (s.slack ? "  SLACK" : "") << "\n";
  }
  o << "\n fender  force_t  deflection_m  contact  %rated\n";
  for (const auto& f : eq.fenders) {
    pad(o, f.id, 7);
    pad(o, fixed(units::N_to_tonnef(f.force_N), 2), 9);
    pad(o, fixed(f.deflection_m, 4), 14);
    o << "  " << (f.in_contact ? "yes    " : "NO     ");
    pad(o, fixed(f.utilisation_pct_rated, 1), 7);
    o << "\n";
  }
  o << "\n natural periods [s]:";
  for (int k = 0; k < 6; ++k) o << " " << kModeNames[k] << " " << fixed(r.natural_periods_s[k], 1);
  o << "\n k66 = " << fixed(eq.mooring_stiffness(5, 5) / 1e9, 1) << " GN m/rad (B.4: "
    << fixed(eq.mooring_stiffness_b4(5, 5) / 1e9, 1) << ")\n";
  for (const auto& w : r.warnings) o << " warning: " << w.message << "\n";
  return o.str();
}

// --- response ----------------------------------------------------------------------------------------

ResponseResult run_response_case(const BerthCase& c, const waves::DirectionalSeaState& sea,
                                 const ResponseOptions& options) {
  if (!c.database)
    throw InputError("<command line>", "--hydro", "the response needs a hydro database (none found or \"none\")");
  return analyse(c.design, c.condition, c.database->database, sea, options);
}

namespace {
std::string database_used(const BerthCase& c) {
  return "hydro database used: " + (c.database ? c.database->description : std::string("none")) + "; berth depth " +
         fixed(c.water_depth_m, 2) + " m, ship draft " + fixed(c.loading.draft_m, 2) + " m";
}
}  // namespace

Diagnostics case_warnings(const BerthCase& c) {
  Diagnostics w{note("hydro_database_used", "database", database_used(c))};
  append(w, c.warnings);
  return w;
}

Diagnostics response_case_warnings(const BerthCase& c, const ResponseResult& r) {
  Diagnostics w{note("hydro_database_used", "database",
                     database_used(c) + "; hydrostatics from the " + r.system.hydrostatics_source)};
  append(w, c.warnings);
  append(w, r.warnings);
  return w;
}

namespace {

double deg_if_rotation(const Quantity& q, double v) { return q.unit == "rad" ? units::to_deg(v) : v; }
const char* form_name(MaximumForm f) { return f == MaximumForm::eq_6_4_narrow_band ? "eq. 6.4" : "eq. 6.5"; }

nlohmann::json motion_json(const QuantityResult& r) {
  const Quantity& q = r.quantity;
  auto c = [&](double v) { return deg_if_rotation(q, v); };
  return {{"unit", q.unit == "rad" ? "deg" : q.unit},
          {"mean", c(q.mean)},
          {"std", c(r.combined.std)},
          {"std_wave_frequency", c(r.wave_frequency.std)},
          {"std_low_frequency", c(r.low_frequency.std)},
          {"std_wind", c(r.wind_low_frequency.std)},
          {"significant", c(r.combined.significant)},
          {"significant_double_amplitude", c(2 * r.combined.significant)},
          {"tz_s", r.combined.tz_s},
          {"cycles_10min", r.combined.cycles_per_interval},
          {"most_probable_max_10min", c(r.combined.most_probable_max)},
          {"mean_max_10min", c(r.combined.mean_max_interval)},
          {"std_max_10min", c(r.combined.std_max_interval)},
          {"max_3h", c(r.combined.max_duration)},
          {"max_3h_form", form_name(r.combined.form)},
          {"mpm_3h_rss", c(r.rss_extreme)},
          {"mpm_3h_dnv", c(r.dnv_extreme)}};
}

nlohmann::json force_json(const QuantityResult& r) {
  const Quantity& q = r.quantity;
  auto kn = [](double v) { return v / units::kN; };
  auto t = [](double v) { return units::N_to_tonnef(v); };
  nlohmann::json j = {{"name", q.name},
                      {"mean_kN", kn(q.mean)},
                      {"mean_t", t(q.mean)},
                      {"std_kN", kn(r.combined.std)},
                      {"std_t", t(r.combined.std)},
                      {"std_wave_frequency_kN", kn(r.wave_frequency.std)},
                      {"std_low_frequency_kN", kn(r.low_frequency.std)},
                      {"std_wind_kN", kn(r.wind_low_frequency.std)},
                      {"max_3h_wave_frequency_t", t(r.wave_frequency.max_duration)},
                      {"max_3h_wind_t", t(r.wind_low_frequency.max_duration)},
                      {"mean_max_10min_wind_t", t(r.wind_low_frequency.mean_max_interval)},
                      {"significant_t", t(r.combined.significant)},
                      {"tz_s", r.combined.tz_s},
                      {"cycles_10min", r.combined.cycles_per_interval},
                      {"mean_max_10min_t", t(r.combined.mean_max_interval)},
                      {"std_max_10min_t", t(r.combined.std_max_interval)},
                      {"max_3h_t", t(r.combined.max_duration)},
                      {"max_3h_kN", kn(r.combined.max_duration)},
                      {"max_3h_form", form_name(r.combined.form)},
                      {"max_3h_total_t", t(q.mean + r.combined.max_duration)},
                      {"mpm_3h_rss_t", t(r.rss_extreme)},
                      {"mpm_3h_dnv_t", t(r.dnv_extreme)}};
  if (q.kind == QuantityKind::line) {
    j["id"] = q.index + 1;
    j["mbl_kN"] = kn(q.mbl_N);
    j["utilisation_pct_mbl"] = q.mbl_N > 0 ? 100.0 * (q.mean + r.combined.max_duration) / q.mbl_N : 0.0;
    j["wll_kN"] = kn(q.limit_N);
    j["utilisation_pct_wll"] = q.limit_N > 0 ? 100.0 * (q.mean + r.combined.max_duration) / q.limit_N : 0.0;
  } else if (q.kind == QuantityKind::fender) {
    j["rated_reaction_kN"] = kn(q.limit_N);
    j["utilisation_pct_rated"] = q.limit_N > 0 ? 100.0 * (q.mean + r.combined.max_duration) / q.limit_N : 0.0;
  }
  return j;
}

/// Output scale and unit suffix of a quantity: m as is, rad -> deg, N -> kN.
double output_scale(const Quantity& q) { return q.unit == "rad" ? 1.0 / units::deg : (q.unit == "N" ? 1.0 / units::kN : 1.0); }
std::string output_unit(const Quantity& q) { return q.unit == "rad" ? "deg" : (q.unit == "N" ? "kN" : q.unit); }

/// Every named point's translations by point and axis, units in the keys, plus the horizontal
/// resultant's bounds (criteria::PointMeasure; here from the same formula).
nlohmann::json point_translations_json(const ResponseResult& r) {
  nlohmann::json out = nlohmann::json::object();
  std::map<std::string, std::array<const QuantityResult*, 3>> by_point;
  std::vector<std::string> order;
  for (const auto& q : r.quantities) {
    if (q.quantity.kind != QuantityKind::point) continue;
    const std::size_t dot = q.quantity.name.rfind('.');
    if (dot == std::string::npos || dot + 2 != q.quantity.name.size()) continue;
    const std::string name = q.quantity.name.substr(0, dot);
    const int axis = q.quantity.name[dot + 1] - 'x';
    if (axis < 0 || axis > 2) continue;
    if (!by_point.count(name)) order.push_back(name), by_point[name] = {nullptr, nullptr, nullptr};
    by_point[name][static_cast<std::size_t>(axis)] = &q;
  }
  const char* axes[3] = {"x", "y", "z"};
  for (const auto& name : order) {
    nlohmann::json p;
    for (int k = 0; k < 3; ++k) {
      const QuantityResult* q = by_point[name][static_cast<std::size_t>(k)];
      if (!q) continue;
      p[axes[k]] = {{"std_m", q->combined.std},
                    {"std_wave_frequency_m", q->wave_frequency.std},
                    {"std_low_frequency_m", q->low_frequency.std},
                    {"mean_max_10min_m", q->combined.mean_max_interval},
                    {"max_3h_m", q->combined.max_duration},
                    {"max_3h_form", form_name(q->combined.form)}};
    }
    const QuantityResult *x = by_point[name][0], *y = by_point[name][1];
    if (x && y) {
      double lower = 0, bound = 0;
      horizontal_maximum_bounds(x->combined.std, x->combined.tz_s, x->combined.max_duration, y->combined.std,
                                y->combined.tz_s, y->combined.max_duration, r.duration_s, &lower, &bound);
      p["horizontal"] = {{"max_3h_lower_bound_m", lower}, {"max_3h_upper_bound_m", bound},
                         {"how", "resultant sqrt(x^2 + y^2): lower bound max(E max x, E max y); upper bound "
                                 "sqrt(E[X^2] + E[Y^2]), X, Y the largest of 2N Rayleigh amplitudes of |x|, |y| (eq. 6.3)"}};
    }
    out[name] = p;
  }
  return out;
}

/// Per wave system: each quantity's wave-frequency std and share of the variance, and the slow
/// drift of the system alone (units in the keys: m, deg, kN).
nlohmann::json components_json(const ResponseResult& r) {
  nlohmann::json list = nlohmann::json::array();
  const std::size_t nq = r.quantities.size();
  std::vector<double> wf_total(nq, 0.0), sd_total(nq, 0.0);
  for (const auto& s : r.systems)
    for (std::size_t q = 0; q < nq && q < s.wave_frequency_variance.size(); ++q) wf_total[q] += s.wave_frequency_variance[q];
  for (std::size_t q = 0; q < nq && q < r.slow_drift_remainder_variance.size(); ++q) {
    sd_total[q] = r.slow_drift_remainder_variance[q];
    for (const auto& s : r.systems) sd_total[q] += s.slow_drift_variance[q];
  }
  auto pct = [](double part, double total) { return total > 0 ? 100.0 * part / total : 0.0; };
  for (const auto& s : r.systems) {
    nlohmann::json c = {{"label", s.label}, {"hs_m", s.hs_m}, {"tp_s", s.tp_s}, {"direction_deg", s.direction_deg}};
    nlohmann::json qs;
    for (std::size_t q = 0; q < nq && q < s.wave_frequency_variance.size(); ++q) {
      const Quantity& quantity = r.quantities[q].quantity;
      const double scale = output_scale(quantity);
      const std::string u = output_unit(quantity);
      nlohmann::json e = {{"std_wave_frequency_" + u, scale * std::sqrt(std::max(0.0, s.wave_frequency_variance[q]))},
                          {"share_wave_frequency_variance_pct", pct(s.wave_frequency_variance[q], wf_total[q])}};
      if (q < s.slow_drift_variance.size()) {
        e["std_slow_drift_alone_" + u] = scale * std::sqrt(std::max(0.0, s.slow_drift_variance[q]));
        e["share_slow_drift_variance_pct"] = pct(s.slow_drift_variance[q], sd_total[q]);
      }
      qs[quantity.name] = e;
    }
    c["quantities"] = qs;
    list.push_back(c);
  }
  return list;
}

/// Width of the name column of the text tables: the longest motion or point name + 2 (at least 14).
int name_width(const ResponseResult& r) {
  std::size_t w = 12;
  for (const auto& q : r.quantities) w = std::max(w, q.quantity.name.size());
  return static_cast<int>(w) + 2;
}

/// Compact table of the wave systems' shares: per quantity the wave-frequency std of each system
/// alone and its share of the variance (m, deg, t).
std::string components_text(const ResponseResult& r) {
  if (r.systems.empty()) return "";
  std::ostringstream o;
  o << "\n wave systems: wave-frequency std of each alone [m, deg, t] and share of the variance [%]";
  if (!r.systems.front().slow_drift_variance.empty()) o << "; slow drift of each alone in the JSON (components[])";
  o << "\n";
  o << "  ";
  const int width = name_width(r);
  pad(o, "quantity", width, true);
  for (const auto& s : r.systems) {
    pad(o, s.label.substr(0, 12) + " Hs " + fixed(s.hs_m, 2) + " Tp " + fixed(s.tp_s, 1) + " dir " + fixed(s.direction_deg, 0),
        36, true);
  }
  o << "\n";
  for (std::size_t q = 0; q < r.quantities.size(); ++q) {
    const Quantity& quantity = r.quantities[q].quantity;
    double total = 0;
    for (const auto& s : r.systems) total += q < s.wave_frequency_variance.size() ? s.wave_frequency_variance[q] : 0.0;
    const double scale = quantity.unit == "N" ? units::N_to_tonnef(1.0) : output_scale(quantity);
    o << "  ";
    pad(o, quantity.name, width, true);
    for (const auto& s : r.systems) {
      const double v = q < s.wave_frequency_variance.size() ? s.wave_frequency_variance[q] : 0.0;
      std::string cell = fixed(scale * std::sqrt(std::max(0.0, v)), 3) + " (" + fixed(total > 0 ? 100 * v / total : 0.0, 1) + " %)";
      pad(o, cell, 36, true);
    }
    o << "\n";
  }
  return o.str();
}

}  // namespace

nlohmann::json environment_json(const EnvironmentSetup& e) {
  auto loads = [](const Vec6& f) {
    return nlohmann::json{{"surge_kN", f[0] / units::kN}, {"sway_kN", f[1] / units::kN},
                          {"roll_kNm", f[3] / units::kN}, {"yaw_kNm", f[5] / units::kN}};
  };
  nlohmann::json j;
  j["wind"] = e.wind;
  j["current"] = e.current;
  if (e.wind) {
    j["wind_speed_10m_m_s"] = e.wind_speed_10m_m_s;
    j["wind_direction_deg"] = units::to_deg(e.load_case.wind.direction_rad);
    j["gust_spectrum"] = environment::gust_spectrum_name(e.load_case.wind.spectrum);
    j["gust_admittance"] = environment::gust_admittance_name(e.load_case.wind.admittance);
    j["wind_coefficients"] = e.load_case.wind_coefficients.source;
    j["mean_wind_load"] = loads(e.wind_load);
  }
  if (e.current) {
    j["current_speed_m_s"] = e.load_case.current.speed_m_s;
    j["current_direction_deg"] = units::to_deg(e.load_case.current.direction_rad);
    j["current_coefficients"] = e.load_case.current_coefficients.source;
    j["mean_current_load"] = loads(e.current_load);
    j["current_linear_damping"] = e.load_case.current.linear_damping;
  }
  j["yaw_stiffness_from_coefficient_slope_kNm_per_rad"] = e.stiffness(5, 5) / units::kN;
  return j;
}

nlohmann::json linearisation_json(const LinearisationReport& l) {
  return {{"method", l.method == MooringLinearisation::equivalent ? "equivalent" : "tangent"},
          {"maxima", l.maxima == ElementMaxima::element_law ? "element_law" : "gaussian_force"},
          {"iterations", l.iterations},
          {"converged", l.converged}};
}

nlohmann::json to_json(const BerthCase& c, const waves::DirectionalSeaState& sea, const ResponseResult& r,
                       bool spectra) {
  nlohmann::json out = case_json(c);
  out["hydrostatics"] = r.system.hydrostatics_source;
  out["sea"] = waves::sea_state_summary_json(sea);
  out["statistics"] = {
      {"interval_s", 600},
      {"duration_s", 10800},
      {"maxima", "deviations from the mean (eq. 6.1); 10-min maxima from eq. 6.3 (exact moments)"},
      {"max_3h", "eq. 6.4 (narrow band, bandwidth eps <= 0.6) or eq. 6.5 (Gumbel) as stated per quantity"},
      {"combination", "WF and LF spectra summed (root-sum-square of sigma, combined Tz); "
                      "mpm_3h_dnv = max(MPM_wf + 2 sigma_lf, 2 sigma_wf + MPM_lf) also given"}};
  out["linearisation"] = linearisation_json(r.linearisation);
  nlohmann::json motions, points, lines = nlohmann::json::array(), fenders = nlohmann::json::array();
  for (const auto& q : r.quantities) {
    switch (q.quantity.kind) {
      case QuantityKind::motion: motions[q.quantity.name] = motion_json(q); break;
      case QuantityKind::point: points[q.quantity.name] = motion_json(q); break;
      case QuantityKind::line: lines.push_back(force_json(q)); break;
      case QuantityKind::fender: fenders.push_back(force_json(q)); break;
    }
  }
  out["motions"] = motions;
  out["points"] = points;
  out["point_translations"] = point_translations_json(r);
  out["point_translations_statistics"] =
      "deviations from the mean position (ship axes: x to the bow, y to port, z up); 10-min: mean of the interval "
      "maxima (eq. 6.3); 3-h: expected maximum (eq. 6.4/6.5)";
  out["components"] = components_json(r);
  out["components_note"] =
      "per wave system: wave-frequency std and share of the variance (spectra add over independent systems: exact, "
      "the shares sum to 100 %); slow drift of the system alone and its share of the whole sea's slow-drift variance "
      "(no swell x wind-sea cross terms in the model, docs/response.md §5; the remainder, from the systems' own "
      "integration grids, in components_slow_drift_remainder_pct); wind gusts are not a wave system";
  if (!r.slow_drift_remainder_variance.empty()) {
    nlohmann::json rem;
    for (std::size_t q = 0; q < r.quantities.size() && q < r.slow_drift_remainder_variance.size(); ++q) {
      double total = r.slow_drift_remainder_variance[q];
      for (const auto& s : r.systems) total += s.slow_drift_variance[q];
      rem[r.quantities[q].quantity.name] = total > 0 ? 100.0 * r.slow_drift_remainder_variance[q] / total : 0.0;
    }
    out["components_slow_drift_remainder_pct"] = rem;
  }
  out["lines"] = lines;
  out["fenders"] = fenders;
  out["natural_periods_s"] = natural_periods_json(r.modes.period_s);
  out["natural_periods_added_mass"] = "hydro database A(2 pi/T) at the CoG";
  nlohmann::json zeta;
  for (int i = 0; i < 6; ++i) zeta[kModeNames[i]] = r.modes.damping_ratio[i];
  out["damping_ratio"] = zeta;
  out["mean_drift"] = {{"surge_kN", r.mean_drift[0] / units::kN}, {"sway_kN", r.mean_drift[1] / units::kN},
                       {"yaw_kNm", r.mean_drift[5] / units::kN}};
  out["energy_fraction_in_database_range"] = r.energy_fraction_in_range;
  out["energy_fraction_above_database_range"] = r.energy_fraction_above_range;  // high-frequency tail left out
  nlohmann::json shapes;  // what each labelled mode is: kinetic-energy share per degree of freedom
  for (int i = 0; i < 6; ++i) {
    nlohmann::json share;
    for (int j = 0; j < 6; ++j) share[kModeNames[j]] = 100.0 * r.modes.energy_fraction(j, i);
    shapes[kModeNames[i]] = {{"energy_pct", share}};
  }
  out["natural_mode_energy_pct"] = shapes;
  out["environment"] = environment_json(r.environment);
  out["frequencies"] = {{"wave_frequency_count", r.omega_rad_s.size()}, {"low_frequency_count", r.mu_rad_s.size()}};
  if (spectra) {
    nlohmann::json s;
    s["omega_rad_s"] = vector_json(r.omega_rad_s);
    s["mu_rad_s"] = vector_json(r.mu_rad_s);
    s["units"] = "SI: m^2 s/rad, rad^2 s/rad, N^2 s/rad";
    nlohmann::json wf, lf;
    for (std::size_t i = 0; i < r.quantities.size(); ++i) {
      const auto row = static_cast<Eigen::Index>(i);
      wf[r.quantities[i].quantity.name] = vector_json(r.wave_spectra.row(row).transpose());
      if (r.mu_rad_s.size() > 0)
        lf[r.quantities[i].quantity.name] = vector_json(r.low_frequency_spectra.row(row).transpose());
    }
    s["wave_frequency"] = wf;
    s["low_frequency"] = lf;
    out["spectra"] = s;
  }
  add_diagnostics(out, response_case_warnings(c, r));
  return out;
}

std::string full_report(const BerthCase& c, const ResponseResult& r) {
  std::ostringstream o;
  o << "Response at " << c.condition_summary() << "; hydrostatics from the " << r.system.hydrostatics_source << "\n";
  const nlohmann::json lin = linearisation_json(r.linearisation);
  o << "lines and fenders: " << lin["method"].get<std::string>() << " linearisation"
    << (r.linearisation.method == MooringLinearisation::equivalent
            ? " (" + std::to_string(r.linearisation.iterations) + " passes, " +
                  (r.linearisation.converged ? "converged" : "NOT converged") + ")"
            : std::string())
    << ", maxima " << (r.linearisation.maxima == ElementMaxima::element_law ? "through the element laws" : "of the Gaussian forces")
    << "\n";
  o << "motions (CoG) and named points (translations, ship axes); std and maxima are deviations from the mean\n";
  const int width = name_width(r);
  o << "  ";
  pad(o, "", width, true);
  pad(o, "mean", 10);
  pad(o, "std(WF)", 12);
  pad(o, "std(LF)", 12);
  pad(o, "signif.", 10);
  pad(o, "mean max 10min", 16);
  pad(o, "E max 3h", 12);
  o << "\n";
  for (const auto& q : r.quantities) {
    if (q.quantity.kind != QuantityKind::motion && q.quantity.kind != QuantityKind::point) continue;
    auto v = [&](double x) { return fixed(deg_if_rotation(q.quantity, x), 3); };
    o << "  ";
    pad(o, q.quantity.name, width, true);
    pad(o, v(q.quantity.mean), 10);
    pad(o, v(q.wave_frequency.std), 12);
    pad(o, v(q.low_frequency.std), 12);
    pad(o, v(q.combined.significant), 10);
    pad(o, v(q.combined.mean_max_interval), 16);
    pad(o, v(q.combined.max_duration), 12);
    o << (q.quantity.unit == "rad" ? " deg" : " m") << "\n";
  }
  {
    const nlohmann::json pts = point_translations_json(r);
    for (const auto& q : r.quantities) {
      if (q.quantity.kind != QuantityKind::point || q.quantity.name.size() < 2 ||
          q.quantity.name.compare(q.quantity.name.size() - 2, 2, ".x") != 0)
        continue;
      const std::string name = q.quantity.name.substr(0, q.quantity.name.size() - 2);
      const nlohmann::json& p = pts[name];
      if (p.contains("horizontal"))
        o << "  " << name << ".horizontal: E max 3h of sqrt(x^2 + y^2) between "
          << fixed(p["horizontal"]["max_3h_lower_bound_m"].get<double>(), 3) << " and "
          << fixed(p["horizontal"]["max_3h_upper_bound_m"].get<double>(), 3) << " m (bounds; docs/response.md §3)\n";
    }
  }
  o << components_text(r);
  o << "\n line/fender     mean_t   std_t  mean max 10min_t  max 3h_t  form      %MBL  %limit\n";
  for (const auto& q : r.quantities) {
    if (q.quantity.kind != QuantityKind::line && q.quantity.kind != QuantityKind::fender) continue;
    const double t = units::N_to_tonnef(1.0);
    o << "  ";
    pad(o, q.quantity.name, 12, true);
    pad(o, fixed(q.quantity.mean * t, 2), 9);
    pad(o, fixed(q.combined.std * t, 2), 8);
    pad(o, fixed(q.combined.mean_max_interval * t, 2), 18);
    pad(o, fixed(q.combined.max_duration * t, 2), 10);
    o << "  " << form_name(q.combined.form);
    const double total = q.quantity.mean + q.combined.max_duration;
    pad(o, q.quantity.mbl_N > 0 ? fixed(100 * total / q.quantity.mbl_N, 1) : std::string("-"), 8);
    pad(o, q.quantity.limit_N > 0 ? fixed(100 * total / q.quantity.limit_N, 1) : std::string("-"), 8);
    o << "\n";
  }
  o << "  (%limit: mean + 3-h maximum against the line's working load limit or the fender's rated reaction)\n";
  o << "\n natural periods [s]:";
  for (int k = 0; k < 6; ++k) o << " " << kModeNames[k] << " " << fixed(r.modes.period_s[k], 1);
  o << "\n";
  if (r.environment.wind || r.environment.current) {
    const Vec6& f = r.environment.mean_load;
    o << " mean wind + current load: surge " << fixed(f[0] / units::kN, 1) << " kN, sway " << fixed(f[1] / units::kN, 1)
      << " kN, yaw " << fixed(f[5] / units::kN, 0) << " kN m (in the statics)\n";
  }
  for (const auto& w : response_case_warnings(c, r)) o << " warning: " << w.message << "\n";
  return o.str();
}

// --- moored transfer functions -----------------------------------------------------------------------

MooredRaos run_rao_case(const BerthCase& c, const std::vector<double>& headings_deg, const SystemOptions& options) {
  if (!c.database) throw InputError("<command line>", "--hydro", "moored RAOs need a hydro database");
  const HydroDatabase& db = c.database->database;
  MooredRaos r;
  r.equilibrium = solve_equilibrium(MooringModel(c.design, c.condition));
  r.system = make_motion_system(c.design, r.equilibrium, db, options);
  r.quantities = standard_quantities(c.design, r.equilibrium, reported_points(c.design, r.equilibrium.loading));
  r.omega_rad_s = Eigen::Map<const Eigen::VectorXd>(db.omega_rad_s.data(), static_cast<Eigen::Index>(db.frequency_count()));
  const TransferTable t = compute_transfer(db, r.system, r.omega_rad_s, quantity_rows(r.quantities));
  r.headings_deg = headings_deg;
  if (r.headings_deg.empty())
    for (double b : t.heading_rad) r.headings_deg.push_back(units::to_deg(b));
  r.modes = natural_modes(db, r.system);
  const std::size_t nh = t.heading_count();
  const auto nq = static_cast<Eigen::Index>(r.quantities.size());
  for (double h : r.headings_deg) {
    const FrequencyBracket hb = t.heading_bracket(units::to_rad(h));
    Eigen::MatrixXcd v(nq, r.omega_rad_s.size());
    for (Eigen::Index q = 0; q < nq; ++q)
      for (Eigen::Index f = 0; f < r.omega_rad_s.size(); ++f)
        v(q, f) = (1 - hb.weight_upper) * t.output(q, f * nh + hb.lower) + hb.weight_upper * t.output(q, f * nh + hb.upper);
    r.value.push_back(std::move(v));
  }
  r.warnings = c.warnings;
  append(r.warnings, r.equilibrium.warnings, "statics: ");
  append(r.warnings, r.system.warnings);
  return r;
}

namespace {
// Output scale of a quantity: rad -> deg, N -> kN, m as is.
double rao_scale(const Quantity& q) { return q.unit == "rad" ? 1.0 / units::deg : (q.unit == "N" ? 1.0 / units::kN : 1.0); }
}  // namespace

nlohmann::json to_json(const BerthCase& c, const MooredRaos& r) {
  nlohmann::json out = case_json(c);
  out["equation"] = "[-w^2 (M + A) + i w (B + B_visc) + C + K_mooring] xi = X about the CoG, e^{+i w t}; phases "
                    "relative to the incident elevation at the database origin (positive = lead)";
  out["units"] = "amplitude per metre of wave amplitude: m/m, deg/m (rotations), kN/m (lines, fenders)";
  out["omega_rad_s"] = vector_json(r.omega_rad_s);
  out["natural_periods_s"] = natural_periods_json(r.modes.period_s);
  nlohmann::json cases = nlohmann::json::array();
  for (std::size_t h = 0; h < r.headings_deg.size(); ++h) {
    nlohmann::json cj;
    cj["direction_deg"] = r.headings_deg[h];
    for (std::size_t q = 0; q < r.quantities.size(); ++q) {
      const double scale = rao_scale(r.quantities[q]);
      nlohmann::json amp = nlohmann::json::array(), ph = nlohmann::json::array();
      for (Eigen::Index f = 0; f < r.omega_rad_s.size(); ++f) {
        const Complex v = r.value[h](static_cast<Eigen::Index>(q), f);
        amp.push_back(std::abs(v) * scale);
        ph.push_back(units::to_deg(std::arg(v)));
      }
      cj[r.quantities[q].name] = {{"amplitude", amp}, {"phase_deg", ph}};
    }
    cases.push_back(cj);
  }
  out["headings"] = cases;
  add_diagnostics(out, r.warnings);
  return out;
}

std::string full_report(const BerthCase& c, const MooredRaos& r) {
  std::ostringstream o;
  o << "Moored RAOs at " << c.condition_summary() << "\n";
  for (std::size_t h = 0; h < r.headings_deg.size(); ++h) {
    o << "direction " << fixed(r.headings_deg[h], 1)
      << " deg\n   period_s   surge m/m  sway m/m  heave m/m  roll deg/m pitch deg/m yaw deg/m\n";
    for (Eigen::Index f = r.omega_rad_s.size(); f-- > 0;) {
      pad(o, fixed(2 * units::pi / r.omega_rad_s[f], 2), 10);
      for (int i = 0; i < 6; ++i)  // the first six quantities are the CoG motions
        pad(o, fixed(std::abs(r.value[h](i, f)) * rao_scale(r.quantities[static_cast<std::size_t>(i)]), 4), 11);
      o << "\n";
    }
  }
  for (const auto& w : r.warnings) o << " warning: " << w.message << "\n";
  return o.str();
}

}  // namespace moorspec::response
