// Fast re-evaluation of the spectral response when only the mooring changes (issue 9).
//
// Between two candidate moorings of one berth (same ship, loading, water level, hydrodynamic
// database and design sea states) only the mooring stiffness K, the static line/fender states and
// their tension Jacobians change. Everything else of
//
//     Z(w) xi = X(w, beta),   Z = -w^2 (M + A(w)) + i w (B(w) + B_visc) + C + K
//
// is precomputed once on a fixed frequency grid: the real part -w^2 (M + A) + C, the imaginary part
// w (B + B_visc), the excitation X_G(w, beta_k) at every component heading of every sea state
// (heading-interpolated as response::compute_transfer does), and the spectral quadrature weights
// S_k(w_f) dw_f of each sea state (trapezoid). One evaluation is then, per frequency, one scaled
// 6x6 LU with the new K and one solve per heading, and the moments m0, m1, m2, m4 of every output
// quantity y = L xi per sea state; the statistics are response::quantity_statistics (eq. 6.3-6.5).
// The maxima of the line tensions and fender reactions are those of `moorspec response` by
// default: eq. 6.3-6.5 on each element's Gaussian coordinate (fairlead-hook distance, deflection;
// its row rides along in the same solve) mapped through the element's law
// (response/element_maxima.hpp, docs/linearisation.md §8); EvaluatorOptions::linearisation.maxima
// chooses.
//
// The lines and fenders are linearised at the static mean (tangent, default) or, with
// EvaluatorOptions::linearisation.method = equivalent, as response::analyse does it
// (docs/linearisation.md §7): per sea state, the element stiffnesses E[dF/dx] and forces E[F] of
// the Gaussian element coordinates, iterated to consistency with the element stds of that sea
// state's response (response::equivalent_linearisation_pass, the same rule and tolerances).
// The first pass, the tangent one, is one solve for all sea states; each further pass re-solves
// the statics with the expected laws and one sea state's spectra with its own K.
//
// First order (wave frequency) only: the slow drift and the mean drift in the statics are left out
// of the objective (docs/optimisation.md measures what that omits against response::analyse).
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "moorspec/core/core.hpp"
#include "moorspec/hydro/hydro.hpp"
#include "moorspec/mooring/design.hpp"
#include "moorspec/mooring/statics.hpp"
#include "moorspec/response/response.hpp"
#include "moorspec/waves/sea_state.hpp"

namespace moorspec::optimise {

/// One design sea state with its probability of occurrence (scatter-table cell or list entry).
struct DesignSeaState {
  std::string name;
  double probability = 1.0;  ///< [-], the set's probabilities are normalised to sum 1
  waves::DirectionalSeaState sea;
};

struct EvaluatorOptions {
  /// Uniform step of the fixed frequency grid [rad/s]. The grid spans the union of the sea states'
  /// energetic ranges (quantiles `energy_tail`, 1 - `energy_tail` of m0) inside the database range.
  /// 0.004 rad/s resolves the moored Withnell Bay modes (damping ratios 18-25 %, half-power width
  /// 2 zeta w_n >= 0.07 rad/s): halving it changes sigma by 6.5e-5 at most
  /// (tests/optimise/test_spectral_evaluator).
  double omega_step_rad_s = 0.004;
  /// The tail is small because the moored surge resonance (~37 s) lies below the swell band: with
  /// 1e-4 the grid stopped above it and surge sigma was 0.66 % low against response::analyse
  /// (which refines at the resonances); with 1e-7 the largest difference is 1.8e-4.
  double energy_tail = 1e-7;
  response::SystemOptions system;
  response::StatisticsOptions statistics;
  ExcitationInterpolation interpolation = ExcitationInterpolation::modulus_phase;
  double min_rcond = 1e-13;  ///< as response::TransferOptions
  /// The linearisation of the lines and fenders, as response::ResponseOptions::linearisation:
  /// `method` tangent (default) or equivalent (iterated per sea state with `relaxation`,
  /// `relative_tolerance`, `absolute_tolerance_m`, `max_iterations`, `mean_offset_shift`, the same
  /// defaults as `moorspec response`), and `maxima` of the line and fender forces: through the
  /// element laws (default) or of the linearised force taken Gaussian (the stds do not depend on
  /// it). Checked by the constructor (InputError naming the field).
  response::LinearisationOptions linearisation;
};

/// Statistics of one quantity in one sea state (SI; rotations in rad).
struct QuantitySeaStatistics {
  double mean = 0;          ///< static value
  double std = 0;           ///< sigma of the wave-frequency part
  double significant = 0;   ///< 2 sigma (eq. 8.7)
  double tz_s = 0;
  /// Mean of the interval (10-minute) maxima, deviation from the mean (eq. 6.3; lines and fenders
  /// through their laws with EvaluatorOptions::linearisation.maxima = element_law).
  double mean_max_interval = 0;
  double max_3h = 0;        ///< expected maximum over the duration, deviation from the mean (eq. 6.4/6.5; as above)
};

/// What one evaluation of a mooring gives.
struct MooringEvaluation {
  Equilibrium equilibrium;
  response::NaturalModes modes;
  std::vector<response::Quantity> quantities;           ///< 6 motions, manifold x/y/z, lines, fenders
  /// stats[s][q]: sea state s, quantity q (same order as `quantities`)
  std::vector<std::vector<QuantitySeaStatistics>> stats;
  std::vector<double> line_wll_N;                       ///< per line, MEG4 working load limit
  std::vector<double> fender_rated_reaction_N;          ///< per fender, rated reaction x units (0: unknown)
  int manifold_x = -1, manifold_y = -1;                 ///< indices of manifold.x/.y in `quantities`
  /// Per sea state, what the linearisation did (tangent: iterations 0, converged).
  std::vector<response::LinearisationReport> linearisation;
  /// Equivalent linearisation only, per sea state: the equilibrium of the expected element laws
  /// (mean offset shift) whose stiffness, means and Jacobians that sea state's statistics use.
  /// `equilibrium`, `modes` and `quantities` above stay the static tangent ones (k66 and the
  /// natural periods are the small-amplitude ones with either method).
  std::vector<Equilibrium> sea_equilibria;
  /// equivalent_linearisation_not_converged, one per sea state that did not converge.
  Diagnostics warnings;
};

/// Precomputed hydrodynamics of one berth condition and a set of design sea states.
class SpectralEvaluator {
 public:
  /// `baseline` (line lengths set) fixes the mass, hydrostatics, CoG and damping; the database
  /// must cover the sea states (ModelError otherwise, as response::analyse). InputError for an
  /// empty sea-state set.
  SpectralEvaluator(const Design& baseline, const BerthCondition& condition, const HydroDatabase& db,
                    std::vector<DesignSeaState> seas, const EvaluatorOptions& options = {});

  /// Statics of `design` (its line lengths set) at the condition, natural periods, and the
  /// spectral statistics of every quantity in every sea state. Throws ModelError when the statics
  /// fail (e.g. a line that cannot reach its hook).
  MooringEvaluation evaluate(const Design& design) const;

  /// The hot path: moments (m0, m1, m2, m4) of rows L (n_q x 6) per sea state for a mooring
  /// stiffness K [SI about the CoG]; moments[s * n_q + q]. No allocation after the first call with
  /// the same sizes (buffers are members: not thread-safe).
  void solve_moments(const Mat6& mooring_stiffness, const Eigen::MatrixXd& rows,
                     std::vector<statistics::SpectralMoments>& moments) const;

  /// The same for sea state `sea` alone (its headings and spectral weights): moments[q], n_q
  /// entries. No allocation after the first call with the same sizes. What each pass of the
  /// equivalent linearisation solves, with that sea state's stiffness.
  void solve_sea_moments(const Mat6& mooring_stiffness, const Eigen::MatrixXd& rows, std::size_t sea,
                         std::vector<statistics::SpectralMoments>& moments) const;

  /// The output rows evaluate() solves for `e`'s static equilibrium: response::quantity_rows of its
  /// quantities, then (maxima = element_law, or the equivalent linearisation, which needs the
  /// element stds) response::element_coordinate_rows of its equilibrium.
  Eigen::MatrixXd evaluation_rows(const MooringEvaluation& e) const;

  /// Statistics of every quantity of `e` (order of e.quantities) in sea state `sea` from the
  /// `moments` solve_moments gave for evaluation_rows(e), with the tangent linearisation at e's
  /// static equilibrium; `design` (the one evaluated) gives the line and fender laws. What
  /// evaluate() fills e.stats with for the tangent method (the equivalent one uses each sea
  /// state's own equilibrium and rows).
  std::vector<QuantitySeaStatistics> sea_statistics(const Design& design, const MooringEvaluation& e,
                                                    const std::vector<statistics::SpectralMoments>& moments,
                                                    std::size_t sea) const;

  /// Natural periods and damping ratios with the database's A(w) for a mooring stiffness.
  response::NaturalModes natural_modes(const Mat6& mooring_stiffness) const;

  const Eigen::VectorXd& omega_rad_s() const { return omega_; }
  const std::vector<DesignSeaState>& sea_states() const { return seas_; }
  const BerthCondition& condition() const { return condition_; }
  const response::MotionSystem& baseline_system() const { return system_; }
  const HydroDatabase& database() const { return db_; }
  /// Frequency band [rad/s] holding the central `fraction` of the energy of each sea state,
  /// united over the set (the swell band of the natural-period margin).
  std::pair<double, double> energy_band_rad_s(double fraction) const;
  const EvaluatorOptions& options() const { return options_; }

 private:
  EvaluatorOptions options_;
  BerthCondition condition_;
  HydroDatabase db_;                    // headings completed by symmetry
  response::MotionSystem system_;       // baseline: mass, C, damping, transport
  std::vector<DesignSeaState> seas_;
  Eigen::VectorXd omega_;
  std::vector<Mat6> real_part_;         // -w^2 (M + A) + C per frequency
  std::vector<Mat6> imag_part_;         // w (B + B_visc)
  std::vector<double> headings_;        // unique component headings [rad]
  std::vector<Eigen::Matrix<Complex, 6, Eigen::Dynamic>> excitation_;  // per frequency: X_G (6 x n_heading)
  struct Term { int sea; int heading; };
  std::vector<Term> terms_;             // one per (sea, component)
  Eigen::MatrixXd weights_;             // (n_terms x n_omega): S_k(w_f) dw_f
  // What one solve covers: the heading columns it solves for, and per term its weight row, its
  // column among those headings and its slot (sea state) in the moments.
  struct SolveTerm { int term; int column; int slot; };
  struct SolveSet { std::vector<int> headings; std::vector<SolveTerm> terms; };
  SolveSet all_seas_;                   // every sea state, slots = sea index
  std::vector<SolveSet> per_sea_;       // one sea state, slot 0
  void solve(const Mat6& k, const Eigen::MatrixXd& rows, const SolveSet& set, std::size_t slots,
             std::vector<statistics::SpectralMoments>& moments) const;
  std::vector<QuantitySeaStatistics> statistics_of(const Design& design, const Equilibrium& equilibrium,
                                                   const std::vector<response::Quantity>& quantities,
                                                   const statistics::SpectralMoments* moments, bool element_rows,
                                                   const std::vector<LineLawTable>* line_laws = nullptr) const;
  // buffers of solve_moments
  mutable Eigen::Matrix<Complex, 6, Eigen::Dynamic> rhs_, sol_;
  mutable Eigen::MatrixXcd out_, rows_c_;
};

}  // namespace moorspec::optimise
