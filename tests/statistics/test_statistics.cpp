// Response statistics: spectral moments, periods, the Rayleigh maxima distribution of eq. 6.3 and
// its Gumbel forms, eq. 8.12/8.13, the 3-hour estimates of eq. 6.4/6.5 (consistent and as printed)
// against identities and against the report's own appendix F/G tables.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "moorspec/core/json_input.hpp"
#include "moorspec/statistics/statistics.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::statistics;

namespace {
constexpr double pi = units::pi;
const double kShift18 = std::sqrt(6.0) / pi * std::log(18.0);  // Gumbel shift for 18 intervals per std

// Measured values below: build/test_statistics -s on 2026-12-25 (worst over each loop).
// Closed forms evaluated two ways (exact trapezoid of a constant or linear density, the cdf at its
// own mode and quantiles): double round-off only (measured 5.5e-14 for sigma from 21 points, 6.6e-15
// for the cdf, 9.1e-15 for the trapezoid).
constexpr double kClosedFormRoundOffRel = 1e-12;
constexpr double kTrapezoidExactRoundOffRel = 1e-13;
// The m2/m4 margins are the trapezoid's own error term (exact for m2, an upper bound for m4); the
// factor leaves 1e-4 of it for round-off (m2 meets its term to round-off: 6.25e-5 at n = 11).
constexpr double kTrapezoidErrorTermSlack = 1.0001;
// 21 points over 1e-4 rad/s: the periods differ from 2 pi / w0 at relative order
// (5e-5 / w0)^2 = 2e-8 (measured 1.5e-8 in Tc, 3.1e-9 in Tz); epsilon -> 0 (measured 1.6e-4).
// No derivation of the bounds.
constexpr double kNarrowBandPeriodRel = 1e-7;
constexpr double kNarrowBandEpsilonMax = 1e-3;
// White band [0, 1] on 20001 points: trapezoid error of m2, m4 ~ h^2 = 2.5e-9 (measured 1.0e-9).
constexpr double kWhiteBandTrapezoidRel = 1e-6;
// notes §6 (MPM factors 3.80, 3.06) and report eq. 8.13 (1.44) print two decimals: half a unit of
// the last digit (measured up to 0.0032 off, MPM factor 3.80).
constexpr double kPrintedTwoDecimalsHalfUnit = 0.005;
// N = 600/17 = 35.294 typed as 35.29: one unit of the last digit (measured 0.0041 off).
constexpr double kCyclesTypedTwoDecimalsAbs = 0.01;
// Second difference of G(y) = F(sqrt y) with step 1e-3 at the mode: O(h^2) truncation and
// eps/h^2 round-off (measured 1.1e-8 of the slope). No derivation of 1e-5.
constexpr double kModeSecondDifferenceRel = 1e-5;
// The mode in a from a scan with step 1e-5 against the leading-order Jacobian shift
// MPM (1 + 1/(4 ln^2 N)) (measured 1.1e-4). No derivation of 1e-3.
constexpr double kModeJacobianLeadingOrderRel = 1e-3;
// pdf against a central difference of the cdf with h = 1e-6: round-off eps/h ~ 1e-10 and
// truncation h^2 (measured 6.6e-10).
constexpr double kPdfCentralDifferenceRel = 1e-6;
// Simpson (2e5 intervals) against the adaptive Gauss-Kronrod moments (1e-13 requested,
// statistics.cpp survival_moment): measured 1.9e-13 (mean) and 3.9e-12 (std, cancellation in
// E[a^2] - E[a]^2). No derivation of the bounds.
constexpr double kSimpsonMeanRel = 1e-9;
constexpr double kSimpsonStdRel = 1e-7;
// eq. 8.12 vs the exact rms: the truncation at a = 0 (~exp(-N)) plus quadrature (measured 7.2e-7,
// close to the bound).
constexpr double kEq812TruncationRel = 1e-6;
// Report 8.3: rms ~ mean "because the pdf is very narrow", taken as within 2 % from N = 35 on
// (measured 1.1 % at N = 35; 2.4 % at N = 10).
constexpr double kReportRmsOverMeanMax = 1.02;
// The Gumbel form's mean error at N = 1e8 (printed by the test: 6.7e-4). No derivation of 1e-3.
constexpr double kGumbelMeanErrorAtLargeNMax = 1e-3;
// eq. 8.13 must depend on N: bounds with no derivation (measured 0.18 above 1.44 at N = 100 and
// 0.24 below it at N = 10).
constexpr double kEq813AtN100ExcessMin = 0.1;
constexpr double kEq813AtN10DeficitMin = 0.15;
// eq. 6.4 (closed form) against rms_exact of 18 N maxima (adaptive quadrature, 1e-13):
// measured 1.8e-16.
constexpr double kEq64VersusQuadratureRel = 1e-9;
// rms vs mean of the 3-h maximum, a narrow distribution: measured 0.38 %. No derivation of 1 %.
constexpr double kRmsVersusMeanOf3hMaxRel = 0.01;
// The printed eq. 6.4 is off by a factor, not a rounding: measured 23 (i.e. 2300 %); 0.5 has no
// derivation.
constexpr double kPrintedEq64DepartureMin = 0.5;
// Appendix F/G print mean, std and max3h to 0.01 t: half a unit each (the rows use up to 0.88 of the
// combined bound).
constexpr double kAppendixHalfUnit_t = 0.005;
// The printed 6/pi form must miss by more than this many roundings (measured at least 17).
constexpr double kPrintedFormMissRoundings = 3.0;
// eq. 6.4 from (mean, std) only is a summary approximation: "within 10 %" of the published value
// for more than 90 % of the head/breast/stern rows (measured 478 of 490). No derivation of either.
constexpr double kSummaryApproximationRel = 0.1;
constexpr double kSummaryApproximationShareMin = 0.9;

template <class F>
double simpson(const F& f, double a, double b, int n = 200000) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return s * h / 3;
}
}  // namespace

TEST_CASE("trapezoidal moments of a band-limited white spectrum", "[statistics][moments]") {
  // S = c on [w1, w2]: m_k = c (w2^(k+1) - w1^(k+1)) / (k+1). The trapezoid is exact for m0 and
  // has error c (w2 - w1) h^2 k(k-1) w^(k-2) / 12 for k >= 2 (refine the grid to see it vanish).
  const double c = 0.3, w1 = 0.4, w2 = 0.9;
  for (int n : {11, 101, 1001}) {
    const Eigen::VectorXd w = Eigen::VectorXd::LinSpaced(n, w1, w2);
    const SpectralMoments m = spectral_moments(w, Eigen::VectorXd::Constant(n, c));
    const double h = (w2 - w1) / (n - 1);
    CHECK(m.m0 == Approx(c * (w2 - w1)).epsilon(kTrapezoidExactRoundOffRel));
    CHECK(m.m1 == Approx(c * (w2 * w2 - w1 * w1) / 2).epsilon(kTrapezoidExactRoundOffRel));
    CHECK(m.m2 == Approx(c * (std::pow(w2, 3) - std::pow(w1, 3)) / 3).margin(c * (w2 - w1) * h * h / 6 * kTrapezoidErrorTermSlack));
    CHECK(m.m4 == Approx(c * (std::pow(w2, 5) - std::pow(w1, 5)) / 5).margin(c * (w2 - w1) * h * h * w2 * w2 * kTrapezoidErrorTermSlack));
  }
}

TEST_CASE("periods, sigma and bandwidth from the moments", "[statistics][moments]") {
  // A narrow band of width 1e-4 around w0: Tz -> 2 pi / w0, epsilon -> 0.
  const double w0 = 2 * pi / 17.0;
  const Eigen::VectorXd w = Eigen::VectorXd::LinSpaced(21, w0 - 5e-5, w0 + 5e-5);
  const Eigen::VectorXd s = Eigen::VectorXd::Constant(21, 0.04 / 1e-4);  // m0 = 0.04 -> sigma 0.2
  const ResponseStatistics r = response_statistics(spectral_moments(w, s));
  CHECK(r.sigma == Approx(0.2).epsilon(kClosedFormRoundOffRel));
  CHECK(r.significant_amplitude == Approx(0.4).epsilon(kClosedFormRoundOffRel));         // eq. 8.7
  CHECK(r.significant_double_amplitude == Approx(0.8).epsilon(kClosedFormRoundOffRel));  // Hs analogue
  // Finite width: the periods differ from 2 pi / w0 at relative order (5e-5 / w0)^2 = 2e-8.
  CHECK(r.tz_s == Approx(17.0).epsilon(kNarrowBandPeriodRel));
  CHECK(r.tm01_s == Approx(17.0).epsilon(kNarrowBandPeriodRel));
  CHECK(r.tc_s == Approx(17.0).epsilon(kNarrowBandPeriodRel));
  CHECK(r.bandwidth_epsilon < kNarrowBandEpsilonMax);
  // A white band [0, W]: m0 = cW, m2 = cW^3/3, m4 = cW^5/5 -> epsilon^2 = 1 - 5/9 = 4/9.
  const Eigen::VectorXd wb = Eigen::VectorXd::LinSpaced(20001, 0.0, 1.0);
  const ResponseStatistics b = response_statistics(spectral_moments(wb, Eigen::VectorXd::Constant(20001, 2.0)));
  CHECK(b.bandwidth_epsilon == Approx(2.0 / 3.0).epsilon(kWhiteBandTrapezoidRel));
  CHECK(b.tz_s == Approx(2 * pi * std::sqrt(3.0)).epsilon(kWhiteBandTrapezoidRel));
  // No response gives zeros, not NaN.
  CHECK(to_json(b).at("tz_s").get<double>() == b.tz_s);
  CHECK(to_json(b).at("significant_double_amplitude").get<double>() == Approx(4 * b.sigma));
  const ResponseStatistics z = response_statistics(spectral_moments(wb, Eigen::VectorXd::Zero(20001)));
  CHECK(z.sigma == 0.0);
  CHECK(z.tz_s == 0.0);
}

TEST_CASE("bad spectra are errors naming the index", "[statistics][errors]") {
  Eigen::VectorXd w(3), s(3);
  w << 0.1, 0.3, 0.2;
  s << 1, 1, 1;
  CHECK_THROWS_WITH(spectral_moments(w, s), Catch::Contains("frequency 2"));
  w << 0.1, 0.2, 0.3;
  s << 1, std::nan(""), 1;
  CHECK_THROWS_WITH(spectral_moments(w, s), Catch::Contains("density 1"));
  CHECK_THROWS_AS(spectral_moments(w, Eigen::VectorXd::Ones(2)), ModelError);
  CHECK_THROWS_AS(most_probable_maximum(1.0, 0.5), ModelError);
  CHECK_THROWS_AS(RayleighMaximaDistribution(1.0, 1.0), ModelError);
  CHECK_THROWS_AS(summarise_maxima({1.0}), ModelError);
}

TEST_CASE("most probable maximum: notes §6 examples", "[statistics][extremes]") {
  // WF, Tz = 8 s, 3 h: N = 1350, factor 3.80; LF, Tz = 100 s: N = 108, factor 3.06.
  CHECK(number_of_cycles(10800, 8) == Approx(1350));
  CHECK(most_probable_maximum(1.0, number_of_cycles(10800, 8)) == Approx(3.80).margin(kPrintedTwoDecimalsHalfUnit));
  CHECK(most_probable_maximum(1.0, number_of_cycles(10800, 100)) == Approx(3.06).margin(kPrintedTwoDecimalsHalfUnit));
  // The MPM is the mode of the distribution of a^2 (Gumbel, eq. 8.11): with G(y) = F(sqrt y),
  // G''(mode^2) = 0.
  const RayleighMaximaDistribution d(1.0, 1350);
  const double y = d.mode() * d.mode(), h = 1e-3;
  auto g = [&](double v) { return d.cdf(std::sqrt(v)); };
  const double slope = (g(y + h) - g(y - h)) / (2 * h);
  CHECK(std::abs(g(y + h) - 2 * g(y) + g(y - h)) / (h * h) < kModeSecondDifferenceRel * slope);
  // In a itself the mode is higher by the Jacobian: a* ~ MPM (1 + 1/(4 ln^2 N)).
  double best = 0, best_pdf = 0;
  for (double a = 3.0; a < 4.5; a += 1e-5)
    if (d.pdf(a) > best_pdf) {
      best_pdf = d.pdf(a);
      best = a;
    }
  const double ln_n = std::log(1350.0);
  CHECK(best == Approx(d.mode() * (1 + 1 / (4 * ln_n * ln_n))).epsilon(kModeJacobianLeadingOrderRel));
}

TEST_CASE("eq. 6.3: cdf, pdf, quantiles and exact moments", "[statistics][extremes]") {
  for (double n : {10.0, 35.0, 51.5, 1350.0}) {
    const RayleighMaximaDistribution d(0.7, n);
    INFO("N = " << n);
    // a^2 / a_rms^2 with a_rms^2 = 2 sigma^2: F(sigma sqrt(2 ln N)) = exp(-1).
    CHECK(d.cdf(d.mode()) == Approx(std::exp(-1.0)).epsilon(kClosedFormRoundOffRel));
    for (double p : {0.01, 0.5, 0.99}) CHECK(d.cdf(d.quantile(p)) == Approx(p).epsilon(kClosedFormRoundOffRel));
    const double a = 2.1, h = 1e-6;
    CHECK(d.pdf(a) == Approx((d.cdf(a + h) - d.cdf(a - h)) / (2 * h)).epsilon(kPdfCentralDifferenceRel));
    // Independent moments: Simpson of a pdf and a^2 pdf on [0, 8 sigma sqrt(ln N)].
    const double top = 0.7 * std::sqrt(2 * (std::log(n) + 40));
    const double mean = simpson([&](double x) { return x * d.pdf(x); }, 0.0, top);
    const double second = simpson([&](double x) { return x * x * d.pdf(x); }, 0.0, top);
    CHECK(d.mean_exact() == Approx(mean).epsilon(kSimpsonMeanRel));
    CHECK(d.std_exact() == Approx(std::sqrt(second - mean * mean)).epsilon(kSimpsonStdRel));
    // eq. 8.12 is the exact rms of eq. 6.3 (a^2/(2 sigma^2) is Gumbel(ln N, 1)) up to the
    // truncation at a = 0, of relative size ~exp(-N).
    CHECK(d.rms_eq_8_12() == Approx(d.rms_exact()).epsilon(kEq812TruncationRel));
    // rms >= mean (Jensen). Report 8.3 uses rms ~ mean "because the pdf is very narrow": true to
    // 2 % from N = 35 on (at N = 10 it is 2.4 %).
    CHECK(d.rms_exact() > d.mean_exact());
    if (n >= 35) CHECK(d.rms_exact() < kReportRmsOverMeanMax * d.mean_exact());
  }
}

TEST_CASE("the asymptotic Gumbel form in a converges to eq. 6.3 as N grows", "[statistics][extremes]") {
  double previous_error = 1.0;
  for (double n : {30.0, 1e3, 1e5, 1e8}) {
    const RayleighMaximaDistribution d(1.0, n);
    const double error = std::abs(d.mean_gumbel() / d.mean_exact() - 1);
    const double std_error = std::abs(d.std_gumbel() / d.std_exact() - 1);
    std::printf("  N = %.0e: Gumbel mean error %.2e, std error %.2e\n", n, error, std_error);
    CHECK(error < previous_error);
    previous_error = error;
  }
  CHECK(previous_error < kGumbelMeanErrorAtLargeNMax);
}

TEST_CASE("eq. 8.13: 1.44 X_s for N = 35, not for other N", "[statistics][report]") {
  // Report 8.3: run 4e-2, Tz = 17.0 s -> N = 600/17 = 35.3 waves per ten minutes.
  CHECK(number_of_cycles(600, 17.0) == Approx(35.29).margin(kCyclesTypedTwoDecimalsAbs));
  CHECK(max_rms_over_significant_amplitude(35) == Approx(1.44).margin(kPrintedTwoDecimalsHalfUnit));
  CHECK(max_rms_over_significant_amplitude(number_of_cycles(600, 17.0)) == Approx(1.44).margin(kPrintedTwoDecimalsHalfUnit));
  // With sigma = 1: X_s = 2 (eq. 8.7), rms of maxima from eq. 8.12.
  CHECK(RayleighMaximaDistribution(1.0, 35).rms_eq_8_12() / 2.0 == Approx(max_rms_over_significant_amplitude(35)));
  CHECK(max_rms_over_significant_amplitude(100) > 1.44 + kEq813AtN100ExcessMin);   // Tz = 6 s
  CHECK(max_rms_over_significant_amplitude(10) < 1.44 - kEq813AtN10DeficitMin);   // Tz = 60 s
}

TEST_CASE("eq. 6.4 (consistent) is exact for Rayleigh maxima; as printed it is not", "[statistics][report]") {
  // For eq. 6.3, Y = a^2 is Gumbel with mean 2 s^2 (ln N + 0.5772) and std 2 s^2 pi/sqrt 6; the max
  // of 18 intervals is Gumbel(ln 18N): E[max^2] = mu(Y) + std(Y) sqrt(6)/pi ln 18, exactly.
  const double sigma = 1.3, n = 40;
  const RayleighMaximaDistribution d(sigma, n);
  const double mean_sq = 2 * sigma * sigma * (std::log(n) + kEulerGamma);
  const double std_sq = 2 * sigma * sigma * pi / std::sqrt(6.0);
  const double estimate = expected_max_eq_6_4(mean_sq, std_sq, 18);
  const double exact_rms_3h = RayleighMaximaDistribution(sigma, 18 * n).rms_exact();
  CHECK(estimate == Approx(exact_rms_3h).epsilon(kEq64VersusQuadratureRel));
  // ... and close to the exact expected 3-h maximum (rms vs mean of a narrow distribution).
  CHECK(estimate == Approx(d.expected_max_of_intervals_exact(18)).epsilon(kRmsVersusMeanOf3hMaxRel));
  // The printed formula (squared mean + variance of squares * 6/pi * ln 18) is not even in units
  // of the quantity: it differs by a factor, not a rounding.
  const double printed = as_printed::eq_6_4(d.mean_exact(), std_sq * std_sq, 18);
  CHECK(std::abs(printed / estimate - 1) > kPrintedEq64DepartureMin);
}

TEST_CASE("sample of maxima: hand-computed summary", "[statistics][sample]") {
  const std::vector<double> x = {1.0, 2.0, 3.0, 4.0};
  const auto s = summarise_maxima(x);
  CHECK(s.count == 4);
  CHECK(s.mean == Approx(2.5));
  CHECK(s.std == Approx(std::sqrt(5.0 / 3.0)));
  CHECK(s.mean_of_squares == Approx(7.5));
  // squares 1 4 9 16, mean 7.5: deviations^2 42.25 12.25 2.25 72.25 -> 129 / 3 = 43
  CHECK(s.std_of_squares == Approx(std::sqrt(43.0)));
  CHECK(s.expected_max_eq_6_5 == Approx(2.5 + std::sqrt(5.0 / 3.0) * kShift18));
  CHECK(s.expected_max_eq_6_4 == Approx(std::sqrt(7.5 + std::sqrt(43.0) * kShift18)));
  CHECK_THROWS_WITH(summarise_maxima({1.0, std::nan("")}), Catch::Contains("maximum 1"));
}

TEST_CASE("report appendix F: spring-line 3-h maxima are eq. 6.5 (consistent form)", "[statistics][report]") {
  // Published rows (mean, std, max3h of 10-min maxima above the average, tonnes), appendix F:
  // 9-10-96 1:00-4:20 legs 6-8; 1-12-96 23:40-1:50 legs 6, 9; 21-07-96 17:40-19:30 legs 6, 10.
  // Inputs and outputs are rounded to 0.01 t, so the formula is reproduced to within
  // 0.005 (output) + 0.005 (mean) + 0.005 sqrt(6)/pi ln 18 (std) = 0.0213 t.
  struct Row { double mean, std, max3h; };
  const Row rows[] = {{0.58, 0.17, 0.97}, {0.44, 0.12, 0.71}, {0.34, 0.11, 0.58}, {1.85, 0.51, 3.01},
                      {1.31, 0.18, 1.73}, {4.08, 2.56, 9.86}, {4.14, 2.01, 8.68}};
  const double rounding = kAppendixHalfUnit_t + kAppendixHalfUnit_t + kAppendixHalfUnit_t * kShift18;
  for (const Row& r : rows) {
    INFO("mean " << r.mean << " std " << r.std);
    CHECK(std::abs(expected_max_eq_6_5(r.mean, r.std) - r.max3h) <= rounding);
    // The printed 6/pi instead of sqrt(6)/pi would miss them by far more than rounding.
    CHECK(std::abs(r.mean + r.std * 6 / pi * std::log(18.0) - r.max3h) > kPrintedFormMissRoundings * rounding);
  }
}

TEST_CASE("report appendix F/G (full tables, if present): all spring lines follow eq. 6.5", "[statistics][report]") {
  const std::string path = test::shared_data_dir() + "/../reference/report-appendix-tables.json";
  if (!std::filesystem::exists(path)) {
    WARN("reference tables not found at " << path << ": skipped");
    return;
  }
  const auto doc = parse_json_file(path);
  const double rounding = kAppendixHalfUnit_t + kAppendixHalfUnit_t + kAppendixHalfUnit_t * kShift18;
  int checked = 0, narrow_checked = 0, narrow_within_10pct = 0;
  for (const char* source : {"measured", "simulated"}) {
    for (const auto& table : doc.at(source)) {
      for (int leg = 1; leg <= 16; ++leg) {
        const std::string key = "mooring leg " + std::to_string(leg);
        if (!table.at("stats").contains(key)) continue;
        const auto& s = table.at("stats").at(key);
        if (!s.contains("max3h") || s.at("max3h").is_null() || s.at("max_mean").is_null()) continue;
        const double mean = s.at("max_mean"), std = s.at("max_std"), published = s.at("max3h");
        if (leg >= 6 && leg <= 11) {  // spring lines: eq. 6.5
          INFO(source << " " << table.at("header").dump() << " " << key);
          CHECK(std::abs(expected_max_eq_6_5(mean, std) - published) <= rounding);
          ++checked;
        } else {  // head, breast, stern lines: eq. 6.4 needs the sample; summary approximation
          ++narrow_checked;
          if (std::abs(expected_max_eq_6_4_from_summary(mean, std) / published - 1) < kSummaryApproximationRel) ++narrow_within_10pct;
        }
      }
    }
  }
  std::printf("  %d spring-line rows reproduced by eq. 6.5; eq. 6.4 from (mean, std) only: %d of %d "
              "head/breast/stern rows within 10 %%\n", checked, narrow_within_10pct, narrow_checked);
  CHECK(checked > 100);
  CHECK(narrow_within_10pct > kSummaryApproximationShareMin * narrow_checked);
}

TEST_CASE("mean + dynamic and LF + WF combinations", "[statistics][combination]") {
  const auto t = mean_plus_dynamic(30.0, 4.0, 12.0, 10800.0);
  CHECK(t.n_cycles == Approx(900));
  CHECK(t.significant_max == Approx(38.0));
  CHECK(t.most_probable_max == Approx(30.0 + 4.0 * std::sqrt(2 * std::log(900.0))));
  CHECK(t.most_probable_min == Approx(30.0 - 4.0 * std::sqrt(2 * std::log(900.0))));
  CHECK_FALSE(t.crosses_zero);
  CHECK(mean_plus_dynamic(10.0, 4.0, 12.0, 10800.0).crosses_zero);  // 10 - 12 < 0: slack risk

  // WF: sigma 1, Tz 10 s; LF: sigma 2, Tz 100 s (narrow bands built from the moments directly).
  const double wwf = 2 * pi / 10, wlf = 2 * pi / 100;
  const SpectralMoments wf{1.0, wwf, wwf * wwf, std::pow(wwf, 4)};
  const SpectralMoments lf{4.0, 2 * wlf, 4 * wlf * wlf, 4 * std::pow(wlf, 4)};
  const double mpm_wf = std::sqrt(2 * std::log(1080.0)), mpm_lf = 2 * std::sqrt(2 * std::log(108.0));
  const auto dnv = combine_lf_wf(wf, lf, 10800, LfWfCombination::dnv_max_of_pairs);
  CHECK(dnv.extreme == Approx(std::max(mpm_wf + 2 * 2.0, 2 * 1.0 + mpm_lf)));
  CHECK(dnv.sigma_total == Approx(std::sqrt(5.0)));
  const auto rss = combine_lf_wf(wf, lf, 10800, LfWfCombination::root_sum_square);
  const double tz = 2 * pi * std::sqrt(5.0 / (wwf * wwf + 4 * wlf * wlf));
  CHECK(rss.tz_total_s == Approx(tz));
  CHECK(rss.extreme == Approx(std::sqrt(5.0) * std::sqrt(2 * std::log(10800 / tz))));
  CHECK(rss.method_name.find("sqrt") != std::string::npos);
}
