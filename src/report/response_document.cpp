// The response document of `moorspec report --design`: the analysis runs through the library's case
// layer (response/berth_case.hpp), exactly as `moorspec response --json --spectra` runs it, and the
// moored RAOs at the sea's mean directions are attached for the report's RAO section.
#include <algorithm>
#include <cmath>

#include "moorspec/report/report.hpp"

namespace moorspec::report {

nlohmann::json response_document(const response::BerthCase& c, const waves::DirectionalSeaState& sea,
                                 const response::ResponseOptions& options) {
  const response::ResponseResult r = response::run_response_case(c, sea, options);
  nlohmann::json doc = response::to_json(c, sea, r, true);
  doc["kind"] = "response";
  std::vector<double> headings_deg;  // one per wave system, in [0, 360)
  for (const auto& s : sea.systems) {
    double d = std::fmod(units::to_deg(s.direction_rad), 360.0);
    if (d < 0) d += 360.0;
    if (std::none_of(headings_deg.begin(), headings_deg.end(), [&](double h) { return std::abs(h - d) < 1e-9; }))
      headings_deg.push_back(d);
  }
  doc["raos"] = response::to_json(c, response::run_rao_case(c, headings_deg, options.system));
  return doc;
}

}  // namespace moorspec::report
