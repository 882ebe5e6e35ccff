#include "moorspec/bem/berth_database.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/format.hpp"
#include "moorspec/waves/dispersion.hpp"

namespace moorspec::bem {

namespace {

std::string g4(double v) { return format::significant(v, 4); }

bool fail(std::string* why, const std::string& text) {
  if (why) *why = "BerthDatabaseRequest::" + text;
  return false;
}

}  // namespace

bool BerthDatabaseRequest::is_valid(std::string* why) const {
  if (hull_file.empty()) return fail(why, "hull_file is empty: a hull JSON is needed for the panel mesh");
  if (loadings_pct.empty()) return fail(why, "loadings_pct is empty: give at least one loading in [0, 100] %");
  for (double l : loadings_pct)
    if (!std::isfinite(l) || l < 0.0 || l > 100.0)
      return fail(why, "loadings_pct contains " + g4(l) + ": each loading must lie in [0, 100] %");
  for (double w : water_levels_m)
    if (!std::isfinite(w)) return fail(why, "water_levels_m contains a non-finite value");
  if (!std::isfinite(max_depth_step_m) || !(max_depth_step_m > 0.0))
    return fail(why, "max_depth_step_m = " + g4(max_depth_step_m) + ": must be > 0 m");
  if (panels_length < 4) return fail(why, "panels_length = " + std::to_string(panels_length) + ": must be >= 4");
  if (panels_girth < 3) return fail(why, "panels_girth = " + std::to_string(panels_girth) + ": must be >= 3");
  if (shortest_period_s && (!std::isfinite(*shortest_period_s) || !(*shortest_period_s > 0.0) || *shortest_period_s > 22.0))
    return fail(why, "shortest_period_s = " + g4(*shortest_period_s) + ": must lie in (0, 22] s");
  if (!std::isfinite(min_panels_per_wavelength) || !(min_panels_per_wavelength > 0.0))
    return fail(why, "min_panels_per_wavelength = " + g4(min_panels_per_wavelength) + ": must be > 0");
  if (!std::isfinite(headings_step_deg) || !(headings_step_deg > 0.0) || headings_step_deg > 90.0 ||
      std::abs(180.0 / headings_step_deg - std::round(180.0 / headings_step_deg)) > 1e-9)
    return fail(why, "headings_step_deg = " + g4(headings_step_deg) + ": must divide 180 deg and lie in (0, 90]");
  return true;
}

double recommended_shortest_period_s(double panel_m, double depth_m, double panels_per_wavelength) {
  const double wavelength = panels_per_wavelength * panel_m;
  // Bisection on the finite-depth wavelength (monotone in the period).
  double lo = 0.1, hi = 60.0;
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    (waves::wave_length_m(mid, depth_m) < wavelength ? lo : hi) = mid;
  }
  return std::ceil(hi * 2.0 - 1e-9) / 2.0;
}

DefaultDatabaseSpec berth_database_spec(const Design& design, const BerthDatabaseRequest& request,
                                        double largest_panel_m) {
  if (std::string why; !request.is_valid(&why)) throw InputError("hydro build request", "", why);
  DefaultDatabaseSpec s;
  const double bed = design.jetty.bottom_level_m;
  std::vector<double> levels = request.water_levels_m;
  if (levels.empty()) levels.push_back(design.pretension_reference.water_level_m);
  const auto [lo_it, hi_it] = std::minmax_element(levels.begin(), levels.end());
  const double h_min = *lo_it - bed, h_max = *hi_it - bed;
  if (!(h_min > 0.0))
    throw InputError("hydro build request", "",
                     "water level " + g4(*lo_it) + " m is at or below the sea bed (jetty bottom_level_m " + g4(bed) +
                         " m): no water to float in");
  // Depths: the range split evenly into steps of at most max_depth_step_m (endpoints included), so
  // interpolation in depth never spans more than that.
  const int steps = std::max(0, static_cast<int>(std::ceil((h_max - h_min) / request.max_depth_step_m - 1e-9)));
  for (int i = 0; i <= steps; ++i)
    s.water_depths_m.push_back(std::round(10.0 * (h_min + (steps ? (h_max - h_min) * i / steps : 0.0))) / 10.0);
  s.water_depths_m.erase(std::unique(s.water_depths_m.begin(), s.water_depths_m.end()), s.water_depths_m.end());

  std::vector<double> loadings = request.loadings_pct;
  std::sort(loadings.begin(), loadings.end());
  loadings.erase(std::unique(loadings.begin(), loadings.end()), loadings.end());
  for (double l : loadings) {
    const LoadingCondition c = design.ship.at_loading(l);
    if (!(c.draft_m < h_min))
      throw InputError("hydro build request", "",
                       "draft " + g4(c.draft_m) + " m at loading " + g4(l) + " % is not less than the shallowest depth " +
                           g4(h_min) + " m (water level " + g4(*lo_it) + " m): the ship would be aground");
    DefaultCondition dc;
    char name[96];
    std::snprintf(name, sizeof name, "load%03d-t%.2f", static_cast<int>(std::lround(l)), c.draft_m);
    dc.name = name;
    dc.hull_file = request.hull_file;
    dc.description = design.ship.name + " at loading " + g4(l) + " % (design " + design.file + "): draft " +
                     g4(c.draft_m) + " m, KG " + g4(c.kg_m) + " m, kxx " + g4(c.kxx_m) + ", kyy " + g4(c.kyy_m) +
                     ", kzz " + g4(c.kzz_m) + " m";
    dc.draft_m = c.draft_m;
    dc.kg_m = c.kg_m;
    dc.kxx_m = c.kxx_m;
    dc.kyy_m = c.kyy_m;
    dc.kzz_m = c.kzz_m;
    s.conditions.push_back(dc);
  }

  const double t_min = request.shortest_period_s
                           ? *request.shortest_period_s
                           : recommended_shortest_period_s(largest_panel_m, h_min, request.min_panels_per_wavelength);
  for (double t = t_min; t <= 22.0 + 1e-9; t += 0.5) s.periods_s.push_back(t);
  for (double t : {24.0, 27.0, 30.0, 35.0, 40.0, 60.0, 100.0, 150.0}) s.periods_s.push_back(t);
  const int n_headings = static_cast<int>(std::lround(180.0 / request.headings_step_deg));
  for (int i = 0; i <= n_headings; ++i) s.headings_deg.push_back(i * request.headings_step_deg);
  s.panels_length = request.panels_length;
  s.panels_girth = request.panels_girth;
  s.infinite_frequency_limit = request.infinite_frequency_limit;
  s.irregular_frequency_lid = request.irregular_frequency_lid;
  s.roll_damping_Nms_rad = design.viscous_damping[3];
  return s;
}

nlohmann::json build_database_set(const DefaultDatabaseSpec& spec, const std::string& out_dir,
                                  const DatabaseSetOptions& options, const std::string& generated_by,
                                  std::vector<BuiltDatabaseEntry>* entries_out) {
  std::vector<double> headings_rad;
  for (double b : spec.headings_deg) headings_rad.push_back(b * units::deg);
  std::filesystem::create_directories(out_dir);
  const auto t0 = std::chrono::steady_clock::now();
  nlohmann::json manifest;
  manifest["generated_by"] = generated_by;
  manifest["builder"] = kDatabaseBuilderVersion;
  manifest["panels_length"] = spec.panels_length;
  manifest["panels_girth"] = spec.panels_girth;
  manifest["periods_s"] = spec.periods_s;
  manifest["headings_deg"] = spec.headings_deg;
  manifest["water_depths_m"] = spec.water_depths_m;
  manifest["irregular_frequency_lid"] = spec.irregular_frequency_lid;
  manifest["roll_damping_Nms_rad"] = spec.roll_damping_Nms_rad;
  nlohmann::json entries = nlohmann::json::array();
  std::vector<BuiltDatabaseEntry> built;
  for (const auto& c : spec.conditions)
    for (double h : spec.water_depths_m) {
      BuiltDatabaseEntry e;
      e.stem = spec.stem(c, h);
      if (!options.only.empty() && e.stem.find(options.only) == std::string::npos) continue;
      e.hull_file = c.hull_file;
      e.condition = c.description;
      e.draft_m = c.draft_m;
      e.water_depth_m = h;
      if (options.progress) options.progress(e.stem + " ...");
      try {
        const std::string hull_path =
            options.hull_base_dir.empty() || std::filesystem::path(c.hull_file).is_absolute()
                ? c.hull_file
                : options.hull_base_dir + "/" + c.hull_file;
        HullParticulars p;
        const Mesh mesh = hull_mesh_from_file(hull_path, c.draft_m, spec.panels_length, spec.panels_girth, &p);
        DatabaseBuildOptions o;
        o.water_depth_m = h;
        o.periods_s = spec.periods_s;
        o.headings_rad = headings_rad;
        o.mass.kg_m = c.kg_m;
        o.mass.kxx_m = c.kxx_m;
        o.mass.kyy_m = c.kyy_m;
        o.mass.kzz_m = c.kzz_m;
        o.infinite_frequency_limit = spec.infinite_frequency_limit;
        o.irregular_frequency_lid = spec.irregular_frequency_lid;
        o.external_damping(3, 3) = spec.roll_damping_Nms_rad;
        o.parallel_frequencies = options.parallel_frequencies;
        o.hull_name = p.name;
        o.hull_source = c.hull_file;
        o.mesh_description = "parametric hull " + std::to_string(spec.panels_length) + " x " +
                             std::to_string(spec.panels_girth) + " (" + c.description + ")";
        if (options.progress) o.progress = [&](const std::string& line) { options.progress("  " + line); };
        const DatabaseBuildResult r = build_database(mesh, o);
        write_built_database(out_dir + "/" + e.stem, r);
        const auto& inv = r.invariants;
        for (int m = 0; m < 6; ++m) {
          if (m != 3) e.energy_identity_worst = std::max(e.energy_identity_worst, inv.energy_identity_max_relative_error_regular[m]);
          e.haskind_worst = std::max(e.haskind_worst, inv.haskind_max_relative_difference_regular[m]);
        }
        e.stored_panels = r.stored_panels;
        e.wall_time_s = r.wall_time_s;
        e.warnings = messages(r.warnings);
        if (options.progress)
          options.progress(e.stem + ": " + g4(r.wall_time_s) + " s, " + std::to_string(r.warnings.size()) + " warnings");
      } catch (const std::exception& ex) {
        // A study keeps its failed cases: record why and build the others.
        e.failure = ex.what();
        if (options.progress) options.progress(e.stem + ": FAILED: " + e.failure);
      }
      nlohmann::json j = {{"stem", e.stem}, {"hull", e.hull_file}, {"condition", e.condition},
                          {"draft_m", e.draft_m}, {"water_depth_m", e.water_depth_m}};
      if (e.failure.empty()) {
        j["stored_panels"] = e.stored_panels;
        j["wall_time_s"] = e.wall_time_s;
        j["warnings"] = e.warnings.size();
        j["energy_identity_worst_excluding_roll_and_irregular_periods"] = e.energy_identity_worst;
        j["haskind_vs_diffraction_worst_excluding_irregular_periods"] = e.haskind_worst;
      } else {
        j["failure"] = e.failure;
      }
      entries.push_back(j);
      built.push_back(std::move(e));
    }
  if (built.empty()) throw InputError("<command line>", "--only", "no database of the set matches \"" + options.only + "\"");
  manifest["databases"] = entries;
  manifest["total_wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (options.only.empty()) {
    std::ofstream out(out_dir + "/manifest.json");
    if (!out) throw InputError(out_dir + "/manifest.json", "", "cannot write file");
    out << manifest.dump(1) << "\n";
  }
  if (entries_out) *entries_out = std::move(built);
  return manifest;
}

}  // namespace moorspec::bem
