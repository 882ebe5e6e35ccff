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

/// JONSWAP density [m^2 s/rad] at w [rad/s] with the given alpha (same formula as
/// waves::JonswapSpectrum; equal to it within round-off: test_fast_sea_state).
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
