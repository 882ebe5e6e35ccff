// Second-order slow drift: mean drift force, the slow-drift force spectrum (full difference-
// frequency QTF, or Newman's approximation from mean drift coefficients) and the low-frequency
// response (docs/response.md §5).
//
// Amplitude convention (WAMIT second-order, notes/wamit-format.md §2): a wave record
// eta(t) = Re sum_i A_i e^{i w_i t}, |A_i|^2 = 2 S(w_i) dw with independent uniform phases, gives the
// difference-frequency force F(t) = Re sum_i sum_j A_i conj(A_j) T(w_i, w_j) e^{i (w_i - w_j) t}
// with T Hermitian, T(w_j, w_i) = conj T(w_i, w_j), and T(w, w) = D(w), the mean drift
// coefficient per unit amplitude squared. The i = j terms give the mean 2 int S D dw. Each
// unordered pair i > j gives 2 Re[A_i conj(A_j) T_ij e^{i mu t}], mu = w_i - w_j, a cosine of
// amplitude 2 |A_i| |A_j| |T_ij| and variance 2 |A_i|^2 |A_j|^2 |T_ij|^2 = 8 S_i S_j |T_ij|^2 dw^2;
// distinct pairs are uncorrelated. Summing the pairs at difference mu:
//     S_F(mu) = 8 int S(w) S(w + mu) |T(w + mu, w)|^2 dw        (one-sided, mu > 0)
// and between modes p, r the Hermitian cross-spectrum S_pr = 8 int S S T_p conj(T_r) dw.
// Newman's approximation replaces T(w1, w2) by D((w1 + w2)/2) (real), which is the form used
// when the database has no difference QTF (or when asked to). Both factors 8 are checked against
// synthesised force records in tests/response/test_response_drift.cpp and tests/test_wamit_qtf.cpp.
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "moorspec/response/response.hpp"
#include "core/format.hpp"
#include "moorspec/core/option_check.hpp"

namespace moorspec::response {

namespace {

constexpr double kTwoPi = 2.0 * units::pi;
constexpr int kModes[3] = {0, 1, 5};  // surge, sway, yaw

std::string num(double v, int precision = 4) { return format::significant(v, precision); }

/// Moment about the CoG from the moment about the origin: M_G = M_O - r x F (z component).
template <typename T>
Eigen::Matrix<T, 3, 1> horizontal_about_cog(const Vec3& r, T fx, T fy, T mz) {
  return Eigen::Matrix<T, 3, 1>(fx, fy, mz - (r.x() * fy - r.y() * fx));
}

/// Where a heading sits: a bracket in the table's headings (table sources) or the heading
/// itself (QTF-diagonal source, whose heading interpolation is the QTF's own).
struct HeadingRef {
  FrequencyBracket bracket;
  double beta_rad = 0.0;
};

/// Drift coefficients (surge, sway, yaw about the CoG) per unit amplitude squared: from .8, else
/// .9 (global axes), else .7 on the database grid (heading set completed by symmetry), else the
/// diagonal of the difference QTF, T(w, w), on the QTF's own grid.
class DriftTable {
 public:
  DriftTable(const HydroDatabase& db, const Vec3& r) : r_(r) {
    const ModeTable* t = nullptr;
    if (!db.mean_drift_momentum.empty()) {
      t = &db.mean_drift_momentum;
      source_ = "momentum (.8)";
    } else if (!db.mean_drift_pressure.empty()) {
      t = &db.mean_drift_pressure;
      source_ = "pressure (.9, global axes)";
    } else if (!db.mean_drift_control_surface.empty()) {
      t = &db.mean_drift_control_surface;
      source_ = "control surface (.7)";
    } else if (!db.qtf_difference.empty()) {
      qtf_ = &db.qtf_difference;
      symmetric_ = db.port_starboard_symmetric;
      omega_ = qtf_->omega_rad_s;
      source_ = "the difference-QTF diagonal T(w, w)";
      return;
    } else {
      throw ModelError((db.source.empty() ? std::string("hydro database") : db.source) +
                       ": no mean drift coefficients (.7/.8/.9) and no difference QTF (.12d/.11d/.10d)");
    }
    // Same heading completion as the database (prepare_headings) so the table and grid agree.
    const HydroDatabase p = prepare_headings(db);
    const ModeTable& tp = t == &db.mean_drift_momentum     ? p.mean_drift_momentum
                          : t == &db.mean_drift_pressure ? p.mean_drift_pressure
                                                         : p.mean_drift_control_surface;
    omega_ = p.omega_rad_s;
    headings_.heading_rad = p.heading_rad;
    headings_.periodic = p.headings_cover_circle();
    nh_ = p.heading_count();
    values_.resize(tp.values.size());
    for (std::size_t i = 0; i < tp.values.size(); ++i) {
      const Vec6c& v = tp.values[i];
      values_[i] = horizontal_about_cog<double>(r_, v[0].real(), v[1].real(), v[5].real());
    }
  }
  const std::string& source() const { return source_; }
  double omega_min() const { return omega_.front(); }
  double omega_max() const { return omega_.back(); }

  /// D at w: linear in w inside the table, linear to 0 at w = 0 below it, held above it.
  Eigen::Vector3d at(double w, const HeadingRef& h) const {
    if (qtf_) {
      // QTF::at with extrapolation applies the same rule on the diagonal.
      const Vec6c v = qtf_->at(w, w, h.beta_rad, symmetric_, true);
      return horizontal_about_cog<double>(r_, v[0].real(), v[1].real(), v[5].real());
    }
    const FrequencyBracket& hb = h.bracket;
    auto at_index = [&](std::size_t f) {
      return (1 - hb.weight_upper) * values_[f * nh_ + hb.lower] + hb.weight_upper * values_[f * nh_ + hb.upper];
    };
    if (w <= omega_.front()) return at_index(0) * std::max(0.0, w / omega_.front());
    if (w >= omega_.back()) return at_index(omega_.size() - 1);
    const auto it = std::upper_bound(omega_.begin(), omega_.end(), w);
    const std::size_t u = static_cast<std::size_t>(it - omega_.begin()), l = u - 1;
    const double t = (w - omega_[l]) / (omega_[u] - omega_[l]);
    return (1 - t) * at_index(l) + t * at_index(u);
  }
  HeadingRef heading(double beta) const {
    HeadingRef h;
    h.beta_rad = beta;
    if (qtf_) {
      if (!qtf_->covers_heading(beta, symmetric_))
        throw ModelError("wave heading " + num(units::to_deg(beta), 5) + " deg is not covered by the difference QTF's "
                         "equal-heading pairs (the only source of mean drift in this database)");
    } else {
      h.bracket = headings_.heading_bracket(beta);
    }
    return h;
  }

 private:
  Vec3 r_;
  std::vector<double> omega_;
  TransferTable headings_;  // only its heading set and bracket are used
  std::size_t nh_ = 0;
  std::vector<Eigen::Vector3d> values_;
  const QuadraticTransferFunction* qtf_ = nullptr;
  bool symmetric_ = false;
  std::string source_;
};

/// The difference QTF in surge, sway and yaw about the CoG for one heading, on the QTF's node
/// grid (heading interpolation and reflection done once), interpolated bilinearly in (w1, w2)
/// with the extrapolation of QuadraticTransferFunction::at.
class HeadingQtf {
 public:
  HeadingQtf(const QuadraticTransferFunction& q, bool symmetric, double beta, const Vec3& r)
      : omega_(q.omega_rad_s), n_(q.frequency_count()) {
    nodes_.resize(n_ * n_);
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t j = 0; j < n_; ++j) {
        const Vec6c v = q.at(omega_[i], omega_[j], beta, symmetric, false);
        nodes_[i * n_ + j] = horizontal_about_cog<Complex>(r, v[0], v[1], v[5]);
      }
  }
  /// Frequency position: lower node, weight of the upper one, extrapolation factor.
  struct Position {
    std::size_t lower = 0;
    double weight = 0.0, factor = 1.0;
  };
  Position locate(double w) const {
    Position p;
    if (n_ == 1 || w <= omega_.front()) {
      p.factor = w < omega_.front() ? std::max(0.0, w / omega_.front()) : 1.0;
      return p;
    }
    if (w >= omega_.back()) {
      p.lower = n_ - 2;
      p.weight = 1.0;
      return p;
    }
    const auto it = std::upper_bound(omega_.begin(), omega_.end(), w);
    p.lower = static_cast<std::size_t>(it - omega_.begin()) - 1;
    p.weight = (w - omega_[p.lower]) / (omega_[p.lower + 1] - omega_[p.lower]);
    return p;
  }
  Eigen::Vector3cd at(const Position& a, const Position& b) const {
    const std::size_t a1 = std::min(a.lower + 1, n_ - 1), b1 = std::min(b.lower + 1, n_ - 1);
    const Eigen::Vector3cd v = ((1 - a.weight) * (1 - b.weight)) * nodes_[a.lower * n_ + b.lower] +
                               ((1 - a.weight) * b.weight) * nodes_[a.lower * n_ + b1] +
                               (a.weight * (1 - b.weight)) * nodes_[a1 * n_ + b.lower] +
                               (a.weight * b.weight) * nodes_[a1 * n_ + b1];
    return std::sqrt(a.factor * b.factor) * v;
  }
  double omega_min() const { return omega_.front(); }
  double omega_max() const { return omega_.back(); }

 private:
  std::vector<double> omega_;
  std::size_t n_;
  std::vector<Eigen::Vector3cd> nodes_;
};

/// Uniform Newman grid over the sea's energetic range.
struct UniformGrid {
  double start = 0, step = 0;
  int n = 0;
};

UniformGrid energetic_grid(const waves::DirectionalSeaState& sea, const DriftOptions& o) {
  double a = std::numeric_limits<double>::infinity(), b = 0.0;
  for (const auto& c : sea.components) {
    const auto s = c.spectrum->support_rad_s();
    a = std::min(a, s.min_rad_s);
    b = std::max(b, std::isfinite(s.max_rad_s) ? s.max_rad_s : 8.0);
  }
  a = std::max(a, 1e-3);
  b = std::min(std::max(b, a + 1e-3), 8.0);
  // Quantiles of the total energy on a fine scan.
  const int scan = 4000;
  std::vector<double> cum(scan + 1, 0.0);
  const double h = (b - a) / scan;
  double prev = sea.density_m2s_rad(a);
  for (int i = 1; i <= scan; ++i) {
    const double cur = sea.density_m2s_rad(a + i * h);
    cum[i] = cum[i - 1] + 0.5 * h * (prev + cur);
    prev = cur;
  }
  const double total = cum.back();
  if (!(total > 0)) throw ModelError("sea state has no energy between " + num(a) + " and " + num(b) + " rad/s");
  int i0 = 0, i1 = scan;
  while (i0 < scan && cum[i0 + 1] < o.energy_tail * total) ++i0;
  while (i1 > 0 && cum[i1 - 1] > (1 - o.energy_tail) * total) --i1;
  const double lo = a + i0 * h, hi = a + i1 * h;
  UniformGrid g;
  g.step = o.omega_step_rad_s;
  g.n = std::max(8, static_cast<int>(std::ceil((hi - lo) / g.step)) + 1);
  g.step = (hi - lo) / (g.n - 1);
  g.start = lo;
  return g;
}

}  // namespace

bool has_drift(const HydroDatabase& db) {
  return !db.mean_drift_momentum.empty() || !db.mean_drift_pressure.empty() || !db.mean_drift_control_surface.empty() ||
         !db.qtf_difference.empty();
}

Eigen::MatrixXd mean_drift_coefficients(const HydroDatabase& db, const Vec3& r, const Eigen::VectorXd& omega,
                                        double beta) {
  const DriftTable table(db, r);
  const HeadingRef h = table.heading(beta);
  Eigen::MatrixXd d(omega.size(), 3);
  for (Eigen::Index i = 0; i < omega.size(); ++i) d.row(i) = table.at(omega[i], h).transpose();
  return d;
}

bool full_qtf_applies(const HydroDatabase& db, const waves::DirectionalSeaState& sea, std::string* why) {
  if (db.qtf_difference.empty()) {
    if (why) *why = "the database has no difference QTF (.12d/.11d/.10d)";
    return false;
  }
  for (const auto& c : sea.components)
    if (!db.qtf_difference.covers_heading(c.heading_rad, db.port_starboard_symmetric)) {
      if (why)
        *why = "the difference QTF has no equal-heading pair for the wave heading " + num(units::to_deg(c.heading_rad), 5) +
               " deg";
      return false;
    }
  return true;
}

Vec6 mean_drift_force(const HydroDatabase& db, const Vec3& r, const waves::DirectionalSeaState& sea,
                      const DriftOptions& o) {
  require_valid(o, "response::mean_drift_force options");
  const DriftTable table(db, r);
  const UniformGrid g = energetic_grid(sea, o);
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (const auto& c : sea.components) {
    const HeadingRef hb = table.heading(c.heading_rad);
    for (int i = 0; i < g.n; ++i) {
      const double w = g.start + i * g.step;
      const double wt = (i == 0 || i == g.n - 1) ? 0.5 : 1.0;
      f += wt * g.step * 2.0 * c.spectrum->density_m2s_rad(w) * table.at(w, hb);  // F = 2 int S D dw
    }
  }
  Vec6 out = Vec6::Zero();
  for (int p = 0; p < 3; ++p) out[kModes[p]] = f[p];
  return out;
}

namespace {
Eigen::Matrix3d interpolate_samples(const std::vector<Eigen::Matrix3d>& s, double step, double mu) {
  if (s.empty() || mu < 0) return Eigen::Matrix3d::Zero();
  const double x = mu / step;
  const std::size_t j = static_cast<std::size_t>(std::floor(x));
  if (j + 1 >= s.size()) return j + 1 == s.size() && x - j < 1e-12 ? s.back() : Eigen::Matrix3d::Zero();
  const double t = x - static_cast<double>(j);
  return (1 - t) * s[j] + t * s[j + 1];
}
}  // namespace

Eigen::Matrix3d DriftForceSpectrum::at(double mu) const { return interpolate_samples(s, mu_step_rad_s, mu); }

Eigen::Matrix3d DriftForceSpectrum::quadrature_at(double mu) const {
  return interpolate_samples(quadrature, mu_step_rad_s, mu);
}

std::optional<std::vector<std::vector<std::size_t>>> components_of_systems(const waves::DirectionalSeaState& sea) {
  std::vector<std::vector<std::size_t>> out;
  std::size_t next = 0;
  for (const auto& s : sea.systems) {
    const auto headings = waves::discretise_spreading(s.spreading, s.direction_rad);
    std::vector<std::size_t> idx;
    for (const auto& h : headings) {
      if (next >= sea.components.size() || std::abs(sea.components[next].heading_rad - h.heading_rad) > 1e-9)
        return std::nullopt;
      idx.push_back(next++);
    }
    out.push_back(std::move(idx));
  }
  if (next != sea.components.size()) return std::nullopt;
  return out;
}

namespace {

/// Second-order interaction between directional components (docs/response.md §5). Within one
/// spread wave system (cos-2s, cos-n, wrapped normal) every pair of directions (k, l) interacts:
/// the difference-frequency force of components at (w + mu, beta_k) and (w, beta_l) is taken at the
/// pair's mean heading, T(w + mu, w; beta_k, beta_l) ~ T(w + mu, w; (beta_k + beta_l)/2) (Newman:
/// D(w + mu/2, (beta_k + beta_l)/2)), the stored equal-heading coefficients standing in for the
/// bidirectional ones. The components of one system share its spectrum shape, S_k = p_k S_sys with
/// sum p_k = 1, so the pair sum collapses onto the distinct mean headings g:
///     S_F(mu) = 8 sum_g W_g int S_sys(w) S_sys(w + mu) T_g T_g^H dw,  W_g = sum_{(k,l) in g} p_k p_l,
/// sum_g W_g = 1 (a heading-independent T gives the long-crested spectrum for any N). Separate
/// wave systems (swell + wind sea) and the two directions of a two-direction split are independent
/// wave trains without cross terms (TERMSIM, report §6.4.4).
struct PairGroup {
  double heading_rad = 0;  ///< mean heading of the pairs
  double weight = 0;       ///< W_g [-]
};
struct InteractingSystem {
  std::vector<std::size_t> components;
  std::vector<PairGroup> groups;
};

/// Which components interact: the components of each system (components_of_systems), with the
/// two directions of a two-direction split apart (independent wave trains).
std::optional<std::vector<std::vector<std::size_t>>> components_by_system(const waves::DirectionalSeaState& sea) {
  const auto systems = components_of_systems(sea);
  if (!systems) return std::nullopt;
  std::vector<std::vector<std::size_t>> out;
  for (std::size_t k = 0; k < systems->size(); ++k) {
    if (sea.systems[k].spreading.type == waves::SpreadingType::two_direction)
      for (std::size_t i : (*systems)[k]) out.push_back({i});
    else
      out.push_back((*systems)[k]);
  }
  return out;
}

/// The interacting systems of the sea with their pair groups. A system whose component spectra
/// are not proportional on the grid (not built by make_sea_state) is split into single components.
std::vector<InteractingSystem> interacting_systems(const waves::DirectionalSeaState& sea, const UniformGrid& g,
                                                   std::vector<std::string>& notes) {
  std::vector<std::vector<std::size_t>> sets;
  if (const auto by_system = components_by_system(sea)) {
    sets = *by_system;
  } else {
    for (std::size_t k = 0; k < sea.components.size(); ++k) sets.push_back({k});
    notes.push_back("slow drift: the directional components do not map onto the sea's wave systems: no "
                    "cross-directional pairs");
  }
  std::vector<InteractingSystem> out;
  for (const auto& set : sets) {
    // Relative weights p_k from the densities themselves (S_k = p_k S_sys), checked on the grid.
    std::vector<double> energy(set.size(), 0.0);
    double total = 0.0;
    for (std::size_t a = 0; a < set.size(); ++a) {
      for (int i = 0; i < g.n; ++i) energy[a] += sea.components[set[a]].spectrum->density_m2s_rad(g.start + i * g.step);
      total += energy[a];
    }
    bool proportional = total > 0;
    for (std::size_t a = 0; a < set.size() && proportional; ++a)
      for (int i = 0; i < g.n && proportional; i += std::max(1, g.n / 64)) {
        const double w = g.start + i * g.step;
        double sys = 0.0;
        for (std::size_t b = 0; b < set.size(); ++b) sys += sea.components[set[b]].spectrum->density_m2s_rad(w);
        const double sk = sea.components[set[a]].spectrum->density_m2s_rad(w);
        proportional = std::abs(sk - energy[a] / total * sys) <= 1e-9 * std::max(sys, 1e-300) + 1e-300;
      }
    if (set.size() > 1 && !proportional) {
      notes.push_back("slow drift: components of one wave system have different spectrum shapes: no "
                      "cross-directional pairs between them");
      for (std::size_t k : set) out.push_back({{k}, {{sea.components[k].heading_rad, 1.0}}});
      continue;
    }
    InteractingSystem sys;
    sys.components = set;
    std::vector<PairGroup> pairs;
    for (std::size_t a = 0; a < set.size(); ++a)
      for (std::size_t b = 0; b < set.size(); ++b) {
        const double pa = total > 0 ? energy[a] / total : 0.0, pb = total > 0 ? energy[b] / total : 0.0;
        if (pa * pb == 0.0) continue;
        pairs.push_back({0.5 * (sea.components[set[a]].heading_rad + sea.components[set[b]].heading_rad), pa * pb});
      }
    std::sort(pairs.begin(), pairs.end(), [](const PairGroup& x, const PairGroup& y) { return x.heading_rad < y.heading_rad; });
    for (const auto& p : pairs) {
      if (!sys.groups.empty() && std::abs(p.heading_rad - sys.groups.back().heading_rad) < 1e-9)
        sys.groups.back().weight += p.weight;
      else
        sys.groups.push_back(p);
    }
    out.push_back(std::move(sys));
  }
  return out;
}

/// S_sys(w_i) = sum of the system's component densities on the grid.
void system_density(const waves::DirectionalSeaState& sea, const InteractingSystem& sys, const UniformGrid& g,
                    std::vector<double>& s) {
  for (int i = 0; i < g.n; ++i) {
    double v = 0.0;
    for (std::size_t k : sys.components) v += sea.components[k].spectrum->density_m2s_rad(g.start + i * g.step);
    s[static_cast<std::size_t>(i)] = v;
  }
}

std::string pairs_note(const std::vector<InteractingSystem>& systems) {
  std::size_t pairs = 0, groups = 0, spread = 0;
  for (const auto& s : systems) {
    pairs += s.components.size() * s.components.size();
    groups += s.groups.size();
    if (s.components.size() > 1) ++spread;
  }
  if (spread == 0) return "one direction per wave train, no cross-directional pairs";
  return "cross-directional pairs within each spread wave system at the pair's mean heading (" + std::to_string(pairs) +
         " direction pairs on " + std::to_string(groups) +
         " mean headings); separate wave systems and two-direction splits without cross terms";
}

}  // namespace

DriftForceSpectrum drift_force_spectrum(const HydroDatabase& db, const Vec3& r, const waves::DirectionalSeaState& sea,
                                        const DriftOptions& o) {
  require_valid(o, "response::drift_force_spectrum options");
  const UniformGrid g = energetic_grid(sea, o);
  DriftForceSpectrum out;
  const std::vector<InteractingSystem> systems = interacting_systems(sea, g, out.notes);
  std::string why_not;
  bool qtf_ok = full_qtf_applies(db, sea, &why_not);
  for (const auto& sys : systems)
    for (const auto& grp : sys.groups)
      if (qtf_ok && !db.qtf_difference.covers_heading(grp.heading_rad, db.port_starboard_symmetric)) {
        qtf_ok = false;
        why_not = "the difference QTF has no equal-heading pair for the mean heading " +
                  num(units::to_deg(grp.heading_rad), 5) + " deg of two wave directions";
      }
  bool use_qtf = false;
  switch (o.slow_drift_method) {
    case SlowDriftMethod::newman: use_qtf = false; break;
    case SlowDriftMethod::full_qtf:
      if (!qtf_ok) throw ModelError("slow drift: full QTF requested but " + why_not);
      use_qtf = true;
      break;
    case SlowDriftMethod::automatic: use_qtf = qtf_ok; break;
  }
  out.mu_step_rad_s = g.step;
  out.s.assign(static_cast<std::size_t>(g.n), Eigen::Matrix3d::Zero());
  std::vector<double> s(static_cast<std::size_t>(g.n));
  const double w_lo = g.start, w_hi = g.start + (g.n - 1) * g.step;

  if (use_qtf) {
    const QuadraticTransferFunction& q = db.qtf_difference;
    out.method = SlowDriftMethod::full_qtf;
    out.quadrature.assign(static_cast<std::size_t>(g.n), Eigen::Matrix3d::Zero());
    out.notes.push_back("slow drift: full difference-frequency QTF from " + q.source +
                        ", S_F(mu) = 8 int S(w) S(w + mu) T(w + mu, w) T*(w + mu, w) dw; equal-heading pairs; " +
                        pairs_note(systems));
    if (w_lo < q.omega_rad_s.front() || w_hi > q.omega_rad_s.back())
      out.notes.push_back("slow drift: wave frequencies " + num(w_lo) + ".." + num(w_hi) + " rad/s extend beyond the QTF " +
                          num(q.omega_rad_s.front()) + ".." + num(q.omega_rad_s.back()) +
                          " rad/s (T held above it, scaled by sqrt(w1 w2)/w_min below it)");
    std::vector<HeadingQtf::Position> pos(static_cast<std::size_t>(g.n));
    for (const auto& sys : systems) {
      system_density(sea, sys, g, s);
      for (const auto& grp : sys.groups) {
        const HeadingQtf table(q, db.port_starboard_symmetric, grp.heading_rad, r);
        for (int i = 0; i < g.n; ++i) pos[i] = table.locate(g.start + i * g.step);
        const double scale = 8.0 * g.step * grp.weight;
        for (int m = 0; m < g.n; ++m) {
          Eigen::Matrix3cd acc = Eigen::Matrix3cd::Zero();
          for (int i = 0; i + m < g.n; ++i) {
            const double ss = s[i] * s[i + m];
            if (ss == 0.0) continue;
            const Eigen::Vector3cd tv = table.at(pos[i + m], pos[i]);  // T(w + mu, w)
            acc.noalias() += ss * (tv * tv.adjoint());
          }
          out.s[m] += scale * acc.real();
          out.quadrature[m] += scale * acc.imag();
        }
      }
    }
    return out;
  }

  const DriftTable table(db, r);
  out.method = SlowDriftMethod::newman;
  out.notes.push_back("slow drift: Newman's approximation with the mean drift coefficients from " + table.source() +
                      "; " + pairs_note(systems) +
                      (o.slow_drift_method == SlowDriftMethod::newman || db.qtf_difference.empty()
                           ? std::string()
                           : " (full QTF not used: " + why_not + ")"));
  if (w_lo < table.omega_min() || w_hi > table.omega_max())
    out.notes.push_back("slow drift: wave frequencies " + num(w_lo) + ".." + num(w_hi) +
                        " rad/s extend beyond the drift table " + num(table.omega_min()) + ".." +
                        num(table.omega_max()) + " rad/s (D taken linearly to 0 below it, held above it)");
  // Pair-weighted D D^T on the half-step grid, E(w) = sum_g W_g D(w, beta_g) D(w, beta_g)^T.
  std::vector<Eigen::Matrix3d> e(static_cast<std::size_t>(2 * g.n - 1));
  for (const auto& sys : systems) {
    system_density(sea, sys, g, s);
    std::fill(e.begin(), e.end(), Eigen::Matrix3d::Zero());
    for (const auto& grp : sys.groups) {
      const HeadingRef hb = table.heading(grp.heading_rad);
      for (int j = 0; j < 2 * g.n - 1; ++j) {
        const Eigen::Vector3d d = table.at(g.start + 0.5 * j * g.step, hb);
        e[j].noalias() += grp.weight * d * d.transpose();
      }
    }
    for (int m = 0; m < g.n; ++m) {
      Eigen::Matrix3d acc = Eigen::Matrix3d::Zero();
      for (int i = 0; i + m < g.n; ++i) {
        const double ss = s[i] * s[i + m];
        if (ss == 0.0) continue;
        acc.noalias() += ss * e[2 * i + m];  // at w_i + mu/2
      }
      out.s[m] += 8.0 * g.step * acc;
    }
  }
  return out;
}

LowFrequencyResponse low_frequency_response(const HydroDatabase& db, const MotionSystem& sys,
                                            const DriftForceSpectrum& force, const Eigen::MatrixXd& rows,
                                            const NaturalModes& modes, double mu_max, const DriftOptions& o) {
  LowFrequencyResponse out;
  const double mu_force_max = force.mu_step_rad_s * static_cast<double>(force.s.size() - 1);
  mu_max = std::min(mu_max, mu_force_max);
  if (!(mu_max > 0)) throw ModelError("low-frequency response: empty difference-frequency range");
  // Grid: uniform base plus refinement at every resonance below mu_max (lightly damped).
  std::vector<double> mu;
  const double mu_min = std::min(1e-3, 0.05 * mu_max);
  for (int i = 0; i < o.low_frequency_points; ++i)
    mu.push_back(mu_min + (mu_max - mu_min) * i / (o.low_frequency_points - 1));
  Vec6 extra = Vec6::Zero();
  Mat6 a, b;
  for (int i = 0; i < 6; ++i) {
    const double tp = modes.period_s[i];
    if (!std::isfinite(tp) || tp <= 0) continue;
    const double wn = kTwoPi / tp;
    if (o.extra_damping_ratio > 0 && (i == 0 || i == 1 || i == 5)) {
      radiation_at_cog(db, sys.transport, wn, a, b);
      extra[i] = 2.0 * o.extra_damping_ratio * wn * (sys.mass(i, i) + a(i, i));
    }
    if (wn >= mu_max) continue;
    const double zeta = std::clamp(modes.damping_ratio[i] + ((i == 0 || i == 1 || i == 5) ? o.extra_damping_ratio : 0.0),
                                   5e-4, 0.5);
    const double bw = zeta * wn;
    for (int k = -36; k <= 36; ++k) mu.push_back(wn + k * bw / 6.0);
    for (int k = -30; k <= 30; ++k) mu.push_back(wn + k * bw);
  }
  std::sort(mu.begin(), mu.end());
  std::vector<double> keep;
  for (double x : mu)
    if (x >= mu_min && x <= mu_max && (keep.empty() || x - keep.back() > 1e-9 * mu_max)) keep.push_back(x);
  out.mu_rad_s = Eigen::Map<const Eigen::VectorXd>(keep.data(), static_cast<Eigen::Index>(keep.size()));
  const Eigen::Index n = out.mu_rad_s.size(), nq = rows.rows();
  out.spectra.setZero(nq, n);
  if (extra.any())
    out.notes.push_back("low frequency: extra damping of " + num(100 * o.extra_damping_ratio, 3) +
                        " % critical added to surge, sway, yaw");

  const Mat6 k = sys.stiffness();
  Eigen::PartialPivLU<Mat6c> lu(6);
  Eigen::Matrix<Complex, 6, 3> rhs, y;
  Eigen::MatrixXcd hl(nq, 3);
  const Eigen::MatrixXcd lc = rows.cast<Complex>();
  for (Eigen::Index j = 0; j < n; ++j) {
    const double w = out.mu_rad_s[j];
    radiation_at_cog(db, sys.transport, w, a, b);
    const Mat6 re = -w * w * (sys.mass + a) + k;
    const Mat6 im = w * (b + sys.linear_damping + Mat6(extra.asDiagonal()));
    Vec6 d;
    for (int i = 0; i < 6; ++i)
      d[i] = 1.0 / std::sqrt(std::max(std::hypot(re(i, i), im(i, i)),
                                      1e-300 + std::max(re.row(i).cwiseAbs().maxCoeff(), im.row(i).cwiseAbs().maxCoeff())));
    Mat6c z;
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) z(r, c) = Complex(re(r, c), im(r, c)) * (d[r] * d[c]);
    lu.compute(z);
    if (!(lu.rcond() >= 1e-13))
      throw ModelError("low-frequency equation of motion is singular at " + num(w, 5) + " rad/s (period " +
                       num(kTwoPi / w, 5) + " s): is a horizontal mode unrestrained?");
    rhs.setZero();
    for (int p = 0; p < 3; ++p) rhs(kModes[p], p) = d[kModes[p]];
    y.noalias() = lu.solve(rhs);
    for (int p = 0; p < 3; ++p) y.col(p) = d.cast<Complex>().cwiseProduct(y.col(p));
    hl.noalias() = lc * y;
    // Hermitian force cross-spectrum S = C + i Q: S_y = sum_pr Re[H_p conj(H_r) S_pr].
    const Eigen::Matrix3d sf = force.at(w);
    const Eigen::Matrix3d sq = force.quadrature.empty() ? Eigen::Matrix3d::Zero() : force.quadrature_at(w);
    for (Eigen::Index q = 0; q < nq; ++q) {
      double v = 0;
      for (int p = 0; p < 3; ++p)
        for (int r2 = 0; r2 < 3; ++r2) {
          const Complex hh = hl(q, p) * std::conj(hl(q, r2));
          v += hh.real() * sf(p, r2) - hh.imag() * sq(p, r2);
        }
      out.spectra(q, j) = std::max(0.0, v);
    }
  }
  return out;
}

}  // namespace moorspec::response

namespace moorspec::response {

bool DriftOptions::is_valid(std::string* why) const {
  // omega_step_rad_s = 0 made the number of difference-frequency steps infinite (cast to int);
  // low_frequency_points = 1 divided by zero in the grid spacing.
  return OptionCheck("DriftOptions", why)
      .in_range("omega_step_rad_s", omega_step_rad_s, 1e-6, 0.1)
      .rule(energy_tail > 0.0 && energy_tail < 0.5, "energy_tail", format_option_value(energy_tail), "must be in (0, 0.5)")
      .in_range("low_frequency_points", low_frequency_points, 2, 1000000)
      .in_range("extra_damping_ratio", extra_damping_ratio, 0.0, 1.0)
      .rule(slow_drift_method == SlowDriftMethod::automatic || slow_drift_method == SlowDriftMethod::newman ||
                slow_drift_method == SlowDriftMethod::full_qtf,
            "slow_drift_method", std::to_string(static_cast<int>(slow_drift_method)), "must be automatic, newman or full_qtf");
}

}  // namespace moorspec::response
