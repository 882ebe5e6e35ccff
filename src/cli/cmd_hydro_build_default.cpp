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
#include "hydro_set_cli.hpp"
#include "moorspec/bem/berth_database.hpp"
#include "registry.hpp"

namespace moorspec::cli {
namespace {

struct BuildDefaultArgs {
  std::string out_dir = "hydro";
  std::string source_dir = moorspec::configured_source_dir();
  int panels_length = 0, panels_girth = 0;
  hydro::DatabaseSetFlags set;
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
      if (!a.set.only.empty() && stem.find(a.set.only) == std::string::npos) continue;
      jobs.push_back({&c, h, stem});
    }
  if (jobs.empty()) throw InputError("<command line>", "--only", "no default database matches \"" + a.set.only + "\"");
  if (a.set.list) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& job : jobs) j.push_back({{"stem", job.stem}, {"hull", job.condition->hull_file},
                                              {"draft_m", job.condition->draft_m}, {"water_depth_m", job.depth_m}});
    if (a.set.json) print_json({{"databases", j}, {"periods_s", spec.periods_s}, {"headings_deg", spec.headings_deg},
                            {"panels_length", spec.panels_length}, {"panels_girth", spec.panels_girth}});
    else
      for (const auto& job : jobs)
        std::cout << job.stem << ": " << job.condition->hull_file << " T " << job.condition->draft_m << " m, h "
                  << job.depth_m << " m\n";
    return;
  }
  hydro::build_and_print(spec, a.out_dir, a.set, a.source_dir, "moorspec hydro build-default");
}

CommandRegistration reg([](CLI::App& app) {
  CLI::App* hydro_group = subcommand(app, "hydro", "Hydrodynamic databases (WAMIT format): info, RAOs, BEM");
  auto a = std::make_shared<BuildDefaultArgs>();
  CLI::App* sub = hydro_group->add_subcommand(
      "build-default", "Regenerate the default databases in hydro/ (drafts 9.0, 10.95, 11.3 m x depths 15-20 m)");
  sub->add_option("--out-dir", a->out_dir, "output directory (default: hydro)");
  sub->add_option("--source-dir", a->source_dir, "source tree holding designs/ (default: the build's source tree)");
  sub->add_option("--panels-length", a->panels_length, "override the mesh resolution (convergence studies)");
  sub->add_option("--panels-girth", a->panels_girth, "override the mesh resolution (convergence studies)");
  hydro::add_database_set_flags(sub, a->set);
  sub->callback([a] { run(*a); });
});

}  // namespace
}  // namespace moorspec::cli
