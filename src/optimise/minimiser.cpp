// NLopt stages on normalised variables, the exact penalty for bound-only algorithms, evaluation
// memo (NLopt asks for f and g separately at the same point), budgets and history (minimiser.hpp).
#include "moorspec/optimise/minimiser.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace moorspec::optimise {

namespace {

using Clock = std::chrono::steady_clock;

struct Run {
  const MinimisationProblem* p = nullptr;
  const AlgorithmSpec* a = nullptr;
  std::size_t n = 0, m = 0;
  int budget = 0;
  double max_time_s = 0;
  Clock::time_point start;
  std::function<void(const EvaluationRecord&)> progress;
  MinimisationResult result;
  double best_f = std::numeric_limits<double>::infinity();       // feasible
  double best_violation = std::numeric_limits<double>::infinity();  // when none feasible
  std::vector<double> last_u, last_g;
  double last_f = 0;
  std::string stage;
  bool penalised = false;
  nlopt::opt* opt = nullptr;
  bool stopped = false;

  std::vector<double> to_raw(const double* u) const {
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = p->lower[i] + std::clamp(u[i], 0.0, 1.0) * (p->upper[i] - p->lower[i]);
    return x;
  }
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start).count(); }
  bool out_of_budget() const { return result.evaluations >= budget || elapsed() >= max_time_s; }

  // One evaluation at normalised u (memoised on the last point).
  void evaluate(const double* u) {
    if (!last_u.empty() && std::equal(last_u.begin(), last_u.end(), u)) return;
    last_u.assign(u, u + n);
    last_g.assign(m, 0.0);
    const std::vector<double> x = to_raw(u);
    bool failed = false;
    if (out_of_budget()) {  // NLopt may ask once more after force_stop: answer without counting
      last_f = p->failure_value;
      std::fill(last_g.begin(), last_g.end(), p->failure_value);
      if (opt) opt->force_stop();
      stopped = true;
      return;
    }
    try {
      last_f = p->evaluate(x, last_g);
      if (!std::isfinite(last_f)) throw ModelError("non-finite objective");
      for (double g : last_g)
        if (!std::isfinite(g)) throw ModelError("non-finite constraint");
    } catch (const ModelError&) {
      failed = true;
      last_f = p->failure_value;
      std::fill(last_g.begin(), last_g.end(), p->failure_value);
    }
    ++result.evaluations;
    double violation = 0;
    for (double g : last_g) violation = std::max(violation, g);
    if (!failed) {
      if (violation <= 0 && last_f < best_f) {
        best_f = last_f;
        best_violation = 0;
        result.x = x;
        result.objective = last_f;
        result.constraints = last_g;
        result.feasible = true;
      } else if (!result.feasible && violation < best_violation) {
        best_violation = violation;
        result.x = x;
        result.objective = last_f;
        result.constraints = last_g;
      }
    }
    EvaluationRecord r{result.evaluations, stage, last_f, violation, best_f, failed};
    result.history.push_back(r);
    if (progress) progress(r);
    if (out_of_budget() && opt) {
      opt->force_stop();
      stopped = true;
    }
  }

  double penalised_f() const {
    double f = last_f;
    if (penalised)
      for (double g : last_g) f += a->penalty * std::max(0.0, g);
    return f;
  }
};

double objective_cb(unsigned n, const double* u, double* grad, void* data) {
  Run& r = *static_cast<Run*>(data);
  r.evaluate(u);
  const double f = r.penalised_f();
  if (grad) {
    std::vector<double> uu(u, u + n);
    if (r.p->gradient) {
      std::vector<double> df(n);
      std::vector<std::vector<double>> dg(r.m, std::vector<double>(n));
      r.p->gradient(r.to_raw(u), df, dg);
      for (unsigned i = 0; i < n; ++i) grad[i] = df[i] * (r.p->upper[i] - r.p->lower[i]);
    } else {
      // Central differences on the normalised variables (one-sided at a bound).
      const std::vector<double> g0 = r.last_g;
      for (unsigned i = 0; i < n; ++i) {
        const double h = r.a->fd_step;
        std::vector<double> up = uu, dn = uu;
        up[i] = std::min(1.0, uu[i] + h);
        dn[i] = std::max(0.0, uu[i] - h);
        r.evaluate(up.data());
        const double fu = r.penalised_f();
        r.evaluate(dn.data());
        const double fd = r.penalised_f();
        grad[i] = (fu - fd) / (up[i] - dn[i]);
      }
      r.evaluate(u);  // restore the memo (no new evaluation if the budget is spent: memo holds u)
    }
  }
  return f;
}

void constraints_cb(unsigned m, double* result, unsigned n, const double* u, double* grad, void* data) {
  Run& r = *static_cast<Run*>(data);
  r.evaluate(u);
  for (unsigned i = 0; i < m; ++i) result[i] = r.last_g[i];
  if (grad) {
    if (r.p->gradient) {
      std::vector<double> df(n);
      std::vector<std::vector<double>> dg(m, std::vector<double>(n));
      r.p->gradient(r.to_raw(u), df, dg);
      for (unsigned i = 0; i < m; ++i)
        for (unsigned j = 0; j < n; ++j) grad[i * n + j] = dg[i][j] * (r.p->upper[j] - r.p->lower[j]);
    } else {
      std::vector<double> uu(u, u + n);
      for (unsigned j = 0; j < n; ++j) {
        const double h = r.a->fd_step;
        std::vector<double> up = uu, dn = uu;
        up[j] = std::min(1.0, uu[j] + h);
        dn[j] = std::max(0.0, uu[j] - h);
        r.evaluate(up.data());
        const std::vector<double> gu = r.last_g;
        r.evaluate(dn.data());
        const std::vector<double> gd = r.last_g;
        for (unsigned i = 0; i < m; ++i) grad[i * n + j] = (gu[i] - gd[i]) / (up[j] - dn[j]);
      }
      r.evaluate(u);
      for (unsigned i = 0; i < m; ++i) result[i] = r.last_g[i];
    }
  }
}

const char* result_name(nlopt::result c) {
  switch (c) {
    case nlopt::SUCCESS: return "success";
    case nlopt::STOPVAL_REACHED: return "stopval reached";
    case nlopt::FTOL_REACHED: return "ftol reached";
    case nlopt::XTOL_REACHED: return "xtol reached";
    case nlopt::MAXEVAL_REACHED: return "evaluation budget reached";
    case nlopt::MAXTIME_REACHED: return "time budget reached";
    case nlopt::FORCED_STOP: return "budget reached (forced stop)";
    case nlopt::ROUNDOFF_LIMITED: return "roundoff limited";
    default: return "failure";
  }
}

void run_stage(Run& r, nlopt::algorithm alg, const std::string& name, bool native_constraints, int evaluations,
               std::vector<double>& u, double initial_step) {
  if (evaluations <= 0 || r.out_of_budget()) return;
  nlopt::srand(r.a->seed);
  nlopt::opt opt(alg, static_cast<unsigned>(r.n));
  opt.set_lower_bounds(std::vector<double>(r.n, 0.0));
  opt.set_upper_bounds(std::vector<double>(r.n, 1.0));
  r.stage = name;
  r.penalised = !native_constraints && r.m > 0;
  opt.set_min_objective(objective_cb, &r);
  if (native_constraints && r.m > 0)
    opt.add_inequality_mconstraint(constraints_cb, &r, std::vector<double>(r.m, 1e-9));
  const int per_call = alg == nlopt::LD_SLSQP && !r.p->gradient ? 1 + 2 * static_cast<int>(r.n) : 1;
  opt.set_maxeval(std::max(1, evaluations / per_call));
  opt.set_maxtime(std::max(1e-3, r.max_time_s - r.elapsed()));
  if (name.rfind("local", 0) == 0) {
    opt.set_xtol_rel(r.a->xtol_rel);
    opt.set_ftol_rel(r.a->ftol_rel);
    if (initial_step > 0) opt.set_initial_step(std::vector<double>(r.n, initial_step));
  }
  if (alg == nlopt::GN_ISRES || alg == nlopt::GN_CRS2_LM) opt.set_population(0);
  r.opt = &opt;
  r.last_u.clear();
  const int before = r.result.evaluations;
  double f = 0;
  std::string code;
  try {
    code = result_name(opt.optimize(u, f));
  } catch (const nlopt::forced_stop&) {
    code = "budget reached (forced stop)";
  } catch (const nlopt::roundoff_limited&) {
    code = "roundoff limited";
  } catch (const std::exception& e) {
    code = std::string("stopped: ") + e.what();
  }
  r.opt = nullptr;
  r.result.stages.push_back(name + ": " + std::to_string(r.result.evaluations - before) + " evaluations, " + code);
}

}  // namespace

MinimisationResult minimise(const MinimisationProblem& p, const AlgorithmSpec& a, int max_evaluations, double max_time_s,
                            const std::function<void(const EvaluationRecord&)>& progress) {
  Run r;
  r.p = &p;
  r.a = &a;
  r.n = p.lower.size();
  r.m = static_cast<std::size_t>(p.constraint_count);
  r.budget = max_evaluations;
  r.max_time_s = max_time_s;
  r.start = Clock::now();
  r.progress = progress;
  if (r.n == 0 || p.upper.size() != r.n || p.start.size() != r.n) throw ModelError("minimise: bad problem dimensions");
  std::vector<double> u(r.n);
  for (std::size_t i = 0; i < r.n; ++i) {
    if (!(p.lower[i] < p.upper[i])) throw ModelError("minimise: lower bound not below upper bound");
    u[i] = std::clamp((p.start[i] - p.lower[i]) / (p.upper[i] - p.lower[i]), 0.0, 1.0);
  }
  // The start point is always evaluated first (the baseline in the history).
  r.stage = "start";
  r.evaluate(u.data());

  const bool has_local = a.local != LocalAlgorithm::none;
  const bool has_global = a.global != GlobalAlgorithm::none;
  const int remaining = max_evaluations - r.result.evaluations;
  const int global_evals = has_global ? (has_local ? static_cast<int>(std::lround(a.global_fraction * remaining)) : remaining) : 0;
  if (has_global) {
    std::vector<double> ug = u;
    switch (a.global) {
      case GlobalAlgorithm::direct_l: run_stage(r, nlopt::GN_DIRECT_L, "global:direct-l", false, global_evals, ug, 0); break;
      case GlobalAlgorithm::crs2: run_stage(r, nlopt::GN_CRS2_LM, "global:crs2", false, global_evals, ug, 0); break;
      case GlobalAlgorithm::isres: run_stage(r, nlopt::GN_ISRES, "global:isres", true, global_evals, ug, 0); break;
      case GlobalAlgorithm::none: break;
    }
  }
  if (has_local && !r.out_of_budget()) {
    // Start from the best point so far; a smaller initial step after a global stage.
    std::vector<double> ul(r.n);
    for (std::size_t i = 0; i < r.n; ++i)
      ul[i] = r.result.x.empty() ? u[i] : (r.result.x[i] - p.lower[i]) / (p.upper[i] - p.lower[i]);
    const double step = has_global ? 0.05 : 0.2;
    const int evals = max_evaluations - r.result.evaluations;
    switch (a.local) {
      case LocalAlgorithm::cobyla: run_stage(r, nlopt::LN_COBYLA, "local:cobyla", true, evals, ul, step); break;
      case LocalAlgorithm::bobyqa: run_stage(r, nlopt::LN_BOBYQA, "local:bobyqa", false, evals, ul, step); break;
      case LocalAlgorithm::slsqp: run_stage(r, nlopt::LD_SLSQP, "local:slsqp", true, evals, ul, 0); break;
      case LocalAlgorithm::none: break;
    }
  }
  r.result.seconds = r.elapsed();
  return r.result;
}

}  // namespace moorspec::optimise
