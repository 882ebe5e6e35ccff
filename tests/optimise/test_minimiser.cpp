// Every algorithm offered solves a single-DOF yaw problem with a known optimum.
//
// Mass-spring yaw model (report eq. 8.3-8.5): (I66 + a66) X'' + c X' + k66 X = F cos(w0 t), with a
// regular yaw moment at the swell peak w0 = 0.40 rad/s. Amplitude X(k) = F / sqrt((k - k_r)^2 +
// (c w0)^2), k_r = (I66 + a66) w0^2 (the resonant stiffness, the report's "most unfavourable").
// Objective: X(k)/X_ref + beta k/k_r (response against a stiffness cost, e.g. line loads), X_ref =
// F/k_r. With u = (k - k_r)/k_r and d = c w0/k_r, f = 1/sqrt(u^2 + d^2) + beta (1 + u); on the
// stiff side df/du = 0 gives u/(u^2 + d^2)^{3/2} = beta, solved below by bisection (the reference).
// The soft side has a second (local) minimum at the lower bound, so a local method must be started
// in the right basin and a global one must find it.
// Case B adds k <= k_max (a line-load limit) below the interior optimum: the optimum is k_max.
#include <catch2/catch.hpp>

#include <cmath>

#include "moorspec/optimise/minimiser.hpp"

using namespace moorspec;
using namespace moorspec::optimise;

namespace {

constexpr double kInertia = 6.8e11;  // I66 + a66 [kg m^2] (Withnell Bay order of magnitude)
constexpr double kOmega = 0.40;      // [rad/s]
constexpr double kR = kInertia * kOmega * kOmega;
constexpr double kD = 0.2;           // c w0 / k_r (10 % critical at resonance)
constexpr double kBeta = 0.2;

// Tolerances, each with where it comes from (measured: build/test_minimiser -s, 2026-12-25, worst
// over the algorithms). The runs ask NLopt for xtol_rel = 1e-8; the bounds below are the
// requirements the test names state, not derived from it.
/// The bisection reference (200 halvings of [1, 10] in u) is a stationary point: |df/dk| k_r is
/// round-off of the objective's slope (measured 3e-17).
constexpr double kReferenceStationarityAbs = 1e-10;
/// A global stage alone (400 evaluations) in k: the requirement "within 0.5 %" (measured 1.2e-3, the
/// worst of DIRECT-L, CRS2, ISRES).
constexpr double kGlobalStageRel = 5e-3;
/// A local algorithm, a global + local pipeline, SLSQP on finite differences, a run with failed
/// points: "reach 1e-4 in k" (measured 1.1e-8 at worst).
constexpr double kLocalStageRel = 1e-4;
/// SLSQP with the analytic gradient: no difference quotients, so tighter (measured 2e-11).
constexpr double kAnalyticGradientRel = 1e-6;
/// With k <= k_max active, the distance below the limit (measured 6.9e-6 at worst over the nine
/// pipelines); 1e-3 not derived.
constexpr double kActiveLimitRel = 1e-3;

double f_of_k(double k) {
  const double u = (k - kR) / kR;
  return 1.0 / std::sqrt(u * u + kD * kD) + kBeta * k / kR;
}
double df_dk(double k) {
  const double u = (k - kR) / kR;
  return (-u / std::pow(u * u + kD * kD, 1.5) + kBeta) / kR;
}

double analytic_optimum() {
  double lo = 1.0, hi = 10.0;  // u/(u^2+d^2)^1.5 - beta decreases on [1, 10]
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (mid / std::pow(mid * mid + kD * kD, 1.5) > kBeta ? lo : hi) = mid;
  }
  return kR * (1.0 + 0.5 * (lo + hi));
}

MinimisationProblem problem(double start, double k_max) {
  MinimisationProblem p;
  p.lower = {0.2 * kR};
  p.upper = {4.0 * kR};
  p.start = {start};
  p.constraint_count = k_max > 0 ? 1 : 0;
  p.evaluate = [k_max](const std::vector<double>& x, std::vector<double>& g) {
    if (k_max > 0) g[0] = x[0] / k_max - 1.0;
    return f_of_k(x[0]);
  };
  return p;
}

void add_gradient(MinimisationProblem& p, double k_max) {
  p.gradient = [k_max](const std::vector<double>& x, std::vector<double>& df, std::vector<std::vector<double>>& dg) {
    df[0] = df_dk(x[0]);
    if (k_max > 0) dg[0][0] = 1.0 / k_max;
  };
}

AlgorithmSpec spec(GlobalAlgorithm g, LocalAlgorithm l) {
  AlgorithmSpec a;
  a.global = g;
  a.local = l;
  a.xtol_rel = 1e-8;
  a.ftol_rel = 0;
  return a;
}

}  // namespace

TEST_CASE("the reference optimum is a stationary point of the objective and beats the soft-side minimum") {
  const double k = analytic_optimum();
  CHECK(std::abs(df_dk(k) * kR) < kReferenceStationarityAbs);
  CHECK(k > kR);
  CHECK(k < 4.0 * kR);
  CHECK(f_of_k(k) < f_of_k(0.2 * kR));  // the soft-side local minimum (lower bound) is worse
}

TEST_CASE("each global algorithm alone finds the interior optimum within 0.5 % in k") {
  const double k_star = analytic_optimum();
  for (GlobalAlgorithm g : {GlobalAlgorithm::direct_l, GlobalAlgorithm::crs2, GlobalAlgorithm::isres}) {
    // Started at the soft-side local minimum: the global stage must leave its basin.
    const MinimisationResult r = minimise(problem(0.2 * kR, 0), spec(g, LocalAlgorithm::none), 400, 30);
    INFO(to_string(g) << ": k = " << r.x[0] / kR << " k_r, reference " << k_star / kR << " k_r, " << r.evaluations << " evaluations");
    CHECK(r.feasible);
    CHECK(std::abs(r.x[0] - k_star) / k_star < kGlobalStageRel);
  }
}

TEST_CASE("each local algorithm from the stiff basin, and each global + local pipeline, reach 1e-4 in k") {
  const double k_star = analytic_optimum();
  for (LocalAlgorithm l : {LocalAlgorithm::cobyla, LocalAlgorithm::bobyqa, LocalAlgorithm::slsqp}) {
    const MinimisationResult r = minimise(problem(1.5 * kR, 0), spec(GlobalAlgorithm::none, l), 300, 30);
    INFO(to_string(l) << ": k = " << r.x[0] / kR << " k_r, reference " << k_star / kR << ", " << r.evaluations << " evaluations");
    CHECK(std::abs(r.x[0] - k_star) / k_star < kLocalStageRel);
    for (GlobalAlgorithm g : {GlobalAlgorithm::direct_l, GlobalAlgorithm::crs2, GlobalAlgorithm::isres}) {
      const MinimisationResult rp = minimise(problem(0.2 * kR, 0), spec(g, l), 400, 30);
      INFO(to_string(g) << " + " << to_string(l) << ": k = " << rp.x[0] / kR << " k_r");
      CHECK(std::abs(rp.x[0] - k_star) / k_star < kLocalStageRel);
    }
  }
}

TEST_CASE("SLSQP with the analytic gradient agrees with SLSQP on finite differences") {
  const double k_star = analytic_optimum();
  MinimisationProblem p = problem(1.5 * kR, 0);
  add_gradient(p, 0);
  const MinimisationResult ra = minimise(p, spec(GlobalAlgorithm::none, LocalAlgorithm::slsqp), 200, 30);
  const MinimisationResult rf = minimise(problem(1.5 * kR, 0), spec(GlobalAlgorithm::none, LocalAlgorithm::slsqp), 200, 30);
  CHECK(std::abs(ra.x[0] - k_star) / k_star < kAnalyticGradientRel);
  CHECK(std::abs(rf.x[0] - k_star) / k_star < kLocalStageRel);
  CHECK(ra.evaluations < rf.evaluations);  // no difference quotients
}

TEST_CASE("with a stiffness limit below the interior optimum every pipeline ends on the limit") {
  const double k_max = 2.5 * kR;
  REQUIRE(analytic_optimum() > k_max);
  REQUIRE(f_of_k(k_max) < f_of_k(0.2 * kR));
  for (GlobalAlgorithm g : {GlobalAlgorithm::direct_l, GlobalAlgorithm::crs2, GlobalAlgorithm::isres})
    for (LocalAlgorithm l : {LocalAlgorithm::cobyla, LocalAlgorithm::bobyqa, LocalAlgorithm::slsqp}) {
      const MinimisationResult r = minimise(problem(0.2 * kR, k_max), spec(g, l), 400, 30);
      INFO(to_string(g) << " + " << to_string(l) << ": k = " << r.x[0] / kR << " k_r (limit 2.5)");
      CHECK(r.feasible);
      CHECK(r.x[0] <= k_max);
      CHECK((k_max - r.x[0]) / k_max < kActiveLimitRel);
    }
}

TEST_CASE("same seed, same run; the budget is respected and recorded") {
  AlgorithmSpec a = spec(GlobalAlgorithm::crs2, LocalAlgorithm::cobyla);
  a.seed = 7;
  const MinimisationResult r1 = minimise(problem(0.2 * kR, 0), a, 60, 30);
  const MinimisationResult r2 = minimise(problem(0.2 * kR, 0), a, 60, 30);
  REQUIRE(r1.history.size() == r2.history.size());
  for (std::size_t i = 0; i < r1.history.size(); ++i) CHECK(r1.history[i].objective == r2.history[i].objective);
  CHECK(r1.evaluations <= 60);
  CHECK(r1.history.size() == static_cast<std::size_t>(r1.evaluations));
  CHECK(r1.history.front().stage == "start");
}

TEST_CASE("a point whose model fails counts as failed, not as a result") {
  MinimisationProblem p = problem(2.0 * kR, 0);
  p.evaluate = [](const std::vector<double>& x, std::vector<double>&) {
    if (x[0] < 1.2 * kR) throw ModelError("line cannot reach its hook");
    return f_of_k(x[0]);
  };
  const MinimisationResult r = minimise(p, spec(GlobalAlgorithm::direct_l, LocalAlgorithm::cobyla), 200, 30);
  bool some_failed = false;
  for (const auto& h : r.history) some_failed = some_failed || h.failed;
  CHECK(some_failed);
  CHECK(r.x[0] >= 1.2 * kR);
  CHECK(std::abs(r.x[0] - analytic_optimum()) / analytic_optimum() < kLocalStageRel);
}
