// Diagnosis of a model against a measured campaign (issue 8). See diagnosis.hpp and
// docs/validation.md for the method; notes/validation-methods.md for the pitfalls it avoids.
#include "moorspec/validation/diagnosis.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <numeric>
#include <random>
#include <set>

namespace moorspec::validation {

// --- candidates --------------------------------------------------------------------------------------

const std::vector<CandidateSpec>& candidate_specs() {
  // Grids span the physically plausible range; the tolerance is the stated recovery tolerance of
  // the synthetic tests (fixed here, before any test ran: about a tenth of the range).
  static const std::vector<CandidateSpec> specs = {
      {Cause::loading, "loading", "loading_offset_pct",
       "loading condition + offset: mass, draft, inertia, fairlead heights, database by draft", 0.0,
       {-60, -40, -20, 0, 20, 40, 60}, 12.0},
      {Cause::water_level, "water_level", "water_level_offset_m",
       "water level + offset: line angles and statics (database kept at the recorded depth)", 0.0,
       {-1.5, -1.0, -0.5, 0, 0.5, 1.0, 1.5}, 0.3},
      {Cause::direction, "direction", "direction_offset_deg", "mean wave direction at the berth = buoy + offset",
       0.0, {-10, -7.5, -5, -2.5, 0, 2.5, 5, 7.5, 10}, 2.0},
      {Cause::spreading, "spreading", "spreading_factor",
       "spreading width at the berth = factor x buoy width (wrapped normal)", 1.0,
       {0, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0}, 0.2},
      {Cause::shoaling, "shoaling", "shoaling_factor", "Hs at the berth = factor x buoy Hs", 1.0,
       {0.6, 0.8, 1.0, 1.2, 1.4}, 0.08},
      {Cause::period, "period", "period_factor", "peak period at the berth = factor x recorded Tp", 1.0,
       {0.85, 0.9, 0.95, 1.0, 1.05, 1.1, 1.15}, 0.03},
      {Cause::line_stiffness, "line_stiffness", "tail_strain_factor",
       "tail characteristic: strain x factor (stiffness / factor)", 1.0, {0.5, 0.7, 1.0, 1.4, 2.0, 2.8}, 0.25},
      {Cause::pretension, "pretension", "pretension_factor", "every pretension target x factor", 1.0,
       {0.6, 0.7, 0.8, 0.9, 1.0, 1.15, 1.3, 1.5}, 0.1},
      {Cause::roll_damping, "roll_damping", "roll_damping_factor", "viscous roll damping x factor", 1.0,
       {0.25, 0.5, 1.0, 2.0, 4.0, 8.0}, 0.5},
      {Cause::sway_yaw_damping, "sway_yaw_damping", "sway_yaw_damping_ratio",
       "extra sway and yaw viscous damping, fraction of critical", 0.0, {0, 0.025, 0.05, 0.1, 0.15, 0.2}, 0.03},
      {Cause::slow_drift, "slow_drift", "slow_drift_factor", "low-frequency (slow-drift) response std x factor", 1.0,
       {0, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0}, 0.4},
      // Added with the wind wiring (issue 11); tolerance a tenth of the range, as the others.
      {Cause::wind, "wind", "wind_speed_factor",
       "wind speed at the berth = factor x recorded (mean load ~ factor^2, gusts Harris-DNV)", 1.0,
       {0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0}, 0.3},
  };
  return specs;
}

const CandidateSpec& candidate_spec(Cause cause) {
  for (const auto& s : candidate_specs())
    if (s.cause == cause) return s;
  throw ModelError("unknown cause");
}

std::optional<Cause> parse_cause(const std::string& name) {
  for (const auto& s : candidate_specs())
    if (s.name == name) return s.cause;
  return std::nullopt;
}

void set_parameter(ModelAdjustment& a, Cause c, double v) {
  switch (c) {
    case Cause::loading: a.loading_offset_pct = v; break;
    case Cause::water_level: a.water_level_offset_m = v; break;
    case Cause::direction: a.direction_offset_deg = v; break;
    case Cause::spreading: a.spreading_factor = v; break;
    case Cause::shoaling: a.shoaling_factor = v; break;
    case Cause::period: a.period_factor = v; break;
    case Cause::line_stiffness: a.tail_strain_factor = v; break;
    case Cause::pretension: a.pretension_factor = v; break;
    case Cause::roll_damping: a.roll_damping_factor = v; break;
    case Cause::sway_yaw_damping: a.sway_yaw_damping_ratio = v; break;
    case Cause::slow_drift: a.slow_drift_factor = v; break;
    case Cause::wind: a.wind_speed_factor = v; break;
  }
}

double get_parameter(const ModelAdjustment& a, Cause c) {
  switch (c) {
    case Cause::loading: return a.loading_offset_pct;
    case Cause::water_level: return a.water_level_offset_m;
    case Cause::direction: return a.direction_offset_deg;
    case Cause::spreading: return a.spreading_factor;
    case Cause::shoaling: return a.shoaling_factor;
    case Cause::period: return a.period_factor;
    case Cause::line_stiffness: return a.tail_strain_factor;
    case Cause::pretension: return a.pretension_factor;
    case Cause::roll_damping: return a.roll_damping_factor;
    case Cause::sway_yaw_damping: return a.sway_yaw_damping_ratio;
    case Cause::slow_drift: return a.slow_drift_factor;
    case Cause::wind: return a.wind_speed_factor;
  }
  return 0;
}

namespace {

using Clock = std::chrono::steady_clock;

// One comparison unit: a period x line group with a measured value.
struct Unit {
  int period = 0;        // index into the used periods
  int group = 0;
  std::vector<int> lines;  // lines with a measured 10-min mean maximum
  double y = 0;          // ln measured group mean [ln N]
  double weight = 1;     // 1 / sampling variance of ln(measured)
};

// Group mean of the given lines' predicted 10-min mean maxima (and 3-h maxima) [N].
double group_mean(const PeriodPrediction& p, const std::vector<int>& lines, bool three_hour) {
  double s = 0;
  int n = 0;
  for (int id : lines)
    if (const LinePrediction* l = p.find(id)) {
      s += three_hour ? l->max_3h_N : l->max_mean_N;
      ++n;
    }
  return n ? s / n : kMissing;
}

double measured_group_mean(const Period& p, const std::vector<int>& lines, bool three_hour) {
  double s = 0;
  int n = 0;
  for (int id : lines)
    if (const LineStatistics* l = p.find_line(id)) {
      const double v = three_hour ? l->max_3h_N : l->max_mean_N;
      if (present(v)) {
        s += v;
        ++n;
      }
    }
  return n ? s / n : kMissing;
}

// Cubic Hermite interpolation on a non-uniform grid with three-point slopes (exact for
// quadratics; the emulator's accuracy is checked against direct evaluation at the estimate).
struct Emulator {
  std::vector<double> grid;
  Eigen::MatrixXd values;  // grid x units, ln predicted
  Eigen::MatrixXd slopes;
  std::vector<double> fine;  // fine scan points
  Eigen::MatrixXd fine_values;
  bool valid = false;
  std::string failure;

  void finish(int refinement) {
    const int k = static_cast<int>(grid.size());
    slopes.resize(values.rows(), values.cols());
    for (int i = 0; i < k; ++i) {
      if (i == 0)
        slopes.row(i) = (values.row(1) - values.row(0)) / (grid[1] - grid[0]);
      else if (i == k - 1)
        slopes.row(i) = (values.row(k - 1) - values.row(k - 2)) / (grid[k - 1] - grid[k - 2]);
      else {
        const double h0 = grid[i] - grid[i - 1], h1 = grid[i + 1] - grid[i];
        const Eigen::RowVectorXd d0 = (values.row(i) - values.row(i - 1)) / h0;
        const Eigen::RowVectorXd d1 = (values.row(i + 1) - values.row(i)) / h1;
        slopes.row(i) = (h1 * d0 + h0 * d1) / (h0 + h1);
      }
    }
    fine.resize(refinement + 1);
    fine_values.resize(refinement + 1, values.cols());
    for (int j = 0; j <= refinement; ++j) {
      fine[j] = grid.front() + (grid.back() - grid.front()) * j / refinement;
      fine_values.row(j) = at(fine[j]);
    }
  }

  Eigen::RowVectorXd at(double x) const {
    const int k = static_cast<int>(grid.size());
    x = std::clamp(x, grid.front(), grid.back());
    int i = 0;
    while (i < k - 2 && x > grid[i + 1]) ++i;
    const double h = grid[i + 1] - grid[i], t = (x - grid[i]) / h;
    const double h00 = 2 * t * t * t - 3 * t * t + 1, h10 = t * t * t - 2 * t * t + t;
    const double h01 = -2 * t * t * t + 3 * t * t, h11 = t * t * t - t * t;
    return h00 * values.row(i) + h10 * h * slopes.row(i) + h01 * values.row(i + 1) + h11 * h * slopes.row(i + 1);
  }
};

struct Fit {
  double theta = 0;
  double rss = 0;
};

// Weighted least squares over theta of (E(theta) + offset - target) on the units in `use`:
// scan of the fine table, then a parabola through the best point and its neighbours.
Fit fit_one(const Emulator& e, const Eigen::VectorXd& target, const Eigen::VectorXd& w, const std::vector<char>& use) {
  const int nf = static_cast<int>(e.fine.size());
  int best = 0;
  double best_rss = std::numeric_limits<double>::infinity();
  std::vector<double> rss(nf);
  for (int j = 0; j < nf; ++j) {
    double s = 0;
    for (Eigen::Index u = 0; u < target.size(); ++u)
      if (use[u]) {
        const double d = e.fine_values(j, u) - target[u];
        s += w[u] * d * d;
      }
    rss[j] = s;
    if (s < best_rss) {
      best_rss = s;
      best = j;
    }
  }
  Fit f{e.fine[best], best_rss};
  if (best > 0 && best < nf - 1) {
    const double a = rss[best - 1], b = rss[best], c = rss[best + 1];
    const double den = a - 2 * b + c;
    if (den > 0) {
      const double shift = 0.5 * (a - c) / den;
      f.theta = e.fine[best] + shift * (e.fine[1] - e.fine[0]);
      f.rss = b - 0.25 * (a - c) * shift;
    }
  }
  return f;
}

double weighted_rss(const Eigen::RowVectorXd& pred, const Eigen::VectorXd& target, const Eigen::VectorXd& w,
                    const std::vector<char>& use) {
  double s = 0;
  for (Eigen::Index u = 0; u < target.size(); ++u)
    if (use[u]) s += w[u] * (pred[u] - target[u]) * (pred[u] - target[u]);
  return s;
}

ErrorMetrics metrics(const std::vector<double>& log_ratios) {
  ErrorMetrics m;
  m.count = static_cast<int>(log_ratios.size());
  if (log_ratios.empty()) return m;
  double abs = 0, mean = 0, sq = 0;
  for (double r : log_ratios) {
    abs += std::abs(std::exp(r) - 1.0);
    mean += r;
    sq += r * r;
  }
  const double n = static_cast<double>(log_ratios.size());
  m.mean_abs_pct = 100.0 * abs / n;
  m.bias_pct = 100.0 * (std::exp(mean / n) - 1.0);
  m.rms_log = std::sqrt(sq / n);
  return m;
}

std::string loading_label(double pct) {
  std::ostringstream o;
  o << std::lround(pct) << " %";
  return o.str();
}

// Error tables from a getter of (measured, predicted) per period report and group.
template <typename Get>
ErrorTable error_table(const std::vector<PeriodReport>& periods, const std::vector<LineGroup>& groups, Get get,
                       bool used_only) {
  std::vector<double> all;
  std::map<std::string, std::vector<double>> by_group, by_loading;
  for (const auto& p : periods) {
    if (used_only && p.status != "used") continue;
    for (const auto& g : p.groups) {
      const auto [m, q] = get(g);
      if (!present(m) || !present(q) || m <= 0 || q <= 0) continue;
      const double r = std::log(q / m);
      all.push_back(r);
      by_group[g.group].push_back(r);
      by_loading[loading_label(p.loading_pct)].push_back(r);
    }
  }
  ErrorTable t;
  t.overall = metrics(all);
  for (const auto& g : groups) t.per_group.push_back({g.name, metrics(by_group[g.name])});
  for (const auto& [k, v] : by_loading) t.per_loading.push_back({k, metrics(v)});
  return t;
}

const std::string& p_id(const Campaign& c, int i) { return c.periods[static_cast<std::size_t>(i)].id; }

template <typename Task>
void parallel_tasks(int n, Task task, std::vector<std::string>& errors) {
  errors.assign(static_cast<std::size_t>(n), "");
#pragma omp parallel for schedule(dynamic)
  for (int i = 0; i < n; ++i) {
    try {
      task(i);
    } catch (const std::exception& e) {
      errors[static_cast<std::size_t>(i)] = e.what();
    }
  }
}

void say(const ValidationOptions& o, const std::string& s) {
  if (o.progress) o.progress(s);
}

// Period classification and the comparison tables (measured, predicted, reference).
struct Prepared {
  std::vector<PeriodReport> reports;
  std::vector<int> used;  // indices into campaign.periods
  std::vector<PeriodPrediction> baseline;  // per campaign period (empty lines if not predicted)
};

Prepared prepare(const Campaign& c, const CampaignModel& model, const ValidationOptions& o, bool need_measured,
                 const ModelAdjustment& adjustment, int& predictions) {
  Prepared out;
  const int n = static_cast<int>(c.periods.size());
  out.reports.resize(n);
  out.baseline.resize(n);
  std::vector<PeriodPrediction> on_reference(n);
  std::vector<char> predictable(n, 0), has_reference(n, 0);
  for (int i = 0; i < n; ++i) {
    const Period& p = c.periods[i];
    PeriodReport& r = out.reports[i];
    r.id = p.id;
    r.category = p.category;
    r.loading_pct = p.loading_pct;
    r.water_level_m = p.water_level_m;
    r.reference_run = p.reference_run;
    const std::string why = model.unpredictable_reason(p);
    predictable[i] = why.empty();
    if (!why.empty()) {
      r.status = "skipped";
      r.reason = why;
    } else if (p.lines.empty()) {
      r.status = need_measured ? "skipped" : "predicted";
      r.reason = need_measured ? "no measured line statistics" + (p.lines_source.empty() ? "" : " (" + p.lines_source + ")") : "";
    } else if (p.dominant_load == "wind" && !o.include_wind_periods) {
      r.status = "compared";
      r.reason = "dominant load wind: predicted with the recorded wind (10 m height and Harris-DNV gusts assumed), "
                 "compared but not diagnosed (--include-wind-periods diagnoses it)";
    } else {
      r.status = "used";
    }
    if (const ReferenceRun* run = p.find_run(p.reference_run))
      has_reference[i] = !run->lines.empty() && model.unpredictable_reason(with_run_inputs(p, *run)).empty();
  }
  std::vector<std::string> errors;
  parallel_tasks(
      2 * n,
      [&](int t) {
        const int i = t / 2;
        const Period& p = c.periods[i];
        if (t % 2 == 0) {
          if (predictable[i]) out.baseline[i] = model.predict(p, adjustment);
        } else if (has_reference[i]) {
          on_reference[i] = model.predict(with_run_inputs(p, *p.find_run(p.reference_run)), ModelAdjustment{});
        }
      },
      errors);
  for (int t = 0; t < 2 * n; ++t)
    if (!errors[t].empty()) {
      PeriodReport& r = out.reports[t / 2];
      if (t % 2 == 0) {
        r.status = "skipped";
        r.reason = "prediction failed: " + errors[t];
      } else {
        r.warnings.push_back(warning("reference_inputs_failed", "period " + p_id(c, t / 2),
                                     "period " + p_id(c, t / 2) + ": moorspec on the reference run " +
                                         c.periods[t / 2].reference_run + "'s inputs failed: " + errors[t]));
      }
    }
  for (int i = 0; i < n; ++i) predictions += (predictable[i] ? 1 : 0) + (has_reference[i] ? 1 : 0);

  for (int i = 0; i < n; ++i) {
    const Period& p = c.periods[i];
    PeriodReport& r = out.reports[i];
    const bool predicted = !out.baseline[i].lines.empty();
    append(r.warnings, out.baseline[i].warnings, "period " + p.id + ": ");
    const ReferenceRun* run = p.find_run(p.reference_run);
    for (const auto& g : c.groups) {
      GroupComparison gc;
      gc.group = g.name;
      std::vector<int> measured_lines;
      for (int id : g.lines) {
        const LineStatistics* l = p.find_line(id);
        const bool have = l && present(l->max_mean_N);
        if (have) measured_lines.push_back(id);
        if (!p.lines.empty()) {
          gc.lines_measured += have ? 1 : 0;
          gc.lines_missing += have ? 0 : 1;
          r.missing_values += (!l || !present(l->max_mean_N) ? 1 : 0) + (!l || !present(l->max_3h_N) ? 1 : 0);
        }
        LineComparison lc;
        lc.id = id;
        lc.group = g.name;
        if (l) {
          lc.measured_10min_N = l->max_mean_N;
          lc.measured_3h_N = l->max_3h_N;
        }
        if (predicted)
          if (const LinePrediction* q = out.baseline[i].find(id)) {
            lc.predicted_10min_N = q->max_mean_N;
            lc.predicted_3h_N = q->max_3h_N;
          }
        if (run)
          for (const auto& rl : run->lines)
            if (rl.id == id) {
              lc.reference_10min_N = rl.max_mean_N;
              lc.reference_3h_N = rl.max_3h_N;
            }
        r.lines.push_back(lc);
      }
      // Groups compare over the lines measured (all lines when nothing was measured).
      const std::vector<int>& lines = p.lines.empty() ? g.lines : measured_lines;
      if (!p.lines.empty()) {
        gc.measured_10min_N = measured_group_mean(p, g.lines, false);
        gc.measured_3h_N = measured_group_mean(p, g.lines, true);
      }
      if (predicted && !lines.empty()) {
        gc.predicted_10min_N = group_mean(out.baseline[i], lines, false);
        gc.predicted_3h_N = group_mean(out.baseline[i], lines, true);
      }
      if (run && !run->lines.empty()) {
        double s10 = 0, s3 = 0;
        int k = 0;
        for (int id : lines)
          for (const auto& rl : run->lines)
            if (rl.id == id && present(rl.max_mean_N)) {
              s10 += rl.max_mean_N;
              s3 += rl.max_3h_N;
              ++k;
            }
        if (k) {
          gc.reference_10min_N = s10 / k;
          gc.reference_3h_N = s3 / k;
        }
      }
      if (!on_reference[i].lines.empty() && !lines.empty()) {
        gc.moorspec_on_reference_10min_N = group_mean(on_reference[i], lines, false);
        gc.moorspec_on_reference_3h_N = group_mean(on_reference[i], lines, true);
      }
      r.groups.push_back(gc);
    }
    if (r.status == "used") out.used.push_back(i);
  }
  return out;
}

}  // namespace

// --- the workflow ----------------------------------------------------------------------------------

ValidationResult validate(const Campaign& c, const std::string& default_hydro, const ValidationOptions& o,
                          const EmulatorNodes* reuse, EmulatorNodes* keep) {
  const CampaignModel model(c, default_hydro, o.prediction);
  return validate(c, model, o, reuse, keep);
}

ValidationResult validate(const Campaign& c, const CampaignModel& model, const ValidationOptions& o,
                          const EmulatorNodes* reuse, EmulatorNodes* keep) {
  const auto t0 = Clock::now();
  ValidationResult res;
  res.campaign = c.name.empty() ? c.file : c.name;
  say(o, "validate: baseline predictions of " + std::to_string(c.periods.size()) + " periods");
  Prepared prep = prepare(c, model, o, true, ModelAdjustment{}, res.predictions);
  res.periods = prep.reports;
  const int P = static_cast<int>(prep.used.size());
  res.periods_used = P;
  if (P < 3)
    throw InputError(c.file, "/periods",
                     "the diagnosis needs at least 3 usable periods (a 1-parameter fit with leave-one-period-out), got " +
                         std::to_string(P));

  // Units: used period x group with a measured value; weights from the sampling error of the
  // mean of n maxima, std_max / sqrt(n), relative (notes §1), lines of a group taken as fully
  // correlated (their mean's error is the mean of their errors: conservative).
  std::vector<Unit> units;
  std::vector<double> cv_known;
  for (int pi = 0; pi < P; ++pi) {
    const Period& p = c.periods[prep.used[pi]];
    for (std::size_t g = 0; g < c.groups.size(); ++g) {
      Unit u;
      u.period = pi;
      u.group = static_cast<int>(g);
      double sm = 0, ss = 0;
      int ns = 0;
      for (int id : c.groups[g].lines)
        if (const LineStatistics* l = p.find_line(id); l && present(l->max_mean_N) && l->max_mean_N > 0) {
          u.lines.push_back(id);
          sm += l->max_mean_N;
          if (present(l->max_std_N)) {
            ss += l->max_std_N / l->max_mean_N;
            ++ns;
          }
        }
      if (u.lines.empty()) continue;
      const double gm = sm / static_cast<double>(u.lines.size());
      const double pred = group_mean(prep.baseline[prep.used[pi]], u.lines, false);
      if (!(pred > 0)) continue;
      u.y = std::log(gm);
      u.weight = ns ? ss / ns : kMissing;  // relative std of one maximum, for now
      if (ns) cv_known.push_back(u.weight);
      units.push_back(u);
    }
  }
  std::sort(cv_known.begin(), cv_known.end());
  const double cv_median = cv_known.empty() ? 0.25 : cv_known[cv_known.size() / 2];
  for (auto& u : units) {
    const double cv = present(u.weight) ? u.weight : cv_median;
    const double se = std::max(cv, 1e-3) / std::sqrt(static_cast<double>(c.periods[prep.used[u.period]].intervals));
    u.weight = 1.0 / (se * se);
  }
  const Eigen::Index U = static_cast<Eigen::Index>(units.size());
  Eigen::VectorXd y(U), w(U), base(U);
  for (Eigen::Index k = 0; k < U; ++k) {
    y[k] = units[k].y;
    w[k] = units[k].weight;
    base[k] = std::log(group_mean(prep.baseline[prep.used[units[k].period]], units[k].lines, false));
  }
  const std::vector<char> all(static_cast<std::size_t>(U), 1);
  const double rss0 = weighted_rss(base.transpose(), y, w, all);

  // Emulators: every candidate's grid, every used period (one analyse each; the baseline node is
  // the baseline prediction). A node where any period fails (e.g. a line that cannot reach its
  // hook) trims the candidate's range to the failure-free nodes around the baseline.
  const auto& specs = candidate_specs();
  const int C = static_cast<int>(specs.size());
  std::string fingerprint;
  for (int idx : prep.used) {
    const Period& p = c.periods[idx];
    fingerprint += p.id + "|" + std::to_string(p.loading_pct) + "|" + std::to_string(p.water_level_m) + "|";
    for (const auto& wv : p.waves)
      fingerprint += std::to_string(wv.hs_m) + "," + std::to_string(wv.period_s) + "," +
                     std::to_string(wv.direction_deg) + "," + std::to_string(wv.spreading_deg.value_or(-1)) + ";";
  }
  fingerprint += c.design_path + "|" + model.hydro_location();
  EmulatorNodes built;
  const EmulatorNodes* nodes = reuse;
  if (reuse && reuse->fingerprint != fingerprint)
    throw ModelError("emulator nodes were built for other periods or another design/database");
  if (!reuse) {
    built.fingerprint = fingerprint;
    for (int idx : prep.used) built.period_ids.push_back(c.periods[idx].id);
    built.predictions.resize(C);
    built.grid.resize(C);
    struct Task {
      int cand, node, period;
    };
    // Periods at the same conditions (condition_key) predict alike: each is run once and copied.
    std::vector<int> same_as(P);
    {
      std::map<std::string, int> first;
      for (int pi = 0; pi < P; ++pi)
        same_as[pi] = first.emplace(condition_key(c.periods[prep.used[pi]]), pi).first->second;
    }
    std::vector<Task> tasks;
    for (int ci = 0; ci < C; ++ci) {
      built.predictions[ci].resize(specs[ci].grid.size(), std::vector<PeriodPrediction>(P));
      for (int k = 0; k < static_cast<int>(specs[ci].grid.size()); ++k) {
        if (specs[ci].grid[k] == specs[ci].baseline) {
          for (int pi = 0; pi < P; ++pi) built.predictions[ci][k][pi] = prep.baseline[prep.used[pi]];
          continue;
        }
        for (int pi = 0; pi < P; ++pi)
          if (same_as[pi] == pi) tasks.push_back({ci, k, pi});
      }
    }
    say(o, "validate: " + std::to_string(tasks.size()) + " candidate predictions (" + std::to_string(C) +
               " causes x grid x " + std::to_string(P) + " periods)");
    std::vector<std::string> errors;
    parallel_tasks(
        static_cast<int>(tasks.size()),
        [&](int t) {
          ModelAdjustment a;
          set_parameter(a, specs[tasks[t].cand].cause, specs[tasks[t].cand].grid[tasks[t].node]);
          built.predictions[tasks[t].cand][tasks[t].node][tasks[t].period] =
              model.predict(c.periods[prep.used[tasks[t].period]], a);
        },
        errors);
    for (int ci = 0; ci < C; ++ci)
      for (auto& node : built.predictions[ci])
        for (int pi = 0; pi < P; ++pi)
          if (same_as[pi] != pi) node[pi] = node[same_as[pi]];
    built.analyses = static_cast<int>(tasks.size());
    for (int ci = 0; ci < C; ++ci) {
      const int K = static_cast<int>(specs[ci].grid.size());
      std::vector<char> failed(K, 0);
      std::string first;
      for (std::size_t t = 0; t < tasks.size(); ++t)
        if (tasks[t].cand == ci && !errors[t].empty()) {
          failed[tasks[t].node] = 1;
          if (first.empty())
            first = specs[ci].parameter + " = " + std::to_string(specs[ci].grid[tasks[t].node]) + " (period " +
                    c.periods[prep.used[tasks[t].period]].id + "): " + errors[t];
        }
      int b = 0;
      while (specs[ci].grid[b] != specs[ci].baseline) ++b;
      int lo = b, hi = b;
      while (lo > 0 && !failed[lo - 1]) --lo;
      while (hi < K - 1 && !failed[hi + 1]) ++hi;
      if (hi - lo + 1 < 3) {
        built.warnings.push_back(warning("candidate_left_out", "candidate " + specs[ci].name,
                                         "candidate " + specs[ci].name + " left out (fewer than 3 nodes predict): " + first,
                                         hi - lo + 1, 3, "nodes"));
        built.predictions[ci].clear();
        continue;
      }
      if (lo > 0 || hi < K - 1)
        built.warnings.push_back(warning("candidate_range_trimmed", "candidate " + specs[ci].name,
                                         "candidate " + specs[ci].name + " range trimmed to [" +
                                             std::to_string(specs[ci].grid[lo]) + ", " +
                                             std::to_string(specs[ci].grid[hi]) + "]: " + first,
                                         hi - lo + 1, static_cast<double>(K), "nodes"));
      built.grid[ci].assign(specs[ci].grid.begin() + lo, specs[ci].grid.begin() + hi + 1);
      built.predictions[ci] = std::vector<std::vector<PeriodPrediction>>(built.predictions[ci].begin() + lo,
                                                                           built.predictions[ci].begin() + hi + 1);
    }
    nodes = &built;
  }
  res.predictions += reuse ? 0 : nodes->analyses;
  res.warnings.insert(res.warnings.end(), nodes->warnings.begin(), nodes->warnings.end());
  std::vector<Emulator> emu(C);
  for (int ci = 0; ci < C; ++ci) {
    if (nodes->predictions[ci].empty()) continue;
    emu[ci].grid = nodes->grid[ci];
    const Eigen::Index K = static_cast<Eigen::Index>(emu[ci].grid.size());
    emu[ci].values.resize(K, U);
    for (Eigen::Index k = 0; k < K; ++k)
      for (Eigen::Index u = 0; u < U; ++u) {
        const double v = group_mean(nodes->predictions[ci][k][units[u].period], units[u].lines, false);
        emu[ci].values(k, u) = v > 0 ? std::log(v) : std::log(1e-3);
      }
    emu[ci].valid = true;
    emu[ci].finish(o.grid_refinement);
  }

  // Fits, leave-one-period-out, sign-flip randomisation (max statistic over the candidates).
  std::vector<std::vector<char>> without(P, all);
  for (Eigen::Index k = 0; k < U; ++k) without[units[k].period][k] = 0;
  auto explained = [&](const Emulator& e, const Eigen::VectorXd& target, double rss_base) {
    const Fit f = fit_one(e, target, w, all);
    return rss_base > 0 ? 1.0 - f.rss / rss_base : 0.0;
  };
  say(o, "validate: fitting " + std::to_string(C) + " extensions, leave-one-period-out and sign-flip test");
  for (int ci = 0; ci < C; ++ci) {
    if (!emu[ci].valid) continue;
    CandidateResult cr;
    cr.cause = specs[ci].cause;
    const Fit f = fit_one(emu[ci], y, w, all);
    cr.estimate = f.theta;
    cr.explained_variance = rss0 > 0 ? 1.0 - f.rss / rss0 : 0.0;
    const double step = emu[ci].fine[1] - emu[ci].fine[0];
    cr.at_bound = f.theta <= emu[ci].grid.front() + 0.5 * step || f.theta >= emu[ci].grid.back() - 0.5 * step;
    double rss_cv = 0;
    for (int pi = 0; pi < P; ++pi) {
      const Fit fp = fit_one(emu[ci], y, w, without[pi]);
      cr.leave_one_out_estimates.push_back(fp.theta);
      std::vector<char> only(static_cast<std::size_t>(U), 0);
      for (Eigen::Index k = 0; k < U; ++k) only[k] = !without[pi][k];
      rss_cv += weighted_rss(emu[ci].at(fp.theta), y, w, only);
    }
    cr.cross_validated_gain_pct = rss0 > 0 ? 100.0 * (1.0 - rss_cv / rss0) : 0.0;
    const double mean = std::accumulate(cr.leave_one_out_estimates.begin(), cr.leave_one_out_estimates.end(), 0.0) / P;
    double ss = 0;
    for (double v : cr.leave_one_out_estimates) ss += (v - mean) * (v - mean);
    cr.uncertainty = std::sqrt((P - 1.0) / P * ss);  // jackknife standard error
    res.diagnosis.push_back(cr);
  }

  // Sign flips of whole periods' residual vectors: under "the model is right up to noise" the
  // residual of each period is symmetric about zero and independent of the others, so every flip
  // pattern is equally likely; lines and groups of one period keep their correlation.
  const Eigen::VectorXd r0 = base - y;
  std::vector<std::vector<int>> flips;
  if (P <= 30 && (1LL << P) <= o.max_sign_flips) {
    res.exact_test = true;
    for (long long m = 0; m < (1LL << P); ++m) {
      std::vector<int> s(P);
      for (int pi = 0; pi < P; ++pi) s[pi] = (m >> pi) & 1 ? -1 : 1;
      flips.push_back(s);
    }
  } else {
    std::mt19937_64 rng(o.seed);
    flips.push_back(std::vector<int>(P, 1));
    for (int b = 1; b < o.max_sign_flips; ++b) {
      std::vector<int> s(P);
      for (int pi = 0; pi < P; ++pi) s[pi] = (rng() & 1) ? -1 : 1;
      flips.push_back(s);
    }
  }
  res.sign_flips = static_cast<int>(flips.size());
  std::vector<double> max_stat(flips.size(), 0.0);
  {
    std::vector<std::string> ferr;
    parallel_tasks(
        static_cast<int>(flips.size()),
        [&](int b) {
          Eigen::VectorXd target(U);
          for (Eigen::Index k = 0; k < U; ++k) target[k] = base[k] - flips[b][units[k].period] * r0[k];
          // The flipped campaign's baseline residual has the same RSS as the real one.
          double m = 0;
          for (int ci = 0; ci < C; ++ci)
            if (emu[ci].valid) m = std::max(m, explained(emu[ci], target, rss0));
          max_stat[b] = m;
        },
        ferr);
  }
  for (auto& cr : res.diagnosis) {
    int ge = 0;
    for (double m : max_stat) ge += m >= cr.explained_variance - 1e-12 ? 1 : 0;
    cr.p_value = static_cast<double>(ge) / static_cast<double>(flips.size());
    cr.significant = cr.p_value < o.alpha && cr.cross_validated_gain_pct > 0;
  }
  std::sort(res.diagnosis.begin(), res.diagnosis.end(),
            [](const CandidateResult& a, const CandidateResult& b) { return a.explained_variance > b.explained_variance; });

  // Confounding: candidates whose sensitivity patterns (emulator slope at the baseline across the
  // units) are nearly collinear cannot be told apart by this campaign.
  {
    std::vector<Eigen::VectorXd> sens(C);
    for (int ci = 0; ci < C; ++ci) {
      if (!emu[ci].valid) continue;
      const double h = 0.05 * (emu[ci].grid.back() - emu[ci].grid.front());
      const double b0 = specs[ci].baseline;
      const double lo = std::max(emu[ci].grid.front(), b0 - h), hi = std::min(emu[ci].grid.back(), b0 + h);
      sens[ci] = (emu[ci].at(hi) - emu[ci].at(lo)).transpose().cwiseProduct(w.cwiseSqrt());
    }
    for (int a = 0; a < C; ++a)
      for (int b = a + 1; b < C; ++b) {
        if (!emu[a].valid || !emu[b].valid || sens[a].norm() == 0 || sens[b].norm() == 0) continue;
        const double corr = sens[a].dot(sens[b]) / (sens[a].norm() * sens[b].norm());
        if (std::abs(corr) > 0.9) res.confounded.push_back({{specs[a].cause, specs[b].cause}, corr});
      }
  }

  // The extension: the top candidate when significant; a second one when, fitted on the first's
  // residuals, it is significant by the same sign-flip test and lowers the cross-validated RSS.
  Extension& ext = res.extension;
  auto emu_of = [&](Cause cause) -> const Emulator& {
    for (int ci = 0; ci < C; ++ci)
      if (specs[ci].cause == cause) return emu[ci];
    throw ModelError("no emulator");
  };
  Eigen::VectorXd extended_log = base;  // emulated extended prediction per unit
  Eigen::VectorXd cv_log = base;        // leave-one-period-out predictions
  if (!res.diagnosis.empty() && res.diagnosis.front().significant) {
    const CandidateResult& first = res.diagnosis.front();
    const Emulator& e1 = emu_of(first.cause);
    ext.causes = {first.cause};
    ext.parameters = {first.estimate};
    ext.uncertainty = {first.uncertainty};
    extended_log = e1.at(first.estimate).transpose();
    for (int pi = 0; pi < P; ++pi) {
      const Eigen::RowVectorXd v = e1.at(first.leave_one_out_estimates[pi]);
      for (Eigen::Index k = 0; k < U; ++k)
        if (units[k].period == pi) cv_log[k] = v[k];
    }
    ext.decision = "one cause: " + candidate_spec(first.cause).name + " (family-wise p = " +
                   std::to_string(first.p_value) + ")";
    // Second cause, additive in ln on top of the first (separable emulation; checked directly below).
    const Eigen::VectorXd r1 = extended_log - y;
    double best_ev = 0;
    int best = -1;
    for (int ci = 0; ci < C; ++ci) {
      if (!emu[ci].valid || specs[ci].cause == first.cause) continue;
      Emulator shifted = emu[ci];
      for (Eigen::Index g = 0; g < shifted.values.rows(); ++g)
        shifted.values.row(g) += (extended_log - base).transpose();
      shifted.finish(o.grid_refinement);
      const double rss1 = weighted_rss(extended_log.transpose(), y, w, all);
      const double ev = explained(shifted, y, rss1);
      if (ev > best_ev) {
        best_ev = ev;
        best = ci;
      }
    }
    if (best >= 0) {
      // Conditional sign-flip test of the second cause on the first's residuals.
      const double rss1 = weighted_rss(extended_log.transpose(), y, w, all);
      std::vector<double> cond(flips.size(), 0.0);
      std::vector<std::string> ferr;
      std::vector<Emulator> shifted(C);
      for (int ci = 0; ci < C; ++ci) {
        if (!emu[ci].valid || specs[ci].cause == first.cause) continue;
        shifted[ci] = emu[ci];
        for (Eigen::Index g = 0; g < shifted[ci].values.rows(); ++g)
          shifted[ci].values.row(g) += (extended_log - base).transpose();
        shifted[ci].finish(o.grid_refinement);
        shifted[ci].valid = true;
      }
      parallel_tasks(
          static_cast<int>(flips.size()),
          [&](int b) {
            Eigen::VectorXd target(U);
            for (Eigen::Index k = 0; k < U; ++k) target[k] = extended_log[k] - flips[b][units[k].period] * r1[k];
            double m = 0;
            for (int ci = 0; ci < C; ++ci)
              if (shifted[ci].valid) m = std::max(m, explained(shifted[ci], target, rss1));
            cond[b] = m;
          },
          ferr);
      int ge = 0;
      for (double m : cond) ge += m >= best_ev - 1e-12 ? 1 : 0;
      const double p2 = static_cast<double>(ge) / static_cast<double>(flips.size());
      // Joint fit by alternating 1-D fits, and its leave-one-period-out error.
      auto joint = [&](const std::vector<char>& use, double& t1, double& t2) {
        t1 = first.estimate;
        t2 = specs[best].baseline;
        for (int it = 0; it < 8; ++it) {
          Emulator a1 = e1;
          const Eigen::RowVectorXd d2 = emu[best].at(t2) - base.transpose();
          for (Eigen::Index g = 0; g < a1.values.rows(); ++g) a1.values.row(g) += d2;
          a1.finish(o.grid_refinement);
          t1 = fit_one(a1, y, w, use).theta;
          Emulator a2 = emu[best];
          const Eigen::RowVectorXd d1 = e1.at(t1) - base.transpose();
          for (Eigen::Index g = 0; g < a2.values.rows(); ++g) a2.values.row(g) += d1;
          a2.finish(o.grid_refinement);
          t2 = fit_one(a2, y, w, use).theta;
        }
      };
      double cv_single = 0, cv_pair = 0;
      Eigen::VectorXd cv_pair_log = base;
      std::vector<double> j1(P), j2(P);
      for (int pi = 0; pi < P; ++pi) {
        double t1, t2;
        joint(without[pi], t1, t2);
        j1[pi] = t1;
        j2[pi] = t2;
        const Eigen::RowVectorXd v = e1.at(t1) + emu[best].at(t2) - base.transpose();
        for (Eigen::Index k = 0; k < U; ++k)
          if (units[k].period == pi) {
            cv_pair_log[k] = v[k];
            cv_pair += w[k] * (v[k] - y[k]) * (v[k] - y[k]);
            cv_single += w[k] * (cv_log[k] - y[k]) * (cv_log[k] - y[k]);
          }
      }
      const std::string second = specs[best].name;
      if (p2 < o.alpha && cv_pair < cv_single) {
        double t1, t2;
        joint(all, t1, t2);
        ext.causes.push_back(specs[best].cause);
        ext.parameters = {t1, t2};
        auto jack = [&](const std::vector<double>& v, double& m) {
          m = std::accumulate(v.begin(), v.end(), 0.0) / P;
          double s = 0;
          for (double x : v) s += (x - m) * (x - m);
          return std::sqrt((P - 1.0) / P * s);
        };
        double m1, m2;
        const double s1 = jack(j1, m1), s2 = jack(j2, m2);
        ext.uncertainty = {s1, s2};
        double cov = 0;
        for (int pi = 0; pi < P; ++pi) cov += (j1[pi] - m1) * (j2[pi] - m2);
        cov *= (P - 1.0) / P;
        ext.parameter_correlation = s1 > 0 && s2 > 0 ? cov / (s1 * s2) : 0.0;
        extended_log = (e1.at(t1) + emu[best].at(t2) - base.transpose()).transpose();
        cv_log = cv_pair_log;
        ext.decision += "; second cause " + second + " added: conditional p = " + std::to_string(p2) +
                        ", leave-one-out RSS " + std::to_string(cv_pair) + " < " + std::to_string(cv_single);
      } else {
        ext.decision += "; best second cause " + second + " not added (conditional p = " + std::to_string(p2) +
                        ", leave-one-out RSS " + std::to_string(cv_pair) + " vs " + std::to_string(cv_single) + ")";
      }
    }
    for (std::size_t k = 0; k < ext.causes.size(); ++k) set_parameter(ext.adjustment, ext.causes[k], ext.parameters[k]);
  } else {
    ext.decision = "no significant cause (best family-wise p = " +
                   (res.diagnosis.empty() ? std::string("n/a") : std::to_string(res.diagnosis.front().p_value)) +
                   "): the baseline stands";
  }

  // Direct evaluation of the extension (not the emulator) for the extended errors.
  if (!ext.causes.empty()) {
    say(o, "validate: direct predictions with the fitted extension");
    std::vector<PeriodPrediction> direct(c.periods.size());
    std::vector<std::string> derr;
    parallel_tasks(
        static_cast<int>(c.periods.size()),
        [&](int i) {
          if (!prep.baseline[i].lines.empty()) direct[i] = model.predict(c.periods[i], ext.adjustment);
        },
        derr);
    for (std::size_t i = 0; i < c.periods.size(); ++i) {
      if (!derr[i].empty())
        res.warnings.push_back(warning("extension_failed", "period " + c.periods[i].id,
                                       "extension failed on period " + c.periods[i].id + ": " + derr[i]));
      if (direct[i].lines.empty()) continue;
      ++res.predictions;
      PeriodReport& r = res.periods[i];
      for (std::size_t g = 0; g < c.groups.size(); ++g) {
        std::vector<int> lines;
        for (int id : c.groups[g].lines)
          if (const LineStatistics* l = c.periods[i].find_line(id); l && present(l->max_mean_N)) lines.push_back(id);
        if (c.periods[i].lines.empty()) lines = c.groups[g].lines;
        if (lines.empty()) continue;
        r.groups[g].extended_10min_N = group_mean(direct[i], lines, false);
        r.groups[g].extended_3h_N = group_mean(direct[i], lines, true);
      }
    }
    for (Eigen::Index k = 0; k < U; ++k) {
      const double d = std::log(res.periods[prep.used[units[k].period]].groups[units[k].group].extended_10min_N);
      ext.emulator_error_log = std::max(ext.emulator_error_log, std::abs(d - extended_log[k]));
    }
  } else {
    for (auto& r : res.periods)
      for (auto& g : r.groups) {
        g.extended_10min_N = g.predicted_10min_N;
        g.extended_3h_N = g.predicted_3h_N;
      }
  }

  // Errors and gains.
  res.errors_baseline.max_10min = error_table(
      res.periods, c.groups, [](const GroupComparison& g) { return std::pair{g.measured_10min_N, g.predicted_10min_N}; }, true);
  res.errors_baseline.max_3h = error_table(
      res.periods, c.groups, [](const GroupComparison& g) { return std::pair{g.measured_3h_N, g.predicted_3h_N}; }, true);
  res.errors_extended.max_10min = error_table(
      res.periods, c.groups, [](const GroupComparison& g) { return std::pair{g.measured_10min_N, g.extended_10min_N}; }, true);
  res.errors_extended.max_3h = error_table(
      res.periods, c.groups, [](const GroupComparison& g) { return std::pair{g.measured_3h_N, g.extended_3h_N}; }, true);
  res.errors_reference.max_10min = error_table(
      res.periods, c.groups, [](const GroupComparison& g) { return std::pair{g.measured_10min_N, g.reference_10min_N}; }, true);
  res.errors_reference.max_3h = error_table(
      res.periods, c.groups, [](const GroupComparison& g) { return std::pair{g.measured_3h_N, g.reference_3h_N}; }, true);
  {
    // Cross-validated errors of the 10-min statistic, from the leave-one-period-out predictions.
    std::vector<PeriodReport> cv = res.periods;
    for (auto& r : cv)
      for (auto& g : r.groups) g.extended_10min_N = kMissing;
    for (Eigen::Index k = 0; k < U; ++k)
      cv[prep.used[units[k].period]].groups[units[k].group].extended_10min_N = std::exp(cv_log[k]);
    res.errors_cross_validated.max_10min = error_table(
        cv, c.groups, [](const GroupComparison& g) { return std::pair{g.measured_10min_N, g.extended_10min_N}; }, true);
  }
  const double rss_ext = weighted_rss(extended_log.transpose(), y, w, all);
  const double rss_cv = weighted_rss(cv_log.transpose(), y, w, all);
  res.gain.in_sample_pct = rss0 > 0 ? 100.0 * (1.0 - rss_ext / rss0) : 0.0;
  res.gain.cross_validated_pct = rss0 > 0 ? 100.0 * (1.0 - rss_cv / rss0) : 0.0;
  for (std::size_t g = 0; g < c.groups.size(); ++g) {
    std::vector<char> only(static_cast<std::size_t>(U), 0);
    for (Eigen::Index k = 0; k < U; ++k) only[k] = units[k].group == static_cast<int>(g);
    const double r0g = weighted_rss(base.transpose(), y, w, only);
    const double rig = weighted_rss(extended_log.transpose(), y, w, only);
    const double rcg = weighted_rss(cv_log.transpose(), y, w, only);
    res.gain.per_group.push_back(
        {c.groups[g].name, {r0g > 0 ? 100.0 * (1 - rig / r0g) : 0.0, r0g > 0 ? 100.0 * (1 - rcg / r0g) : 0.0}});
  }
  if (keep && !reuse) *keep = std::move(built);
  if (keep && reuse) *keep = *reuse;
  res.wall_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return res;
}

double signal_to_noise(const Campaign& c, const EmulatorNodes& nodes, std::size_t ci, std::size_t k,
                       double* max_change_log) {
  if (ci >= nodes.predictions.size() || nodes.predictions[ci].empty() || k >= nodes.grid[ci].size())
    throw ModelError("signal_to_noise: no emulator node " + std::to_string(k) + " of candidate " + std::to_string(ci));
  const CandidateSpec& spec = candidate_specs()[ci];
  std::size_t b = 0;
  while (b < nodes.grid[ci].size() && nodes.grid[ci][b] != spec.baseline) ++b;
  if (b == nodes.grid[ci].size()) throw ModelError("signal_to_noise: candidate " + spec.name + " has no baseline node");
  double snr2 = 0, dmax = 0;
  for (std::size_t pi = 0; pi < nodes.period_ids.size(); ++pi) {
    const auto p = std::find_if(c.periods.begin(), c.periods.end(),
                                [&](const Period& q) { return q.id == nodes.period_ids[pi]; });
    if (p == c.periods.end() || p->intervals < 1) continue;
    for (const auto& g : c.groups) {
      std::vector<int> lines;
      double cv = 0;
      for (int id : g.lines)
        if (const LineStatistics* l = p->find_line(id); l && present(l->max_std_N) && l->max_mean_N > 0) {
          lines.push_back(id);
          cv += l->max_std_N / l->max_mean_N;
        }
      if (lines.empty()) continue;
      const double se = std::max(cv / static_cast<double>(lines.size()), 1e-3) / std::sqrt(static_cast<double>(p->intervals));
      const double at = group_mean(nodes.predictions[ci][k][pi], lines, false);
      const double at_base = group_mean(nodes.predictions[ci][b][pi], lines, false);
      if (!(at > 0) || !(at_base > 0)) continue;
      const double d = std::log(at / at_base);
      snr2 += d * d / (se * se);
      dmax = std::max(dmax, std::abs(d));
    }
  }
  if (max_change_log) *max_change_log = dmax;
  return std::sqrt(snr2);
}

ValidationResult predict_campaign(const Campaign& other, const Extension& extension, const std::string& default_hydro,
                                  const ValidationOptions& o) {
  const auto t0 = Clock::now();
  ValidationResult res;
  res.campaign = other.name.empty() ? other.file : other.name;
  const CampaignModel model(other, default_hydro, o.prediction);
  Prepared prep = prepare(other, model, o, false, extension.adjustment, res.predictions);
  res.periods = prep.reports;
  res.extension = extension;
  for (auto& r : res.periods)
    for (auto& g : r.groups) {
      g.extended_10min_N = g.predicted_10min_N;
      g.extended_3h_N = g.predicted_3h_N;
    }
  res.errors_extended.max_10min = error_table(
      res.periods, other.groups, [](const GroupComparison& g) { return std::pair{g.measured_10min_N, g.extended_10min_N}; },
      true);
  res.errors_extended.max_3h = error_table(
      res.periods, other.groups, [](const GroupComparison& g) { return std::pair{g.measured_3h_N, g.extended_3h_N}; }, true);
  res.wall_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return res;
}

// --- JSON ----------------------------------------------------------------------------------------------

namespace {
nlohmann::json num_or_null(double v, double scale = 1.0) {
  return present(v) ? nlohmann::json(v * scale) : nlohmann::json(nullptr);
}

nlohmann::json metrics_json(const ErrorMetrics& m) {
  return {{"count", m.count},
          {"mean_abs_pct", num_or_null(m.mean_abs_pct)},
          {"bias_pct", num_or_null(m.bias_pct)},
          {"rms_log_ratio", num_or_null(m.rms_log)}};
}

nlohmann::json table_json(const ErrorTable& t) {
  nlohmann::json g = nlohmann::json::object(), l = nlohmann::json::object();
  for (const auto& [k, v] : t.per_group) g[k] = metrics_json(v);
  for (const auto& [k, v] : t.per_loading) l[k] = metrics_json(v);
  return {{"overall", metrics_json(t.overall)}, {"per_group", g}, {"per_loading", l}};
}

nlohmann::json errors_json(const Errors& e) {
  return {{"max_10min", table_json(e.max_10min)}, {"max_3h", table_json(e.max_3h)}};
}

nlohmann::json periods_json(const std::vector<PeriodReport>& periods, double scale, const std::string& u) {
  nlohmann::json a = nlohmann::json::array();
  auto pct = [](double p, double m) { return present(p) && present(m) && m != 0 ? nlohmann::json(100.0 * (p / m - 1.0)) : nlohmann::json(nullptr); };
  for (const auto& p : periods) {
    nlohmann::json groups = nlohmann::json::array(), lines = nlohmann::json::array();
    for (const auto& g : p.groups)
      groups.push_back({{"group", g.group},
                        {"lines_measured", g.lines_measured},
                        {"lines_missing", g.lines_missing},
                        {"max_10min", {{"measured_" + u, num_or_null(g.measured_10min_N, scale)},
                                       {"predicted_" + u, num_or_null(g.predicted_10min_N, scale)},
                                       {"difference_" + u, present(g.measured_10min_N) && present(g.predicted_10min_N)
                                                               ? nlohmann::json((g.predicted_10min_N - g.measured_10min_N) * scale)
                                                               : nlohmann::json(nullptr)},
                                       {"difference_pct", pct(g.predicted_10min_N, g.measured_10min_N)},
                                       {"extended_" + u, num_or_null(g.extended_10min_N, scale)},
                                       {"termsim_" + u, num_or_null(g.reference_10min_N, scale)},
                                       {"moorspec_on_termsim_inputs_" + u, num_or_null(g.moorspec_on_reference_10min_N, scale)}}},
                        {"max_3h", {{"measured_" + u, num_or_null(g.measured_3h_N, scale)},
                                    {"predicted_" + u, num_or_null(g.predicted_3h_N, scale)},
                                    {"difference_" + u, present(g.measured_3h_N) && present(g.predicted_3h_N)
                                                            ? nlohmann::json((g.predicted_3h_N - g.measured_3h_N) * scale)
                                                            : nlohmann::json(nullptr)},
                                    {"difference_pct", pct(g.predicted_3h_N, g.measured_3h_N)},
                                    {"extended_" + u, num_or_null(g.extended_3h_N, scale)},
                                    {"termsim_" + u, num_or_null(g.reference_3h_N, scale)},
                                    {"moorspec_on_termsim_inputs_" + u, num_or_null(g.moorspec_on_reference_3h_N, scale)}}}});
    for (const auto& l : p.lines)
      lines.push_back({{"id", l.id},
                       {"group", l.group},
                       {"max_10min", {{"measured_" + u, num_or_null(l.measured_10min_N, scale)},
                                      {"predicted_" + u, num_or_null(l.predicted_10min_N, scale)},
                                      {"difference_pct", pct(l.predicted_10min_N, l.measured_10min_N)},
                                      {"termsim_" + u, num_or_null(l.reference_10min_N, scale)}}},
                       {"max_3h", {{"measured_" + u, num_or_null(l.measured_3h_N, scale)},
                                   {"predicted_" + u, num_or_null(l.predicted_3h_N, scale)},
                                   {"difference_pct", pct(l.predicted_3h_N, l.measured_3h_N)},
                                   {"termsim_" + u, num_or_null(l.reference_3h_N, scale)}}}});
    a.push_back({{"id", p.id},
                 {"category", p.category},
                 {"status", p.status},
                 {"reason", p.reason},
                 {"loading_pct", p.loading_pct},
                 {"water_level_m", p.water_level_m},
                 {"termsim_reference_run", p.reference_run},
                 {"missing_values", p.missing_values},
                 {"groups", groups},
                 {"lines", lines},
                 {"warnings", messages(p.warnings)},
                 {"diagnostics", diagnostics_json(p.warnings)}});
  }
  return a;
}

nlohmann::json extension_json(const Extension& e) {
  nlohmann::json causes = nlohmann::json::array(), params = nlohmann::json::object(), unc = nlohmann::json::object();
  for (std::size_t k = 0; k < e.causes.size(); ++k) {
    const CandidateSpec& s = candidate_spec(e.causes[k]);
    causes.push_back(s.name);
    params[s.parameter] = e.parameters[k];
    unc[s.parameter] = e.uncertainty[k];
  }
  return {{"cause", e.causes.empty() ? nlohmann::json(nullptr) : nlohmann::json(candidate_spec(e.causes[0]).name)},
          {"causes", causes},
          {"parameters", params},
          {"uncertainty", unc},
          {"uncertainty_method", "jackknife (leave-one-period-out) standard error"},
          {"parameter_correlation", e.parameter_correlation},
          {"decision", e.decision},
          {"emulator_error_log_ratio", e.emulator_error_log}};
}

double unit_scale(const std::string& u) { return u == "kN" ? 1.0 / units::kN : 1.0 / units::tonnef_to_N(1.0); }
}  // namespace

nlohmann::json validation_json(const ValidationResult& r, const std::string& u) {
  const double scale = unit_scale(u);
  nlohmann::json j;
  j["campaign"] = r.campaign;
  j["periods"] = periods_json(r.periods, scale, u);
  j["periods_used"] = r.periods_used;
  j["errors_baseline"] = errors_json(r.errors_baseline);
  j["errors_termsim"] = errors_json(r.errors_reference);
  nlohmann::json d = nlohmann::json::array();
  for (const auto& c : r.diagnosis) {
    const CandidateSpec& s = candidate_spec(c.cause);
    d.push_back({{"cause", s.name},
                 {"parameter", s.parameter},
                 {"extension", s.extension},
                 {"explained_variance", c.explained_variance},
                 {"p_value", c.p_value},
                 {"significant", c.significant},
                 {"estimate", c.estimate},
                 {"uncertainty", c.uncertainty},
                 {"at_range_bound", c.at_bound},
                 {"range", {s.grid.front(), s.grid.back()}},
                 {"cross_validated_gain_pct", c.cross_validated_gain_pct},
                 {"leave_one_out_estimates", c.leave_one_out_estimates}});
  }
  j["diagnosis"] = d;
  j["diagnosis_method"] = {
      {"residual", "ln(predicted / measured) of the line-group mean of the 10-min mean maxima, per period x group"},
      {"weights", "1 / (std of the maxima / mean / sqrt(n intervals))^2, lines of a group fully correlated"},
      {"explained_variance", "1 - weighted RSS after the 1-parameter fit / baseline weighted RSS"},
      {"p_value", "family-wise: sign flips of whole periods' residual vectors, max statistic over all candidates"},
      {"sign_flips", r.sign_flips},
      {"exact", r.exact_test},
      {"significant", "p < alpha and positive leave-one-period-out gain"}};
  nlohmann::json conf = nlohmann::json::array();
  for (const auto& [pair, corr] : r.confounded)
    conf.push_back({{"causes", {candidate_spec(pair.first).name, candidate_spec(pair.second).name}},
                    {"sensitivity_correlation", corr}});
  j["confounded"] = conf;
  j["extension"] = extension_json(r.extension);
  j["errors_extended"] = errors_json(r.errors_extended);
  j["errors_cross_validated"] = {{"max_10min", table_json(r.errors_cross_validated.max_10min)}};
  nlohmann::json pg = nlohmann::json::object();
  for (const auto& [k, v] : r.gain.per_group) pg[k] = {{"in_sample_pct", v.first}, {"cross_validated_pct", v.second}};
  j["gain"] = {{"in_sample_pct", r.gain.in_sample_pct},
               {"cross_validated_pct", r.gain.cross_validated_pct},
               {"per_group", pg},
               {"definition", "100 (1 - weighted RSS of ln ratios after / before), 10-min mean maxima"}};
  j["performance"] = {{"wall_time_s", r.wall_time_s}, {"response_analyses", r.predictions}};
  j["warnings"] = messages(r.warnings);
  j["diagnostics"] = diagnostics_json(r.warnings);
  return j;
}

nlohmann::json predictions_json(const ValidationResult& r, const std::string& u) {
  const double scale = unit_scale(u);
  return {{"campaign", r.campaign},
          {"extension", extension_json(r.extension)},
          {"periods", periods_json(r.periods, scale, u)},
          {"errors", errors_json(r.errors_extended)},
          {"performance", {{"wall_time_s", r.wall_time_s}, {"response_analyses", r.predictions}}}};
}

}  // namespace moorspec::validation
