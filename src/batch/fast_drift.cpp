// Newman slow drift and mean drift in the batch fast path: per-condition tables and the per-case
// sums (physics, what differs from response::analyse: include/moorspec/batch/fast_drift.hpp).
#include "moorspec/batch/fast_drift.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "moorspec/batch/fast_sea_state.hpp"
#include "moorspec/batch/motion_pairs.hpp"

namespace moorspec::batch {

namespace {

constexpr double kTwoPi = 2.0 * units::pi;
constexpr int kMode[3] = {0, 1, 5};                       // surge, sway, yaw
constexpr int kEntryP[6] = {0, 1, 2, 0, 0, 1}, kEntryR[6] = {0, 1, 2, 1, 2, 2};  // e: 00 11 22 01 02 12

// LF spectra of the quantities under a force cross-spectrum constant in mu (the full path's solve).
Eigen::MatrixXd lf_spectra(const HydroDatabase& db, const response::MotionSystem& system,
                           const response::NaturalModes& modes, const Eigen::MatrixXd& rows, const Eigen::Matrix3d& s,
                           double step, std::size_t n_mu, double mu_top, const response::DriftOptions& o,
                           Eigen::VectorXd* mu) {
  response::DriftForceSpectrum f;
  f.mu_step_rad_s = step;
  f.s.assign(n_mu, s);
  const response::LowFrequencyResponse lf = response::low_frequency_response(db, system, f, rows, modes, mu_top, o);
  if (mu) *mu = lf.mu_rad_s;
  return lf.spectra;
}

}  // namespace

FastDrift build_fast_drift(const HydroDatabase& db, const response::MotionSystem& system,
                           const response::NaturalModes& modes, const response::TransferTable& headings,
                           const Eigen::MatrixXd& rows, const FastDriftOptions& o) {
  FastDrift out;
  if (!response::has_drift(db)) {
    out.note = "no mean drift coefficients in the database: no mean or slow drift";
    return out;
  }
  if (!(o.omega_step_rad_s > 0 && o.omega_step_rad_s < 0.1))
    throw InputError("<batch options>", "drift.omega_step_rad_s", "expected a step in (0, 0.1) rad/s");
  const double lo = db.omega_rad_s.front(), hi = db.omega_rad_s.back();
  out.n = static_cast<std::size_t>(std::ceil((hi - lo) / o.omega_step_rad_s)) + 1;
  out.step = (hi - lo) / static_cast<double>(out.n - 1);
  out.omega0 = lo;
  out.nh = headings.heading_count();
  out.nq = static_cast<std::size_t>(rows.rows());
  const std::size_t nj = 2 * out.n - 1, nh = out.nh, nq = out.nq, np = kMotionPairs;
  out.trapezoid.assign(out.n, out.step);
  out.trapezoid.front() = out.trapezoid.back() = 0.5 * out.step;

  // D_h on the half-step grid, A_h and X_h.
  Eigen::VectorXd half(static_cast<Eigen::Index>(nj));
  for (std::size_t j = 0; j < nj; ++j) half[static_cast<Eigen::Index>(j)] = lo + 0.5 * out.step * static_cast<double>(j);
  std::vector<Eigen::MatrixXd> dh(nh);
  for (std::size_t h = 0; h < nh; ++h)
    dh[h] = response::mean_drift_coefficients(db, system.cog_from_database_origin_m, half, headings.heading_rad[h]);
  out.d.assign(out.n * nh * 3, 0.0);
  out.a.assign(nj * nh * 6, 0.0);
  out.x.assign(nj * nh * 6, 0.0);
  for (std::size_t j = 0; j < nj; ++j)
    for (std::size_t h = 0; h < nh; ++h) {
      const auto jj = static_cast<Eigen::Index>(j);
      const std::size_t next = h + 1 < nh ? h + 1 : (headings.periodic ? 0 : nh);
      for (int e = 0; e < 6; ++e) {
        const double dp = dh[h](jj, kEntryP[e]), dr = dh[h](jj, kEntryR[e]);
        out.a[(j * nh + h) * 6 + e] = dp * dr;
        if (next < nh) out.x[(j * nh + h) * 6 + e] = dp * dh[next](jj, kEntryR[e]) + dh[next](jj, kEntryP[e]) * dr;
      }
      if (j % 2 == 0)
        for (int p = 0; p < 3; ++p) out.d[((j / 2) * nh + h) * 3 + p] = dh[h](jj, p);
    }

  // Mean offset per unit mean drift force (linearised statics): R = rows (C + K)^-1.
  const Eigen::FullPivLU<Mat6> lu(system.stiffness());
  if (!lu.isInvertible()) throw ModelError("fast slow drift: the restoring matrix C + K is singular");
  const Mat6 compliance = lu.inverse();
  out.mean_per_force.assign(nq * 3, 0.0);
  for (std::size_t q = 0; q < nq; ++q)
    for (int p = 0; p < 3; ++p)
      out.mean_per_force[q * 3 + p] = rows.row(static_cast<Eigen::Index>(q)).dot(compliance.col(kMode[p]));

  // LF kernels: unit force cross-spectra through the full path's LF solve, to 2x the highest
  // horizontal natural frequency (as response::analyse for Tp > ~2 T_n / 4; see fast_drift.hpp).
  double wn_max = 0;
  for (int i : {0, 1, 5})
    if (std::isfinite(modes.period_s[i]) && modes.period_s[i] > 0) wn_max = std::max(wn_max, kTwoPi / modes.period_s[i]);
  if (!(wn_max > 0)) throw ModelError("fast slow drift: no finite horizontal natural period");
  const double mu_top = 2.0 * wn_max;
  out.n_mu = static_cast<std::size_t>(std::ceil(mu_top / out.step)) + 2;
  // The kernels are of the 21 motion pairs (motion_pairs.hpp), not of the rows: the LF solve runs
  // for the rows e_i and e_i + e_j, whose spectra give G_ii and G_ij = (S_i+j - G_ii - G_jj) / 2.
  Eigen::MatrixXd pair_rows = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(np), 6);
  for (int e = 0; e < kMotionPairs; ++e) {
    pair_rows(e, kMotionPair.i[e]) = 1.0;
    pair_rows(e, kMotionPair.j[e]) = 1.0;
  }
  Eigen::VectorXd mu;
  std::vector<Eigen::MatrixXd> g(6);
  for (int e = 0; e < 3; ++e) {
    Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
    s(e, e) = 1.0;
    g[e] = lf_spectra(db, system, modes, pair_rows, s, out.step, out.n_mu, mu_top, o.drift, &mu);
  }
  for (int e = 3; e < 6; ++e) {
    // |H_p + H_r|^2 (never clipped at 0) minus the two diagonal terms: 2 Re(H_p conj H_r).
    Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
    const int p = kEntryP[e], r = kEntryR[e];
    s(p, p) = s(r, r) = s(p, r) = s(r, p) = 1.0;
    g[e] = lf_spectra(db, system, modes, pair_rows, s, out.step, out.n_mu, mu_top, o.drift, nullptr) - g[p] - g[r];
  }
  int diagonal[6] = {};
  for (int e = 0; e < kMotionPairs; ++e)
    if (kMotionPair.i[e] == kMotionPair.j[e]) diagonal[kMotionPair.i[e]] = e;
  for (auto& ge : g) {
    const Eigen::MatrixXd spectra = ge;
    for (int e = 0; e < kMotionPairs; ++e) {
      const int i = kMotionPair.i[e], j = kMotionPair.j[e];
      if (i != j) ge.row(e) = 0.5 * (spectra.row(e) - spectra.row(diagonal[i]) - spectra.row(diagonal[j]));
    }
  }
  out.kernel.assign(4 * out.n_mu * 6 * np, 0.0);
  for (Eigen::Index j = 0; j < mu.size(); ++j) {
    // trapezoidal weight of node j (the moments of the full path: response::row_moments)
    const double wj = 0.5 * ((j + 1 < mu.size() ? mu[j + 1] - mu[j] : 0.0) + (j > 0 ? mu[j] - mu[j - 1] : 0.0));
    const double xm = mu[j] / out.step;
    const std::size_t m = static_cast<std::size_t>(std::floor(xm));
    const double t = xm - static_cast<double>(m);
    const double powers[4] = {1.0, mu[j], mu[j] * mu[j], mu[j] * mu[j] * mu[j] * mu[j]};
    for (int k = 0; k < 4; ++k)
      for (const auto& [mm, phi] : {std::pair<std::size_t, double>{m, 1.0 - t}, std::pair<std::size_t, double>{m + 1, t}}) {
        if (mm >= out.n_mu || phi == 0.0) continue;
        for (int e = 0; e < 6; ++e) {
          double* kk = out.kernel.data() + ((static_cast<std::size_t>(k) * out.n_mu + mm) * 6 + static_cast<std::size_t>(e)) * np;
          const double c = wj * powers[k] * phi;
          for (std::size_t q = 0; q < np; ++q) kk[q] += c * g[static_cast<std::size_t>(e)](static_cast<Eigen::Index>(q), j);
        }
      }
  }
  out.enabled = true;
  out.note = "slow drift: Newman's approximation (mean drift coefficients of the database), force samples every " +
             std::to_string(out.step).substr(0, 6) + " rad/s to " + std::to_string(mu_top).substr(0, 5) +
             " rad/s; mean drift in the means linearised about the equilibrium without drift";
  return out;
}

void add_slow_drift(const FastDrift& dr, const response::TransferTable& headings, double hs_m, double tp_s, double gamma,
                    double alpha, double direction_rad, const std::vector<waves::HeadingWeight>& offsets,
                    bool independent_directions, FastDriftWorkspace& ws, double* m0, double* m1, double* m2, double* m4,
                    double* mean_shift, Eigen::Vector3d* mean_drift) {
  if (!dr.enabled) return;
  const std::size_t n = dr.n, nh = dr.nh, nq = dr.nq, n_mu = dr.n_mu, np = kMotionPairs;
  ws.density.resize(n);
  ws.coeff_mean.assign(nh, 0.0);
  ws.coeff_a.assign(nh, 0.0);
  ws.coeff_b.assign(nh, 0.0);
  ws.e.resize(12 * n);
  ws.force.resize(n_mu * 6);
  // The density on the uniform grid and its support.
  const JonswapDensity jonswap(hs_m, tp_s, gamma, alpha);
  const double wp = jonswap.peak_rad_s();
  std::size_t i_lo = n, i_hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = dr.omega0 + dr.step * static_cast<double>(i);
    const double s = w < 0.3 * wp ? 0.0 : jonswap(w);
    ws.density[i] = s;
    if (s > 0) {
      i_lo = std::min(i_lo, i);
      i_hi = i;
    }
  }
  if (i_lo > i_hi) return;
  // Heading coefficients: linear in D for the mean drift, quadratic (pairs) for the force spectrum.
  auto add_pair = [&](double beta, double weight) {
    const FrequencyBracket b = headings.heading_bracket(beta);
    if (b.lower == b.upper) {
      ws.coeff_a[b.lower] += weight;
      return;
    }
    const double t = b.weight_upper, s = 1.0 - t;
    ws.coeff_a[b.lower] += weight * s * s;
    ws.coeff_a[b.upper] += weight * t * t;
    ws.coeff_b[b.lower] += weight * s * t;
  };
  for (const auto& a : offsets) {
    const FrequencyBracket b = headings.heading_bracket(direction_rad + a.heading_rad);
    ws.coeff_mean[b.lower] += a.weight * (1.0 - b.weight_upper);
    ws.coeff_mean[b.upper] += a.weight * b.weight_upper;
    if (independent_directions || offsets.size() == 1) {
      add_pair(direction_rad + a.heading_rad, a.weight * a.weight);
      continue;
    }
    for (const auto& c : offsets) add_pair(direction_rad + 0.5 * (a.heading_rad + c.heading_rad), a.weight * c.weight);
  }
  ws.active.clear();
  for (std::size_t h = 0; h < nh; ++h)
    if (ws.coeff_a[h] != 0.0 || ws.coeff_b[h] != 0.0 || ws.coeff_mean[h] != 0.0) ws.active.push_back(static_cast<int>(h));
  // Mean drift force F = 2 int S D dw and its linearised effect on the means.
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (std::size_t i = i_lo; i <= i_hi; ++i) {
    const double k = 2.0 * dr.trapezoid[i] * ws.density[i];
    for (int h : ws.active) {
      const double c = k * ws.coeff_mean[static_cast<std::size_t>(h)];
      if (c == 0.0) continue;
      const double* d = dr.d.data() + (i * nh + static_cast<std::size_t>(h)) * 3;
      f[0] += c * d[0];
      f[1] += c * d[1];
      f[2] += c * d[2];
    }
  }
  if (mean_drift) *mean_drift = f;
  for (std::size_t q = 0; q < nq; ++q) {
    const double* r = dr.mean_per_force.data() + q * 3;
    mean_shift[q] += r[0] * f[0] + r[1] * f[1] + r[2] * f[2];
  }
  // E(w) on the half-step grid where the integrand lives, stored per entry and parity of the
  // half-step index (e[(k * 2 + parity) * n + i] = E_k(w_i + parity dw / 2)) so that the force
  // sums below read contiguous memory.
  const std::size_t j_lo = 2 * i_lo, j_hi = 2 * i_hi;
  for (std::size_t j = j_lo; j <= j_hi; ++j) {
    double e[6] = {0, 0, 0, 0, 0, 0};
    for (int h : ws.active) {
      const double ca = ws.coeff_a[static_cast<std::size_t>(h)], cb = ws.coeff_b[static_cast<std::size_t>(h)];
      const double* a = dr.a.data() + (j * nh + static_cast<std::size_t>(h)) * 6;
      const double* x = dr.x.data() + (j * nh + static_cast<std::size_t>(h)) * 6;
      for (int k = 0; k < 6; ++k) e[k] += ca * a[k] + cb * x[k];
    }
    for (std::size_t k = 0; k < 6; ++k) ws.e[(k * 2 + j % 2) * n + j / 2] = e[k];
  }
  // The Newman force samples S_F(mu_m) = 8 dw sum_i S(w_i) S(w_i + mu_m) E(w_i + mu_m / 2): the
  // mid-frequency index 2 i + m is the even node i + m / 2 or the odd node i + (m - 1) / 2.
  std::fill(ws.force.begin(), ws.force.end(), 0.0);
  const std::size_t m_max = std::min(n_mu - 1, i_hi - i_lo);
  const double* __restrict density = ws.density.data();
  for (std::size_t m = 0; m <= m_max; ++m) {
    const std::size_t parity = m % 2, shift = m / 2;
    const double* __restrict e0 = ws.e.data() + (0 * 2 + parity) * n + shift;
    const double* __restrict e1 = ws.e.data() + (1 * 2 + parity) * n + shift;
    const double* __restrict e2 = ws.e.data() + (2 * 2 + parity) * n + shift;
    const double* __restrict e3 = ws.e.data() + (3 * 2 + parity) * n + shift;
    const double* __restrict e4 = ws.e.data() + (4 * 2 + parity) * n + shift;
    const double* __restrict e5 = ws.e.data() + (5 * 2 + parity) * n + shift;
    double a0 = 0, a1 = 0, a2 = 0, a3 = 0, a4 = 0, a5 = 0;
#pragma omp simd reduction(+ : a0, a1, a2, a3, a4, a5)
    for (std::size_t i = i_lo; i <= i_hi - m; ++i) {
      const double ss = density[i] * density[i + m];
      a0 += ss * e0[i];
      a1 += ss * e1[i];
      a2 += ss * e2[i];
      a3 += ss * e3[i];
      a4 += ss * e4[i];
      a5 += ss * e5[i];
    }
    double* f = ws.force.data() + m * 6;
    const double scale = 8.0 * dr.step;
    f[0] = scale * a0;
    f[1] = scale * a1;
    f[2] = scale * a2;
    f[3] = scale * a3;
    f[4] = scale * a4;
    f[5] = scale * a5;
  }
  // LF moments through the kernels: for each moment order a product of the (m, e) x pair kernel
  // block with the force samples (Eigen's matrix-vector kernel; no allocation, fixed-size result).
  using KernelBlock = Eigen::Matrix<double, Eigen::Dynamic, kMotionPairs, Eigen::RowMajor>;
  const Eigen::Index rows = static_cast<Eigen::Index>((m_max + 1) * 6);
  const Eigen::Map<const Eigen::VectorXd> force(ws.force.data(), rows);
  double* moments[4] = {m0, m1, m2, m4};
  for (std::size_t k = 0; k < 4; ++k) {
    const Eigen::Map<const KernelBlock> kernel(dr.kernel.data() + k * n_mu * 6 * np, rows, kMotionPairs);
    Eigen::Map<Eigen::Matrix<double, kMotionPairs, 1>> out(moments[k]);
    out.noalias() += kernel.transpose() * force;
  }
}

}  // namespace moorspec::batch
