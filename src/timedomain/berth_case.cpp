#include "moorspec/timedomain/berth_case.hpp"

#include <iomanip>
#include <sstream>

namespace moorspec::timedomain {
namespace {
std::string fixed2(double v) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(2) << v;
  return o.str();
}
}  // namespace

BerthCase load_berth_case(const std::string& design_path, const std::string& hydro, double water_level_m, double loading_pct) {
  BerthCase c;
  c.design = load_design(design_path);
  const PretensionResult pre = set_lengths_from_pretension(c.design);
  c.loading = c.design.ship.at_loading(loading_pct);
  c.water_depth_m = water_level_m - c.design.jetty.bottom_level_m;
  c.database = response::choose_database(hydro, c.loading.draft_m, c.water_depth_m);
  c.condition.water_level_m = water_level_m;
  c.condition.loading_pct = loading_pct;
  c.warnings.push_back("hydro database used: " + c.database.description + "; berth depth " + fixed2(c.water_depth_m) +
                       " m, ship draft " + fixed2(c.loading.draft_m) + " m");
  for (const auto& w : c.database.warnings) c.warnings.push_back(w.message);
  for (const auto& w : pre.warnings) c.warnings.push_back("pretension: " + w.message);
  return c;
}

}  // namespace moorspec::timedomain
