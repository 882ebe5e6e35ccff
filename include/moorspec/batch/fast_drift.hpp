// Slow drift in the batch fast path (issue 12): Newman's approximation of the difference-frequency
// force (the full path's form when the database has no difference QTF, response_drift.cpp) with
// everything that does not depend on the sea made once per berth condition.
//
// Per condition, on a uniform wave-frequency grid w_i = w_0 + i dw over the database range:
//   - D_h(w) = mean drift coefficients (surge, sway, yaw about the CoG) at each database heading h
//     on the grid and its half steps (response::mean_drift_coefficients: the same table and
//     interpolation as the full path); the products A_h = D_h D_h^T and, for the heading pair
//     (h, h + 1), X_h = D_h D_h+1^T + D_h+1 D_h^T (6 entries each), so that at a heading between
//     them (weight t on h + 1)  D D^T = (1 - t)^2 A_h + t^2 A_h+1 + t (1 - t) X_h;
//   - the low-frequency transfer kernels: response::low_frequency_response (the full path's LF
//     solve and grid) driven by unit force cross-spectra gives G_q,pr(mu) = Re(H_qp conj H_qr)
//     terms; folded with the linear interpolation of the force spectrum between its samples
//     mu_m = m dw and the trapezoidal weights, K^k_m,pr,q = sum_j w_j mu_j^k phi_m(mu_j) G_q,pr(mu_j),
//     so that the LF moments are m_k,q = sum_m sum_pr S_F,pr(mu_m) K^k_m,pr,q (the kernels are
//     kept for the 21 motion pairs, motion_pairs.hpp, and each row's follow from them);
//   - the mean offset per unit mean drift force: R = quantity_rows * (C + K)^-1 (surge, sway, yaw
//     columns), the linearised effect of the mean drift in the statics on each quantity's mean.
// Per case: the pair weights of the spreading (every pair of directions of a spread system at its
// mean heading, weight p_a p_b; long-crested and the two directions of a two-direction split
// without cross pairs, weight p_a^2), folded into per-heading coefficients; E(w) = sum W D D^T on
// the half-step grid; the Newman force spectrum
//     S_F(mu_m) = 8 dw sum_i S(w_i) S(w_i + mu_m) E(w_i + mu_m / 2)       (response_drift.cpp)
// the mean drift force F = 2 int S D dw, and the LF moments. No allocation per case after the
// workspace's first use.
//
// What differs from response::analyse (measured in tests/batch/test_batch.cpp, docs/batch.md):
// the mean drift enters the quantities' means linearly (R F) instead of a new static equilibrium,
// and the wave-frequency transfer functions stay those of the equilibrium without drift; the
// grids are the batch's (dw uniform, LF samples to 2x the highest horizontal natural frequency).
// A database with a difference QTF would give `analyse` the full-QTF form; the fast path stays
// with Newman and says so.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "moorspec/response/response.hpp"
#include "moorspec/waves/spreading.hpp"

namespace moorspec::batch {

struct FastDriftOptions {
  /// Uniform step of the wave-frequency grid of the force integral and of the force samples in
  /// mu [rad/s] (docs/batch.md: convergence).
  double omega_step_rad_s = 0.01;
  /// The full path's drift options (LF grid points, extra LF damping).
  response::DriftOptions drift;
};

/// The per-condition tables (see the file comment). `enabled` false: no drift data in the
/// database (the note says so) or slow drift not asked for.
struct FastDrift {
  bool enabled = false;
  std::string note;
  double omega0 = 0, step = 0;
  std::size_t n = 0;    ///< wave-frequency nodes
  std::size_t nh = 0;   ///< database headings
  std::size_t nq = 0;   ///< quantities
  std::size_t n_mu = 0; ///< force samples mu_m = m * step, m < n_mu
  std::vector<double> trapezoid;  ///< n: trapezoidal weights of the wave-frequency grid [rad/s]
  std::vector<double> d;          ///< (i * nh + h) * 3 + p: D_h,p(w_i)
  std::vector<double> a, x;       ///< (j * nh + h) * 6 + e: A_h, X_h at w_0 + j dw / 2 (e: 00 11 22 01 02 12)
  /// ((k * n_mu + m) * 6 + e) * 21 + pair, k = 0, 1, 2, 4 -> 0..3: kernels of the 21 motion pairs
  /// (motion_pairs.hpp), from which every row's follow by its pair coefficients.
  std::vector<double> kernel;
  std::vector<double> mean_per_force;  ///< q * 3 + p: R [unit / N or unit / (N m)]
};

/// Builds the tables of one condition (ModelError when the LF system is singular).
FastDrift build_fast_drift(const HydroDatabase& db, const response::MotionSystem& system,
                           const response::NaturalModes& modes, const response::TransferTable& headings,
                           const Eigen::MatrixXd& quantity_rows, const FastDriftOptions& options = {});

/// Per-thread buffers (sized on first use).
struct FastDriftWorkspace {
  std::vector<double> density, coeff_mean, coeff_a, coeff_b, e, force;
  std::vector<int> active;
};

/// Adds the slow drift of one case: the LF moments of the 21 motion pairs to m0, m1, m2, m4 (size
/// 21; a row's moments are sum_e c_e(r) m_k,e) and the linearised mean drift offset of each row to
/// mean_shift (size nq). `offsets` as SpreadingTable gives them;
/// `independent_directions` for a two-direction split. `mean_drift` receives F (surge, sway, yaw
/// [N, N, N m]) when non-null.
void add_slow_drift(const FastDrift& drift, const response::TransferTable& headings, double hs_m, double tp_s,
                    double gamma, double alpha, double direction_rad, const std::vector<waves::HeadingWeight>& offsets,
                    bool independent_directions, FastDriftWorkspace& ws, double* m0, double* m1, double* m2, double* m4,
                    double* mean_shift, Eigen::Vector3d* mean_drift = nullptr);

}  // namespace moorspec::batch
