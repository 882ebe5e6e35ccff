// WAMIT numeric-output readers (docs/hydro-format.md; WAMIT v7.4 manual ch. 3 and 15;
// notes/wamit-format.md §2-§6). Writers are in wamit_write.cpp.
#include "moorspec/hydro/wamit.hpp"
#include "moorspec/core/option_check.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "hydro_internal.hpp"
#include "moorspec/core/json_input.hpp"

namespace moorspec::wamit {

using hydro_internal::fmt;

namespace {

constexpr double kTwoPi = 2.0 * units::pi;

// ---------------------------------------------------------------------------------------------
// Tokenizer: free-format numeric rows, Fortran E (and D) exponents, leading text lines skipped
// (NUMHDR = 1 header). A text line after the data has started, a token that is not a number
// (e.g. Fortran overflow "*******") or a NaN/inf value is an InputError naming file and line.

struct Row {
  int line = 0;
  std::vector<double> v;
};

bool parse_number(std::string token, double& out) {
  for (char& c : token)
    if (c == 'D' || c == 'd') c = 'E';  // Fortran double-precision exponent
  const char* begin = token.c_str();
  char* end = nullptr;
  out = std::strtod(begin, &end);
  return end != begin && *end == '\0';
}

std::string line_ref(int line) { return "line " + std::to_string(line); }

[[noreturn]] void fail_line(const std::string& path, int line, const std::string& rule) {
  throw InputError(path, "", line_ref(line) + ": " + rule);
}

// Whitespace-separated tokens of one text line (a trailing '\r' of CRLF files removed first).
std::vector<std::string> split_tokens(std::string& text) {
  if (!text.empty() && text.back() == '\r') text.pop_back();
  std::istringstream ss(text);
  std::vector<std::string> tokens;
  for (std::string t; ss >> t;) tokens.push_back(t);
  return tokens;
}

// Calls on_line(text, line_number) for every line of a text file (numbered from 1); InputError
// when the file cannot be opened. The one reading loop of the WAMIT row files and the .frc file.
template <typename OnLine>
void for_each_line(const std::string& path, OnLine&& on_line) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open file");
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) on_line(text, line);
}

std::vector<Row> read_rows(const std::string& path, std::size_t min_cols, std::size_t max_cols,
                           const char* layout) {
  std::vector<Row> rows;
  for_each_line(path, [&](std::string& text, int line) {
    const std::vector<std::string> tokens = split_tokens(text);
    if (tokens.empty()) return;
    double first = 0;
    if (!parse_number(tokens[0], first)) {
      if (rows.empty()) return;  // header line(s) before the data (NUMHDR = 1)
      fail_line(path, line, "expected a numeric row (" + std::string(layout) + "), found text '" +
                                text.substr(0, 60) + "'");
    }
    if (tokens.size() < min_cols || tokens.size() > max_cols)
      fail_line(path, line, "expected " + std::to_string(min_cols) +
                                (min_cols == max_cols ? "" : " or " + std::to_string(max_cols)) +
                                " columns (" + layout + "), found " + std::to_string(tokens.size()));
    Row r;
    r.line = line;
    for (std::size_t c = 0; c < tokens.size(); ++c) {
      double v = 0;
      if (!parse_number(tokens[c], v))
        fail_line(path, line, "column " + std::to_string(c + 1) + ": '" + tokens[c] + "' is not a number");
      if (!std::isfinite(v))
        fail_line(path, line, "column " + std::to_string(c + 1) + ": value '" + tokens[c] +
                                  "' is not finite (NaN or inf in the file)");
      r.v.push_back(v);
    }
    rows.push_back(std::move(r));
  });
  if (rows.empty()) throw InputError(path, "", "no numeric rows (expected " + std::string(layout) + ")");
  return rows;
}

// ---------------------------------------------------------------------------------------------

int integer_column(const std::string& path, const Row& r, std::size_t c, const char* name) {
  const double v = r.v[c];
  if (v != std::round(v) || std::abs(v) > 1e6)
    fail_line(path, r.line, std::string(name) + " must be an integer, found " + fmt(v));
  return static_cast<int>(v);
}

// Maps a WAMIT mode index to the 0-based mode of the requested body, or -1 when the index
// belongs to another body (or a generalised mode beyond it).
int local_mode(int index, int body) {
  const int first = 6 * (body - 1) + 1;
  if (index < first || index > first + 5) return -1;
  return index - first;
}

enum class Limit { finite, zero, infinite };

// First column -> omega. WAMIT: PER > 0 period [s]; PER < 0 -> omega = 0; PER = 0 -> omega = inf
// (the same special values are kept when the column holds omega, see docs/hydro-format.md).
Limit column_to_omega(const std::string& path, const Row& r, FirstColumn fc, double& omega) {
  const double v = r.v[0];
  if (v < 0) {
    omega = 0;
    return Limit::zero;
  }
  if (v == 0) {
    omega = INFINITY;
    return Limit::infinite;
  }
  omega = fc == FirstColumn::period_s ? kTwoPi / v : v;
  if (!std::isfinite(omega) || omega <= 0) fail_line(path, r.line, "bad period/frequency " + fmt(v));
  return Limit::finite;
}

void check_options(const ReadOptions& o, const std::string& path) {
  auto positive = [&](double v, const char* name, const char* unit) {
    if (!(std::isfinite(v) && v > 0))
      throw InputError(path, "", std::string("read option ") + name + " must be finite and > 0 " + unit +
                                     ", got " + fmt(v));
  };
  positive(o.ulen_m, "ulen_m", "[m]");
  positive(o.rho_kg_m3, "rho_kg_m3", "[kg/m^3]");
  positive(o.g_m_s2, "g_m_s2", "[m/s^2]");
  if (o.body < 1) throw InputError(path, "", "read option body must be >= 1");
  if (!(std::isnan(o.water_depth_m) || o.water_depth_m > 0))
    throw InputError(path, "", "read option water_depth_m must be > 0 m or +inf, got " + fmt(o.water_depth_m));
}

double wrap_deg(double d) {
  double w = std::fmod(d, 360.0);
  if (w < 0) w += 360.0;
  if (w >= 360.0 - 1e-9) w = 0.0;
  return w;
}

}  // namespace

// --- scaling (notes §3) ----------------------------------------------------------------------

int mode_class(int wamit_index) {
  const int i = std::abs(wamit_index);
  return ((i - 1) % 6) < 3 ? 1 : 2;
}
static int rot(int i) { return mode_class(i) == 2 ? 1 : 0; }
double added_mass_scale(int i, int j, double rho, double ulen) {
  return rho * std::pow(ulen, 3 + rot(i) + rot(j));
}
double stiffness_scale(int i, int j, double rho, double g, double ulen) {
  return rho * g * std::pow(ulen, 2 + rot(i) + rot(j));
}
double excitation_scale(int i, double rho, double g, double ulen) { return rho * g * std::pow(ulen, 2 + rot(i)); }
double rao_scale(int i, double ulen) { return std::pow(ulen, -rot(i)); }
double drift_scale(int i, double rho, double g, double ulen) { return rho * g * std::pow(ulen, 1 + rot(i)); }

// --- .1 --------------------------------------------------------------------------------------

RadiationData read_radiation(const std::string& path, const ReadOptions& o) {
  require_valid(o, "wamit read options");
  check_options(o, path);
  const auto rows = read_rows(path, 4, 5, "PER I J Abar [Bbar]");
  struct Block {
    Mat6 a = Mat6::Zero(), b = Mat6::Zero();
    std::set<int> seen;
  };
  std::map<double, Block> finite;  // keyed by omega
  Block zero, inf;
  bool has_zero = false, has_inf = false;
  for (const Row& r : rows) {
    double omega = 0;
    const Limit lim = column_to_omega(path, r, o.first_column, omega);
    const int ii = integer_column(path, r, 1, "I"), jj = integer_column(path, r, 2, "J");
    if (ii < 1 || jj < 1) fail_line(path, r.line, "mode indices I, J must be >= 1");
    const int i = local_mode(ii, o.body), j = local_mode(jj, o.body);
    if (i < 0 || j < 0) continue;  // other body or generalised mode
    if (lim == Limit::finite && r.v.size() != 5)
      fail_line(path, r.line, "a period row needs 5 columns (PER I J Abar Bbar); only the limit rows "
                              "PER = -1 / 0 have 4");
    Block& blk = lim == Limit::finite ? finite[omega] : (lim == Limit::zero ? zero : inf);
    if (lim == Limit::zero) has_zero = true;
    if (lim == Limit::infinite) has_inf = true;
    if (!blk.seen.insert(i * 6 + j).second)
      fail_line(path, r.line, "duplicate entry for period " + fmt(r.v[0]) + ", (I,J) = (" +
                              std::to_string(ii) + "," + std::to_string(jj) + ")");
    const double scale = added_mass_scale(ii, jj, o.rho_kg_m3, o.ulen_m);
    blk.a(i, j) = scale * r.v[3];                              // A = rho L^k Abar
    if (lim == Limit::finite) blk.b(i, j) = scale * omega * r.v[4];  // B = rho w L^k Bbar
  }
  RadiationData out;
  for (auto& [omega, blk] : finite) {
    out.omega_rad_s.push_back(omega);
    out.added_mass.push_back(blk.a);
    out.radiation_damping.push_back(blk.b);
  }
  if (has_zero) out.added_mass_zero_frequency = zero.a;
  if (has_inf) out.added_mass_infinite_frequency = inf.a;
  if (out.omega_rad_s.empty())
    throw InputError(path, "", "no finite-period rows for body " + std::to_string(o.body));
  return out;
}

// --- .2 .3 .4 .8 .9 --------------------------------------------------------------------------

ModeGridData read_mode_grid(const std::string& path, ModeFile kind, const ReadOptions& o) {
  require_valid(o, "wamit read options");
  check_options(o, path);
  const bool drift = kind == ModeFile::drift_momentum_8 || kind == ModeFile::drift_pressure_9 ||
                     kind == ModeFile::drift_control_surface_7;
  const std::size_t ncol = drift ? 8 : 7;
  const char* layout = drift ? "PER BETA1 BETA2 I |F| phase Re Im" : "PER BETA I |X| phase Re Im";
  if (kind == ModeFile::rao_4 && o.producer == Producer::hams) {
    if (o.hams_rao == HamsRao::reject)
      throw InputError(path, "", "HAMS .4 is not a WAMIT .4 (it holds i*xi/(rho g), HAMS "
                                 "SolveMotion.f90; pitfall 4): use hams_rao = convert or ignore");
    if (o.ulen_m != 1.0)
      throw InputError(path, "", "HAMS .4 conversion assumes ULEN = 1 (HAMS ignores ULEN), got " + fmt(o.ulen_m));
  }
  const auto rows = read_rows(path, ncol, ncol, layout);

  // Headings in degrees -> [0, 360), merged when equal after wrapping (-180 and +180).
  struct Entry {
    double raw_beta_deg;
    Complex value;
    int line;
  };
  std::map<double, std::size_t> omega_index;  // filled after the scan
  std::set<double> omegas;
  std::vector<double> headings_deg;  // unique wrapped
  auto heading_slot = [&](double wrapped) {
    for (std::size_t k = 0; k < headings_deg.size(); ++k)
      if (std::abs(headings_deg[k] - wrapped) < 1e-6 || std::abs(std::abs(headings_deg[k] - wrapped) - 360) < 1e-6)
        return k;
    headings_deg.push_back(wrapped);
    return headings_deg.size() - 1;
  };
  // key: (omega, heading slot, signed mode)
  std::map<std::tuple<double, std::size_t, int>, Entry> entries;
  std::size_t skipped_bidirectional = 0, merged_duplicates = 0;
  std::vector<std::pair<int, Complex>> duplicates;  // (signed mode, first - second)
  std::array<bool, 6> present{}, present_body{};
  for (const Row& r : rows) {
    double omega = 0;
    if (column_to_omega(path, r, o.first_column, omega) != Limit::finite)
      fail_line(path, r.line, "limit rows (PER = -1 or 0) only exist in .1 files");
    const double beta = r.v[1];
    if (drift && std::abs(r.v[2] - beta) > 1e-6) {
      ++skipped_bidirectional;  // multidirectional drift (beta1 != beta2) is not stored
      continue;
    }
    const std::size_t c = drift ? 3 : 2;
    const int idx = integer_column(path, r, c, "I");
    if (idx == 0) fail_line(path, r.line, "mode index I must not be 0");
    if (idx < 0 && kind != ModeFile::drift_pressure_9 && kind != ModeFile::drift_control_surface_7)
      fail_line(path, r.line, "negative mode index " + std::to_string(idx) + " only exists in .7/.9 files");
    const int mode = local_mode(std::abs(idx), o.body);
    if (mode < 0) continue;
    if (kind == ModeFile::drift_momentum_8 && !(mode == 0 || mode == 1 || mode == 5))
      fail_line(path, r.line, ".8 (momentum drift) holds only modes 1, 2, 6, found " + std::to_string(idx));
    const double re = r.v[c + 3], im = r.v[c + 4];
    // The modulus and phase columns repeat Re and Im: they must agree (to 1 % of |X|; the
    // verification data agree to 1e-5), else the row is corrupt and neither can be trusted.
    {
      const double modulus = r.v[c + 1], phase = r.v[c + 2] * units::deg;
      if (!(modulus >= 0.0)) fail_line(path, r.line, "the modulus column must be >= 0, got " + fmt(modulus));
      const double mismatch = std::abs(Complex(re, im) - std::polar(modulus, phase));
      if (!(mismatch <= 0.01 * modulus + 1e-6))
        fail_line(path, r.line, "Re, Im (" + fmt(re) + ", " + fmt(im) + ") disagree with modulus " + fmt(modulus) +
                                    " and phase " + fmt(r.v[c + 2]) + " deg (redundant columns must agree to 1 %)");
    }
    if (!(std::abs(beta) <= 720.0)) fail_line(path, r.line, "heading " + fmt(beta) + " deg is outside [-720, 720] deg");
    double scale = 1.0;
    switch (kind) {
      case ModeFile::haskind_2:
      case ModeFile::diffraction_3: scale = excitation_scale(idx, o.rho_kg_m3, o.g_m_s2, o.ulen_m); break;
      case ModeFile::rao_4: scale = rao_scale(idx, o.ulen_m); break;
      default: scale = drift_scale(idx, o.rho_kg_m3, o.g_m_s2, o.ulen_m); break;
    }
    Complex value = scale * Complex(re, im);
    if (kind == ModeFile::rao_4 && o.producer == Producer::hams)
      value *= Complex(0.0, -o.rho_kg_m3 * o.g_m_s2);  // HAMS value = i xi / (rho g)
    omegas.insert(omega);
    const std::size_t slot = heading_slot(wrap_deg(beta));
    const int signed_mode = idx < 0 ? -(mode + 1) : mode + 1;
    auto key = std::make_tuple(omega, slot, signed_mode);
    auto it = entries.find(key);
    if (it != entries.end()) {
      if (it->second.raw_beta_deg == beta)
        fail_line(path, r.line, "duplicate row for period " + fmt(r.v[0]) + ", heading " + fmt(beta) +
                                " deg, mode " + std::to_string(idx) + " (first on line " +
                                std::to_string(it->second.line) + ")");
      // The same direction written twice (e.g. -180 and +180 deg): keep the first, compare later.
      ++merged_duplicates;
      duplicates.push_back({signed_mode, it->second.value - value});
      continue;
    }
    entries.emplace(key, Entry{beta, value, r.line});
    (idx < 0 ? present_body : present)[mode] = true;
  }
  if (entries.empty()) throw InputError(path, "", "no rows for body " + std::to_string(o.body));

  ModeGridData out;
  out.omega_rad_s.assign(omegas.begin(), omegas.end());
  std::vector<std::size_t> order(headings_deg.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return headings_deg[a] < headings_deg[b]; });
  std::vector<std::size_t> position(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    position[order[k]] = k;
    out.heading_rad.push_back(units::to_rad(headings_deg[order[k]]));
  }
  const std::size_t nh = out.heading_rad.size();
  for (std::size_t f = 0; f < out.omega_rad_s.size(); ++f) omega_index[out.omega_rad_s[f]] = f;
  const std::size_t n = out.omega_rad_s.size() * nh;
  out.table.values.assign(n, Vec6c::Zero());
  out.table.mode_present = present;
  bool any_body = std::any_of(present_body.begin(), present_body.end(), [](bool b) { return b; });
  if (any_body) {
    out.body_axes.values.assign(n, Vec6c::Zero());
    out.body_axes.mode_present = present_body;
  }
  // Every (period, heading) must list the same modes: a missing row would otherwise read as 0.
  std::vector<unsigned> mask(n, 0u);
  unsigned expected_mask = 0u;
  for (int i = 0; i < 6; ++i) {
    if (present[i]) expected_mask |= 1u << i;
    if (present_body[i]) expected_mask |= 1u << (6 + i);
  }
  for (const auto& [key, e] : entries) {
    const auto& [omega, slot, signed_mode] = key;
    const std::size_t flat = omega_index[omega] * nh + position[slot];
    if (signed_mode > 0) {
      out.table.values[flat][signed_mode - 1] = e.value;
      mask[flat] |= 1u << (signed_mode - 1);
    } else {
      out.body_axes.values[flat][-signed_mode - 1] = e.value;
      mask[flat] |= 1u << (6 - signed_mode - 1);
    }
  }
  for (std::size_t flat = 0; flat < n; ++flat)
    if (mask[flat] != expected_mask) {
      std::string missing;
      for (int b = 0; b < 12; ++b)
        if ((expected_mask & ~mask[flat]) & (1u << b))
          missing += (missing.empty() ? "" : ", ") + std::to_string(b < 6 ? b + 1 : -(b - 6 + 1));
      throw InputError(path, "", "incomplete grid: period " + fmt(kTwoPi / out.omega_rad_s[flat / nh]) +
                                     " s, heading " + fmt(units::to_deg(out.heading_rad[flat % nh])) +
                                     " deg has no row for mode(s) " + (missing.empty() ? "all" : missing) +
                                     " (other periods/headings have them)");
    }
  if (skipped_bidirectional > 0)
    out.notes.push_back(path + ": " + std::to_string(skipped_bidirectional) +
                        " rows with beta1 != beta2 (bidirectional drift) not stored");
  double duplicate_mismatch = 0.0;
  if (!duplicates.empty()) {
    // Relative to the largest value of the same class (forces/moments) in the file, so
    // noise-level components (X2 at 180 deg) do not dominate.
    const auto scale = hydro_internal::excitation_class_scales(out.table);
    const auto scale_body = any_body ? hydro_internal::excitation_class_scales(out.body_axes) : scale;
    for (const auto& [signed_mode, diff] : duplicates) {
      const double ref = signed_mode > 0 ? scale[signed_mode - 1] : scale_body[-signed_mode - 1];
      if (ref > 0) duplicate_mismatch = std::max(duplicate_mismatch, std::abs(diff) / ref);
    }
  }
  if (merged_duplicates > 0)
    out.notes.push_back(path + ": " + std::to_string(merged_duplicates) +
                        " rows for a heading also given as its 360 deg equivalent merged (first kept; "
                        "largest difference " + fmt(duplicate_mismatch, 3) + " of the largest value of its class)");
  return out;
}

// --- .10d/.11d/.12d, .10s/.11s/.12s -----------------------------------------------------------

QuadraticTransferFunction read_qtf(const std::string& path, QtfKind kind, const ReadOptions& o) {
  require_valid(o, "wamit read options");
  check_options(o, path);
  const auto rows = read_rows(path, 9, 9, "PER1 PER2 BETA1 BETA2 I |F| phase Re Im");
  QuadraticTransferFunction q;
  q.kind = kind;
  q.source = path;
  // Pass 1: frequencies and headings (wrapped to [0, 360), merged when equal).
  std::vector<double> omegas;
  std::vector<double> headings_deg;
  auto heading_slot = [&](double wrapped) {
    for (std::size_t k = 0; k < headings_deg.size(); ++k) {
      const double d = std::abs(headings_deg[k] - wrapped);
      if (d < 1e-6 || std::abs(d - 360) < 1e-6) return k;
    }
    headings_deg.push_back(wrapped);
    return headings_deg.size() - 1;
  };
  struct Parsed {
    double w1, w2;
    std::size_t b1, b2;
    int mode;
    Complex value;
    int line;
  };
  std::vector<Parsed> parsed;
  parsed.reserve(rows.size());
  std::size_t skipped_negative = 0, skipped_other_body = 0;
  for (const Row& r : rows) {
    double w1 = 0, w2 = 0;
    Row second = r;
    second.v[0] = r.v[1];
    if (column_to_omega(path, r, o.first_column, w1) != Limit::finite ||
        column_to_omega(path, second, o.first_column, w2) != Limit::finite)
      fail_line(path, r.line, "PER1 and PER2 must be finite periods > 0 (limit rows only exist in .1 files)");
    const int idx = integer_column(path, r, 4, "I");
    if (idx == 0) fail_line(path, r.line, "mode index I must not be 0");
    if (idx < 0) {
      ++skipped_negative;
      continue;
    }
    const int mode = local_mode(idx, o.body);
    if (mode < 0) {
      ++skipped_other_body;
      continue;
    }
    // F = rho g L^(1 + [rot]) Fbar per unit amplitude product (notes/wamit-format.md §3).
    const Complex value = drift_scale(idx, o.rho_kg_m3, o.g_m_s2, o.ulen_m) * Complex(r.v[7], r.v[8]);
    parsed.push_back({w1, w2, heading_slot(wrap_deg(r.v[2])), heading_slot(wrap_deg(r.v[3])), mode, value, r.line});
    omegas.push_back(w1);
    omegas.push_back(w2);
  }
  if (parsed.empty()) throw InputError(path, "", "no QTF rows for body " + std::to_string(o.body));
  std::sort(omegas.begin(), omegas.end());
  for (double w : omegas)
    if (q.omega_rad_s.empty() || w > q.omega_rad_s.back() * (1 + 1e-9)) q.omega_rad_s.push_back(w);
  const std::size_t n = q.omega_rad_s.size();
  auto omega_index = [&](double w) {
    auto it = std::lower_bound(q.omega_rad_s.begin(), q.omega_rad_s.end(), w * (1 - 1e-9));
    return static_cast<std::size_t>(it - q.omega_rad_s.begin());
  };
  // Headings ascending; pairs in order of first appearance.
  std::vector<std::size_t> order(headings_deg.size()), position(headings_deg.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return headings_deg[a] < headings_deg[b]; });
  for (std::size_t k = 0; k < order.size(); ++k) {
    position[order[k]] = k;
    q.heading_rad.push_back(units::to_rad(headings_deg[order[k]]));
  }
  auto pair_index = [&](std::size_t b1, std::size_t b2) {
    for (std::size_t p = 0; p < q.heading_pairs.size(); ++p)
      if (q.heading_pairs[p][0] == b1 && q.heading_pairs[p][1] == b2) return p;
    q.heading_pairs.push_back({b1, b2});
    return q.heading_pairs.size() - 1;
  };
  for (const Parsed& e : parsed) pair_index(position[e.b1], position[e.b2]);
  // Every pair must have its partner (b2, b1) to complete the square.
  const std::size_t np_stored = q.heading_pairs.size();
  for (std::size_t p = 0; p < np_stored; ++p) pair_index(q.heading_pairs[p][1], q.heading_pairs[p][0]);
  const std::size_t np = q.heading_pairs.size();

  // Pass 2: values. line_of[] remembers where each (p, i, j, mode) came from (0 = not stored).
  q.values.assign(np * n * n, Vec6c::Zero());
  std::vector<int> line_of(np * n * n * 6, 0);
  std::array<bool, 6> present{};
  for (const Parsed& e : parsed) {
    const std::size_t p = pair_index(position[e.b1], position[e.b2]);
    const std::size_t flat = q.flat_index(p, omega_index(e.w1), omega_index(e.w2));
    int& line = line_of[flat * 6 + e.mode];
    if (line != 0)
      fail_line(path, e.line, "duplicate row for (PER1, PER2, BETA1, BETA2, I) (first on line " +
                                  std::to_string(line) + ")");
    line = e.line;
    q.values[flat][e.mode] = e.value;
    present[e.mode] = true;
  }
  q.mode_present = present;
  // Scale per mode for the partner-consistency check.
  std::array<double, 6> scale{};
  for (const Vec6c& v : q.values)
    for (int m = 0; m < 6; ++m) scale[m] = std::max(scale[m], std::abs(v[m]));
  // Completion and consistency: F-(w2, w1, b2, b1) = conj F-(w1, w2, b1, b2); F+ unchanged.
  q.stored.assign(np * n * n, false);
  std::size_t completed = 0;
  double worst_partner = 0.0;
  for (std::size_t p = 0; p < np; ++p) {
    const std::size_t partner = pair_index(q.heading_pairs[p][1], q.heading_pairs[p][0]);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) {
        const std::size_t flat = q.flat_index(p, i, j), twin = q.flat_index(partner, j, i);
        bool any_stored = false;
        for (int m = 0; m < 6; ++m) {
          if (!present[m]) continue;
          const int here = line_of[flat * 6 + m], there = line_of[twin * 6 + m];
          if (here != 0) any_stored = true;
          const Complex mirrored = kind == QtfKind::difference ? std::conj(q.values[twin][m]) : q.values[twin][m];
          if (flat == twin) {
            // Diagonal of an equal-heading pair: its own partner. A difference QTF should be real
            // there (mean drift); a small imaginary part is kept as read and measured by
            // check_qtf_diagonal, not treated as an error.
            if (here == 0) throw InputError(path, "", "incomplete QTF: no diagonal row for PER1 = PER2 = " +
                                                          fmt(kTwoPi / q.omega_rad_s[i]) + " s, mode " +
                                                          std::to_string(m + 1));
          } else if (here != 0 && there != 0) {
            const double d = scale[m] > 0 ? std::abs(q.values[flat][m] - mirrored) / scale[m] : 0.0;
            worst_partner = std::max(worst_partner, d);
            if (d > 1e-3)
              throw InputError(path, "", "lines " + std::to_string(here) + " and " + std::to_string(there) +
                                             ": the (w1, w2) entry and its partner (w2, w1) of mode " +
                                             std::to_string(m + 1) + " violate " +
                                             (kind == QtfKind::difference ? "F(w2,w1) = conj F(w1,w2)"
                                                                          : "F(w2,w1) = F(w1,w2)") +
                                             " by " + fmt(d, 3) + " of the mode's largest |F|");
          } else if (here == 0 && there != 0) {
            q.values[flat][m] = mirrored;
            ++completed;
          } else if (here == 0 && there == 0) {
            const double per1 = kTwoPi / q.omega_rad_s[i], per2 = kTwoPi / q.omega_rad_s[j];
            throw InputError(path, "", "incomplete QTF: no row for PER1 = " + fmt(per1) + " s, PER2 = " + fmt(per2) +
                                           " s, BETA1 = " + fmt(units::to_deg(q.heading_rad[q.heading_pairs[p][0]])) +
                                           " deg, BETA2 = " + fmt(units::to_deg(q.heading_rad[q.heading_pairs[p][1]])) +
                                           " deg, mode " + std::to_string(m + 1) + " nor for its (w2, w1) partner");
          }
        }
        q.stored[flat] = any_stored;
      }
  }
  (void)worst_partner;
  if (completed > 0)
    q.source += " (" + std::to_string(completed) + " entries completed from their (w2, w1) partner by " +
                (kind == QtfKind::difference ? "F(w2,w1) = conj F(w1,w2))" : "F(w2,w1) = F(w1,w2))");
  if (skipped_negative > 0)
    q.source += " (" + std::to_string(skipped_negative) + " rows with negative mode index skipped)";
  (void)skipped_other_body;
  try {
    q.validate();
  } catch (const ModelError& e) {
    throw InputError(path, "", e.what());
  }
  return q;
}

// --- .mmx ------------------------------------------------------------------------------------

namespace {

// Trailing numbers of a text line after the last ':' or ')' (labels such as
// "Center of Gravity:  (Xg,Yg,Zg)  x y z" put the numbers last).
std::vector<double> trailing_numbers(const std::string& path, int line, const std::string& text, std::size_t count) {
  std::istringstream ss(text);
  std::vector<std::string> tokens;
  for (std::string t; ss >> t;) tokens.push_back(t);
  std::vector<double> v;
  for (std::size_t k = tokens.size(); k-- > 0 && v.size() < count;) {
    double x = 0;
    if (!parse_number(tokens[k], x)) break;
    if (!std::isfinite(x)) fail_line(path, line, "value '" + tokens[k] + "' is not finite");
    v.insert(v.begin(), x);
  }
  if (v.size() != count)
    fail_line(path, line, "expected " + std::to_string(count) + " numbers at the end of '" + text.substr(0, 60) + "'");
  return v;
}

// Number following `label` on the line (e.g. "Gravity:" or "NBODY =").
double number_after(const std::string& path, int line, const std::string& text, const std::string& label) {
  const std::size_t at = text.find(label);
  std::istringstream ss(text.substr(at + label.size()));
  std::string t;
  double x = 0;
  if (!(ss >> t) || !parse_number(t, x) || !std::isfinite(x))
    fail_line(path, line, "expected a number after '" + label + "'");
  return x;
}

bool contains_nocase(const std::string& text, const std::string& what) {
  std::string a, b;
  for (char c : text) a += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (char c : what) b += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return a.find(b) != std::string::npos;
}

}  // namespace

MassMatrixFileData read_mass_matrix_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open file");
  MassMatrixFileData d;
  enum class Block { none, mass, external };
  Block block = Block::none;
  std::set<int> seen;
  Mat6 mass = Mat6::Zero();
  std::array<Mat6, 3> ext{Mat6::Zero(), Mat6::Zero(), Mat6::Zero()};
  auto close_block = [&](int line) {
    if (block == Block::none) return;
    if (d.bodies.empty()) fail_line(path, line, "matrix block before any 'for body N =' line");
    if (seen.size() != 36)
      throw InputError(path, "", "body " + std::to_string(d.bodies.back().number) + ": matrix block ending before line " +
                                     std::to_string(line) + " has " + std::to_string(seen.size()) +
                                     " of the 36 (I, J) entries of modes 1..6");
    if (block == Block::mass) d.bodies.back().normalised_mass = mass;
    else d.bodies.back().external_matrices_as_written = ext;
    block = Block::none;
    seen.clear();
  };
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    const std::vector<std::string> tokens = split_tokens(text);
    if (tokens.empty()) continue;
    double first = 0;
    const bool numeric = parse_number(tokens[0], first);
    if (numeric) {
      if (block == Block::none) fail_line(path, line, "numeric row outside a matrix block");
      const std::size_t ncol = block == Block::mass ? 3 : 5;
      if (tokens.size() != ncol)
        fail_line(path, line, "expected " + std::to_string(ncol) + " columns (" +
                                  (block == Block::mass ? "I J MASS(I,J)/RHO" : "I J mass damping stiffness") +
                                  "), found " + std::to_string(tokens.size()));
      Row r;
      r.line = line;
      for (const std::string& t : tokens) {
        double v = 0;
        if (!parse_number(t, v) || !std::isfinite(v)) fail_line(path, line, "'" + t + "' is not a finite number");
        r.v.push_back(v);
      }
      const int i = integer_column(path, r, 0, "I"), j = integer_column(path, r, 1, "J");
      if (i < 1 || j < 1) fail_line(path, line, "mode indices I, J must be >= 1");
      if (i > 6 || j > 6) continue;  // generalised modes: not part of the rigid-body 6x6
      if (!seen.insert((i - 1) * 6 + (j - 1)).second)
        fail_line(path, line, "duplicate entry (I,J) = (" + std::to_string(i) + "," + std::to_string(j) + ")");
      if (block == Block::mass) mass(i - 1, j - 1) = r.v[2];
      else
        for (int k = 0; k < 3; ++k) ext[k](i - 1, j - 1) = r.v[2 + k];
      continue;
    }
    // Text line: a label or a column header.
    if (contains_nocase(text, "mass matrix")) {
      close_block(line);
      block = Block::mass;
      mass.setZero();
    } else if (contains_nocase(text, "external force matrices")) {
      close_block(line);
      block = Block::external;
      for (Mat6& m : ext) m.setZero();
    } else if (contains_nocase(text, "for body N =")) {
      close_block(line);
      MassMatrixFileData::Body b;
      b.number = static_cast<int>(number_after(path, line, text, "N ="));
      if (text.find("IALTFRCN =") != std::string::npos)
        b.ialtfrcn = static_cast<int>(number_after(path, line, text, "IALTFRCN ="));
      d.bodies.push_back(b);
    } else if (text.find("Gravity:") != std::string::npos && !contains_nocase(text, "Center of Gravity")) {
      close_block(line);
      d.gravity_m_s2 = number_after(path, line, text, "Gravity:");
      if (text.find("Length scale:") != std::string::npos)
        d.length_scale_m = number_after(path, line, text, "Length scale:");
    } else if (text.find("NBODY =") != std::string::npos) {
      close_block(line);
      d.body_count = static_cast<int>(number_after(path, line, text, "NBODY ="));
      if (text.find("IALTFRC =") != std::string::npos)
        d.ialtfrc = static_cast<int>(number_after(path, line, text, "IALTFRC ="));
    } else if (contains_nocase(text, "Volumes")) {
      close_block(line);
      if (d.bodies.empty()) fail_line(path, line, "volumes before any 'for body N =' line");
      const auto v = trailing_numbers(path, line, text, 3);
      d.bodies.back().volumes_m3 = Vec3(v[0], v[1], v[2]);
    } else if (contains_nocase(text, "Center of Buoyancy")) {
      close_block(line);
      if (d.bodies.empty()) fail_line(path, line, "centre of buoyancy before any 'for body N =' line");
      const auto v = trailing_numbers(path, line, text, 3);
      d.bodies.back().centre_of_buoyancy_m = Vec3(v[0], v[1], v[2]);
    } else if (contains_nocase(text, "Center of Gravity")) {
      close_block(line);
      if (d.bodies.empty()) fail_line(path, line, "centre of gravity before any 'for body N =' line");
      const auto v = trailing_numbers(path, line, text, 3);
      d.bodies.back().centre_of_gravity_m = Vec3(v[0], v[1], v[2]);
    }
    // Anything else (title, the "I J MASS(I,J)/RHO" column header) is descriptive text.
  }
  close_block(line + 1);
  if (d.bodies.empty()) throw InputError(path, "", "no 'for body N =' block (not a WAMIT .mmx file?)");
  if (d.body_count > 0 && static_cast<int>(d.bodies.size()) != d.body_count)
    throw InputError(path, "", "NBODY = " + std::to_string(d.body_count) + " but " + std::to_string(d.bodies.size()) +
                                   " body blocks found");
  return d;
}

// --- .hst ------------------------------------------------------------------------------------

Mat6 read_hydrostatics(const std::string& path, const ReadOptions& o) {
  require_valid(o, "wamit read options");
  check_options(o, path);
  const auto rows = read_rows(path, 3, 3, "I J Cbar");
  Mat6 c = Mat6::Zero();
  std::set<int> seen;
  for (const Row& r : rows) {
    const int ii = integer_column(path, r, 0, "I"), jj = integer_column(path, r, 1, "J");
    if (ii < 1 || jj < 1) fail_line(path, r.line, "mode indices I, J must be >= 1");
    const int i = local_mode(ii, o.body), j = local_mode(jj, o.body);
    if (i < 0 || j < 0) continue;
    if (!seen.insert(i * 6 + j).second)
      fail_line(path, r.line, "duplicate entry (I,J) = (" + std::to_string(ii) + "," + std::to_string(jj) + ")");
    c(i, j) = stiffness_scale(ii, jj, o.rho_kg_m3, o.g_m_s2, o.ulen_m) * r.v[2];  // C = rho g L^k Cbar
  }
  // A truncated file would leave heave, roll and pitch stiffness silently zero: WAMIT writes
  // every (I, J), zeros included, so the three restoring entries must be there.
  for (int m : {2, 3, 4})
    if (!seen.count(m * 6 + m))
      throw InputError(path, "", "no entry (I,J) = (" + std::to_string(m + 1) + "," + std::to_string(m + 1) + ") (" +
                                     kModeNames[m] + " stiffness): the file is truncated or not a .hst");
  return c;
}

// --- .frc ------------------------------------------------------------------------------------

namespace {

struct FrcLine {
  int line = 0;
  std::vector<double> v;  // leading numeric tokens (a trailing comment is ignored)
};

std::vector<FrcLine> read_frc_lines(const std::string& path) {
  std::vector<FrcLine> out;
  for_each_line(path, [&](std::string& text, int line) {
    if (line == 1) return;  // title line
    FrcLine fl;
    fl.line = line;
    // split_tokens drops a CRLF file's '\r': left on the last token it stopped the number there.
    for (const std::string& t : split_tokens(text)) {
      double v = 0;
      if (!parse_number(t, v)) break;
      if (!std::isfinite(v)) fail_line(path, line, "value '" + t + "' is not finite");
      fl.v.push_back(v);
    }
    if (!fl.v.empty()) out.push_back(fl);
  });
  return out;
}

}  // namespace

ForceControlData read_force_control(const std::string& path, std::optional<double> mass_kg) {
  const auto lines = read_frc_lines(path);
  std::size_t pos = 0;
  auto next = [&](std::size_t count, const char* what) -> const FrcLine& {
    if (pos >= lines.size())
      throw InputError(path, "", std::string("file ends before ") + what);
    const FrcLine& l = lines[pos++];
    if (l.v.size() < count)
      fail_line(path, l.line, std::string("expected ") + std::to_string(count) + " numbers (" + what +
                                  "), found " + std::to_string(l.v.size()));
    return l;
  };
  auto matrix = [&](const char* what) {
    Mat6 m;
    for (int r = 0; r < 6; ++r) {
      const FrcLine& l = next(6, what);
      for (int c = 0; c < 6; ++c) m(r, c) = l.v[c];
    }
    return m;
  };
  ForceControlData d;
  next(1, "IOPTN");
  if (lines.size() < 4) throw InputError(path, "", "too short for a .frc file");
  // IALTFRC = 2: RHO / XCG(3) / IMASS(1) ...; IALTFRC = 1: VCG / XPRDCT rows of 3 numbers.
  d.ialtfrc = lines[pos + 2].v.size() >= 3 ? 1 : 2;
  if (d.ialtfrc == 2) {
    d.rho_kg_m3 = next(1, "RHO").v[0];
    const FrcLine& cg = next(3, "XCG YCG ZCG");
    d.centre_of_gravity_m = Vec3(cg.v[0], cg.v[1], cg.v[2]);
    auto flag = [&](const char* what) {
      const FrcLine& l = next(1, what);
      const double v = l.v[0];
      if (v != 0 && v != 1) fail_line(path, l.line, std::string(what) + " must be 0 or 1, found " + fmt(v));
      return v == 1;
    };
    if (flag("IMASS")) {
      d.mass_matrix = matrix("mass matrix row");
      // An all-zero (or negative) mass would give the RAOs of a massless body without a word.
      const Mat6& m = *d.mass_matrix;
      for (int k = 0; k < 6; ++k)
        if (!(m(k, k) > 0.0))
          throw InputError(path, "", "mass matrix diagonal entry (" + std::to_string(k + 1) + "," + std::to_string(k + 1) +
                                         ") = " + fmt(m(k, k)) + ": every diagonal entry must be > 0 (IMASS = 1)");
    }
    if (flag("IDAMP")) d.external_damping = matrix("external damping row");
    if (flag("ISTIF")) d.external_stiffness = matrix("external stiffness row");
  } else {
    const double vcg = next(1, "VCG").v[0];
    d.centre_of_gravity_m = Vec3(0, 0, vcg);
    Mat3 r;
    for (int i = 0; i < 3; ++i) {
      const FrcLine& l = next(3, "XPRDCT row");
      for (int j = 0; j < 3; ++j) r(i, j) = l.v[j];
    }
    d.radii_of_gyration_m = r;
    if (mass_kg) {
      // WAMIT manual §3 (IALTFRC = 1): I_ij = m r_ij |r_ij| about the body axes, CoG at
      // (0, 0, VCG); rigid-body mass matrix M = [m I, -m [c]x; m [c]x, I].
      const double m = *mass_kg;
      Mat6 mm = Mat6::Zero();
      mm.topLeftCorner<3, 3>() = m * Mat3::Identity();
      mm.topRightCorner<3, 3>() = -m * skew(d.centre_of_gravity_m);
      mm.bottomLeftCorner<3, 3>() = m * skew(d.centre_of_gravity_m);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) mm(3 + i, 3 + j) = m * r(i, j) * std::abs(r(i, j));
      d.mass_matrix = mm;
    }
  }
  return d;
}

// --- sidecar ---------------------------------------------------------------------------------

Sidecar read_sidecar(const std::string& path) {
  const nlohmann::json j = parse_json_file(path);
  JsonView root(j, path);
  root.expect_object();
  root.allow_only({"water_depth_m", "draft_m", "displacement_t", "hull", "solver", "solver_version", "ulen_m",
                   "rho_kg_m3", "g_m_s2", "port_starboard_symmetric", "notes", "displaced_volume_m3",
                   "centre_of_gravity_m", "centre_of_buoyancy_m"});
  Sidecar s;
  if (!root.has("water_depth_m")) root.fail_at("water_depth_m", "required: water depth [m] or \"infinite\"");
  const JsonView depth = root.at("water_depth_m");
  if (depth.value().is_string()) {
    if (depth.value().get<std::string>() != "infinite")
      depth.fail("expected a depth [m] > 0 or the string \"infinite\"");
    s.water_depth_m = INFINITY;
  } else {
    s.water_depth_m = depth.as_number("m", 1e-3, 1e5);
  }
  s.draft_m = root.optional_number("draft_m", "m", 0.0, 100.0);
  s.displacement_t = root.optional_number("displacement_t", "t", 0.0, 1e7);
  s.displaced_volume_m3 = root.optional_number("displaced_volume_m3", "m^3", 0.0, 1e8);
  if (root.has("centre_of_gravity_m")) {
    const auto v = root.numbers("centre_of_gravity_m", 3, "m", -1e4, 1e4);
    s.centre_of_gravity_m = Vec3(v[0], v[1], v[2]);
  }
  if (root.has("centre_of_buoyancy_m")) {
    const auto v = root.numbers("centre_of_buoyancy_m", 3, "m", -1e4, 1e4);
    s.centre_of_buoyancy_m = Vec3(v[0], v[1], v[2]);
  }
  s.hull = root.string_or("hull", "");
  s.solver = root.string_or("solver", "");
  s.solver_version = root.string_or("solver_version", "");
  s.ulen_m = root.number_or("ulen_m", 1.0, "m", 1e-6, 1e6);
  s.rho_kg_m3 = root.number_or("rho_kg_m3", units::rho_seawater_kg_m3, "kg/m^3", 500, 2000);
  s.g_m_s2 = root.number_or("g_m_s2", units::gravity_m_s2, "m/s^2", 9.7, 9.9);
  s.port_starboard_symmetric = root.boolean_or("port_starboard_symmetric", false);
  s.notes = root.string_or("notes", "");
  return s;
}

void write_sidecar(const std::string& path, const Sidecar& s) {
  nlohmann::json j;
  if (std::isinf(s.water_depth_m))
    j["water_depth_m"] = "infinite";
  else
    j["water_depth_m"] = s.water_depth_m;
  if (s.draft_m) j["draft_m"] = *s.draft_m;
  if (s.displacement_t) j["displacement_t"] = *s.displacement_t;
  if (s.displaced_volume_m3) j["displaced_volume_m3"] = *s.displaced_volume_m3;
  if (s.centre_of_gravity_m)
    j["centre_of_gravity_m"] = {s.centre_of_gravity_m->x(), s.centre_of_gravity_m->y(), s.centre_of_gravity_m->z()};
  if (s.centre_of_buoyancy_m)
    j["centre_of_buoyancy_m"] = {s.centre_of_buoyancy_m->x(), s.centre_of_buoyancy_m->y(),
                                 s.centre_of_buoyancy_m->z()};
  j["hull"] = s.hull;
  j["solver"] = s.solver;
  j["solver_version"] = s.solver_version;
  j["ulen_m"] = s.ulen_m;
  j["rho_kg_m3"] = s.rho_kg_m3;
  j["g_m_s2"] = s.g_m_s2;
  j["port_starboard_symmetric"] = s.port_starboard_symmetric;
  if (!s.notes.empty()) j["notes"] = s.notes;
  std::ofstream out(path);
  if (!out) throw InputError(path, "", "cannot write file");
  out << j.dump(2) << "\n";
}

// --- database --------------------------------------------------------------------------------

namespace {

bool exists(const std::string& p) { return std::filesystem::is_regular_file(p); }

// HBOT from an IALTPOT = 2 .pot (title line, then HBOT). Skipped when the .cfg selects
// another .pot layout (IALTPOT = 1 files start differently).
std::optional<double> depth_from_pot(const std::string& stem) {
  const std::string pot = stem + ".pot", cfg = stem + ".cfg";
  if (!exists(pot)) return std::nullopt;
  if (exists(cfg)) {
    std::ifstream in(cfg);
    std::string line;
    while (std::getline(in, line)) {
      std::string u;
      for (char c : line)
        if (!std::isspace(static_cast<unsigned char>(c))) u += static_cast<char>(std::toupper(c));
      if (u.rfind("IALTPOT=", 0) == 0 && u.rfind("IALTPOT=2", 0) != 0) return std::nullopt;
    }
  }
  std::ifstream in(pot);
  std::string title, line;
  if (!std::getline(in, title) || !std::getline(in, line)) return std::nullopt;
  std::istringstream ss(line);
  std::string tok;
  double hbot = 0;
  if (!(ss >> tok) || !parse_number(tok, hbot) || !std::isfinite(hbot) || hbot == 0) return std::nullopt;
  return hbot < 0 ? INFINITY : hbot;
}

bool same_grid(const std::vector<double>& a, const std::vector<double>& b, double tol) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::abs(a[i] - b[i]) > tol * std::max(std::abs(a[i]), 1e-12)) return false;
  return true;
}

}  // namespace

HydroDatabase read_database(const std::string& stem, const ReadOptions& options) {
  require_valid(options, "wamit read options");
  ReadOptions o = options;
  const std::string f1 = stem + ".1";
  check_options(o, f1);
  if (!exists(f1)) throw InputError(f1, "", "database needs the radiation file " + f1 + " (not found)");
  HydroDatabase db;
  db.source = stem;
  db.ulen_m = o.ulen_m;
  db.rho_kg_m3 = o.rho_kg_m3;
  db.g_m_s2 = o.g_m_s2;

  std::optional<Sidecar> sidecar;
  if (exists(stem + ".json")) {
    sidecar = read_sidecar(stem + ".json");
    auto mismatch = [&](double file_value, double option_value, const char* key, const char* unit) {
      if (std::abs(file_value - option_value) > 1e-9 * std::abs(option_value))
        throw InputError(stem + ".json", std::string("/") + key,
                         std::string(key) + " = " + fmt(file_value) + " " + unit + " but the read options give " +
                             fmt(option_value) + ": pass matching options (values are non-dimensional in the files)");
    };
    mismatch(sidecar->ulen_m, o.ulen_m, "ulen_m", "m");
    mismatch(sidecar->rho_kg_m3, o.rho_kg_m3, "rho_kg_m3", "kg/m^3");
    mismatch(sidecar->g_m_s2, o.g_m_s2, "g_m_s2", "m/s^2");
  }
  if (!std::isnan(o.water_depth_m)) {
    db.water_depth_m = o.water_depth_m;
  } else if (sidecar) {
    db.water_depth_m = sidecar->water_depth_m;
  } else if (auto d = depth_from_pot(stem)) {
    db.water_depth_m = *d;
    db.notes.push_back("water depth " + fmt(*d) + " m from " + stem + ".pot (HBOT)");
  }

  RadiationData rad = read_radiation(f1, o);
  db.omega_rad_s = rad.omega_rad_s;
  db.added_mass = std::move(rad.added_mass);
  db.radiation_damping = std::move(rad.radiation_damping);
  db.added_mass_zero_frequency = rad.added_mass_zero_frequency;
  db.added_mass_infinite_frequency = rad.added_mass_infinite_frequency;
  db.zero_frequency_is_true_limit = std::isinf(db.water_depth_m) && db.water_depth_m > 0;
  if (o.producer == Producer::hams && !db.zero_frequency_is_true_limit && db.added_mass_zero_frequency)
    db.notes.push_back(f1 + ": HAMS finite-depth limit rows are deep-water values (pitfall 15)");

  // Mode-grid files must share the .1 frequencies and one heading set.
  auto attach = [&](const std::string& path, ModeFile kind, ModeTable& target, ModeTable* body) {
    if (!exists(path)) return;
    ModeGridData g = read_mode_grid(path, kind, o);
    if (!same_grid(g.omega_rad_s, db.omega_rad_s, 1e-6))
      throw InputError(path, "", "frequencies differ from " + f1 + " (" + std::to_string(g.omega_rad_s.size()) +
                                     " vs " + std::to_string(db.omega_rad_s.size()) +
                                     " finite periods): both files must come from the same run");
    if (db.heading_rad.empty()) {
      db.heading_rad = g.heading_rad;
    } else if (!same_grid(g.heading_rad, db.heading_rad, 1e-9)) {
      throw InputError(path, "", "headings differ from the other numeric files of " + stem);
    }
    target = std::move(g.table);
    if (body) *body = std::move(g.body_axes);
    db.notes.insert(db.notes.end(), g.notes.begin(), g.notes.end());
  };
  attach(stem + ".3", ModeFile::diffraction_3, db.excitation, nullptr);
  attach(stem + ".2", ModeFile::haskind_2, db.excitation_haskind, nullptr);
  if (db.excitation.empty() && !db.excitation_haskind.empty()) {
    db.excitation = db.excitation_haskind;
    db.notes.push_back("no .3: excitation taken from the Haskind .2 file");
  }
  if (o.read_reference_rao && !(o.producer == Producer::hams && o.hams_rao == HamsRao::ignore))
    attach(stem + ".4", ModeFile::rao_4, db.reference_rao, nullptr);
  if (o.read_drift) {
    attach(stem + ".8", ModeFile::drift_momentum_8, db.mean_drift_momentum, nullptr);
    attach(stem + ".9", ModeFile::drift_pressure_9, db.mean_drift_pressure, &db.mean_drift_pressure_body);
    ModeTable control_surface_body;  // .7 negative indices (body axes) are not kept
    attach(stem + ".7", ModeFile::drift_control_surface_7, db.mean_drift_control_surface, &control_surface_body);
    if (!control_surface_body.empty())
      db.notes.push_back(stem + ".7: negative mode indices (moments in body axes) not stored");
  }
  if (o.read_qtf) {
    // Direct method (.12) first, then indirect (.11), then the quadratic part alone (.10).
    auto pick = [&](QtfKind kind, const char* suffix, QuadraticTransferFunction& target) {
      std::vector<std::string> found;
      for (const char* level : {"12", "11", "10"}) {
        const std::string path = stem + "." + level + suffix;
        if (exists(path)) found.push_back(path);
      }
      if (found.empty()) return;
      target = read_qtf(found.front(), kind, o);
      db.notes.push_back(std::string(kind == QtfKind::difference ? "difference" : "sum") + " QTF from " +
                         target.source + ": " + std::to_string(target.frequency_count()) + " frequencies " +
                         fmt(target.omega_rad_s.front(), 4) + " .. " + fmt(target.omega_rad_s.back(), 4) + " rad/s, " +
                         std::to_string(target.heading_pairs.size()) + " heading pair(s)" +
                         (found.size() > 1 ? " (also present, not read: " + found[1] + (found.size() > 2 ? ", " + found[2] : "") + ")" : ""));
    };
    pick(QtfKind::difference, "d", db.qtf_difference);
    pick(QtfKind::sum, "s", db.qtf_sum);
  }

  if (exists(stem + ".hst")) {
    db.hydrostatic_stiffness = read_hydrostatics(stem + ".hst", o);
    db.has_hydrostatics = true;
  }
  if (exists(stem + ".frc")) {
    std::optional<double> mass;
    if (sidecar && sidecar->displacement_t) mass = *sidecar->displacement_t * 1000.0;
    else if (sidecar && sidecar->displaced_volume_m3) mass = *sidecar->displaced_volume_m3 * o.rho_kg_m3;
    const ForceControlData frc = read_force_control(stem + ".frc", mass);
    db.centre_of_gravity_m = frc.centre_of_gravity_m;
    db.mass_matrix = frc.mass_matrix;
    db.external_damping = frc.external_damping;
    db.external_stiffness = frc.external_stiffness;
    if (frc.rho_kg_m3 && std::abs(*frc.rho_kg_m3 - o.rho_kg_m3) > 1e-9 * o.rho_kg_m3)
      db.notes.push_back(stem + ".frc: RHO = " + fmt(*frc.rho_kg_m3) + " differs from the read option rho = " +
                         fmt(o.rho_kg_m3) + " kg/m^3 used to dimensionalise");
  }
  if (o.read_mmx && exists(stem + ".mmx")) {
    const std::string path = stem + ".mmx";
    const MassMatrixFileData mmx = read_mass_matrix_file(path);
    const MassMatrixFileData::Body* body = nullptr;
    for (const auto& b : mmx.bodies)
      if (b.number == o.body) body = &b;
    if (!body) throw InputError(path, "", "no block for body N = " + std::to_string(o.body));
    if (!std::isnan(mmx.length_scale_m) && std::abs(mmx.length_scale_m - o.ulen_m) > 1e-6 * o.ulen_m)
      throw InputError(path, "", "Length scale " + fmt(mmx.length_scale_m) + " m differs from the read option ulen = " +
                                     fmt(o.ulen_m) + " m: pass the ULEN of the run");
    if (!std::isnan(mmx.gravity_m_s2) && std::abs(mmx.gravity_m_s2 - o.g_m_s2) > 1e-6 * o.g_m_s2)
      db.notes.push_back(path + ": Gravity " + fmt(mmx.gravity_m_s2) + " m/s^2 differs from the read option g = " +
                         fmt(o.g_m_s2) + " m/s^2 (the mass matrix does not depend on it)");
    if (body->normalised_mass) {
      if (o.ulen_m != 1.0) {
        db.notes.push_back(path + ": mass matrix not used: its normalisation for ULEN != 1 is not established "
                                  "(header MASS(I,J)/RHO; every public file has ULEN = 1)");
      } else {
        const Mat6 m = o.rho_kg_m3 * *body->normalised_mass;  // MASS(I,J)/RHO -> kg, kg m, kg m^2
        if (db.mass_matrix) {
          const double scale = std::max(db.mass_matrix->cwiseAbs().maxCoeff(), m.cwiseAbs().maxCoeff());
          const double diff = (m - *db.mass_matrix).cwiseAbs().maxCoeff();
          if (scale > 0 && diff > 1e-4 * scale)
            db.notes.push_back("WARNING: mass matrices of " + path + " and " + stem + ".frc differ by " +
                               fmt(diff / scale, 3) + " of the largest |M_ij|; the .mmx one (what WAMIT used) is kept");
        }
        db.mass_matrix = m;
        db.notes.push_back("mass matrix from " + path + " (rho x MASS/RHO, rho = " + fmt(o.rho_kg_m3) + " kg/m^3)");
      }
    }
    if (body->external_matrices_as_written)
      db.notes.push_back(path + ": 'External force matrices' block read but not used (its normalisation is not "
                                "documented in the available sources); external damping/stiffness come from the .frc");
    if (body->centre_of_gravity_m && !db.centre_of_gravity_m) db.centre_of_gravity_m = body->centre_of_gravity_m;
    if (body->centre_of_buoyancy_m) db.centre_of_buoyancy_m = body->centre_of_buoyancy_m;
    if (body->volumes_m3) {
      Vec3 v = *body->volumes_m3;  // VOLX, VOLY, VOLZ: the median, as they differ by discretisation only
      std::sort(v.data(), v.data() + 3);
      db.displaced_volume_m3 = v[1];
    }
  }
  if (sidecar) {
    if (sidecar->centre_of_gravity_m) db.centre_of_gravity_m = sidecar->centre_of_gravity_m;
    if (sidecar->centre_of_buoyancy_m) db.centre_of_buoyancy_m = sidecar->centre_of_buoyancy_m;
    if (sidecar->displaced_volume_m3) db.displaced_volume_m3 = sidecar->displaced_volume_m3;
    if (!sidecar->solver.empty()) db.source += " (" + sidecar->solver + " " + sidecar->solver_version + ")";
  }

  switch (o.symmetry) {
    case Symmetry::symmetric: db.port_starboard_symmetric = true; break;
    case Symmetry::not_symmetric: db.port_starboard_symmetric = false; break;
    case Symmetry::detect: {
      if (sidecar && sidecar->port_starboard_symmetric) {
        db.port_starboard_symmetric = true;
        break;
      }
      // 1 %: genuine WAMIT half-mesh (ISY = 1) runs are symmetric to ~1e-7; HAMS full meshes
      // show ~0.5 % couplings; an asymmetric hull couples at O(10 %) or more.
      constexpr double kDetectTolerance = 1e-2;
      const auto m = hydro_internal::measure_symmetry(db);
      const bool excitation_ok = db.excitation.empty() ||
                                 (std::max(m.excitation_antisymmetric, m.excitation_mirror) >= 0 &&
                                  m.excitation_antisymmetric < kDetectTolerance &&
                                  m.excitation_mirror < kDetectTolerance);
      db.port_starboard_symmetric = m.radiation_coupling < kDetectTolerance && excitation_ok;
      db.notes.push_back(std::string("port/starboard symmetry ") +
                         (db.port_starboard_symmetric ? "detected" : "not detected") +
                         " (A/B coupling " + fmt(m.radiation_coupling, 2) + ", X2/X4/X6 at 0/180 deg " +
                         fmt(m.excitation_antisymmetric, 2) + ", beta vs -beta " + fmt(m.excitation_mirror, 2) + ")");
      break;
    }
  }
  try {
    db.validate();
  } catch (const ModelError& e) {
    throw InputError(stem, "", e.what());
  }
  return db;
}

}  // namespace moorspec::wamit

namespace moorspec::wamit {

bool ReadOptions::is_valid(std::string* why) const {
  // water_depth_m: NaN means "not stated, look in the sidecar"; +inf is deep water.
  return OptionCheck("ReadOptions", why)
      .greater("ulen_m", ulen_m, 0.0)
      .greater("rho_kg_m3", rho_kg_m3, 0.0)
      .greater("g_m_s2", g_m_s2, 0.0)
      .rule(std::isnan(water_depth_m) || water_depth_m > 0.0, "water_depth_m", format_option_value(water_depth_m),
            "must be > 0, +inf (deep water) or NaN (from the files)")
      .in_range("body", body, 1, 1000);
}

}  // namespace moorspec::wamit
