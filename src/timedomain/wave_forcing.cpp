// Random-phase realisation of the sea state and its first-order and Newman slow-drift forces.
#include "moorspec/timedomain/wave_forcing.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "moorspec/response/response.hpp"

namespace moorspec::timedomain {
namespace {

constexpr double kTwoPi = 2.0 * units::pi;

/// Energetic range of one component inside [lo, hi]: quantiles [tail, 1 - tail] of m0 by the
/// trapezoidal rule on 4000 points.
std::pair<double, double> energetic_range(const waves::WaveSpectrum& s, double lo, double hi, double tail) {
  const auto sup = s.support_rad_s();
  const double a = std::max(lo, sup.min_rad_s), b = std::min(hi, sup.max_rad_s);
  if (!(b > a)) return {0, 0};
  const int n = 4000;
  std::vector<double> cum(n + 1, 0.0);
  const double h = (b - a) / n;
  double prev = s.density_m2s_rad(a);
  for (int i = 1; i <= n; ++i) {
    const double d = s.density_m2s_rad(a + i * h);
    cum[i] = cum[i - 1] + 0.5 * (prev + d) * h;
    prev = d;
  }
  if (!(cum[n] > 0)) return {0, 0};
  int i0 = 0, i1 = n;
  while (i0 < n && cum[i0 + 1] < tail * cum[n]) ++i0;
  while (i1 > 0 && cum[i1 - 1] > (1 - tail) * cum[n]) --i1;
  return {a + i0 * h, a + i1 * h};
}

}  // namespace

WaveRealisation::WaveRealisation(const HydroDatabase& db, const Vec3& r, const waves::DirectionalSeaState& sea,
                                 const WaveForcingOptions& o) {
  if (sea.components.empty()) throw ModelError("sea state has no components");
  if (!(o.duration_s > 0) || !std::isfinite(o.duration_s)) throw ModelError("wave realisation: duration must be positive");
  const HydroDatabase p = response::prepare_headings(db);
  const double lo = p.omega_rad_s.front(), hi = p.omega_rad_s.back();
  const Mat6 T = response::rigid_body_transport(r);  // X_G = T^T X_O
  heading_count_ = static_cast<int>(sea.components.size());
  slow_drift_ = o.slow_drift && response::has_drift(p);
  if (o.slow_drift && !slow_drift_) notes_.push_back("no drift coefficients in the database: no slow drift");
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int per_heading_cap = std::max(o.min_frequencies_per_heading, o.max_components / heading_count_);
  min_step_ = std::numeric_limits<double>::infinity();
  for (int k = 0; k < heading_count_; ++k) {
    const auto& c = sea.components[static_cast<std::size_t>(k)];
    const auto [a, b] = energetic_range(*c.spectrum, lo, hi, o.energy_tail);
    if (!(b > a)) continue;
    const int wanted = static_cast<int>(std::ceil((b - a) * o.duration_s / kTwoPi));
    const int n = std::clamp(wanted, o.min_frequencies_per_heading, per_heading_cap);
    const double dw = (b - a) / n;
    min_step_ = std::min(min_step_, dw);
    max_omega_ = std::max(max_omega_, b);
    Eigen::VectorXd w(n);
    for (int i = 0; i < n; ++i) w[i] = a + (i + unit(rng)) * dw;
    Eigen::MatrixXd d;
    if (slow_drift_) d = response::mean_drift_coefficients(p, r, w, c.heading_rad);
    for (int i = 0; i < n; ++i) {
      WaveHarmonic hmn;
      hmn.omega_rad_s = w[i];
      hmn.amplitude_m = std::sqrt(2.0 * c.spectrum->density_m2s_rad(w[i]) * dw);
      hmn.phase_rad = kTwoPi * unit(rng);
      hmn.heading_index = k;
      const Vec6c x = p.excitation_at(w[i], c.heading_rad, o.interpolation);
      hmn.force_per_amplitude = T.transpose().cast<Complex>() * x;
      if (slow_drift_)
        for (int m = 0; m < 3; ++m) {
          hmn.drift_sqrt[m] = std::sqrt(std::abs(d(i, m)));
          hmn.drift_sign[m] = d(i, m) < 0 ? -1.0 : 1.0;
        }
      harmonics_.push_back(hmn);
    }
    if (wanted > n)
      notes_.push_back(c.label + ": " + std::to_string(n) + " frequencies (a non-repeating record of " +
                       std::to_string(static_cast<long>(o.duration_s)) + " s wanted " + std::to_string(wanted) +
                       "; random frequencies inside the bins keep it from repeating)");
  }
  if (harmonics_.empty()) throw ModelError("sea state has no energy inside the database range " + std::to_string(lo) +
                                           ".." + std::to_string(hi) + " rad/s");
}

double WaveRealisation::mean_drift_check(int mode) const {
  const int m = mode == 5 ? 2 : mode;
  double s = 0;
  for (const auto& h : harmonics_) s += h.amplitude_m * h.amplitude_m * h.drift_sign[m] * h.drift_sqrt[m] * h.drift_sqrt[m];
  return s;
}

void WaveRealisation::sample(double t0, double h, Eigen::Index n, Eigen::MatrixXd& first, Eigen::MatrixXd& drift,
                             Eigen::VectorXd& elevation) const {
  if (first.rows() != 6 || first.cols() != n) first.resize(6, n);
  if (drift.rows() != 6 || drift.cols() != n) drift.resize(6, n);
  if (elevation.size() != n) elevation.resize(n);
  first.setZero();
  drift.setZero();
  elevation.setZero();
  // Per heading the drift envelopes q_a, q_s (3 modes each), then F2 = Re(q_s conj q_a).
  Eigen::MatrixXcd qa, qs;
  if (slow_drift_) {
    qa.resize(3, n);
    qs.resize(3, n);
  }
  int current = -1;
  auto flush = [&] {
    if (current < 0 || !slow_drift_) return;
    for (Eigen::Index t = 0; t < n; ++t)
      for (int m = 0; m < 3; ++m) drift(m == 2 ? 5 : m, t) += (qs(m, t) * std::conj(qa(m, t))).real();
  };
  for (const auto& hm : harmonics_) {
    if (hm.heading_index != current) {
      flush();
      current = hm.heading_index;
      if (slow_drift_) {
        qa.setZero();
        qs.setZero();
      }
    }
    // Phasor A e^{i w t} advanced by e^{i w h} (no trigonometric call per step).
    Complex z = std::polar(hm.amplitude_m, hm.omega_rad_s * t0 + hm.phase_rad);
    const Complex rot = std::polar(1.0, hm.omega_rad_s * h);
    const Vec6c& x = hm.force_per_amplitude;
    for (Eigen::Index t = 0; t < n; ++t) {
      elevation[t] += z.real();
      for (int m = 0; m < 6; ++m) first(m, t) += (x[m] * z).real();
      if (slow_drift_)
        for (int m = 0; m < 3; ++m) {
          const Complex e = hm.drift_sqrt[m] * z;
          qa(m, t) += e;
          qs(m, t) += hm.drift_sign[m] * e;
        }
      z *= rot;
    }
  }
  flush();
}

}  // namespace moorspec::timedomain
