// The set-up every optimise command shares: the design (its JSON kept for writing variants), line
// lengths from the pretensions, the berth condition and the hydrodynamic database for its draft
// and depth. Written once here (the library case layer of another domain will replace it).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "moorspec/mooring/design.hpp"
#include "moorspec/mooring/statics.hpp"
#include "moorspec/response/response.hpp"

namespace moorspec::optimise {

struct BerthCase {
  std::string design_file;
  nlohmann::json design_json;
  Design design;                      ///< line lengths set from the pretension targets
  BerthCondition condition;
  double water_depth_m = 0;
  response::DatabaseChoice database;  ///< for the draft at the condition's loading and the depth
  std::vector<std::string> warnings;
};

/// Loads the design, sets its line lengths and chooses the database (response::choose_database).
BerthCase load_berth_case(const std::string& design_file, const std::string& hydro_stem_or_directory,
                          const BerthCondition& condition);

/// Same from an already parsed (possibly modified) design; `source` names it in messages.
BerthCase berth_case_from_json(const nlohmann::json& design_json, const std::string& source,
                               const std::string& hydro_stem_or_directory, const BerthCondition& condition);

/// Free segment lengths from the pretension targets (set_lengths_from_pretension) without the
/// line-reach check inside the Gauss-Newton iterations (for stiff lines its first guesses can
/// overstretch a line that the converged lengths do not), then the check on the converged lengths
/// at the pretension reference state (InputError naming the line, as load_design).
void set_line_lengths(Design& design, std::vector<std::string>* warnings = nullptr);

/// Appends library warnings with a prefix: the one place warnings are forwarded (their type will
/// change to a structured diagnostic).
void forward_warnings(std::vector<std::string>& to, const std::string& prefix, const std::vector<std::string>& from);
void forward_warnings(std::vector<std::string>& to, const std::string& prefix, const Diagnostics& from);

}  // namespace moorspec::optimise
