// Mooring design optimisation (issue 9): objective and constraints of a design point, and the
// run that enumerates the discrete choices and minimises over the continuous variables of each.
//
// Discrete variables (catalogue entries, line counts, fender types) are enumerated: every
// combination of choices gets its own continuous optimisation with an equal share of the
// evaluation budget, and the best feasible result over all combinations is kept. Nothing is
// relaxed and rounded, so every evaluated design is a buildable one.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "moorspec/response/berth_case.hpp"
#include "moorspec/optimise/minimiser.hpp"
#include "moorspec/optimise/optimisation_spec.hpp"
#include "moorspec/optimise/spectral_evaluator.hpp"

namespace moorspec::optimise {

/// One constraint at a design point: satisfied when value <= limit (g = value / limit - 1 <= 0,
/// except the natural-period margin: g = required margin - actual margin).
struct ConstraintValue {
  std::string name;       ///< e.g. "working load limit (dynamic)", "natural-period margin yaw"
  double value = 0, limit = 0;
  std::string unit;
  double g = 0;
  std::string governing;  ///< which line/fender/mode and sea state or static case
  std::string source;     ///< where the limit comes from
};

struct LineSummary {
  int id = 0;
  std::string group;
  double mean_t = 0;           ///< static tension at the berth condition
  double max_3h_t = 0;         ///< worst over sea states, expected 3-h maximum dynamic part
  double utilisation_pct_wll = 0;  ///< worst over sea states, (mean + max) / WLL
  double wll_t = 0;
};

struct DesignAssessment {
  bool ok = false;
  std::string failure;                 ///< why the statics or the spectral solve failed
  std::vector<double> term_values;     ///< raw objective terms (units of each quantity)
  double objective = 0;                ///< sum weight * term / baseline term
  std::vector<ConstraintValue> constraints;
  Vec6 natural_periods_s = Vec6::Zero();
  Vec6 damping_ratio = Vec6::Zero();
  double k66_N_m_rad = 0;
  std::vector<LineSummary> lines;
  double yaw_max_3h_deg = 0, manifold_surge_max_3h_m = 0, manifold_sway_max_3h_m = 0;  ///< worst over sea states
  std::pair<double, double> band_period_s{0, 0};  ///< energy band of the sea states [s]
  /// Per sea state, the passes of the equivalent linearisation (0 with the tangent) and whether
  /// every sea state's fixed point converged (MooringEvaluation::linearisation).
  std::vector<int> linearisation_iterations;
  bool linearisation_converged = true;
  Diagnostics warnings;  ///< the evaluation's (equivalent_linearisation_not_converged per sea state)
};

/// Evaluates design points of one optimisation (holds the design JSON, the spec and the
/// precomputed hydrodynamics).
class DesignAssessor {
 public:
  DesignAssessor(nlohmann::json design_json, std::string design_file, const OptimisationSpec& spec,
                 const SpectralEvaluator& evaluator);
  /// Objective terms are divided by these (the baseline's, set by the optimiser); 1 by default.
  void set_term_scales(std::vector<double> scales) { term_scales_ = std::move(scales); }
  DesignAssessment assess(const std::vector<double>& point) const;
  /// The design (line lengths from the pretensions) of a point; InputError/ModelError as load_design.
  Design design_at(const std::vector<double>& point) const;
  const OptimisationSpec& spec() const { return *spec_; }
  const nlohmann::json& design_json() const { return design_json_; }

 private:
  nlohmann::json design_json_;
  std::string design_file_;
  const OptimisationSpec* spec_;
  const SpectralEvaluator* evaluator_;
  std::vector<double> term_scales_;
  std::pair<double, double> band_rad_s_;  // energy band of the sea states (computed once)
};

struct OptimisationProgress {
  int evaluation = 0, budget = 0;
  int combination = 0, combinations = 0;
  double best_objective = 0;
  double seconds = 0;
  std::string stage;
};

struct OptimisationResult {
  std::vector<double> baseline_point, best_point;
  DesignAssessment baseline, best;
  bool feasible = false;
  int evaluations = 0;
  double seconds = 0;
  int combinations = 0;
  std::vector<EvaluationRecord> history;  ///< all combinations, evaluation numbers running on
  std::vector<std::string> stages;
  std::vector<std::string> notes;
  nlohmann::json best_design;             ///< the design file of the best point
  /// Evaluations whose equivalent linearisation did not converge in some sea state (also a note).
  int linearisation_not_converged = 0;
};

/// Runs the optimisation. Throws InputError when the discrete combinations exceed
/// algorithm.max_discrete_combinations, and when no evaluated design meets every constraint
/// (naming the constraint that stayed violated and by how much at the least-violating design).
OptimisationResult optimise_design(const DesignAssessor& assessor,
                                   const std::function<void(const OptimisationProgress&)>& progress = {});

/// `design` (a design file's JSON read from `from_file`) made fit to be written to `to_file`: a
/// relative "hydro" field, which the reader resolves against the design file's directory
/// (mooring/design.cpp), is rewritten relative to `to_file`'s directory, or made absolute when no
/// relative path leads there. Relative file names resolve against the working directory.
nlohmann::json rebase_design_paths(nlohmann::json design, const std::string& from_file, const std::string& to_file);

/// JSON of an assessment (units in the keys: t, deg, m, s).
nlohmann::json assessment_json(const DesignAssessment& a, const OptimisationSpec& spec);

/// The files an optimisation run names in its output.
struct OptimisationFiles {
  std::string design;            ///< the design file optimised
  std::string spec;              ///< the optimisation file
  std::string optimised_design;  ///< where the optimised design was written
};

/// The `optimise --json` object: files, case, sea states, frequency grid, algorithm, variables
/// (baseline and optimised), both assessments, history, notes and the case warnings; `seconds` is
/// the command's wall time [s].
nlohmann::json to_json(const OptimisationResult& r, const OptimisationSpec& spec, const response::BerthCase& c,
                       const SpectralEvaluator& evaluator, const OptimisationFiles& files, double seconds);

}  // namespace moorspec::optimise
