// The Withnell Bay berth in the report's swell (Table 6.2), shared by the linearisation studies
// (tools/study_linearisation.cpp, tools/study_linearisation_equivalent.cpp; docs/linearisation.md).
#pragma once

#include <string>

#include "moorspec/response/berth_case.hpp"
#include "source_dir.hpp"

namespace moorspec::tools {

struct SwellCase {
  const char* name;
  double loading_pct, tp_s, direction_deg, spreading_deg;
};

// Table 6.2: July 22 (laden, T_m 14.0 s, 189 deg, 30 deg spreading) and July 21 (ballast, 15.7 s,
// 183 deg, 33 deg). The table gives T_m; it is used as the JONSWAP peak period (gamma 3.3) here.
inline constexpr SwellCase kSwellCases[] = {{"laden", 100.0, 14.0, 189.0, 30.0}, {"ballast", 0.0, 15.7, 183.0, 33.0}};

/// The repository's design and hydro/ at water level 0 and the case's loading.
inline response::BerthCase withnell_bay_case(const SwellCase& sc) {
  const std::string root = moorspec::configured_source_dir();
  response::CaseRequest request;
  request.design_path = root + "/designs/withnell-bay/design.json";
  request.hydro = root + "/hydro";
  request.water_level_m = 0.0;
  request.loading_pct = sc.loading_pct;
  request.require_database = true;
  return response::prepare_case(request);
}

/// The case named `name` ("laden" or "ballast"), or nullptr.
inline const SwellCase* find_swell_case(const std::string& name) {
  for (const auto& c : kSwellCases)
    if (name == c.name) return &c;
  return nullptr;
}

}  // namespace moorspec::tools
