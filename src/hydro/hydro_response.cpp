// Free-floating response from a HydroDatabase: RAOs of the 6-DOF linear system
//   Z(w) xi = X,  Z(w) = -w^2 (M + A(w)) + i w (B(w) + B_ext) + C + C_ext   (WAMIT manual ch. 3,
// e^{+i w t} convention), comparison statistics and uncoupled natural periods.
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "hydro_internal.hpp"
#include "moorspec/hydro/hydro.hpp"
#include "moorspec/core/option_check.hpp"

namespace moorspec {

using hydro_internal::fmt;

namespace {

constexpr double kTwoPi = 2.0 * units::pi;

std::string label(const HydroDatabase& db) { return db.source.empty() ? "hydro database" : db.source; }

Mat6 total_stiffness(const HydroDatabase& db, const FreeFloatingOptions& o) {
  Mat6 c = db.hydrostatic_stiffness + o.additional_stiffness;
  if (o.include_external_stiffness && db.external_stiffness) c += *db.external_stiffness;
  return c;
}

Mat6 extra_damping(const HydroDatabase& db, const FreeFloatingOptions& o) {
  Mat6 b = o.additional_damping;
  if (o.include_external_damping && db.external_damping) b += *db.external_damping;
  return b;
}

// Percentile by linear interpolation between order statistics (q in [0, 1]).
double percentile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(pos));
  const std::size_t j = std::min(i + 1, v.size() - 1);
  return v[i] + (pos - static_cast<double>(i)) * (v[j] - v[i]);
}

}  // namespace

MotionEquation::MotionEquation(double w, const Mat6& inertia, const Mat6& damping, const Mat6& stiffness,
                               const std::string& label)
    : lu_((-w * w * inertia + stiffness).cast<Complex>() + Complex(0.0, w) * damping.cast<Complex>()) {
  if (!lu_.isInvertible() || lu_.rcond() < 1e-14)
    throw ModelError(label + ": motion equation singular at " + fmt(w) + " rad/s (rcond " + fmt(lu_.rcond(), 3) +
                     "); an unrestrained mode without damping?");
}

Vec6c free_floating_rao(const HydroDatabase& db, std::size_t i_omega, std::size_t i_heading,
                        const FreeFloatingOptions& options) {
  if (db.excitation.empty()) throw ModelError(label(db) + ": free-floating RAO needs excitation (.3)");
  if (i_heading >= db.heading_count()) throw ModelError(label(db) + ": RAO heading index out of range");
  if (i_omega >= db.frequency_count()) throw ModelError(label(db) + ": RAO frequency index out of range");
  return free_floating_rao(db, i_omega, db.excitation.values[db.flat_index(i_omega, i_heading)], options);
}

Vec6c free_floating_rao(const HydroDatabase& db, std::size_t i_omega, const Vec6c& excitation,
                        const FreeFloatingOptions& options) {
  if (!db.mass_matrix) throw ModelError(label(db) + ": free-floating RAO needs a mass matrix (.frc)");
  if (i_omega >= db.frequency_count()) throw ModelError(label(db) + ": RAO frequency index out of range");
  const double w = db.omega_rad_s[i_omega];
  const Mat6 inertia = *db.mass_matrix + db.added_mass[i_omega];                  // M + A(w)
  const Mat6 damping = db.radiation_damping[i_omega] + extra_damping(db, options);  // B + B_ext
  const Mat6 stiffness = total_stiffness(db, options);                              // C + C_ext
  return MotionEquation(w, inertia, damping, stiffness, label(db)).solve(excitation);
}

ModeTable free_floating_raos(const HydroDatabase& db, const FreeFloatingOptions& options) {
  require_valid(options, "free_floating_raos options");
  ModeTable out;
  out.values.resize(db.frequency_count() * db.heading_count());
  out.mode_present.fill(true);
  for (std::size_t f = 0; f < db.frequency_count(); ++f)
    for (std::size_t k = 0; k < db.heading_count(); ++k)
      out.values[db.flat_index(f, k)] = free_floating_rao(db, f, k, options);
  return out;
}

RaoComparison compare_raos(const HydroDatabase& db, const ModeTable& computed, const ModeTable& reference,
                           double min_period_s, double relative_threshold) {
  const std::size_t n = db.frequency_count() * db.heading_count();
  if (computed.values.size() != n || reference.values.size() != n)
    throw ModelError(label(db) + ": RAO tables do not match the database grid");
  std::vector<double> errors;
  for (std::size_t f = 0; f < db.frequency_count(); ++f) {
    if (kTwoPi / db.omega_rad_s[f] < min_period_s) continue;
    for (std::size_t k = 0; k < db.heading_count(); ++k) {
      const Vec6c& ref = reference.values[db.flat_index(f, k)];
      const Vec6c& xi = computed.values[db.flat_index(f, k)];
      double case_max = 0;
      for (int i = 0; i < 6; ++i)
        if (reference.mode_present[i]) case_max = std::max(case_max, std::abs(ref[i]));
      if (case_max <= 0) continue;
      for (int i = 0; i < 6; ++i) {
        if (!reference.mode_present[i] || !computed.mode_present[i]) continue;
        if (std::abs(ref[i]) <= relative_threshold * case_max) continue;
        errors.push_back(std::abs(xi[i] - ref[i]) / std::abs(ref[i]));
      }
    }
  }
  RaoComparison c;
  c.component_count = errors.size();
  if (errors.empty()) return c;
  c.median_relative_error = percentile(errors, 0.5);
  c.p90_relative_error = percentile(errors, 0.9);
  c.p99_relative_error = percentile(errors, 0.99);
  c.max_relative_error = *std::max_element(errors.begin(), errors.end());
  return c;
}

namespace {

// A_ii at omega with the table extended beyond its ends: towards omega = 0 linearly in omega
// to the A(0) row when it is a true limit (deep water), towards omega = inf linearly in 1/omega
// to the A(inf) row; otherwise the table end value is held. `note` records extrapolation.
double added_mass_diagonal(const HydroDatabase& db, int i, double omega, std::string& note) {
  const double lo = db.omega_rad_s.front(), hi = db.omega_rad_s.back();
  if (omega >= lo && omega <= hi) return db.added_mass_at(omega)(i, i);
  if (omega < lo) {
    const double a_lo = db.added_mass.front()(i, i);
    const bool true_limit = db.zero_frequency_is_true_limit || i == 0 || i == 1 || i == 5;
    if (db.added_mass_zero_frequency && true_limit) {
      note = "A taken between the omega=0 row and the lowest frequency";
      const double t = omega / lo;
      return (1 - t) * (*db.added_mass_zero_frequency)(i, i) + t * a_lo;
    }
    note = "A held at the lowest tabulated frequency " + fmt(lo, 4) + " rad/s";
    return a_lo;
  }
  const double a_hi = db.added_mass.back()(i, i);
  if (db.added_mass_infinite_frequency) {
    note = "A taken between the highest frequency and the omega=inf row";
    const double t = hi / omega;  // 1 at hi, 0 at infinity
    return t * a_hi + (1 - t) * (*db.added_mass_infinite_frequency)(i, i);
  }
  note = "A held at the highest tabulated frequency " + fmt(hi, 4) + " rad/s";
  return a_hi;
}

}  // namespace

std::array<NaturalPeriod, 6> natural_periods(const HydroDatabase& db, const FreeFloatingOptions& options) {
  require_valid(options, "natural_periods options");
  db.validate();
  std::array<NaturalPeriod, 6> out;
  const Mat6 c = total_stiffness(db, options);
  for (int i = 0; i < 6; ++i) {
    NaturalPeriod& np = out[i];
    if (!db.mass_matrix) {
      np.note = "no mass matrix";
      continue;
    }
    const double m = (*db.mass_matrix)(i, i);
    if (!(c(i, i) > 0)) {
      np.note = "C" + std::to_string(i + 1) + std::to_string(i + 1) + " = " + fmt(c(i, i), 4) +
                " <= 0: no restoring";
      continue;
    }
    // Fixed point T_{n+1} = 2 pi sqrt((M + A(2 pi / T_n)) / C), started from the A(inf) or
    // mid-table value; under-relaxed after 50 steps in case the map oscillates.
    double a0 = db.added_mass_infinite_frequency ? (*db.added_mass_infinite_frequency)(i, i)
                                                 : db.added_mass[db.frequency_count() / 2](i, i);
    double t = kTwoPi * std::sqrt(std::max(m + a0, 1e-300) / c(i, i));
    for (int it = 0; it < 200; ++it) {
      std::string note;
      const double a = added_mass_diagonal(db, i, kTwoPi / t, note);
      if (!(m + a > 0)) {
        np.note = "M + A <= 0";
        break;
      }
      const double t_new = kTwoPi * std::sqrt((m + a) / c(i, i));
      const double relax = it < 50 ? 1.0 : 0.5;
      const double t_next = t + relax * (t_new - t);
      if (std::abs(t_next - t) < 1e-9 * t) {
        np.period_s = t_next;
        np.converged = true;
        np.note = note;
        break;
      }
      t = t_next;
    }
    if (!np.converged && np.note.empty()) np.note = "fixed point did not converge";
  }
  return out;
}

}  // namespace moorspec

namespace moorspec {

bool FreeFloatingOptions::is_valid(std::string* why) const {
  return OptionCheck("FreeFloatingOptions", why)
      .finite("additional_stiffness", additional_stiffness)
      .finite("additional_damping", additional_damping);
}

}  // namespace moorspec
