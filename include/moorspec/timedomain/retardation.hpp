// Retardation functions of the radiation problem (report eq. 4.11 / A.7, Ogilvie's relations):
//
//     R(t)  = (2/pi) int_0^inf B(w) cos(w t) dw                       [N s/m / s = N/m per m/s ...]
//     A(w)  = A_inf - (1/w) int_0^inf R(t) sin(w t) dt
//     B(w)  =         int_0^inf R(t) cos(w t) dt
//
// so that Cummins' equation (eq. 4.2 / A.6)
//
//     (M + A_inf) x'' + int_0^t R(t - tau) x'(tau) dtau + B_visc x' + F_restoring(x) = F_waves(t)
//
// has, for a linear restoring force, the same transfer function as the frequency-domain system.
//
// Truncation (documented in docs/timedomain.md): B(w) is taken piecewise linear between the
// database frequencies, linear to 0 at w = 0 and, above the last frequency w_max, ramped linearly to
// 0 at `tail_factor` * w_max (the database has nothing above w_max; the ramp keeps R(t) decaying
// like 1/t^2 instead of the sin(w_max t)/t of a hard cut). The integral of each linear piece is
// exact (closed form). The kernel is then cut at `memory_s`; `check_reconstruction` measures what
// both truncations cost at the database frequencies.
#pragma once

#include <vector>

#include "moorspec/core/core.hpp"
#include "moorspec/hydro/hydro.hpp"

namespace moorspec::timedomain {

struct RetardationOptions {
  double time_step_s = 0.1;   ///< kernel sample step (= the integrator step) [s]
  double memory_s = 60.0;     ///< kernel length; R(t) = 0 beyond [s]
  /// B(w) above the database's last frequency w_max is ramped linearly to 0 at tail_factor w_max [-].
  double tail_factor = 1.5;
};

/// Sampled retardation kernel about the CoG: R_k = R(k dt), k = 0..n-1 [SI: N/m, N, N m per
/// unit velocity per second], and the infinite-frequency added mass A_inf about the CoG [SI].
struct RetardationKernel {
  double time_step_s = 0.1;
  std::vector<Mat6> samples;
  Mat6 added_mass_infinite = Mat6::Zero();
  std::string added_mass_infinite_source;  ///< "database (w = inf row)" or "A.7 at w_max"
  std::size_t size() const { return samples.size(); }
};

/// R(t) at one time from the database's B(w) transported to the CoG (transport T: B_G = T^T B T)
/// [SI], exact for the piecewise-linear B described above.
Mat6 retardation_at(const HydroDatabase& db, const Mat6& transport, double t_s, double tail_factor = 1.5);

/// The kernel on k dt, k = 0..memory/dt, and A_inf about the CoG: the database's w = inf row when
/// present, else A.7 evaluated at the highest database frequency (A_inf = A(w') + (1/w') int R sin).
/// ModelError for a database without B or with a non-positive step/memory.
RetardationKernel make_retardation_kernel(const HydroDatabase& db, const Mat6& transport,
                                          const RetardationOptions& options = {});

/// A(w) and B(w) recovered from the sampled kernel (trapezoidal sums of eq. 4.11 over the kernel
/// length, i.e. what the time-domain solver actually sees) [SI].
void reconstruct_radiation(const RetardationKernel& kernel, double omega_rad_s, Mat6& added_mass, Mat6& damping);

/// Reconstruction error over the database frequencies: per mode pair, the largest
/// |B_rec - B| / max_w |B_ii| (normalised by the diagonal scale sqrt(S_i S_j)) and the same for A.
struct ReconstructionError {
  double max_damping_error = 0;      ///< over all (i, j, w) [-]
  double max_added_mass_error = 0;   ///< over all (i, j, w) [-]
  Vec6 damping_error_per_mode = Vec6::Zero();     ///< diagonal terms [-]
  Vec6 added_mass_error_per_mode = Vec6::Zero();  ///< diagonal terms [-]
  double worst_omega_rad_s = 0;      ///< where the largest damping error is
};
ReconstructionError check_reconstruction(const RetardationKernel& kernel, const HydroDatabase& db,
                                         const Mat6& transport);

}  // namespace moorspec::timedomain
