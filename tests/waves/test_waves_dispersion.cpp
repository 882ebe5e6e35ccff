// Dispersion, group velocity, evanescent roots and shoaling against analytic limits, the relation
// itself (residuals) and finite differences.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "moorspec/waves/dispersion.hpp"

using namespace moorspec;
using namespace moorspec::waves;

namespace {
constexpr double g = units::gravity_m_s2;
constexpr double pi = units::pi;

// Tolerances, each with where it comes from.
/// Exact identities evaluated in double precision (deep-water k = omega^2/g, same-depth shoaling
/// 1): a few ulps (2.2e-16 each).
constexpr double kExactRelTol = 1e-15;
/// Relative residual of omega^2 = g k tanh(kh) at the root found: the safeguarded Newton iteration
/// stops at a step of 4 ulp (dispersion.cpp); 1e-13 leaves ~500 ulps for tanh and the products.
constexpr double kDispersionResidualRelTol = 1e-13;
/// Reciprocity K(h1 -> h2) K(h2 -> h1) = 1 and kh = 408 against deep water (tanh(408) = 1 in
/// double): round-off of two roots and a product.
constexpr double kRoundOffRelTol = 1e-14;
/// kh << 1 series kh = sqrt(nu h)(1 + nu h / 6): the next term is O((nu h)^2) = 4e-14 at nu h = 2e-7.
constexpr double kShallowSeriesRelTol = 1e-12;
/// Phase and group velocity against sqrt(g h) at nu h = 2e-7: the first correction is ~nu h / 6 of
/// kh, 3e-8; 1e-6 bounds it.
constexpr double kShallowCelerityRelTol = 1e-6;
/// Central difference of k(omega) with step 1e-5 omega: truncation O(step^2) ~ 1e-10, round-off
/// ~ 1e-16 / 1e-5 = 1e-11; 1e-8 bounds both.
constexpr double kCentralDifferenceRelTol = 1e-8;
/// Residual of m tan(m h) = -nu for the evanescent roots, relative to max(nu, 1/h): the bracketed
/// Newton iteration stops at a step of 4 ulp of n pi; the steep tan near its poles turns that into
/// residuals far above round-off of nu, held to 1e-9 for n <= 60.
constexpr double kEvanescentResidualRelTol = 1e-9;
/// Green's law is the long-wave limit: at T = 2000 s, kh = 2.9e-3 (8.5 m) and 3.9e-3 (15.5 m), and
/// c_g = sqrt(g h)(1 - (kh)^2 / 2 + ...) puts the correction to (h1/h2)^(1/4) near
/// ((kh2)^2 - (kh1)^2) / 4 ~ 2e-6, inside 1e-5.
constexpr double kGreensLawRelTol = 1e-5;
/// The large-n expansion's own O(x^5, x^3/(n pi)) remainder bounds the margin; this floor is
/// round-off of m_60 h ~ 190 (a few ulps of 190 are 1e-13); it binds at omega = 0.05 rad/s, where
/// the difference measured 0 (-s, 2026-12-25).
constexpr double kLargeNRoundOffAbs = 1e-12;
/// The textbook minimum 0.913 at kh ~ 1.19 (typed as 0.9129 and 1.19): two units of the typed last
/// digit; the depth scan (steps of 0.1 %) is far finer (measured 9.3e-5 and 0.0096 off).
constexpr double kTextbookMinimumAbs = 2e-4;
constexpr double kTextbookKhAbs = 0.02;
/// The report's K_s = 0.9 against linear theory over 13-18 s (docs/waves-and-statistics.md):
/// measured 0.0019 (13 s) and 0.0002 (18 s) off. No derivation of 0.025.
constexpr double kReportShoalingAbs = 0.025;
}  // namespace

TEST_CASE("wave number satisfies omega^2 = g k tanh(kh) for kh from 1e-4 to 1e3", "[dispersion]") {
  const double h = 10.0;
  for (double nu_h = 1e-8; nu_h < 2e3; nu_h *= 1.7) {
    const double omega = std::sqrt(nu_h * g / h);
    const double k = wavenumber_rad_m(omega, h);
    const double residual = (g * k * std::tanh(k * h) - omega * omega) / (omega * omega);
    INFO("nu h = " << nu_h << ", kh = " << k * h);
    CHECK(std::abs(residual) < kDispersionResidualRelTol);
  }
}

TEST_CASE("deep and shallow water limits", "[dispersion]") {
  SECTION("infinite depth is k = omega^2 / g exactly") {
    const double omega = 0.7;
    CHECK(wavenumber_rad_m(omega, kDeepWater) == Approx(omega * omega / g).epsilon(kExactRelTol));
    CHECK(group_velocity_m_s(omega, kDeepWater) == Approx(0.5 * g / omega).epsilon(kExactRelTol));
  }
  SECTION("kh >> 1 tends to the deep-water value") {
    const double omega = 2.0;  // k0 h = 408 at h = 1000 m
    CHECK(wavenumber_rad_m(omega, 1000.0) == Approx(omega * omega / g).epsilon(kRoundOffRelTol));
  }
  SECTION("kh << 1: kh = sqrt(nu h) (1 + nu h / 6 + O(nu h ^2))") {
    const double h = 2.0, omega = 1e-3;  // nu h = 2e-7
    const double nu_h = omega * omega / g * h;
    const double k = wavenumber_rad_m(omega, h);
    CHECK(k * h == Approx(std::sqrt(nu_h) * (1.0 + nu_h / 6.0)).epsilon(kShallowSeriesRelTol));
    CHECK(phase_velocity_m_s(omega, h) == Approx(std::sqrt(g * h)).epsilon(kShallowCelerityRelTol));
    CHECK(group_velocity_m_s(omega, h) == Approx(std::sqrt(g * h)).epsilon(kShallowCelerityRelTol));
  }
}

TEST_CASE("group velocity equals d omega / dk by central differences", "[dispersion]") {
  for (double h : {3.0, 15.5, 60.0}) {
    for (double period : {4.0, 8.0, 14.0, 25.0}) {
      const double omega = 2 * pi / period, d = 1e-5 * omega;
      const double fd = 2 * d / (wavenumber_rad_m(omega + d, h) - wavenumber_rad_m(omega - d, h));
      INFO("h = " << h << " m, T = " << period << " s");
      CHECK(group_velocity_m_s(omega, h) == Approx(fd).epsilon(kCentralDifferenceRelTol));
    }
  }
}

TEST_CASE("evanescent wave numbers: residual, brackets and large-n asymptote", "[dispersion]") {
  const double h = 17.5;
  for (double omega : {0.05, 0.4, 1.5, 6.0}) {
    const double nu = omega * omega / g;
    const auto m = evanescent_wavenumbers(omega, h, 60);
    REQUIRE(m.size() == 60);
    for (int n = 1; n <= 60; ++n) {
      const double mn = m[n - 1];
      INFO("omega = " << omega << ", n = " << n);
      CHECK(mn * h > (n - 0.5) * pi);
      CHECK(mn * h < n * pi);
      // m tan(m h) = -nu, relative to nu
      CHECK(std::abs(mn * std::tan(mn * h) + nu) < kEvanescentResidualRelTol * std::max(nu, 1.0 / h));
    }
    // Large n: m_n h = n pi - t with (n pi - t) tan t = nu h; with x = nu h / (n pi) and
    // tan t = t + t^3/3 + ..., t = x + x^2/(n pi) - x^3/3 + O(x^5, x^3/(n pi)).
    const double n = 60, x = nu * h / (n * pi);
    const double t = x + x * x / (n * pi) - x * x * x / 3.0;
    CHECK(m[59] * h == Approx(n * pi - t).margin(x * x * x * x * x + 3 * x * x * x / (n * pi) + kLargeNRoundOffAbs));
  }
  CHECK_THROWS_AS(evanescent_wavenumber_rad_m(1.0, kDeepWater, 1), ModelError);
  CHECK_THROWS_AS(evanescent_wavenumber_rad_m(1.0, 10.0, 0), ModelError);
}

TEST_CASE("invalid arguments are errors, not NaN", "[dispersion]") {
  CHECK_THROWS_AS(wavenumber_rad_m(0.0, 10.0), ModelError);
  CHECK_THROWS_AS(wavenumber_rad_m(-1.0, 10.0), ModelError);
  CHECK_THROWS_AS(wavenumber_rad_m(std::nan(""), 10.0), ModelError);
  CHECK_THROWS_AS(wavenumber_rad_m(1.0, 0.0), ModelError);
  CHECK_THROWS_AS(wavenumber_rad_m(1.0, std::nan("")), ModelError);
  CHECK_THROWS_WITH(wavenumber_rad_m(1.0, -3.0), Catch::Contains("depth_m"));
}

TEST_CASE("linear shoaling factor limits", "[dispersion][shoaling]") {
  SECTION("same depth is 1") {
    CHECK(shoaling_factor(0.5, 12.0, 12.0) == Approx(1.0).epsilon(kExactRelTol));
    CHECK(shoaling_factor(0.5, kDeepWater, kDeepWater) == Approx(1.0).epsilon(kExactRelTol));
  }
  SECTION("long waves follow Green's law (h1/h2)^(1/4)") {
    const double omega = 2 * pi / 2000.0;
    CHECK(shoaling_factor(omega, 8.5, 15.5) == Approx(std::pow(8.5 / 15.5, 0.25)).epsilon(kGreensLawRelTol));
  }
  SECTION("from deep water the minimum is 0.913 at kh ~ 1.19 (textbook value)") {
    // K_s = 1 / sqrt(tanh(kh) (1 + 2kh / sinh 2kh)) from deep water; scan depth.
    const double omega = 2 * pi / 10.0;
    double k_min = 10.0, kh_at_min = 0.0;
    for (double h = 1.0; h < 200.0; h *= 1.001) {
      const double ks = shoaling_factor(omega, kDeepWater, h);
      if (ks < k_min) {
        k_min = ks;
        kh_at_min = wavenumber_rad_m(omega, h) * h;
      }
    }
    CHECK(k_min == Approx(0.9129).margin(kTextbookMinimumAbs));
    CHECK(kh_at_min == Approx(1.19).margin(kTextbookKhAbs));
  }
  SECTION("reciprocity: K(h1 -> h2) K(h2 -> h1) = 1") {
    CHECK(shoaling_factor(0.4, 8.5, 15.5) * shoaling_factor(0.4, 15.5, 8.5) == Approx(1.0).epsilon(kRoundOffRelTol));
  }
}

TEST_CASE("report 6.4.4: linear shoaling into the channel for swell periods 13-18 s", "[dispersion][shoaling]") {
  // The report quotes K_s = 0.9 for 8.5 -> 15.5 m (low tide) and 10.5 -> 17.5 m (high tide).
  // Linear energy-flux shoaling gives K_s < 1, between Green's law and 1, decreasing with period.
  for (auto [h1, h2] : {std::pair{8.5, 15.5}, std::pair{10.5, 17.5}}) {
    double previous = 1.0;
    for (double period = 13.0; period <= 18.0; period += 1.0) {
      const double ks = shoaling_factor(2 * pi / period, h1, h2);
      std::printf("  K_s(T = %4.1f s, %4.1f -> %4.1f m) = %.4f\n", period, h1, h2, ks);
      CHECK(ks < previous);
      CHECK(ks > std::pow(h1 / h2, 0.25));
      previous = ks;
    }
  }
  // The report's 0.9 is within 0.025 of linear theory over the whole swell band (documented in
  // docs/waves-and-statistics.md): it is a rounded linear-shoaling value, slightly high.
  CHECK(shoaling_factor(2 * pi / 13.0, 8.5, 15.5) == Approx(0.9).margin(kReportShoalingAbs));
  CHECK(shoaling_factor(2 * pi / 18.0, 10.5, 17.5) == Approx(0.9).margin(kReportShoalingAbs));
}
