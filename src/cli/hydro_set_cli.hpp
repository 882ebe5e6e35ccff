// What `moorspec hydro build` (any design) and `hydro build-default` (its Withnell Bay instance)
// share: the flags that steer building a set of databases, and the build with its summary.
#pragma once

#include <CLI/CLI.hpp>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common.hpp"
#include "moorspec/bem/berth_database.hpp"
#include "registry.hpp"

#include "moorspec/batch/progress.hpp"

namespace moorspec::cli::hydro {

struct DatabaseSetFlags {
  std::string only;
  bool list = false, parallel_frequencies = false, json = false, quiet = false, progress = false;
};

inline void add_database_set_flags(CLI::App* sub, DatabaseSetFlags& f) {
  sub->add_option("--only", f.only, "build only the databases whose stem contains this text (no manifest)");
  sub->add_flag("--list", f.list, "list the databases that would be built and exit");
  sub->add_flag("--parallel-frequencies", f.parallel_frequencies, "solve frequencies concurrently");
  sub->add_flag("--quiet", f.quiet, "no progress on stderr");
  sub->add_flag("--progress", f.progress, "progress on stderr even when it is not a terminal");
  sub->add_flag("--json", f.json, "print one JSON object (the manifest)");
}

/// Builds every database of `spec` into out_dir (bem::build_database_set; a failed database is
/// kept as a failure, the others are built) and prints the manifest (--json) or one line per
/// database and the total. `hull_base_dir`: where relative hull files of the spec are found.
inline void build_and_print(const bem::DefaultDatabaseSpec& spec, const std::string& out_dir,
                            const DatabaseSetFlags& f, const std::string& hull_base_dir, const std::string& command) {
  bem::DatabaseSetOptions o;
  if (!hull_base_dir.empty()) o.hull_base_dir = hull_base_dir;
  o.only = f.only;
  o.parallel_frequencies = f.parallel_frequencies;
  // Progress as every long command (batch/progress.hpp): on a terminal, or when asked; never quiet.
  if (batch::progress_enabled(f.quiet, f.progress)) o.progress = [](const std::string& line) { std::cerr << line << "\n"; };
  std::vector<bem::BuiltDatabaseEntry> entries;
  const nlohmann::json manifest = bem::build_database_set(spec, out_dir, o, command, &entries);
  if (f.json) {
    print_json(manifest);
    return;
  }
  std::size_t failed = 0;
  for (const auto& e : entries) {
    if (!e.failure.empty()) {
      ++failed;
      std::cout << e.stem << ": FAILED: " << e.failure << "\n";
    } else {
      std::cout << e.stem << ": " << fixed(e.wall_time_s, 1) << " s, " << e.warnings.size()
                << " warnings, energy identity <= " << fixed(100 * e.energy_identity_worst, 2) << " %\n";
    }
  }
  std::cout << "total " << fixed(manifest["total_wall_time_s"].get<double>(), 1) << " s; " << entries.size() - failed
            << " of " << entries.size() << " built into " << out_dir << " (use --hydro " << out_dir << ")\n";
}

}  // namespace moorspec::cli::hydro
