// The 21 products of the six ship motions (issue 12: the batch fast path's tables).
//
// Every output of the fast path (motions, named points, line tensions and fender reactions in the
// tangent linearisation, element coordinates) is a real linear combination y = r . xi of the six
// motions. So its spectrum is a quadratic form in r of the motions' real cross-spectra:
//     |y|^2 = r^T Re(xi xi^H) r = sum over the 21 pairs i <= j of c_ij(r) P_ij,
//     P_ij = Re(xi_i conj xi_j),  c_ii = r_i^2,  c_ij = 2 r_i r_j (i < j),
// and likewise Re(y_a conj y_b) of two transfer functions with the symmetrised cross products.
// Per sea state the fast path sums the 21 motion pairs over frequencies and headings (instead of
// every output row: 53 with the element coordinates) and forms each row's moments at the end.
#pragma once

#include <array>

#include "moorspec/core/core.hpp"

namespace moorspec::batch {

inline constexpr int kMotionPairs = 21;

/// Pair e (0..20) is (i, j), i <= j, in row-major order: (0,0), (0,1), ..., (0,5), (1,1), ...
struct MotionPairIndex {
  std::array<int, kMotionPairs> i{}, j{};
  constexpr MotionPairIndex() {
    int e = 0;
    for (int a = 0; a < 6; ++a)
      for (int b = a; b < 6; ++b) {
        i[e] = a;
        j[e] = b;
        ++e;
      }
  }
};
inline constexpr MotionPairIndex kMotionPair{};

/// The coefficients c_e(r) of a real output row r (per unit motion [unit/m, unit/rad]).
template <class Row>
std::array<double, kMotionPairs> motion_pair_coefficients(const Row& r) {
  std::array<double, kMotionPairs> c{};
  for (int e = 0; e < kMotionPairs; ++e) {
    const int i = kMotionPair.i[e], j = kMotionPair.j[e];
    c[e] = i == j ? r[i] * r[i] : 2.0 * r[i] * r[j];
  }
  return c;
}

/// Symmetrised real cross products of two motion vectors: out_ii = Re(a_i conj b_i),
/// out_ij = (Re(a_i conj b_j) + Re(a_j conj b_i)) / 2, so that sum c_e(r) out_e = Re((r.a) conj(r.b)).
inline void motion_pair_products(const Vec6c& a, const Vec6c& b, double* out) {
  for (int e = 0; e < kMotionPairs; ++e) {
    const int i = kMotionPair.i[e], j = kMotionPair.j[e];
    out[e] = i == j ? (a[i] * std::conj(b[i])).real()
                    : 0.5 * ((a[i] * std::conj(b[j])).real() + (a[j] * std::conj(b[i])).real());
  }
}

}  // namespace moorspec::batch
