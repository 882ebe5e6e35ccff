// Benchmark of the optimisation's objective evaluation (issue 9): the precomputed hydrodynamics
// against the full response chain, on the Withnell Bay berth with the six design swell states of
// designs/withnell-bay/swell-seas.json and the optimisation file optimisation-swell.json.
//   build/bench_optimise [repetitions]
#include <chrono>
#include <cstdlib>
#include <iostream>

#include "moorspec/core/json_input.hpp"
#include "moorspec/mooring/line_law_table.hpp"
#include "moorspec/optimise/design_optimiser.hpp"
#include "moorspec/response/berth_case.hpp"
#include "source_dir.hpp"

using namespace moorspec;
using namespace moorspec::optimise;
using Clock = std::chrono::steady_clock;

namespace {
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::atoi(argv[1]) : 20;
  const std::string root = moorspec::configured_source_dir();
  const std::string design_file = root + "/designs/withnell-bay/design.json";
  const nlohmann::json design_json = parse_json_file(design_file);
  OptimisationSpec spec = read_optimisation_spec(root + "/designs/withnell-bay/optimisation-swell.json", design_json, design_file);
  spec.seas = read_design_sea_states_file(root + "/designs/withnell-bay/swell-seas.json");
  response::CaseRequest request;
  request.design_path = design_file;
  request.design_json = design_json;
  request.hydro = root + "/hydro";
  request.water_level_m = spec.berth.water_level_m;
  request.loading_pct = spec.berth.loading_pct;
  request.require_database = true;
  request.check_reach_at_converged_lengths_only = true;
  const response::BerthCase c = response::prepare_case(request);

  auto t0 = Clock::now();
  const SpectralEvaluator ev(c.design, c.condition, c.database->database, spec.seas);
  const double t_setup = seconds_since(t0);
  const DesignAssessor assessor(c.design_json, design_file, spec, ev);
  const std::vector<double> x = baseline_point(spec);

  const MooringEvaluation e = ev.evaluate(c.design);
  const Eigen::MatrixXd rows = response::quantity_rows(e.quantities);
  std::vector<statistics::SpectralMoments> m;
  t0 = Clock::now();
  for (int i = 0; i < reps; ++i) ev.solve_moments(e.equilibrium.mooring_stiffness, rows, m);
  const double t_solve = seconds_since(t0) / reps;
  // The rows evaluate() solves for with element-law maxima (the default): quantities + elements.
  const Eigen::MatrixXd all_rows = ev.evaluation_rows(e);
  t0 = Clock::now();
  for (int i = 0; i < reps; ++i) ev.solve_moments(e.equilibrium.mooring_stiffness, all_rows, m);
  const double t_solve_elements = seconds_since(t0) / reps;
  t0 = Clock::now();
  for (int i = 0; i < reps; ++i) (void)ev.natural_modes(e.equilibrium.mooring_stiffness);
  const double t_modes = seconds_since(t0) / reps;
  t0 = Clock::now();
  for (int i = 0; i < reps; ++i) (void)assessor.design_at(x);
  const double t_design = seconds_since(t0) / reps;
  t0 = Clock::now();
  for (int i = 0; i < reps; ++i) (void)assessor.assess(x);
  const double t_assess = seconds_since(t0) / reps;
  // The same with Gaussian-force maxima (no element rows, no element-law quadrature), same run.
  EvaluatorOptions gaussian;
  gaussian.linearisation.maxima = response::ElementMaxima::gaussian_force;
  const SpectralEvaluator ev_gaussian(c.design, c.condition, c.database->database, spec.seas, gaussian);
  const DesignAssessor assessor_gaussian(c.design_json, design_file, spec, ev_gaussian);
  t0 = Clock::now();
  for (int i = 0; i < reps; ++i) (void)assessor_gaussian.assess(x);
  const double t_assess_gaussian = seconds_since(t0) / reps;

  // The equivalent linearisation (element-law maxima), same run: the tangent pass for every sea
  // state, then per sea state the passes of its fixed point (statics + one sea state's solve).
  EvaluatorOptions equivalent;
  equivalent.linearisation.method = response::MooringLinearisation::equivalent;
  const SpectralEvaluator ev_equivalent(c.design, c.condition, c.database->database, spec.seas, equivalent);
  const DesignAssessor assessor_equivalent(c.design_json, design_file, spec, ev_equivalent);
  const DesignAssessment a_equivalent = assessor_equivalent.assess(x);
  int passes = 0;
  for (int n : a_equivalent.linearisation_iterations) passes += n;
  t0 = Clock::now();
  for (int i = 0; i < reps; ++i) (void)assessor_equivalent.assess(x);
  const double t_assess_equivalent = seconds_since(t0) / reps;
  // The same with a Newton solve per quadrature node instead of the tabulated line laws (what the
  // equivalent path did before issue 9), and what tabulating one candidate's lines costs (the
  // evaluator does it once per evaluate(), each candidate having its own lines).
  EvaluatorOptions equivalent_newton = equivalent;
  equivalent_newton.linearisation.tabulated_line_laws = false;
  const SpectralEvaluator ev_equivalent_newton(c.design, c.condition, c.database->database, spec.seas, equivalent_newton);
  const DesignAssessor assessor_equivalent_newton(c.design_json, design_file, spec, ev_equivalent_newton);
  t0 = Clock::now();
  for (int i = 0; i < reps; ++i) (void)assessor_equivalent_newton.assess(x);
  const double t_assess_equivalent_newton = seconds_since(t0) / reps;
  std::size_t table_nodes = 0;
  t0 = Clock::now();
  for (int i = 0; i < reps; ++i)
    for (const MooringLine& line : c.design.lines) table_nodes += LineLawTable(line).size();
  const double t_tables = seconds_since(t0) / reps;
  table_nodes /= static_cast<std::size_t>(reps);
  // One sea state's solve (what each pass after the first costs besides the statics).
  t0 = Clock::now();
  for (int i = 0; i < reps; ++i) ev.solve_sea_moments(e.equilibrium.mooring_stiffness, all_rows, 0, m);
  const double t_solve_sea = seconds_since(t0) / reps;

  // The same statistics from the full chain: one response::analyse per sea state (WF only).
  response::ResponseOptions o;
  o.low_frequency = false;
  o.mean_drift_in_statics = false;
  t0 = Clock::now();
  for (int i = 0; i < reps; ++i)
    for (const auto& s : spec.seas) (void)response::analyse(c.design, c.condition, c.database->database, s.sea, o);
  const double t_analyse = seconds_since(t0) / reps;

  std::cout << "Withnell Bay, " << spec.seas.size() << " sea states, " << ev.omega_rad_s().size() << " frequencies, "
            << e.quantities.size() << " quantities (" << reps << " repetitions)\n"
            << "  set-up (M+A, B, X, sea-state weights once):      " << t_setup * 1e3 << " ms\n"
            << "  hot path: LU per frequency with new K + moments:  " << t_solve * 1e3 << " ms\n"
            << "  the same with the " << all_rows.rows() - rows.rows() << " element rows:           " << t_solve_elements * 1e3 << " ms\n"
            << "  natural periods (fixed point on A(w)):            " << t_modes * 1e3 << " ms\n"
            << "  design file -> Design + pretension lengths:       " << t_design * 1e3 << " ms\n"
            << "  one objective evaluation (all of it + tide study): " << t_assess * 1e3 << " ms (element-law maxima)\n"
            << "  the same with Gaussian-force maxima:               " << t_assess_gaussian * 1e3 << " ms\n"
            << "  the same with the equivalent linearisation:        " << t_assess_equivalent * 1e3 << " ms (element-law maxima, "
            << passes << " passes over the " << spec.seas.size() << " sea states)\n"
            << "  the same with a Newton solve per quadrature node:  " << t_assess_equivalent_newton * 1e3
            << " ms (the line laws not tabulated)\n"
            << "  tabulating the " << c.design.lines.size() << " line laws (" << table_nodes << " nodes):      "
            << t_tables * 1e3 << " ms\n"
            << "  one sea state's solve (a pass after the first):    " << t_solve_sea * 1e3 << " ms\n"
            << "  response::analyse per sea state x " << spec.seas.size() << " (for comparison): " << t_analyse * 1e3 << " ms\n";
  return 0;
}
