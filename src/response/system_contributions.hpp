// Internal: the part of each wave system of the sea state (swell, wind sea) in every quantity's
// response (ResponseResult::systems; docs/response.md §6a).
#pragma once

#include "moorspec/response/response.hpp"

namespace moorspec::response {

/// Fills r.systems (and r.slow_drift_remainder_variance) from the last pass of analyse(): the
/// wave-frequency m0 of each quantity per system from the pass's transfer table, and, when
/// mu_max_rad_s > 0 and the sea has more than one system, the slow drift of each system alone with
/// r.system and r.modes. `rows` are the reported quantities' rows (n_q x 6); r.omega_rad_s,
/// r.mu_rad_s, r.low_frequency_spectra and r.wind_spectra are those of the whole sea.
void system_contributions(const HydroDatabase& db, const waves::DirectionalSeaState& sea, const TransferTable& table,
                          const Eigen::MatrixXd& rows, double mu_max_rad_s, const Vec3& cog_from_origin_m,
                          const DriftOptions& drift_options, ResponseResult& r);

}  // namespace moorspec::response
