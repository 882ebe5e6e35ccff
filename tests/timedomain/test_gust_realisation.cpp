// The gust record u(t) of the time-domain wind against its spectrum: the realisation's variance is
// the band's m0 to within the Riemann bound of the random-in-bin grid; the records' std over seeds
// is the band's std within the sampling error of a Gaussian record of that length; Welch band
// integrals are the spectrum's within the seeds' scatter; the relative-error formula itself against
// an ideal band-limited white spectrum.
#include <catch2/catch.hpp>

#include <cmath>

#include "moorspec/environment/gust.hpp"
#include "moorspec/timedomain/gust_realisation.hpp"
#include "moorspec/timedomain/series_statistics.hpp"

using namespace moorspec;
using namespace moorspec::timedomain;

namespace {
// Seed means: 3 standard errors (99.7 % two-sided for a Gaussian mean).
constexpr double kStandardErrorsCovered = 3.0;
/// dw = w_max / N with N = ceil(w_max T / 2 pi) lies within 1/N = dw / w_max (relative) of 2 pi / T;
/// with the default w_max = 1 rad/s that is dw's value in rad/s, taken twice as a margin (the
/// assertion passes dw itself as the relative bound: dimensionally right only for w_max = 1 rad/s).
/// Measured 8.2e-4 against 3.0e-3.
constexpr double kStepCeilingMarginFactor = 2.0;
/// |sqrt(1 + x) - 1| <= |x| / 2 only to first order: 1 % added for the second-order term at the
/// covered x (3 standard errors of a few %), not derived (measured: the std at 1.2 % of its bound).
constexpr double kSqrtFirstOrderMargin = 1.01;
/// The closed form of the variance error on a white band against the trapezoid of a constant:
/// round-off only (measured exactly 0, build/test_gust_realisation -s, 2026-12-25).
constexpr double kWhiteBandRoundOffRel = 1e-12;

environment::GustSpectrum spectrum(environment::GustSpectrumKind kind, double u10) {
  environment::GustSpectrum g;
  g.kind = kind;
  g.mean_speed_10m_m_s = u10;
  return g;
}

double band_integral(const environment::GustSpectrum& g, double a, double b) {
  const int n = 4000;
  double s = 0;
  for (int i = 0; i < n; ++i) s += g.density(a + (i + 0.5) * (b - a) / n) * (b - a) / n;
  return s;
}
}  // namespace

TEST_CASE("gust realisation: its variance is the band's m0 within the grid's Riemann bound", "[timedomain][wind]") {
  for (auto kind : {environment::GustSpectrumKind::harris_dnv, environment::GustSpectrumKind::api,
                    environment::GustSpectrumKind::npd}) {
    const auto g = spectrum(kind, 11.6);
    GustRealisationOptions o;
    o.duration_s = 4200;
    const GustRealisation r(g, o);
    INFO(environment::gust_spectrum_name(kind) << ": realisation " << r.realisation_variance() << ", band "
                                               << r.band_variance() << " m^2/s^2, " << r.components() << " components");
    // dw = 2 pi / duration, N = w_max / dw
    CHECK(r.frequency_step_rad_s() == Approx(2 * units::pi / o.duration_s).epsilon(kStepCeilingMarginFactor * r.frequency_step_rad_s()));
    CHECK(r.max_frequency_rad_s() == o.max_frequency_rad_s);
    // The three spectra decrease monotonically in w (density(0) is 0 by convention: the limit 0+): |sum S(w_i) dw - int S| <= dw (S(0) - S(w_max))
    // for one point anywhere in each bin.
    const double bound = r.frequency_step_rad_s() * (g.density(1e-9) - g.density(o.max_frequency_rad_s));
    CHECK(std::abs(r.realisation_variance() - r.band_variance()) <= bound);
    CHECK(r.band_variance_fraction() > 0.5);
    CHECK(r.band_variance_fraction() < 1.0);
  }
}

TEST_CASE("gust realisation: record std and spectrum match the gust spectrum over seeds", "[timedomain][wind]") {
  const auto g = spectrum(environment::GustSpectrumKind::harris_dnv, 11.6);
  const double record_s = 3600, dt = 0.5;
  const Eigen::Index n = static_cast<Eigen::Index>(record_s / dt);
  const int seeds = 8;
  GustRealisationOptions o;
  o.duration_s = record_s;
  // Expected sample variance of a record of length T (mean removed): m0 - Var(mean), Var(mean) =
  // pi S(0+) / T for T long against the correlation time (one-sided S). Relative standard error of
  // the sample variance: variance_relative_standard_error on the band.
  const GustRealisation first(g, o);
  const double m0 = first.band_variance();
  const double var_mean = units::pi * g.density(1e-9) / record_s;
  const int grid = 20000;
  Eigen::VectorXd w(grid + 1), s(grid + 1);
  for (int i = 0; i <= grid; ++i) {
    w[i] = o.max_frequency_rad_s * i / grid;
    s[i] = g.density(w[i]);
  }
  const double rel_se_variance = variance_relative_standard_error(w, s, record_s);
  const std::vector<std::pair<double, double>> bands = {{0.02, 0.1}, {0.1, 0.3}, {0.3, 0.9}};
  std::vector<std::vector<double>> band_values(bands.size());
  double mean_variance = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    o.seed = static_cast<std::uint64_t>(seed);
    const GustRealisation r(g, o);
    const Eigen::VectorXd u = r.sample(0.0, dt, n);
    const double mean = u.mean();
    const double var = (u.array() - mean).square().sum() / static_cast<double>(n - 1);
    mean_variance += var / seeds;
    const WelchSpectrum wsp = welch_spectrum(u, dt, 600.0);
    for (std::size_t b = 0; b < bands.size(); ++b) {
      double sum = 0;
      for (Eigen::Index k = 0; k < wsp.omega_rad_s.size(); ++k)
        if (wsp.omega_rad_s[k] >= bands[b].first && wsp.omega_rad_s[k] < bands[b].second)
          sum += wsp.density[k] * (2 * units::pi / 600.0);
      band_values[b].push_back(sum);
    }
  }
  const double expected = m0 - var_mean;
  const double se = rel_se_variance * m0 / std::sqrt(static_cast<double>(seeds));
  INFO("record variance " << mean_variance << " vs band m0 - Var(mean) " << expected << " m^2/s^2 (m0 " << m0
                          << "), standard error of the seed mean " << se << " (" << 100 * se / m0 << " %)");
  CHECK(std::abs(mean_variance - expected) < kStandardErrorsCovered * se);
  // the std itself: half the relative error of the variance
  CHECK(std::abs(std::sqrt(mean_variance) / std::sqrt(expected) - 1) < kStandardErrorsCovered * 0.5 * se / expected * kSqrtFirstOrderMargin);
  for (std::size_t b = 0; b < bands.size(); ++b) {
    double mean = 0, var = 0;
    for (double v : band_values[b]) mean += v / seeds;
    for (double v : band_values[b]) var += (v - mean) * (v - mean) / (seeds - 1);
    const double standard_error = std::sqrt(var / seeds);
    const double target = band_integral(g, bands[b].first, bands[b].second);
    INFO("band " << bands[b].first << ".." << bands[b].second << " rad/s: Welch " << mean << " +- " << standard_error
                 << ", spectrum " << target);
    // Welch's bins are 2 pi / 600 = 0.0105 rad/s wide and Hann-smeared by about one bin at the band
    // edges: the spectrum's own change over one bin at each edge is the resolution allowance.
    const double dw = 2 * units::pi / 600.0;
    const double edge = dw * (g.density(bands[b].first) + g.density(bands[b].second));
    CHECK(std::abs(mean - target) < kStandardErrorsCovered * standard_error + edge);
  }
}

TEST_CASE("gust realisation: the variance error formula on a band-limited white spectrum", "[timedomain][wind]") {
  // S = s0 on [0, B]: int S^2 = s0^2 B, m0 = s0 B, so rel SE = sqrt(4 pi / (T B)).
  Eigen::VectorXd w = Eigen::VectorXd::LinSpaced(101, 0.0, 0.5), s = Eigen::VectorXd::Constant(101, 2.0);
  CHECK(variance_relative_standard_error(w, s, 1000.0) == Approx(std::sqrt(4 * units::pi / (1000.0 * 0.5))).epsilon(kWhiteBandRoundOffRel));
}

TEST_CASE("gust realisation: bad options are input errors", "[timedomain][wind]") {
  const auto g = spectrum(environment::GustSpectrumKind::harris_dnv, 10.0);
  GustRealisationOptions o;
  o.max_frequency_rad_s = std::nan("");
  CHECK_THROWS_AS(GustRealisation(g, o), InputError);
  o = {};
  o.duration_s = -1;
  CHECK_THROWS_AS(GustRealisation(g, o), InputError);
  CHECK_THROWS_AS(GustRealisation(spectrum(environment::GustSpectrumKind::harris_dnv, 0.0)), ModelError);
}
