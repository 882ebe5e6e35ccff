#include "moorspec/waves/dispersion.hpp"

#include <cmath>
#include <sstream>

namespace moorspec::waves {

namespace {

void require_positive_frequency(double omega_rad_s, const char* where) {
  if (!(omega_rad_s > 0.0) || !std::isfinite(omega_rad_s)) {
    std::ostringstream o;
    o << where << ": omega_rad_s must be a finite number > 0 [rad/s], got " << omega_rad_s;
    throw ModelError(o.str());
  }
}

void require_depth(double depth_m, const char* where) {
  if (!(depth_m > 0.0)) {  // also rejects NaN; +inf is deep water
    std::ostringstream o;
    o << where << ": depth_m must be > 0 [m] (or waves::kDeepWater), got " << depth_m;
    throw ModelError(o.str());
  }
}

void require_gravity(double g, const char* where) {
  if (!(g > 0.0) || !std::isfinite(g)) {
    std::ostringstream o;
    o << where << ": gravity_m_s2 must be > 0 [m/s^2], got " << g;
    throw ModelError(o.str());
  }
}

// Solves y tanh(y) = nu_h (nu_h = omega^2 h / g > 0) for y = k h > 0.
// Start: Guo (2002), y0 = nu_h (1 - exp(-nu_h^(5/4)))^(-2/5), within 0.75 % for all nu_h; it has
// the right limits (sqrt(nu_h) shallow, nu_h deep). Newton then converges quadratically; the
// bracket [sqrt(nu_h)... ] keeps every iterate inside the root's bracket (bisection if a step leaves).
double solve_kh(double nu_h) {
  if (nu_h > 40.0) {
    // tanh(y) = 1 - 2 e^{-2y} + ...: one fixed-point correction is exact to double precision
    // (e^{-80} ~ 1e-35).
    return nu_h / std::tanh(nu_h);
  }
  // Bracket: y tanh y is increasing; y tanh y <= y^2 gives y >= sqrt(nu_h); tanh y <= 1 gives
  // y >= nu_h; y tanh y >= y^2 / (1 + y) ... use generous bounds and let bisection protect.
  double lo = std::max(std::sqrt(nu_h), nu_h) * (1.0 - 1e-12);
  double hi = std::sqrt(nu_h) + nu_h + 1.0;  // y tanh y >= y - 1, and >= y^2/(1+y) for small y
  double y = nu_h * std::pow(1.0 - std::exp(-std::pow(nu_h, 1.25)), -0.4);
  if (!(y > lo && y < hi)) y = 0.5 * (lo + hi);
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double t = std::tanh(y);
    const double f = y * t - nu_h;
    if (f > 0) hi = std::min(hi, y);
    else lo = std::max(lo, y);
    const double c = std::cosh(y);
    const double df = t + y / (c * c);
    double next = y - f / df;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - y) <= 4 * std::numeric_limits<double>::epsilon() * next) return next;
    y = next;
  }
  return y;
}

}  // namespace

double wavenumber_rad_m(double omega_rad_s, double depth_m, double g) {
  require_positive_frequency(omega_rad_s, "wavenumber_rad_m");
  require_depth(depth_m, "wavenumber_rad_m");
  require_gravity(g, "wavenumber_rad_m");
  const double k_deep = omega_rad_s * omega_rad_s / g;
  if (std::isinf(depth_m)) return k_deep;
  return solve_kh(k_deep * depth_m) / depth_m;
}

double wave_length_m(double period_s, double depth_m, double g) {
  if (!(period_s > 0.0) || !std::isfinite(period_s)) {
    std::ostringstream o;
    o << "wave_length_m: period_s must be a finite number > 0 [s], got " << period_s;
    throw ModelError(o.str());
  }
  return 2.0 * units::pi / wavenumber_rad_m(2.0 * units::pi / period_s, depth_m, g);
}

double phase_velocity_m_s(double omega_rad_s, double depth_m, double g) {
  return omega_rad_s / wavenumber_rad_m(omega_rad_s, depth_m, g);
}

double group_velocity_m_s(double omega_rad_s, double depth_m, double g) {
  const double k = wavenumber_rad_m(omega_rad_s, depth_m, g);
  const double c = omega_rad_s / k;
  if (std::isinf(depth_m)) return 0.5 * c;
  const double two_kh = 2.0 * k * depth_m;
  // n = 1/2 (1 + 2kh / sinh 2kh); the ratio underflows harmlessly to 0 in deep water.
  const double ratio = two_kh > 700.0 ? 0.0 : two_kh / std::sinh(two_kh);
  return 0.5 * c * (1.0 + ratio);
}

double evanescent_wavenumber_rad_m(double omega_rad_s, double depth_m, int n, double g) {
  require_positive_frequency(omega_rad_s, "evanescent_wavenumber_rad_m");
  require_depth(depth_m, "evanescent_wavenumber_rad_m");
  require_gravity(g, "evanescent_wavenumber_rad_m");
  if (std::isinf(depth_m))
    throw ModelError("evanescent_wavenumber_rad_m: deep water has no discrete evanescent modes");
  if (n < 1) throw ModelError("evanescent_wavenumber_rad_m: mode index n must be >= 1, got " +
                              std::to_string(n));
  // x = m h in ((n - 1/2) pi, n pi). Write x = n pi - t, t in (0, pi/2): x tan x = -nu h becomes
  // g(t) = (n pi - t) tan t - nu h = 0, with g' = [(n pi - t) - sin t cos t] / cos^2 t > 0:
  // one root, Newton with a bisection safeguard.
  const double nu_h = omega_rad_s * omega_rad_s / g * depth_m;
  const double npi = n * units::pi;
  double lo = 0.0, hi = 0.5 * units::pi;
  // Start: small-t expansion (n pi - t) t = nu h  ->  t ~ nu h / n pi, capped inside the bracket.
  double t = std::min(nu_h / npi, 0.5 * units::pi * 0.999);
  // For large nu_h the root crowds pi/2: start from the other end, t ~ pi/2 - (n pi - pi/2)/nu_h.
  if (nu_h > npi) t = std::max(0.5 * units::pi - (npi - 0.5 * units::pi) / nu_h, 0.5 * t);
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double s = std::sin(t), c = std::cos(t);
    const double f = (npi - t) * s / c - nu_h;
    if (f > 0) hi = t;
    else lo = t;
    const double df = ((npi - t) - s * c) / (c * c);
    double next = t - f / df;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - t) <= 4 * std::numeric_limits<double>::epsilon() * (npi)) {
      t = next;
      break;
    }
    t = next;
  }
  return (npi - t) / depth_m;
}

std::vector<double> evanescent_wavenumbers(double omega_rad_s, double depth_m, int count, double g) {
  if (count < 0) throw ModelError("evanescent_wavenumbers: count must be >= 0, got " +
                                  std::to_string(count));
  std::vector<double> roots;
  roots.reserve(static_cast<std::size_t>(count));
  for (int n = 1; n <= count; ++n) roots.push_back(evanescent_wavenumber_rad_m(omega_rad_s, depth_m, n, g));
  return roots;
}

double shoaling_factor(double omega_rad_s, double depth_from_m, double depth_to_m, double g) {
  // Energy flux E c_g constant along the ray, E ~ H^2  =>  H_to / H_from = sqrt(c_g,from / c_g,to).
  const double cg_from = group_velocity_m_s(omega_rad_s, depth_from_m, g);
  const double cg_to = group_velocity_m_s(omega_rad_s, depth_to_m, g);
  return std::sqrt(cg_from / cg_to);
}

}  // namespace moorspec::waves
