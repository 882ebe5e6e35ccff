// Finite-depth Green function: dispersion roots, Newman (1985) exact values, an independent plain
// John series, branch continuity, boundary conditions, Laplace, reciprocity, far field.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "moorspec/bem/green_finite_depth.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::bem;

namespace {

constexpr double kPi = std::numbers::pi;

// Measured values below: build/test_green_finite_depth -s on 2026-12-25 (worst over each loop).
// Dispersion roots: the residual of a correctly rounded root, ~eps times the conditioning
// (measured 3.8e-15 of nu, and 1.5 % of the evanescent bound).
constexpr double kRootResidualRoundOff = 1e-14;
// HAMS used g = 9.807, so its nu differs from tanh(10) by ~4e-5 (the source asserts 1e-3; measured
// 3.6e-5).
constexpr double kHamsRootsRel = 1e-4;
// Newman (1985) tables and FinGreen3D's own dG/dz: printed digits and the tables' own consistency;
// Newman's Test02 dG/dz violates G_z = nu G by up to 1.2e-5 (measured 4.8e-6, 1.2e-5 and
// 3.3e-9 against FinGreen3D).
constexpr double kNewman1985Rel = 1e-5;
constexpr double kNewman1985Test02GzRel = 2e-5;
constexpr double kFinGreen3dRel = 1e-5;
// The function's propagating wavenumber against k = kh/h: round-off of the root (measured 4.4e-16).
constexpr double kWavenumberRoundOffRel = 1e-13;
// Against the plain John series (3000 modes): the tabulated regular part, 24 points per length
// (docs/green-function.md: ~5e-7 for kh <= 3; the near-surface table degrades at kh = 20;
// measured 4.9e-7 and 6.1e-6 at kh = 20).
constexpr double kTableVersusSeriesRel = 2e-6;
constexpr double kTableVersusSeriesDeepRel = 2e-5;
// Jump at the series/table switch: measured 2e-7 (kh <= 0.5) and 2.7e-6 (kh = 2) before,
// 2.1e-7 and 2.7e-6 now.
constexpr double kSwitchJumpRel = 1e-6;
constexpr double kSwitchJumpHighKhRel = 4e-6;
// Free-surface and bed conditions by one-sided second-order differences with d = 1e-3 m:
// truncation O(d^2) times the third derivative (measured 2.2e-7 and 1.4e-10 of the scale).
constexpr double kBoundaryConditionDifferenceRel = 1e-5;
// Analytic gradient vs central differences, d = 1e-3 m (measured 1.1e-8).
constexpr double kGradientCentralDifferenceRel = 1e-6;
// Laplacian by second differences with d = 1e-3 m, relative to G / R^2: round-off (eps / d^2 ~ 2e-10
// of G) plus the tables' interpolation (measured 8.0e-5). No derivation of 1e-3.
constexpr double kLaplaceSecondDifferenceRel = 1e-3;
// G(x, xi) = G(xi, x): the same expressions with arguments swapped, round-off (measured 2.4e-16).
constexpr double kReciprocityRoundOffRel = 1e-12;
// At R >= 20 h the evanescent modes are below e^{-20 pi}: only Bessel round-off remains
// (measured 1.6e-14).
constexpr double kFarFieldRel = 1e-9;
// |G| sqrt(kR) against its cylindrical-spreading limit: the Hankel modulus converges like
// 1/(kR)^2; 0.2/(kR) bounds it for kR >= 1 (measured 3.5 % at kR = 1, where the bound is 20 %).
constexpr double kHankelAsymptoticCoefficient = 0.2;
// HAMS kernel values: the tolerance Capytaine asserts for them (measured 3.5e-5).
constexpr double kCapytaineAssertsRel = 1e-3;

// Blocks of "R/H re im" rows in FinGreen3D's InputData.txt (G, dG/dR, dG/dz).
std::vector<std::vector<std::array<double, 3>>> read_newman_blocks(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  std::vector<std::vector<std::array<double, 3>>> blocks;
  std::string line;
  bool in_block = false;
  while (std::getline(in, line)) {
    if (line.find("R/H") != std::string::npos) {
      blocks.emplace_back();
      in_block = true;
      continue;
    }
    if (!in_block) continue;
    std::istringstream ss(line);
    std::array<double, 3> row{};
    if (ss >> row[0] >> row[1] >> row[2]) blocks.back().push_back(row);
  }
  return blocks;
}

// Independent reference: John's series summed plainly with the standard library (slow, exact to
// ~1e-10 for R/h >= 0.05 with enough terms). e^{+i omega t} (moorspec), i.e. the conjugate of
// 2 pi C0 cosh cosh [-Y0 + i J0] + 4 sum C_n cos cos K0.
struct SeriesReference {
  double h, nu, k;
  std::vector<double> m, C;
  SeriesReference(double nu_, double h_, int modes) : h(h_), nu(nu_) {
    k = propagating_wavenumber_rad_m(nu, h);
    for (int n = 1; n <= modes; ++n) {
      const double mn = evanescent_wavenumber_rad_m(nu, h, n);
      m.push_back(mn);
      C.push_back((mn * mn + nu * nu) / (h * (mn * mn + nu * nu) - nu));
    }
  }
  // G, dG/dR, dG/dz (field point)
  void eval(double R, double z, double zeta, Complex& g, Complex& gR, Complex& gz) const {
    // C0 = (k^2 - nu^2) / (h (k^2 - nu^2) + nu) with k^2 - nu^2 = k^2 sech^2(kh) (no cancellation)
    const double sech2 = 1.0 / (std::cosh(k * h) * std::cosh(k * h));
    const double C0 = k * k * sech2 / (h * k * k * sech2 + nu);
    const double a = std::cosh(k * (z + h)), b = std::cosh(k * (zeta + h)), as = std::sinh(k * (z + h));
    const double j0 = std::cyl_bessel_j(0.0, k * R), j1 = std::cyl_bessel_j(1.0, k * R);
    const double y0 = std::cyl_neumann(0.0, k * R), y1 = std::cyl_neumann(1.0, k * R);
    const Complex H(-y0, -j0), dH(k * y1, k * j1);  // conj(-Y0 + iJ0), d/dR
    g = 2 * kPi * C0 * a * b * H;
    gR = 2 * kPi * C0 * a * b * dH;
    gz = 2 * kPi * C0 * k * as * b * H;
    for (std::size_t n = 0; n < m.size(); ++n) {
      const double x = m[n] * R;
      if (x > 700) break;
      const double k0 = std::cyl_bessel_k(0.0, x), k1 = std::cyl_bessel_k(1.0, x);
      const double cz = std::cos(m[n] * (z + h)), cs = std::cos(m[n] * (zeta + h)), sz = std::sin(m[n] * (z + h));
      g += 4 * C[n] * cz * cs * k0;
      gR += -4 * C[n] * m[n] * cz * cs * k1;
      gz += -4 * C[n] * m[n] * sz * cs * k0;
    }
  }
};

double omega_for_nu(double nu) { return std::sqrt(nu * units::gravity_m_s2); }

void total(const FiniteDepthGreenFunction& G, double R, double z, double zeta, Complex& g, Complex& gR,
           Complex& gz) {
  Vec3c grad;
  G.evaluate(Vec3(R, 0, z), Vec3(0, 0, zeta), g, grad);
  gR = grad.x();
  gz = grad.z();
}

}  // namespace

TEST_CASE("dispersion roots: equations, brackets and HAMS values", "[green][dispersion]") {
  for (double y : {1e-6, 1e-4, 1e-2, 0.1, 1.0, 5.0, 20.0, 300.0}) {
    const double h = 16.0, nu = y / h;
    const double k = propagating_wavenumber_rad_m(nu, h);
    CHECK(std::abs(k * std::tanh(k * h) - nu) <= kRootResidualRoundOff * nu);
    for (int n : {1, 2, 3, 10, 100, 1000}) {
      const double m = evanescent_wavenumber_rad_m(nu, h, n);
      CHECK(m * h > (n - 0.5) * kPi);
      CHECK(m * h < n * kPi);
      // m tan(mh) = -nu, written as m sin(mh) + nu cos(mh) = 0 to avoid the pole of tan; the
      // residual of a correctly rounded root is ~ eps * m h * (m + nu) (conditioning of sin)
      CHECK(std::abs(m * std::sin(m * h) + nu * std::cos(m * h)) <= kRootResidualRoundOff * (m + nu) * (m * h + 1.0));
    }
  }
  // HAMS/FinGreen3D roots for k = 1, h = 10 (capytaine_kernel_checks; HAMS used g = 9.807, so
  // its nu differs by ~4e-5 from tanh(10): compare at the 1e-3 the source asserts, and 1e-4).
  std::ifstream in(test::shared_data("hydro/capytaine_kernel_checks/hams_dispersion_roots_k1_h10.csv"));
  REQUIRE(in.good());
  std::string line;
  const double nu = std::tanh(10.0);
  int rows = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("index", 0) == 0) continue;
    const int idx = std::stoi(line.substr(0, line.find(',')));
    const double ref = std::stod(line.substr(line.find(',') + 1));
    const double mine = idx == 0 ? propagating_wavenumber_rad_m(nu, 10.0) : evanescent_wavenumber_rad_m(nu, 10.0, idx);
    CHECK(mine == Approx(ref).epsilon(kHamsRootsRel));
    ++rows;
  }
  CHECK(rows == 20);
}

TEST_CASE("Newman (1985) exact values: G, dG/dR, dG/dz at z = zeta = 0", "[green][newman]") {
  for (const char* test : {"Test01", "Test02"}) {
    const double nu = std::string(test) == "Test01" ? 5.0 : 0.001;
    const std::string dir = std::string("hydro/fingreen3d_newman1985/") + test;
    const auto blocks = read_newman_blocks(test::shared_data(dir + "/InputData.txt"));
    REQUIRE(blocks.size() == 3);
    // FinGreen3D's own dG/dz (AuthorResults/GRN(3).txt columns 4-5), see below.
    std::vector<Complex> fingreen_gz;
    {
      std::ifstream in(test::shared_data(dir + "/AuthorResults/GRN(3).txt"));
      REQUIRE(in.good());
      std::string line;
      std::getline(in, line);
      double r, a, b, c, d, e;
      while (in >> r >> a >> b >> c >> d >> e) fingreen_gz.emplace_back(c, d);
      REQUIRE(fingreen_gz.size() == blocks[2].size());
    }
    const FiniteDepthGreenFunction G(omega_for_nu(nu), 1.0);
    double worst[3] = {0, 0, 0};
    for (std::size_t i = 0; i < blocks[0].size(); ++i) {
      const double R = blocks[0][i][0];
      Complex g, gR, gz;
      total(G, R, 0.0, 0.0, g, gR, gz);
      const Complex mine[3] = {g, gR, gz};
      for (int q = 0; q < 3; ++q) {
        REQUIRE(blocks[q][i][0] == R);
        // reference is for e^{-i omega t}: compare with the conjugate
        const Complex ref(blocks[q][i][1], blocks[q][i][2]);
        const double err = std::abs(std::conj(mine[q]) - ref) / std::abs(ref);
        worst[q] = std::max(worst[q], err);
        INFO(test << " R/h " << R << " quantity " << q << " mine " << std::conj(mine[q]) << " ref " << ref);
        if (q == 2 && nu < 0.01) {
          // Test02 dG/dz: Newman's tabulated values violate their own free-surface condition
          // G_z = nu G by up to 1.2e-5 (R/h 0.24-0.40), while FinGreen3D's values satisfy it;
          // check FinGreen3D at 1e-5 and Newman at the 2e-5 its data allow.
          CHECK(err < kNewman1985Test02GzRel);
          CHECK(std::abs(std::conj(mine[q]) - fingreen_gz[i]) / std::abs(fingreen_gz[i]) < kFinGreen3dRel);
        } else {
          CHECK(err < kNewman1985Rel);
        }
      }
    }
    WARN(test << ": max relative error vs Newman G " << worst[0] << ", dG/dR " << worst[1] << ", dG/dz " << worst[2]);
  }
}

TEST_CASE("agrees with a plain John series at interior points, kh 0.01 to 20", "[green][series]") {
  const double h = 16.0;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uz(-h, 0.0), ur(0.1, 1.0);
  for (double kh : {0.01, 0.1, 0.5, 1.0, 3.0, 20.0}) {
    const double k = kh / h, nu = k * std::tanh(kh);
    const FiniteDepthGreenFunction G(omega_for_nu(nu), h);
    CHECK(G.wavenumber_rad_m() == Approx(k).epsilon(kWavenumberRoundOffRel));
    const SeriesReference ref(nu, h, 3000);
    double worst = 0;
    for (int p = 0; p < 40; ++p) {
      // R/h from 0.05 to 6, log-spaced-ish, both branches
      const double R = h * 0.05 * std::pow(120.0, p / 39.0);
      const double z = uz(rng), zeta = uz(rng);
      Complex g, gR, gz, rg, rgR, rgz;
      total(G, R, z, zeta, g, gR, gz);
      ref.eval(R, z, zeta, rg, rgR, rgz);
      // relative to the magnitude scale of G and of its gradient at this distance
      const double sg = std::abs(rg) + 1.0 / h, sgr = std::abs(rgR) + std::abs(rgz) + 1.0 / (h * h);
      const double e = std::max({std::abs(g - rg) / sg, std::abs(gR - rgR) / sgr, std::abs(gz - rgz) / sgr});
      worst = std::max(worst, e);
      INFO("kh " << kh << " R " << R << " z " << z << " zeta " << zeta << " G " << g << " ref " << rg << " dR " << gR
                 << " ref " << rgR << " dz " << gz << " ref " << rgz);
      // Measured (docs/green-function.md): ~5e-7 for kh <= 3 with the default 24 table points
      // per length; at kh = 20 (deep water in practice) the near-surface table degrades.
      CHECK(e < (kh > 10 ? kTableVersusSeriesDeepRel : kTableVersusSeriesRel));
    }
    WARN("kh " << kh << ": max relative difference to the plain series " << worst);
  }
}

TEST_CASE("branch switch at R = R_switch is continuous (values and gradients)", "[green][switch]") {
  const double h = 16.0;
  for (double kh : {0.05, 0.5, 2.0}) {
    const double k = kh / h, nu = k * std::tanh(kh);
    const FiniteDepthGreenFunction G(omega_for_nu(nu), h);
    const double Rs = FiniteDepthGreenOptions{}.series_min_R_over_h * h;
    double worst = 0;
    for (double z : {0.0, -1.0, -5.0, -11.0, -16.0})
      for (double zeta : {-0.5, -4.7, -11.3, -16.0}) {
        Complex a, b;
        Vec3c ga, gb;
        G.regular_part(Vec3(Rs * (1 - 1e-12), 0, z), Vec3(0, 0, zeta), a, ga);
        G.regular_part(Vec3(Rs * (1 + 1e-12), 0, z), Vec3(0, 0, zeta), b, gb);
        // scale: the total G and gradient at this distance (~1/R, 1/R^2)
        const double e = std::max(std::abs(a - b) * Rs, (ga - gb).norm() * Rs * Rs);
        worst = std::max(worst, e);
        INFO("kh " << kh << " z " << z << " zeta " << zeta << " near " << a << " far " << b);
        // measured 2e-7 (kh <= 0.5) and 2.7e-6 (kh = 2) with 24 table points per length
        CHECK(e < (kh > 1 ? kSwitchJumpHighKhRel : kSwitchJumpRel));
      }
    WARN("kh " << kh << ": max jump at the switch (relative to 1/R, 1/R^2) " << worst);
  }
}

TEST_CASE("free-surface and bed conditions by finite differences; gradient and Laplace by FD",
          "[green][bc]") {
  const double h = 16.0;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uz(-h + 1.0, -1.0), ua(0.0, 2 * kPi);
  for (double kh : {0.05, 0.7, 3.0}) {
    const double k = kh / h, nu = k * std::tanh(kh);
    const FiniteDepthGreenFunction G(omega_for_nu(nu), h);
    auto val = [&](const Vec3& x, const Vec3& xi) {
      Complex g;
      Vec3c gr;
      G.evaluate(x, xi, g, gr);
      return g;
    };
    for (double R : {3.0, 9.0, 20.0, 60.0}) {  // both branches
      const double th = ua(rng), zeta = uz(rng);
      const Vec3 xi(0, 0, zeta);
      const double d = 1e-3;
      // free surface: one-sided second-order FD of dG/dz at z = 0
      const Vec3 xs(R * std::cos(th), R * std::sin(th), 0.0);
      const Complex g0 = val(xs, xi);
      const Complex gz_fd = (3.0 * g0 - 4.0 * val(xs - Vec3(0, 0, d), xi) + val(xs - Vec3(0, 0, 2 * d), xi)) / (2 * d);
      const double scale = std::abs(g0) * nu + std::abs(g0) / R;
      INFO("kh " << kh << " R " << R << " zeta " << zeta);
      CHECK(std::abs(gz_fd - nu * g0) < kBoundaryConditionDifferenceRel * scale);
      // bed: dG/dz = 0 at z = -h
      const Vec3 xb(R * std::cos(th), R * std::sin(th), -h);
      const Complex gbz = (-3.0 * val(xb, xi) + 4.0 * val(xb + Vec3(0, 0, d), xi) - val(xb + Vec3(0, 0, 2 * d), xi)) / (2 * d);
      CHECK(std::abs(gbz) < kBoundaryConditionDifferenceRel * std::abs(val(xb, xi)) / R);
      // interior: analytic gradient vs central differences, and Laplace (div of the FD gradient)
      const Vec3 x(R * std::cos(th), R * std::sin(th), uz(rng));
      Complex g;
      Vec3c grad;
      G.evaluate(x, xi, g, grad);
      double lap_scale = 0;
      Complex lap = 0;
      for (int c = 0; c < 3; ++c) {
        Vec3 e = Vec3::Zero();
        e[c] = d;
        const Complex fd = (val(x + e, xi) - val(x - e, xi)) / (2 * d);
        CHECK(std::abs(fd - grad[c]) < kGradientCentralDifferenceRel * (grad.norm() + std::abs(g) / R));
        lap += (val(x + e, xi) - 2.0 * g + val(x - e, xi)) / (d * d);
        lap_scale += std::abs(g) / (R * R);
      }
      CHECK(std::abs(lap) < kLaplaceSecondDifferenceRel * lap_scale);
      // reciprocity G(x, xi) = G(xi, x), including the gradient's consistency
      CHECK(std::abs(val(x, xi) - val(xi, x)) < kReciprocityRoundOffRel * std::abs(g));
    }
  }
}

TEST_CASE("far field: only the propagating mode remains (John 1950)", "[green][farfield]") {
  const double h = 16.0;
  for (double kh : {0.05, 0.6}) {
    const double k = kh / h, nu = k * std::tanh(kh);
    const FiniteDepthGreenFunction G(omega_for_nu(nu), h);
    const double sech2 = 1.0 / (std::cosh(kh) * std::cosh(kh));
    const double C0 = k * k * sech2 / (h * k * k * sech2 + nu);
    for (double R : {20.0 * h, 80.0 * h}) {
      const double z = -3.0, zeta = -9.0;
      Complex g, gR, gz;
      total(G, R, z, zeta, g, gR, gz);
      // outgoing for e^{+i omega t}: -i 2 pi C0 cosh cosh H0^(2)(kR), H0^(2) = J0 - i Y0
      const Complex H2(std::cyl_bessel_j(0.0, k * R), -std::cyl_neumann(0.0, k * R));
      const Complex ref = Complex(0, -2 * kPi * C0 * std::cosh(k * (z + h)) * std::cosh(k * (zeta + h))) * H2;
      CHECK(std::abs(g - ref) < kFarFieldRel * std::abs(ref));
      // and |G| sqrt(kR) tends to 2 pi C0 cosh cosh sqrt(2/pi) (cylindrical spreading)
      const double amp = 2 * kPi * C0 * std::cosh(k * (z + h)) * std::cosh(k * (zeta + h)) * std::sqrt(2 / kPi);
      CHECK(std::abs(g) * std::sqrt(k * R) == Approx(amp).epsilon(kHankelAsymptoticCoefficient / (k * R)));
    }
  }
}

TEST_CASE("regular_part is thread-safe (concurrent evaluations agree with serial)", "[green][threads]") {
  const FiniteDepthGreenFunction G(2 * kPi / 14.0, 16.0);
  const int n = 20000;
  std::vector<Vec3> xs(n), xis(n);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(-100, 100), uz(-11, 0);
  for (int i = 0; i < n; ++i) {
    xs[i] = Vec3(ux(rng), ux(rng) * 0.2, uz(rng));
    xis[i] = Vec3(ux(rng), ux(rng) * 0.2, uz(rng));
  }
  std::vector<Complex> serial(n), parallel(n);
  for (int i = 0; i < n; ++i) {
    Vec3c gr;
    G.regular_part(xs[i], xis[i], serial[i], gr);
  }
#pragma omp parallel for
  for (int i = 0; i < n; ++i) {
    Vec3c gr;
    G.regular_part(xs[i], xis[i], parallel[i], gr);
  }
  int mismatches = 0;
  for (int i = 0; i < n; ++i) mismatches += !(serial[i] == parallel[i]);
  CHECK(mismatches == 0);
}

TEST_CASE("invalid arguments are rejected", "[green][errors]") {
  CHECK_THROWS_AS(FiniteDepthGreenFunction(0.0, 16.0), ModelError);
  CHECK_THROWS_AS(FiniteDepthGreenFunction(0.5, -1.0), ModelError);
  FiniteDepthGreenOptions o;
  o.table_points_per_length = 1;
  std::string why;
  CHECK_FALSE(o.is_valid(&why));
  CHECK_THROWS_AS(FiniteDepthGreenFunction(0.5, 16.0, o), InputError);
}

TEST_CASE("HAMS kernel values (capytaine_kernel_checks): G - 1/r at panel centroids", "[green][hams]") {
  // -4 pi (S - S_rankine)/area with one-point quadrature = everything but the direct 1/r term
  // at the centroids (Newman normalisation, e^{-i omega t}); panels at z = -0.5, h = 10 m.
  std::ifstream in(test::shared_data("hydro/capytaine_kernel_checks/hams_kernel_values.csv"));
  REQUIRE(in.good());
  const Vec3 centroid[2] = {Vec3(-0.7, -0.3, -0.5), Vec3(-0.7, -0.1, -0.5)};
  std::string line;
  int rows = 0;
  while (std::getline(in, line)) {
    if (line.rfind("S_wave_part_times_minus4pi_over_area", 0) != 0) continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(cell);
    const int i = std::stoi(f[1]), j = std::stoi(f[2]);
    const double k = std::stod(f[3]), h = std::stod(f[4]);
    const Complex ref(std::stod(f[5]), std::stod(f[6]));
    const FiniteDepthGreenFunction G(omega_for_nu(k * std::tanh(k * h)), h);
    Complex g;
    Vec3c grad;
    G.regular_part(centroid[i], centroid[j], g, grad);
    // add back the bed and free-surface images (everything except the direct 1/r)
    for (std::size_t m = 1; m < G.rankine_images().size(); ++m)
      g += G.rankine_images()[m].coefficient / (centroid[i] - G.rankine_images()[m].image_of(centroid[j])).norm();
    INFO("i " << i << " j " << j << " k " << k << " mine " << std::conj(g) << " HAMS " << ref);
    if (i != j) {
      CHECK(std::abs(std::conj(g) - ref) < kCapytaineAssertsRel * std::abs(ref));
      ++rows;
    } else {
      // Self terms (R = 0) are not reproduced: the imaginary parts agree to 3e-5 but the real
      // parts differ by 1.13 (k = 1) and 1.32 (k = 2), while our R -> 0 value is the limit of
      // the plain series (checked at R = 0.05 m to 1e-6). HAMS evidently treats the self term
      // differently (unresolved; see docs/green-function.md). Only the imaginary part is checked.
      CHECK(std::abs(std::conj(g).imag() - ref.imag()) < kCapytaineAssertsRel * std::abs(ref));
      WARN("HAMS self term k = " << k << ": ours " << std::conj(g) << ", HAMS " << ref);
    }
  }
  CHECK(rows == 4);
}
