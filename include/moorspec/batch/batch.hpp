// Batches of sea states on one berth design (issue 12): a hindcast or scatter table through the
// spectral response, one result per case, failed cases kept with their reason.
//
// Fast path (default). Everything that does not depend on the sea is made once per berth
// condition (water level, loading) and database: the static equilibrium, the motion system, the
// natural modes, the transfer functions H_q(w, beta) of every output quantity on a fixed frequency
// grid (uniform step over the database range, refined at the moored resonances as the response
// solver does), and from them the real products
//     P_q(w, h) = |H_q(w, beta_h)|^2,   C_q(w, h) = Re(H_q(w, beta_h) conj H_q(w, beta_h+1)),
// kept as the 21 products of the six motions from which every row's follow (motion_pairs.hpp).
// A sea component at heading beta between beta_h and beta_h+1 (weight t on h+1) has
// |(1 - t) H_h + t H_h+1|^2 = (1 - t)^2 P_h + t^2 P_h+1 + 2 t (1 - t) C_h, so per case only the
// spreading weights are folded into per-heading coefficients a_h, b_h and
//     S_q(w) = S(w) sum_h (a_h P_q(w, h) + b_h C_q(w, h))
// is summed into the spectral moments (of the 21 motion pairs; each row's moments are their
// quadratic form at the end); the statistics are response::quantity_statistics
// (eq. 6.3-6.5). The sea state costs no quadrature (fast_sea_state.hpp).
//
// Line and fender maxima as `moorspec response` (BatchOptions::response.linearisation.maxima,
// default element_law): the element coordinates (fairlead-hook distances, fender deflections) ride
// along as extra rows of the products, their moments (wave + slow drift) and linearised mean drift
// shift go through response::apply_element_law_maxima (eq. 6.3-6.5 on the coordinate mapped
// through the element's law; docs/linearisation.md §8). gaussian_force: eq. 6.3-6.5 on the force.
//
// The fast path is the wave-frequency response without the second-order terms: it equals
// `moorspec response --no-drift` for the same case to the frequency-grid difference (measured in
// tests/batch/test_batch.cpp, docs/batch.md). `full_response` runs response::analyse per case
// instead (the same result as `moorspec response`, slow drift included; ~1000x slower).
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "moorspec/batch/cases.hpp"
#include "moorspec/batch/fast_drift.hpp"
#include "moorspec/batch/fast_sea_state.hpp"
#include "moorspec/batch/motion_pairs.hpp"
#include "moorspec/criteria/criteria.hpp"
#include "moorspec/mooring/line_law_table.hpp"
#include "moorspec/response/berth_case.hpp"
#include "moorspec/response/element_maxima.hpp"
#include "moorspec/response/response.hpp"

namespace moorspec::batch {

/// The batch needs excitation: a refused database cannot be replaced by `--hydro none`.
inline response::DatabaseMatchOptions batch_match_options() {
  response::DatabaseMatchOptions o;
  o.database_optional = false;
  return o;
}

struct BatchOptions {
  /// Hydro database stem or directory (response::choose_database per condition). Required.
  std::string hydro;
  response::SystemOptions system;
  response::StatisticsOptions statistics;
  /// Uniform step of the fixed frequency grid over the database range [rad/s]. With the resonance
  /// refinement below, the measures differ from a 10x finer grid by < 1e-3 (docs/batch.md).
  double omega_step_rad_s = 0.01;
  /// Resonance refinement of the grid: points per damping bandwidth zeta w_n, and bandwidths on
  /// each side (the response solver's rule is 6 and 6; docs/batch.md has the convergence study).
  int points_per_bandwidth = 3;
  double bandwidths_each_side = 4.0;
  /// Fewer than this fraction of the wave energy inside the database range: the case fails
  /// (as response::analyse's require_energy_in_range).
  double min_energy_fraction = 0.95;
  /// Per case response::analyse instead of the fast path (includes mean and slow drift).
  bool full_response = false;
  /// Fast path: Newman slow drift and the mean drift (linearised) as fast_drift.hpp; false: the
  /// wave-frequency response only (= `moorspec response --no-drift`).
  bool slow_drift = true;
  /// Step of the fast path's drift grid [rad/s] (docs/batch.md: convergence).
  double drift_step_rad_s = 0.01;
  /// Options of the full path; of the fast path only `linearisation.maxima` (the fast path is
  /// tangent: `linearisation.method` must stay tangent unless full_response).
  response::ResponseOptions response;
  /// Fast path, element-law maxima: the quadrature of their integrals. The Gumbel rule
  /// (response/element_maxima.hpp) costs ~1/8 of the composite reference `response` uses, with a
  /// residual against it below 2e-4 on the knotted rope laws (10 % of the grid tolerance of
  /// docs/batch.md; tests/response/test_element_maxima.cpp).
  response::MaximaQuadrature element_maxima_quadrature = response::MaximaQuadrature::gumbel_rule;
  /// Fast path, element-law maxima: also the 10-minute (interval) maxima of the lines and fenders
  /// through their laws. The batch writes only 3-hour maxima, so by default they are not
  /// integrated (half the law evaluations) and are NaN in statistics() for those rows.
  bool element_interval_maxima = false;
  /// Lines held at the lengths of the design's pretension reference in every condition (the
  /// default, as every command) or re-tensioned to their pretensions at each case's water level
  /// and loading (one set of lengths, statics and line laws per condition).
  response::LineTending tending = response::LineTending::held;
  /// The database-to-ship comparison per condition (response/berth_case.hpp): a database of
  /// another ship fails that condition's cases with the reason, unless forced.
  response::DatabaseMatchOptions match = batch_match_options();
  int threads = 1;                     ///< worker threads (>= 1)
};

/// Everything of one berth condition that does not depend on the sea state.
struct ConditionModel {
  double water_level_m = 0.0;
  double loading_pct = 50.0;
  /// The design of this condition: the runner's (lines held) or a copy with the line lengths set
  /// from the pretensions at this condition (BatchOptions::tending retensioned).
  std::shared_ptr<const Design> design;
  /// Its lines' tension laws tabulated (fast path with element-law maxima; shared by every
  /// condition when the lines are held).
  std::shared_ptr<const std::vector<LineLawTable>> line_laws;
  std::string error;  ///< non-empty: the set-up failed; every case of this condition fails with it
  std::string database_description;
  Diagnostics warnings;  ///< database choice, statics ("statics: " prefix), system
  std::shared_ptr<const HydroDatabase> database;
  Equilibrium equilibrium;
  response::MotionSystem system;
  response::NaturalModes modes;
  std::vector<response::Quantity> quantities;  ///< standard_quantities with the manifold
  /// Rows of the products and drift tables: the quantities, then (element-law maxima) the element
  /// coordinates of response::element_coordinate_rows (lines, then fenders).
  std::size_t row_count = 0;
  response::TransferTable headings;            ///< grid and heading set (transfer values dropped)
  Eigen::VectorXd trapezoid_weight;            ///< node weights of the trapezoidal rule [rad/s]
  /// pair_products[((f * n_heading + h) * 2 + k) * 21 + e]: the motion pairs of motion_pairs.hpp,
  /// k = 0 P_e(w_f, h) = Re(xi_i conj xi_j) at heading h, k = 1 the symmetrised products of
  /// headings h and h + 1 (wrapping if periodic; 0 past the last). Every row's P_q and C_q are
  /// sum_e c_e(r_q) of these, so the per-case sum runs over 21 pairs, not over the rows.
  std::vector<double> pair_products;
  /// pair_coefficients[q * 21 + e] = c_e(r_q) of each row (quantities, then element coordinates).
  std::vector<double> pair_coefficients;
  /// Slow and mean drift tables (fast_drift.hpp); disabled without drift data or slow_drift.
  FastDrift drift;
};

/// Per-thread buffers of the fast path (sized on first use; nothing allocates per case after).
struct CaseWorkspace {
  std::vector<double> density, heading_a, heading_b, m0, m1, m2, m4;
  std::vector<int> active_headings;
  std::vector<criteria::QuantityExtreme> extremes;
  std::vector<response::QuantityStatistics> statistics;
  std::vector<double> mean_shift;  ///< linearised mean drift offset per row (quantities, elements)
  FastDriftWorkspace drift;
};

/// The outcome of one case: measures and criteria (the per-quantity statistics are not kept: a
/// batch of 1e5 cases would hold 600 MB; BatchRunner::statistics gives them for one case).
/// `ok` false keeps the reason (bad row or failed analysis).
struct CaseOutcome {
  SeaCase input;
  bool ok = false;
  std::string reason;
  criteria::CaseMeasures measures;
  std::vector<criteria::CriterionResult> criteria;
  bool pass = false;  ///< every criterion passed (false for a failed case)
};

using ProgressCallback = std::function<void(std::size_t done, std::size_t total)>;

class BatchRunner {
 public:
  /// `design` must have its line lengths set (set_lengths_from_pretension) and outlive the runner;
  /// `criteria` may be null (no pass/fail).
  BatchRunner(const Design& design, BatchOptions options, const criteria::CriteriaSet* criteria = nullptr);

  /// Builds the condition models of the cases' distinct (water level, loading), the JONSWAP scale
  /// nodes and spreading weights they need. Set-up failures are kept per condition, not thrown.
  void prepare(const std::vector<SeaCase>& cases);

  /// The water level and loading of a case: its own, else the design's pretension reference.
  BerthCondition condition_of(const SeaCase& c) const;
  /// The condition of a case (prepare() must have seen it; ModelError otherwise).
  const ConditionModel& condition(double water_level_m, double loading_pct) const;
  const ConditionModel& condition(const SeaCase& c) const;

  /// Statistics of every quantity for one valid case (fast or full path), in the order of the
  /// condition's quantities, written to ws.statistics (fast path with element-law maxima: the
  /// lines' and fenders' interval maxima are NaN unless BatchOptions::element_interval_maxima).
  /// Throws ModelError or InputError for a case that cannot be analysed.
  const std::vector<response::QuantityStatistics>& statistics(const SeaCase& c, CaseWorkspace& ws) const;

  /// One case; never throws (failures become ok = false with the reason). The outcome's input
  /// carries the water level and loading used (condition_of).
  CaseOutcome run_case(const SeaCase& c, CaseWorkspace& ws) const;

  /// The cases of `shard` (in file order), on options.threads threads; results in case order and
  /// independent of the thread count. `progress` (may be empty) is called from the calling thread.
  std::vector<CaseOutcome> run(const std::vector<SeaCase>& cases, const Shard& shard = {},
                               const ProgressCallback& progress = {}) const;

  const Design& design() const { return design_; }
  const BatchOptions& options() const { return options_; }
  const criteria::CriteriaSet* criteria() const { return criteria_; }
  /// "wave-frequency fast path ..." or "full response ..." (for result files).
  std::string model_description() const;
  /// True when the line and fender maxima go through the element laws (options.response.linearisation.maxima).
  bool element_law_maxima() const;
  /// The conditions built so far, in (water level, loading) order.
  std::vector<const ConditionModel*> conditions() const;

 private:
  void build_condition(ConditionModel& m) const;
  void fast_statistics(const ConditionModel& m, const SeaCase& c, CaseWorkspace& ws) const;
  std::vector<response::QuantityStatistics> full_statistics(const ConditionModel& m, const SeaCase& c) const;

  const Design& design_;
  BatchOptions options_;
  const criteria::CriteriaSet* criteria_;
  std::map<std::pair<double, double>, std::unique_ptr<ConditionModel>> conditions_;
  JonswapScaleTable scale_;
  SpreadingTable spreading_;
  /// The lines' tension laws tabulated once (fast path with element-law maxima, lines held: one
  /// table per line serves every condition).
  std::shared_ptr<const std::vector<LineLawTable>> line_laws_;
};

/// The fixed frequency grid of a condition: uniform step over [omega_min, omega_max] plus the
/// resonance refinement of the response solver (spacing zeta w_n / 6 within +-6 zeta w_n and
/// coarser shoulders to +-30 zeta w_n; zeta clamped to [0.2 %, 50 %]) [rad/s].
Eigen::VectorXd batch_frequency_grid(double omega_min_rad_s, double omega_max_rad_s, double step_rad_s,
                                     const response::NaturalModes& modes, int points_per_bandwidth = 6,
                                     double bandwidths_each_side = 6.0);

}  // namespace moorspec::batch
