// Bound- and inequality-constrained minimisation with NLopt: an optional global stage (DIRECT-L,
// CRS2, ISRES) followed by an optional local refinement (COBYLA, BOBYQA, SLSQP), on variables
// normalised to [0, 1]. Deterministic for a seed (nlopt::srand before each stage), stops on an
// evaluation or wall-clock budget, and records every evaluation.
//
// Constraints g_i(x) <= 0. ISRES, COBYLA and SLSQP take them natively; DIRECT-L, CRS2 and BOBYQA
// (bounds only) minimise the exact L1 penalty f + rho sum max(0, g_i), which has the constrained
// minimum as its own when rho exceeds the largest Lagrange multiplier. Whatever the stage, the
// result is the best feasible evaluation seen (lowest f with max g <= 0), or, when none was
// feasible, the one with the smallest violation.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "moorspec/optimise/optimisation_spec.hpp"

namespace moorspec::optimise {

struct MinimisationProblem {
  std::vector<double> lower, upper, start;  ///< raw units; start inside the bounds
  int constraint_count = 0;
  /// f(x), filling g (size constraint_count). May throw ModelError: the point then counts as failed
  /// (f = failure_value, every g = failure_value).
  std::function<double(const std::vector<double>& x, std::vector<double>& g)> evaluate;
  /// Optional analytic gradient (SLSQP): df [n], dg [m][n]. Without it SLSQP uses central
  /// differences with relative step AlgorithmSpec::fd_step on the normalised variables.
  std::function<void(const std::vector<double>& x, std::vector<double>& df, std::vector<std::vector<double>>& dg)> gradient;
  double failure_value = 1e3;
};

struct EvaluationRecord {
  int evaluation = 0;     ///< 1-based
  std::string stage;      ///< "global:direct-l", "local:cobyla", "baseline", ...
  double objective = 0;
  double max_violation = 0;  ///< max(0, max g)
  double best_feasible = 0;  ///< best feasible objective so far (inf before the first)
  bool failed = false;
};

struct MinimisationResult {
  std::vector<double> x;
  double objective = 0;
  std::vector<double> constraints;
  bool feasible = false;
  int evaluations = 0;
  double seconds = 0;
  std::vector<EvaluationRecord> history;
  std::vector<std::string> stages;  ///< per stage: algorithm, evaluations, NLopt's return code
};

/// Runs the stages of `algorithm` within `max_evaluations` and `max_time_s`. `progress` (optional)
/// is called after every evaluation.
MinimisationResult minimise(const MinimisationProblem& problem, const AlgorithmSpec& algorithm, int max_evaluations,
                            double max_time_s, const std::function<void(const EvaluationRecord&)>& progress = {});

}  // namespace moorspec::optimise
