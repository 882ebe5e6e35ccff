// Gust spectra: variances by quadrature against their closed forms, unit conversion Hz -> rad/s,
// the stated API turbulence intensity, and the report's ordering (API gustier than Harris-DNV).
#include <catch2/catch.hpp>
#include <cmath>

#include "moorspec/environment/gust.hpp"
#include "moorspec/environment/loads.hpp"

using namespace moorspec;
using namespace moorspec::environment;

namespace {

// Quadrature below vs closed form: the f^-5/3 tail beyond 1e6 Hz holds ~1e-5 of the variance;
// measured 1.07e-5 (-s on 2026-12-18), x3 margin.
constexpr double kTruncatedTailRelTol = 3e-5;
// Per rad/s vs per Hz: the same sum after the change of variables, round-off only (measured 0).
constexpr double kChangeOfVariableRoundOffRelTol = 1e-9;
// sigma/U = 0.1156 printed to 4 decimals (half a unit = 4.3e-4 relative); measured 3.2e-4.
constexpr double kPrintedFourDecimalsRelTol = 1e-3;
// Vickery's chi^2 at x = 1 is (1 + 1)^-2 = 1/4 exactly; x is 2 f sqrt(A) / U through 2 pi and back:
// a few ulps at most (measured exactly 0, -s on 2026-12-25).
constexpr double kHalfPowerRoundOffRel = 1e-14;
// At x = 100 the exact (1 + x^(4/3))^-2 lies below the asymptote x^(-8/3) by the factor
// (1 + x^(-4/3))^-2 = 1 - 0.43 % (measured 0.43 %); 5 % not derived.
constexpr double kFarAsymptoteRel = 0.05;

// int_0^inf S(f) df by the trapezoidal rule in log f on [1e-7, 1e6] Hz (independent of variance()).
double quadrature_variance(const GustSpectrum& g, bool per_rad) {
  const int n = 300000;
  const double a = std::log(1e-7), b = std::log(1e6), h = (b - a) / n;
  double sum = 0;
  for (int k = 0; k <= n; ++k) {
    const double f = std::exp(a + k * h);
    const double w = (k == 0 || k == n) ? 0.5 : 1.0;
    sum += per_rad ? w * g.density(2 * units::pi * f) * 2 * units::pi * f * h : w * g.density_per_hz(f) * f * h;
  }
  return sum;
}

}  // namespace

TEST_CASE("gust spectra integrate to their closed-form variances", "[environment][gust]") {
  for (GustSpectrumKind k : {GustSpectrumKind::harris_dnv, GustSpectrumKind::api, GustSpectrumKind::npd}) {
    GustSpectrum g;
    g.kind = k;
    g.mean_speed_10m_m_s = 11.6;
    const double q = quadrature_variance(g, false);
    // The f^-5/3 tail beyond 1e6 Hz holds ~1e-5 of the variance (it is 3e-4 beyond 1e3 Hz).
    CHECK(q == Approx(g.variance()).epsilon(kTruncatedTailRelTol));
    // Per rad/s: the same variance.
    CHECK(quadrature_variance(g, true) == Approx(q).epsilon(kChangeOfVariableRoundOffRelTol));
  }
}

TEST_CASE("API turbulence intensity at 10 m and the report's ordering of the spectra", "[environment][gust]") {
  GustSpectrum api;
  api.kind = GustSpectrumKind::api;
  api.mean_speed_10m_m_s = 11.6;
  const double i10 = 0.15 * std::pow(10.0 / 20.0, -0.125);
  CHECK(std::sqrt(api.variance()) == Approx(i10 * 11.6));
  GustSpectrum harris;
  harris.kind = GustSpectrumKind::harris_dnv;
  harris.mean_speed_10m_m_s = 11.6;
  // Harris-DNV: sigma^2 = 4 kappa U^2 * 1.6694 (kappa 0.002): sigma/U = 0.1156.
  CHECK(std::sqrt(harris.variance()) / 11.6 == Approx(0.1156).epsilon(kPrintedFourDecimalsRelTol));
  // Report 7.2: the API spectrum has the stronger gusts (in variance and at the moored periods,
  // 60-200 s).
  CHECK(api.variance() > harris.variance());
  for (double period : {60.0, 100.0, 200.0}) CHECK(api.density(2 * units::pi / period) > harris.density(2 * units::pi / period));
}

TEST_CASE("wind profile and bad wind input", "[environment][gust][errors]") {
  WindCondition w;
  w.speed_m_s = 12.0;
  w.height_m = 20.0;
  CHECK(w.speed_at_reference_m_s() == Approx(12.0 * std::pow(0.5, 1.0 / 7.0)));
  w.height_m = 0.0;  // unknown height
  CHECK_THROWS_WITH(check_wind(w, "sea.json", "/wind/"), Catch::Contains("height"));
  w.height_m = 10.0;
  w.speed_m_s = std::nan("");
  CHECK_THROWS_AS(check_wind(w, "sea.json", "/wind/"), InputError);
  CHECK_THROWS_WITH(parse_gust_spectrum("kaimal", "<command line>", "--wind-spectrum"), Catch::Contains("--wind-spectrum"));
  CurrentCondition c;
  c.speed_m_s = -1;
  CHECK_THROWS_AS(check_current(c, "sea.json", "/current/"), InputError);
}

TEST_CASE("aerodynamic admittance (Vickery): limits, the half-power point, bad names", "[environment][gust][admittance]") {
  // chi^2 = 1 / (1 + x^(4/3))^2 with x = 2 f sqrt(A) / U: 1 at f = 0, 1/4 at x = 1, x^(-8/3) far above.
  const double area = 9000.0, u = 11.6;            // lateral windage of a laden LNG carrier [m^2]
  const double f1 = u / (2.0 * std::sqrt(area));   // x = 1 [Hz]
  CHECK(admittance_squared(GustAdmittance::none, 2 * units::pi * f1, area, u) == 1.0);
  CHECK(admittance_squared(GustAdmittance::vickery, 0.0, area, u) == 1.0);
  CHECK(admittance_squared(GustAdmittance::vickery, 2 * units::pi * f1, area, u) == Approx(0.25).epsilon(kHalfPowerRoundOffRel));
  const double far = admittance_squared(GustAdmittance::vickery, 2 * units::pi * 100 * f1, area, u);
  CHECK(far == Approx(std::pow(100.0, -8.0 / 3.0)).epsilon(kFarAsymptoteRel));  // (1 + x^(4/3))^-2 -> x^(-8/3)
  double previous = 1.0;
  for (double f = 1e-4; f < 1.0; f *= 1.3) {  // decreasing in frequency, increasing in speed
    const double c = admittance_squared(GustAdmittance::vickery, 2 * units::pi * f, area, u);
    CHECK(c < previous);
    CHECK(admittance_squared(GustAdmittance::vickery, 2 * units::pi * f, area, 2 * u) > c);
    previous = c;
  }
  // The moored ship's slow modes (periods 44-100 s): the lateral gust force keeps 62-84 % of its
  // quasi-steady spectrum, the frontal one (1,100 m^2) 96 % at 100 s: admittance is a sway and yaw
  // matter.
  const double w44 = 2 * units::pi / 44.0, w100 = 2 * units::pi / 100.0;
  CHECK(admittance_squared(GustAdmittance::vickery, w44, area, u) < 0.7);
  CHECK(admittance_squared(GustAdmittance::vickery, w100, area, u) < 0.9);
  CHECK(admittance_squared(GustAdmittance::vickery, w100, 1100.0, u) > 0.95);
  CHECK(parse_gust_admittance("vickery", "s", "o") == GustAdmittance::vickery);
  CHECK_THROWS_WITH(parse_gust_admittance("davenport", "<command line>", "--wind-admittance"),
                    Catch::Contains("--wind-admittance") && Catch::Contains("vickery"));
}
