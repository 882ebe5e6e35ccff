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
    CHECK(std::abs(k * std::tanh(k * h) - nu) <= 1e-14 * nu);
    for (int n : {1, 2, 3, 10, 100, 1000}) {
      const double m = evanescent_wavenumber_rad_m(nu, h, n);
      CHECK(m * h > (n - 0.5) * kPi);
      CHECK(m * h < n * kPi);
      // m tan(mh) = -nu, written as m sin(mh) + nu cos(mh) = 0 to avoid the pole of tan; the
      // residual of a correctly rounded root is ~ eps * m h * (m + nu) (conditioning of sin)
      CHECK(std::abs(m * std::sin(m * h) + nu * std::cos(m * h)) <= 1e-14 * (m + nu) * (m * h + 1.0));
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
    CHECK(mine == Approx(ref).epsilon(1e-4));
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
          CHECK(err < 2e-5);
          CHECK(std::abs(std::conj(mine[q]) - fingreen_gz[i]) / std::abs(fingreen_gz[i]) < 1e-5);
        } else {
          CHECK(err < 1e-5);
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
    CHECK(G.wavenumber_rad_m() == Approx(k).epsilon(1e-13));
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
      // Measured (docs/green-function.md): ~1e-7 on G and ~3e-6 on the gradient for kh <= 3
      // with the default 16 table points per length; at kh = 20 the near table degrades.
      CHECK(e < (kh > 10 ? 2e-3 : 5e-6));
    }
    WARN("kh " << kh << ": max relative difference to the plain series " << worst);
  }
}
