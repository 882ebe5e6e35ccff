// HydroDatabase: invariants, frequency/heading interpolation and port/starboard completion.
#include "moorspec/hydro/hydro.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace moorspec {

namespace {

constexpr double kTwoPi = 2.0 * units::pi;
// Two headings closer than this are the same heading (file round-off of degrees -> rad).
constexpr double kHeadingTolerance_rad = 1e-7;

std::string fmt(double v, int precision = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", precision, v);
  return buf;
}

std::string label(const HydroDatabase& db) { return db.source.empty() ? "hydro database" : db.source; }

double wrap_rad(double beta) {
  double b = std::fmod(beta, kTwoPi);
  if (b < 0) b += kTwoPi;
  if (b >= kTwoPi) b -= kTwoPi;
  return b;
}

bool all_finite(const Mat6& m) { return m.allFinite(); }
bool all_finite(const Vec6c& v) {
  for (int i = 0; i < 6; ++i)
    if (!std::isfinite(v[i].real()) || !std::isfinite(v[i].imag())) return false;
  return true;
}

// Interpolates between two complex values. Modulus/phase keeps |X| between neighbours when
// the phase turns quickly (the incident-wave phase at the origin rotates with k x cos(beta));
// when one end is (numerically) zero the phase is undefined and real/imag is used instead.
Complex interpolate_complex(Complex a, Complex b, double w, ExcitationInterpolation method) {
  if (method == ExcitationInterpolation::real_imag) return (1.0 - w) * a + w * b;
  const double ma = std::abs(a), mb = std::abs(b);
  const double m_max = std::max(ma, mb);
  if (m_max == 0.0) return Complex(0.0, 0.0);
  if (std::min(ma, mb) < 1e-9 * m_max) return (1.0 - w) * a + w * b;
  const double dphi = std::arg(b / a);  // in (-pi, pi]: the shorter arc
  const double modulus = (1.0 - w) * ma + w * mb;
  return std::polar(modulus, std::arg(a) + w * dphi);
}

struct HeadingWeights {
  std::size_t k0 = 0, k1 = 0;
  double w1 = 0.0;
  bool mirrored = false;
};

// Locates a normalised heading among the stored ones: exact hit, interior arc, or the
// wrap-around arc when the table closes the circle. Returns false when not covered.
bool locate_heading(const HydroDatabase& db, double beta, HeadingWeights& out) {
  const auto& h = db.heading_rad;
  const std::size_t n = h.size();
  if (n == 0) return false;
  for (std::size_t k = 0; k < n; ++k) {
    double d = std::abs(h[k] - beta);
    d = std::min(d, kTwoPi - d);
    if (d < kHeadingTolerance_rad) {
      out.k0 = out.k1 = k;
      out.w1 = 0.0;
      return true;
    }
  }
  if (n < 2) return false;
  auto it = std::upper_bound(h.begin(), h.end(), beta);
  if (it != h.begin() && it != h.end()) {
    const std::size_t k1 = static_cast<std::size_t>(it - h.begin());
    out.k0 = k1 - 1;
    out.k1 = k1;
    out.w1 = (beta - h[k1 - 1]) / (h[k1] - h[k1 - 1]);
    return true;
  }
  if (!db.headings_cover_circle()) return false;
  // Wrap-around arc from h[n-1] to h[0] + 2 pi.
  const double span = h[0] + kTwoPi - h[n - 1];
  const double offset = beta >= h[n - 1] ? beta - h[n - 1] : beta + kTwoPi - h[n - 1];
  out.k0 = n - 1;
  out.k1 = 0;
  out.w1 = offset / span;
  return true;
}

HeadingWeights heading_weights_or_throw(const HydroDatabase& db, double beta_rad) {
  if (!std::isfinite(beta_rad))
    throw ModelError(label(db) + ": heading is not finite (" + fmt(beta_rad) + " rad)");
  const double beta = wrap_rad(beta_rad);
  HeadingWeights hw;
  if (locate_heading(db, beta, hw)) return hw;
  if (db.port_starboard_symmetric && locate_heading(db, wrap_rad(kTwoPi - beta), hw)) {
    hw.mirrored = true;
    return hw;
  }
  std::string have;
  for (double b : db.heading_rad) have += (have.empty() ? "" : ", ") + fmt(units::to_deg(b), 5);
  throw ModelError(label(db) + ": heading " + fmt(units::to_deg(beta), 6) +
                   " deg is not covered by the table headings [" + have + "] deg" +
                   (db.port_starboard_symmetric
                        ? " nor by their port/starboard mirror images"
                        : " and the hull is not declared port/starboard symmetric"));
}

Vec6c frequency_interpolated(const HydroDatabase& db, const FrequencyBracket& fb, std::size_t k,
                             ExcitationInterpolation method) {
  const Vec6c& a = db.excitation.values[db.flat_index(fb.lower, k)];
  if (fb.lower == fb.upper || fb.weight_upper == 0.0) return a;
  const Vec6c& b = db.excitation.values[db.flat_index(fb.upper, k)];
  Vec6c out;
  for (int i = 0; i < 6; ++i) out[i] = interpolate_complex(a[i], b[i], fb.weight_upper, method);
  return out;
}

void check_table_size(const HydroDatabase& db, const ModeTable& t, const char* name) {
  if (t.empty()) return;
  const std::size_t expected = db.frequency_count() * db.heading_count();
  if (t.values.size() != expected)
    throw ModelError(label(db) + ": table '" + name + "' has " + std::to_string(t.values.size()) +
                     " entries, expected " + std::to_string(expected) + " (frequencies x headings)");
  for (std::size_t n = 0; n < t.values.size(); ++n)
    if (!all_finite(t.values[n]))
      throw ModelError(label(db) + ": table '" + name + "' has a non-finite value at frequency " +
                       fmt(db.omega_rad_s[n / db.heading_count()]) + " rad/s, heading " +
                       fmt(units::to_deg(db.heading_rad[n % db.heading_count()])) + " deg");
}

}  // namespace

void HydroDatabase::validate() const {
  const std::string who = label(*this);
  auto positive = [&](double v, const char* name) {
    if (!(std::isfinite(v) && v > 0))
      throw ModelError(who + ": " + name + " must be finite and > 0, got " + fmt(v));
  };
  positive(rho_kg_m3, "rho_kg_m3");
  positive(g_m_s2, "g_m_s2");
  positive(ulen_m, "ulen_m");
  if (!(std::isnan(water_depth_m) || water_depth_m > 0))
    throw ModelError(who + ": water depth must be > 0 m (or +inf, or NaN if unknown), got " +
                     fmt(water_depth_m));
  if (omega_rad_s.empty()) throw ModelError(who + ": no frequencies");
  for (std::size_t i = 0; i < omega_rad_s.size(); ++i) {
    const double w = omega_rad_s[i];
    if (!(std::isfinite(w) && w > 0))
      throw ModelError(who + ": frequency " + std::to_string(i) + " must be finite and > 0 rad/s, got " + fmt(w));
    if (i > 0 && !(w > omega_rad_s[i - 1]))
      throw ModelError(who + ": frequencies must be strictly ascending (" + fmt(omega_rad_s[i - 1]) +
                       " then " + fmt(w) + " rad/s)");
  }
  for (std::size_t i = 0; i < heading_rad.size(); ++i) {
    const double b = heading_rad[i];
    if (!(b >= 0 && b < kTwoPi))
      throw ModelError(who + ": heading " + fmt(b) + " rad outside [0, 2 pi)");
    if (i > 0 && !(b > heading_rad[i - 1]))
      throw ModelError(who + ": headings must be strictly ascending");
  }
  if (added_mass.size() != omega_rad_s.size() || radiation_damping.size() != omega_rad_s.size())
    throw ModelError(who + ": added_mass/radiation_damping must have one matrix per frequency (" +
                     std::to_string(omega_rad_s.size()) + "), got " + std::to_string(added_mass.size()) +
                     "/" + std::to_string(radiation_damping.size()));
  for (std::size_t i = 0; i < omega_rad_s.size(); ++i)
    if (!all_finite(added_mass[i]) || !all_finite(radiation_damping[i]))
      throw ModelError(who + ": non-finite A or B at " + fmt(omega_rad_s[i]) + " rad/s");
  auto finite_opt = [&](const std::optional<Mat6>& m, const char* name) {
    if (m && !all_finite(*m)) throw ModelError(who + ": non-finite " + name);
  };
  finite_opt(added_mass_zero_frequency, "A(0)");
  finite_opt(added_mass_infinite_frequency, "A(inf)");
  finite_opt(mass_matrix, "mass matrix");
  finite_opt(external_damping, "external damping");
  finite_opt(external_stiffness, "external stiffness");
  if (!all_finite(hydrostatic_stiffness)) throw ModelError(who + ": non-finite hydrostatics");
  check_table_size(*this, excitation, "excitation");
  check_table_size(*this, excitation_haskind, "excitation_haskind");
  check_table_size(*this, mean_drift_momentum, "mean_drift_momentum");
  check_table_size(*this, mean_drift_pressure, "mean_drift_pressure");
  check_table_size(*this, mean_drift_pressure_body, "mean_drift_pressure_body");
  check_table_size(*this, reference_rao, "reference_rao");
  check_table_size(*this, mean_drift_control_surface, "mean_drift_control_surface");
  if (!qtf_difference.empty()) qtf_difference.validate();
  if (!qtf_sum.empty()) qtf_sum.validate();
  if ((!excitation.empty() || !excitation_haskind.empty()) && heading_rad.empty())
    throw ModelError(who + ": excitation given without headings");
}

FrequencyBracket HydroDatabase::bracket(double omega) const {
  if (omega_rad_s.empty()) throw ModelError(label(*this) + ": no frequencies");
  const double lo = omega_rad_s.front(), hi = omega_rad_s.back();
  // Accept round-off at the ends (periods printed with 7 digits).
  const double slack = 1e-12 * hi;
  if (!std::isfinite(omega) || omega < lo - slack || omega > hi + slack) {
    throw ModelError(label(*this) + ": frequency " + fmt(omega) + " rad/s (period " +
                     fmt(omega > 0 ? kTwoPi / omega : INFINITY) + " s) is outside the database range " +
                     fmt(lo) + " .. " + fmt(hi) + " rad/s (periods " + fmt(kTwoPi / hi) + " .. " +
                     fmt(kTwoPi / lo) + " s)");
  }
  FrequencyBracket fb;
  if (omega <= lo) return fb;
  if (omega >= hi) {
    fb.lower = fb.upper = omega_rad_s.size() - 1;
    return fb;
  }
  const auto it = std::upper_bound(omega_rad_s.begin(), omega_rad_s.end(), omega);
  fb.upper = static_cast<std::size_t>(it - omega_rad_s.begin());
  fb.lower = fb.upper - 1;
  fb.weight_upper = (omega - omega_rad_s[fb.lower]) / (omega_rad_s[fb.upper] - omega_rad_s[fb.lower]);
  return fb;
}

Mat6 HydroDatabase::added_mass_at(double omega) const {
  const FrequencyBracket fb = bracket(omega);
  return (1.0 - fb.weight_upper) * added_mass[fb.lower] + fb.weight_upper * added_mass[fb.upper];
}

Mat6 HydroDatabase::radiation_damping_at(double omega) const {
  const FrequencyBracket fb = bracket(omega);
  return (1.0 - fb.weight_upper) * radiation_damping[fb.lower] +
         fb.weight_upper * radiation_damping[fb.upper];
}

bool HydroDatabase::headings_cover_circle() const {
  const std::size_t n = heading_rad.size();
  if (n < 2) return false;
  double max_gap = 0.0;
  for (std::size_t k = 1; k < n; ++k) max_gap = std::max(max_gap, heading_rad[k] - heading_rad[k - 1]);
  const double wrap_gap = heading_rad[0] + kTwoPi - heading_rad[n - 1];
  return wrap_gap <= max_gap * (1.0 + 1e-9) + kHeadingTolerance_rad;
}

Vec6c HydroDatabase::excitation_at(double omega, double beta_rad, ExcitationInterpolation method) const {
  if (excitation.empty()) throw ModelError(label(*this) + ": no excitation table");
  const FrequencyBracket fb = bracket(omega);
  const HeadingWeights hw = heading_weights_or_throw(*this, beta_rad);
  Vec6c x = frequency_interpolated(*this, fb, hw.k0, method);
  if (hw.k1 != hw.k0 && hw.w1 != 0.0) {
    const Vec6c x1 = frequency_interpolated(*this, fb, hw.k1, method);
    x = (1.0 - hw.w1) * x + hw.w1 * x1;  // headings are close: linear in Re/Im is adequate
  }
  if (hw.mirrored)
    for (int i = 0; i < 6; ++i) x[i] *= kMirrorSigns[i];
  return x;
}

void HydroDatabase::excitation_all_headings(double omega, std::span<Vec6c> out,
                                            ExcitationInterpolation method) const {
  if (excitation.empty()) throw ModelError(label(*this) + ": no excitation table");
  if (out.size() != heading_count())
    throw ModelError(label(*this) + ": excitation_all_headings needs an output of " +
                     std::to_string(heading_count()) + " entries, got " + std::to_string(out.size()));
  const FrequencyBracket fb = bracket(omega);
  for (std::size_t k = 0; k < heading_count(); ++k) out[k] = frequency_interpolated(*this, fb, k, method);
}

HydroDatabase complete_headings_by_symmetry(const HydroDatabase& db) {
  if (!db.port_starboard_symmetric)
    throw ModelError(label(db) + ": heading completion needs a port/starboard symmetric hull "
                     "(port_starboard_symmetric is false)");
  db.validate();
  // Union of stored headings and their mirror images; remember where each comes from.
  struct Origin {
    double beta;
    std::size_t k;
    bool mirrored;
  };
  std::vector<Origin> all;
  for (std::size_t k = 0; k < db.heading_count(); ++k) all.push_back({db.heading_rad[k], k, false});
  for (std::size_t k = 0; k < db.heading_count(); ++k) {
    const double m = wrap_rad(kTwoPi - db.heading_rad[k]);
    bool present = false;
    for (const auto& o : all) {
      double d = std::abs(o.beta - m);
      d = std::min(d, kTwoPi - d);
      if (d < kHeadingTolerance_rad) present = true;
    }
    if (!present) all.push_back({m, k, true});
  }
  std::sort(all.begin(), all.end(), [](const Origin& a, const Origin& b) { return a.beta < b.beta; });

  HydroDatabase out = db;
  out.heading_rad.clear();
  for (const auto& o : all) out.heading_rad.push_back(o.beta);
  const std::size_t n_new = all.size(), n_old = db.heading_count();
  auto remap = [&](const ModeTable& src, ModeTable& dst) {
    if (src.empty()) return;
    dst.values.assign(db.frequency_count() * n_new, Vec6c::Zero());
    for (std::size_t f = 0; f < db.frequency_count(); ++f)
      for (std::size_t k = 0; k < n_new; ++k) {
        Vec6c v = src.values[f * n_old + all[k].k];
        if (all[k].mirrored)
          for (int i = 0; i < 6; ++i) v[i] *= kMirrorSigns[i];
        dst.values[f * n_new + k] = v;
      }
  };
  remap(db.excitation, out.excitation);
  remap(db.excitation_haskind, out.excitation_haskind);
  remap(db.mean_drift_momentum, out.mean_drift_momentum);
  remap(db.mean_drift_pressure, out.mean_drift_pressure);
  remap(db.mean_drift_pressure_body, out.mean_drift_pressure_body);
  remap(db.reference_rao, out.reference_rao);
  remap(db.mean_drift_control_surface, out.mean_drift_control_surface);
  if (n_new != n_old)
    out.notes.push_back("headings completed by port/starboard symmetry: " + std::to_string(n_old) +
                        " -> " + std::to_string(n_new));
  return out;
}

// --- second-order QTF -------------------------------------------------------------------------

int QuadraticTransferFunction::equal_heading_pair(std::size_t k) const {
  for (std::size_t p = 0; p < heading_pairs.size(); ++p)
    if (heading_pairs[p][0] == k && heading_pairs[p][1] == k) return static_cast<int>(p);
  return -1;
}

void QuadraticTransferFunction::validate() const {
  const std::string who = (source.empty() ? std::string("QTF") : source);
  const std::size_t n = omega_rad_s.size();
  if (n == 0) throw ModelError(who + ": QTF without frequencies");
  for (std::size_t i = 0; i < n; ++i)
    if (!(std::isfinite(omega_rad_s[i]) && omega_rad_s[i] > 0) || (i > 0 && !(omega_rad_s[i] > omega_rad_s[i - 1])))
      throw ModelError(who + ": QTF frequencies must be finite, > 0 and strictly ascending (entry " +
                       std::to_string(i) + " = " + fmt(omega_rad_s[i]) + " rad/s)");
  for (std::size_t k = 0; k < heading_rad.size(); ++k)
    if (!(heading_rad[k] >= 0 && heading_rad[k] < kTwoPi) || (k > 0 && !(heading_rad[k] > heading_rad[k - 1])))
      throw ModelError(who + ": QTF headings must be ascending in [0, 2 pi)");
  for (const auto& pr : heading_pairs)
    if (pr[0] >= heading_rad.size() || pr[1] >= heading_rad.size())
      throw ModelError(who + ": QTF heading pair refers to a heading index beyond " +
                       std::to_string(heading_rad.size()));
  const std::size_t expected = heading_pairs.size() * n * n;
  if (values.size() != expected || (!stored.empty() && stored.size() != expected))
    throw ModelError(who + ": QTF holds " + std::to_string(values.size()) + " entries, expected " +
                     std::to_string(expected) + " (pairs x omega^2)");
  for (const Vec6c& v : values)
    if (!all_finite(v)) throw ModelError(who + ": non-finite QTF value");
}

bool QuadraticTransferFunction::covers_heading(double beta, bool symmetric) const {
  const std::vector<double>& h = heading_rad;
  auto covered = [&](double b) {
    // Equal-heading pairs available, in ascending heading order.
    std::vector<double> eq;
    for (std::size_t k = 0; k < h.size(); ++k)
      if (equal_heading_pair(k) >= 0) eq.push_back(h[k]);
    if (eq.empty()) return false;
    for (double e : eq) {
      double d = std::abs(e - b);
      if (std::min(d, kTwoPi - d) < kHeadingTolerance_rad) return true;
    }
    if (eq.size() < 2) return false;
    if (b > eq.front() && b < eq.back()) return true;
    const double wrap_gap = eq.front() + kTwoPi - eq.back();
    double max_gap = 0;
    for (std::size_t k = 1; k < eq.size(); ++k) max_gap = std::max(max_gap, eq[k] - eq[k - 1]);
    return wrap_gap <= max_gap + kHeadingTolerance_rad;
  };
  const double b = wrap_rad(beta);
  return covered(b) || (symmetric && covered(wrap_rad(kTwoPi - b)));
}

Vec6c QuadraticTransferFunction::at(double w1, double w2, double beta, bool symmetric, bool extrapolate) const {
  const std::string who = (source.empty() ? std::string("QTF") : source);
  const std::size_t n = omega_rad_s.size();
  if (n == 0 || heading_pairs.empty()) throw ModelError(who + ": empty QTF");
  // Frequency coordinate -> (lower index, weight), with the extrapolation factor.
  double factor = 1.0;
  auto locate = [&](double w, std::size_t& l, double& t) {
    const double lo = omega_rad_s.front(), hi = omega_rad_s.back(), slack = 1e-12 * hi;
    if (!std::isfinite(w) || ((w < lo - slack || w > hi + slack) && !extrapolate))
      throw ModelError(who + ": frequency " + fmt(w) + " rad/s outside the QTF range " + fmt(lo) + " .. " +
                       fmt(hi) + " rad/s");
    if (n == 1 || w <= lo) {
      l = 0;
      t = 0;
      if (w < lo) factor *= std::max(0.0, w / lo);
      return;
    }
    if (w >= hi) {
      l = n - 2;
      t = 1;
      return;
    }
    const auto it = std::upper_bound(omega_rad_s.begin(), omega_rad_s.end(), w);
    l = static_cast<std::size_t>(it - omega_rad_s.begin()) - 1;
    t = (w - omega_rad_s[l]) / (omega_rad_s[l + 1] - omega_rad_s[l]);
  };
  std::size_t i = 0, j = 0;
  double ti = 0, tj = 0;
  locate(w1, i, ti);
  locate(w2, j, tj);
  factor = std::sqrt(factor);
  const std::size_t i1 = std::min(i + 1, n - 1), j1 = std::min(j + 1, n - 1);
  auto bilinear = [&](std::size_t p) -> Vec6c {
    return ((1 - ti) * (1 - tj)) * values[flat_index(p, i, j)] + ((1 - ti) * tj) * values[flat_index(p, i, j1)] +
           (ti * (1 - tj)) * values[flat_index(p, i1, j)] + (ti * tj) * values[flat_index(p, i1, j1)];
  };
  // Heading: equal-heading pairs, linear (periodic when they close the circle).
  auto at_heading = [&](double b, Vec6c& out) {
    std::vector<std::pair<double, std::size_t>> eq;  // (heading, pair)
    for (std::size_t k = 0; k < heading_rad.size(); ++k) {
      const int p = equal_heading_pair(k);
      if (p >= 0) eq.push_back({heading_rad[k], static_cast<std::size_t>(p)});
    }
    for (const auto& [h, p] : eq) {
      const double d = std::abs(h - b);
      if (std::min(d, kTwoPi - d) < kHeadingTolerance_rad) {
        out = bilinear(p);
        return true;
      }
    }
    if (eq.size() < 2) return false;
    for (std::size_t k = 1; k < eq.size(); ++k)
      if (b > eq[k - 1].first && b < eq[k].first) {
        const double t = (b - eq[k - 1].first) / (eq[k].first - eq[k - 1].first);
        out = (1 - t) * bilinear(eq[k - 1].second) + t * bilinear(eq[k].second);
        return true;
      }
    const double wrap_gap = eq.front().first + kTwoPi - eq.back().first;
    double max_gap = 0;
    for (std::size_t k = 1; k < eq.size(); ++k) max_gap = std::max(max_gap, eq[k].first - eq[k - 1].first);
    if (wrap_gap > max_gap + kHeadingTolerance_rad) return false;
    const double x = b >= eq.back().first ? b - eq.back().first : b + kTwoPi - eq.back().first;
    const double t = x / wrap_gap;
    out = (1 - t) * bilinear(eq.back().second) + t * bilinear(eq.front().second);
    return true;
  };
  const double b = wrap_rad(beta);
  Vec6c out;
  if (at_heading(b, out)) return factor * out;
  if (symmetric && at_heading(wrap_rad(kTwoPi - b), out)) {
    // Both waves mirrored y -> -y: each force/moment component takes its mode's sign.
    for (int m = 0; m < 6; ++m) out[m] *= kMirrorSigns[m];
    return factor * out;
  }
  throw ModelError(who + ": no equal-heading QTF pair provides heading " + fmt(units::to_deg(b), 5) +
                   " deg (stored pairs: " + std::to_string(heading_pairs.size()) + ")");
}

}  // namespace moorspec
