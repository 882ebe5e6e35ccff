// WAMIT numeric-output writers (layouts of docs/hydro-format.md). The output is what WAMIT v7
// writes: free-format rows, E notation with 7 significant digits by default, PER = -1 / 0 limit
// rows with 4 columns in .1, periods in seconds, headings in degrees, non-dimensional values
// (notes/wamit-format.md §3). Reading a written file gives the values back to print precision.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>

#include "hydro_internal.hpp"
#include "moorspec/hydro/wamit.hpp"
#include "moorspec/core/option_check.hpp"

namespace moorspec::wamit {

namespace {

constexpr double kTwoPi = 2.0 * units::pi;

class Writer {
 public:
  Writer(const std::string& path, const WriteOptions& o) : path_(path), digits_(o.significant_digits), out_(path) {
    if (digits_ < 2 || digits_ > 17)
      throw InputError(path, "", "significant_digits must be in 2..17, got " + std::to_string(digits_));
    if (!out_) throw InputError(path, "", "cannot write file");
    if (o.header_line)
      out_ << " WAMIT Numeric Output -- Filename  " << std::filesystem::path(path).filename().string()
           << "  (written by moorspec)\n";
  }
  // E format, width digits + 7 (" -1.000000E+00" for 7 digits); -0 printed as 0.
  Writer& e(double v) {
    // Same text as printf(" %*.*E", digits + 6, digits - 1, v): uppercase E, >= 2 exponent digits.
    out_ << ' ' << std::setw(digits_ + 6) << std::scientific << std::uppercase << std::setprecision(digits_ - 1)
         << v + 0.0;
    return *this;
  }
  Writer& i(int v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%6d", v);
    out_ << buf;
    return *this;
  }
  void end() { out_ << '\n'; }
  void finish() {
    out_.flush();
    if (!out_) throw InputError(path_, "", "write failed");
  }

 private:
  std::string path_;
  int digits_;
  std::ofstream out_;
};

// Period rows in ascending period order (descending omega), as WAMIT lists a period sweep.
std::vector<std::size_t> period_order(const HydroDatabase& db) {
  std::vector<std::size_t> idx;
  for (std::size_t f = db.frequency_count(); f-- > 0;) idx.push_back(f);
  return idx;
}

double period_of(double omega) { return kTwoPi / omega; }

}  // namespace

void write_radiation(const std::string& path, const HydroDatabase& db, const WriteOptions& o) {
  require_valid(o, "wamit write options");
  db.validate();
  Writer w(path, o);
  const double rho = db.rho_kg_m3, L = db.ulen_m;
  auto limit_block = [&](double per, const Mat6& a) {
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        if (a(i, j) == 0.0) continue;  // WAMIT omits zero pairs
        w.e(per).i(i + 1).i(j + 1).e(a(i, j) / added_mass_scale(i + 1, j + 1, rho, L));
        w.end();
      }
  };
  if (db.added_mass_zero_frequency) limit_block(-1.0, *db.added_mass_zero_frequency);
  if (db.added_mass_infinite_frequency) limit_block(0.0, *db.added_mass_infinite_frequency);
  for (std::size_t f : period_order(db)) {
    const double omega = db.omega_rad_s[f];
    const Mat6& a = db.added_mass[f];
    const Mat6& b = db.radiation_damping[f];
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        if (a(i, j) == 0.0 && b(i, j) == 0.0) continue;
        const double s = added_mass_scale(i + 1, j + 1, rho, L);
        w.e(period_of(omega)).i(i + 1).i(j + 1).e(a(i, j) / s).e(b(i, j) / (s * omega));  // Abar, Bbar
        w.end();
      }
  }
  w.finish();
}

void write_mode_grid(const std::string& path, const HydroDatabase& db, const ModeTable& table, ModeFile kind,
                     const WriteOptions& o, const ModeTable* body_axes) {
  db.validate();
  const std::size_t n = db.frequency_count() * db.heading_count();
  if (table.values.size() != n)
    throw ModelError(path + ": table does not match the database grid (" + std::to_string(table.values.size()) +
                     " vs " + std::to_string(n) + " entries)");
  const bool drift = kind == ModeFile::drift_momentum_8 || kind == ModeFile::drift_pressure_9 ||
                     kind == ModeFile::drift_control_surface_7;
  const bool with_body = (kind == ModeFile::drift_pressure_9 || kind == ModeFile::drift_control_surface_7) &&
                         body_axes && !body_axes->empty();
  if (with_body && body_axes->values.size() != n) throw ModelError(path + ": body-axes table does not match the grid");
  Writer w(path, o);
  const double rho = db.rho_kg_m3, g = db.g_m_s2, L = db.ulen_m;
  auto scale = [&](int i) {
    switch (kind) {
      case ModeFile::haskind_2:
      case ModeFile::diffraction_3: return excitation_scale(i, rho, g, L);
      case ModeFile::rao_4: return rao_scale(i, L);
      default: return drift_scale(i, rho, g, L);
    }
  };
  auto row = [&](double per, double beta_deg, int index, Complex value) {
    const Complex v = value / scale(index);
    w.e(per).e(beta_deg);
    if (drift) w.e(beta_deg);  // beta1 = beta2: unidirectional
    w.i(index).e(std::abs(v)).e(units::to_deg(std::arg(v))).e(v.real()).e(v.imag());
    w.end();
  };
  for (std::size_t f : period_order(db))
    for (std::size_t k = 0; k < db.heading_count(); ++k) {
      const double per = period_of(db.omega_rad_s[f]);
      const double beta_deg = units::to_deg(db.heading_rad[k]);
      const Vec6c& v = table.values[db.flat_index(f, k)];
      for (int i = 0; i < 6; ++i)
        if (table.mode_present[i]) row(per, beta_deg, i + 1, v[i]);
      if (with_body) {
        const Vec6c& b = body_axes->values[db.flat_index(f, k)];
        for (int i = 0; i < 6; ++i)
          if (body_axes->mode_present[i]) row(per, beta_deg, -(i + 1), b[i]);
      }
    }
  w.finish();
}

void write_hydrostatics(const std::string& path, const HydroDatabase& db, const WriteOptions& o) {
  require_valid(o, "wamit write options");
  db.validate();
  Writer w(path, o);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      w.i(i + 1).i(j + 1).e(db.hydrostatic_stiffness(i, j) /
                             stiffness_scale(i + 1, j + 1, db.rho_kg_m3, db.g_m_s2, db.ulen_m));
      w.end();
    }
  w.finish();
}

void write_qtf(const std::string& path, const HydroDatabase& db, const QuadraticTransferFunction& q,
               const WriteOptions& o, bool triangle_only) {
  db.validate();
  q.validate();
  Writer w(path, o);
  const double rho = db.rho_kg_m3, g = db.g_m_s2, L = db.ulen_m;
  const std::size_t n = q.frequency_count();
  for (std::size_t p = 0; p < q.heading_pairs.size(); ++p) {
    const double b1 = units::to_deg(q.heading_rad[q.heading_pairs[p][0]]);
    const double b2 = units::to_deg(q.heading_rad[q.heading_pairs[p][1]]);
    // With triangle_only, a pair (b2, b1) whose partner (b1, b2) comes first is left out too:
    // the reader completes it from the partner.
    if (triangle_only && q.heading_pairs[p][0] != q.heading_pairs[p][1]) {
      bool partner_first = false;
      for (std::size_t r = 0; r < p; ++r)
        if (q.heading_pairs[r][0] == q.heading_pairs[p][1] && q.heading_pairs[r][1] == q.heading_pairs[p][0])
          partner_first = true;
      if (partner_first) continue;
    }
    // Periods ascending (omega descending) in both columns, as WAMIT lists a period sweep.
    for (std::size_t i = n; i-- > 0;)
      for (std::size_t j = n; j-- > 0;) {
        const bool same_pair = q.heading_pairs[p][0] == q.heading_pairs[p][1];
        if (triangle_only && same_pair && j > i) continue;  // keep w1 >= w2 (PER1 <= PER2)
        const Vec6c& v = q.values[q.flat_index(p, i, j)];
        for (int m = 0; m < 6; ++m) {
          if (!q.mode_present[m]) continue;
          const Complex f = v[m] / drift_scale(m + 1, rho, g, L);
          w.e(period_of(q.omega_rad_s[i])).e(period_of(q.omega_rad_s[j])).e(b1).e(b2).i(m + 1);
          w.e(std::abs(f)).e(units::to_deg(std::arg(f))).e(f.real()).e(f.imag());
          w.end();
        }
      }
  }
  w.finish();
}

void write_mass_matrix_file(const std::string& path, const HydroDatabase& db) {
  db.validate();
  if (!db.mass_matrix) throw ModelError(path + ": the database has no mass matrix to write");
  if (db.ulen_m != 1.0)
    throw ModelError(path + ": .mmx written only for ULEN = 1 (its length-scale normalisation is not established), "
                            "got ULEN = " + format_option_value(db.ulen_m));
  std::ofstream out(path);
  if (!out) throw InputError(path, "", "cannot write file");
  char buf[160];
  out << " WAMIT -- Force Output File -- " << std::filesystem::path(path).filename().string()
      << "   (written by moorspec)\n\n";
  std::snprintf(buf, sizeof buf, " Gravity:  %12.6f                Length scale:  %12.6f\n\n", db.g_m_s2, db.ulen_m);
  out << buf;
  out << " NBODY =     1       IALTFRC = 2\n \n";
  out << " WAMIT  Ouputs for body N =     1    IALTFRCN = 2\n";
  const double vol = db.displaced_volume_m3.value_or(0.0);
  std::snprintf(buf, sizeof buf, " Volumes (VOLX,VOLY,VOLZ):      %14.7E %14.7E %14.7E\n", vol, vol, vol);
  out << buf;
  const Vec3 cb = db.centre_of_buoyancy_m.value_or(Vec3::Zero()), cg = db.centre_of_gravity_m.value_or(Vec3::Zero());
  std::snprintf(buf, sizeof buf, " Center of Buoyancy (Xb,Yb,Zb): %14.7E %14.7E %14.7E\n", cb.x(), cb.y(), cb.z());
  out << buf;
  std::snprintf(buf, sizeof buf, " Center of Gravity:  (Xg,Yg,Zg) %14.7E %14.7E %14.7E\n\n", cg.x(), cg.y(), cg.z());
  out << buf;
  out << " Normalized mass matrix: \n     I     J     MASS(I,J)/RHO\n";
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      std::snprintf(buf, sizeof buf, "%6d%6d  %16.9E\n", i + 1, j + 1, (*db.mass_matrix)(i, j) / db.rho_kg_m3 + 0.0);
      out << buf;
    }
  if (!out) throw InputError(path, "", "write failed");
}

void write_force_control(const std::string& path, const HydroDatabase& db) {
  db.validate();
  std::ofstream out(path);
  if (!out) throw InputError(path, "", "cannot write file");
  char buf[128];
  out << std::filesystem::path(path).filename().string() << " -- written by moorspec (IALTFRC=2, dimensional SI matrices)\n";
  // IOPTN(1..9): .1 .2 .3 .4 .5 .6 .7 .8 .9 as present in the database.
  out << "1 " << (db.excitation_haskind.empty() ? 0 : 1) << ' ' << (db.excitation.empty() ? 0 : 1) << ' '
      << (db.reference_rao.empty() ? 0 : 1) << " 0 0 " << (db.mean_drift_control_surface.empty() ? 0 : 1) << ' '
      << (db.mean_drift_momentum.empty() ? 0 : 1) << ' '
      << (db.mean_drift_pressure.empty() ? 0 : 1) << "   IOPTN(1-9)\n";
  std::snprintf(buf, sizeof buf, "%.10g   RHO\n", db.rho_kg_m3);
  out << buf;
  const Vec3 cg = db.centre_of_gravity_m.value_or(Vec3::Zero());
  std::snprintf(buf, sizeof buf, "%.10g %.10g %.10g   XCG YCG ZCG\n", cg.x(), cg.y(), cg.z());
  out << buf;
  auto matrix = [&](const std::optional<Mat6>& m, const char* flag) {
    out << (m ? 1 : 0) << "   " << flag << "\n";
    if (!m) return;
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < 6; ++c) {
        std::snprintf(buf, sizeof buf, "%s%.15g", c ? " " : "", (*m)(r, c) + 0.0);
        out << buf;
      }
      out << "\n";
    }
  };
  matrix(db.mass_matrix, "IMASS");
  matrix(db.external_damping, "IDAMP");
  matrix(db.external_stiffness, "ISTIF");
  out << "0   NBETAH\n0   NFIELD\n";
  if (!out) throw InputError(path, "", "write failed");
}

void write_database(const std::string& stem, const HydroDatabase& db, const WriteOptions& o) {
  require_valid(o, "wamit write options");
  write_radiation(stem + ".1", db, o);
  if (!db.excitation_haskind.empty()) write_mode_grid(stem + ".2", db, db.excitation_haskind, ModeFile::haskind_2, o);
  if (!db.excitation.empty()) write_mode_grid(stem + ".3", db, db.excitation, ModeFile::diffraction_3, o);
  if (!db.reference_rao.empty()) write_mode_grid(stem + ".4", db, db.reference_rao, ModeFile::rao_4, o);
  if (!db.mean_drift_momentum.empty())
    write_mode_grid(stem + ".8", db, db.mean_drift_momentum, ModeFile::drift_momentum_8, o);
  if (!db.mean_drift_pressure.empty())
    write_mode_grid(stem + ".9", db, db.mean_drift_pressure, ModeFile::drift_pressure_9, o,
                    &db.mean_drift_pressure_body);
  if (!db.mean_drift_control_surface.empty())
    write_mode_grid(stem + ".7", db, db.mean_drift_control_surface, ModeFile::drift_control_surface_7, o);
  if (!db.qtf_difference.empty()) write_qtf(stem + ".12d", db, db.qtf_difference, o);
  if (!db.qtf_sum.empty()) write_qtf(stem + ".12s", db, db.qtf_sum, o);
  if (o.write_mmx) write_mass_matrix_file(stem + ".mmx", db);
  if (db.has_hydrostatics) write_hydrostatics(stem + ".hst", db, o);
  if (db.mass_matrix || db.external_damping || db.external_stiffness) write_force_control(stem + ".frc", db);
  if (o.sidecar) write_sidecar(stem + ".json", *o.sidecar);
}

}  // namespace moorspec::wamit

namespace moorspec::wamit {

bool WriteOptions::is_valid(std::string* why) const {
  return OptionCheck("WriteOptions", why).in_range("significant_digits", significant_digits, 1, 17);
}

}  // namespace moorspec::wamit
