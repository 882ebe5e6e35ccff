// Deep-water Green function: F(X, 0) against Struve/Neumann, F(X, Y) against direct quadrature
// of its defining integral, continuity between the three evaluation methods, the free-surface
// condition and gradient by finite differences, the limits nu -> 0 and nu -> inf, and the
// finite-depth function at large kh. Also the fast Bessel functions against the standard library.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "moorspec/bem/green_deep_water.hpp"
#include "moorspec/bem/green_finite_depth.hpp"
#include "moorspec/bem/special_functions.hpp"

using namespace moorspec;
using namespace moorspec::bem;

namespace {
constexpr double kPi = std::numbers::pi;

// Measured values below: build/test_green_deep_water -s on 2026-12-25 (worst over each loop; the
// test's WARN lines print the worst of several).
// Fast Bessel J0, J1, Y0, Y1 against std long double, relative to the envelope (measured 3.8e-15).
constexpr double kFastBesselRel = 1e-14;
// F against Struve/Neumann and direct quadrature: the universal table (rho >= 2) is good to ~3e-8
// next to the series region (measured 3.0e-8).
constexpr double kWaveFunctionTableRel = 5e-8;
// F_X, F_Y against central differences with d = 1e-5 (measured 9.5e-7 in F_Y, close
// to the bound, and 1.2e-10 in F_X); no derivation of 1e-6.
constexpr double kWaveFunctionDifferenceRel = 1e-6;
// Jumps of F and F_X between the evaluation methods at rho = 2 and 32 (measured 5.3e-8 and 8.5e-7).
constexpr double kMethodJumpAbs = 1e-7;
constexpr double kMethodJumpGradientAbs = 2e-6;
// Free-surface condition by a one-sided second-order difference with d = 1e-3 m (measured 8.4e-7 of
// the scale).
constexpr double kFreeSurfaceDifferenceRel = 1e-5;
// Table gradients (bicubic, O(h^3)) good to ~1e-6 relative, against central differences
// (measured 1.0e-6).
constexpr double kTableGradientRel = 3e-6;
// nu ~ 1e-7 1/m: the regular part, of order 2 nu ln(nu r'), times r' (measured 4.1e-5). No
// derivation of 1e-4.
constexpr double kLowFrequencyRegularMax = 1e-4;
// nu ~ 160 1/m: the first correction of the asymptotic series is 2 P_1/(nu r'^2), bounded by
// 2/(nu r'^2); it must also be present (not below 0.1/(nu r'^2)): measured |w r' + 2| =
// 1.33 / (nu r').
constexpr double kHighFrequencyCorrectionMax = 2.0;
constexpr double kHighFrequencyCorrectionMin = 0.1;
// Finite depth -> deep water: the difference falls like (kh)^-3 (measured 6.2e-4, 1.0e-4, 1.3e-5 at
// kh = 10, 20, 40, i.e. 0.62-0.82 (kh)^-3), bounded by 10 (kh)^-3, and each doubling of kh must cut
// it below 0.3 of the previous (measured 0.16 and 0.13). No derivation of 10 or 0.3.
constexpr double kDeepLimitCoefficient = 10.0;
constexpr double kDeepLimitFallPerDoublingMax = 0.3;

// Struve H0 from its integral (A&S 12.1.7): H0(x) = (2/pi) int_0^{pi/2} sin(x cos t) dt.
double struve_h0_integral(double x) {
  std::vector<double> g, w;
  gauss_legendre(200, g, w);
  double s = 0;
  for (std::size_t i = 0; i < g.size(); ++i) s += w[i] * std::sin(x * std::cos(0.25 * kPi * (g[i] + 1)));
  return 2.0 / kPi * 0.25 * kPi * s;
}

// PV int_0^inf e^{-tY} J0(tX)/(t-1) dt = int_0^2 [f(t) - f(1)]/(t-1) dt + int_2^T f/(t-1) dt
// (the PV of 1/(t-1) over [0, 2] is zero); composite Gauss with std::cyl_bessel_j; Y >= 0.3.
double direct_F(double X, double Y) {
  std::vector<double> g, w;
  gauss_legendre(20, g, w);
  auto f = [&](double t) { return std::exp(-t * Y) * std::cyl_bessel_j(0.0, t * X); };
  const double f1 = f(1.0);
  double s = 0;
  const double T = 45.0 / Y, width = 0.25;
  for (double a = 0; a < T; a += width) {
    for (std::size_t i = 0; i < g.size(); ++i) {
      const double t = a + 0.5 * width * (g[i] + 1), wt = 0.5 * width * w[i];
      s += wt * (t < 2.0 ? (f(t) - f1) / (t - 1.0) : f(t) / (t - 1.0));
    }
  }
  return s;
}
}  // namespace

TEST_CASE("fast Bessel J0 J1 Y0 Y1 against the standard library", "[green][special]") {
  double worst = 0;
  for (double x = 1e-3; x < 150; x *= 1.003) {
    const BesselJY01 b = bessel_jy01(x);
    const double env = std::min(1.0, 1.0 / std::sqrt(x));
    const long double xl = x;
    const double ref[4] = {double(std::cyl_bessel_jl(0.0L, xl)), double(std::cyl_bessel_jl(1.0L, xl)),
                           double(std::cyl_neumannl(0.0L, xl)), double(std::cyl_neumannl(1.0L, xl))};
    const double mine[4] = {b.j0, b.j1, b.y0, b.y1};
    for (int q = 0; q < 4; ++q) worst = std::max(worst, std::abs(mine[q] - ref[q]) / std::max(env, std::abs(ref[q])));
  }
  CHECK(worst < kFastBesselRel);
  WARN("fast Bessel max relative (to envelope) difference vs std long double: " << worst);
}

TEST_CASE("F(X, 0) = -(pi/2) [H0(X) + Y0(X)] and F against direct quadrature", "[green][deep]") {
  for (double X : {0.05, 0.5, 1.0, 1.9, 2.1, 5.0, 12.0, 31.0, 33.0, 60.0}) {
    double F, FX, FY;
    deep_water_wave_function(X, 0.0, F, FX, FY);
    const double ref = -0.5 * kPi * (struve_h0_integral(X) + std::cyl_neumann(0.0, X));
    INFO("X " << X);
    // the universal table (rho >= 2) is good to ~3e-8 next to the series region, better beyond
    CHECK(std::abs(F - ref) < kWaveFunctionTableRel * std::max(1.0, std::abs(ref)));
  }
  for (double X : {0.0, 0.4, 1.5, 3.0, 8.0, 20.0})
    for (double Y : {0.3, 1.0, 2.5, 6.0}) {
      double F, FX, FY;
      deep_water_wave_function(X, Y, F, FX, FY);
      const double ref = direct_F(X, Y);
      INFO("X " << X << " Y " << Y << " F " << F << " ref " << ref);
      CHECK(std::abs(F - ref) < kWaveFunctionTableRel * std::max(1.0, std::abs(ref)));
      // derivatives against central differences of F
      const double d = 1e-5;
      double a, b, ax, ay, bx, by;
      deep_water_wave_function(X + d, Y, a, ax, ay);
      deep_water_wave_function(std::max(X - d, 0.0), Y, b, bx, by);
      if (X > d) CHECK(std::abs((a - b) / (2 * d) - FX) < kWaveFunctionDifferenceRel * (1.0 + std::abs(FX)));
      deep_water_wave_function(X, Y + d, a, ax, ay);
      deep_water_wave_function(X, Y - d, b, bx, by);
      CHECK(std::abs((a - b) / (2 * d) - FY) < kWaveFunctionDifferenceRel * (1.0 + std::abs(FY)));
    }
}

TEST_CASE("the three evaluation methods of F meet continuously (rho = 2 and 32)", "[green][deep]") {
  double worst = 0;
  for (double rr : {2.0, 32.0})
    for (double th = 0.0; th <= 0.5 * kPi + 1e-9; th += kPi / 16) {
      double a[3], b[3];
      const double c = std::cos(th), s = std::sin(th);
      deep_water_wave_function(rr * (1 - 1e-12) * c, rr * (1 - 1e-12) * s, a[0], a[1], a[2]);
      deep_water_wave_function(rr * (1 + 1e-12) * c, rr * (1 + 1e-12) * s, b[0], b[1], b[2]);
      for (int q = 0; q < 3; ++q) worst = std::max(worst, std::abs(a[q] - b[q]));
      INFO("rho " << rr << " theta " << th);
      CHECK(std::abs(a[0] - b[0]) < kMethodJumpAbs);
      CHECK(std::abs(a[1] - b[1]) < kMethodJumpGradientAbs);
    }
  WARN("deep water: max jump of F, F_X, F_Y between methods " << worst);
}

TEST_CASE("deep water: free-surface condition and gradient by finite differences", "[green][deep]") {
  const DeepWaterGreenFunction G(2 * kPi / 10.0);
  const double nu = G.wavenumber_rad_m();
  auto val = [&](const Vec3& x, const Vec3& xi) {
    Complex g;
    Vec3c gr;
    G.evaluate(x, xi, g, gr);
    return g;
  };
  for (double R : {2.0, 15.0, 60.0, 250.0, 900.0}) {
    const Vec3 xi(1.0, -2.0, -3.0);
    const Vec3 xs = xi + Vec3(R * 0.6, R * 0.8, 0.0);
    const Vec3 x0(xs.x(), xs.y(), 0.0);
    const double d = 1e-3;
    const Complex g0 = val(x0, xi);
    const Complex gz = (3.0 * g0 - 4.0 * val(x0 - Vec3(0, 0, d), xi) + val(x0 - Vec3(0, 0, 2 * d), xi)) / (2 * d);
    INFO("R " << R);
    CHECK(std::abs(gz - nu * g0) < kFreeSurfaceDifferenceRel * (nu * std::abs(g0) + std::abs(g0) / R));
    const Vec3 x(xs.x(), xs.y(), -5.0);
    Complex g;
    Vec3c grad;
    G.evaluate(x, xi, g, grad);
    for (int c = 0; c < 3; ++c) {
      Vec3 e = Vec3::Zero();
      e[c] = d;
      const Complex fd = (val(x + e, xi) - val(x - e, xi)) / (2 * d);
      // table gradients (bicubic, O(h^3)) are good to ~1e-6 relative
      CHECK(std::abs(fd - grad[c]) < kTableGradientRel * (grad.norm() + std::abs(g) / R));
    }
  }
}

TEST_CASE("deep water limits nu -> 0 (rigid wall: 1/r + 1/r') and nu -> inf (1/r - 1/r')", "[green][deep]") {
  const Vec3 x(10.0, 5.0, -4.0), xi(0.0, 0.0, -6.0);
  const double r_image = (x - Vec3(xi.x(), xi.y(), -xi.z())).norm();
  {
    const DeepWaterGreenFunction G(1e-3);  // nu ~ 1e-7 1/m: regular part ~ 2 nu ln(nu r')
    Complex w;
    Vec3c gw;
    G.regular_part(x, xi, w, gw);
    CHECK(std::abs(w) * r_image < kLowFrequencyRegularMax);
  }
  {
    const DeepWaterGreenFunction G(40.0);  // nu ~ 160 1/m: waves e^{-nu |z + zeta|} vanish
    Complex w;
    Vec3c gw;
    G.regular_part(x, xi, w, gw);
    // 2 nu F -> -2/r' - 2 P_1/(nu r'^2) - ... (asymptotic series), so G -> 1/r - 1/r' with a
    // first correction bounded by 2/(nu r'^2)
    CHECK(std::abs(w * r_image + 2.0) < kHighFrequencyCorrectionMax / (G.wavenumber_rad_m() * r_image));
    CHECK(std::abs(w * r_image + 2.0) > kHighFrequencyCorrectionMin / (G.wavenumber_rad_m() * r_image));
  }
}

TEST_CASE("finite depth tends to deep water as kh grows", "[green][deep][limit]") {
  const double nu = 0.1, omega = std::sqrt(nu * units::gravity_m_s2);
  const DeepWaterGreenFunction D(omega);
  double previous = 1.0;
  for (double kh : {10.0, 20.0, 40.0}) {
    const FiniteDepthGreenFunction G(omega, kh / nu);
    double worst = 0;
    for (double R : {0.5, 3.0, 10.0, 30.0, 80.0})
      for (double z : {-0.5, -3.0, -8.0}) {
        Complex a, b;
        Vec3c ga, gb;
        D.evaluate(Vec3(R, 0, z), Vec3(0, 0, -2.0), a, ga);
        G.evaluate(Vec3(R, 0, z), Vec3(0, 0, -2.0), b, gb);
        worst = std::max({worst, std::abs(a - b) / std::abs(a), (ga - gb).norm() / ga.norm()});
      }
    // the finite-depth correction is algebraic in 1/(kh) (small-kappa part of the integral),
    // measured ~ (kh)^-3: 6e-4, 1e-4, 1.5e-5
    WARN("kh " << kh << ": max relative difference finite depth vs deep water " << worst);
    CHECK(worst < kDeepLimitCoefficient / (kh * kh * kh));
    CHECK(worst < kDeepLimitFallPerDoublingMax * previous);
    previous = worst;
  }
}
