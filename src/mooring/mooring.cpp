#include "moorspec/mooring/mooring.hpp"
#include "moorspec/mooring/gaussian_linearisation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace moorspec {

MonotoneCurve::MonotoneCurve(std::vector<double> x, std::vector<double> y, CurveShape shape)
    : x_(std::move(x)), y_(std::move(y)) {
  const std::size_t n = x_.size();
  if (n < 2 || y_.size() != n) throw std::invalid_argument("a curve needs at least two (x, y) points of equal count");
  for (std::size_t i = 1; i < n; ++i) {
    if (!(x_[i] > x_[i - 1])) throw std::invalid_argument("curve abscissae must be strictly increasing");
    if (shape == CurveShape::non_decreasing && y_[i] < y_[i - 1])
      throw std::invalid_argument("curve ordinates must be non-decreasing");
  }
  // Fritsch-Carlson tangents (SIAM J. Numer. Anal. 17, 1980): monotone on each interval and C1;
  // zero at a local extremum of the data (d[i-1] d[i] <= 0), so a falling piece stays in its range.
  std::vector<double> d(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) d[i] = (y_[i + 1] - y_[i]) / (x_[i + 1] - x_[i]);
  m_.assign(n, 0.0);
  m_[0] = d[0];
  m_[n - 1] = d[n - 2];
  for (std::size_t i = 1; i + 1 < n; ++i) m_[i] = (d[i - 1] * d[i] <= 0) ? 0.0 : 0.5 * (d[i - 1] + d[i]);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (d[i] == 0) {
      m_[i] = m_[i + 1] = 0;
      continue;
    }
    const double a = m_[i] / d[i], b = m_[i + 1] / d[i];
    const double s = a * a + b * b;
    if (s > 9) {
      const double t = 3 / std::sqrt(s);
      m_[i] = t * a * d[i];
      m_[i + 1] = t * b * d[i];
    }
  }
}

double MonotoneCurve::value(double x) const {
  if (x >= x_.back()) return y_.back() + m_.back() * (x - x_.back());
  if (x <= x_.front()) return y_.front() + m_.front() * (x - x_.front());
  const std::size_t i = std::upper_bound(x_.begin(), x_.end(), x) - x_.begin() - 1;
  const double h = x_[i + 1] - x_[i], t = (x - x_[i]) / h;
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * y_[i] + (t3 - 2 * t2 + t) * h * m_[i] + (-2 * t3 + 3 * t2) * y_[i + 1] +
         (t3 - t2) * h * m_[i + 1];
}

double MonotoneCurve::slope(double x) const {
  if (x >= x_.back()) return m_.back();
  if (x <= x_.front()) return m_.front();
  const std::size_t i = std::upper_bound(x_.begin(), x_.end(), x) - x_.begin() - 1;
  const double h = x_[i + 1] - x_[i], t = (x - x_[i]) / h;
  const double t2 = t * t;
  return ((6 * t2 - 6 * t) * y_[i] + (3 * t2 - 4 * t + 1) * h * m_[i] + (-6 * t2 + 6 * t) * y_[i + 1] +
          (3 * t2 - 2 * t) * h * m_[i + 1]) /
         h;
}

double MonotoneCurve::inverse(double y) const {
  // Bracket, then safeguarded Newton.
  double lo = x_.front(), hi = x_.back();
  if (y <= y_.front()) return x_.front();
  while (value(hi) < y) hi = lo + 2 * (hi - lo);
  double x = 0.5 * (lo + hi);
  for (int it = 0; it < 100; ++it) {
    const double f = value(x) - y;
    if (std::abs(f) <= 1e-13 * (1 + std::abs(y))) break;
    if (f > 0) hi = x; else lo = x;
    const double s = slope(x);
    double xn = s > 0 ? x - f / s : 0.5 * (lo + hi);
    if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);
    x = xn;
  }
  return x;
}

bool MonotoneCurve::non_decreasing() const {
  for (std::size_t i = 1; i < y_.size(); ++i)
    if (y_[i] < y_[i - 1]) return false;
  return true;
}

std::vector<double> MonotoneCurve::solutions(double y) const {
  // Each interval is monotone (Fritsch-Carlson), so bisection finds its one crossing.
  std::vector<double> out;
  auto bisect = [&](double a, double b) {
    double fa = value(a) - y;
    for (int it = 0; it < 200 && b - a > 1e-14 * (1 + std::abs(b)); ++it) {
      const double c = 0.5 * (a + b), fc = value(c) - y;
      if ((fa <= 0) == (fc <= 0)) {
        a = c;
        fa = fc;
      } else {
        b = c;
      }
    }
    return 0.5 * (a + b);
  };
  for (std::size_t i = 0; i + 1 < x_.size(); ++i) {
    const double lo = std::min(y_[i], y_[i + 1]), hi = std::max(y_[i], y_[i + 1]);
    if (y == y_[i]) {
      if (out.empty() || out.back() != x_[i]) out.push_back(x_[i]);
      continue;
    }
    if (y > lo && y < hi) out.push_back(bisect(x_[i], x_[i + 1]));
  }
  if (y == y_.back()) {
    if (out.empty() || out.back() != x_.back()) out.push_back(x_.back());
  } else if (m_.back() != 0 && (y - y_.back()) / m_.back() > 0) {
    out.push_back(x_.back() + (y - y_.back()) / m_.back());  // the linear continuation
  }
  return out;
}

double LineType::strain(double tension_N) const {
  return tension_N <= 0 ? 0.0 : strain_of_tension.value(tension_N);
}

double LineType::compliance(double tension_N) const {
  return strain_of_tension.slope(std::max(tension_N, 0.0));
}

double MooringLine::unstretched_length_m() const {
  double l = 0;
  for (const auto& s : segments) l += s.unstretched_length_m;
  return l;
}

double MooringLine::stretched_length(double tension_N) const {
  double l = 0;
  for (const auto& s : segments) l += s.unstretched_length_m * (1.0 + s.type->strain(tension_N));
  return l;
}

double MooringLine::tension(double distance_m, double* dtension_ddistance) const {
  return tension_from(distance_m, 0.0, dtension_ddistance);
}

double MooringLine::tension_from(double distance_m, double tension_guess_N, double* dtension_ddistance) const {
  const double l0 = unstretched_length_m();
  if (distance_m <= l0) {
    // Slack: a straight line model carries no compression. Report a zero tangent.
    if (dtension_ddistance) *dtension_ddistance = 0.0;
    return 0.0;
  }
  // Solve stretched_length(T) = distance by Newton; stretched_length is monotone and convex-ish.
  double t = tension_guess_N;
  if (!(t > 0) || !std::isfinite(t)) {
    double compliance_total = 0;
    for (const auto& s : segments) compliance_total += s.unstretched_length_m * s.type->compliance(0.0);
    t = (distance_m - l0) / compliance_total;  // linear first guess
  }
  double lo = 0, hi = std::numeric_limits<double>::infinity();
  for (int it = 0; it < 100; ++it) {
    const double f = stretched_length(t) - distance_m;
    double c = 0;
    for (const auto& s : segments) c += s.unstretched_length_m * s.type->compliance(t);
    if (f > 0) hi = t; else lo = t;
    if (std::abs(f) < 1e-12 * distance_m) break;
    double tn = t - f / c;
    if (!(tn > lo && tn < hi)) tn = std::isfinite(hi) ? 0.5 * (lo + hi) : 2 * t + 1;
    t = tn;
  }
  if (dtension_ddistance) {
    double c = 0;
    for (const auto& s : segments) c += s.unstretched_length_m * s.type->compliance(t);
    *dtension_ddistance = 1.0 / c;
  }
  return t;
}

std::size_t MooringLine::law_breakpoints(double (&knots)[kMaxLawBreakpoints]) const {
  std::size_t n = 0;
  for (const auto& s : segments)
    for (double t : s.type->strain_of_tension.x())
      if (t > 0 && n < kMaxLawBreakpoints) knots[n++] = stretched_length(t);
  std::sort(knots, knots + n);
  return n;
}

GaussianLinearisation MooringLine::expected_tension(double mean_distance_m, double distance_std_m) const {
  // Breakpoints: the distances at which a segment's table has a knot (its tension there), where
  // the tangent stiffness has a kink in its slope.
  double knots[kMaxLawBreakpoints];
  const std::size_t n = law_breakpoints(knots);
  return gaussian_linearisation([this](double d, double* k) { return tension(d, k); }, mean_distance_m, distance_std_m,
                                unstretched_length_m(), knots, n);
}

double MooringLine::mbl_N() const {
  double m = std::numeric_limits<double>::infinity();
  for (const auto& s : segments) m = std::min(m, s.type->mbl_N);
  return m;
}

double MooringLine::working_load_limit_N(const LineSegment** governing) const {
  double wll = std::numeric_limits<double>::infinity();
  for (const auto& s : segments) {
    const double w = working_load_limit(s.type->material).fraction_of_mbl * s.type->mbl_N;
    if (w < wll) {
      wll = w;
      if (governing) *governing = &s;
    }
  }
  return wll;
}

LineSegment* MooringLine::free_segment() {
  for (auto& s : segments)
    if (s.length_from_pretension) return &s;
  return nullptr;
}

const LineSegment* MooringLine::free_segment() const {
  for (const auto& s : segments)
    if (s.length_from_pretension) return &s;
  return nullptr;
}

double Fender::reaction(double deflection_m, double* stiffness_N_m) const {
  if (deflection_m <= 0) {
    if (stiffness_N_m) *stiffness_N_m = 0.0;
    return 0.0;
  }
  if (stiffness_N_m) *stiffness_N_m = units * type->reaction_of_deflection.slope(deflection_m);
  return units * type->reaction_of_deflection.value(deflection_m);
}

}  // namespace moorspec

namespace moorspec {

GaussianLinearisation Fender::expected_reaction(double mean_deflection_m, double deflection_std_m) const {
  const std::vector<double>& knots = type->reaction_of_deflection.x();  // ascending, from 0
  return gaussian_linearisation([this](double d, double* k) { return reaction(d, k); }, mean_deflection_m,
                                deflection_std_m, 0.0, knots.data(), knots.size());
}

}  // namespace moorspec
