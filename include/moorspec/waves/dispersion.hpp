// Linear (Airy) wave dispersion in water of constant depth, and linear shoaling.
//
// Dispersion relation for progressive waves (e.g. Dean & Dalrymple 1991, eq. 4.28):
//     omega^2 = g k tanh(k h)
// and, for the evanescent (local) modes of the finite-depth Green function (John 1950):
//     omega^2 = -g m tan(m h),   i.e.   m tan(m h) = -nu,   nu = omega^2 / g,
// with one root m_n in ((n - 1/2) pi / h, n pi / h) for every n >= 1.
//
// Depth h = +infinity (kDeepWater) means deep water: k = omega^2 / g, c_g = c / 2.
// All functions take SI values: omega [rad/s], depth [m], results in rad/m, m/s, m.
// Bad arguments (omega <= 0, depth <= 0, NaN) throw moorspec::ModelError naming the argument.
#pragma once

#include <limits>
#include <vector>

#include "moorspec/core/core.hpp"

namespace moorspec::waves {

/// Depth value meaning "deep water" (kh -> infinity).
inline constexpr double kDeepWater = std::numeric_limits<double>::infinity();

/// Progressive wave number k [rad/m] with omega^2 = g k tanh(k h), for any kh (deep, intermediate,
/// very shallow). Newton iteration on y tanh y = nu h from Guo's (2002) explicit start, safeguarded
/// by bisection; converges to machine precision in a handful of iterations.
/// omega_rad_s > 0, depth_m > 0 or kDeepWater.
double wavenumber_rad_m(double omega_rad_s, double depth_m,
                        double gravity_m_s2 = units::gravity_m_s2);

/// Wave length 2 pi / k [m] for a wave period [s].
double wave_length_m(double period_s, double depth_m, double gravity_m_s2 = units::gravity_m_s2);

/// Phase velocity c = omega / k [m/s].
double phase_velocity_m_s(double omega_rad_s, double depth_m,
                          double gravity_m_s2 = units::gravity_m_s2);

/// Group velocity c_g = c/2 (1 + 2kh / sinh 2kh) [m/s] (energy propagation speed).
double group_velocity_m_s(double omega_rad_s, double depth_m,
                          double gravity_m_s2 = units::gravity_m_s2);

/// n-th evanescent wave number m_n [rad/m], n >= 1: root of m tan(m h) = -omega^2/g in
/// ((n - 1/2) pi/h, n pi/h). Finite depth only (deep water has a continuous spectrum instead).
double evanescent_wavenumber_rad_m(double omega_rad_s, double depth_m, int n,
                                   double gravity_m_s2 = units::gravity_m_s2);

/// The first `count` evanescent wave numbers m_1..m_count [rad/m] (see above).
std::vector<double> evanescent_wavenumbers(double omega_rad_s, double depth_m, int count,
                                           double gravity_m_s2 = units::gravity_m_s2);

/// Linear shoaling coefficient K_s = H_to / H_from = sqrt(c_g,from / c_g,to) for a wave of
/// frequency omega travelling from depth_from_m to depth_to_m: conservation of the energy flux
/// E c_g along a ray, no refraction, no reflection, no dissipation (Dean & Dalrymple 1991 §4.7).
/// Either depth may be kDeepWater. Wave energy (spectral density) scales with K_s^2.
double shoaling_factor(double omega_rad_s, double depth_from_m, double depth_to_m,
                       double gravity_m_s2 = units::gravity_m_s2);

}  // namespace moorspec::waves
