// Mode labels by kinetic energy, clearest mode first (mooring/mode_labels.hpp), and the natural
// periods of `static` without a database, which use them.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "moorspec/mooring/mode_labels.hpp"
#include "moorspec/mooring/statics.hpp"

using namespace moorspec;

namespace {

// Tolerances, each with where it comes from (measured: build/test_mode_labels -s, 2026-12-25).
/// Q^T Q - I of the constructed shapes: sums of products of square roots, a few ulps per entry
/// (measured 1.1e-16).
constexpr double kOrthonormalRoundOff = 1e-14;
/// Periods from the generalised eigen-problem of K = M^(1/2) Q W Q^T M^(1/2) with masses 1e8..5e12:
/// round-off amplified by the mass ratio's conditioning (measured 3.3e-16 at most); 1e-9 not derived.
constexpr double kEigenPeriodRoundOffRel = 1e-9;

// Three coupled sway-roll-yaw modes in energy coordinates q = M^(1/2) v (orthonormal columns), with
// u = (cos b, sin b) in (roll, yaw), cos^2 b = 0.55:
//   P = ( sqrt 0.6,  sqrt 0.4 u):  sway 0.60, roll 0.22, yaw 0.18  (the clearest sway mode)
//   X = ( sqrt 0.4, -sqrt 0.6 u):  sway 0.40, roll 0.33, yaw 0.27  (sway its largest share too)
//   R = ( 0, (-sin b, cos b)):     roll 0.45, yaw 0.55
// Columns: surge, X, heave, P, pitch, R. A greedy pass in column order names X "sway" and P "roll";
// clearest first names P sway, R yaw, and X roll (its largest share left).
Mat6 coupled_shapes() {
  const double c = std::sqrt(0.55), s = std::sqrt(0.45);
  Mat6 q = Mat6::Zero();
  q(0, 0) = 1;
  q(1, 1) = std::sqrt(0.4), q(3, 1) = -std::sqrt(0.6) * c, q(5, 1) = -std::sqrt(0.6) * s;
  q(2, 2) = 1;
  q(1, 3) = std::sqrt(0.6), q(3, 3) = std::sqrt(0.4) * c, q(5, 3) = std::sqrt(0.4) * s;
  q(4, 4) = 1;
  q(3, 5) = -s, q(5, 5) = c;
  return q;
}

}  // namespace

TEST_CASE("labels go to the clearest mode, whatever the order of the modes", "[modes]") {
  const Mat6 q = coupled_shapes();
  REQUIRE((q.transpose() * q - Mat6::Identity()).norm() < kOrthonormalRoundOff);  // orthonormal by construction
  Mat6 fractions;
  for (int m = 0; m < 6; ++m) fractions.col(m) = mode_energy_fractions(Mat6::Identity(), q.col(m));
  const std::array<int, 6> label = label_modes(fractions);
  CHECK(label[0] == 0);
  CHECK(label[1] == 3);  // sway: P, not X (which a greedy pass in column order would pick)
  CHECK(label[2] == 2);
  CHECK(label[3] == 1);  // roll: X
  CHECK(label[4] == 4);
  CHECK(label[5] == 5);  // yaw: R
  // Every order of the columns names the same modes.
  std::array<int, 6> perm = {0, 1, 2, 3, 4, 5};
  int orders = 0;
  do {
    Mat6 f;
    for (int k = 0; k < 6; ++k) f.col(k) = fractions.col(perm[k]);
    const std::array<int, 6> l = label_modes(f);
    for (int d = 0; d < 6; ++d) CHECK(perm[l[d]] == label[d]);
    ++orders;
  } while (std::next_permutation(perm.begin(), perm.end()));
  CHECK(orders == 720);
}

TEST_CASE("natural periods without a database follow the clearest modes", "[modes][statics]") {
  // M diagonal (ship-like magnitudes), K = M^(1/2) Q diag(omega^2) Q^T M^(1/2): the modes are
  // v = M^(-1/2) q with the chosen periods; energy fractions of v are q^2.
  Vec6 m;
  m << 1e8, 1e8, 1e8, 2e10, 5e12, 5e12;
  const Mat6 root = m.cwiseSqrt().asDiagonal();
  const Mat6 q = coupled_shapes();
  Vec6 period;
  period << 80, 12, 9, 25, 8, 40;  // per column: surge, X, heave, P, pitch, R [s]
  const Vec6 omega2 = (2 * units::pi * period.cwiseInverse()).cwiseAbs2();
  const Mat6 k = root * q * omega2.asDiagonal() * q.transpose() * root;
  const Mat6 mass = m.asDiagonal();
  const Vec6 t = natural_periods_s(mass, k);
  CHECK(t[0] == Approx(80).epsilon(kEigenPeriodRoundOffRel));
  CHECK(t[1] == Approx(25).epsilon(kEigenPeriodRoundOffRel));  // sway: P
  CHECK(t[2] == Approx(9).epsilon(kEigenPeriodRoundOffRel));
  CHECK(t[3] == Approx(12).epsilon(kEigenPeriodRoundOffRel));  // roll: X
  CHECK(t[4] == Approx(8).epsilon(kEigenPeriodRoundOffRel));
  CHECK(t[5] == Approx(40).epsilon(kEigenPeriodRoundOffRel));  // yaw: R
}
