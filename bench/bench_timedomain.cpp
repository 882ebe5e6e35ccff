// Benchmark of the time-domain solver (docs/timedomain.md §6), Withnell Bay laden in the report's
// swell (Hs 0.3 m, Tp 14 s, 189 deg, cos-2s s 6.3, 9 headings):
//  1. simulated seconds per wall second of the non-linear model (lines, fenders, dolphins,
//     friction) and of the linearised one, and the frequency-domain vs time-domain cost of the
//     same statistics (a 3-hour record) measured in one simulate_case run;
//  2. the cost of the memory convolution: the same non-linear run with a 60 s kernel and with a
//     one-sample kernel (no memory), to decide whether a state-space fit would pay.
// Usage: bench_timedomain [DURATION_S (default 10800)]
#include <cstdio>
#include <ctime>
#include <cstdlib>

#include "moorspec/response/berth_case.hpp"
#include "moorspec/timedomain/simulation.hpp"
#include "source_dir.hpp"

using namespace moorspec;
using namespace moorspec::timedomain;

int main(int argc, char** argv) {
  const double duration = argc > 1 ? std::atof(argv[1]) : 10800.0;
  const std::string root = moorspec::configured_source_dir();
  response::CaseRequest request;
  request.design_path = root + "/designs/withnell-bay/design.json";
  request.hydro = root + "/hydro";
  request.water_level_m = 0.0;
  request.loading_pct = 100.0;
  request.require_database = true;
  const response::BerthCase bc = response::prepare_case(request);
  const auto sea = waves::sea_state_from_parameters(0.3, 14.0, 3.3, 189.0, "cos2s:6.3:9");
  struct Run {
    const char* name;
    bool linear;
    double memory_s;
  };
  for (const Run run : {Run{"non-linear, 60 s kernel", false, 60.0}, Run{"non-linear, 2-sample kernel", false, 0.1001},
                        Run{"linearised, 60 s kernel", true, 60.0}}) {
    SimulationOptions o;
    o.integration.duration_s = duration;
    o.integration.transient_s = 600;
    o.retardation.memory_s = run.memory_s;
    o.linear = run.linear;
    const std::clock_t c0 = std::clock();
    const SimulationResult r = simulate_case(bc.design, bc.condition, bc.database->database, sea, o);
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;  // FD + TD, this process
    const double simulated = duration + o.integration.transient_s;
    std::printf("%-34s simulated %7.0f s in %7.2f s wall: %7.1f simulated s per wall s; frequency domain %.3f s; "
                "TD/FD cost %.0f (wall); CPU of both %.2f s\n",
                run.name, simulated, r.time_domain_wall_s, simulated / r.time_domain_wall_s, r.frequency_domain_wall_s,
                r.time_domain_wall_s / r.frequency_domain_wall_s, cpu);
  }
  return 0;
}
