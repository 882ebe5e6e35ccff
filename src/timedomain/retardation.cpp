// Retardation functions from the database's radiation damping (report eq. 4.11 / A.7).
#include "moorspec/timedomain/retardation.hpp"

#include <algorithm>
#include <cmath>

namespace moorspec::timedomain {
namespace {

Mat6 congruent(const Mat6& T, const Mat6& m) { return T.transpose() * m * T; }

/// int_a^b B(w) cos(w t) dw for B linear from ba at a to bb at b (closed form, written with
/// half-angle products so that small t h does not cancel).
double linear_piece_cosine_integral(double a, double b, double ba, double bb, double t) {
  const double h = b - a;
  if (h <= 0) return 0.0;
  if (std::abs(t) * h < 1e-6) {
    // cos(w t) ~ 1 - (w t)^2 / 2 on the piece: exact to O((t h)^4 relative)
    const double i0 = 0.5 * (ba + bb) * h;
    const double s = (bb - ba) / h;
    // int (ba + s (w - a)) w^2 dw
    const double i2 = ba * (b * b * b - a * a * a) / 3.0 +
                      s * ((std::pow(b, 4) - std::pow(a, 4)) / 4.0 - a * (b * b * b - a * a * a) / 3.0);
    return i0 - 0.5 * t * t * i2;
  }
  const double s = (bb - ba) / h;
  const double c = 0.5 * (a + b);
  const double sh = std::sin(0.5 * h * t);
  // [B sin(w t)/t]_a^b + s [cos(w t)/t^2]_a^b
  return bb * 2.0 * std::cos(c * t) * sh / t + (bb - ba) * std::sin(a * t) / t - s * 2.0 * std::sin(c * t) * sh / (t * t);
}

}  // namespace

Mat6 retardation_at(const HydroDatabase& db, const Mat6& transport, double t, double tail_factor) {
  if (db.radiation_damping.empty()) throw ModelError("hydro database has no radiation damping B(w)");
  const auto& w = db.omega_rad_s;
  const auto& b = db.radiation_damping;
  Mat6 r = Mat6::Zero();
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      double sum = linear_piece_cosine_integral(0.0, w.front(), 0.0, b.front()(i, j), t);
      for (std::size_t k = 0; k + 1 < w.size(); ++k)
        sum += linear_piece_cosine_integral(w[k], w[k + 1], b[k](i, j), b[k + 1](i, j), t);
      if (tail_factor > 1.0) sum += linear_piece_cosine_integral(w.back(), tail_factor * w.back(), b.back()(i, j), 0.0, t);
      r(i, j) = 2.0 / units::pi * sum;  // eq. 4.11
    }
  return congruent(transport, r);
}

void reconstruct_radiation(const RetardationKernel& kernel, double w, Mat6& a, Mat6& b) {
  const double dt = kernel.time_step_s;
  Mat6 cs = Mat6::Zero(), sn = Mat6::Zero();
  const std::size_t n = kernel.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double weight = (k == 0 || k + 1 == n) ? 0.5 : 1.0;  // trapezoid, as in the convolution
    const double t = static_cast<double>(k) * dt;
    cs += (weight * dt * std::cos(w * t)) * kernel.samples[k];
    sn += (weight * dt * std::sin(w * t)) * kernel.samples[k];
  }
  b = cs;                                         // B(w) = int R cos
  a = kernel.added_mass_infinite - sn / w;        // A(w) = A_inf - (1/w) int R sin   (eq. A.7)
}

RetardationKernel make_retardation_kernel(const HydroDatabase& db, const Mat6& transport, const RetardationOptions& o) {
  if (!(o.time_step_s > 0) || !(o.memory_s > o.time_step_s) || !std::isfinite(o.memory_s))
    throw ModelError("retardation kernel: time step " + std::to_string(o.time_step_s) + " s and memory " +
                     std::to_string(o.memory_s) + " s must be positive, memory longer than the step");
  if (db.radiation_damping.empty() || db.added_mass.empty()) throw ModelError("hydro database has no A(w), B(w)");
  RetardationKernel k;
  k.time_step_s = o.time_step_s;
  const std::size_t n = static_cast<std::size_t>(std::llround(o.memory_s / o.time_step_s)) + 1;
  k.samples.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    k.samples[i] = retardation_at(db, transport, static_cast<double>(i) * o.time_step_s, o.tail_factor);
  if (db.added_mass_infinite_frequency) {
    k.added_mass_infinite = congruent(transport, *db.added_mass_infinite_frequency);
    k.added_mass_infinite_source = "database (w = inf row)";
  } else {
    // eq. A.7 at w' = the highest database frequency: A_inf = A(w') + (1/w') int R sin(w' t) dt
    const double wp = db.omega_rad_s.back();
    Mat6 a, b;
    k.added_mass_infinite = Mat6::Zero();
    reconstruct_radiation(k, wp, a, b);  // a = 0 - (1/w') int R sin
    k.added_mass_infinite = congruent(transport, db.added_mass.back()) - a;
    k.added_mass_infinite_source = "eq. A.7 at w' = " + std::to_string(wp) + " rad/s";
  }
  return k;
}

ReconstructionError check_reconstruction(const RetardationKernel& kernel, const HydroDatabase& db, const Mat6& T) {
  ReconstructionError e;
  Vec6 sa = Vec6::Zero(), sb = Vec6::Zero();
  std::vector<Mat6> a_db(db.frequency_count()), b_db(db.frequency_count());
  for (std::size_t f = 0; f < db.frequency_count(); ++f) {
    a_db[f] = congruent(T, db.added_mass[f]);
    b_db[f] = congruent(T, db.radiation_damping[f]);
    for (int i = 0; i < 6; ++i) {
      sa[i] = std::max(sa[i], std::abs(a_db[f](i, i)));
      sb[i] = std::max(sb[i], std::abs(b_db[f](i, i)));
    }
  }
  for (std::size_t f = 0; f < db.frequency_count(); ++f) {
    Mat6 a, b;
    reconstruct_radiation(kernel, db.omega_rad_s[f], a, b);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        const double nb = std::sqrt(sb[i] * sb[j]), na = std::sqrt(sa[i] * sa[j]);
        const double eb = nb > 0 ? std::abs(b(i, j) - b_db[f](i, j)) / nb : 0.0;
        const double ea = na > 0 ? std::abs(a(i, j) - a_db[f](i, j)) / na : 0.0;
        if (eb > e.max_damping_error) {
          e.max_damping_error = eb;
          e.worst_omega_rad_s = db.omega_rad_s[f];
        }
        e.max_added_mass_error = std::max(e.max_added_mass_error, ea);
        if (i == j) {
          e.damping_error_per_mode[i] = std::max(e.damping_error_per_mode[i], eb);
          e.added_mass_error_per_mode[i] = std::max(e.added_mass_error_per_mode[i], ea);
        }
      }
  }
  return e;
}

}  // namespace moorspec::timedomain
