// Predictions of campaign periods (issue 8); see prediction.hpp.
#include "moorspec/validation/prediction.hpp"

#include <algorithm>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <random>
#include <unsupported/Eigen/FFT>

#include "moorspec/core/json_input.hpp"
#include "moorspec/mooring/statics.hpp"
#include "moorspec/response/berth_case.hpp"
#include "moorspec/response/element_maxima.hpp"
#include "moorspec/waves/spectrum.hpp"

namespace moorspec::validation {
namespace fs = std::filesystem;

const LinePrediction* PeriodPrediction::find(int id) const {
  for (const auto& l : lines)
    if (l.id == id) return &l;
  return nullptr;
}

Eigen::MatrixXd simulate_line_records(const PeriodResponse& r, int intervals, double dt, double interval_s,
                                      std::uint64_t seed, int repeats) {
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
  Eigen::FFT<double> fft;
  Eigen::MatrixXd out(Q, samples * repeats);
  Eigen::VectorXcd time(m);
  std::vector<Eigen::VectorXcd> spectrum(static_cast<std::size_t>(Q), Eigen::VectorXcd::Zero(m));
  for (int rep = 0; rep < repeats; ++rep) {
    for (auto& s : spectrum) s.setZero();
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
      const bool gusts = res.wind_spectra.size() > 0;
      const double mlo = res.mu_rad_s[0], mhi = res.mu_rad_s[res.mu_rad_s.size() - 1];
      for (Eigen::Index q = 0; q < Q; ++q) {
        const Eigen::Index row = line_rows[q];
        Eigen::Index i = 0;
        for (long j = 1; j < m / 2 && j * dw <= mhi; ++j) {
          const double mu = j * dw;
          if (mu < mlo) continue;
          while (i + 2 < res.mu_rad_s.size() && res.mu_rad_s[i + 1] < mu) ++i;
          const double t = (mu - res.mu_rad_s[i]) / (res.mu_rad_s[i + 1] - res.mu_rad_s[i]);
          const double lf = (1 - t) * res.low_frequency_spectra(row, i) + t * res.low_frequency_spectra(row, i + 1);
          const double wind = gusts ? (1 - t) * res.wind_spectra(row, i) + t * res.wind_spectra(row, i + 1) : 0.0;
          const double s = f2 * (lf - wind) + wind;  // the factor scales the slow-drift part only
          if (s > 0) spectrum[static_cast<std::size_t>(q)][j] += std::sqrt(2.0 * s * dw) * std::polar(1.0, phase(rng));
        }
      }
    }
    // x(t_n) = Re sum_j c_j exp(i w_j t_n): inverse DFT (Eigen's inverse divides by m).
    for (Eigen::Index q = 0; q < Q; ++q) {
      fft.inv(time, spectrum[static_cast<std::size_t>(q)]);
      const double mean = res.quantities[static_cast<std::size_t>(line_rows[q])].quantity.mean;
      const std::size_t line = static_cast<std::size_t>(res.quantities[static_cast<std::size_t>(line_rows[q])].quantity.index);
      const MooringLine* law = r.line_laws.empty() ? nullptr : &r.line_laws[line];
      // Through the law: x = x0 + (T_lin - T0) / k_tangent (the tension row is k times the distance row).
      const double x0 = res.equilibrium.lines[line].distance_m, k = res.equilibrium.lines[line].axial_stiffness_N_m;
      for (long n = 0; n < samples; ++n) {
        const double linear = mean + static_cast<double>(m) * time[n].real();
        out(q, rep * samples + n) = law && k > 0 ? law->tension(x0 + (linear - mean) / k) : linear;
      }
    }
  }
  return out;
}

std::vector<LineStatistics> reduce_record(const Eigen::MatrixXd& rec, const std::vector<int>& ids, int n, long per,
                                          const std::vector<int>& springs, bool overall_mean_reference) {
  std::vector<LineStatistics> out;
  for (Eigen::Index q = 0; q < rec.rows(); ++q) {
    const int id = ids[static_cast<std::size_t>(q)];
    std::vector<IntervalRecord> intervals;
    for (int k = 0; k < n; ++k) {
      const auto seg = rec.row(q).segment(k * per, per);
      intervals.push_back({k, id, seg.mean(), seg.minCoeff(), seg.maxCoeff()});
    }
    const bool spring = std::find(springs.begin(), springs.end(), id) != springs.end();
    std::optional<double> reference;
    if (overall_mean_reference) reference = rec.row(q).head(n * per).mean();
    out.push_back(reduce_intervals(id, intervals, spring, reference));
  }
  return out;
}

double jonswap_tm01_over_tp(double gamma) {
  // Tm01 = 2 pi m0 / m1 of the spectrum with Tp = 1 s: trapezoid on a fine grid to 12 wp plus
  // the analytic moments of the omega^-5 tail beyond.
  waves::JonswapParameters p;
  p.hs_m = 1.0;
  p.tp_s = 1.0;
  p.gamma = gamma;
  const auto s = waves::make_jonswap(p);
  const double wp = 2.0 * units::pi;
  double m0 = 0, m1 = 0, prev0 = 0, prev1 = 0;
  const int n = 6000;
  const double dw = 12.0 * wp / n;
  for (int i = 1; i <= n; ++i) {
    const double w = i * dw, d = s->density_m2s_rad(w);
    m0 += 0.5 * (prev0 + d) * dw;
    m1 += 0.5 * (prev1 + w * d) * dw;
    prev0 = d;
    prev1 = w * d;
  }
  // Tail beyond 12 wp: S ~ C w^-5 (both shapes), C = S(w_max) w_max^5; analytic moments.
  const double wmax = n * dw, c = prev0 * std::pow(wmax, 5);
  m0 += c / (4.0 * std::pow(wmax, 4));
  m1 += c / (3.0 * std::pow(wmax, 3));
  return 2.0 * units::pi * m0 / m1;
}

Period with_run_inputs(const Period& period, const ReferenceRun& run) {
  Period p = period;
  p.water_level_m = run.water_level_m;
  p.waves = run.waves;
  p.wind = run.wind;
  p.current = run.current;
  return p;
}

CampaignModel::CampaignModel(const Campaign& campaign, const std::string& default_hydro, PredictionOptions options)
    : options_(std::move(options)) {
  design_file_ = campaign.design_path;
  if (design_file_.empty() || !fs::exists(design_file_))
    throw InputError(campaign.file, "/design", "design file \"" + design_file_ + "\" not found");
  design_json_ = parse_json_file(design_file_);
  const std::shared_ptr<const Design> design = design_for(ModelAdjustment{});  // validates the design once, up front
  // The campaign's database, else the caller's, else the search path of every command
  // (MOORSPEC_HYDRO, the design file's "hydro" field, the installed share/moorspec/hydro).
  hydro_ = campaign.hydro_path.empty() ? default_hydro : campaign.hydro_path;
  if (hydro_.empty()) hydro_ = response::default_hydro_path(design_file_, design->hydro_path);
  if (hydro_.empty() || !fs::exists(hydro_))
    throw InputError(campaign.file, "/hydro",
                     "hydro database \"" + hydro_ + "\" not found (the campaign's \"hydro\", --hydro, MOORSPEC_HYDRO, "
                     "the design file's \"hydro\", share/moorspec/hydro)");
  for (const auto& g : campaign.groups)
    if (g.name.find("spring") != std::string::npos) spring_lines_.insert(spring_lines_.end(), g.lines.begin(), g.lines.end());
}

std::string condition_key(const Period& period) {
  std::string key = std::to_string(period.loading_pct) + "|" + std::to_string(period.water_level_m) + "|" +
                    period.maxima_reference;
  for (const auto& w : period.waves)
    key += "|" + std::to_string(w.hs_m) + "," + std::to_string(w.period_s) + "," + std::to_string(w.period_is_tm01) +
           "," + std::to_string(w.gamma) + "," + std::to_string(w.direction_deg) + "," +
           std::to_string(w.spreading_deg.value_or(-1));
  for (const auto* f : {&period.wind, &period.current})
    key += f->has_value() ? "|" + std::to_string((*f)->speed_m_s) + "," + std::to_string((*f)->direction_deg) : "|-";
  return key;
}

std::vector<std::pair<double, double>> CampaignModel::sampling_correction(const Period& period) const {
  // Keyed and seeded by the conditions, not the period's name: two periods at the same conditions
  // (a synthetic campaign's repeats) get the same correction, computed once.
  const std::string key = condition_key(period);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = corrections_.find(key);
    if (it != corrections_.end()) return it->second;
  }
  const PeriodResponse base = respond(period, ModelAdjustment{});
  const double dt = 0.5, interval = options_.response.statistics.interval_s;
  const long per = std::lround(interval / dt);
  std::vector<int> ids;
  std::vector<double> spectral_10, spectral_3h;
  for (const auto& q : base.result.quantities)
    if (q.quantity.kind == response::QuantityKind::line) {
      ids.push_back(q.quantity.index + 1);
      spectral_10.push_back(q.combined.mean_max_interval);
      spectral_3h.push_back(q.combined.max_duration);
    }
  // Independent records of up to 64 intervals (shorter transforms), one transfer table.
  const int chunk = std::min(64, options_.sampled_intervals);
  const int repeats = (options_.sampled_intervals + chunk - 1) / chunk;
  std::uint64_t seed = options_.sampling_seed;
  for (char ch : key) seed = seed * 131 + static_cast<unsigned char>(ch);
  const Eigen::MatrixXd rec = simulate_line_records(base, chunk, dt, interval, seed, repeats);
  const int done = chunk * repeats;
  const auto stats = reduce_record(rec, ids, done, per, spring_lines_, period.maxima_reference == "overall_mean");
  std::vector<double> s10(ids.size()), s3(ids.size());
  for (std::size_t l = 0; l < ids.size(); ++l) {
    s10[l] = stats[l].max_mean_N * done;
    s3[l] = stats[l].max_3h_N * done;
  }
  std::vector<std::pair<double, double>> k(ids.size(), {1.0, 1.0});
  for (std::size_t l = 0; l < ids.size(); ++l) {
    const double m10 = s10[l] / done, m3 = s3[l] / done;
    if (spectral_10[l] > 0 && m10 > 0) k[static_cast<std::size_t>(ids[l] - 1)].first = m10 / spectral_10[l];
    if (spectral_3h[l] > 0 && m3 > 0) k[static_cast<std::size_t>(ids[l] - 1)].second = m3 / spectral_3h[l];
  }
  std::lock_guard<std::mutex> lock(mutex_);
  corrections_.emplace(key, k);
  return k;
}

std::shared_ptr<const Design> CampaignModel::design_for(const ModelAdjustment& a) const {
  const std::pair<double, double> key{a.tail_strain_factor, a.pretension_factor};
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = designs_.find(key);
    if (it != designs_.end()) return it->second;
  }
  nlohmann::json j = design_json_;
  // Tension-independent tail stiffness change: the synthetic (tail) segments' strain x factor.
  if (a.tail_strain_factor != 1.0 && j.contains("line_types"))
    for (auto& [name, t] : j["line_types"].items())
      if (t.value("material", "") == "synthetic" && t.contains("strain_pct"))
        for (auto& s : t["strain_pct"]) s = s.get<double>() * a.tail_strain_factor;
  if (a.pretension_factor != 1.0 && j.contains("lines"))
    for (auto& l : j["lines"]) {
      if (l.contains("pretension_t")) l["pretension_t"] = l["pretension_t"].get<double>() * a.pretension_factor;
      if (l.contains("pretension_kN")) l["pretension_kN"] = l["pretension_kN"].get<double>() * a.pretension_factor;
    }
  auto d = std::make_shared<Design>(design_from_json(j, design_file_));
  set_lengths_from_pretension(*d);
  std::lock_guard<std::mutex> lock(mutex_);
  designs_.emplace(key, d);
  return d;
}

std::shared_ptr<const response::DatabaseChoice> CampaignModel::database_for(double draft_m, double depth_m) const {
  const std::pair<double, double> key{std::round(draft_m * 1000) / 1000, std::round(depth_m * 1000) / 1000};
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = databases_.find(key);
    if (it != databases_.end()) return it->second;
  }
  auto c = std::make_shared<response::DatabaseChoice>(response::choose_database(hydro_, key.first, key.second));
  c->database = response::prepare_headings(c->database);
  std::lock_guard<std::mutex> lock(mutex_);
  databases_.emplace(key, c);
  return c;
}

waves::DirectionalSeaState CampaignModel::sea_state(const std::vector<WaveRecord>& records,
                                                    const ModelAdjustment& a) const {
  std::vector<waves::WaveSystem> systems;
  for (const auto& w : records) {
    if (!(w.hs_m > 0)) continue;
    waves::JonswapParameters p;
    p.hs_m = w.hs_m;
    p.gamma = w.gamma;
    p.tp_s = (w.period_is_tm01 ? w.period_s / jonswap_tm01_over_tp(w.gamma) : w.period_s) * a.period_factor;
    waves::WaveSystem s;
    s.label = w.label;
    s.spectrum = waves::make_jonswap(p);
    s.direction_rad = (w.direction_deg + a.direction_offset_deg) * units::deg;
    s.shoaling_factor = a.shoaling_factor;
    const double width = w.spreading_deg.value_or(0.0) * a.spreading_factor;
    if (width > 0.25) {
      s.spreading.type = waves::SpreadingType::wrapped_normal;
      s.spreading.sigma_rad = (width) * units::deg;
      s.spreading.headings = options_.spreading_headings;
    }
    systems.push_back(std::move(s));
  }
  return waves::make_sea_state(std::move(systems));
}

std::string CampaignModel::unpredictable_reason(const Period& period) const {
  bool any = false;
  for (const auto& w : period.waves) any = any || w.hs_m > 0;
  if (!any) return "no wave system with Hs > 0 (only wave loads are modelled)";
  // The response chain needs the waves' energy inside the database's frequency range.
  const std::shared_ptr<const Design> d = design_for(ModelAdjustment{});
  const LoadingCondition lc = d->ship.at_loading(period.loading_pct);
  const auto db = database_for(lc.draft_m, period.water_level_m - d->jetty.bottom_level_m);
  const auto sea = sea_state(period.waves, ModelAdjustment{});
  const double lo = db->database.omega_rad_s.front(), hi = db->database.omega_rad_s.back();
  const double fraction = waves::energy_fraction_in_range(sea, lo, hi);
  if (fraction < options_.response.min_energy_fraction)
    return "only " + std::to_string(100.0 * fraction).substr(0, 4) + " % of the wave energy lies inside the hydro database's " +
           std::to_string(2 * units::pi / hi).substr(0, 4) + ".." + std::to_string(2 * units::pi / lo).substr(0, 5) +
           " s (short sea waves below its shortest period)";
  return "";
}

Vec6 CampaignModel::sway_yaw_critical_damping(const Period& period) const {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = critical_damping_.find(condition_key(period));
    if (it != critical_damping_.end()) return it->second;
  }
  // 2 (M + A(w_n))_ii w_n of the baseline's moored sway and yaw modes: the extension's damping is
  // then a fraction of critical, comparable between periods.
  const PeriodResponse base = respond(period, ModelAdjustment{});
  Vec6 crit = Vec6::Zero();
  for (int i : {1, 5}) {
    const double tn = base.result.modes.period_s[i];
    if (!std::isfinite(tn) || tn <= 0) continue;
    const double wn = 2.0 * units::pi / tn;
    Mat6 am, bm;
    response::radiation_at_cog(base.database->database, base.result.system.transport, wn, am, bm);
    crit[i] = 2.0 * (base.result.system.mass(i, i) + am(i, i)) * wn;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  critical_damping_.emplace(condition_key(period), crit);
  return crit;
}

PeriodResponse CampaignModel::respond(const Period& period, const ModelAdjustment& a) const {
  const std::string why = unpredictable_reason(period);
  if (!why.empty()) throw ModelError("period " + period.id + ": " + why);
  std::shared_ptr<const Design> shared = design_for(a);
  const Design* design = shared.get();
  Design modified;
  if (a.roll_damping_factor != 1.0 || a.sway_yaw_damping_ratio != 0.0) {
    modified = shared->clone();
    modified.viscous_damping[3] *= a.roll_damping_factor;
    if (a.sway_yaw_damping_ratio != 0.0) {
      const Vec6 crit = sway_yaw_critical_damping(period);
      modified.viscous_damping[1] += a.sway_yaw_damping_ratio * crit[1];
      modified.viscous_damping[5] += a.sway_yaw_damping_ratio * crit[5];
    }
    design = &modified;
  }
  const double loading = std::clamp(period.loading_pct + a.loading_offset_pct, 0.0, 100.0);
  const LoadingCondition lc = design->ship.at_loading(loading);
  // The database is chosen at the recorded water level: the water-level extension acts on the line
  // geometry only (robust to the database's depth step until depth interpolation exists).
  const double depth = period.water_level_m - design->jetty.bottom_level_m;
  PeriodResponse out;
  out.database = database_for(lc.draft_m, depth);
  out.sea = sea_state(period.waves, a);
  out.slow_drift_factor = a.slow_drift_factor;
  BerthCondition condition;
  condition.water_level_m = period.water_level_m + a.water_level_offset_m;
  condition.loading_pct = loading;
  response::ResponseOptions ro = options_.response;
  const bool element_law = ro.linearisation.maxima == response::ElementMaxima::element_law;
  if (element_law && ro.linearisation.method != response::MooringLinearisation::tangent)
    throw InputError("<prediction options>", "response.linearisation",
                     "element-law maxima in validation need the tangent linearisation (the distance is recovered "
                     "from the tension row as T / k_tangent)");
  if (options_.model_wind_and_current) {
    // Directions as the report's input (6.2): where wind and current go TO, relative to the ship.
    if (period.wind && period.wind->speed_m_s * a.wind_speed_factor > 0) {
      ro.environment.wind.speed_m_s = period.wind->speed_m_s * a.wind_speed_factor;
      ro.environment.wind.direction_rad = period.wind->direction_deg * units::deg;
      ro.environment.wind.height_m = environment::reference_height_m;
      ro.environment.wind.spectrum = options_.gust_spectrum;
    }
    if (period.current && period.current->speed_m_s > 0) {
      ro.environment.current.speed_m_s = period.current->speed_m_s;
      ro.environment.current.direction_rad = period.current->direction_deg * units::deg;
    }
  }
  out.result = response::analyse(*design, condition, out.database->database, out.sea, ro);
  if (element_law) out.line_laws = design->lines;  // lengths set from the pretension targets by design_for
  return out;
}

namespace {
std::string adjustment_key(const ModelAdjustment& a) {
  char buf[420];
  std::snprintf(buf, sizeof buf, "%.17g|%.17g|%.17g|%.17g|%.17g|%.17g|%.17g|%.17g|%.17g|%.17g|%.17g|%.17g",
                a.direction_offset_deg, a.spreading_factor, a.shoaling_factor, a.period_factor, a.tail_strain_factor,
                a.pretension_factor, a.water_level_offset_m, a.loading_offset_pct, a.roll_damping_factor,
                a.sway_yaw_damping_ratio, a.slow_drift_factor, a.wind_speed_factor);
  return buf;
}
}  // namespace

PeriodPrediction CampaignModel::predict(const Period& period, const ModelAdjustment& a) const {
  // The analysis depends on the period's conditions and the adjustment only, and not on the
  // slow-drift factor (it scales the drift part of the low-frequency moments afterwards) nor, for
  // a period without wind, on the wind factor: its spectral moments are kept under that key, so
  // emulator nodes, repeated periods and further campaigns at the same conditions reuse them.
  ModelAdjustment analysed = a;
  analysed.slow_drift_factor = 1.0;
  if (!options_.model_wind_and_current || !period.wind || !(period.wind->speed_m_s > 0)) analysed.wind_speed_factor = 1.0;
  const std::string key = condition_key(period) + "#" + adjustment_key(analysed);
  std::shared_ptr<const KeptAnalysis> kept;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = analyses_.find(key);
    if (it != analyses_.end()) kept = it->second;
  }
  if (!kept) {
    kept = analyse_moments(period, analysed);
    std::lock_guard<std::mutex> lock(mutex_);
    analyses_.emplace(key, kept);
  }
  std::vector<std::pair<double, double>> k;
  if (options_.sampled_intervals > 0) k = sampling_correction(period);
  PeriodPrediction p;
  p.warnings = kept->warnings;
  const double f2 = a.slow_drift_factor * a.slow_drift_factor;
  for (const auto& b : kept->lines) {
    const statistics::SpectralMoments mt{b.wave.m0 + f2 * b.drift.m0 + b.wind.m0, b.wave.m1 + f2 * b.drift.m1 + b.wind.m1,
                                         b.wave.m2 + f2 * b.drift.m2 + b.wind.m2, b.wave.m4 + f2 * b.drift.m4 + b.wind.m4};
    const auto st = response::quantity_statistics(mt, b.mean_N, options_.response.statistics);
    LinePrediction l;
    l.id = b.id;
    l.mean_N = b.mean_N;
    l.std_N = st.std;
    // Gaussian-force maxima, or through the line's law (as response::analyse): the distance
    // x = x0 + (T - T0) / k is the Gaussian quantity, its eq. 6.3-6.5 maxima go through T(x)
    // (docs/linearisation.md §8).
    response::QuantityStatistics force = st;
    const std::size_t line = static_cast<std::size_t>(b.id - 1);
    const double stiffness = kept->line_laws.empty() ? 0.0 : kept->equilibrium.lines[line].axial_stiffness_N_m;
    if (stiffness > 0) {
      const double k2 = stiffness * stiffness;
      const statistics::SpectralMoments mx{mt.m0 / k2, mt.m1 / k2, mt.m2 / k2, mt.m4 / k2};
      response::apply_element_law_maxima(kept->line_laws, {}, kept->equilibrium, line, mx, options_.response.statistics,
                                         force);
    }
    l.max_mean_N = force.mean_max_interval * (line < k.size() ? k[line].first : 1.0);
    l.max_std_N = force.std_max_interval;
    l.max_3h_N = force.max_duration * (line < k.size() ? k[line].second : 1.0);
    p.lines.push_back(l);
  }
  return p;
}

std::shared_ptr<const CampaignModel::KeptAnalysis> CampaignModel::analyse_moments(const Period& period,
                                                                                   const ModelAdjustment& a) const {
  const PeriodResponse r = respond(period, a);
  auto out = std::make_shared<KeptAnalysis>();
  out->warnings = r.result.warnings;
  const bool gusts = r.result.wind_spectra.size() > 0 && r.result.mu_rad_s.size() > 1;
  for (std::size_t i = 0; i < r.result.quantities.size(); ++i) {
    const auto& q = r.result.quantities[i];
    if (q.quantity.kind != response::QuantityKind::line) continue;
    const Eigen::Index row = static_cast<Eigen::Index>(i);
    KeptAnalysis::Line b;
    b.id = q.quantity.index + 1;
    b.mean_N = q.quantity.mean;
    b.wave = response::row_moments(r.result.omega_rad_s, r.result.wave_spectra, row);
    // Low frequency = slow drift + wind gusts (independent, their spectra add): split them, the
    // slow-drift factor acts on the drift part only.
    if (r.result.mu_rad_s.size() > 1) b.drift = response::row_moments(r.result.mu_rad_s, r.result.low_frequency_spectra, row);
    if (gusts) {
      b.wind = response::row_moments(r.result.mu_rad_s, r.result.wind_spectra, row);
      b.drift = {b.drift.m0 - b.wind.m0, b.drift.m1 - b.wind.m1, b.drift.m2 - b.wind.m2, b.drift.m4 - b.wind.m4};
    }
    out->lines.push_back(b);
  }
  if (!r.line_laws.empty()) {
    out->line_laws = r.line_laws;
    out->equilibrium = r.result.equilibrium;
  }
  return out;
}

}  // namespace moorspec::validation
