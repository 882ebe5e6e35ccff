// Deep-water free-surface Green function (see green_deep_water.hpp and docs/green-function.md).
//
// F(X, Y) = PV int_0^inf e^{-tY} J0(tX)/(t - 1) dt satisfies dF/dY + F = -1/rho
// (differentiate under the integral: t/(t-1) = 1 + 1/(t-1), and int e^{-tY} J0(tX) dt = 1/rho),
// so F(X, Y) = e^{-Y} [F(X, 0) - int_0^Y e^y / sqrt(X^2 + y^2) dy], with
// F(X, 0) = -(pi/2) [H0(X) + Y0(X)] (Struve, Neumann; e.g. Newman 1985 eq. for Y = 0).
#include "moorspec/bem/green_deep_water.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "moorspec/bem/special_functions.hpp"

namespace moorspec::bem {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kLn2 = std::numbers::ln2;
constexpr double kNearRho = 2.0;    // exact series below
constexpr double kTableX = 32.0;    // table box [0, 32] x [0, 24]
constexpr double kTableY = 24.0;
constexpr double kAsymRho = 32.0;   // asymptotic expansion beyond
constexpr int kTablePerUnit = 16;   // nodes per unit of X and Y

// rho < 2: F = e^{-Y} [-(pi/2) H0 - (pi/2) Yt0 + ln2 J0 - sum_n M_n / n!] with
// M_0 = ln(Y + rho), M_1 = rho - X, M_n = [Y^{n-1} rho - (n-1) X^2 M_{n-2}] / n: the moments
// int_0^Y y^n / rho dy of the ODE integral with their ln X parts removed; these cancel exactly
// against the ln X J0 of Y0 (sum_n q_n / n! = -J0 for the ln X coefficients q_n of M_n).
void near_series(double X, double Y, double& F, double& F_X) {
  const double rho = std::sqrt(X * X + Y * Y);
  double j0, j1, yt0, yt1, h0, h1;
  bessel_j01(X, j0, j1);
  bessel_y01_smooth(X, yt0, yt1);
  struve_h01(X, h0, h1);
  const double one_minus_j0_over_x = (X > 1e-4) ? (1.0 - j0) / X : 0.25 * X;
  double base = -0.5 * kPi * h0 - 0.5 * kPi * yt0 + kLn2 * j0;
  // d/dX: H0' = 2/pi - H1, Yt0' = -Yt1 + (2/pi)(1 - J0)/X, J0' = -J1
  double base_x = -1.0 + 0.5 * kPi * h1 + 0.5 * kPi * yt1 - one_minus_j0_over_x - kLn2 * j1;
  const double ypr = std::max(Y + rho, 1e-300);
  double m_prev2 = std::log(ypr), dm_prev2 = (rho > 0.0) ? X / (rho * ypr) : 0.0;  // M_0
  double m_prev1 = rho - X, dm_prev1 = (rho > 0.0) ? X / rho - 1.0 : -1.0;        // M_1
  double sum = m_prev2 + m_prev1, dsum = dm_prev2 + dm_prev1;
  double fact = 1.0, ypow = 1.0;  // n!, Y^{n-1}
  const double x_over_rho = (rho > 0.0) ? X / rho : 0.0;
  for (int n = 2; n < 80; ++n) {
    fact *= n;
    ypow *= Y;
    const double m = (ypow * rho - (n - 1) * X * X * m_prev2) / n;
    const double dm = (ypow * x_over_rho - (n - 1) * (2.0 * X * m_prev2 + X * X * dm_prev2)) / n;
    sum += m / fact;
    dsum += dm / fact;
    m_prev2 = m_prev1;
    dm_prev2 = dm_prev1;
    m_prev1 = m;
    dm_prev1 = dm;
    // odd moments vanish at Y = 0: stop only when two consecutive terms are negligible
    if (n > 4 && std::abs(m / fact) + std::abs(m_prev2 / (fact / n)) < 1e-18) break;
  }
  const double ey = std::exp(-Y);
  F = ey * (base - sum);
  F_X = ey * (base_x - dsum);
}

// rho >= 32: F ~ -pi e^{-Y} Y0(X) - sum_m m! P_m(c) / rho^{m+1}, c = Y/rho (pole + small-t
// expansion of 1/(t - 1) = -sum t^m, int t^m e^{-tY} J0(tX) dt = m! P_m(c)/rho^{m+1});
// d/dX [P_m(c)/rho^{m+1}] = -X P'_{m+1}(c) / rho^{m+3}.
void asymptotic(double X, double Y, double& F, double& F_X) {
  const double rho = std::sqrt(X * X + Y * Y), c = Y / rho, inv = 1.0 / rho;
  const BesselJY01 b = bessel_jy01(std::max(X, 1e-300));
  const double ey = std::exp(-Y);
  double s = 0.0, sx = 0.0;
  double p_prev = 1.0, p = c;          // P_0, P_1
  double dp_prev = 0.0, dp = 1.0;      // P'_0, P'_1
  double coef = inv;                   // m! / rho^{m+1}
  for (int m = 0; m < 80; ++m) {
    // here p_prev = P_m, p = P_{m+1}, dp = P'_{m+1}; |P_m| <= 1, so coef bounds the term.
    s += coef * p_prev;
    sx += coef * inv * inv * X * dp;
    if (coef < 1e-17 * std::abs(s) || m + 1.0 > rho) break;  // smallest bound reached (asymptotic)
    // advance Legendre: P_{m+2} = ((2m+3) c P_{m+1} - (m+1) P_m)/(m+2); P'_{m+2} = P'_m + (2m+3) P_{m+1}
    const double pn = ((2.0 * m + 3.0) * c * p - (m + 1.0) * p_prev) / (m + 2.0);
    const double dpn = dp_prev + (2.0 * m + 3.0) * p;
    p_prev = p;
    p = pn;
    dp_prev = dp;
    dp = dpn;
    coef *= (m + 1.0) * inv;
  }
  F = -kPi * ey * b.y0 - s;
  F_X = kPi * ey * b.y1 + sx;
}

// Universal table of F on [0, 32] x [0, 24] (used where rho >= 2), filled by quadrature of the
// defining integral with the pole handled by mirrored Gauss panels (the odd part Res/(t - 1)
// cancels exactly, leaving the principal value) and the large-t behaviour sum_{j<=3} t^{-j}
// subtracted as sum_j ((1 - e^{-t})/t)^j and added back analytically (finite differences of
// the Psi_j, as in green_finite_depth.cpp).
struct WaveTable {
  HermiteTable2D t;
  WaveTable() {
    const int nx = static_cast<int>(kTableX * kTablePerUnit) + 1, ny = static_cast<int>(kTableY * kTablePerUnit) + 1;
    t = HermiteTable2D(0.0, kTableX, nx, 0.0, kTableY, ny);
    std::vector<double> gx, gw;
    gauss_legendre(10, gx, gw);
    std::vector<double> ts, ws;
    auto add = [&](double lo, double hi) {
      for (std::size_t q = 0; q < gx.size(); ++q) {
        ts.push_back(0.5 * (lo + hi) + 0.5 * (hi - lo) * gx[q]);
        ws.push_back(0.5 * (hi - lo) * gw[q]);
      }
    };
    const double w = 0.1;  // resolves J0(tX) for X <= 32 (period 0.2) with 10 points per panel
    const int pairs = 10;
    for (int p = 0; p < pairs; ++p) {
      add(1.0 - (p + 1.0) / pairs, 1.0 - double(p) / pairs);
      add(1.0 + double(p) / pairs, 1.0 + (p + 1.0) / pairs);
    }
    for (double b = 2.0; b < 150.0; b += w) add(b, b + w);
    std::vector<std::size_t> order(ts.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ts[a] < ts[b]; });
    std::vector<double> acc(static_cast<std::size_t>(nx) * ny * 4, 0.0);
    std::vector<double> j0v(nx), j1v(nx);
    for (std::size_t oi : order) {
      const double x = ts[oi], wt = ws[oi];
      const double q1 = -std::expm1(-x) / x;
      const double kern = 1.0 / (x - 1.0) - q1 * (1.0 + q1 * (1.0 + q1));
      for (int i = 0; i < nx; ++i) {
        bessel_j01(x * t.x(i), j0v[i], j1v[i]);
        j1v[i] *= -x;
      }
      for (int j = 0; j < ny; ++j) {
        const double Y = t.y(j);
        if (x * Y > 40.0) break;
        const double e = std::exp(-x * Y);
        const double g = wt * kern * e, gy = -x * g;
        double* a = &acc[static_cast<std::size_t>(j) * nx * 4];
        for (int i = 0; i < nx; ++i) {
          a[4 * i + 0] += g * j0v[i];
          a[4 * i + 1] += g * j1v[i];
          a[4 * i + 2] += gy * j0v[i];
          a[4 * i + 3] += gy * j1v[i];
        }
      }
    }
    // Models back: sum_{j=1..3} sum_{s=0..j} C(j,s) (-1)^s Psi_j(X, Y + s).
    static constexpr double binom[4][4] = {{1, 0, 0, 0}, {1, 1, 0, 0}, {1, 2, 1, 0}, {1, 3, 3, 1}};
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double X = t.x(i), Y = t.y(j);
        const double* a = &acc[(static_cast<std::size_t>(j) * nx + i) * 4];
        double f = a[0], fx = a[1], fy = a[2], fxy = a[3];
        if (X * X + Y * Y < 0.25) {  // never used (rho < 2 is the series' domain); keep finite
          t.node(i, j) = {0, 0, 0, 0};
          continue;
        }
        for (int sh = 0; sh <= 3; ++sh) {
          const double a_ = Y + sh;
          const double rho = std::sqrt(X * X + a_ * a_), apr = a_ + rho, lg = std::log(apr);
          const double qq = X / (rho * apr);
          const double v[4] = {1.0 / rho, -lg, a_ * lg - rho, -0.25 * (2 * a_ * a_ - X * X) * lg + 0.75 * a_ * rho};
          const double dR[4] = {-X / (rho * rho * rho), -qq, -X / apr,
                                0.5 * X * lg - 0.25 * (2 * a_ * a_ - X * X) * qq + 0.75 * a_ * X / rho};
          const double sign = (sh % 2) ? -1.0 : 1.0;
          for (int jj = std::max(sh, 1); jj <= 3; ++jj) {
            const double cf = binom[jj][sh] * sign;
            f += cf * v[jj];
            fx += cf * dR[jj];
            fy -= cf * v[jj - 1];
            fxy -= cf * dR[jj - 1];
          }
        }
        t.node(i, j) = {f, fx, fy, fxy};
      }
  }
};

const WaveTable& wave_table() {
  static const WaveTable table;  // built once on first use (thread-safe static initialisation)
  return table;
}

}  // namespace

void deep_water_wave_function(double X, double Y, double& F, double& F_X, double& F_Y) {
  X = std::max(X, 0.0);
  Y = std::max(Y, 0.0);
  const double rho2 = X * X + Y * Y, rho = std::sqrt(rho2);
  if (rho < kNearRho) {
    near_series(X, Y, F, F_X);
  } else if (rho >= kAsymRho || X > kTableX || Y > kTableY) {
    asymptotic(X, Y, F, F_X);
  } else {
    double fy;
    wave_table().t.evaluate(X, Y, F, F_X, fy);
  }
  F_Y = -F - 1.0 / std::max(rho, 1e-300);  // the ODE, exact for F
}

DeepWaterGreenFunction::DeepWaterGreenFunction(double omega_rad_s, double gravity_m_s2) : omega_(omega_rad_s) {
  if (!(omega_rad_s > 0.0) || !std::isfinite(omega_rad_s))
    throw ModelError("DeepWaterGreenFunction: omega must be finite and > 0 (use the limit kernels)");
  if (!(gravity_m_s2 > 0.0)) throw ModelError("DeepWaterGreenFunction: gravity must be > 0");
  nu_ = omega_rad_s * omega_rad_s / gravity_m_s2;
  images_ = {RankineImage{1.0, 1.0, 0.0}, RankineImage{1.0, -1.0, 0.0}};
  (void)wave_table();  // build the universal table now rather than inside a parallel region
}

double DeepWaterGreenFunction::depth_m() const { return std::numeric_limits<double>::infinity(); }

void DeepWaterGreenFunction::regular_part(const Vec3& x, const Vec3& xi, Complex& value, Vec3c& gradient_x) const {
  const double nu = nu_;
  const double z = std::min(x.z(), 0.0), zeta = std::min(xi.z(), 0.0);
  const double dx = x.x() - xi.x(), dy = x.y() - xi.y();
  const double R = std::sqrt(dx * dx + dy * dy);
  const double X = nu * R, Y = -nu * (z + zeta);
  double F, FX, FY;
  deep_water_wave_function(X, Y, F, FX, FY);
  double j0, j1;
  bessel_j01(X, j0, j1);
  const double ey = std::exp(-Y);
  // W = 2 nu [F - i pi e^{-Y} J0(X)]  (e^{+i omega t})
  value = 2.0 * nu * Complex(F, -kPi * ey * j0);
  const Complex dW_dR = 2.0 * nu * nu * Complex(FX, kPi * ey * j1);
  const Complex dW_dz = -2.0 * nu * nu * Complex(FY, kPi * ey * j0);  // dY/dz = -nu
  const double inv_R = (R > 0.0) ? 1.0 / R : 0.0;
  gradient_x = Vec3c(dW_dR * (dx * inv_R), dW_dR * (dy * inv_R), dW_dz);
}

void DeepWaterGreenFunction::evaluate(const Vec3& x, const Vec3& xi, Complex& value, Vec3c& gradient_x) const {
  regular_part(x, xi, value, gradient_x);
  for (const RankineImage& im : images_) {
    const Vec3 d = x - im.image_of(xi);
    const double r2 = d.squaredNorm(), r = std::sqrt(r2);
    value += im.coefficient / r;
    gradient_x += (-im.coefficient / (r2 * r) * d).cast<Complex>();
  }
}

}  // namespace moorspec::bem
