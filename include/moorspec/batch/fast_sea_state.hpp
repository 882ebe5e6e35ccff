// The per-case sea state of a batch without the per-case set-up cost (issue 12).
//
// Building a waves::DirectionalSeaState costs ~2 ms (docs/response.md §8): the JONSWAP scale alpha
// is an adaptive quadrature of m0, and each spreading bin weight another. Both are the same for
// every case that shares gamma or the spreading text, because
//   - the JONSWAP shape is self-similar in w/wp, so alpha depends on gamma (and the sigmas) only:
//     S(w) = alpha(gamma) (5/16) Hs^2 wp^4 w^-5 exp(-1.25 (w/wp)^-4) gamma^r(w/wp);
//   - the spreading weights depend on the offsets from the mean direction only.
// So alpha(gamma) is tabulated once (the library's JonswapSpectrum::normalisation() at nodes
// 0.05 apart in gamma, cubic Lagrange interpolation between them: relative error < 1e-7,
// tests/batch/test_fast_sea_state.cpp) and the spreading offsets and weights are discretised once
// per spreading text (waves::discretise_spreading about 0). Per case only the densities on the
// frequency grid are evaluated.
#pragma once

#include <cmath>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "moorspec/waves/spreading.hpp"

namespace moorspec::batch {

/// alpha(gamma) for sigma_a = 0.07, sigma_b = 0.09 (the library's defaults): exact at gamma = 1
/// (Pierson-Moskowitz), tabulated nodes computed on first use. Thread-safe.
class JonswapScaleTable {
 public:
  static constexpr double node_step = 0.05;
  /// alpha [-] for gamma in [1, 20]; ModelError outside.
  double alpha(double gamma) const;
  /// Computes the nodes that alpha(gamma) will need (call before going parallel to avoid the lock).
  void prepare(double gamma) const;

 private:
  double node(int i) const;
  mutable std::mutex mutex_;
  mutable std::map<int, double> nodes_;
};

/// The JONSWAP density of one case with what does not depend on w computed once (wp, ln gamma,
/// the scale): two exponentials per frequency and no logarithm. Same formula as
/// waves::JonswapSpectrum; equal to it within round-off (test_fast_sea_state).
class JonswapDensity {
 public:
  /// Hs [m], Tp [s], gamma [-] and alpha [-] (JonswapScaleTable::alpha).
  JonswapDensity(double hs_m, double tp_s, double gamma, double alpha);
  /// S(w) [m^2 s/rad] at w [rad/s]; 0 for w <= 0.
  double operator()(double omega_rad_s) const {
    if (!(omega_rad_s > 0.0)) return 0.0;
    const double x = omega_rad_s / wp_, x4 = x * x * x * x;
    const double sigma = x <= 1.0 ? 0.07 : 0.09;
    const double r = std::exp(-(x - 1.0) * (x - 1.0) / (2.0 * sigma * sigma));
    return scale_ / (x4 * x) * std::exp(-1.25 / x4 + r * log_gamma_);
  }
  /// The peak frequency 2 pi / Tp [rad/s].
  double peak_rad_s() const { return wp_; }

 private:
  double wp_ = 0, log_gamma_ = 0, scale_ = 0;
};

/// JONSWAP density [m^2 s/rad] at w [rad/s] with the given alpha (JonswapDensity for one value).
double jonswap_density(double omega_rad_s, double hs_m, double tp_s, double gamma, double alpha);

/// Spreading discretised about a zero mean direction, per spreading text. Thread-safe.
class SpreadingTable {
 public:
  /// Offsets [rad] and weights (sum 1) for `text` (as --spreading); InputError for a bad text.
  const std::vector<waves::HeadingWeight>& offsets(const std::string& text) const;

 private:
  mutable std::mutex mutex_;
  mutable std::map<std::string, std::vector<waves::HeadingWeight>> table_;
};

}  // namespace moorspec::batch
