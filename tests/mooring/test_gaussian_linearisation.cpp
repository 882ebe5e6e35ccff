// Equivalent (Gaussian) linearisation of the one-sided element laws (Roberts & Spanos 1990, ch. 5)
// against closed forms and a second method: a linear spring with a gap, k (x - g)^+, has
// E[F'] = k Phi(a) and E[F] = k ((mu - g) Phi(a) + sigma phi(a)), a = (mu - g) / sigma; for any law
// E[F'] = E[(x - mu) F(x)] / sigma^2 (Stein's lemma) and d E[F] / d mu = E[F']; the statics
// assembled with the expected laws have the equivalent stiffness as their tangent.
#include <catch2/catch.hpp>

#include <cmath>

#include "moorspec/mooring/design.hpp"
#include "moorspec/mooring/gaussian_linearisation.hpp"
#include "moorspec/mooring/statics.hpp"
#include "small_design.hpp"

using namespace moorspec;

namespace {

// Tolerances, each with where it comes from (measured: build/test_gaussian_linearisation -s,
// 2026-12-25).
/// Composite 8-point Gauss-Legendre on panels at most 0.5 std wide, ends at the threshold: each
/// panel smooth, "accurate to ~1e-9 relative" (gaussian_linearisation.hpp); the floor (1e-9 of k,
/// of k sigma) holds where the closed form is ~0 (mean far below the gap). Measured 5e-14 relative
/// where the value exceeds 1e-3 of its scale, at most 2e-13 of k sigma absolute.
constexpr double kGaussLegendreRel = 1e-9;
/// The knee passed as a breakpoint: no panel holds a kink, round-off only (measured 1.8e-14); the
/// same floor construction.
constexpr double kBreakpointPanelRoundOffRel = 1e-12;
/// The knee inside a panel: an 8-point rule across a kink, "close but not to round-off" (measured
/// 4.3e-4); 1e-3 not derived.
constexpr double kKinkInsidePanelRel = 1e-3;
/// Stein's lemma by a 200 000-interval trapezoid on [-10, 10] and d E[F] / d mu by a central
/// difference (h = 1e-5 m) against the Gauss rule: the second rules' errors (measured Stein 6.0e-9
/// fender, 1.4e-8 line; difference 2.9e-7); the 1e-3 N/m floor for laws with E[F'] ~ 0 (slack
/// line, open fender).
constexpr double kSecondRuleRel = 1e-6;
constexpr double kSecondRuleFloor_N_m = 1e-3;
/// The assembled tangent against central differences of the forces (h = 1e-5 m, 1e-6 rad):
/// truncation O(h^2 F''') plus round-off |F| eps / h (measured 1.2e-10 of |K|); 1e-5 not derived.
constexpr double kTangentFiniteDifferenceRel = 1e-5;

double normal_cdf(double a) { return 0.5 * std::erfc(-a / std::sqrt(2.0)); }
double normal_pdf(double a) { return std::exp(-0.5 * a * a) / std::sqrt(2.0 * units::pi); }

// E[(x - mu) F(x)] / sigma^2 by a fine trapezoid on z in [-10, 10] (a second, independent rule).
template <class Law>
double stein_stiffness(const Law& law, double mu, double sigma) {
  const int n = 200000;
  const double a = -10, b = 10, h = (b - a) / n;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double z = a + i * h;
    double k = 0;
    const double f = law(mu + sigma * z, &k);
    sum += (i == 0 || i == n ? 0.5 : 1.0) * z * f * normal_pdf(z);
  }
  return sum * h / sigma;
}

}  // namespace

TEST_CASE("gaussian linearisation: a linear spring with a gap has k P(x > gap)", "[mooring][linearisation]") {
  const double k = 2.5e6, gap = 0.05;
  auto law = [&](double x, double* slope) {
    if (slope) *slope = x > gap ? k : 0.0;
    return x > gap ? k * (x - gap) : 0.0;
  };
  for (double mu : {-0.2, 0.0, 0.05, 0.1, 0.4})
    for (double sigma : {0.01, 0.05, 0.3}) {
      const GaussianLinearisation g = gaussian_linearisation(law, mu, sigma, gap);
      const double a = (mu - gap) / sigma;
      INFO("mu " << mu << " sigma " << sigma);
      CHECK(g.equivalent_stiffness == Approx(k * normal_cdf(a)).epsilon(kGaussLegendreRel).margin(kGaussLegendreRel * k));
      CHECK(g.expected_force == Approx(k * ((mu - gap) * normal_cdf(a) + sigma * normal_pdf(a))).epsilon(kGaussLegendreRel).margin(kGaussLegendreRel * k * sigma));
    }
  // std 0: the tangent at the mean
  CHECK(gaussian_linearisation(law, 0.2, 0.0, gap).equivalent_stiffness == k);
  CHECK(gaussian_linearisation(law, 0.0, 0.0, gap).equivalent_stiffness == 0.0);
}

TEST_CASE("gaussian linearisation: a kink passed as a breakpoint integrates to the closed form", "[mooring][linearisation]") {
  // Bilinear tension-only law, k1 from the gap g, k1 + dk from the knee b: the sum of two gapped
  // springs, E[F] and E[F'] in closed form. The knee as a breakpoint makes every panel smooth.
  const double k1 = 1.0e6, dk = 3.0e6, g = 0.0, b = 0.13;
  auto law = [&](double x, double* slope) {
    const double f = (x > g ? k1 * (x - g) : 0.0) + (x > b ? dk * (x - b) : 0.0);
    if (slope) *slope = (x > g ? k1 : 0.0) + (x > b ? dk : 0.0);
    return f;
  };
  auto gapped = [](double k, double gap, double mu, double sigma) {
    const double a = (mu - gap) / sigma;
    return GaussianLinearisation{k * ((mu - gap) * normal_cdf(a) + sigma * normal_pdf(a)), k * normal_cdf(a)};
  };
  const double breakpoints[1] = {b};
  for (double mu : {0.05, 0.1, 0.2})
    for (double sigma : {0.03, 0.1}) {
      const GaussianLinearisation exact{gapped(k1, g, mu, sigma).expected_force + gapped(dk, b, mu, sigma).expected_force,
                                        gapped(k1, g, mu, sigma).equivalent_stiffness +
                                            gapped(dk, b, mu, sigma).equivalent_stiffness};
      const GaussianLinearisation split = gaussian_linearisation(law, mu, sigma, g, breakpoints, 1);
      INFO("mu " << mu << " sigma " << sigma);
      CHECK(split.expected_force == Approx(exact.expected_force).epsilon(kBreakpointPanelRoundOffRel).margin(kBreakpointPanelRoundOffRel * k1 * sigma));
      CHECK(split.equivalent_stiffness == Approx(exact.equivalent_stiffness).epsilon(kBreakpointPanelRoundOffRel).margin(kBreakpointPanelRoundOffRel * k1));
      // Without the breakpoint the kink sits inside a panel: still close, but not to round-off.
      const GaussianLinearisation plain = gaussian_linearisation(law, mu, sigma, g);
      CHECK(plain.expected_force == Approx(exact.expected_force).epsilon(kKinkInsidePanelRel));
    }
}

TEST_CASE("gaussian linearisation: fender and line laws satisfy Stein's lemma and dE[F]/dmu = E[F']",
          "[mooring][linearisation]") {
  Design design = design_from_json(test::small_design_json(), "small.json");
  set_lengths_from_pretension(design);
  const Fender& fender = design.jetty.fenders[0];
  auto reaction = [&](double x, double* k) { return fender.reaction(x, k); };
  for (double mu : {-0.05, 0.02, 0.15, 0.4})
    for (double sigma : {0.02, 0.1}) {
      const GaussianLinearisation g = fender.expected_reaction(mu, sigma);
      INFO("fender mu " << mu << " sigma " << sigma);
      CHECK(g.equivalent_stiffness == Approx(stein_stiffness(reaction, mu, sigma)).epsilon(kSecondRuleRel).margin(kSecondRuleFloor_N_m));
      const double h = 1e-5;
      const double fd = (fender.expected_reaction(mu + h, sigma).expected_force -
                         fender.expected_reaction(mu - h, sigma).expected_force) / (2 * h);
      CHECK(g.equivalent_stiffness == Approx(fd).epsilon(kSecondRuleRel).margin(kSecondRuleFloor_N_m));
    }
  const MooringLine& line = design.lines[0];
  const double l0 = line.unstretched_length_m();
  auto tension = [&](double d, double* k) { return line.tension(d, k); };
  for (double stretch : {-0.2, 0.0, 0.15, 0.5})
    for (double sigma : {0.05, 0.3}) {
      const double mu = l0 + stretch;
      const GaussianLinearisation g = line.expected_tension(mu, sigma);
      INFO("line stretch " << stretch << " sigma " << sigma);
      CHECK(g.equivalent_stiffness == Approx(stein_stiffness(tension, mu, sigma)).epsilon(kSecondRuleRel).margin(kSecondRuleFloor_N_m));
      CHECK(g.expected_force >= 0.0);
    }
}

TEST_CASE("statics with expected element laws: the tangent is the equivalent stiffness", "[mooring][linearisation]") {
  Design design = design_from_json(test::small_design_json(), "small.json");
  set_lengths_from_pretension(design);
  BerthCondition condition;
  MooringModel model(design, condition);
  ElementMotionStd s;
  s.line_distance_m.assign(model.lines().size(), 0.2);
  s.fender_deflection_m.assign(design.jetty.fenders.size(), 0.08);
  model.set_element_std(s);
  const Equilibrium eq = solve_equilibrium(model);
  // Tangent of the assembled forces against central differences of the forces.
  Eigen::SparseMatrix<double> K;
  model.forces(eq.state, &K);
  const Eigen::MatrixXd Kd(K);
  const int n = model.dof_count();
  for (int j = 0; j < n; ++j) {
    const double h = j >= 3 && j < 6 ? 1e-6 : 1e-5;
    Eigen::VectorXd up = eq.state, um = eq.state;
    up[j] += h;
    um[j] -= h;
    const Eigen::VectorXd col = -(model.forces(up) - model.forces(um)) / (2 * h);
    INFO("column " << j);
    CHECK((col - Kd.col(j)).norm() <= kTangentFiniteDifferenceRel * Kd.norm());
  }
  // Each element's stiffness is E[F'] at its mean coordinate.
  for (std::size_t i = 0; i < eq.lines.size(); ++i)
    CHECK(eq.lines[i].axial_stiffness_N_m ==
          Approx(model.lines()[i].expected_tension(eq.lines[i].distance_m, 0.2).equivalent_stiffness));
  for (std::size_t i = 0; i < eq.fenders.size(); ++i)
    CHECK(eq.fenders[i].stiffness_N_m ==
          Approx(design.jetty.fenders[i].expected_reaction(eq.fenders[i].deflection_m, 0.08).equivalent_stiffness));
  s.line_distance_m.pop_back();
  CHECK_THROWS_AS(model.set_element_std(s), ModelError);
}
