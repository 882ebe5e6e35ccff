#include "moorspec/statistics/maximum_quadrature.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <string>

namespace moorspec::statistics {

GumbelMinimumRule gumbel_minimum_rule(int points, double drop_weight_below) {
  if (points < 2 || points > 48)
    throw std::invalid_argument("gumbel_minimum_rule: points " + std::to_string(points) + " must be in 2..48");
  if (!(drop_weight_below >= 0.0) || !(drop_weight_below < 1.0))
    throw std::invalid_argument("gumbel_minimum_rule: drop_weight_below must be in [0, 1)");
  // The weight exp(t - e^t) on a trapezoidal grid. Below, it decays like e^t (a Laguerre weight in
  // -t, whose n-point nodes reach ~4n): the grid starts at -(8n + 60), where p_n^2 w is below
  // e^-200 of its peak. Above, exp(-e^t) is below e^-140 at t = 5. The weight is entire and its
  // strip of decay is |Im t| < pi/2, so the trapezoidal error is ~ exp(-pi^2 / h): h = 0.02 leaves
  // nothing but round-off.
  const double t_lo = -(8.0 * points + 60.0), t_hi = 5.0, h = 0.02;
  const int m = static_cast<int>(std::ceil((t_hi - t_lo) / h)) + 1;
  Eigen::ArrayXd t(m), w(m);
  for (int j = 0; j < m; ++j) {
    t[j] = t_lo + h * j;
    w[j] = h * std::exp(t[j] - std::exp(t[j]));
  }
  const double mu0 = w.sum();  // 1 to round-off
  // Discretised Stieltjes procedure with orthonormal polynomials q_k (no overflow at degree 48).
  Eigen::VectorXd alpha(points), beta(points);
  Eigen::ArrayXd q_prev = Eigen::ArrayXd::Zero(m), q = Eigen::ArrayXd::Constant(m, 1.0 / std::sqrt(mu0));
  double b = 0.0;
  for (int k = 0; k < points; ++k) {
    alpha[k] = (w * t * q * q).sum();
    const Eigen::ArrayXd r = (t - alpha[k]) * q - b * q_prev;
    beta[k] = b;
    b = std::sqrt((w * r * r).sum());
    q_prev = q;
    q = r / b;
  }
  // Golub-Welsch: nodes are the eigenvalues of the Jacobi matrix, weights mu0 v_0^2.
  Eigen::MatrixXd jacobi = Eigen::MatrixXd::Zero(points, points);
  for (int k = 0; k < points; ++k) {
    jacobi(k, k) = alpha[k];
    if (k > 0) jacobi(k, k - 1) = jacobi(k - 1, k) = beta[k];
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(jacobi);
  if (eig.info() != Eigen::Success) throw std::runtime_error("gumbel_minimum_rule: eigen-decomposition failed");
  GumbelMinimumRule rule;
  for (int i = 0; i < points; ++i) {
    const double weight = mu0 * eig.eigenvectors()(0, i) * eig.eigenvectors()(0, i);
    if (weight < drop_weight_below) continue;
    rule.t.push_back(eig.eigenvalues()[i]);
    rule.weight.push_back(weight);
  }
  return rule;
}

}  // namespace moorspec::statistics
