// Fast J0, J1, Y0, Y1 (see special_functions.hpp for the method and accuracy).
#include "moorspec/bem/special_functions.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace moorspec::bem {
namespace {

constexpr int kDegree = 17;              // Chebyshev degree per unit interval
constexpr int kCoefficients = kDegree + 1;
constexpr int kIntervals = 40;           // [0, 40): beyond, the Hankel expansion
constexpr int kLogIntervals = 2;         // [0, 2): Y0, Y1 with the logarithm split off
constexpr int kAsymptoticTerms = 12;
constexpr double kEulerGamma = 0.57721566490153286061;
constexpr double kTwoOverPi = 2.0 / std::numbers::pi;

// Smooth parts of Y0, Y1 near the origin (A&S 9.1.11 and 9.1.13):
//   Y0 = (2/pi) ln(x/2) J0 + Yt0,   Yt0 = (2/pi) [gamma J0 + sum_{k>=1} (-1)^{k+1} H_k (x^2/4)^k / (k!)^2]
//   Y1 = (2/pi) ln(x/2) J1 - 2/(pi x) + Yt1,
//   Yt1 = -(x / (2 pi)) sum_{k>=0} [psi(k+1) + psi(k+2)] (-x^2/4)^k / (k! (k+1)!)
// with H_k the harmonic numbers and psi(n) = -gamma + H_{n-1}. Power series, used for x <= 2.
double smooth_y0(double x, double j0) {
  const double q = 0.25 * x * x;
  double term = 1.0, sum = 0.0, harmonic = 0.0;
  for (int k = 1; k < 40; ++k) {
    term *= q / (double(k) * double(k));
    harmonic += 1.0 / k;
    const double t = ((k % 2) ? 1.0 : -1.0) * harmonic * term;
    sum += t;
    if (std::abs(t) < 1e-18) break;
  }
  return kTwoOverPi * (kEulerGamma * j0 + sum);
}

double smooth_y1(double x) {
  const double q = -0.25 * x * x;
  double term = 1.0;        // (-x^2/4)^k / (k! (k+1)!)
  double harmonic_k = 0.0;  // H_k
  double sum = 0.0;
  for (int k = 0; k < 40; ++k) {
    if (k > 0) {
      term *= q / (double(k) * double(k + 1));
      harmonic_k += 1.0 / k;
    }
    const double psi_sum = (-kEulerGamma + harmonic_k) + (-kEulerGamma + harmonic_k + 1.0 / (k + 1));
    const double t = psi_sum * term;
    sum += t;
    if (k > 2 && std::abs(t) < 1e-18) break;
  }
  return -x / (2.0 * std::numbers::pi) * sum;
}

struct ChebyshevTables {
  // coef[interval][function][m], functions J0, J1, Y0 (or Yt0), Y1 (or Yt1)
  std::array<std::array<std::array<double, kCoefficients>, 4>, kIntervals> coef{};
  std::array<double, kAsymptoticTerms> a0{}, a1{};  // Hankel a_k(nu) for nu = 0, 1

  ChebyshevTables() {
    std::array<double, kCoefficients> theta{};
    for (int k = 0; k < kCoefficients; ++k) theta[k] = std::numbers::pi * (k + 0.5) / kCoefficients;
    for (int i = 0; i < kIntervals; ++i) {
      std::array<std::array<double, kCoefficients>, 4> samples{};
      for (int k = 0; k < kCoefficients; ++k) {
        const double x = i + 0.5 * (1.0 + std::cos(theta[k]));
        const double j0 = double(std::cyl_bessel_jl(0.0L, (long double)x));
        const double j1 = double(std::cyl_bessel_jl(1.0L, (long double)x));
        samples[0][k] = j0;
        samples[1][k] = j1;
        if (i < kLogIntervals) {
          samples[2][k] = smooth_y0(x, j0);
          samples[3][k] = smooth_y1(x);
        } else {
          samples[2][k] = double(std::cyl_neumannl(0.0L, (long double)x));
          samples[3][k] = double(std::cyl_neumannl(1.0L, (long double)x));
        }
      }
      for (int f = 0; f < 4; ++f)
        for (int m = 0; m < kCoefficients; ++m) {
          double s = 0.0;
          for (int k = 0; k < kCoefficients; ++k) s += samples[f][k] * std::cos(m * theta[k]);
          coef[i][f][m] = (m == 0 ? 1.0 : 2.0) * s / kCoefficients;
        }
    }
    // a_k(nu) = prod_{j=1..k} (4 nu^2 - (2j-1)^2) / (k! 8^k)   (A&S 9.2.9-9.2.10)
    double p0 = 1.0, p1 = 1.0;
    for (int k = 0; k < kAsymptoticTerms; ++k) {
      if (k > 0) {
        const double odd2 = double(2 * k - 1) * double(2 * k - 1);
        p0 *= (0.0 - odd2) / (8.0 * k);
        p1 *= (4.0 - odd2) / (8.0 * k);
      }
      a0[k] = p0;
      a1[k] = p1;
    }
  }
};

const ChebyshevTables& tables() {
  static const ChebyshevTables t;  // thread-safe one-time initialisation (C++11 magic static)
  return t;
}

// Clenshaw summation of sum' c_m T_m(t) for the four functions of one interval at once.
inline void clenshaw4(const std::array<std::array<double, kCoefficients>, 4>& c, double t, double out[4]) {
  const double t2 = 2.0 * t;
  double b1[4] = {0, 0, 0, 0}, b2[4] = {0, 0, 0, 0};
  for (int m = kDegree; m >= 1; --m) {
    for (int f = 0; f < 4; ++f) {
      const double b0 = t2 * b1[f] - b2[f] + c[f][m];
      b2[f] = b1[f];
      b1[f] = b0;
    }
  }
  for (int f = 0; f < 4; ++f) out[f] = t * b1[f] - b2[f] + c[f][0];
}

inline void clenshaw2(const std::array<std::array<double, kCoefficients>, 4>& c, double t, double out[2]) {
  const double t2 = 2.0 * t;
  double b1[2] = {0, 0}, b2[2] = {0, 0};
  for (int m = kDegree; m >= 1; --m) {
    for (int f = 0; f < 2; ++f) {
      const double b0 = t2 * b1[f] - b2[f] + c[f][m];
      b2[f] = b1[f];
      b1[f] = b0;
    }
  }
  for (int f = 0; f < 2; ++f) out[f] = t * b1[f] - b2[f] + c[f][0];
}

// Hankel's expansion (A&S 9.2.5-9.2.10) for x >= 40: P, Q for orders 0 and 1.
inline void hankel_pq(const ChebyshevTables& tb, double x, double& p0, double& q0, double& p1, double& q1) {
  const double inv = 1.0 / x, inv2 = inv * inv;
  p0 = q0 = p1 = q1 = 0.0;
  double pw = 1.0;  // x^{-2j}
  for (int j = 0; 2 * j < kAsymptoticTerms; ++j) {
    const double sign = (j % 2) ? -1.0 : 1.0;
    p0 += sign * tb.a0[2 * j] * pw;
    p1 += sign * tb.a1[2 * j] * pw;
    if (2 * j + 1 < kAsymptoticTerms) {
      q0 += sign * tb.a0[2 * j + 1] * pw * inv;
      q1 += sign * tb.a1[2 * j + 1] * pw * inv;
    }
    pw *= inv2;
  }
}

}  // namespace

BesselJY01 bessel_jy01(double x) {
  const ChebyshevTables& tb = tables();
  BesselJY01 r;
  if (x < kIntervals) {
    const int i = static_cast<int>(x);
    double out[4];
    clenshaw4(tb.coef[i], 2.0 * (x - i) - 1.0, out);
    r.j0 = out[0];
    r.j1 = out[1];
    if (i < kLogIntervals) {
      const double lg = kTwoOverPi * std::log(0.5 * x);
      r.y0 = out[2] + lg * r.j0;
      r.y1 = out[3] + lg * r.j1 - kTwoOverPi / x;
    } else {
      r.y0 = out[2];
      r.y1 = out[3];
    }
    return r;
  }
  double p0, q0, p1, q1;
  hankel_pq(tb, x, p0, q0, p1, q1);
  const double s = std::sin(x), c = std::cos(x);
  const double amp = std::sqrt(kTwoOverPi / x) * (0.5 * std::numbers::sqrt2);
  // chi0 = x - pi/4: cos = (c + s)/sqrt2, sin = (s - c)/sqrt2
  // chi1 = x - 3pi/4: cos = (s - c)/sqrt2, sin = -(s + c)/sqrt2
  r.j0 = amp * (p0 * (c + s) - q0 * (s - c));
  r.y0 = amp * (p0 * (s - c) + q0 * (c + s));
  r.j1 = amp * (p1 * (s - c) + q1 * (s + c));
  r.y1 = amp * (-p1 * (s + c) + q1 * (s - c));
  return r;
}

void bessel_y01_smooth(double x, double& yt0, double& yt1) {
  double j0, j1;
  bessel_j01(x, j0, j1);
  yt0 = smooth_y0(x, j0);
  yt1 = smooth_y1(x);
}

void struve_h01(double x, double& h0, double& h1) {
  // H_nu(x) = sum_k (-1)^k (x/2)^{2k+nu+1} / (Gamma(k + 3/2) Gamma(k + nu + 3/2))
  const double q = 0.25 * x * x;
  double g32 = 0.5 * std::sqrt(std::numbers::pi);  // Gamma(k + 3/2) at k = 0
  double p = 0.5 * x;                               // (x/2)^{2k+1}
  h0 = h1 = 0.0;
  for (int k = 0; k < 60; ++k) {
    const double g52 = g32 * (k + 1.5);  // Gamma(k + 5/2)
    const double sign = (k % 2) ? -1.0 : 1.0;
    const double t0 = sign * p / (g32 * g32), t1 = sign * p * 0.5 * x / (g32 * g52);
    h0 += t0;
    h1 += t1;
    if (std::abs(t0) + std::abs(t1) < 1e-18) break;
    p *= q;
    g32 = g52;
  }
}

void bessel_j01(double x, double& j0, double& j1) {
  const ChebyshevTables& tb = tables();
  if (x < kIntervals) {
    const int i = static_cast<int>(x);
    double out[2];
    clenshaw2(tb.coef[i], 2.0 * (x - i) - 1.0, out);
    j0 = out[0];
    j1 = out[1];
    return;
  }
  const BesselJY01 r = bessel_jy01(x);
  j0 = r.j0;
  j1 = r.j1;
}

}  // namespace moorspec::bem

namespace moorspec::bem {

void gauss_legendre(int n, std::vector<double>& nodes, std::vector<double>& weights) {
  nodes.assign(n, 0.0);
  weights.assign(n, 0.0);
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));  // Tricomi's first guess
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = x;  // P_n(x) by the three-term recurrence
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      if (n == 1) p0 = 1.0;
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    nodes[i] = -x;
    nodes[n - 1 - i] = x;
    weights[i] = weights[n - 1 - i] = 2.0 / ((1.0 - x * x) * dp * dp);
  }
}

HermiteTable2D::HermiteTable2D(double x0, double x1, int nx, double y0, double y1, int ny)
    : x0_(x0), dx_((x1 - x0) / (nx - 1)), y0_(y0), dy_((y1 - y0) / (ny - 1)), nx_(nx), ny_(ny),
      nodes_(static_cast<std::size_t>(nx) * ny, std::array<double, 4>{0, 0, 0, 0}) {
  inv_dx_ = 1.0 / dx_;
  inv_dy_ = 1.0 / dy_;
}

void HermiteTable2D::evaluate(double x, double y, double& f, double& f_x, double& f_y) const {
  double tx = (x - x0_) * inv_dx_, ty = (y - y0_) * inv_dy_;
  tx = std::clamp(tx, 0.0, double(nx_ - 1));
  ty = std::clamp(ty, 0.0, double(ny_ - 1));
  int i = std::min(static_cast<int>(tx), nx_ - 2), j = std::min(static_cast<int>(ty), ny_ - 2);
  const double t = tx - i, s = ty - j;
  // Cubic Hermite basis: H0 = 2t^3 - 3t^2 + 1, H1 = 3t^2 - 2t^3 (values), G0 = t^3 - 2t^2 + t,
  // G1 = t^3 - t^2 (slopes, scaled by the cell size), and their t-derivatives.
  const double t2 = t * t, t3 = t2 * t, s2 = s * s, s3 = s2 * s;
  const double hx[4] = {2 * t3 - 3 * t2 + 1, 3 * t2 - 2 * t3, (t3 - 2 * t2 + t) * dx_, (t3 - t2) * dx_};
  const double dhx[4] = {(6 * t2 - 6 * t) * inv_dx_, (6 * t - 6 * t2) * inv_dx_, 3 * t2 - 4 * t + 1, 3 * t2 - 2 * t};
  const double hy[4] = {2 * s3 - 3 * s2 + 1, 3 * s2 - 2 * s3, (s3 - 2 * s2 + s) * dy_, (s3 - s2) * dy_};
  const double dhy[4] = {(6 * s2 - 6 * s) * inv_dy_, (6 * s - 6 * s2) * inv_dy_, 3 * s2 - 4 * s + 1, 3 * s2 - 2 * s};
  const std::array<double, 4>* n00 = &nodes_[static_cast<std::size_t>(i) * ny_ + j];
  const std::array<double, 4>* n10 = n00 + ny_;
  // corner (a, b) with a, b in {0, 1}: data {f, fx, fy, fxy}
  const std::array<double, 4>* c[2][2] = {{n00, n00 + 1}, {n10, n10 + 1}};
  double v = 0, vx = 0, vy = 0;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      const std::array<double, 4>& d = *c[a][b];
      // x-part weights for f/fy (value basis) and fx/fxy (slope basis)
      const double wx0 = hx[a], wx1 = hx[2 + a], dwx0 = dhx[a], dwx1 = dhx[2 + a];
      const double wy0 = hy[b], wy1 = hy[2 + b], dwy0 = dhy[b], dwy1 = dhy[2 + b];
      const double pf = d[0] * wy0 + d[2] * wy1;   // combination multiplying the value basis in x
      const double pg = d[1] * wy0 + d[3] * wy1;   // multiplying the slope basis in x
      const double qf = d[0] * dwy0 + d[2] * dwy1;
      const double qg = d[1] * dwy0 + d[3] * dwy1;
      v += wx0 * pf + wx1 * pg;
      vx += dwx0 * pf + dwx1 * pg;
      vy += wx0 * qf + wx1 * qg;
    }
  f = v;
  f_x = vx;
  f_y = vy;
}

}  // namespace moorspec::bem
