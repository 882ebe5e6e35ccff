// Wave spectra: normalisation, Pierson-Moskowitz limit, period ratios (analytic for gamma = 1,
// fitted polynomials of the notes §6 otherwise), tabulated spectra in Hz and rad/s, sums.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "moorspec/waves/spectrum.hpp"

using namespace moorspec;
using namespace moorspec::waves;

namespace {
constexpr double pi = units::pi;

// Measured values below: build/test_waves_spectrum -s on 2026-12-25 (worst over each loop).
// spectral_moment: adaptive Gauss-Kronrod at 1e-12 relative (spectrum.cpp); Hs, sums and scaled
// spectra are held to 1e-9 (measured 2.6e-16). No derivation of 1e-9.
constexpr double kAdaptiveQuadratureRel = 1e-9;
// The independent Simpson m0 below: 2e5 intervals, tail factors 1 to 1e-6 (measured 5.8e-12).
constexpr double kSimpsonM0Rel = 1e-6;
// A = 1 - 0.287 ln gamma is an approximation of the normalisation, not exact (measured 1.8 % for
// 1 <= gamma <= 7). No derivation of 3 %.
constexpr double kNormalisationApproxRel = 0.03;
// gamma = 1 is Pierson-Moskowitz: the numerically normalised JONSWAP against the analytic 1
// (measured 2.2e-16) and the two densities (measured 2.9e-16). No derivation of the bounds.
constexpr double kPmNormalisationRel = 1e-10;
constexpr double kPmDensityRel = 1e-9;
// dS/dw at the peak by a central difference with d = 1e-5 rad/s: truncation d^2 times the third
// derivative and round-off eps S / d ~ 2e-11 (measured 6.9e-9 of S).
constexpr double kPeakSlopeCentralDifferenceRel = 1e-6;
// Period ratios and round trips through the spectral moments (adaptive quadrature, measured
// 5.8e-16). No derivation of 1e-9.
constexpr double kPeriodMomentRel = 1e-9;
// Tp back from the spectrum's own peak: 2 pi / omega_p, round-off only (measured 0).
constexpr double kPeakPeriodRoundOffRel = 1e-12;
// Notes §6 fits (4 coefficients): 0.5 % is what such fits claim (measured 0.20 % and 0.22 %).
constexpr double kNotesFitRel = 5e-3;
// The same table in Hz and rad/s (S_f = 2 pi S_w): round-off only (measured 0).
constexpr double kUnitConversionRoundOffRel = 1e-12;
// Piecewise-linear moment (GK15 per panel, exact for linear pieces) against the trapezoid summed
// here: summation order only (measured 1.5e-16).
constexpr double kPiecewiseLinearRoundOffRel = 1e-11;
// A sampled JONSWAP keeps its Hs to the sampling accuracy: df = 0.0025 Hz against a peak width of
// ~0.005 Hz, about 1 % (measured 0.044 %).
constexpr double kSampledHsRel = 0.01;
// The peak of a table is one of its samples: within one spacing of the 0.0025 Hz table (measured
// 0.43 of it).
constexpr double kTablePeakSpacing_Hz = 0.0025;

// Independent m0: composite Simpson on omega/omega_p in [0.2, 40] with 200000 intervals plus the
// analytic omega^-5 tail beyond (density there ~ C w^-5, exp and gamma factors are 1 to 1e-6).
double simpson_m0(const WaveSpectrum& s) {
  const double wp = s.peak_frequency_rad_s();
  const double a = 0.2 * wp, b = 40.0 * wp;
  const int n = 200000;
  const double h = (b - a) / n;
  double sum = s.density_m2s_rad(a) + s.density_m2s_rad(b);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * s.density_m2s_rad(a + i * h);
  const double tail = s.density_m2s_rad(b) * b / 4.0;  // int_b^inf C w^-5 = C b^-4 / 4
  return sum * h / 3.0 + tail;
}
}  // namespace

TEST_CASE("JONSWAP is normalised so that 4 sqrt(m0) = Hs", "[spectrum]") {
  for (double gamma : {1.0, 2.0, 3.3, 5.0, 7.0, 10.0}) {
    const JonswapSpectrum s({1.7, 11.0, gamma, 0.07, 0.09});
    INFO("gamma = " << gamma);
    CHECK(4.0 * std::sqrt(simpson_m0(s)) == Approx(1.7).epsilon(kSimpsonM0Rel));
    CHECK(significant_wave_height_m(s) == Approx(1.7).epsilon(kAdaptiveQuadratureRel));
    // The usual approximation A = 1 - 0.287 ln gamma is close, not exact, and only meant for
    // the usual range 1 <= gamma <= 7 (at gamma = 10 it is 7 % low).
    if (gamma <= 7.0) CHECK(s.normalisation() == Approx(1.0 - 0.287 * std::log(gamma)).epsilon(kNormalisationApproxRel));
  }
}

TEST_CASE("gamma = 1 is Pierson-Moskowitz, whose normalisation is 1 analytically", "[spectrum]") {
  const JonswapSpectrum j({2.0, 9.0, 1.0, 0.07, 0.09});
  CHECK(j.normalisation() == Approx(1.0).epsilon(kPmNormalisationRel));
  const auto pm = make_pierson_moskowitz(2.0, 9.0);
  for (double w = 0.2; w < 4.0; w *= 1.1) CHECK(pm->density_m2s_rad(w) == Approx(j.density_m2s_rad(w)).epsilon(kPmDensityRel));
  // The peak is at omega_p: dS/dw = 0 (central difference).
  const double wp = 2 * pi / 9.0, d = 1e-5;
  CHECK(std::abs(pm->density_m2s_rad(wp + d) - pm->density_m2s_rad(wp - d)) / (2 * d) <
        kPeakSlopeCentralDifferenceRel * pm->density_m2s_rad(wp));
}

TEST_CASE("period ratios: analytic for Pierson-Moskowitz", "[spectrum][periods]") {
  // m_n/m_0 = (1.25 wp^4)^(n/4) Gamma(1 - n/4) for S ~ w^-5 exp(-1.25 (wp/w)^4).
  const auto r = jonswap_period_ratios(1.0);
  CHECK(r.tm01_over_tp == Approx(1.0 / (std::pow(1.25, 0.25) * std::tgamma(0.75))).epsilon(kPeriodMomentRel));
  CHECK(r.tz_over_tp == Approx(1.0 / std::sqrt(std::sqrt(1.25) * std::tgamma(0.5))).epsilon(kPeriodMomentRel));
}

TEST_CASE("period ratios vs the fitted polynomials of the notes (ndspec)", "[spectrum][periods]") {
  // Notes §6: Tz/Tp = 0.6673 + 0.05037 g - 0.006230 g^2 + 0.0003341 g^3,
  //           T1/Tp = 0.7303 + 0.04936 g - 0.006556 g^2 + 0.0003610 g^3 (fits for 1 <= g <= 7).
  double worst_tz = 0, worst_t1 = 0;
  for (double gamma = 1.0; gamma <= 7.0; gamma += 0.5) {
    const auto r = jonswap_period_ratios(gamma);
    const double tz_fit = 0.6673 + 0.05037 * gamma - 0.006230 * gamma * gamma + 0.0003341 * gamma * gamma * gamma;
    const double t1_fit = 0.7303 + 0.04936 * gamma - 0.006556 * gamma * gamma + 0.0003610 * gamma * gamma * gamma;
    worst_tz = std::max(worst_tz, std::abs(r.tz_over_tp / tz_fit - 1));
    worst_t1 = std::max(worst_t1, std::abs(r.tm01_over_tp / t1_fit - 1));
    INFO("gamma = " << gamma << ": Tz/Tp = " << r.tz_over_tp << " (fit " << tz_fit << "), Tm01/Tp = "
                    << r.tm01_over_tp << " (fit " << t1_fit << ")");
    // A 4-coefficient fit: agreement to 0.5 % is what such fits claim; it does not depend on
    // our integration (which is exact to 1e-9 at gamma = 1, see above).
    CHECK(r.tz_over_tp == Approx(tz_fit).epsilon(kNotesFitRel));
    CHECK(r.tm01_over_tp == Approx(t1_fit).epsilon(kNotesFitRel));
  }
  std::printf("  worst relative deviation from the fits: Tz/Tp %.2e, Tm01/Tp %.2e\n", worst_tz, worst_t1);
  // Ratios grow with gamma (energy concentrates at the peak).
  CHECK(jonswap_period_ratios(3.3).tz_over_tp > jonswap_period_ratios(1.0).tz_over_tp);
  CHECK(jonswap_period_ratios(7.0).tm01_over_tp > jonswap_period_ratios(3.3).tm01_over_tp);
}

TEST_CASE("period conversions round-trip through the spectral moments", "[spectrum][periods]") {
  const double gamma = 3.3, tz = 7.2;
  const double tp = jonswap_tp_from_tz(tz, gamma);
  const auto p = spectral_periods(JonswapSpectrum({1.0, tp, gamma, 0.07, 0.09}));
  CHECK(p.tz_s == Approx(tz).epsilon(kPeriodMomentRel));
  CHECK(p.tp_s == Approx(tp).epsilon(kPeakPeriodRoundOffRel));
  const double tp2 = jonswap_tp_from_tm01(p.tm01_s, gamma);
  CHECK(tp2 == Approx(tp).epsilon(kPeriodMomentRel));
  CHECK(p.tz_s < p.tm01_s);
  CHECK(p.tm01_s < p.tp_s);
}

TEST_CASE("tabulated spectra in Hz and rad/s describe the same sea", "[spectrum][tabulated]") {
  const JonswapSpectrum reference({0.3, 14.0, 3.3, 0.07, 0.09});
  std::vector<double> f_hz, s_hz, w, s_w;
  for (double f = 0.02; f <= 0.4 + 1e-12; f += 0.0025) {
    const double omega = 2 * pi * f;
    f_hz.push_back(f);
    s_hz.push_back(reference.density_m2s_rad(omega) * 2 * pi);  // S_f = 2 pi S_w
    w.push_back(omega);
    s_w.push_back(reference.density_m2s_rad(omega));
  }
  const TabulatedSpectrum hz(f_hz, s_hz, FrequencyUnit::hertz, "buoy-hz");
  const TabulatedSpectrum rad(w, s_w, FrequencyUnit::rad_per_s, "buoy-rad");
  CHECK(spectral_moment(hz, 0) == Approx(spectral_moment(rad, 0)).epsilon(kUnitConversionRoundOffRel));
  CHECK(hz.density_m2s_rad(2 * pi * 0.0713) == Approx(rad.density_m2s_rad(2 * pi * 0.0713)).epsilon(kUnitConversionRoundOffRel));
  // Piecewise-linear integral = trapezoid of the samples (computed here by hand).
  double trapezoid = 0;
  for (std::size_t i = 1; i < w.size(); ++i) trapezoid += 0.5 * (s_w[i] + s_w[i - 1]) * (w[i] - w[i - 1]);
  CHECK(spectral_moment(rad, 0) == Approx(trapezoid).epsilon(kPiecewiseLinearRoundOffRel));
  // And the sampled JONSWAP keeps its Hs to the sampling accuracy (df = 0.0025 Hz, peak width
  // sigma_a wp ~ 0.005 Hz: about 1 %).
  CHECK(significant_wave_height_m(hz) == Approx(0.3).epsilon(kSampledHsRel));
  CHECK(hz.density_m2s_rad(2 * pi * 0.5) == 0.0);
  CHECK(hz.peak_frequency_rad_s() == Approx(2 * pi / 14.0).margin(2 * pi * kTablePeakSpacing_Hz));
}

TEST_CASE("bad tabulated input is a precise error", "[spectrum][tabulated]") {
  CHECK_THROWS_WITH(TabulatedSpectrum({0.1, 0.1}, {1, 1}, FrequencyUnit::hertz),
                    Catch::Contains("strictly increasing"));
  CHECK_THROWS_WITH(TabulatedSpectrum({0.1, 0.2}, {0, 0}, FrequencyUnit::hertz), Catch::Contains("no wave energy"));
  CHECK_THROWS_WITH(TabulatedSpectrum({0.1, 0.2}, {1, -1}, FrequencyUnit::hertz), Catch::Contains("density 1"));
  CHECK_THROWS_WITH(TabulatedSpectrum({0.1, 0.2, 0.3}, {1, 1}, FrequencyUnit::hertz), Catch::Contains("3 frequencies"));
  CHECK_THROWS_WITH(JonswapSpectrum({1.0, 10.0, 0.5, 0.07, 0.09}), Catch::Contains("gamma"));
  CHECK_THROWS_WITH(JonswapSpectrum({-1.0, 10.0, 3.3, 0.07, 0.09}), Catch::Contains("hs_m"));
  CHECK_THROWS_WITH(make_pierson_moskowitz(1.0, std::nan("")), Catch::Contains("tp_s"));
}

TEST_CASE("sums and scaled spectra add energy linearly", "[spectrum]") {
  const auto sea = make_jonswap({1.1, 6.3, 3.3, 0.07, 0.09});
  const auto swell = make_jonswap({0.2, 14.0, 5.0, 0.07, 0.09});
  const SpectrumSum total({sea, swell});
  CHECK(spectral_moment(total, 0) == Approx((1.1 * 1.1 + 0.2 * 0.2) / 16.0).epsilon(kAdaptiveQuadratureRel));
  CHECK(total.peak_frequency_rad_s() == Approx(2 * pi / 6.3));
  const ScaledSpectrum shoaled(swell, 0.81);
  CHECK(significant_wave_height_m(shoaled) == Approx(0.9 * 0.2).epsilon(kAdaptiveQuadratureRel));
  // A band-limited moment is below the total and the bands add up.
  const double wp = sea->peak_frequency_rad_s();
  const double low = spectral_moment(*sea, 0, 0.0, wp), high = spectral_moment(*sea, 0, wp);
  CHECK(low + high == Approx(1.1 * 1.1 / 16.0).epsilon(kAdaptiveQuadratureRel));
  CHECK(low < high);  // the omega^-5 tail holds more energy than the steep low side
}
