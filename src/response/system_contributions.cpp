// The part of each wave system of a sea state in the response (issue 15, "contribution of each
// sea-state component").
//
// Wave frequency. The response spectrum is a sum over the directional components k of the sea,
// S_q(w) = sum_k S_k(w) |H_q(w, beta_k)|^2 (response.hpp), and each component belongs to exactly one
// wave system s, so S_q = sum_s S_q,s with S_q,s the sum over the system's components: the m0 of a
// system alone is exact and the systems' m0 add up to the total (on the same frequency grid and
// transfer table, to rounding).
//
// Slow drift. The second-order force is quadratic in the whole elevation. Within one spread system
// every pair of directions interacts; between separate systems the model has no cross terms
// (docs/response.md §5, as TERMSIM), so the force spectrum of the sea is the sum of the systems'
// own. Each system's slow drift is computed alone (its own energetic difference-frequency grid,
// the same slow-drift form as the whole sea), and the remainder total - sum is reported: with no
// cross terms in the model it measures only the different integration grids.
#include "response/system_contributions.hpp"

#include <cmath>

namespace moorspec::response {

namespace {

/// The sea split into its wave systems (or into its components when they do not map onto them).
std::vector<waves::DirectionalSeaState> split_by_system(const waves::DirectionalSeaState& sea,
                                                        std::vector<SystemContribution>& out) {
  std::vector<waves::DirectionalSeaState> parts;
  if (const auto by_system = components_of_systems(sea)) {
    for (std::size_t s = 0; s < by_system->size(); ++s) {
      const waves::WaveSystem& w = sea.systems[s];
      waves::DirectionalSeaState part;
      part.name = w.label;
      part.systems = {w};
      for (std::size_t k : (*by_system)[s]) part.components.push_back(sea.components[k]);
      parts.push_back(std::move(part));
      SystemContribution c;
      c.label = w.label;
      c.hs_m = w.shoaling_factor * waves::significant_wave_height_m(*w.spectrum);
      c.tp_s = 2.0 * units::pi / w.spectrum->peak_frequency_rad_s();
      c.direction_deg = units::to_deg(w.direction_rad);
      out.push_back(std::move(c));
    }
    return parts;
  }
  for (const waves::SeaComponent& k : sea.components) {
    waves::DirectionalSeaState part;
    part.name = k.label;
    part.components = {k};
    parts.push_back(std::move(part));
    SystemContribution c;
    c.label = k.label;
    c.hs_m = waves::significant_wave_height_m(*k.spectrum);
    c.tp_s = 2.0 * units::pi / k.spectrum->peak_frequency_rad_s();
    c.direction_deg = units::to_deg(k.heading_rad);
    out.push_back(std::move(c));
  }
  return parts;
}

}  // namespace

void system_contributions(const HydroDatabase& db, const waves::DirectionalSeaState& sea, const TransferTable& table,
                          const Eigen::MatrixXd& rows, double mu_max_rad_s, const Vec3& cog_from_origin_m,
                          const DriftOptions& drift_options, ResponseResult& r) {
  r.systems.clear();
  r.slow_drift_remainder_variance.clear();
  const std::vector<waves::DirectionalSeaState> parts = split_by_system(sea, r.systems);
  const Eigen::Index nq = rows.rows();
  SpectrumWorkspace ws;
  for (std::size_t s = 0; s < parts.size(); ++s) {
    response_spectra(table, parts[s], ws);
    auto& v = r.systems[s].wave_frequency_variance;
    v.resize(static_cast<std::size_t>(nq));
    for (Eigen::Index q = 0; q < nq; ++q) v[static_cast<std::size_t>(q)] = row_moments(r.omega_rad_s, ws.spectra, q).m0;
    r.systems[s].wave_frequency_spectra = ws.spectra.topRows(nq);  // the table may carry element rows too
  }
  if (!(mu_max_rad_s > 0) || parts.size() < 2 || r.mu_rad_s.size() < 2) return;

  // Slow drift of the whole sea: the low-frequency spectra less the wind-gust part.
  r.slow_drift_remainder_variance.assign(static_cast<std::size_t>(nq), 0.0);
  for (Eigen::Index q = 0; q < nq; ++q) {
    double m0 = row_moments(r.mu_rad_s, r.low_frequency_spectra, q).m0;
    if (r.wind_spectra.rows() > q) m0 -= row_moments(r.mu_rad_s, r.wind_spectra, q).m0;
    r.slow_drift_remainder_variance[static_cast<std::size_t>(q)] = m0;
  }
  for (std::size_t s = 0; s < parts.size(); ++s) {
    const DriftForceSpectrum force = drift_force_spectrum(db, cog_from_origin_m, parts[s], drift_options);
    const LowFrequencyResponse lf = low_frequency_response(db, r.system, force, rows, r.modes, mu_max_rad_s, drift_options);
    auto& v = r.systems[s].slow_drift_variance;
    v.resize(static_cast<std::size_t>(nq));
    for (Eigen::Index q = 0; q < nq; ++q) {
      v[static_cast<std::size_t>(q)] = row_moments(lf.mu_rad_s, lf.spectra, q).m0;
      r.slow_drift_remainder_variance[static_cast<std::size_t>(q)] -= v[static_cast<std::size_t>(q)];
    }
  }
}

}  // namespace moorspec::response
