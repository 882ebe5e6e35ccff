// A random realisation of a directional sea state and the wave forces it exerts on the ship, for the
// time-domain solver: the same sea states, spectra, spreading and database as `response`.
//
// First order: per directional component k (heading beta_k, density S_k), frequencies w_i drawn at
// random inside equal bins of width dw over the component's energetic range (inside the database
// range), amplitudes a_i = sqrt(2 S_k(w_i) dw), phases phi_i uniform; with A_i = a_i e^{i phi_i}
//
//     eta(t) = Re sum_i A_i e^{i w_i t}        (at the database origin),
//     F1(t)  = Re sum_i A_i X_G(w_i, beta_k) e^{i w_i t},   X_G = T^T X (per unit amplitude, CoG).
//
// Random frequencies inside the bins keep the record from repeating after 2 pi/dw.
//
// Slow drift by Newman's approximation in the factorised (geometric-mean) form
// T(w_i, w_j) = sgn sqrt(|D(w_i)| |D(w_j)|): per heading and mode (surge, sway, yaw about the CoG)
//
//     F2(t) = Re[ q_s(t) conj(q_a(t)) ],  q_a = sum_i A_i sqrt|D_i| e^{i w_i t},  q_s = sum_i A_i sgn(D_i) sqrt|D_i| e^{i w_i t}
//
// which holds only the difference-frequency terms (no sum frequencies), has the mean
// sum_i a_i^2 D_i = 2 int S D dw (the mean drift of `response`) and, like `response`, no
// interaction between directional components. D comes from response::mean_drift_coefficients.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

#include "moorspec/core/core.hpp"
#include "moorspec/hydro/hydro.hpp"
#include "moorspec/waves/sea_state.hpp"

namespace moorspec::timedomain {

struct WaveForcingOptions {
  std::uint64_t seed = 1;
  /// Duration the realisation must not repeat within [s]: sets dw = 2 pi / duration per bin unless
  /// that needs more than `max_components` components over all headings.
  double duration_s = 3.0 * 3600.0;
  int max_components = 3000;       ///< over all directional components together
  int min_frequencies_per_heading = 64;
  double energy_tail = 1e-4;        ///< energetic range = quantiles [tail, 1 - tail] of each component's m0
  bool slow_drift = true;           ///< Newman slow drift (needs drift coefficients; else none)
  ExcitationInterpolation interpolation = ExcitationInterpolation::modulus_phase;
};

/// One harmonic component of the realisation.
struct WaveHarmonic {
  double omega_rad_s = 0;
  double amplitude_m = 0;
  double phase_rad = 0;
  int heading_index = 0;              ///< directional component index in the sea state
  Vec6c force_per_amplitude;          ///< X_G(w, beta) [N/m, N m/m] about the CoG
  Eigen::Vector3d drift_sqrt = Eigen::Vector3d::Zero();  ///< sqrt|D| (surge, sway, yaw) [sqrt(N)/m ...]
  Eigen::Vector3d drift_sign = Eigen::Vector3d::Zero();  ///< sgn D
};

class WaveRealisation {
 public:
  /// ModelError when the sea state has no energy inside the database range.
  WaveRealisation(const HydroDatabase& db, const Vec3& cog_from_origin_m, const waves::DirectionalSeaState& sea,
                  const WaveForcingOptions& options = {});

  /// Forces at t_k = t0 + k h, k = 0..n-1, about the CoG [N, N m]: first order into `first`
  /// (6 x n), slow drift into `drift` (6 x n; surge, sway, yaw rows, zeros elsewhere), elevation at
  /// the database origin into `elevation` (n) [m]. Resizes only when the sizes differ.
  void sample(double t0_s, double h_s, Eigen::Index n, Eigen::MatrixXd& first, Eigen::MatrixXd& drift,
              Eigen::VectorXd& elevation) const;

  const std::vector<WaveHarmonic>& harmonics() const { return harmonics_; }
  bool has_slow_drift() const { return slow_drift_; }
  double frequency_step_rad_s() const { return min_step_; }
  double max_frequency_rad_s() const { return max_omega_; }
  double mean_drift_check(int mode) const;  ///< sum a^2 D of mode 0 (surge), 1 (sway), 5 (yaw) [N, N m]
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  std::vector<WaveHarmonic> harmonics_;
  int heading_count_ = 0;
  bool slow_drift_ = false;
  double min_step_ = 0, max_omega_ = 0;
  std::vector<std::string> notes_;
};

}  // namespace moorspec::timedomain
