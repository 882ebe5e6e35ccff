// The quick yaw estimate of a berth case: eq. 8.6-8.13 (response/yaw.hpp) with, when a design is
// given, the ship's draft and Lpp for the validity checks, breast-line estimates (eq. 8.10) and
// the mass-spring yaw period (eq. 8.5) at the case's condition; its JSON and text report.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "moorspec/response/berth_case.hpp"
#include "moorspec/response/yaw.hpp"

namespace moorspec::yaw {

struct YawCaseResult {
  EstimateInputs inputs;                   ///< as used (draft and Lpp from the design when given)
  Estimate estimate;
  std::vector<BreastLineEstimate> breast;  ///< with a design
  std::optional<Equilibrium> equilibrium;  ///< with a design
  std::optional<double> natural_yaw_period_s;
  Diagnostics warnings;                    ///< estimate, case and statics
};

/// Runs the estimate; `berth` (optional) adds the design-dependent parts.
YawCaseResult run_yaw_case(EstimateInputs inputs, const response::BerthCase* berth);
nlohmann::json to_json(const YawCaseResult& r, const response::BerthCase* berth);
std::string full_report(const YawCaseResult& r, const response::BerthCase* berth);

}  // namespace moorspec::yaw
