// Synthetic campaigns (issue 8); see synthetic.hpp.
#include "moorspec/validation/synthetic.hpp"

#include <complex>
#include <random>
#include <unsupported/Eigen/FFT>

namespace moorspec::validation {

nlohmann::json SynthesisRecord::json() const {
  nlohmann::json p = nlohmann::json::array();
  for (const auto& [c, v] : plants) p.push_back({{"cause", candidate_spec(c).name}, {"parameter", candidate_spec(c).parameter}, {"value", v}});
  return {{"planted", p}, {"seed", seed}, {"periods", periods}};
}

Eigen::MatrixXd simulate_line_records(const PeriodResponse& r, int intervals, double dt, double interval_s,
                                      std::uint64_t seed) {
  const auto& res = r.result;
  std::vector<Eigen::Index> line_rows;
  for (std::size_t i = 0; i < res.quantities.size(); ++i)
    if (res.quantities[i].quantity.kind == response::QuantityKind::line) line_rows.push_back(static_cast<Eigen::Index>(i));
  const Eigen::Index Q = static_cast<Eigen::Index>(line_rows.size());
  const long samples = std::lround(intervals * interval_s / dt);
  long m = 1;
  while (m < samples) m *= 2;
  const double dw = 2.0 * units::pi / (static_cast<double>(m) * dt);
  // Wave-frequency part on the record's Fourier grid inside the response grid's range: the
  // transfer functions of the truth's own system (one LU per frequency, all headings).
  const double lo = res.omega_rad_s[0], hi = res.omega_rad_s[res.omega_rad_s.size() - 1];
  std::vector<long> bins;
  for (long j = 1; j < m / 2; ++j)
    if (j * dw >= lo && j * dw <= hi) bins.push_back(j);
  Eigen::VectorXd omega(static_cast<Eigen::Index>(bins.size()));
  for (std::size_t k = 0; k < bins.size(); ++k) omega[static_cast<Eigen::Index>(k)] = bins[k] * dw;
  Eigen::MatrixXd rows(Q, 6);
  for (Eigen::Index q = 0; q < Q; ++q) rows.row(q) = res.quantities[static_cast<std::size_t>(line_rows[q])].quantity.row;
  const response::TransferTable table = response::compute_transfer(r.database->database, res.system, omega, rows);
  const std::size_t nh = table.heading_count();

  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * units::pi);
  std::vector<Eigen::VectorXcd> spectrum(static_cast<std::size_t>(Q), Eigen::VectorXcd::Zero(m));
  for (const auto& comp : r.sea.components) {
    const FrequencyBracket b = table.heading_bracket(comp.heading_rad);
    for (std::size_t k = 0; k < bins.size(); ++k) {
      const double s = comp.spectrum->density_m2s_rad(omega[static_cast<Eigen::Index>(k)]);
      if (!(s > 0)) continue;
      const std::complex<double> a = std::sqrt(2.0 * s * dw) * std::polar(1.0, phase(rng));
      const Eigen::Index c0 = static_cast<Eigen::Index>(k * nh + b.lower), c1 = static_cast<Eigen::Index>(k * nh + b.upper);
      for (Eigen::Index q = 0; q < Q; ++q)
        spectrum[static_cast<std::size_t>(q)][bins[k]] +=
            a * ((1.0 - b.weight_upper) * table.output(q, c0) + b.weight_upper * table.output(q, c1));
    }
  }
  // Low-frequency part: each line's own slow-drift spectrum (x factor^2), independent phases.
  if (res.mu_rad_s.size() > 1) {
    const double f2 = r.slow_drift_factor * r.slow_drift_factor;
    const double mlo = res.mu_rad_s[0], mhi = res.mu_rad_s[res.mu_rad_s.size() - 1];
    for (Eigen::Index q = 0; q < Q; ++q) {
      const Eigen::Index row = line_rows[q];
      Eigen::Index i = 0;
      for (long j = 1; j < m / 2 && j * dw <= mhi; ++j) {
        const double mu = j * dw;
        if (mu < mlo) continue;
        while (i + 2 < res.mu_rad_s.size() && res.mu_rad_s[i + 1] < mu) ++i;
        const double t = (mu - res.mu_rad_s[i]) / (res.mu_rad_s[i + 1] - res.mu_rad_s[i]);
        const double s = f2 * ((1 - t) * res.low_frequency_spectra(row, i) + t * res.low_frequency_spectra(row, i + 1));
        if (s > 0) spectrum[static_cast<std::size_t>(q)][j] += std::sqrt(2.0 * s * dw) * std::polar(1.0, phase(rng));
      }
    }
  }
  // x(t_n) = Re sum_j c_j exp(i w_j t_n): inverse DFT (Eigen's inverse divides by m).
  Eigen::FFT<double> fft;
  Eigen::MatrixXd out(Q, samples);
  Eigen::VectorXcd time(m);
  for (Eigen::Index q = 0; q < Q; ++q) {
    fft.inv(time, spectrum[static_cast<std::size_t>(q)]);
    const double mean = res.quantities[static_cast<std::size_t>(line_rows[q])].quantity.mean;
    for (long n = 0; n < samples; ++n) out(q, n) = mean + static_cast<double>(m) * time[n].real();
  }
  return out;
}

Campaign synthesise_campaign(const Campaign& base, const CampaignModel& model, const SynthesisOptions& o,
                             SynthesisRecord* record) {
  ModelAdjustment truth;
  for (const auto& [c, v] : o.plants) set_parameter(truth, c, v);
  Campaign out = base;
  out.name = base.name + " (synthetic)";
  out.periods.clear();
  std::vector<const Period*> chosen;
  for (const auto& p : base.periods) {
    if (!model.unpredictable_reason(p).empty()) continue;
    if (p.dominant_load == "wind" && !o.include_wind_periods) continue;
    chosen.push_back(&p);
  }
  std::vector<Period> periods(chosen.size());
  std::vector<std::string> errors(chosen.size());
#pragma omp parallel for schedule(dynamic)
  for (int i = 0; i < static_cast<int>(chosen.size()); ++i) {
    try {
      Period p = *chosen[i];
      const PeriodResponse r = model.respond(p, truth);
      const int n = p.intervals;
      const long per = std::lround(o.interval_s / o.time_step_s);
      const Eigen::MatrixXd rec =
          simulate_line_records(r, n, o.time_step_s, o.interval_s, o.seed * 1000003ULL + static_cast<std::uint64_t>(i));
      p.lines.clear();
      int q = 0;
      for (const auto& quantity : r.result.quantities) {
        if (quantity.quantity.kind != response::QuantityKind::line) continue;
        std::vector<IntervalRecord> intervals;
        for (int k = 0; k < n; ++k) {
          const auto seg = rec.row(q).segment(k * per, per);
          intervals.push_back({k, quantity.quantity.index + 1, seg.mean(), seg.minCoeff(), seg.maxCoeff()});
        }
        bool spring = false;
        for (const auto& g : base.groups)
          for (int id : g.lines)
            if (id == quantity.quantity.index + 1) spring = g.name.find("spring") != std::string::npos;
        std::optional<double> reference;
        if (p.maxima_reference == "overall_mean") reference = rec.row(q).head(n * per).mean();
        p.lines.push_back(reduce_intervals(quantity.quantity.index + 1, intervals, spring, reference));
        ++q;
      }
      p.lines_source = "synthetic";
      p.runs.clear();
      p.reference_run.clear();
      periods[i] = std::move(p);
    } catch (const std::exception& e) {
      errors[i] = e.what();
    }
  }
  for (std::size_t i = 0; i < chosen.size(); ++i)
    if (!errors[i].empty()) throw ModelError("synthetic period " + chosen[i]->id + ": " + errors[i]);
  out.periods = std::move(periods);
  if (record) {
    record->plants = o.plants;
    record->seed = o.seed;
    record->periods.clear();
    for (const auto& p : out.periods) record->periods.push_back(p.id);
  }
  return out;
}

}  // namespace moorspec::validation
