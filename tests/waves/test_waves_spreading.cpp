// Directional spreading: densities integrate to 1, analytic circular moments, discrete weights sum
// to exactly 1 and keep the mean direction, the report's two-direction split.
#include <catch2/catch.hpp>
#include <cmath>

#include "moorspec/waves/spreading.hpp"

using namespace moorspec;
using namespace moorspec::waves;

namespace {
constexpr double pi = units::pi;

// Measured values below: build/test_waves_spreading -s on 2026-12-25 (worst over each loop).
// The trigamma helper against pi^2/6, pi^2/2: the asymptotic series stopped at x >= 10 leaves its
// next term 5/(66 x^11) ~ 7.6e-13 absolute (measured 4.5e-13 relative).
constexpr double kTrigammaSeriesRel = 1e-12;
// Composite Simpson, 2e4 intervals, of the densities and their first moments (measured 8.6e-15 for
// cos-2s, 8.3e-15 for the wrapped normal) and of t^2 d(t) (measured 3.3e-12). No derivation of the
// bounds.
constexpr double kSimpsonCos2sRel = 1e-9;
constexpr double kSimpsonCos2sVarianceRel = 1e-8;
constexpr double kSimpsonWrappedNormalRel = 1e-10;
// cos-n density in closed form: round-off only (measured 0).
constexpr double kClosedFormRoundOffRel = 1e-13;
// The discrete weights are renormalised: their sum is 1 up to one rounding per term (measured at
// most 0.06 of the bound), the mean direction kept by symmetrisation (measured 5.4e-16).
constexpr double kWeightSumRoundOffPerHeading = 4e-16;
constexpr double kMeanDirectionRoundOffRel = 1e-14;
// discretise_spreading's window holds all but 1e-3 of the energy (spreading.cpp); the folded tails
// move E[cos] by at most that and the variance by at most that times pi^2 (measured 1.0e-4 and
// 4.6e-4 with the binning terms).
constexpr double kFoldedTailEnergy = 1e-3;
// 15 headings keep E[cos] to 1 % for s = 20 (measured 0.061 %). No derivation of 1 %.
constexpr double kFifteenHeadingsRel = 0.01;

// Trigamma psi'(x), x > 0: recurrence psi'(x) = psi'(x+1) + 1/x^2 up to x >= 10, then the
// asymptotic series 1/x + 1/(2x^2) + 1/(6x^3) - 1/(30x^5) + 1/(42x^7) - 1/(30x^9).
double trigamma(double x) {
  double sum = 0;
  while (x < 10) {
    sum += 1 / (x * x);
    x += 1;
  }
  const double i = 1 / x, i2 = i * i;
  return sum + i + 0.5 * i2 + i * i2 * (1.0 / 6 - i2 * (1.0 / 30 - i2 * (1.0 / 42 - i2 / 30)));
}

// Composite Simpson of f over [a, b] with n (even) intervals.
template <class F>
double simpson(const F& f, double a, double b, int n = 20000) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return s * h / 3;
}

SpreadingSpec cos2s(double s, int headings) {
  SpreadingSpec spec;
  spec.type = SpreadingType::cos2s;
  spec.s = s;
  spec.headings = headings;
  return spec;
}
}  // namespace

TEST_CASE("trigamma helper is right (psi'(1) = pi^2/6, psi'(1/2) = pi^2/2)", "[spreading]") {
  CHECK(trigamma(1.0) == Approx(pi * pi / 6).epsilon(kTrigammaSeriesRel));
  CHECK(trigamma(0.5) == Approx(pi * pi / 2).epsilon(kTrigammaSeriesRel));
}

TEST_CASE("cos-2s density: unit integral, E[cos] = s/(s+1), variance 2 psi'(s+1)", "[spreading]") {
  // Analytic: with u = theta/2 and density ~ cos^2s(u), E[cos^2 u] = (2s+1)/(2s+2) gives
  // E[cos theta] = s/(s+1); E[u^2] = psi'(s+1)/2 (reduces to pi^2/12 for s = 0 and to the
  // finite sums pi^2/12 - sum_{k<=s} 1/(2k^2) for integer s), so Var[theta] = 2 psi'(s+1).
  for (double s : {0.5, 1.0, 4.0, 12.0, 20.0, 75.0}) {
    const SpreadingSpec spec = cos2s(s, 15);
    auto d = [&](double t) { return spreading_density_per_rad(spec, t); };
    INFO("s = " << s);
    CHECK(simpson(d, -pi, pi) == Approx(1.0).epsilon(kSimpsonCos2sRel));
    CHECK(simpson([&](double t) { return std::cos(t) * d(t); }, -pi, pi) == Approx(s / (s + 1)).epsilon(kSimpsonCos2sRel));
    CHECK(simpson([&](double t) { return t * t * d(t); }, -pi, pi) == Approx(2 * trigamma(s + 1)).epsilon(kSimpsonCos2sVarianceRel));
  }
}

TEST_CASE("cos-n and wrapped-normal densities", "[spreading]") {
  SpreadingSpec cn;
  cn.type = SpreadingType::cosn;
  cn.n = 2;
  CHECK(spreading_density_per_rad(cn, 0.3) == Approx(2 / pi * std::cos(0.3) * std::cos(0.3)).epsilon(kClosedFormRoundOffRel));
  CHECK(spreading_density_per_rad(cn, 1.7) == 0.0);
  SpreadingSpec wn;
  wn.type = SpreadingType::wrapped_normal;
  for (double sigma_deg : {10.0, 30.0, 90.0}) {
    wn.sigma_rad = units::to_rad(sigma_deg);
    auto d = [&](double t) { return spreading_density_per_rad(wn, t); };
    CHECK(simpson(d, -pi, pi) == Approx(1.0).epsilon(kSimpsonWrappedNormalRel));
    // Wrapped normal: E[cos theta] = exp(-sigma^2/2) exactly.
    CHECK(simpson([&](double t) { return std::cos(t) * d(t); }, -pi, pi) ==
          Approx(std::exp(-0.5 * wn.sigma_rad * wn.sigma_rad)).epsilon(kSimpsonWrappedNormalRel));
  }
}

TEST_CASE("discrete weights sum to exactly 1 and keep the mean direction", "[spreading]") {
  std::vector<SpreadingSpec> specs;
  for (int n : {1, 2, 5, 15, 36, 181}) {
    specs.push_back(cos2s(20, n));
    SpreadingSpec c;
    c.type = SpreadingType::cosn;
    c.n = 4;
    c.headings = n;
    specs.push_back(c);
    SpreadingSpec w;
    w.type = SpreadingType::wrapped_normal;
    w.sigma_rad = units::to_rad(25);
    w.headings = n;
    specs.push_back(w);
  }
  const double mean = units::to_rad(189.0);
  for (const auto& spec : specs) {
    const auto h = discretise_spreading(spec, mean);
    INFO(describe(spec));
    REQUIRE(static_cast<int>(h.size()) == spec.headings);
    double sum = 0, first = 0;
    for (const auto& x : h) {
      CHECK(x.weight > 0.0);
      sum += x.weight;
      first += x.weight * x.heading_rad;
    }
    CHECK(std::abs(sum - 1.0) < kWeightSumRoundOffPerHeading * h.size());
    CHECK(first == Approx(mean).epsilon(kMeanDirectionRoundOffRel));
    for (std::size_t i = 1; i < h.size(); ++i) CHECK(h[i].heading_rad > h[i - 1].heading_rad);
  }
}

TEST_CASE("discrete cos-2s reproduces the continuous circular moments", "[spreading]") {
  // 181 headings. The tails beyond the window (1e-3 of the energy) are folded into the outer
  // bins: that moves E[cos] by at most 1e-3 (|cos| <= 1 on both sides of the move). The
  // bin-centre rule changes E[cos] by ~ Delta^2/24 (Sheppard's correction).
  for (double s : {5.0, 20.0, 60.0}) {
    const auto h = discretise_spreading(cos2s(s, 181), 0.0);
    double e_cos = 0, var = 0;
    for (const auto& x : h) {
      e_cos += x.weight * std::cos(x.heading_rad);
      var += x.weight * x.heading_rad * x.heading_rad;
    }
    const double delta = h[1].heading_rad - h[0].heading_rad;
    INFO("s = " << s);
    CHECK(e_cos == Approx(s / (s + 1)).margin(kFoldedTailEnergy + delta * delta / 24));
    // Variance: truncation removes at most 1e-3 * pi^2 of it; binning adds Delta^2/12.
    CHECK(var == Approx(2 * trigamma(s + 1)).margin(kFoldedTailEnergy * pi * pi + delta * delta / 12));
  }
  // 15 headings (the default) already keep E[cos] to 1 % for swell-like s = 20.
  const auto coarse = discretise_spreading(cos2s(20, 15), 0.0);
  double e_cos = 0;
  for (const auto& x : coarse) e_cos += x.weight * std::cos(x.heading_rad);
  CHECK(e_cos == Approx(20.0 / 21.0).epsilon(kFifteenHeadingsRel));
}

TEST_CASE("report 6.4.4 two-direction split: equal energy at theta +- delta", "[spreading]") {
  // Report run July 21 no. 5: spread 11 deg about 183 deg -> 172 and 194 deg.
  SpreadingSpec spec;
  spec.type = SpreadingType::two_direction;
  spec.delta_rad = units::to_rad(11.0);
  const auto h = discretise_spreading(spec, units::to_rad(183.0));
  REQUIRE(h.size() == 2);
  CHECK(units::to_deg(h[0].heading_rad) == Approx(172.0));
  CHECK(units::to_deg(h[1].heading_rad) == Approx(194.0));
  CHECK(h[0].weight == 0.5);
  CHECK(h[1].weight == 0.5);
  // Hs per direction = Hs sqrt(weight) = Hs / sqrt(2).
  CHECK(std::sqrt(h[0].weight) == Approx(1 / std::sqrt(2.0)));
}

TEST_CASE("invalid spreading parameters are errors", "[spreading]") {
  CHECK_THROWS_AS(discretise_spreading(cos2s(-1, 15), 0.0), ModelError);
  CHECK_THROWS_WITH(discretise_spreading(cos2s(20, 0), 0.0), Catch::Contains("headings"));
  SpreadingSpec two;
  two.type = SpreadingType::two_direction;
  two.delta_rad = units::to_rad(120);
  CHECK_THROWS_WITH(discretise_spreading(two, 0.0), Catch::Contains("[0, 90] deg"));
  CHECK_THROWS_AS(discretise_spreading(SpreadingSpec{}, std::nan("")), ModelError);
}
