// Benchmark: tangent assembly, CHOLMOD condensation and full non-linear equilibrium of the
// Withnell Bay berth (16 lines, 6 fenders, 12 dolphins: 30 degrees of freedom).
//   scripts/bench   or   build/bench_statics [repetitions]
#include <chrono>
#include <cstdlib>
#include <iostream>

#include "source_dir.hpp"
#include "moorspec/mooring/statics.hpp"

using namespace moorspec;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::atoi(argv[1]) : 200;
  Design design = load_design(std::string(moorspec::configured_source_dir()) + "/designs/withnell-bay/design.json");
  auto t0 = Clock::now();
  set_lengths_from_pretension(design);
  const double t_pre = std::chrono::duration<double>(Clock::now() - t0).count();
  const MooringModel model(design, BerthCondition{1.0, 30.0, Vec6::Zero()});
  const Equilibrium eq = solve_equilibrium(model);

  Eigen::SparseMatrix<double> K;
  t0 = Clock::now();
  for (int i = 0; i < reps; ++i) model.forces(eq.state, &K, true);
  const double t_assembly = std::chrono::duration<double>(Clock::now() - t0).count() / reps;

  t0 = Clock::now();
  Mat6 Kc;
  for (int i = 0; i < reps; ++i) Kc = condense_dolphins(K);
  const double t_condense = std::chrono::duration<double>(Clock::now() - t0).count() / reps;

  t0 = Clock::now();
  int iterations = 0;
  for (int i = 0; i < reps; ++i) iterations += solve_equilibrium(model).iterations;
  const double t_equilibrium = std::chrono::duration<double>(Clock::now() - t0).count() / reps;

  t0 = Clock::now();
  const auto rows = tide_study(design, {-1.89, -0.52, 0.0, 0.45, 1.78}, {0.0, 50.0, 100.0});
  const double t_tide = std::chrono::duration<double>(Clock::now() - t0).count();

  std::cout << "degrees of freedom          " << model.dof_count() << " (non-zeros in K: " << K.nonZeros() << ")\n"
            << "tangent assembly            " << t_assembly * 1e6 << " us\n"
            << "CHOLMOD condensation        " << t_condense * 1e6 << " us\n"
            << "non-linear equilibrium      " << t_equilibrium * 1e3 << " ms (" << double(iterations) / reps
            << " Newton iterations)\n"
            << "pretension inverse problem  " << t_pre * 1e3 << " ms\n"
            << "tide study, " << rows.size() << " cases       " << t_tide * 1e3 << " ms\n";
  return Kc.allFinite() ? 0 : 1;
}
