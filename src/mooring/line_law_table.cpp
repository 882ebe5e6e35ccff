#include "moorspec/mooring/line_law_table.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace moorspec {

namespace {

/// dT/dD at tension T [N/m]: the inverse of the line's total compliance sum L_i strain_i'(T).
double tension_slope(const MooringLine& line, double tension_N) {
  double compliance = 0.0;
  for (const auto& s : line.segments) compliance += s.unstretched_length_m * s.type->compliance(tension_N);
  return 1.0 / compliance;
}

/// The cubic Hermite interpolant of T on [d0, d1] with values t0, t1 and slopes s0, s1, at d.
double hermite(double d0, double d1, double t0, double t1, double s0, double s1, double d) {
  const double h = d1 - d0, u = (d - d0) / h, u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * t0 + (u3 - 2 * u2 + u) * h * s0 + (-2 * u3 + 3 * u2) * t1 + (u3 - u2) * h * s1;
}

}  // namespace

LineLawTable::LineLawTable(const MooringLine& line, double tolerance_mbl, double max_tension_mbl) : line_(line) {
  if (!(tolerance_mbl > 0.0) || !(max_tension_mbl > 0.0) || !std::isfinite(tolerance_mbl) || !std::isfinite(max_tension_mbl))
    throw std::invalid_argument("LineLawTable: tolerance_mbl and max_tension_mbl must be finite and > 0");
  if (line.segments.empty()) throw std::invalid_argument("LineLawTable: line " + std::to_string(line.id) + " has no segments");
  const double mbl = line.mbl_N(), t_max = max_tension_mbl * mbl, tolerance = tolerance_mbl * mbl;
  // Knots: 0, every segment table's tension inside (0, t_max), t_max.
  std::vector<double> knots{0.0, t_max};
  for (const auto& s : line.segments)
    for (double t : s.type->strain_of_tension.x())
      if (t > 0.0 && t < t_max) knots.push_back(t);
  std::sort(knots.begin(), knots.end());
  knots.erase(std::unique(knots.begin(), knots.end()), knots.end());
  auto node = [&](double t) { return std::array<double, 3>{line_.stretched_length(t), t, tension_slope(line_, t)}; };
  auto push = [&](const std::array<double, 3>& n) {
    distance_m_.push_back(n[0]);
    tension_N_.push_back(n[1]);
    slope_N_m_.push_back(n[2]);
  };
  // Recursive bisection of [a, b] in tension until the interpolant meets the exact inverse.
  const auto accurate = [&](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    for (double f : {0.25, 0.5, 0.75}) {
      const double t = a[1] + f * (b[1] - a[1]);
      const double d = line_.stretched_length(t);
      if (std::abs(hermite(a[0], b[0], a[1], b[1], a[2], b[2], d) - t) > tolerance) return false;
    }
    return true;
  };
  const auto refine = [&](auto&& self, const std::array<double, 3>& a, const std::array<double, 3>& b, int depth) -> void {
    if (depth >= 30 || accurate(a, b)) {
      push(b);
      return;
    }
    const std::array<double, 3> m = node(0.5 * (a[1] + b[1]));
    self(self, a, m, depth + 1);
    self(self, m, b, depth + 1);
  };
  breakpoint_count_ = line_.law_breakpoints(breakpoints_m_);
  std::array<double, 3> previous = node(0.0);
  if (!(previous[2] > 0.0) || !std::isfinite(previous[2]))
    throw std::invalid_argument("LineLawTable: line " + std::to_string(line.id) + " has no finite stiffness at zero tension");
  push(previous);
  for (std::size_t k = 1; k < knots.size(); ++k) {
    const std::array<double, 3> next = node(knots[k]);
    refine(refine, previous, next, 0);
    previous = next;
  }
}

double LineLawTable::tension(double distance_m, double* dtension_ddistance) const {
  if (distance_m <= distance_m_.front()) {  // slack: the unstretched length
    if (dtension_ddistance) *dtension_ddistance = 0.0;
    return 0.0;
  }
  if (distance_m >= distance_m_.back()) return line_.tension(distance_m, dtension_ddistance);
  const std::size_t j =
      static_cast<std::size_t>(std::upper_bound(distance_m_.begin(), distance_m_.end(), distance_m) - distance_m_.begin()) - 1;
  const double t = hermite(distance_m_[j], distance_m_[j + 1], tension_N_[j], tension_N_[j + 1], slope_N_m_[j],
                           slope_N_m_[j + 1], distance_m);
  // The stiffness at the interpolated tension, not the interpolant's derivative: see the header.
  if (dtension_ddistance) *dtension_ddistance = tension_slope(line_, t);
  return t;
}

GaussianLinearisation LineLawTable::expected_tension(double mean_distance_m, double distance_std_m) const {
  return gaussian_linearisation([this](double d, double* k) { return tension(d, k); }, mean_distance_m, distance_std_m,
                                distance_m_.front(), breakpoints_m_, breakpoint_count_);
}

bool LineLawTable::tabulates(const MooringLine& line) const {
  if (distance_m_.empty() || line.segments.size() != line_.segments.size()) return false;
  for (std::size_t s = 0; s < line.segments.size(); ++s)
    if (line.segments[s].type != line_.segments[s].type ||
        line.segments[s].unstretched_length_m != line_.segments[s].unstretched_length_m)
      return false;
  return true;
}

}  // namespace moorspec
