// moorspec hydro build-default: regenerates the project's default database (hydro/) from the
// single specification bem::default_database_spec(): conditions (hull, draft, mass model), water
// depths, periods, headings and mesh resolution. Writes one WAMIT file set per condition and depth
// plus hydro/manifest.json.
#include <chrono>
#include "source_dir.hpp"
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "common.hpp"
#include "moorspec/bem/database_builder.hpp"
#include "registry.hpp"

namespace moorspec::cli {
namespace {

struct BuildDefaultArgs {
  std::string out_dir = "hydro";
  std::string source_dir = moorspec::configured_source_dir();
  std::string only;
  int panels_length = 0, panels_girth = 0;
  bool list = false, parallel_frequencies = false, json = false, quiet = false;
};

void run(const BuildDefaultArgs& a) {
  bem::DefaultDatabaseSpec spec = bem::default_database_spec();
  if (a.panels_length > 0) spec.panels_length = a.panels_length;
  if (a.panels_girth > 0) spec.panels_girth = a.panels_girth;
  std::vector<double> headings_rad;
  for (double b : spec.headings_deg) headings_rad.push_back(b * units::deg);
  struct Job {
    const bem::DefaultCondition* condition;
    double depth_m;
    std::string stem;
  };
  std::vector<Job> jobs;
  for (const auto& c : spec.conditions)
    for (double h : spec.water_depths_m) {
      const std::string stem = spec.stem(c, h);
      if (!a.only.empty() && stem.find(a.only) == std::string::npos) continue;
      jobs.push_back({&c, h, stem});
    }
  if (jobs.empty()) throw InputError("<command line>", "--only", "no default database matches \"" + a.only + "\"");
  if (a.list) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& job : jobs) j.push_back({{"stem", job.stem}, {"hull", job.condition->hull_file},
                                              {"draft_m", job.condition->draft_m}, {"water_depth_m", job.depth_m}});
    if (a.json) print_json({{"databases", j}, {"periods_s", spec.periods_s}, {"headings_deg", spec.headings_deg},
                            {"panels_length", spec.panels_length}, {"panels_girth", spec.panels_girth}});
    else
      for (const auto& job : jobs)
        std::cout << job.stem << ": " << job.condition->hull_file << " T " << job.condition->draft_m << " m, h "
                  << job.depth_m << " m\n";
    return;
  }
  std::filesystem::create_directories(a.out_dir);
  const auto t0 = std::chrono::steady_clock::now();
  nlohmann::json manifest;
  manifest["generated_by"] = "moorspec hydro build-default";
  manifest["builder"] = bem::kDatabaseBuilderVersion;
  manifest["panels_length"] = spec.panels_length;
  manifest["panels_girth"] = spec.panels_girth;
  manifest["periods_s"] = spec.periods_s;
  manifest["headings_deg"] = spec.headings_deg;
  manifest["water_depths_m"] = spec.water_depths_m;
  manifest["irregular_frequency_lid"] = spec.irregular_frequency_lid;
  manifest["roll_damping_Nms_rad"] = spec.roll_damping_Nms_rad;
  nlohmann::json entries = nlohmann::json::array();
  for (const auto& job : jobs) {
    const bem::DefaultCondition& c = *job.condition;
    const std::string hull_path = a.source_dir + "/" + c.hull_file;
    bem::HullParticulars p;
    const bem::Mesh mesh = bem::hull_mesh_from_file(hull_path, c.draft_m, spec.panels_length, spec.panels_girth, &p);
    bem::DatabaseBuildOptions o;
    o.water_depth_m = job.depth_m;
    o.periods_s = spec.periods_s;
    o.headings_rad = headings_rad;
    o.mass.kg_m = c.kg_m;
    o.mass.kxx_m = c.kxx_m;
    o.mass.kyy_m = c.kyy_m;
    o.mass.kzz_m = c.kzz_m;
    o.infinite_frequency_limit = spec.infinite_frequency_limit;
    o.irregular_frequency_lid = spec.irregular_frequency_lid;
    o.external_damping(3, 3) = spec.roll_damping_Nms_rad;
    o.parallel_frequencies = a.parallel_frequencies;
    o.hull_name = p.name;
    o.hull_source = c.hull_file;
    o.mesh_description = "parametric hull " + std::to_string(spec.panels_length) + " x " +
                         std::to_string(spec.panels_girth) + " (" + c.description + ")";
    if (!a.quiet && !a.json) {
      std::cerr << job.stem << " ...\n";
      o.progress = [](const std::string& line) { std::cerr << "  " << line << "\n"; };
    }
    const bem::DatabaseBuildResult r = bem::build_database(mesh, o);
    const std::string stem = a.out_dir + "/" + job.stem;
    bem::write_built_database(stem, r);
    const auto& inv = r.invariants;
    double energy_worst = 0.0, haskind_worst = 0.0;
    for (int m = 0; m < 6; ++m) {
      if (m != 3) energy_worst = std::max(energy_worst, inv.energy_identity_max_relative_error_regular[m]);
      haskind_worst = std::max(haskind_worst, inv.haskind_max_relative_difference_regular[m]);
    }
    entries.push_back({{"stem", job.stem}, {"hull", c.hull_file}, {"condition", c.description},
                       {"draft_m", c.draft_m}, {"water_depth_m", job.depth_m}, {"stored_panels", r.stored_panels},
                       {"wall_time_s", r.wall_time_s}, {"warnings", r.warnings.size()},
                       {"energy_identity_worst_excluding_roll_and_irregular_periods", energy_worst},
                       {"haskind_vs_diffraction_worst_excluding_irregular_periods", haskind_worst}});
    if (!a.quiet && !a.json)
      std::cout << job.stem << ": " << fixed(r.wall_time_s, 1) << " s, " << r.warnings.size() << " warnings\n";
  }
  manifest["databases"] = entries;
  manifest["total_wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (a.only.empty()) {
    std::ofstream out(a.out_dir + "/manifest.json");
    if (!out) throw InputError(a.out_dir + "/manifest.json", "", "cannot write file");
    out << manifest.dump(1) << "\n";
  }
  if (a.json) print_json(manifest);
  else std::cout << "total " << fixed(manifest["total_wall_time_s"].get<double>(), 1) << " s\n";
}

CommandRegistration reg([](CLI::App& app) {
  CLI::App* hydro_group = subcommand(app, "hydro", "Hydrodynamic databases (WAMIT format): info, RAOs, BEM");
  auto a = std::make_shared<BuildDefaultArgs>();
  CLI::App* sub = hydro_group->add_subcommand(
      "build-default", "Regenerate the default databases in hydro/ (drafts 9.0, 10.95, 11.3 m x depths 15-20 m)");
  sub->add_option("--out-dir", a->out_dir, "output directory (default: hydro)");
  sub->add_option("--source-dir", a->source_dir, "source tree holding designs/ (default: the build's source tree)");
  sub->add_option("--only", a->only, "build only the databases whose stem contains this text (no manifest)");
  sub->add_option("--panels-length", a->panels_length, "override the mesh resolution (convergence studies)");
  sub->add_option("--panels-girth", a->panels_girth, "override the mesh resolution (convergence studies)");
  sub->add_flag("--list", a->list, "list the databases that would be built and exit");
  sub->add_flag("--parallel-frequencies", a->parallel_frequencies, "solve frequencies concurrently");
  sub->add_flag("--quiet", a->quiet, "no progress output");
  sub->add_flag("--json", a->json, "print one JSON object (the manifest)");
  sub->callback([a] { run(*a); });
});

}  // namespace
}  // namespace moorspec::cli
