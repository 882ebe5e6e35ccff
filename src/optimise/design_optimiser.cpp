// Objective and constraints of a design point and the optimisation run (design_optimiser.hpp).
#include "moorspec/optimise/design_optimiser.hpp"
#include "core/format.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

namespace moorspec::optimise {

namespace {

constexpr double kTwoPi = 2.0 * units::pi;

std::string num(double v, int precision = 4) { return format::significant(v, precision); }

bool in_groups(const std::vector<std::string>& groups, const std::string& g) {
  return groups.empty() || std::find(groups.begin(), groups.end(), g) != groups.end();
}

double aggregate(const std::vector<double>& per_sea, const std::vector<DesignSeaState>& seas, SeaAggregate how) {
  double v = how == SeaAggregate::worst ? -std::numeric_limits<double>::infinity() : 0.0;
  for (std::size_t s = 0; s < per_sea.size(); ++s)
    v = how == SeaAggregate::worst ? std::max(v, per_sea[s]) : v + seas[s].probability * per_sea[s];
  return v;
}

std::string wll_source(const MooringLine& line) {
  const LineSegment* seg = nullptr;
  line.working_load_limit_N(&seg);
  const WorkingLoadLimit w = working_load_limit(seg && seg->type ? seg->type->material : LineMaterial::unspecified);
  return w.source + ", " + w.clause + " (" + num(100 * w.fraction_of_mbl, 3) + " % MBL, " + w.material + ")";
}

}  // namespace

DesignAssessor::DesignAssessor(nlohmann::json design_json, std::string design_file, const OptimisationSpec& spec,
                               const SpectralEvaluator& evaluator)
    : design_json_(std::move(design_json)), design_file_(std::move(design_file)), spec_(&spec), evaluator_(&evaluator),
      term_scales_(spec.objective.size(), 1.0),
      band_rad_s_(evaluator.energy_band_rad_s(spec.constraints.band_energy_fraction)) {}

Design DesignAssessor::design_at(const std::vector<double>& point) const {
  Design d = design_from_json(apply_design_point(design_json_, *spec_, point), design_file_ + " (optimisation point)");
  response::set_lengths_from_pretension_checked(d);
  return d;
}

DesignAssessment DesignAssessor::assess(const std::vector<double>& point) const {
  DesignAssessment a;
  const auto& seas = evaluator_->sea_states();
  const auto& c = spec_->constraints;
  const std::pair<double, double>& band = band_rad_s_;
  a.band_period_s = {kTwoPi / band.second, kTwoPi / band.first};
  Design design;
  MooringEvaluation e;
  try {
    design = design_at(point);
    e = evaluator_->evaluate(design);
  } catch (const InputError& err) {
    a.failure = err.what();
    return a;
  } catch (const ModelError& err) {
    a.failure = err.what();
    return a;
  }
  a.ok = true;
  for (const auto& l : e.linearisation) {
    a.linearisation_iterations.push_back(l.iterations);
    a.linearisation_converged = a.linearisation_converged && l.converged;
  }
  a.warnings = e.warnings;
  a.natural_periods_s = e.modes.period_s;
  a.damping_ratio = e.modes.damping_ratio;
  a.k66_N_m_rad = e.equilibrium.mooring_stiffness(5, 5);
  const std::size_t ns = seas.size();
  const std::size_t first_line = 6 + 3;  // 6 motions, manifold x/y/z
  const std::size_t nl = e.equilibrium.lines.size();

  // Per line: worst over sea states.
  for (std::size_t i = 0; i < nl; ++i) {
    LineSummary l;
    l.id = e.equilibrium.lines[i].id;
    l.group = e.equilibrium.lines[i].group;
    l.mean_t = units::N_to_tonnef(e.equilibrium.lines[i].tension_N);
    l.wll_t = units::N_to_tonnef(e.line_wll_N[i]);
    for (std::size_t s = 0; s < ns; ++s) {
      const auto& st = e.stats[s][first_line + i];
      l.max_3h_t = std::max(l.max_3h_t, units::N_to_tonnef(st.max_3h));
      l.utilisation_pct_wll = std::max(l.utilisation_pct_wll, 100.0 * (st.mean + st.max_3h) / e.line_wll_N[i]);
    }
    a.lines.push_back(l);
  }
  for (std::size_t s = 0; s < ns; ++s) {
    a.yaw_max_3h_deg = std::max(a.yaw_max_3h_deg, units::to_deg(e.stats[s][5].max_3h));
    a.manifold_surge_max_3h_m = std::max(a.manifold_surge_max_3h_m, e.stats[s][e.manifold_x].max_3h);
    a.manifold_sway_max_3h_m = std::max(a.manifold_sway_max_3h_m, e.stats[s][e.manifold_y].max_3h);
  }

  // Objective terms.
  a.objective = 0;
  for (std::size_t t = 0; t < spec_->objective.size(); ++t) {
    const ObjectiveTerm& term = spec_->objective[t];
    std::vector<double> per_sea(ns, 0.0);
    for (std::size_t s = 0; s < ns; ++s) {
      double v = 0;
      switch (term.quantity) {
        case ObjectiveQuantity::line_utilisation_pct_wll:
        case ObjectiveQuantity::line_max_3h_t:
          for (std::size_t i = 0; i < nl; ++i) {
            if (!in_groups(term.groups, e.equilibrium.lines[i].group)) continue;
            const auto& st = e.stats[s][first_line + i];
            v = std::max(v, term.quantity == ObjectiveQuantity::line_max_3h_t ? units::N_to_tonnef(st.max_3h)
                                                                               : 100.0 * (st.mean + st.max_3h) / e.line_wll_N[i]);
          }
          break;
        case ObjectiveQuantity::yaw_max_3h_deg: v = units::to_deg(e.stats[s][5].max_3h); break;
        case ObjectiveQuantity::manifold_surge_max_3h_m: v = e.stats[s][e.manifold_x].max_3h; break;
        case ObjectiveQuantity::manifold_sway_max_3h_m: v = e.stats[s][e.manifold_y].max_3h; break;
      }
      per_sea[s] = v;
    }
    const double value = aggregate(per_sea, seas, term.over_sea_states);
    a.term_values.push_back(value);
    a.objective += term.weight * value / (term_scales_[t] > 0 ? term_scales_[t] : 1.0);
  }

  // Constraints.
  if (c.working_load_limit) {
    ConstraintValue k{"working load limit (dynamic)", 0, 100, "% WLL", -1e9, "", ""};
    for (std::size_t s = 0; s < ns; ++s)
      for (std::size_t i = 0; i < nl; ++i) {
        const auto& st = e.stats[s][first_line + i];
        const double u = 100.0 * (st.mean + st.max_3h) / e.line_wll_N[i];
        if (u > k.value || k.governing.empty()) {
          k.value = u;
          k.governing = "line " + std::to_string(e.equilibrium.lines[i].id) + " (" + e.equilibrium.lines[i].group + "), " + seas[s].name;
          k.source = wll_source(design.lines[i]);
        }
      }
    k.g = k.value / k.limit - 1.0;
    a.constraints.push_back(k);
  }
  if (c.fender_reaction && !e.equilibrium.fenders.empty()) {
    ConstraintValue k{"fender reaction", 0, 0, "kN", -1e9, "", c.fender_reaction->source};
    double worst = -1e9;
    for (std::size_t s = 0; s < ns; ++s)
      for (std::size_t i = 0; i < e.equilibrium.fenders.size(); ++i) {
        const std::size_t q = first_line + nl + i;
        const double limit = c.fender_reaction_rated ? e.fender_rated_reaction_N[i] : c.fender_reaction->value;
        if (!(limit > 0)) continue;
        const double r = e.stats[s][q].mean + e.stats[s][q].max_3h;
        if (r / limit - 1.0 > worst) {
          worst = r / limit - 1.0;
          k.value = r / units::kN;
          k.limit = limit / units::kN;
          k.governing = "fender " + e.equilibrium.fenders[i].id + ", " + seas[s].name;
        }
      }
    k.g = worst;
    if (k.limit > 0) a.constraints.push_back(k);
  }
  auto motion_limit = [&](const std::optional<SourcedLimit>& lim, int q, const char* name) {
    if (!lim) return;
    ConstraintValue k{name, 0, lim->value, "m", 0, "", lim->source};
    for (std::size_t s = 0; s < ns; ++s) {
      const double v = std::abs(e.stats[s][static_cast<std::size_t>(q)].mean) + e.stats[s][static_cast<std::size_t>(q)].max_3h;
      if (v > k.value || k.governing.empty()) { k.value = v; k.governing = seas[s].name; }
    }
    k.g = k.value / k.limit - 1.0;
    a.constraints.push_back(k);
  };
  motion_limit(c.manifold_surge, e.manifold_x, "manifold surge (mean + expected 3-h max)");
  motion_limit(c.manifold_sway, e.manifold_y, "manifold sway (mean + expected 3-h max)");

  if (!c.static_water_levels_m.empty()) {
    // Table B.1 check: line lengths fixed at the pretension reference, tide and loading changed.
    try {
      // A tide/loading case without equilibrium makes the design infeasible here (handled below).
      std::vector<TideRow> rows;
      for (const auto& outcome : tide_study(design, c.static_water_levels_m, c.static_loadings_pct)) {
        if (!outcome.ok()) throw ModelError(outcome.failure->message);
        rows.push_back(*outcome.value);
      }
      BerthCondition ref;
      ref.water_level_m = design.pretension_reference.water_level_m;
      ref.loading_pct = design.pretension_reference.loading_pct;
      const Equilibrium eq0 = solve_equilibrium(MooringModel(design, ref));
      ConstraintValue ks{"static manifold surge offset (tide/loading)", 0, 0, "m", 0, "", ""};
      ConstraintValue ky{"static manifold sway offset (tide/loading)", 0, 0, "m", 0, "", ""};
      ConstraintValue kw{"working load limit (static, tide/loading)", 0, 100, "% WLL", 0, "", ""};
      for (const auto& row : rows) {
        const LoadingCondition lc = design.ship.at_loading(row.loading_pct);
        const auto rows_p = response::point_translation_rows(response::manifold_point(design, lc).from_cog_m);
        const Eigen::Vector3d u = rows_p * row.displacement;
        const std::string label = "water level " + num(row.water_level_m, 3) + " m, loading " + num(row.loading_pct, 3) + " %";
        if (std::abs(u.x()) >= ks.value) { ks.value = std::abs(u.x()); ks.governing = label; }
        if (std::abs(u.y()) >= ky.value) { ky.value = std::abs(u.y()); ky.governing = label; }
        for (std::size_t i = 0; i < row.delta_tension_N.size(); ++i) {
          const double util = 100.0 * (eq0.lines[i].tension_N + row.delta_tension_N[i]) / design.lines[i].working_load_limit_N();
          if (util >= kw.value) {
            kw.value = util;
            kw.governing = "line " + std::to_string(design.lines[i].id) + ", " + label;
            kw.source = wll_source(design.lines[i]);
          }
        }
      }
      if (c.static_manifold_surge) {
        ks.limit = c.static_manifold_surge->value; ks.source = c.static_manifold_surge->source;
        ks.g = ks.value / ks.limit - 1.0;
        a.constraints.push_back(ks);
      }
      if (c.static_manifold_sway) {
        ky.limit = c.static_manifold_sway->value; ky.source = c.static_manifold_sway->source;
        ky.g = ky.value / ky.limit - 1.0;
        a.constraints.push_back(ky);
      }
      kw.g = kw.value / kw.limit - 1.0;
      a.constraints.push_back(kw);
    } catch (const ModelError& err) {
      a.ok = false;
      a.failure = std::string("tide/loading statics: ") + err.what();
      return a;
    }
  }
  for (int mode : c.margin_modes) {
    // Distance of the natural period outside the band [T_lo, T_hi], as a fraction of the nearer edge.
    const double t = a.natural_periods_s[mode];
    const double d = std::isfinite(t) ? std::max(t / a.band_period_s.second - 1.0, 1.0 - t / a.band_period_s.first) : 1e3;
    ConstraintValue k{std::string("natural-period margin ") + kModeNames[mode], 100.0 * d, 100.0 * c.period_margin, "%",
                      c.period_margin - d,
                      std::string(kModeNames[mode]) + " T = " + num(t, 4) + " s, band " + num(a.band_period_s.first, 4) + "-" +
                          num(a.band_period_s.second, 4) + " s (" + num(100 * c.band_energy_fraction, 3) + " % of the energy)",
                      "optimisation file (natural_period_margin)"};
    a.constraints.push_back(k);
  }
  return a;
}

// --- the run --------------------------------------------------------------------------------------

OptimisationResult optimise_design(const DesignAssessor& assessor,
                                   const std::function<void(const OptimisationProgress&)>& progress) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const OptimisationSpec& spec = assessor.spec();
  const AlgorithmSpec& alg = spec.algorithm;
  OptimisationResult out;
  out.baseline_point = baseline_point(spec);
  for (const auto& v : spec.variables)
    if (v.discrete && v.baseline < 0)
      out.notes.push_back("the design's value of " + v.name + " is not among its choices: the baseline point uses \"" +
                          v.choices.front() + "\"");
  out.baseline = assessor.assess(out.baseline_point);
  if (!out.baseline.ok)
    throw InputError(spec.file, "variables", "the baseline design cannot be evaluated: " + out.baseline.failure);
  std::vector<double> scales;
  for (double t : out.baseline.term_values) scales.push_back(std::abs(t) > 0 ? std::abs(t) : 1.0);
  DesignAssessor scaled = assessor;
  scaled.set_term_scales(scales);
  out.baseline = scaled.assess(out.baseline_point);

  // Discrete combinations (enumerated) and continuous variables.
  std::vector<std::size_t> discrete, continuous;
  long long combos = 1;
  for (std::size_t i = 0; i < spec.variables.size(); ++i) {
    if (spec.variables[i].discrete) {
      discrete.push_back(i);
      combos *= static_cast<long long>(spec.variables[i].choices.size());
      if (combos > alg.max_discrete_combinations)
        throw InputError(spec.file, "variables", "the discrete choices give more than " + std::to_string(alg.max_discrete_combinations) +
                                                     " combinations (algorithm.max_discrete_combinations): enumeration would exceed it");
    } else {
      continuous.push_back(i);
    }
  }
  out.combinations = static_cast<int>(combos);
  const int per_combo = std::max(1, (alg.max_evaluations - 1) / static_cast<int>(combos));
  double best = std::numeric_limits<double>::infinity(), least_violation = std::numeric_limits<double>::infinity();
  bool have = false;
  const std::size_t m = out.baseline.constraints.size();
  int offset = 1;  // the baseline evaluation
  for (long long c = 0; c < combos; ++c) {
    std::vector<double> point = out.baseline_point;
    long long rest = c;
    for (std::size_t d : discrete) {
      const long long k = static_cast<long long>(spec.variables[d].choices.size());
      point[d] = static_cast<double>(rest % k);
      rest /= k;
    }
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    const double time_left = alg.max_time_s - elapsed;
    if (time_left <= 0) {
      out.notes.push_back("time budget spent after " + std::to_string(c) + " of " + std::to_string(combos) + " discrete combinations");
      break;
    }
    auto consider = [&](const std::vector<double>& x, const DesignAssessment& a) {
      if (!a.ok) return;
      if (!a.linearisation_converged) ++out.linearisation_not_converged;
      double viol = 0;
      for (const auto& k : a.constraints) viol = std::max(viol, k.g);
      if (viol <= 0 && a.objective < best) {
        best = a.objective; least_violation = 0; out.best_point = x; out.best = a; out.feasible = true; have = true;
      } else if (!out.feasible && viol < least_violation) {
        least_violation = viol; out.best_point = x; out.best = a; have = true;
      }
    };
    if (continuous.empty()) {
      const DesignAssessment a = scaled.assess(point);
      ++out.evaluations;
      double viol = 0;
      for (const auto& k : a.constraints) viol = std::max(viol, k.g);
      out.history.push_back({offset + out.evaluations, "enumeration", a.ok ? a.objective : 1e3, std::max(0.0, viol),
                             best, !a.ok});
      consider(point, a);
      continue;
    }
    MinimisationProblem p;
    for (std::size_t i : continuous) {
      p.lower.push_back(spec.variables[i].lower);
      p.upper.push_back(spec.variables[i].upper);
      p.start.push_back(point[i]);
    }
    p.constraint_count = static_cast<int>(m);
    p.evaluate = [&](const std::vector<double>& x, std::vector<double>& g) {
      std::vector<double> full = point;
      for (std::size_t k = 0; k < continuous.size(); ++k) full[continuous[k]] = x[k];
      const DesignAssessment a = scaled.assess(full);
      if (!a.ok || a.constraints.size() != m) throw ModelError(a.failure.empty() ? "constraint set changed" : a.failure);
      for (std::size_t k = 0; k < m; ++k) g[k] = a.constraints[k].g;
      consider(full, a);
      return a.objective;
    };
    const int base = offset + out.evaluations;
    auto report = [&](const EvaluationRecord& r) {
      if (!progress) return;
      OptimisationProgress pr{base + r.evaluation, alg.max_evaluations, static_cast<int>(c) + 1, static_cast<int>(combos),
                              best, std::chrono::duration<double>(Clock::now() - start).count(), r.stage};
      progress(pr);
    };
    const MinimisationResult r = minimise(p, alg, per_combo, time_left, report);
    for (auto rec : r.history) {
      rec.evaluation += base;
      if (combos > 1) rec.stage = "combination " + std::to_string(c + 1) + " " + rec.stage;
      out.history.push_back(rec);
    }
    for (const auto& s : r.stages) out.stages.push_back((combos > 1 ? "combination " + std::to_string(c + 1) + " " : std::string()) + s);
    out.evaluations += r.evaluations;
  }
  out.evaluations += 1;  // the baseline
  if (!out.baseline.linearisation_converged) ++out.linearisation_not_converged;
  if (out.linearisation_not_converged > 0)
    out.notes.push_back("the equivalent linearisation did not converge in some sea state in " +
                        std::to_string(out.linearisation_not_converged) + " of " + std::to_string(out.evaluations) +
                        " evaluations (their last iterate is used; docs/linearisation.md §7)");
  out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (!have) throw InputError(spec.file, "variables", "no design point inside the bounds could be evaluated");
  if (!out.feasible) {
    const ConstraintValue* worst = nullptr;
    for (const auto& k : out.best.constraints)
      if (!worst || k.g > worst->g) worst = &k;
    throw InputError(spec.file, "constraints",
                     "no design found within the bounds meets \"" + worst->name + "\": the least-violating design of " +
                         std::to_string(out.evaluations) + " evaluations has " + num(worst->value, 5) + " " + worst->unit +
                         " against the limit " + num(worst->limit, 5) + " " + worst->unit + " (" + worst->governing +
                         "; normalised excess " + num(worst->g, 3) + ")");
  }
  out.best_design = apply_design_point(assessor.design_json(), spec, out.best_point);
  return out;
}

nlohmann::json rebase_design_paths(nlohmann::json design, const std::string& from_file, const std::string& to_file) {
  namespace fs = std::filesystem;
  if (!design.is_object() || !design.contains("hydro") || !design["hydro"].is_string()) return design;
  const fs::path h(design["hydro"].get<std::string>());
  if (h.empty() || h.is_absolute()) return design;
  std::error_code ec;
  const fs::path target = fs::absolute(fs::path(from_file).parent_path() / h, ec).lexically_normal();
  if (ec) return design;
  const fs::path to_dir = fs::absolute(fs::path(to_file), ec).parent_path();
  fs::path rel = ec ? fs::path() : target.lexically_relative(to_dir.lexically_normal());
  design["hydro"] = (rel.empty() ? target : rel).generic_string();
  return design;
}

nlohmann::json assessment_json(const DesignAssessment& a, const OptimisationSpec& spec) {
  nlohmann::json j;
  j["evaluated"] = a.ok;
  if (!a.ok) {
    j["failure"] = a.failure;
    return j;
  }
  nlohmann::json terms = nlohmann::json::array();
  for (std::size_t t = 0; t < a.term_values.size(); ++t)
    terms.push_back({{"quantity", to_string(spec.objective[t].quantity)},
                     {"over_sea_states", spec.objective[t].over_sea_states == SeaAggregate::worst ? "worst" : "expected"},
                     {"groups", spec.objective[t].groups},
                     {"weight", spec.objective[t].weight},
                     {"value", a.term_values[t]}});
  j["objective"] = {{"value_normalised", a.objective}, {"terms", terms}};
  nlohmann::json cons = nlohmann::json::array();
  for (const auto& k : a.constraints)
    cons.push_back({{"name", k.name}, {"value", k.value}, {"limit", k.limit}, {"unit", k.unit},
                    {"margin", k.limit - k.value}, {"g_normalised", k.g}, {"satisfied", k.g <= 0},
                    {"governing", k.governing}, {"source", k.source}});
  j["constraints"] = cons;
  nlohmann::json periods, zeta;
  for (int i = 0; i < 6; ++i) {
    periods[kModeNames[i]] = std::isfinite(a.natural_periods_s[i]) ? nlohmann::json(a.natural_periods_s[i]) : nlohmann::json(nullptr);
    zeta[kModeNames[i]] = a.damping_ratio[i];
  }
  j["natural_periods_s"] = periods;
  j["damping_ratio"] = zeta;
  j["sea_state_energy_band_s"] = {a.band_period_s.first, a.band_period_s.second};
  j["k66_GN_m_rad"] = a.k66_N_m_rad / 1e9;
  j["yaw_max_3h_deg"] = a.yaw_max_3h_deg;
  j["manifold_surge_max_3h_m"] = a.manifold_surge_max_3h_m;
  j["manifold_sway_max_3h_m"] = a.manifold_sway_max_3h_m;
  nlohmann::json lines = nlohmann::json::array();
  for (const auto& l : a.lines)
    lines.push_back({{"id", l.id}, {"group", l.group}, {"mean_t", l.mean_t}, {"max_3h_t", l.max_3h_t},
                     {"utilisation_pct_wll", l.utilisation_pct_wll}, {"wll_t", l.wll_t}});
  j["lines_worst_over_sea_states"] = lines;
  j["linearisation_iterations"] = a.linearisation_iterations;
  j["linearisation_converged"] = a.linearisation_converged;
  j["warnings"] = diagnostics_json(a.warnings);
  return j;
}

nlohmann::json to_json(const OptimisationResult& r, const OptimisationSpec& spec, const response::BerthCase& c,
                       const SpectralEvaluator& evaluator, const OptimisationFiles& files, double seconds) {
  nlohmann::json out;
  out["kind"] = "optimise";  // for `moorspec report`
  out["design"] = files.design;
  out["spec"] = files.spec;
  out["optimised_design"] = files.optimised_design;
  out["hydro"] = c.database->description;
  out["berth"] = {{"water_level_m", spec.berth.water_level_m}, {"loading_pct", spec.berth.loading_pct},
                  {"water_depth_m", c.water_depth_m}, {"line_tending", response::to_string(c.tending)}};
  nlohmann::json seas = nlohmann::json::array();
  for (const auto& s : evaluator.sea_states()) seas.push_back({{"name", s.name}, {"probability", s.probability}});
  out["sea_states"] = seas;
  // Which maxima of the line and fender forces the objective and constraints use (docs/linearisation.md §8).
  out["maxima"] = evaluator.options().linearisation.maxima == response::ElementMaxima::element_law ? "element_law" : "gaussian_force";
  // Which linearisation of the lines and fenders (docs/linearisation.md §7).
  out["linearisation"] =
      evaluator.options().linearisation.method == response::MooringLinearisation::equivalent ? "equivalent" : "tangent";
  out["linearisation_not_converged_evaluations"] = r.linearisation_not_converged;
  out["frequency_grid"] = {{"count", evaluator.omega_rad_s().size()}, {"step_rad_s", spec.frequency_step_rad_s},
                           {"from_rad_s", evaluator.omega_rad_s()[0]},
                           {"to_rad_s", evaluator.omega_rad_s()[evaluator.omega_rad_s().size() - 1]}};
  out["algorithm"] = {{"global", to_string(spec.algorithm.global)}, {"local", to_string(spec.algorithm.local)},
                      {"max_evaluations", spec.algorithm.max_evaluations}, {"max_time_s", spec.algorithm.max_time_s},
                      {"seed", spec.algorithm.seed}, {"penalty", spec.algorithm.penalty},
                      {"discrete", "enumerated: every combination of choices optimised separately"},
                      {"discrete_combinations", r.combinations}};
  nlohmann::json vars = nlohmann::json::array();
  for (std::size_t i = 0; i < spec.variables.size(); ++i) {
    const auto& v = spec.variables[i];
    nlohmann::json e = {{"name", v.name}, {"unit", v.unit},
                        {"baseline", variable_value_json(v, r.baseline_point[i])},
                        {"optimised", variable_value_json(v, r.best_point[i])}};
    if (v.discrete) e["choices"] = v.choices;
    else e["bounds"] = {v.lower, v.upper};
    vars.push_back(e);
  }
  out["variables"] = vars;
  out["baseline"] = assessment_json(r.baseline, spec);
  out["optimised"] = assessment_json(r.best, spec);
  out["evaluations"] = r.evaluations;
  out["seconds"] = seconds;
  out["seconds_per_evaluation"] = r.seconds / std::max(1, r.evaluations);
  out["stages"] = r.stages;
  nlohmann::json hist = nlohmann::json::array();
  for (const auto& h : r.history)
    hist.push_back({{"evaluation", h.evaluation}, {"stage", h.stage}, {"objective", h.objective},
                    {"max_violation", h.max_violation},
                    {"best_feasible", std::isfinite(h.best_feasible) ? nlohmann::json(h.best_feasible) : nlohmann::json(nullptr)},
                    {"failed", h.failed}});
  out["history"] = hist;
  out["notes"] = r.notes;
  response::add_diagnostics(out, response::case_warnings(c));
  out["first_order_only"] = "objective and constraints from the wave-frequency response; slow drift and mean drift "
                            "are not in the optimisation (rerun `response` on the written design for them)";
  return out;
}

}  // namespace moorspec::optimise
