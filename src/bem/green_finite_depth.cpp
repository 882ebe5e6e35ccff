// Finite-depth free-surface Green function: dispersion roots, per-frequency tables, evaluation.
//
// Notation (docs/green-function.md): R horizontal distance, z field and zeta source elevation,
// h depth, nu = omega^2/g, k k tanh kh = nu, m_n m tan mh = -nu.
//   u = z + zeta + 2h in [0, 2h],  v = z - zeta in [-h, h],
//   a_u = 2h - u = -(z + zeta) (distance below the surface image), a_v = 2h - |v| in [h, 2h].
// With 2 cosh k(z+h) cosh k(zeta+h) = cosh ku + cosh kv, every term of G is a sum of one function
// of (R, u) and the same function of (R, |v|):  G = J(R, u) + J(R, |v|), where
//   J(R, s) = pi C0 cosh(ks) [-Y0(kR) + i J0(kR)] + 2 sum_n C_n cos(m_n s) K0(m_n R)     (John 1950)
//           = 1/sqrt(R^2 + s^2) + 1/sqrt(R^2 + a^2) + Itilde(R, a),  a = 2h - s,
//   Itilde  = PV int_0^inf [(B - 1) e^{-kappa a} + B e^{-kappa (4h - a)}] J0(kappa R) dkappa + i pi Res,
//   B(kappa) = (kappa + nu) / [(kappa - nu) - (kappa + nu) e^{-2 kappa h}]
// (the integral form, John 1950 / notes sec. 3, rewritten with the exponentials explicit).
// All formulas here are for e^{-i omega t} (as printed in the literature); the conjugate is
// returned at the very end, since moorspec uses e^{+i omega t}.
#include "moorspec/bem/green_finite_depth.hpp"
#include "moorspec/core/option_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "moorspec/bem/special_functions.hpp"

namespace moorspec::bem {

namespace {
constexpr double kPi = std::numbers::pi;
}

// ---------------------------------------------------------------------------------------------
// Dispersion roots

double propagating_wavenumber_rad_m(double nu_1pm, double depth_m) {
  if (!(nu_1pm > 0.0) || !(depth_m > 0.0) || !std::isfinite(nu_1pm) || !std::isfinite(depth_m))
    throw ModelError("propagating_wavenumber_rad_m: needs nu > 0 and depth > 0 (finite)");
  const double y = nu_1pm * depth_m;
  // x = kh solves f(x) = x tanh x - y = 0. Since tanh x < min(1, x): x > max(y, sqrt(y)); since
  // tanh x >= tanh(1) min(1, x): x < max(y, sqrt(y)) / tanh(1) (safe bracket).
  double lo = std::max(y, std::sqrt(y)), hi = std::max(y, std::sqrt(y)) / std::tanh(1.0) * (1.0 + 1e-12);
  double x = y / std::sqrt(std::tanh(y));  // within a few per cent everywhere
  x = std::clamp(x, lo, hi);
  for (int it = 0; it < 200; ++it) {
    const double t = std::tanh(x);
    const double f = x * t - y;
    if (f > 0) hi = x; else lo = x;
    const double df = t + x * (1.0 - t * t);
    double xn = x - f / df;
    if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);  // safeguard: bisect
    const bool done = std::abs(xn - x) <= 4e-16 * x;
    x = xn;
    if (done || hi - lo <= 4e-16 * x) break;
  }
  return x / depth_m;
}

double evanescent_wavenumber_rad_m(double nu_1pm, double depth_m, int n) {
  if (!(nu_1pm >= 0.0) || !(depth_m > 0.0) || n < 1 || !std::isfinite(nu_1pm))
    throw ModelError("evanescent_wavenumber_rad_m: needs nu >= 0, depth > 0, n >= 1");
  const double y = nu_1pm * depth_m;
  const double npi = n * kPi;
  // m h = n pi - delta with delta in (0, pi/2) and (n pi - delta) tan(delta) = y, i.e. the root of
  // phi(delta) = delta - atan(y / (n pi - delta)); phi' in [1 - 1/pi, 1]: Newton converges fast.
  double d = std::atan(y / npi);
  for (int it = 0; it < 100; ++it) {
    const double w = npi - d;
    const double phi = d - std::atan(y / w);
    const double dphi = 1.0 - y / (w * w + y * y);
    double dn = d - phi / dphi;
    dn = std::clamp(dn, 0.0, 0.5 * kPi);
    const bool done = std::abs(dn - d) <= 1e-16 * npi;
    d = dn;
    if (done) break;
  }
  return (npi - d) / depth_m;
}

bool FiniteDepthGreenOptions::is_valid(std::string* why) const {
  return OptionCheck("FiniteDepthGreenOptions", why)
      .greater("gravity_m_s2", gravity_m_s2, 0.0)
      .in_range("series_min_R_over_h", series_min_R_over_h, 0.2, 2.0)
      .in_range("table_points_per_length", table_points_per_length, 4, 128)
      .in_range("evanescent_modes", evanescent_modes, 10, 2000);
}

// ---------------------------------------------------------------------------------------------
// The singular large-wavenumber models Psi_j(R, a) = "int_0^inf e^{-kappa a} J0(kappa R) kappa^{-j}
// dkappa" (regularised: defined up to polynomials of degree < j in a, which cancel in the finite
// differences used below). With rho = sqrt(R^2 + a^2):
//   Psi_0 = 1/rho,  Psi_1 = -ln(a + rho),  Psi_2 = a ln(a + rho) - rho,
//   Psi_3 = -((2a^2 - R^2)/4) ln(a + rho) + (3/4) a rho,      d Psi_j / da = -Psi_{j-1}.
// (Lipschitz-Hankel integral int e^{-kappa a} J0 = 1/rho integrated j times in a.)
namespace {

struct Psi {
  double v[4];   // Psi_0..Psi_3
  double dR[4];  // d/dR
};

inline Psi psi_functions(double R, double a) {
  Psi p;
  const double rho = std::sqrt(R * R + a * a);
  double apr = a + rho;
  apr = std::max(apr, 1e-300);
  const double lg = std::log(apr);
  const double inv_rho = 1.0 / std::max(rho, 1e-300);
  const double q = R * inv_rho / apr;  // R / (rho (a + rho)) = d ln(a + rho) / dR
  p.v[0] = inv_rho;
  p.v[1] = -lg;
  p.v[2] = a * lg - rho;
  p.v[3] = -0.25 * (2 * a * a - R * R) * lg + 0.75 * a * rho;
  p.dR[0] = -R * inv_rho * inv_rho * inv_rho;
  p.dR[1] = -q;
  p.dR[2] = -R / apr;
  p.dR[3] = 0.5 * R * lg - 0.25 * (2 * a * a - R * R) * q + 0.75 * a * R * inv_rho;
  return p;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Tables

struct FiniteDepthGreenFunction::Tables {
  double h = 0, nu = 0, k = 0;
  double r_switch = 0;  // near table for R < r_switch, series (far tables) above
  double r_split = 0;   // far1 on [r_switch, r_split], far2 on [r_split, r_end]
  double r_end = 0;     // evanescent sum negligible beyond
  double c0e = 0;       // C0 e^{2kh} / 2: C0 cosh(ks) = c0e (e^{k(s-2h)} + e^{-k(s+2h)})
  double model_coef[4] = {0, 0, 0, 0};  // 2 nu^j, j = 1..3 (index j)
  HermiteTable2D near;                  // N(R, a) + shifted models, a in [0, 2h]
  HermiteTable2D far1, far2;            // E(R, s) = 2 sum C_n cos(m_n s) K0(m_n R), s in [0, 2h]

  // C0 cosh(ks), C0 sinh(ks) for 0 <= s <= 2h without overflow.
  double e2kh = 0;       // e^{-2kh}
  void cosh_sinh(double s, double& c, double& sn) const {
    // one exponential: e^{k(s-2h)} = E e^{-2kh}, e^{-k(s+2h)} = e^{-2kh}/E with E = e^{ks}
    // (ks <= 2kh <= 600: no overflow)
    const double E = std::exp(k * s);
    const double e1 = E * e2kh, e2 = e2kh / E;
    c = c0e * (e1 + e2);
    sn = c0e * (e1 - e2);
  }

  // Re Itilde(R, a) (e^{-i omega t} real part = PV) and its R and a derivatives.
  void near_part(double R, double a, double& f, double& fR, double& fa) const {
    near.evaluate(R, a, f, fR, fa);
    const Psi p = psi_functions(R, a);
    for (int j = 1; j <= 3; ++j) {
      f += model_coef[j] * p.v[j];
      fR += model_coef[j] * p.dR[j];
      fa -= model_coef[j] * p.v[j - 1];
    }
  }

  void far_part(double R, double s, double& f, double& fR, double& fs) const {
    if (R <= r_split) far1.evaluate(R, s, f, fR, fs);
    else if (R <= r_end) far2.evaluate(R, s, f, fR, fs);
    else f = fR = fs = 0.0;
  }
};

namespace {

// Fills node (i, j) derivatives-aware values of the evanescent sum on a far table.
void fill_far_table(HermiteTable2D& t, const std::vector<double>& m, const std::vector<double>& C) {
  const int nm = static_cast<int>(m.size());
  std::vector<double> k0(nm), k1(nm), cs(static_cast<std::size_t>(t.ny()) * nm), sn(cs.size());
  for (int j = 0; j < t.ny(); ++j)
    for (int n = 0; n < nm; ++n) {
      cs[static_cast<std::size_t>(j) * nm + n] = std::cos(m[n] * t.y(j));
      sn[static_cast<std::size_t>(j) * nm + n] = std::sin(m[n] * t.y(j));
    }
  for (int i = 0; i < t.nx(); ++i) {
    const double R = t.x(i);
    int used = 0;
    for (int n = 0; n < nm; ++n) {
      const double x = m[n] * R;
      if (x > 60.0) break;  // K0(60) ~ 1e-27: negligible against 1/R
      k0[n] = std::cyl_bessel_k(0.0, x);
      k1[n] = std::cyl_bessel_k(1.0, x);
      used = n + 1;
    }
    for (int j = 0; j < t.ny(); ++j) {
      double f = 0, fR = 0, fs = 0, fRs = 0;
      for (int n = 0; n < used; ++n) {
        const double c = cs[static_cast<std::size_t>(j) * nm + n], s = sn[static_cast<std::size_t>(j) * nm + n];
        const double a = 2.0 * C[n];
        f += a * c * k0[n];                    // E
        fR -= a * m[n] * c * k1[n];            // dK0(mR)/dR = -m K1
        fs -= a * m[n] * s * k0[n];            // d cos(ms)/ds = -m sin
        fRs += a * m[n] * m[n] * s * k1[n];
      }
      t.node(i, j) = {f, fR, fs, fRs};
    }
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------

FiniteDepthGreenFunction::FiniteDepthGreenFunction(double omega_rad_s, double depth_m,
                                                   const FiniteDepthGreenOptions& options)
    : omega_(omega_rad_s), h_(depth_m) {
  require_valid(options, "bem::FiniteDepthGreenFunction options");
  if (!(omega_rad_s > 0.0) || !std::isfinite(omega_rad_s))
    throw ModelError("FiniteDepthGreenFunction: omega must be finite and > 0 (use the limit kernels)");
  if (!(depth_m > 0.0) || !std::isfinite(depth_m))
    throw ModelError("FiniteDepthGreenFunction: depth must be finite and > 0");
  nu_ = omega_rad_s * omega_rad_s / options.gravity_m_s2;
  k_ = propagating_wavenumber_rad_m(nu_, h_);
  if (k_ * h_ > 300.0)
    throw ModelError("FiniteDepthGreenFunction: k h > 300, use the deep-water Green function");
  const double h = h_, nu = nu_, k = k_;

  images_ = {RankineImage{1.0, 1.0, 0.0}, RankineImage{1.0, -1.0, -2.0 * h}, RankineImage{1.0, -1.0, 0.0}};

  m_.resize(options.evanescent_modes);
  std::vector<double> C(m_.size());
  for (std::size_t n = 0; n < m_.size(); ++n) {
    m_[n] = evanescent_wavenumber_rad_m(nu, h, static_cast<int>(n) + 1);
    const double mm = m_[n] * m_[n] + nu * nu;
    C[n] = mm / (h * mm - nu);  // John's C_n
  }

  auto t = std::make_unique<Tables>();
  t->h = h;
  t->nu = nu;
  t->k = k;
  t->e2kh = std::exp(-2.0 * k * h);
  // C0 = (k^2 - nu^2) / (h (k^2 - nu^2) + nu), with k^2 - nu^2 = k^2 / cosh^2(kh); times e^{2kh}/2:
  // c0e = 2 k^2 / ((1 + e^{-2kh})^2 (h k^2 sech^2 kh + nu)).
  {
    const double e = std::exp(-2.0 * k * h);
    const double sech2 = 4.0 * e / ((1.0 + e) * (1.0 + e));
    t->c0e = 2.0 * k * k / ((1.0 + e) * (1.0 + e) * (h * k * k * sech2 + nu));
  }
  for (int j = 1; j <= 3; ++j) t->model_coef[j] = 2.0 * std::pow(nu, j);

  // Grid spacing: L = min(h, 1/k) resolves the depth and the wave length; capped at h/10 so that
  // very short waves (kh > 10, where the deep-water function should be used) stay affordable.
  const int ppl = options.table_points_per_length;
  const double L = std::min(h, std::max(1.0 / k, 0.1 * h));
  t->r_switch = options.series_min_R_over_h * h;

  // --- near table: N(R, a) on [0, r_switch] x [0, 2h] -------------------------------------------
  {
    const int nR = std::max(3, static_cast<int>(std::ceil(t->r_switch / (L / ppl))) + 1);
    const int na = std::max(5, static_cast<int>(std::ceil(2.0 * h / (L / ppl))) + 1);
    t->near = HermiteTable2D(0.0, t->r_switch, nR, 0.0, 2.0 * h, na);
    const double beta = 1.0 / std::max(nu, 1.0 / h);  // model regularisation length (1 - e^{-kappa beta})

    // Quadrature in kappa. [0, 2k]: mirrored panel pairs about the pole, so that the Gauss sum of
    // the odd part Res/(kappa - k) vanishes identically: the plain sum is the principal value.
    // Then panels doubling from 2k up to width 1/h, uniform to K. K: the integrand remainder
    // after the three models is ~ 2 nu^4 kappa^-4 e^{-kappa a}, so the tail is < 2 nu^4/(3K^3).
    std::vector<double> gx, gw;
    gauss_legendre(10, gx, gw);
    std::vector<double> kap, wq;
    const double wmax = 1.0 / h;
    auto add_panel = [&](double lo, double hi) {
      for (std::size_t q = 0; q < gx.size(); ++q) {
        kap.push_back(0.5 * (lo + hi) + 0.5 * (hi - lo) * gx[q]);
        wq.push_back(0.5 * (hi - lo) * gw[q]);
      }
    };
    const int npairs = std::max(2, static_cast<int>(std::ceil(k / wmax)));
    for (int p = 0; p < npairs; ++p) {
      const double d0 = k * p / npairs, d1 = k * (p + 1) / npairs;
      add_panel(k - d1, k - d0);
      add_panel(k + d0, k + d1);
    }
    const double kmax = std::max({200.0 / h, 100.0 * nu, 4.0 * k});
    double b = 2.0 * k;
    while (b < kmax) {
      const double w = std::min(wmax, b);
      add_panel(b, b + w);
      b += w;
    }
    const std::size_t nq = kap.size();
    // Sort by kappa so that each row can stop where e^{-kappa a} is negligible.
    std::vector<std::size_t> order(nq);
    for (std::size_t i = 0; i < nq; ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return kap[x] < kap[y]; });
    std::vector<double> ks(nq), ws(nq);
    for (std::size_t i = 0; i < nq; ++i) {
      ks[i] = kap[order[i]];
      ws[i] = wq[order[i]];
    }
    // kappa-only factors: B - 1 - model, B.
    std::vector<double> bm(nq), bb(nq);
    for (std::size_t i = 0; i < nq; ++i) {
      const double x = ks[i];
      const double e = std::exp(-2.0 * x * h);
      const double den = (x - nu) - (x + nu) * e;
      const double q1 = (x * beta < 1e-8) ? beta : -std::expm1(-x * beta) / x;  // (1 - e^{-x beta})/x
      const double model = 2.0 * nu * q1 * (1.0 + nu * q1 * (1.0 + nu * q1));
      bm[i] = (2.0 * nu + (x + nu) * e) / den - model;
      bb[i] = (x + nu) / den;
    }
    // Bessel matrix J0(kappa R), -kappa J1(kappa R).
    std::vector<double> j0m(nq * nR), j1m(nq * nR);
    for (std::size_t i = 0; i < nq; ++i)
      for (int jr = 0; jr < nR; ++jr) {
        double j0, j1;
        bessel_j01(ks[i] * t->near.x(jr), j0, j1);
        j0m[i * nR + jr] = j0;
        j1m[i * nR + jr] = -ks[i] * j1;
      }
    std::vector<double> acc(4 * static_cast<std::size_t>(nR));
    for (int la = 0; la < na; ++la) {
      const double a = t->near.y(la);
      std::fill(acc.begin(), acc.end(), 0.0);
      const double kcut = (a > 0.0) ? 40.0 / a : std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < nq; ++i) {
        const double x = ks[i];
        if (x > kcut) break;
        const double ea = std::exp(-x * a), eb = std::exp(-x * (4.0 * h - a));
        const double g = ws[i] * (bm[i] * ea + bb[i] * eb);
        const double ga = ws[i] * x * (-bm[i] * ea + bb[i] * eb);
        const double* j0r = &j0m[i * nR];
        const double* j1r = &j1m[i * nR];
        for (int jr = 0; jr < nR; ++jr) {
          acc[4 * jr + 0] += g * j0r[jr];
          acc[4 * jr + 1] += g * j1r[jr];
          acc[4 * jr + 2] += ga * j0r[jr];
          acc[4 * jr + 3] += ga * j1r[jr];
        }
      }
      // Shifted (smooth) parts of the models: sum_j 2 nu^j sum_{i=1..j} C(j,i) (-1)^i Psi_j(R, a + i beta).
      for (int jr = 0; jr < nR; ++jr) {
        const double R = t->near.x(jr);
        double f = acc[4 * jr], fR = acc[4 * jr + 1], fa = acc[4 * jr + 2], fRa = acc[4 * jr + 3];
        static constexpr double binom[4][4] = {{1, 0, 0, 0}, {1, 1, 0, 0}, {1, 2, 1, 0}, {1, 3, 3, 1}};
        for (int sh = 1; sh <= 3; ++sh) {
          const Psi p = psi_functions(R, a + sh * beta);
          const double sign = (sh % 2) ? -1.0 : 1.0;
          for (int j = sh; j <= 3; ++j) {
            const double c = t->model_coef[j] * binom[j][sh] * sign;
            f += c * p.v[j];
            fR += c * p.dR[j];
            fa -= c * p.v[j - 1];
            fRa -= c * p.dR[j - 1];
          }
        }
        t->near.node(jr, la) = {f, fR, fa, fRa};
      }
    }
  }

  // --- far tables: evanescent sum E(R, s), s in [0, 2h] ------------------------------------------
  {
    const double m1 = m_.front();
    t->r_end = std::max(t->r_switch * 1.5, 30.0 / m1);  // 2 C_1 K0(m1 R) < 1e-13 / h beyond
    t->r_split = std::min(3.0 * h, 0.5 * (t->r_switch + t->r_end));
    const double d1 = h / (3.0 * ppl), d2 = h / ppl;  // steep evanescent modes near r_switch
    const int n1 = std::max(3, static_cast<int>(std::ceil((t->r_split - t->r_switch) / d1)) + 1);
    const int n2 = std::max(3, static_cast<int>(std::ceil((t->r_end - t->r_split) / d2)) + 1);
    const int ns1 = std::max(5, static_cast<int>(std::ceil(2.0 * h / d1)) + 1);
    const int ns2 = std::max(5, static_cast<int>(std::ceil(2.0 * h / d2)) + 1);
    t->far1 = HermiteTable2D(t->r_switch, t->r_split, n1, 0.0, 2.0 * h, ns1);
    t->far2 = HermiteTable2D(t->r_split, t->r_end, n2, 0.0, 2.0 * h, ns2);
    fill_far_table(t->far1, m_, C);
    fill_far_table(t->far2, m_, C);
  }
  tables_ = std::move(t);
}

FiniteDepthGreenFunction::~FiniteDepthGreenFunction() = default;
FiniteDepthGreenFunction::FiniteDepthGreenFunction(FiniteDepthGreenFunction&&) noexcept = default;
FiniteDepthGreenFunction& FiniteDepthGreenFunction::operator=(FiniteDepthGreenFunction&&) noexcept = default;

void FiniteDepthGreenFunction::regular_part(const Vec3& x, const Vec3& xi, Complex& value,
                                            Vec3c& gradient_x) const {
  const Tables& t = *tables_;
  const double h = h_;
  const double z = std::clamp(x.z(), -h, 0.0), zeta = std::clamp(xi.z(), -h, 0.0);
  const double dx = x.x() - xi.x(), dy = x.y() - xi.y();
  const double R2 = dx * dx + dy * dy, R = std::sqrt(R2);
  const double u = z + zeta + 2.0 * h, v = z - zeta, sv = std::abs(v), sgn = (v >= 0.0) ? 1.0 : -1.0;
  const double au = -(z + zeta), av = 2.0 * h - sv;

  double cu, su, cv, svh;  // C0 cosh, C0 sinh at u and |v|
  t.cosh_sinh(u, cu, su);
  t.cosh_sinh(sv, cv, svh);
  const double k = k_;

  double re, re_R, re_z, im, im_R, im_z;  // e^{-i omega t} parts
  if (R < t.r_switch) {
    double j0, j1;
    bessel_j01(k * R, j0, j1);
    double fu, fuR, fua, fv, fvR, fva;
    t.near_part(R, au, fu, fuR, fua);
    t.near_part(R, av, fv, fvR, fva);
    const double rv2 = R2 + av * av, rv = std::sqrt(rv2), irv3 = 1.0 / (rv2 * rv);
    re = 1.0 / rv + fu + fv;
    re_R = -R * irv3 + fuR + fvR;
    // da_u/dz = -1, da_v/dz = -sgn
    re_z = -fua - sgn * fva + sgn * av * irv3;
    im = kPi * (cu + cv) * j0;
    im_R = -kPi * (cu + cv) * k * j1;
    im_z = kPi * k * (su + sgn * svh) * j0;
  } else {
    const BesselJY01 b = bessel_jy01(k * R);
    double eu, euR, eus, ev, evR, evs;
    t.far_part(R, u, eu, euR, eus);
    t.far_part(R, sv, ev, evR, evs);
    const double cc = kPi * (cu + cv), ss = kPi * k * (su + sgn * svh);
    // images 1/r (direct), 1/r_bed, 1/r' (free surface)
    const double r2 = R2 + v * v, r = std::sqrt(r2), ir3 = 1.0 / (r2 * r);
    const double rb2 = R2 + u * u, rb = std::sqrt(rb2), irb3 = 1.0 / (rb2 * rb);
    const double rs2 = R2 + au * au, rs = std::sqrt(rs2), irs3 = 1.0 / (rs2 * rs);
    re = -cc * b.y0 + eu + ev - 1.0 / r - 1.0 / rb - 1.0 / rs;
    re_R = cc * k * b.y1 + euR + evR + R * (ir3 + irb3 + irs3);
    re_z = -ss * b.y0 + eus + sgn * evs + v * ir3 + u * irb3 - au * irs3;
    im = cc * b.j0;
    im_R = -cc * k * b.j1;
    im_z = ss * b.j0;
  }
  // e^{+i omega t}: conjugate.
  value = Complex(re, -im);
  const double inv_R = (R > 0.0) ? 1.0 / R : 0.0;
  const Complex dGdR(re_R, -im_R);
  gradient_x = Vec3c(dGdR * (dx * inv_R), dGdR * (dy * inv_R), Complex(re_z, -im_z));
}

void FiniteDepthGreenFunction::evaluate(const Vec3& x, const Vec3& xi, Complex& value, Vec3c& gradient_x) const {
  regular_part(x, xi, value, gradient_x);
  for (const RankineImage& im : images_) {
    const Vec3 d = x - im.image_of(xi);
    const double r2 = d.squaredNorm(), r = std::sqrt(r2);
    value += im.coefficient / r;
    const Vec3 g = -im.coefficient / (r2 * r) * d;
    gradient_x += g.cast<Complex>();
  }
}

}  // namespace moorspec::bem
