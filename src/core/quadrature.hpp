// Internal: adaptive Gauss-Kronrod (7-point Gauss, 15-point Kronrod) quadrature, shared by the
// spectrum, spreading and statistics modules. Not a public header.
//
// The 15-point Kronrod extension of the 7-point Gauss rule (Kronrod 1965; nodes and weights as
// tabulated by Piessens et al., QUADPACK 1983) estimates its own error as |K15 - G7|; intervals are
// bisected until the error is below max(abs_tol, rel_tol * |I|) locally.
#pragma once

#include <array>
#include <cmath>
#include <limits>

namespace moorspec::detail {

struct GaussKronrod15 {
  static constexpr std::array<double, 8> nodes = {
      0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
      0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
      0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
      0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
  static constexpr std::array<double, 8> kronrod_weights = {
      0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
      0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
      0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
      0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
  // Gauss weights for nodes 1, 3, 5 (odd indices above) and the centre.
  static constexpr std::array<double, 4> gauss_weights = {
      0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
      0.381830050505118944950369775488975, 0.417959183673469387755102040816327};
};

/// One GK15 panel on [a, b]; returns the Kronrod estimate, `error` gets |K15 - G7|.
template <class F>
double gauss_kronrod_panel(const F& f, double a, double b, double& error) {
  const double centre = 0.5 * (a + b), half = 0.5 * (b - a);
  const double fc = f(centre);
  double kronrod = fc * GaussKronrod15::kronrod_weights[7];
  double gauss = fc * GaussKronrod15::gauss_weights[3];
  for (int i = 0; i < 7; ++i) {
    const double dx = half * GaussKronrod15::nodes[i];
    const double sum = f(centre - dx) + f(centre + dx);
    kronrod += GaussKronrod15::kronrod_weights[i] * sum;
    if (i % 2 == 1) gauss += GaussKronrod15::gauss_weights[i / 2] * sum;
  }
  error = std::abs((kronrod - gauss) * half);
  return kronrod * half;
}

template <class F>
double adaptive_gk_recursive(const F& f, double a, double b, double whole, double error,
                             double abs_tol, int depth) {
  if (error <= abs_tol || depth <= 0 || !(b - a > 8 * std::numeric_limits<double>::epsilon() *
                                                        std::max(std::abs(a), std::abs(b))))
    return whole;
  const double mid = 0.5 * (a + b);
  double e_left = 0, e_right = 0;
  const double left = gauss_kronrod_panel(f, a, mid, e_left);
  const double right = gauss_kronrod_panel(f, mid, b, e_right);
  return adaptive_gk_recursive(f, a, mid, left, e_left, 0.5 * abs_tol, depth - 1) +
         adaptive_gk_recursive(f, mid, b, right, e_right, 0.5 * abs_tol, depth - 1);
}

/// Integral of f over the finite interval [a, b] to about max(abs_tol, rel_tol |I|).
template <class F>
double integrate(const F& f, double a, double b, double rel_tol = 1e-11, double abs_tol = 0.0,
                 int max_depth = 40) {
  if (!(b > a)) return 0.0;
  double error = 0;
  const double first = gauss_kronrod_panel(f, a, b, error);
  // A first pass on 16 panels gives a realistic |I| for the relative tolerance.
  double rough = 0;
  const int panels = 16;
  for (int i = 0; i < panels; ++i) {
    double e = 0;
    rough += gauss_kronrod_panel(f, a + (b - a) * i / panels, a + (b - a) * (i + 1) / panels, e);
  }
  const double scale = std::max(std::abs(rough), std::abs(first));
  const double tol = std::max(abs_tol, rel_tol * scale);
  double total = 0;
  for (int i = 0; i < panels; ++i) {
    const double lo = a + (b - a) * i / panels, hi = a + (b - a) * (i + 1) / panels;
    double e = 0;
    const double piece = gauss_kronrod_panel(f, lo, hi, e);
    total += adaptive_gk_recursive(f, lo, hi, piece, e, tol / panels, max_depth);
  }
  return total;
}

/// Integral of f over [a, +inf), a > 0: substitution x = a / t, dx = a / t^2 dt, t in (0, 1].
/// Needs f(x) x^2 -> finite as x -> inf (true for spectra decaying at least like x^-2).
template <class F>
double integrate_to_infinity(const F& f, double a, double rel_tol = 1e-11, double abs_tol = 0.0) {
  auto g = [&](double t) {
    if (t <= 0.0) return 0.0;
    const double x = a / t;
    const double value = f(x) * a / (t * t);
    return std::isfinite(value) ? value : 0.0;
  };
  return integrate(g, 0.0, 1.0, rel_tol, abs_tol);
}

}  // namespace moorspec::detail
