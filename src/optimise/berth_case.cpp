// Shared set-up of the optimise commands (berth_case.hpp).
#include "moorspec/optimise/berth_case.hpp"

#include <sstream>

#include "moorspec/core/json_input.hpp"

namespace moorspec::optimise {

void forward_warnings(std::vector<std::string>& to, const std::string& prefix, const std::vector<std::string>& from) {
  for (const auto& w : from) to.push_back(prefix + w);
}

void forward_warnings(std::vector<std::string>& to, const std::string& prefix, const Diagnostics& from) {
  for (const auto& w : from) to.push_back(prefix + w.message);
}

void set_line_lengths(Design& design, std::vector<std::string>* warnings) {
  StaticOptions o;
  o.check_line_lengths = false;
  const PretensionResult pre = set_lengths_from_pretension(design, o);
  if (warnings) forward_warnings(*warnings, "pretension: ", pre.warnings);
  BerthCondition ref;
  ref.water_level_m = design.pretension_reference.water_level_m;
  ref.loading_pct = design.pretension_reference.loading_pct;
  MooringModel(design, ref).check_line_lengths();
}

BerthCase load_berth_case(const std::string& design_file, const std::string& hydro, const BerthCondition& condition) {
  return berth_case_from_json(parse_json_file(design_file), design_file, hydro, condition);
}

BerthCase berth_case_from_json(const nlohmann::json& design_json, const std::string& design_file, const std::string& hydro,
                               const BerthCondition& condition) {
  BerthCase c;
  c.design_file = design_file;
  c.design_json = design_json;
  c.design = design_from_json(c.design_json, design_file);
  set_line_lengths(c.design, &c.warnings);
  c.condition = condition;
  const LoadingCondition loading = c.design.ship.at_loading(condition.loading_pct);
  c.water_depth_m = condition.water_level_m - c.design.jetty.bottom_level_m;
  if (!(c.water_depth_m > loading.draft_m))
    throw InputError(design_file, "jetty/bottom_level_m", "water depth at the berth condition is not above the draft");
  c.database = response::choose_database(hydro, loading.draft_m, c.water_depth_m);
  c.warnings.insert(c.warnings.begin(), "hydro database used: " + c.database.description);
  forward_warnings(c.warnings, "", c.database.warnings);
  return c;
}

}  // namespace moorspec::optimise
