// Batch runner: per-condition precomputation (statics, system, transfer products on a fixed grid),
// the per-case fast path (spectrum weights, spreading, moments, statistics), threads and shards.
// Physics and verification: batch.hpp, docs/batch.md.
#include "moorspec/batch/batch.hpp"
#include "core/format.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <sstream>
#include <thread>

#include "moorspec/response/element_maxima.hpp"
#include "moorspec/waves/sea_state.hpp"

namespace moorspec::batch {

namespace {

std::shared_ptr<const std::vector<LineLawTable>> tabulated_line_laws(const Design& design) {
  auto laws = std::make_shared<std::vector<LineLawTable>>();
  for (const MooringLine& line : design.lines) laws->emplace_back(line);
  return laws;
}

constexpr double kTwoPi = 2.0 * units::pi;

std::string num(double v, int precision = 4) { return format::significant(v, precision); }

}  // namespace

Eigen::VectorXd batch_frequency_grid(double lo, double hi, double step, const response::NaturalModes& modes,
                                     int points_per_bandwidth, double bandwidths_each_side) {
  if (!(hi > lo) || !(lo >= 0) || !(step > 0))
    throw ModelError("batch frequency grid: need 0 <= omega_min < omega_max and a positive step [rad/s]");
  std::vector<double> g;
  const int n = std::max(2, static_cast<int>(std::ceil((hi - lo) / step)));
  for (int i = 0; i <= n; ++i) g.push_back(lo + (hi - lo) * i / n);
  auto add_uniform = [&](double a, double b, int count) {
    a = std::max(a, lo);
    b = std::min(b, hi);
    if (!(b > a)) return;
    for (int i = 0; i <= count; ++i) g.push_back(a + (b - a) * i / count);
  };
  // The moored resonances inside the range, as response::analyse refines them (its grid options:
  // 6 points per bandwidth zeta w_n within +-6 bandwidths, shoulders to +-30 at half density).
  for (int i = 0; i < 6; ++i) {
    const double tp = modes.period_s[i];
    if (!std::isfinite(tp) || tp <= 0) continue;
    const double wn = kTwoPi / tp;
    if (wn < lo || wn > hi) continue;
    const double zeta = std::clamp(modes.damping_ratio[i], 0.002, 0.5);
    const double half = bandwidths_each_side * zeta * wn;
    const int count = std::max(2, static_cast<int>(std::ceil(2.0 * bandwidths_each_side * points_per_bandwidth)));
    add_uniform(wn - half, wn + half, count);
    add_uniform(wn - 5 * half, wn + 5 * half, count / 2);
  }
  std::sort(g.begin(), g.end());
  std::vector<double> u;
  for (double w : g)
    if (u.empty() || w - u.back() > 1e-9 * std::max(1.0, w)) u.push_back(w);
  return Eigen::Map<const Eigen::VectorXd>(u.data(), static_cast<Eigen::Index>(u.size()));
}

BatchRunner::BatchRunner(const Design& design, BatchOptions options, const criteria::CriteriaSet* criteria)
    : design_(design), options_(std::move(options)), criteria_(criteria) {
  if (options_.hydro.empty()) throw InputError("<batch options>", "hydro", "a hydro database stem or directory is required");
  if (!(options_.omega_step_rad_s > 0 && options_.omega_step_rad_s < 0.5))
    throw InputError("<batch options>", "omega_step_rad_s", "expected a step in (0, 0.5) rad/s");
  if (options_.threads < 1 || options_.threads > 256)
    throw InputError("<command line>", "--threads", "expected 1..256 threads");
  if (!options_.full_response && options_.response.linearisation.method != response::MooringLinearisation::tangent)
    throw InputError("<batch options>", "response.linearisation.method",
                     "the fast path keeps one tangent system per condition: the equivalent linearisation needs full_response");
  if (!options_.full_response && element_law_maxima() && options_.tending == response::LineTending::held)
    line_laws_ = tabulated_line_laws(design_);
}

BerthCondition BatchRunner::condition_of(const SeaCase& c) const {
  BerthCondition bc;
  bc.water_level_m = c.water_level_m.value_or(design_.pretension_reference.water_level_m);
  bc.loading_pct = c.loading_pct.value_or(design_.pretension_reference.loading_pct);
  return bc;
}

bool BatchRunner::element_law_maxima() const {
  return options_.response.linearisation.maxima == response::ElementMaxima::element_law;
}

std::string BatchRunner::model_description() const {
  const std::string lines = options_.tending == response::LineTending::retensioned
                                ? "; lines re-tensioned to their pretensions at each condition"
                                : "; lines held at their lengths of the pretension reference (water level " +
                                      num(design_.pretension_reference.water_level_m, 4) + " m, loading " +
                                      num(design_.pretension_reference.loading_pct, 4) + " %)";
  const std::string maxima = (element_law_maxima() ? "line and fender maxima through the element laws"
                                                    : "Gaussian-force maxima of the lines and fenders (--maxima gaussian-force)") +
                             lines;
  if (options_.full_response)
    return "full response per case (response::analyse: wave frequency + mean and slow drift; equals `moorspec response`; " +
           maxima + ")";
  if (options_.slow_drift)
    return "fast path (fixed grid step " + num(options_.omega_step_rad_s, 3) +
           " rad/s + resonance refinement; Newman slow drift, mean drift linearised: equals `moorspec response "
           "--slow-drift newman` within the tolerance of docs/batch.md; " + maxima + ")";
  return "wave-frequency fast path (fixed grid step " + num(options_.omega_step_rad_s, 3) +
         " rad/s + resonance refinement; no mean or slow drift: equals `moorspec response --no-drift` to the grid difference; " +
         maxima + ")";
}

void BatchRunner::build_condition(ConditionModel& m) const {
  try {
    BerthCondition bc;
    bc.water_level_m = m.water_level_m;
    bc.loading_pct = m.loading_pct;
    if (options_.tending == response::LineTending::retensioned) {
      // The crew re-tensions at this condition: it is the reference of the inverse problem.
      auto own = std::make_shared<Design>(design_);
      own->pretension_reference.water_level_m = m.water_level_m;
      own->pretension_reference.loading_pct = m.loading_pct;
      const PretensionResult pre = set_lengths_from_pretension(*own);
      append(m.warnings, pre.warnings, "pretension: ");
      m.design = own;
      if (!options_.full_response && element_law_maxima()) m.line_laws = tabulated_line_laws(*own);
    } else {
      m.design = std::shared_ptr<const Design>(&design_, [](const Design*) {});  // the runner's, not owned
      m.line_laws = line_laws_;
    }
    const Design& design = *m.design;
    const LoadingCondition loading = design.ship.at_loading(m.loading_pct);
    const double depth = m.water_level_m - design.jetty.bottom_level_m;
    response::DatabaseChoice choice = response::choose_database(options_.hydro, loading.draft_m, depth);
    m.database_description = choice.description;
    m.warnings = choice.warnings;
    // A database of another ship fails this condition (its cases keep the reason) unless forced.
    append(m.warnings, response::check_database_matches_ship(choice, options_.hydro, design, loading, options_.match));
    m.database = std::make_shared<const HydroDatabase>(std::move(choice.database));
    m.database->validate();
    m.equilibrium = solve_equilibrium(MooringModel(design, bc));
    append(m.warnings, m.equilibrium.warnings, "statics: ");
    // analyse() builds its own system per case (mean drift in the statics); the quantities' kinds,
    // names and order are the same, which is all the measures read.
    m.quantities = response::standard_quantities(design, m.equilibrium, response::reported_points(design, m.equilibrium.loading));
    if (options_.full_response) return;
    m.system = response::make_motion_system(design, m.equilibrium, *m.database, options_.system);
    append(m.warnings, m.system.warnings);
    m.modes = response::natural_modes(*m.database, m.system);
    const Eigen::VectorXd omega = batch_frequency_grid(m.database->omega_rad_s.front(), m.database->omega_rad_s.back(),
                                                       options_.omega_step_rad_s, m.modes,
                                                       options_.points_per_bandwidth, options_.bandwidths_each_side);
    // Output rows: the quantities, then (element-law maxima) the element coordinates.
    const Eigen::Index nq_reported = static_cast<Eigen::Index>(m.quantities.size());
    const Eigen::Index n_elements =
        element_law_maxima() ? static_cast<Eigen::Index>(m.equilibrium.lines.size() + m.equilibrium.fenders.size()) : 0;
    Eigen::MatrixXd rows(nq_reported + n_elements, 6);
    rows.topRows(nq_reported) = response::quantity_rows(m.quantities);
    if (n_elements > 0) rows.bottomRows(n_elements) = response::element_coordinate_rows(m.equilibrium);
    m.row_count = static_cast<std::size_t>(rows.rows());
    response::TransferTable t = response::compute_transfer(*m.database, m.system, omega, rows);
    const Eigen::Index nf = omega.size();
    const Eigen::Index nh = static_cast<Eigen::Index>(t.heading_count());
    m.pair_products.assign(static_cast<std::size_t>(nf * nh * 2 * kMotionPairs), 0.0);
    for (Eigen::Index f = 0; f < nf; ++f)
      for (Eigen::Index h = 0; h < nh; ++h) {
        const Eigen::Index next = h + 1 < nh ? h + 1 : (t.periodic ? 0 : -1);
        const Vec6c& a = t.motion[static_cast<std::size_t>(f * nh + h)];
        double* p = m.pair_products.data() + (f * nh + h) * 2 * kMotionPairs;
        motion_pair_products(a, a, p);
        if (next >= 0) motion_pair_products(a, t.motion[static_cast<std::size_t>(f * nh + next)], p + kMotionPairs);
      }
    m.pair_coefficients.assign(m.row_count * kMotionPairs, 0.0);
    for (Eigen::Index q = 0; q < rows.rows(); ++q) {
      const auto c = motion_pair_coefficients(rows.row(q));
      std::copy(c.begin(), c.end(), m.pair_coefficients.begin() + q * kMotionPairs);
    }
    m.trapezoid_weight = Eigen::VectorXd::Zero(nf);
    for (Eigen::Index f = 0; f + 1 < nf; ++f) {
      const double h = 0.5 * (omega[f + 1] - omega[f]);
      m.trapezoid_weight[f] += h;
      m.trapezoid_weight[f + 1] += h;
    }
    t.output.resize(0, 0);
    t.motion.clear();
    m.headings = std::move(t);
    if (options_.slow_drift) {
      FastDriftOptions fo;
      fo.omega_step_rad_s = options_.drift_step_rad_s;
      fo.drift = options_.response.drift;
      m.drift = build_fast_drift(*m.database, m.system, m.modes, m.headings, rows, fo);
      // Named points keep a zero mean, as in response::analyse (their offsets are the motions').
      for (std::size_t q = 0; q < m.quantities.size(); ++q)
        if (m.quantities[q].kind == response::QuantityKind::point)
          for (int p = 0; p < 3; ++p) m.drift.mean_per_force[q * 3 + static_cast<std::size_t>(p)] = 0.0;
      m.warnings.push_back(note("slow_drift_method", "batch fast path", m.drift.note));
    }
  } catch (const std::exception& e) {
    m.error = "condition water level " + num(m.water_level_m, 4) + " m, loading " + num(m.loading_pct, 4) + " %: " + e.what();
  }
}

void BatchRunner::prepare(const std::vector<SeaCase>& cases) {
  for (const auto& c : cases) {
    if (!c.error.empty()) continue;
    const BerthCondition bc = condition_of(c);
    const auto key = std::make_pair(bc.water_level_m, bc.loading_pct);
    if (conditions_.count(key) == 0) {
      auto m = std::make_unique<ConditionModel>();
      m->water_level_m = bc.water_level_m;
      m->loading_pct = bc.loading_pct;
      build_condition(*m);
      conditions_.emplace(key, std::move(m));
    }
    try {
      scale_.prepare(c.gamma);
      spreading_.offsets(c.spreading);
    } catch (const std::exception&) {
      // reported per case by run_case
    }
  }
}

const ConditionModel& BatchRunner::condition(double wl, double loading) const {
  const auto it = conditions_.find({wl, loading});
  if (it == conditions_.end())
    throw ModelError("batch: condition water level " + num(wl) + " m, loading " + num(loading) + " % was not prepared");
  return *it->second;
}

const ConditionModel& BatchRunner::condition(const SeaCase& c) const {
  const BerthCondition bc = condition_of(c);
  return condition(bc.water_level_m, bc.loading_pct);
}

std::vector<const ConditionModel*> BatchRunner::conditions() const {
  std::vector<const ConditionModel*> out;
  for (const auto& [k, m] : conditions_) out.push_back(m.get());
  return out;
}

void BatchRunner::fast_statistics(const ConditionModel& m, const SeaCase& c, CaseWorkspace& ws) const {
  const Eigen::VectorXd& omega = m.headings.omega_rad_s;
  // nq: all rows of the tables (quantities, then element coordinates); the statistics are of the quantities.
  const std::size_t nf = static_cast<std::size_t>(omega.size()), nq = m.row_count;
  const std::size_t nh = m.headings.heading_count();
  ws.density.resize(nf);
  ws.heading_a.assign(nh, 0.0);
  ws.heading_b.assign(nh, 0.0);
  ws.m0.assign(nq, 0.0);
  ws.m1.assign(nq, 0.0);
  ws.m2.assign(nq, 0.0);
  ws.m4.assign(nq, 0.0);
  ws.mean_shift.assign(nq, 0.0);
  // The moments m0, m1, m2, m4 of the 21 motion pairs (wave frequency, then slow drift).
  double pair_moments[4][kMotionPairs] = {};

  // The spectrum on the grid (no quadrature: alpha from the table) and its energy in range.
  const double alpha = scale_.alpha(c.gamma);
  const JonswapDensity jonswap(c.hs_m, c.tp_s, c.gamma, alpha);
  const double wp = jonswap.peak_rad_s();
  double m0_grid = 0.0;
  for (std::size_t f = 0; f < nf; ++f) {
    const double w = omega[static_cast<Eigen::Index>(f)];
    // Below 0.3 wp the JONSWAP density is < 1e-67 of its scale (waves::JonswapSpectrum support).
    ws.density[f] = w < 0.3 * wp ? 0.0 : jonswap(w);
    m0_grid += m.trapezoid_weight[static_cast<Eigen::Index>(f)] * ws.density[f];
  }
  const double fraction = m0_grid / (c.hs_m * c.hs_m / 16.0);
  if (fraction < options_.min_energy_fraction)
    throw ModelError("only " + num(100.0 * fraction, 4) + " % of the wave energy (Hs " + num(c.hs_m) + " m, Tp " +
                     num(c.tp_s) + " s) lies in the database range " + num(omega[0], 4) + ".." +
                     num(omega[omega.size() - 1], 4) + " rad/s (at least " + num(100 * options_.min_energy_fraction, 3) +
                     " % required)");

  // Spreading weights folded into per-heading coefficients (see batch.hpp).
  const double mean = units::to_rad(c.direction_deg);
  for (const auto& hw : spreading_.offsets(c.spreading)) {
    const FrequencyBracket b = m.headings.heading_bracket(mean + hw.heading_rad);
    const double t = b.weight_upper, s = 1.0 - t;
    if (b.lower == b.upper) {
      ws.heading_a[b.lower] += hw.weight;
      continue;
    }
    ws.heading_a[b.lower] += hw.weight * s * s;
    ws.heading_a[b.upper] += hw.weight * t * t;
    // the cross term belongs to the pair (h, h + 1 mod n): lower is h
    ws.heading_b[b.lower] += 2.0 * hw.weight * s * t;
  }
  ws.active_headings.clear();
  for (std::size_t h = 0; h < nh; ++h)
    if (ws.heading_a[h] != 0.0 || ws.heading_b[h] != 0.0) ws.active_headings.push_back(static_cast<int>(h));

  // S(w) sum_h (a_h P + b_h C) of each motion pair, summed straight into the trapezoidal moments.
  const double* table = m.pair_products.data();
  for (std::size_t f = 0; f < nf; ++f) {
    const double s = ws.density[f];
    if (s == 0.0) continue;
    double y[kMotionPairs] = {};
    for (int h : ws.active_headings) {
      const double a = ws.heading_a[static_cast<std::size_t>(h)], b = ws.heading_b[static_cast<std::size_t>(h)];
      const double* __restrict p = table + (f * nh + static_cast<std::size_t>(h)) * 2 * kMotionPairs;
      const double* __restrict x = p + kMotionPairs;
      for (int e = 0; e < kMotionPairs; ++e) y[e] += a * p[e] + b * x[e];
    }
    const double w = omega[static_cast<Eigen::Index>(f)], w2 = w * w;
    const double k0 = m.trapezoid_weight[static_cast<Eigen::Index>(f)] * s, k1 = k0 * w, k2 = k0 * w2, k4 = k2 * w2;
    for (int e = 0; e < kMotionPairs; ++e) {
      pair_moments[0][e] += k0 * y[e];
      pair_moments[1][e] += k1 * y[e];
      pair_moments[2][e] += k2 * y[e];
      pair_moments[3][e] += k4 * y[e];
    }
  }
  // Slow drift (Newman) and the linearised mean drift (fast_drift.hpp).
  if (m.drift.enabled)
    add_slow_drift(m.drift, m.headings, c.hs_m, c.tp_s, c.gamma, alpha, mean, spreading_.offsets(c.spreading),
                   c.spreading.rfind("two-direction", 0) == 0, ws.drift, pair_moments[0], pair_moments[1],
                   pair_moments[2], pair_moments[3], ws.mean_shift.data());
  // Each row's moments: the quadratic form of its row in the pair moments (>= 0 but for round-off).
  for (std::size_t q = 0; q < nq; ++q) {
    const double* c = m.pair_coefficients.data() + q * kMotionPairs;
    double mk[4] = {0, 0, 0, 0};
    for (int e = 0; e < kMotionPairs; ++e)
      for (int k = 0; k < 4; ++k) mk[k] += c[e] * pair_moments[k][e];
    ws.m0[q] = std::max(0.0, mk[0]);
    ws.m1[q] = std::max(0.0, mk[1]);
    ws.m2[q] = std::max(0.0, mk[2]);
    ws.m4[q] = std::max(0.0, mk[3]);
  }
  const std::size_t n_reported = m.quantities.size(), n_lines = m.equilibrium.lines.size();
  const bool element_law = nq > n_reported;
  auto moments_of = [&ws](std::size_t row) { return statistics::SpectralMoments{ws.m0[row], ws.m1[row], ws.m2[row], ws.m4[row]}; };
  ws.statistics.resize(n_reported);
  for (std::size_t q = 0; q < n_reported; ++q) {
    const response::Quantity& quantity = m.quantities[q];
    ws.statistics[q] = response::quantity_statistics(moments_of(q), quantity.mean + ws.mean_shift[q], options_.statistics);
    const bool line = quantity.kind == response::QuantityKind::line;
    if (element_law && (line || quantity.kind == response::QuantityKind::fender)) {
      // As response::analyse: eq. 6.3-6.5 on the element coordinate (with its linearised mean
      // drift shift), mapped through the law.
      const std::size_t row = n_reported + static_cast<std::size_t>(quantity.index) + (line ? 0 : n_lines);
      response::apply_element_law_maxima(m.design->lines, m.design->jetty.fenders, m.equilibrium, row - n_reported, moments_of(row),
                                         options_.statistics, ws.statistics[q], ws.mean_shift[row],
                                         {m.line_laws.get(), options_.element_maxima_quadrature, options_.element_interval_maxima});
    }
  }
}

std::vector<response::QuantityStatistics> BatchRunner::full_statistics(const ConditionModel& m, const SeaCase& c) const {
  const auto sea = waves::sea_state_from_parameters(c.hs_m, c.tp_s, c.gamma, c.direction_deg, c.spreading);
  const BerthCondition bc = condition_of(c);
  response::ResponseOptions o = options_.response;
  o.system = options_.system;
  o.statistics = options_.statistics;
  const response::ResponseResult r = response::analyse(*m.design, bc, *m.database, sea, o);
  std::vector<response::QuantityStatistics> out;
  for (const auto& q : r.quantities) out.push_back(q.combined);
  // The quantities' means include the mean drift offset: carry them in the statistics' mean.
  return out;
}

const std::vector<response::QuantityStatistics>& BatchRunner::statistics(const SeaCase& c, CaseWorkspace& ws) const {
  if (!c.error.empty()) throw InputError("", "", c.error);
  const ConditionModel& m = condition(c);
  if (!m.error.empty()) throw ModelError(m.error);
  if (options_.full_response) ws.statistics = full_statistics(m, c);
  else fast_statistics(m, c, ws);
  return ws.statistics;
}

CaseOutcome BatchRunner::run_case(const SeaCase& c, CaseWorkspace& ws) const {
  CaseOutcome out;
  out.input = c;
  const BerthCondition bc = condition_of(c);
  out.input.water_level_m = bc.water_level_m;
  out.input.loading_pct = bc.loading_pct;
  if (!c.error.empty()) {
    out.reason = c.error;
    return out;
  }
  try {
    const auto& stats = statistics(c, ws);
    const ConditionModel& m = condition(c);
    ws.extremes.resize(stats.size());
    for (std::size_t i = 0; i < stats.size(); ++i) ws.extremes[i] = {stats[i].mean, stats[i].max_duration, stats[i].std, stats[i].tz_s};
    out.measures = criteria::case_measures(*m.design, m.quantities, ws.extremes);
    out.pass = true;
    if (criteria_) {
      out.criteria = criteria::evaluate(*criteria_, out.measures);
      for (const auto& r : out.criteria) out.pass = out.pass && r.pass;
    }
    out.ok = true;
  } catch (const std::exception& e) {
    out.ok = false;
    out.pass = false;
    out.reason = "row " + std::to_string(c.row) + " (" + c.id + "): " + e.what();
  }
  return out;
}

std::vector<CaseOutcome> BatchRunner::run(const std::vector<SeaCase>& cases, const Shard& shard,
                                          const ProgressCallback& progress) const {
  std::vector<std::size_t> mine;
  for (std::size_t i = 0; i < cases.size(); ++i)
    if (shard.contains(i)) mine.push_back(i);
  std::vector<CaseOutcome> out(mine.size());
  std::atomic<std::size_t> next{0}, done{0};
  // Work in chunks taken from a shared counter; each result goes to its own slot, so the output
  // does not depend on the thread count or the scheduling.
  constexpr std::size_t chunk = 64;
  auto worker = [&](bool report) {
    CaseWorkspace ws;
    for (;;) {
      const std::size_t begin = next.fetch_add(chunk);
      if (begin >= mine.size()) break;
      const std::size_t end = std::min(mine.size(), begin + chunk);
      for (std::size_t i = begin; i < end; ++i) out[i] = run_case(cases[mine[i]], ws);
      done.fetch_add(end - begin);
      if (report && progress) progress(done.load(), mine.size());
    }
  };
  const int extra = std::min<int>(options_.threads - 1, static_cast<int>(mine.size() / chunk));
  std::vector<std::thread> pool;
  for (int t = 0; t < extra; ++t) pool.emplace_back(worker, false);
  worker(true);  // the calling thread works too and reports between its chunks
  for (auto& t : pool) t.join();
  if (progress) progress(mine.size(), mine.size());
  return out;
}

}  // namespace moorspec::batch
