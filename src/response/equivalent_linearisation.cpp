// The equivalent linearisation's fixed-point pass (equivalent_linearisation.hpp).
#include "moorspec/response/equivalent_linearisation.hpp"
#include "core/format.hpp"

#include <algorithm>
#include <cmath>

namespace moorspec::response {

bool equivalent_linearisation_pass(const LinearisationOptions& o, int pass, const std::vector<double>& response_std,
                                   ElementMotionStd& used, LinearisationReport& report) {
  const std::size_t n_lines = used.line_distance_m.size();
  if (response_std.size() != n_lines + used.fender_deflection_m.size())
    throw ModelError("equivalent_linearisation_pass: " + std::to_string(response_std.size()) + " element stds for " +
                     std::to_string(n_lines) + " lines and " + std::to_string(used.fender_deflection_m.size()) + " fenders");
  auto element = [&](std::size_t e) -> double& {
    return e < n_lines ? used.line_distance_m[e] : used.fender_deflection_m[e - n_lines];
  };
  double change = 0.0;
  for (std::size_t e = 0; e < response_std.size(); ++e)
    change = std::max(change, std::abs(response_std[e] - element(e)) /
                                  (o.relative_tolerance * response_std[e] + o.absolute_tolerance_m));
  report.last_change = change;
  report.iterations = pass;
  report.line_distance_std_m = used.line_distance_m;
  report.fender_deflection_std_m = used.fender_deflection_m;
  const bool converged = pass > 0 && change <= 1.0;
  if (converged || pass >= o.max_iterations) {
    report.converged = converged;
    return true;
  }
  for (std::size_t e = 0; e < response_std.size(); ++e) element(e) += o.relaxation * (response_std[e] - element(e));
  return false;
}

Diagnostic equivalent_linearisation_not_converged(const LinearisationOptions& o, const LinearisationReport& report,
                                                  const std::string& where) {
  return warning("equivalent_linearisation_not_converged", "linearisation",
                 "equivalent linearisation of the lines and fenders did not converge in " +
                     std::to_string(o.max_iterations) + " iterations" + (where.empty() ? "" : " (" + where + ")") +
                     " (element std change " + format::significant(report.last_change, 3) + " x the tolerance); the last iterate is used",
                 report.last_change, 1.0, "-");
}

}  // namespace moorspec::response
