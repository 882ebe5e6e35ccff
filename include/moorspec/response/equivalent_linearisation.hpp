// The fixed point of the equivalent (Gaussian) linearisation of the lines and fenders
// (docs/linearisation.md §7; LinearisationOptions in response.hpp): one pass of the iteration on
// the element stds and its non-convergence warning. The one implementation of the rule, used by
// response::analyse and optimise::SpectralEvaluator, so that both iterate alike.
#pragma once

#include <string>
#include <vector>

#include "moorspec/core/diagnostics.hpp"
#include "moorspec/mooring/statics.hpp"
#include "moorspec/response/response.hpp"

namespace moorspec::response {

/// One pass of the equivalent linearisation's fixed point, the rule of LinearisationOptions:
/// `response_std` are the element stds this pass gave (lines, then fenders [m]), `used` the ones it
/// was linearised with (pass 0: zeros, the tangent). Records the pass, the change
/// max |S - s| / (relative_tolerance S + absolute_tolerance_m) [-] and `used` in `report`. Returns
/// true when the iteration stops: converged (pass > 0 and change <= 1) or max_iterations reached
/// (report.converged says which); otherwise relaxes s <- s + relaxation (S - s) in `used` for the
/// next pass. ModelError when the sizes differ.
bool equivalent_linearisation_pass(const LinearisationOptions& options, int pass, const std::vector<double>& response_std,
                                   ElementMotionStd& used, LinearisationReport& report);

/// The warning `equivalent_linearisation_not_converged` for a report that stopped unconverged;
/// `where` (e.g. a sea state's name) is added to the message when non-empty.
Diagnostic equivalent_linearisation_not_converged(const LinearisationOptions& options, const LinearisationReport& report,
                                                  const std::string& where = {});

}  // namespace moorspec::response
