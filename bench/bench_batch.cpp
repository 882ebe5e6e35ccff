// Benchmark of the batch fast path (issue 12, docs/batch.md): the whole per-case pipeline
// (sea state from Hs, Tp, gamma, direction, spreading; spectra; moments; eq. 6.3-6.5 statistics;
// measures; criteria) on the Withnell design and the default hydro/ database.
// Usage: bench_batch [n_cases] [threads]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <thread>

#include "moorspec/batch/session.hpp"
#include "source_dir.hpp"

using namespace moorspec;
using Clock = std::chrono::steady_clock;

static double cpu_seconds(clockid_t id) {
  timespec t{};
  clock_gettime(id, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

static double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 100000;
  const int threads = argc > 2 ? std::atoi(argv[2]) : 2;
  const std::string root = moorspec::configured_source_dir();
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> hs(0.2, 2.5), tp(11.0, 20.0), dir(150.0, 210.0), gam(1.0, 5.0);
  const char* spreads[3] = {"none", "cos2s:15:9", "two-direction:10"};
  const double levels[2] = {0.0, 1.0};
  std::vector<batch::SeaCase> cases(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    auto& c = cases[static_cast<std::size_t>(i)];
    c.row = i + 1;
    c.id = std::to_string(i + 1);
    c.hs_m = hs(rng);
    c.tp_s = tp(rng);
    c.gamma = gam(rng);
    c.direction_deg = dir(rng);
    c.spreading = spreads[i % 3];
    c.water_level_m = levels[i % 2];
  }
  batch::BatchJob job;
  job.design_file = root + "/designs/withnell-bay/design.json";
  job.criteria_file = root + "/designs/withnell-bay/criteria.json";
  job.options.hydro = root + "/hydro";
  job.options.threads = 1;
  auto t0 = Clock::now();
  batch::BatchSession serial(job, cases);
  const double t_setup = seconds_since(t0);
  std::size_t nq = serial.runner().conditions().front()->quantities.size();
  std::size_t nf = static_cast<std::size_t>(serial.runner().conditions().front()->headings.omega_rad_s.size());
  std::size_t nh = serial.runner().conditions().front()->headings.heading_count();
  std::printf("batch fast path: %d cases, %zu conditions, %zu frequencies x %zu headings x %zu quantities\n", n,
              serial.runner().conditions().size(), nf, nh, nq);
  std::printf("  set-up (design, database, statics, transfer products per condition, gamma/spreading tables): %.3f s\n", t_setup);
  // One core: a 20 000-case subset (enough for a stable per-case figure).
  const int n1 = std::min(n, 20000);
  std::vector<batch::SeaCase> sub(cases.begin(), cases.begin() + n1);
  batch::CaseWorkspace ws;
  std::size_t ok = 0;
  t0 = Clock::now();
  double c0 = cpu_seconds(CLOCK_THREAD_CPUTIME_ID);
  for (const auto& c : sub) ok += serial.runner().run_case(c, ws).ok;
  const double t1 = seconds_since(t0), c1 = cpu_seconds(CLOCK_THREAD_CPUTIME_ID) - c0;
  std::printf("  1 thread (element-law maxima by the Gumbel rule, the default):  %d cases, wall %.3f s = %.4f ms per sea state, thread CPU %.4f ms per sea state (%zu ok)\n", n1,
              t1, 1e3 * t1 / n1, 1e3 * c1 / n1, ok);
  // Variants on the same subset, same run: a session of their own, the per-case time on this thread.
  auto time_variant = [&](const batch::BatchJob& variant, const char* label) {
    batch::BatchSession session(variant, sub);
    std::size_t ok_variant = 0;
    const auto tv = Clock::now();
    const double cv0 = cpu_seconds(CLOCK_THREAD_CPUTIME_ID);
    for (const auto& c : sub) ok_variant += session.runner().run_case(c, ws).ok;
    const double tv1 = seconds_since(tv), cv1 = cpu_seconds(CLOCK_THREAD_CPUTIME_ID) - cv0;
    std::printf("  1 thread, %s: wall %.4f ms, thread CPU %.4f ms per sea state (%zu ok)\n", label, 1e3 * tv1 / n1,
                1e3 * cv1 / n1, ok_variant);
  };
  batch::BatchJob composite_job = job;  // the element-law integrals by response's composite rule
  composite_job.options.element_maxima_quadrature = response::MaximaQuadrature::composite_legendre;
  time_variant(composite_job, "element-law maxima by the composite rule of `response`");
  batch::BatchJob wave_job = job;  // without the slow drift (the fast path before fast_drift.hpp)
  wave_job.options.slow_drift = false;
  time_variant(wave_job, "no slow drift (--no-drift)");
  // Gaussian-force maxima: no element rows, no element-law quadrature (the fast path before it
  // followed response).
  batch::BatchJob gaussian_job = job;
  gaussian_job.options.response.linearisation.maxima = response::ElementMaxima::gaussian_force;
  time_variant(gaussian_job, "Gaussian-force maxima (--maxima gaussian-force)");
  job.options.threads = threads;
  batch::BatchSession parallel(job, cases);
  t0 = Clock::now();
  c0 = cpu_seconds(CLOCK_PROCESS_CPUTIME_ID);
  const auto out = parallel.run();
  const double t2 = seconds_since(t0), c2 = cpu_seconds(CLOCK_PROCESS_CPUTIME_ID) - c0;
  ok = 0;
  for (const auto& o : out) ok += o.ok;
  std::printf("  %d threads: %d cases, wall %.3f s (%.4f ms per sea state), process CPU %.3f s (%zu ok)\n", threads, n, t2,
              1e3 * t2 / n, c2, ok);
  double load[1] = {0};
  if (getloadavg(load, 1) == 1) std::printf("  machine load average (1 min) at the end: %.1f on %u cores\n", load[0], std::thread::hardware_concurrency());
  return 0;
}
