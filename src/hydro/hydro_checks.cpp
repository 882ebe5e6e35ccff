// Plausibility checks on a HydroDatabase (warnings; hard errors are HydroDatabase::validate).
// The checks are the invariants of linear potential flow (Newman 1977, Marine Hydrodynamics,
// ch. 6): A and B symmetric, B positive semi-definite (radiated energy >= 0), Haskind relation
// between radiation and diffraction, and port/starboard symmetry of a symmetric hull.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hydro_internal.hpp"
#include "moorspec/hydro/hydro.hpp"
#include "moorspec/core/option_check.hpp"

namespace moorspec {

namespace hydro_internal {

std::string fmt(double v, int precision) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", precision, v);
  return buf;
}

namespace {
constexpr bool is_symmetric_mode(int i) { return i == 0 || i == 2 || i == 4; }  // 0-based

// Index of the stored heading equal to beta (mod 2 pi), or -1.
long find_heading(const HydroDatabase& db, double beta) {
  for (std::size_t k = 0; k < db.heading_count(); ++k) {
    double d = std::abs(db.heading_rad[k] - beta);
    d = std::min(d, 2 * units::pi - d);
    if (d < 1e-7) return static_cast<long>(k);
  }
  return -1;
}
}  // namespace

Vec6 mode_scales(const std::vector<Mat6>& tables) {
  Vec6 s = Vec6::Zero();
  for (const Mat6& m : tables)
    for (int i = 0; i < 6; ++i) s[i] = std::max(s[i], std::abs(m(i, i)));
  const double max_translation = s.head<3>().maxCoeff(), max_rotation = s.tail<3>().maxCoeff();
  for (int i = 0; i < 6; ++i) s[i] = std::max(s[i], 1e-6 * (i < 3 ? max_translation : max_rotation));
  return s;
}

std::array<double, 6> excitation_class_scales(const ModeTable& table) {
  double forces = 0, moments = 0;
  for (const Vec6c& v : table.values)
    for (int i = 0; i < 6; ++i) (i < 3 ? forces : moments) = std::max(i < 3 ? forces : moments, std::abs(v[i]));
  return {forces, forces, forces, moments, moments, moments};
}

SymmetryMeasures measure_symmetry(const HydroDatabase& db) {
  SymmetryMeasures m;
  for (int which = 0; which < 2; ++which) {
    const auto& tables = which == 0 ? db.added_mass : db.radiation_damping;
    const Vec6 scale = mode_scales(tables);
    for (std::size_t f = 0; f < tables.size(); ++f)
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) {
          if (is_symmetric_mode(i) == is_symmetric_mode(j)) continue;
          const double ref = std::sqrt(scale[i] * scale[j]);
          if (ref <= 0) continue;
          const double r = std::abs(tables[f](i, j)) / ref;
          if (r > m.radiation_coupling) {
            m.radiation_coupling = r;
            m.radiation_worst_omega_rad_s = db.omega_rad_s[f];
          }
        }
  }
  if (db.excitation.empty()) return m;
  const std::array<double, 6> max_mod = excitation_class_scales(db.excitation);
  for (double beta : {0.0, units::pi}) {
    const long k = find_heading(db, beta);
    if (k < 0) continue;
    m.excitation_antisymmetric = std::max(m.excitation_antisymmetric, 0.0);
    for (std::size_t f = 0; f < db.frequency_count(); ++f)
      for (int i : {1, 3, 5}) {
        if (max_mod[i] <= 0) continue;
        const double r = std::abs(db.excitation.values[db.flat_index(f, k)][i]) / max_mod[i];
        if (r > m.excitation_antisymmetric) {
          m.excitation_antisymmetric = r;
          m.excitation_worst_mode = i + 1;
        }
      }
  }
  for (std::size_t k = 0; k < db.heading_count(); ++k) {
    const double beta = db.heading_rad[k];
    const long km = find_heading(db, std::fmod(2 * units::pi - beta, 2 * units::pi));
    if (km < 0 || static_cast<std::size_t>(km) == k) continue;
    m.excitation_mirror = std::max(m.excitation_mirror, 0.0);
    for (std::size_t f = 0; f < db.frequency_count(); ++f)
      for (int i = 0; i < 6; ++i) {
        if (max_mod[i] <= 0) continue;
        const Complex a = db.excitation.values[db.flat_index(f, k)][i];
        const Complex b = db.excitation.values[db.flat_index(f, km)][i];
        const double r = std::abs(a - kMirrorSigns[i] * b) / max_mod[i];
        if (r > m.excitation_mirror) {
          m.excitation_mirror = r;
          m.excitation_mirror_worst_mode = i + 1;
          m.excitation_mirror_worst_beta_deg = units::to_deg(beta);
        }
      }
  }
  return m;
}

}  // namespace hydro_internal

using hydro_internal::fmt;

Diagnostics check_database(const HydroDatabase& db, const HydroCheckOptions& opt) {
  Diagnostics warnings;
  require_valid(opt, "check_database options");
  db.validate();

  // Per-mode scale over the whole table, S_i = max_w |M_ii(w)| (floored, see mode_scales):
  // relative measures below are independent of units and ULEN, and a matrix that is ~0 at some
  // frequency (B at very short periods) is not blown up by its own tiny diagonal.
  auto mode_scale = [](const std::vector<Mat6>& tables) { return hydro_internal::mode_scales(tables); };
  auto period_range = [&](const std::vector<std::size_t>& freqs) {
    double tmin = INFINITY, tmax = 0;
    for (std::size_t f : freqs) {
      const double t = 2 * units::pi / db.omega_rad_s[f];
      tmin = std::min(tmin, t);
      tmax = std::max(tmax, t);
    }
    return std::to_string(freqs.size()) + " of " + std::to_string(db.frequency_count()) + " frequencies, periods " +
           fmt(tmin, 4) + " .. " + fmt(tmax, 4) + " s";
  };

  // 1. Symmetry of A and B (reciprocity, Newman 1977 §6.17).
  for (int which = 0; which < 2; ++which) {
    const auto& tables = which == 0 ? db.added_mass : db.radiation_damping;
    const Vec6 scale = mode_scale(tables);
    double worst = 0.0, worst_omega = 0.0;
    int wi = 0, wj = 0;
    std::vector<std::size_t> bad;
    for (std::size_t f = 0; f < tables.size(); ++f) {
      const Mat6& m = tables[f];
      bool flagged = false;
      for (int i = 0; i < 6; ++i)
        for (int j = i + 1; j < 6; ++j) {
          const double ref = std::sqrt(scale[i] * scale[j]);
          if (ref <= 0) continue;
          const double r = std::abs(m(i, j) - m(j, i)) / ref;
          if (r > opt.asymmetry_tolerance) flagged = true;
          if (r > worst) {
            worst = r;
            worst_omega = db.omega_rad_s[f];
            wi = i;
            wj = j;
          }
        }
      if (flagged) bad.push_back(f);
    }
    if (!bad.empty()) {
      const std::string ij = std::to_string(wi + 1) + std::to_string(wj + 1);
      const std::string ji = std::to_string(wj + 1) + std::to_string(wi + 1);
      warnings.push_back(warning("radiation_asymmetric", "database", std::string(which == 0 ? "added mass" : "radiation damping") + " not symmetric at " +
                         period_range(bad) + ": worst |M" + ij + " - M" + ji + "| = " + fmt(worst, 3) +
                         " of sqrt(max|M" + std::to_string(wi + 1) + std::to_string(wi + 1) + "| max|M" +
                         std::to_string(wj + 1) + std::to_string(wj + 1) + "|) at T = " +
                         fmt(2 * units::pi / worst_omega, 4) + " s (tolerance " + fmt(opt.asymmetry_tolerance, 3) +
                         ")"));
    }
  }

  // 2. B positive semi-definite (the radiated power w^2 xi^H B xi / 2 cannot be negative):
  //    eigenvalues of the symmetric part of D^-1/2 B D^-1/2 with D = diag(S).
  {
    const Vec6 scale = mode_scale(db.radiation_damping);
    Vec6 s;
    for (int i = 0; i < 6; ++i) s[i] = scale[i] > 0 ? 1.0 / std::sqrt(scale[i]) : 1.0;
    double worst = 0.0, worst_omega = 0.0;
    std::vector<std::size_t> bad;
    for (std::size_t f = 0; f < db.frequency_count(); ++f) {
      const Mat6& b = db.radiation_damping[f];
      const Mat6 scaled = s.asDiagonal() * (0.5 * (b + b.transpose())) * s.asDiagonal();
      const Eigen::SelfAdjointEigenSolver<Mat6> eig(scaled, Eigen::EigenvaluesOnly);
      const double lmin = eig.eigenvalues().minCoeff();
      if (-lmin > opt.damping_eigen_tolerance) bad.push_back(f);
      if (-lmin > worst) {
        worst = -lmin;
        worst_omega = db.omega_rad_s[f];
      }
    }
    if (!bad.empty())
      warnings.push_back(warning("damping_not_psd", "database", "radiation damping not positive semi-definite at " + period_range(bad) +
                         ": worst scaled eigenvalue " + fmt(-worst, 3) + " at T = " +
                         fmt(2 * units::pi / worst_omega, 4) + " s (tolerance " +
                         fmt(opt.damping_eigen_tolerance, 3) + "; such periods are not usable)"));
  }

  // 3. Limits: heave added mass at omega -> 0 exceeds the omega -> inf value for surface
  //    piercing hulls (notes/wamit-format.md §7 c).
  if (db.added_mass_zero_frequency && db.added_mass_infinite_frequency &&
      (*db.added_mass_zero_frequency)(2, 2) <= (*db.added_mass_infinite_frequency)(2, 2))
    warnings.push_back(warning("added_mass_limits_swapped", "database", "A33(omega=0) = " + fmt((*db.added_mass_zero_frequency)(2, 2)) +
                       " kg does not exceed A33(inf) = " + fmt((*db.added_mass_infinite_frequency)(2, 2)) +
                       " kg (limit rows swapped? pitfall 1)"));
  if (db.added_mass_zero_frequency && !db.zero_frequency_is_true_limit)
    warnings.push_back(warning("zero_frequency_not_limit", "database", "A(omega=0) row in finite depth is not the omega -> 0 limit for heave, roll "
                       "and pitch (logarithmic growth); use a long-period row instead"));

  // 4. Port/starboard symmetry of the excitation.
  const auto sym = hydro_internal::measure_symmetry(db);
  if (db.port_starboard_symmetric) {
    if (sym.radiation_coupling > opt.asymmetry_tolerance)
      warnings.push_back(warning("symmetry_radiation_coupling", "database", "hull declared symmetric but A/B couple symmetric and antisymmetric modes: "
                         "relative coupling " + fmt(sym.radiation_coupling, 3) + " at " +
                         fmt(sym.radiation_worst_omega_rad_s, 5) + " rad/s"));
    if (sym.excitation_antisymmetric > opt.symmetric_excitation_tolerance)
      warnings.push_back(warning("symmetry_excitation_antisymmetric", "database", "hull declared symmetric but |X" + std::to_string(sym.excitation_worst_mode) +
                         "| at beta 0/180 deg is " + fmt(sym.excitation_antisymmetric, 3) +
                         " of its maximum (expected ~0)"));
    if (sym.excitation_mirror > opt.symmetric_excitation_tolerance)
      warnings.push_back(warning("symmetry_excitation_mirror", "database", "hull declared symmetric but X" + std::to_string(sym.excitation_mirror_worst_mode) +
                         "(beta) and its mirror at -beta differ by " + fmt(sym.excitation_mirror, 3) +
                         " of max |X| at beta = " + fmt(sym.excitation_mirror_worst_beta_deg, 4) + " deg"));
  }

  // 5. Haskind (.2) vs diffraction (.3), per mode relative to that mode's largest |X|.
  if (!db.excitation_haskind.empty() && !db.excitation.empty()) {
    const std::array<double, 6> scale = hydro_internal::excitation_class_scales(db.excitation);
    for (int i = 0; i < 6; ++i) {
      double worst = 0;
      std::size_t worst_n = 0;
      const double max_mod = scale[i];  // forces vs forces, moments vs moments
      if (max_mod <= 0) continue;
      for (std::size_t n = 0; n < db.excitation.values.size(); ++n) {
        const double d = std::abs(db.excitation.values[n][i] - db.excitation_haskind.values[n][i]);
        if (d > worst) {
          worst = d;
          worst_n = n;
        }
      }
      if (worst / max_mod > opt.haskind_tolerance)
        warnings.push_back(warning("haskind_diffraction_mismatch", "database", "Haskind and diffraction excitation disagree in mode " + std::to_string(i + 1) +
                           ": " + fmt(100 * worst / max_mod, 3) + " % of the largest |X| of its class at " +
                           fmt(db.omega_rad_s[worst_n / db.heading_count()], 5) + " rad/s, beta " +
                           fmt(units::to_deg(db.heading_rad[worst_n % db.heading_count()]), 4) + " deg"));
    }
  }

  // 6. Second order: difference-QTF diagonal = mean drift, and real.
  for (const QtfDiagonalCheck& c : check_qtf_diagonal(db))
    for (int i = 0; i < 6; ++i) {
      if (c.max_relative_difference[i] > opt.qtf_diagonal_tolerance)
        warnings.push_back(warning("qtf_diagonal_mismatch", "database", "difference QTF diagonal differs from the mean drift " + c.table + " in mode " +
                           std::to_string(i + 1) + " by " + fmt(100 * c.max_relative_difference[i], 3) +
                           " % of the largest |D| (" + std::to_string(c.compared) + " values compared)"));
      if (c.table.empty() && c.max_relative_imaginary[i] > opt.qtf_diagonal_tolerance)
        warnings.push_back(warning("qtf_diagonal_imaginary", "database", "difference QTF diagonal of mode " + std::to_string(i + 1) + " has |Im| up to " +
                           fmt(100 * c.max_relative_imaginary[i], 3) + " % of its largest modulus (expected real)"));
    }

  // 7. Completeness.
  if (std::isnan(db.water_depth_m)) warnings.push_back(warning("water_depth_unknown", "database", "water depth unknown (no sidecar, .pot or option)"));
  if (!db.mass_matrix) warnings.push_back(warning("no_mass_matrix", "database", "no mass matrix (.frc without IMASS): RAOs need one"));
  if (!db.has_hydrostatics) warnings.push_back(warning("no_hydrostatics", "database", "no hydrostatic restoring (.hst missing)"));
  if (db.excitation.empty()) warnings.push_back(warning("no_excitation", "database", "no excitation table (.3 or .2 missing)"));
  for (int i : {3, 4})
    if (db.has_hydrostatics && db.hydrostatic_stiffness(i, i) < 0)
      warnings.push_back(warning("negative_restoring", "database", std::string("C") + std::to_string(i + 1) + std::to_string(i + 1) + " = " +
                         fmt(db.hydrostatic_stiffness(i, i)) +
                         " < 0: hydrostatics without (or with zero-VCG) gravity terms, kept as read"));
  return warnings;
}

std::vector<QtfDiagonalCheck> check_qtf_diagonal(const HydroDatabase& db) {
  std::vector<QtfDiagonalCheck> out;
  const QuadraticTransferFunction& q = db.qtf_difference;
  if (q.empty()) return out;
  const std::size_t n = q.frequency_count();
  // |Im T(w,w)| relative to the largest |T(w,w)| per mode, over every equal-heading pair.
  std::array<double, 6> max_diag{}, max_imag{};
  for (std::size_t k = 0; k < q.heading_rad.size(); ++k) {
    const int p = q.equal_heading_pair(k);
    if (p < 0) continue;
    for (std::size_t i = 0; i < n; ++i)
      for (int m = 0; m < 6; ++m) {
        const Complex v = q.values[q.flat_index(static_cast<std::size_t>(p), i, i)][m];
        max_diag[m] = std::max(max_diag[m], std::abs(v));
        max_imag[m] = std::max(max_imag[m], std::abs(v.imag()));
      }
  }
  std::array<double, 6> rel_imag{};
  for (int m = 0; m < 6; ++m) rel_imag[m] = max_diag[m] > 0 ? max_imag[m] / max_diag[m] : 0.0;

  auto compare = [&](const ModeTable& t, const char* name) {
    QtfDiagonalCheck c;
    c.table = name;
    c.max_relative_imaginary = rel_imag;
    std::array<double, 6> max_d{}, max_diff{};
    for (std::size_t f = 0; f < db.frequency_count(); ++f) {
      // Matching QTF frequency (the second-order run often has its own, coarser grid).
      std::size_t iq = n;
      for (std::size_t i = 0; i < n; ++i)
        if (std::abs(q.omega_rad_s[i] - db.omega_rad_s[f]) <= 1e-6 * db.omega_rad_s[f]) iq = i;
      for (std::size_t h = 0; h < db.heading_count(); ++h) {
        const Vec6c& d = t.values[db.flat_index(f, h)];
        for (int m = 0; m < 6; ++m)
          if (t.mode_present[m]) max_d[m] = std::max(max_d[m], std::abs(d[m].real()));
        if (iq == n) continue;
        int pair = -1;
        for (std::size_t k = 0; k < q.heading_rad.size(); ++k) {
          const double dd = std::abs(q.heading_rad[k] - db.heading_rad[h]);
          if (std::min(dd, 2 * units::pi - dd) < 1e-7) pair = q.equal_heading_pair(k);
        }
        if (pair < 0) continue;
        const Vec6c& v = q.values[q.flat_index(static_cast<std::size_t>(pair), iq, iq)];
        for (int m = 0; m < 6; ++m)
          if (t.mode_present[m] && q.mode_present[m]) {
            max_diff[m] = std::max(max_diff[m], std::abs(v[m] - Complex(d[m].real(), 0.0)));
            ++c.compared;
          }
      }
    }
    for (int m = 0; m < 6; ++m) c.max_relative_difference[m] = max_d[m] > 0 ? max_diff[m] / max_d[m] : 0.0;
    out.push_back(c);
  };
  if (!db.mean_drift_control_surface.empty()) compare(db.mean_drift_control_surface, ".7");
  if (!db.mean_drift_pressure.empty()) compare(db.mean_drift_pressure, ".9");
  if (!db.mean_drift_momentum.empty()) compare(db.mean_drift_momentum, ".8");
  if (out.empty()) {
    QtfDiagonalCheck c;
    c.max_relative_imaginary = rel_imag;
    out.push_back(c);
  }
  return out;
}

}  // namespace moorspec

namespace moorspec {

bool HydroCheckOptions::is_valid(std::string* why) const {
  return OptionCheck("HydroCheckOptions", why)
      .greater("asymmetry_tolerance", asymmetry_tolerance, 0.0)
      .greater("damping_eigen_tolerance", damping_eigen_tolerance, 0.0)
      .greater("symmetric_excitation_tolerance", symmetric_excitation_tolerance, 0.0)
      .greater("haskind_tolerance", haskind_tolerance, 0.0)
      .greater("qtf_diagonal_tolerance", qtf_diagonal_tolerance, 0.0);
}

}  // namespace moorspec
