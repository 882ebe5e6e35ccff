// Expected values over the eq. 6.3 distribution of an interval maximum, by one Gauss rule for
// every N and sigma (issue 12: the element-law maxima of the batch fast path).
//
// A, the largest of N Rayleigh amplitudes of std sigma, has F(a) = exp(-N exp(-a^2 / (2 sigma^2)))
// on a > 0 (eq. 6.3) and an atom exp(-N) at a = 0. With v = N exp(-a^2 / (2 sigma^2)), F = e^-v:
// v is a unit exponential variable (v >= N is the atom), and t = ln v has the density
// exp(t - e^t) (the Gumbel law of minima) whatever N and sigma are. So
//
//     E[g(A)] = integral over t of g(sigma sqrt(2 (ln N - t))) exp(t - e^t) dt    (g(0) for t >= ln N),
//
// and one Gauss rule for the weight exp(t - e^t) on the real line serves every case: the nodes in
// a are sigma sqrt(2 (ln N - t_i)). The rule integrates polynomials in t of degree < 2n exactly,
// i.e. polynomials in a^2 (E[A^2] = 2 sigma^2 (ln N + gamma), gamma = 0.5772...), and converges
// fast for a smooth g(a). Its one non-smooth point is a = 0 (t = ln N, a square root in t), where
// the weight carries N e^-N of the mass: the rule is for N >= ~30 cycles (e^-30 ~ 1e-13); callers
// keep a composite rule in a for fewer cycles and for a g with kinks closer than the node spacing
// (response/element_maxima.hpp).
#pragma once

#include <cmath>
#include <vector>

namespace moorspec::statistics {

/// Nodes t_i (ascending) and weights w_i (sum 1) of a Gauss rule for the weight exp(t - e^t) on
/// the real line: E[h(T)] ~ sum w_i h(t_i) for T with that density (T = ln of a unit exponential).
struct GumbelMinimumRule {
  std::vector<double> t;
  std::vector<double> weight;
};

/// The `points`-point Gauss rule (2 <= points <= 48; std::invalid_argument otherwise), computed by
/// the discretised Stieltjes procedure on a trapezoidal grid of the weight (spectrally accurate
/// for this analytic, doubly decaying weight; the moments E[T] = -gamma and
/// E[T^2] = gamma^2 + pi^2 / 6 are reproduced to ~1e-14, tests/statistics/test_maximum_quadrature)
/// and the eigen-decomposition of its Jacobi matrix (Golub-Welsch). Nodes whose weight is below
/// `drop_weight_below` (far in the exponential tail, a > ~12 sigma) are dropped and the remaining
/// weights are left as they are. Costs ~1 ms: callers keep the rule (a function-local static).
GumbelMinimumRule gumbel_minimum_rule(int points, double drop_weight_below = 0.0);

/// Node `node` of `rule` as an interval maximum a = sigma sqrt(2 (ln N - t)) [units of sigma] for
/// `log_cycles` = ln N; 0 where t >= ln N (the atom at a = 0). Nodes taken from the end of
/// `rule.t` backwards give ascending a.
inline double maximum_at_node(const GumbelMinimumRule& rule, std::size_t node, double sigma, double log_cycles) {
  const double y = log_cycles - rule.t[node];
  return y > 0.0 ? sigma * std::sqrt(2.0 * y) : 0.0;
}

}  // namespace moorspec::statistics
