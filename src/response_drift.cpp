// Second-order slow drift: mean drift force, Newman's approximation of the slow-drift force
// spectrum and the low-frequency response (docs/response.md §5).
//
// With mean drift coefficients D(w) per unit amplitude squared (F_mean = D a^2 for a regular wave of
// amplitude a), a wave record of components a_i cos(w_i t + phi_i), a_i^2 = 2 S(w_i) dw, has the
// difference-frequency force sum_ij a_i a_j T_ij cos((w_i - w_j) t + phi_i - phi_j). Newman:
// T_ij = D((w_i + w_j)/2). Its mean is 2 int S D dw; each unordered pair i != j contributes a
// cosine of amplitude 2 a_i a_j T_ij, so the variance is sum_{i<j} 2 a_i^2 a_j^2 T_ij^2 = 8 sum S_i
// S_j T^2 dw^2, i.e. the one-sided spectrum S_F(mu) = 8 int S(w) S(w + mu) D(w + mu/2)^2 dw (the
// factor 8 is checked against a synthesised time series in tests/test_response_drift.cpp).
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "moorspec/response.hpp"

namespace moorspec::response {

namespace {

constexpr double kTwoPi = 2.0 * units::pi;
constexpr int kModes[3] = {0, 1, 5};  // surge, sway, yaw

std::string num(double v, int precision = 4) {
  std::ostringstream o;
  o.precision(precision);
  o << v;
  return o.str();
}

/// Drift coefficients (surge, sway, yaw about the CoG) on the database grid with the heading set
/// completed by symmetry.
class DriftTable {
 public:
  DriftTable(const HydroDatabase& db, const Vec3& r) : r_(r) {
    const HydroDatabase p = prepare_headings(db);
    omega_ = p.omega_rad_s;
    headings_.heading_rad = p.heading_rad;
    headings_.periodic = p.headings_cover_circle();
    const ModeTable* t = nullptr;
    if (!p.mean_drift_momentum.empty()) {
      t = &p.mean_drift_momentum;
      source_ = "momentum (.8)";
    } else if (!p.mean_drift_pressure.empty()) {
      t = &p.mean_drift_pressure;
      source_ = "pressure (.9, global axes)";
    } else {
      throw ModelError((db.source.empty() ? std::string("hydro database") : db.source) +
                       ": no mean drift coefficients (.8/.9)");
    }
    nh_ = p.heading_count();
    values_.resize(t->values.size());
    for (std::size_t i = 0; i < t->values.size(); ++i) {
      const Vec6c& v = t->values[i];
      const double fx = v[0].real(), fy = v[1].real(), mz = v[5].real();
      // Moment about the CoG: M_G = M_O - r x F (z component).
      values_[i] = Eigen::Vector3d(fx, fy, mz - (r_.x() * fy - r_.y() * fx));
    }
  }
  const std::string& source() const { return source_; }
  double omega_min() const { return omega_.front(); }
  double omega_max() const { return omega_.back(); }

  /// D at w for heading bracket hb: linear in w inside the table, linear to 0 at w = 0 below it,
  /// held above it.
  Eigen::Vector3d at(double w, const FrequencyBracket& hb) const {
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
  FrequencyBracket bracket(double beta) const { return headings_.heading_bracket(beta); }

 private:
  Vec3 r_;
  std::vector<double> omega_;
  TransferTable headings_;  // only its heading set and bracket are used
  std::size_t nh_ = 0;
  std::vector<Eigen::Vector3d> values_;
  std::string source_;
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

bool has_drift(const HydroDatabase& db) { return !db.mean_drift_momentum.empty() || !db.mean_drift_pressure.empty(); }

Vec6 mean_drift_force(const HydroDatabase& db, const Vec3& r, const waves::DirectionalSeaState& sea,
                      const DriftOptions& o) {
  const DriftTable table(db, r);
  const UniformGrid g = energetic_grid(sea, o);
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (const auto& c : sea.components) {
    const FrequencyBracket hb = table.bracket(c.heading_rad);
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

Eigen::Matrix3d DriftForceSpectrum::at(double mu) const {
  if (s.empty() || mu < 0) return Eigen::Matrix3d::Zero();
  const double x = mu / mu_step_rad_s;
  const std::size_t j = static_cast<std::size_t>(std::floor(x));
  if (j + 1 >= s.size()) return j + 1 == s.size() && x - j < 1e-12 ? s.back() : Eigen::Matrix3d::Zero();
  const double t = x - static_cast<double>(j);
  return (1 - t) * s[j] + t * s[j + 1];
}

DriftForceSpectrum drift_force_spectrum(const HydroDatabase& db, const Vec3& r, const waves::DirectionalSeaState& sea,
                                        const DriftOptions& o) {
  const DriftTable table(db, r);
  const UniformGrid g = energetic_grid(sea, o);
  DriftForceSpectrum out;
  out.mu_step_rad_s = g.step;
  out.s.assign(static_cast<std::size_t>(g.n), Eigen::Matrix3d::Zero());
  out.notes.push_back("slow drift: Newman's approximation with the mean drift coefficients from " + table.source() +
                      ", directional components without cross-directional interaction");
  if (g.start < table.omega_min() || g.start + (g.n - 1) * g.step > table.omega_max())
    out.notes.push_back("slow drift: wave frequencies " + num(g.start) + ".." + num(g.start + (g.n - 1) * g.step) +
                        " rad/s extend beyond the drift table " + num(table.omega_min()) + ".." +
                        num(table.omega_max()) + " rad/s (D taken linearly to 0 below it, held above it)");
  std::vector<double> s(static_cast<std::size_t>(g.n));
  std::vector<Eigen::Vector3d> d(static_cast<std::size_t>(2 * g.n - 1));
  for (const auto& c : sea.components) {
    const FrequencyBracket hb = table.bracket(c.heading_rad);
    for (int i = 0; i < g.n; ++i) s[i] = c.spectrum->density_m2s_rad(g.start + i * g.step);
    for (int j = 0; j < 2 * g.n - 1; ++j) d[j] = table.at(g.start + 0.5 * j * g.step, hb);
    for (int m = 0; m < g.n; ++m) {
      Eigen::Matrix3d acc = Eigen::Matrix3d::Zero();
      for (int i = 0; i + m < g.n; ++i) {
        const double ss = s[i] * s[i + m];
        if (ss == 0.0) continue;
        const Eigen::Vector3d& dm = d[2 * i + m];  // D at w_i + mu/2
        acc.noalias() += ss * dm * dm.transpose();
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
    const Eigen::Matrix3d sf = force.at(w);
    for (Eigen::Index q = 0; q < nq; ++q) {
      double v = 0;
      for (int p = 0; p < 3; ++p)
        for (int r2 = 0; r2 < 3; ++r2) v += (hl(q, p) * std::conj(hl(q, r2))).real() * sf(p, r2);
      out.spectra(q, j) = std::max(0.0, v);
    }
  }
  return out;
}

}  // namespace moorspec::response
