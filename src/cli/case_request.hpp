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
  // An option the command does not have (yaw-estimate has no --water-level) counts as not given.
  auto given = [&](const char* name) {
    const CLI::Option* o = sub.get_option_no_throw(name);
    return o != nullptr && o->count() > 0;
  };
  response::CaseRequest r;
  r.design_path = design;
  if (given("--water-level")) r.water_level_m = water_level_m;
  if (given("--loading")) r.loading_pct = loading_pct;
  // --tending, where the command has it (add_tending_option).
  if (const CLI::Option* o = sub.get_option_no_throw("--tending"); o != nullptr && o->count() > 0) {
    const std::string v = o->as<std::string>();
    if (v == "held") r.tending = response::LineTending::held;
    else if (v == "retensioned") r.tending = response::LineTending::retensioned;
    else throw InputError("<command line>", "--tending", "expected held or retensioned, got \"" + v + "\"");
  }
  r.hydro = hydro;
  r.match.force = force_hydro;
  r.require_database = require_database;
  return r;
}

/// --tending held|retensioned (response::LineTending), read by case_request.
inline void add_tending_option(CLI::App* sub) {
  sub->add_option("--tending",
                  "held | retensioned: the lines keep the lengths set at the design's pretension_reference "
                  "(default; tide and loading change the tensions) or are re-tensioned to their pretensions at "
                  "this condition");
}

/// Help text of --hydro (the search path), shared by the commands.
inline const char* kHydroHelp =
    "hydro database stem or directory with sidecars; \"none\" = the design's added-mass estimate. Default: "
    "MOORSPEC_HYDRO, else the design file's \"hydro\" field, else <prefix>/share/moorspec/hydro";
inline const char* kForceHydroHelp =
    "use a hydro database whose ship (displacement, draft) differs from the design's by more than 10 %";

}  // namespace moorspec::cli
