// Maxima of an element force through its law (response/element_maxima.hpp): a linear law gives
// the Gaussian maxima of the force to round-off; a tension-only line slack below its mean gives
// the same; a curved law against the exact eq. 6.3 moments and a Monte-Carlo sample of the
// interval maxima; a non-monotone (buckling) law through its running maximum.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "moorspec/mooring/statics.hpp"
#include "moorspec/response/element_maxima.hpp"
#include "moorspec/statistics/statistics.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::response;

namespace {

/// Two evaluations of the same algebra (k x Gaussian maxima of x, Gaussian maxima of k x).
constexpr double kRoundOffRelTol = 1e-12;
/// maxima_moments is a table of the exact eq. 6.3 moments with relative error < 1e-5 (response.hpp).
constexpr double kTableRelTol = 2e-5;
/// Monte-Carlo interval maxima (measured: build/test_element_maxima -s, 2026-12-25): the mean
/// within 4 standard errors (two-sided 6e-5 under a normal mean; measured 0.44 standard errors on
/// the stiffening law, 2 % of the whole bound on the law with a dip); the std within 8
/// normal-theory standard errors std / sqrt(2 n), the 8 allowing for the kurtosis of the maxima
/// (measured 1.0).
constexpr double kMonteCarloMeanStandardErrors = 4.0;
constexpr double kMonteCarloStdStandardErrors = 8.0;
/// The law with a dip: its maximum over [x0, x0 + A] on 400 steps misses up to 1e-4 of the mean
/// (not derived); the std within 5 %, about 14 relative standard errors of a 40 000-sample std, a
/// margin, not derived (measured 0.67 %).
constexpr double kMaximumGridRel = 1e-4;
constexpr double kMonteCarloStdRel = 0.05;

/// Moments of a coordinate with std sigma [m], zero-upcrossing period tz [s] and bandwidth eps.
statistics::SpectralMoments moments(double sigma, double tz_s, double eps) {
  statistics::SpectralMoments m;
  m.m0 = sigma * sigma;
  const double w = 2 * units::pi / tz_s;
  m.m2 = m.m0 * w * w;
  m.m1 = m.m0 * w;
  m.m4 = m.m2 * m.m2 / (m.m0 * (1 - eps * eps));
  return m;
}

/// A stiffening tension-only law with a kink in its slope (a segment knot at 0.62 m) and a
/// table-like piecewise-cubic part: slack below 0.35 m, slope 2e6 N/m there [N of m].
constexpr double kKnottedSlope = 2.0e6, kKnottedSlack = 0.35, kKnottedKnot = 0.62;
double knotted_law(double x) {
  if (x <= kKnottedSlack) return 0.0;
  const double s = x - kKnottedSlack, above = std::max(0.0, x - kKnottedKnot);
  return kKnottedSlope * s * (1 + 6 * s) + 4.0e6 * above * above * (1 + 3 * above);
}

statistics::SpectralMoments scaled(statistics::SpectralMoments m, double k2) {
  return {m.m0 * k2, m.m1 * k2, m.m2 * k2, m.m4 * k2};
}

}  // namespace

TEST_CASE("element-law maxima of a linear law are the Gaussian maxima of the force", "[element_maxima]") {
  const double k = 2.3e6, x0 = 0.4, f0 = 5.0e5;  // N/m, m, N
  for (double eps : {0.3, 0.9}) {                 // eq. 6.4 and eq. 6.5 forms
    for (double tz : {9.0, 60.0, 400.0}) {        // N = 67, 10, and below 2 cycles (held at 2)
      const auto mx = moments(0.12, tz, eps);
      const QuantityStatistics xs = quantity_statistics(mx, x0);
      const QuantityStatistics fs = quantity_statistics(scaled(mx, k * k), f0);
      const auto law = [&](double x) { return f0 + k * (x - x0); };
      const ElementLawMaxima m = element_law_maxima(law, x0, k, xs);
      CHECK(m.mean_max_interval_N == Approx(f0 + fs.mean_max_interval).epsilon(kRoundOffRelTol));
      CHECK(m.std_max_interval_N == Approx(fs.std_max_interval).epsilon(kRoundOffRelTol));
      CHECK(m.max_duration_N == Approx(f0 + fs.max_duration).epsilon(kRoundOffRelTol));
      CHECK(m.max_duration_exact_N == Approx(f0 + fs.max_duration_exact).epsilon(kRoundOffRelTol));
    }
  }
}

TEST_CASE("a line slack below its mean has the maxima of its linear part", "[element_maxima]") {
  // F = k (x - g)^+ with g 3 sigma below the mean: slack in the troughs, linear above x0.
  const double k = 1.5e6, sigma = 0.1, g = 1.0, x0 = g + 3 * sigma;
  const QuantityStatistics xs = quantity_statistics(moments(sigma, 10.0, 0.4), x0);
  const auto slack = [&](double x) { return k * std::max(0.0, x - g); };
  const auto linear = [&](double x) { return k * (x - g); };
  const ElementLawMaxima a = element_law_maxima(slack, x0, k, xs), b = element_law_maxima(linear, x0, k, xs);
  CHECK(a.mean_max_interval_N == Approx(b.mean_max_interval_N).epsilon(kRoundOffRelTol));
  CHECK(a.std_max_interval_N == Approx(b.std_max_interval_N).epsilon(kRoundOffRelTol));
  CHECK(a.max_duration_N == Approx(b.max_duration_N).epsilon(kRoundOffRelTol));
}

TEST_CASE("element-law maxima of a curved law against eq. 6.3 moments and a sample", "[element_maxima]") {
  const double sigma = 0.08, x0 = 0.5, c = 4.0e6;  // m, m, N/m^2
  const QuantityStatistics xs = quantity_statistics(moments(sigma, 8.0, 0.4), x0);
  const double n = xs.cycles_per_interval;  // 75 cycles per 10 minutes
  const statistics::RayleighMaximaDistribution a(sigma, n);
  SECTION("quadratic: E[c (x0 + A)^2] from the exact E[A], E[A^2] of eq. 6.3") {
    const auto law = [&](double x) { return c * x * x; };
    const ElementLawMaxima m = element_law_maxima(law, x0, 2 * c * x0, xs);  // slope: the tangent at x0
    const double ea = a.mean_exact(), ea2 = a.rms_exact() * a.rms_exact();
    CHECK(m.mean_max_interval_N == Approx(c * (x0 * x0 + 2 * x0 * ea + ea2)).epsilon(kTableRelTol));
    // The control variate does not depend on the slope given (only its rounding does).
    const ElementLawMaxima m0 = element_law_maxima(law, x0, 0.0, xs);
    CHECK(m0.mean_max_interval_N == Approx(m.mean_max_interval_N).epsilon(kTableRelTol));
    CHECK(m0.std_max_interval_N == Approx(m.std_max_interval_N).epsilon(kTableRelTol));
  }
  SECTION("stiffening tension-only law: mean and std against 200000 sampled interval maxima") {
    const double k = 2.0e6, g = 0.35;
    const auto law = [&](double x) { return x > g ? k * (x - g) * (1 + 6 * (x - g)) : 0.0; };
    const ElementLawMaxima m = element_law_maxima(law, x0, k * (1 + 12 * (x0 - g)), xs);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(std::exp(-n) + 1e-12, 1.0 - 1e-12);
    const int samples = 200000;
    double s1 = 0, s2 = 0;
    for (int i = 0; i < samples; ++i) {
      const double f = law(x0 + a.quantile(u(rng)));
      s1 += f;
      s2 += f * f;
    }
    const double mean = s1 / samples, std = std::sqrt(s2 / samples - mean * mean);
    // Sampling errors: std / sqrt(n) on the mean, ~std / sqrt(2 n) (x a kurtosis factor) on the std.
    CHECK(std::abs(m.mean_max_interval_N - mean) < kMonteCarloMeanStandardErrors * std / std::sqrt(samples));
    CHECK(std::abs(m.std_max_interval_N - std) < kMonteCarloStdStandardErrors * std / std::sqrt(2.0 * samples));
    // And the curvature matters: E[F(x0 + A)] > F(x0 + E[A]) for a convex law (Jensen).
    CHECK(m.mean_max_interval_N > law(x0 + xs.mean_max_interval));
  }
}

TEST_CASE("a buckling law is mapped through its running maximum", "[element_maxima]") {
  // Reaction rising to a peak at 0.3 m, falling 30 % to 0.5 m, rising again (cone-fender shape).
  const auto law = [](double x) {
    if (x <= 0) return 0.0;
    if (x <= 0.3) return 1e6 * std::sin(0.5 * units::pi * x / 0.3);
    if (x <= 0.5) return 1e6 * (1.0 - 0.3 * std::sin(0.5 * units::pi * (x - 0.3) / 0.2));
    return 0.7e6 + 4e6 * (x - 0.5);
  };
  const double x0 = 0.25, sigma = 0.1;  // maxima reach the dip and the rise beyond it
  const QuantityStatistics xs = quantity_statistics(moments(sigma, 10.0, 0.4), x0);
  const ElementLawMaxima m = element_law_maxima(law, x0, 0.0, xs);
  // Independent: sample A from eq. 6.3 and take the maximum of the law over [x0, x0 + A] on a fine grid.
  const statistics::RayleighMaximaDistribution a(sigma, xs.cycles_per_interval);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(std::exp(-xs.cycles_per_interval) + 1e-12, 1.0 - 1e-12);
  const int samples = 40000;
  double s1 = 0, s2 = 0, raw = 0;
  for (int i = 0; i < samples; ++i) {
    const double amp = a.quantile(u(rng));
    double g = law(x0);
    for (int j = 1; j <= 400; ++j) g = std::max(g, law(x0 + amp * j / 400.0));
    s1 += g;
    s2 += g * g;
    raw += law(x0 + amp);
  }
  const double mean = s1 / samples, std = std::sqrt(s2 / samples - mean * mean);
  CHECK(std::abs(m.mean_max_interval_N - mean) < kMonteCarloMeanStandardErrors * std / std::sqrt(samples) + kMaximumGridRel * mean);
  CHECK(m.std_max_interval_N == Approx(std).epsilon(kMonteCarloStdRel));
  CHECK(m.mean_max_interval_N > raw / samples * 1.01);  // the raw law at x0 + A would be lower (the dip)
}

TEST_CASE("element-law maxima: no motion, bad input", "[element_maxima]") {
  const auto law = [](double x) { return 3e5 * x; };
  const ElementLawMaxima m = element_law_maxima(law, 0.2, 3e5, QuantityStatistics{});
  CHECK(m.mean_max_interval_N == 6e4);
  CHECK(m.std_max_interval_N == 0.0);
  CHECK(m.max_duration_N == 6e4);
  CHECK_THROWS_AS(element_law_maxima(law, std::nan(""), 3e5, QuantityStatistics{}), ModelError);
  CHECK_THROWS_AS(element_law_maxima(law, 0.2, HUGE_VAL, QuantityStatistics{}), ModelError);
}

TEST_CASE("a non-decreasing law: the coarser panels give the fine-panel maxima", "[element_maxima]") {
  // Lines are non-decreasing, so their maxima need no running maximum and go on 0.25-sigma panels
  // (5x fewer law evaluations) instead of 0.05 sigma: the convergence of that choice, on a
  // stiffening tension-only law with a kink in its slope (a segment knot) inside the range and a
  // table-like piecewise-cubic part. Requirement fixed before the run: 1e-6 of every maximum.
  constexpr double kPanelConvergenceRelTol = 1e-6;
  const double k = kKnottedSlope, g = kKnottedSlack;
  const auto law = knotted_law;
  double worst = 0;
  for (double sigma : {0.02, 0.08, 0.2})
    for (double tz : {8.0, 30.0}) {
      const double x0 = 0.5;
      const QuantityStatistics xs = quantity_statistics(moments(sigma, tz, 0.3), x0);
      const ElementLawMaxima fine = element_law_maxima(law, x0, k * (1 + 12 * (x0 - g)), xs, {}, false);
      const ElementLawMaxima coarse =
          element_law_maxima(law, x0, k * (1 + 12 * (x0 - g)), xs, {}, true, MaximaQuadrature::composite_legendre);
      auto rel = [](double a, double b) { return std::abs(a - b) / std::abs(b); };
      worst = std::max({worst, rel(coarse.mean_max_interval_N, fine.mean_max_interval_N), rel(coarse.std_max_interval_N, fine.std_max_interval_N),
                        rel(coarse.max_duration_N, fine.max_duration_N), rel(coarse.max_duration_exact_N, fine.max_duration_exact_N)});
    }
  WARN("non-decreasing law, 0.25 against 0.05 sigma panels: worst relative difference " << worst);
  CHECK(worst < kPanelConvergenceRelTol);
}


TEST_CASE("a non-decreasing law: the Gumbel rule gives the composite maxima", "[element_maxima]") {
  // With 30 or more cycles per interval a law that never falls goes through the 24-point Gauss
  // rule in the Gumbel variable (statistics/maximum_quadrature.hpp) instead of ~300 composite
  // nodes. The same stiffening law with a knot as above, N = 75, 40 and 30 cycles, against the
  // composite rule on 0.05-sigma panels. Requirement fixed before the run: 1e-6 of every maximum
  // (the panel requirement above), the measured difference printed.
  constexpr double kGumbelVsCompositeRelTol = 1e-6;
  const double k = kKnottedSlope, g = kKnottedSlack;
  const auto law = knotted_law;
  double worst = 0;
  for (double sigma : {0.02, 0.08, 0.2})
    for (double tz : {8.0, 15.0, 20.0}) {
      const double x0 = 0.5, slope = k * (1 + 12 * (x0 - g));
      const QuantityStatistics xs = quantity_statistics(moments(sigma, tz, 0.3), x0);
      REQUIRE(xs.cycles_per_interval >= 30.0);
      const ElementLawMaxima ref = element_law_maxima(law, x0, slope, xs, {}, false, MaximaQuadrature::composite_legendre);
      const ElementLawMaxima gumbel = element_law_maxima(law, x0, slope, xs, {}, true, MaximaQuadrature::gumbel_rule);
      auto rel = [](double a, double b) { return std::abs(a - b) / std::abs(b); };
      worst = std::max({worst, rel(gumbel.mean_max_interval_N, ref.mean_max_interval_N),
                        rel(gumbel.std_max_interval_N, ref.std_max_interval_N), rel(gumbel.max_duration_N, ref.max_duration_N),
                        rel(gumbel.max_duration_exact_N, ref.max_duration_exact_N)});
    }
  WARN("Gumbel rule against composite 0.05-sigma panels: worst relative difference " << worst);
  CHECK(worst < kGumbelVsCompositeRelTol);
  // A linear law has no remainder: the Gumbel path gives the Gaussian maxima exactly as well.
  const QuantityStatistics xs = quantity_statistics(moments(0.1, 9.0, 0.3), 0.4);
  const ElementLawMaxima lin =
      element_law_maxima([](double x) { return 1e6 * x; }, 0.4, 1e6, xs, {}, true, MaximaQuadrature::gumbel_rule);
  CHECK(lin.mean_max_interval_N == Approx(4e5 + 1e6 * xs.mean_max_interval).epsilon(kRoundOffRelTol));
}

TEST_CASE("Gumbel rule on the Withnell Bay lines: the residual of a knotted rope law", "[element_maxima]") {
  // Wire with nylon tails: load-elongation tables with knots every 10 % MBL, i.e. curvature jumps
  // of the tension law inside the distribution of the maxima, where the Gauss rule converges only
  // algebraically. The batch fast path uses it anyway (1/8 of the composite cost); requirement
  // fixed from its use: every maximum statistic within 10 % of the fast path's grid tolerance
  // (2e-3, tests/batch/test_batch.cpp), for coordinate sigmas up to 0.2 m (a 10-minute mean
  // maximum of 60 t on a 16 t pretension), Tz 9-60 s (N = 67 to 10; below 30 cycles the interval
  // goes on 0.5-sigma composite panels, the duration on the Gumbel rule). The tabulated laws
  // (LineLawTable) against Newton's are part of what the batch does, so they are used here too.
  constexpr double kGumbelOnRopeLawsRelTol = 0.1 * 2e-3;
  Design d = load_design(test::source_path("designs/withnell-bay/design.json"));
  set_lengths_from_pretension(d);
  const Equilibrium eq = solve_equilibrium(MooringModel(d, BerthCondition{}));
  double worst_mean = 0, worst_std = 0, worst_3h = 0;
  for (std::size_t i = 0; i < d.lines.size(); ++i) {
    const LineLawTable table(d.lines[i]);
    const double x0 = eq.lines[i].distance_m, k = eq.lines[i].axial_stiffness_N_m;
    for (double sigma : {0.02, 0.05, 0.1, 0.2})
      for (double tz : {9.0, 18.0, 30.0, 60.0}) {  // N = 67, 33, 20, 10 (the last two: panels, below)
        const QuantityStatistics xs = quantity_statistics(moments(sigma, tz, 0.3), x0);
        const ElementLawMaxima ref = element_law_maxima([&](double x) { return d.lines[i].tension(x); }, x0, k, xs, {}, true,
                                                        MaximaQuadrature::composite_legendre);
        const ElementLawMaxima g =
            element_law_maxima([&](double x) { return table.tension(x); }, x0, k, xs, {}, true, MaximaQuadrature::gumbel_rule);
        worst_mean = std::max(worst_mean, std::abs(g.mean_max_interval_N / ref.mean_max_interval_N - 1));
        worst_std = std::max(worst_std, std::abs(g.std_max_interval_N / ref.std_max_interval_N - 1));
        worst_3h = std::max({worst_3h, std::abs(g.max_duration_N / ref.max_duration_N - 1),
                             std::abs(g.max_duration_exact_N / ref.max_duration_exact_N - 1)});
      }
  }
  WARN("Gumbel rule + tabulated laws against composite + Newton, 16 Withnell Bay lines: worst relative difference "
       "10-min mean max " << worst_mean << ", std " << worst_std << ", 3-h " << worst_3h);
  CHECK(worst_mean < kGumbelOnRopeLawsRelTol);
  CHECK(worst_std < kGumbelOnRopeLawsRelTol);
  CHECK(worst_3h < kGumbelOnRopeLawsRelTol);
  CHECK(worst_std > 1e-7);  // the residual is real: this is not the composite rule twice
}
