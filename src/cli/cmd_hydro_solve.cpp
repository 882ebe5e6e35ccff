// moorspec hydro solve: panel-method hydrodynamic database of a mesh (.gdf/.pnl) or a parametric
// hull (hull JSON + draft) at one water depth -> WAMIT files STEM.1 .2 .3 .hst .frc, STEM.json
// sidecar and STEM.build.json record (database_builder.hpp).
#include <iostream>
#include <memory>
#include <optional>

#include "common.hpp"
#include "moorspec/bem/database_builder.hpp"
#include "moorspec/bem/gdf.hpp"
#include "moorspec/batch/progress.hpp"
#include "registry.hpp"

namespace moorspec::cli {
namespace {

struct SolveArgs {
  std::string mesh_file, hull_file, out_stem, depth, periods, headings, gyration;
  std::optional<double> draft_m, kg_m;
  double roll_damping_kNms_rad = 0.0;
  int panels_length = 60, panels_girth = 20;
  bool infinite_frequency = false, parallel_frequencies = false, json = false, quiet = false, progress = false;
  bool lid = false, no_drift = false;
};

double parse_depth(const std::string& text) {
  if (text == "inf" || text == "infinite" || text == "deep") return std::numeric_limits<double>::infinity();
  const auto v = bem::parse_value_list(text, "--depth");
  if (v.size() != 1 || !(v[0] > 0))
    throw InputError("<command line>", "--depth", "expected one positive depth in metres or 'inf', got \"" + text + "\"");
  return v[0];
}

nlohmann::json result_json(const bem::DatabaseBuildResult& r, const std::string& stem) {
  nlohmann::json j = nlohmann::json::parse(bem::build_record_json(r));
  j["out_stem"] = stem;
  j["files"] = {stem + ".1", stem + ".2", stem + ".3", stem + ".hst", stem + ".frc", stem + ".json", stem + ".build.json"};
  if (r.options.mean_drift) j["files"].push_back(stem + ".8");
  return j;
}

void run(const SolveArgs& a) {
  if (a.mesh_file.empty() == a.hull_file.empty())
    throw InputError("<command line>", "--mesh/--hull", "give exactly one of --mesh FILE.gdf|.pnl and --hull HULL.json");
  bem::DatabaseBuildOptions o;
  o.water_depth_m = parse_depth(a.depth);
  o.periods_s = bem::parse_value_list(a.periods, "--periods");
  for (double b : bem::parse_value_list(a.headings, "--headings")) o.headings_rad.push_back(b * units::deg);
  o.mass.kg_m = a.kg_m;
  if (!a.gyration.empty()) {
    const auto g = parse_number_list(a.gyration, "--gyration");
    if (g.size() != 3) throw InputError("<command line>", "--gyration", "expected kxx,kyy,kzz [m]");
    o.mass.kxx_m = g[0];
    o.mass.kyy_m = g[1];
    o.mass.kzz_m = g[2];
  }
  o.infinite_frequency_limit = a.infinite_frequency;
  o.parallel_frequencies = a.parallel_frequencies;
  o.irregular_frequency_lid = a.lid;
  o.mean_drift = !a.no_drift;
  o.external_damping(3, 3) = a.roll_damping_kNms_rad * 1e3;
  if (batch::progress_enabled(a.quiet, a.progress)) o.progress = [](const std::string& line) { std::cerr << "  " << line << "\n"; };
  bem::Mesh mesh;
  if (!a.hull_file.empty()) {
    if (!a.draft_m) throw InputError("<command line>", "--draft", "--hull needs --draft M");
    bem::HullParticulars p;
    mesh = bem::hull_mesh_from_file(a.hull_file, *a.draft_m, a.panels_length, a.panels_girth, &p);
    o.hull_name = p.name;
    o.hull_source = a.hull_file;
    o.mesh_description = "parametric hull " + std::to_string(a.panels_length) + " x " + std::to_string(a.panels_girth);
  } else {
    bem::MeshFileInfo info;
    mesh = bem::read_mesh_file(a.mesh_file, &info);
    o.hull_name = info.title.empty() ? a.mesh_file : info.title;
    o.hull_source = a.mesh_file;
    o.mesh_description = a.mesh_file;
    if (a.draft_m) {
      double keel = 0;
      for (const auto& p : mesh.panels)
        for (const auto& v : p.vertices) keel = std::min(keel, v.z());
      if (std::abs(-keel - *a.draft_m) > 1e-3 * std::max(1.0, *a.draft_m))
        throw InputError(a.mesh_file, "--draft",
                         "mesh draft " + fixed(-keel, 3) + " m differs from --draft " + fixed(*a.draft_m, 3) + " m");
    }
  }
  const bem::DatabaseBuildResult r = bem::build_database(mesh, o);
  bem::write_built_database(a.out_stem, r);
  if (a.json) {
    print_json(result_json(r, a.out_stem));
    return;
  }
  const HydroDatabase& db = r.database;
  std::cout << "hydro solve: " << o.hull_name << ", draft " << fixed(r.draft_m, 3) << " m, depth "
            << (std::isinf(o.water_depth_m) ? std::string("infinite") : fixed(o.water_depth_m, 2) + " m") << "\n";
  std::cout << "  mesh " << r.stored_panels << " stored panels (" << r.full_panels << " full), largest edge "
            << fixed(r.largest_panel_m, 2) << " m";
  if (r.panels_per_wavelength) std::cout << ", " << fixed(*r.panels_per_wavelength, 1) << " panels per shortest wavelength";
  std::cout << "\n  " << db.frequency_count() << " frequencies, " << db.heading_count() << " headings, wall time "
            << fixed(r.wall_time_s, 1) << " s (" << r.threads << " threads)\n";
  std::cout << "  volume " << fixed(r.hydrostatics.volume_m3, 1) << " m3, mass " << fixed((*db.mass_matrix)(0, 0) / 1000, 1)
            << " t\n";
  const auto& inv = r.invariants;
  std::cout << "  invariants: asymmetry A " << fixed(inv.max_asymmetry_added_mass, 5) << ", B "
            << fixed(inv.max_asymmetry_damping, 5) << "; energy identity max error [%]:";
  for (int j = 0; j < 6; ++j) std::cout << " " << fixed(100 * inv.energy_identity_max_relative_error[j], 2);
  std::cout << "; Haskind vs diffraction [%]:";
  for (int j = 0; j < 6; ++j) std::cout << " " << fixed(100 * inv.haskind_max_relative_difference[j], 2);
  std::cout << "\n  without periods near irregular frequencies: asymmetry A " << fixed(inv.max_asymmetry_added_mass_regular, 5)
            << ", B " << fixed(inv.max_asymmetry_damping_regular, 5) << "; energy identity [%]:";
  for (int j = 0; j < 6; ++j) std::cout << " " << fixed(100 * inv.energy_identity_max_relative_error_regular[j], 2);
  std::cout << "; Haskind [%]:";
  for (int j = 0; j < 6; ++j) std::cout << " " << fixed(100 * inv.haskind_max_relative_difference_regular[j], 2);
  std::cout << "\n";
  for (const auto& w : r.warnings) std::cout << "  warning: " << w.message << "\n";
  std::cout << "  written";
  // Named: a range-for over a member of the temporary would read freed memory (ASan found it in
  // the same pattern in a test).
  const nlohmann::json result = result_json(r, a.out_stem);
  for (const auto& f : result["files"]) std::cout << " " << f.get<std::string>();
  std::cout << "\n";
}

CommandRegistration reg([](CLI::App& app) {
  CLI::App* hydro_group = subcommand(app, "hydro", "Hydrodynamic databases (WAMIT format): info, RAOs, BEM");
  auto a = std::make_shared<SolveArgs>();
  CLI::App* sub = hydro_group->add_subcommand(
      "solve", "Panel-method database (A, B, X diffraction + Haskind, hydrostatics, mass) of a mesh or hull at one depth");
  sub->add_option("--mesh", a->mesh_file, "wetted-hull mesh (.gdf WAMIT or .pnl HAMS)");
  sub->add_option("--hull", a->hull_file, "parametric hull JSON (designs/...), meshed at --draft");
  sub->add_option("--draft", a->draft_m, "draft [m] (required with --hull; checked against a --mesh)");
  allow_infinite(sub->add_option("--depth", a->depth, "water depth [m] or 'inf'")->required());
  sub->add_option("--periods", a->periods, "wave periods [s]: list a,b,c and/or ranges start:stop:step")->required();
  sub->add_option("--headings", a->headings, "wave headings [deg] (WAMIT beta): list and/or start:stop:step")->required();
  sub->add_option("--out", a->out_stem, "output file stem (STEM.1, .2, .3, .8, .hst, .frc, .json, .build.json)")->required();
  sub->add_option("--kg", a->kg_m, "centre of gravity above the keel [m] (default: on the waterline, warned)");
  sub->add_option("--gyration", a->gyration, "radii of gyration kxx,kyy,kzz about the CoG [m] (default 0.35B, 0.25L, 0.25L)");
  sub->add_option("--panels-length", a->panels_length, "hull mesh: panels along the length (default 60)");
  sub->add_option("--panels-girth", a->panels_girth, "hull mesh: panels around the half girth (default 20)");
  sub->add_flag("--lid", a->lid, "remove irregular frequencies with a waterplane lid (2-3x the solve time on the default ship meshes)");
  sub->add_flag("--no-drift", a->no_drift, "do not compute the free-floating mean drift (.8)");
  sub->add_option("--roll-damping", a->roll_damping_kNms_rad,
                  "external roll damping for the drift motions [kN m s/rad], written to the .frc; ship-specific "
                  "(the Withnell Bay example uses the report's 1598000 for its 125,000 m^3 carrier), default 0");
  sub->add_flag("--infinite-frequency", a->infinite_frequency, "also write the omega -> inf added-mass row (PER = 0)");
  sub->add_flag("--parallel-frequencies", a->parallel_frequencies, "solve frequencies concurrently (one thread each)");
  sub->add_flag("--quiet", a->quiet, "no per-frequency progress on stderr");
  sub->add_flag("--progress", a->progress, "per-frequency progress on stderr even when it is not a terminal");
  sub->add_flag("--json", a->json, "print one JSON object (the build record)");
  for (const auto& [option, field] : std::initializer_list<std::pair<const char*, const char*>>{
           {"--depth", "DatabaseBuildOptions::water_depth_m"}, {"--periods", "DatabaseBuildOptions::periods_s"},
           {"--headings", "DatabaseBuildOptions::headings_rad"}, {"--kg", "DatabaseBuildOptions::mass.kg_m"},
           {"--gyration", "DatabaseBuildOptions::mass.kxx_m"},
           {"--gyration", "DatabaseBuildOptions::mass.kyy_m"}, {"--gyration", "DatabaseBuildOptions::mass.kzz_m"}, {"--roll-damping", "DatabaseBuildOptions::external_damping"},
           {"--draft", "HullMeshOptions::draft_m"}, {"--panels-length", "HullMeshOptions::panels_length"},
           {"--panels-girth", "HullMeshOptions::panels_girth"}})
    map_option_to_field(sub, option, field);
  sub->callback([a] { run(*a); });
});

}  // namespace
}  // namespace moorspec::cli
