// moorspec hydro build-default: regenerates the project's default database (hydro/) from the
// single specification bem::default_database_spec(): conditions (hull, draft, mass model), water
// depths, periods, headings and mesh resolution. Writes one WAMIT file set per condition and depth
// plus hydro/manifest.json.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "source_dir.hpp"
#include "common.hpp"
#include "moorspec/bem/berth_database.hpp"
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
  bem::DatabaseSetOptions o;
  o.hull_base_dir = a.source_dir;
  o.only = a.only;
  o.parallel_frequencies = a.parallel_frequencies;
  if (!a.quiet && !a.json) o.progress = [](const std::string& line) { std::cerr << line << "\n"; };
  std::vector<bem::BuiltDatabaseEntry> entries;
  const nlohmann::json manifest = bem::build_database_set(spec, a.out_dir, o, "moorspec hydro build-default", &entries);
  if (a.json) {
    print_json(manifest);
    return;
  }
  if (!a.quiet)
    for (const auto& e : entries)
      std::cout << e.stem << ": "
                << (e.failure.empty() ? fixed(e.wall_time_s, 1) + " s, " + std::to_string(e.warnings.size()) + " warnings"
                                      : "FAILED: " + e.failure)
                << "\n";
  std::cout << "total " << fixed(manifest["total_wall_time_s"].get<double>(), 1) << " s\n";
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
