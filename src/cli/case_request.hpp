// The berth case of a command from its options: the one place where the CLI turns --water-level,
// --loading, --hydro and --force-hydro into a response::CaseRequest (defaults: the design's
// pretension reference condition and the hydro search path of response/berth_case.hpp).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "moorspec/response/berth_case.hpp"

namespace moorspec::cli {

inline response::CaseRequest case_request(const CLI::App& sub, const std::string& design, double water_level_m,
                                          double loading_pct, const std::string& hydro, bool force_hydro,
                                          bool require_database) {
  response::CaseRequest r;
  r.design_path = design;
  if (sub.count("--water-level") > 0) r.water_level_m = water_level_m;
  if (sub.count("--loading") > 0) r.loading_pct = loading_pct;
  r.hydro = hydro;
  r.match.force = force_hydro;
  r.require_database = require_database;
  return r;
}

/// Help text of --hydro (the search path), shared by the commands.
inline const char* kHydroHelp =
    "hydro database stem or directory with sidecars; \"none\" = the design's added-mass estimate. Default: "
    "MOORSPEC_HYDRO, else the design file's \"hydro\" field, else <prefix>/share/moorspec/hydro";
inline const char* kForceHydroHelp =
    "use a hydro database whose ship (displacement, draft) differs from the design's by more than 10 %";

}  // namespace moorspec::cli
