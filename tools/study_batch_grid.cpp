// Convergence of the batch fast path in its frequency grid (docs/batch.md): the measures of random
// cases (Withnell design, default hydro/) on grid variants against a fine reference grid; then the
// same for the step of the slow-drift grid (fast_drift.hpp: wave frequencies of the Newman sum and
// the force samples in mu), the wave-frequency grid held at its default.
// Usage: study_batch_grid [n_cases]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "moorspec/batch/session.hpp"
#include "source_dir.hpp"

using namespace moorspec;

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 200;
  const std::string root = moorspec::configured_source_dir();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> hs(0.2, 2.5), tp(11.0, 20.0), dir(150.0, 210.0), gam(1.0, 7.0);
  const char* spreads[3] = {"none", "cos2s:15:9", "two-direction:10"};
  std::vector<batch::SeaCase> cases(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    auto& c = cases[static_cast<std::size_t>(i)];
    c.row = i + 1;
    c.hs_m = hs(rng);
    c.tp_s = tp(rng);
    c.gamma = gam(rng);
    c.direction_deg = dir(rng);
    c.spreading = spreads[i % 3];
  }
  struct Variant { double step; int ppb; double each_side; };
  const Variant reference{0.00125, 24, 12.0};
  const Variant variants[] = {{0.005, 6, 6}, {0.01, 6, 6}, {0.01, 3, 6}, {0.01, 3, 4}, {0.02, 3, 4}, {0.0025, 12, 6}, {0.005, 12, 12}};
  auto run = [&](const Variant& v, std::size_t* nf, double drift_step = batch::BatchOptions{}.drift_step_rad_s) {
    batch::BatchJob job;
    job.options.drift_step_rad_s = drift_step;
    job.design_file = root + "/designs/withnell-bay/design.json";
    job.options.hydro = root + "/hydro";
    job.options.omega_step_rad_s = v.step;
    job.options.points_per_bandwidth = v.ppb;
    job.options.bandwidths_each_side = v.each_side;
    batch::BatchSession s(job, cases);
    *nf = static_cast<std::size_t>(s.runner().conditions().front()->headings.omega_rad_s.size());
    return s.run();
  };
  std::size_t nf_ref = 0;
  const auto ref = run(reference, &nf_ref);
  std::printf("reference: step %.5f rad/s, %d points per bandwidth, +-%.0f bandwidths: %zu frequencies\n", reference.step,
              reference.ppb, reference.each_side, nf_ref);
  std::printf("%8s %4s %5s %6s   max relative difference over %d cases: lines %%WLL, fenders, manifold x/y/z, roll/pitch/yaw\n",
              "step", "ppb", "side", "n_freq", n);
  struct Differences { double line = 0, fender = 0, motion = 0; std::size_t worst_case = 0; };
  auto differences = [&](const std::vector<batch::CaseOutcome>& out, const std::vector<batch::CaseOutcome>& ref) {
    double d_line = 0, d_fender = 0, d_motion = 0, d_case = 0;
    std::size_t worst_case = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (!out[i].ok || !ref[i].ok) continue;
      const auto& a = out[i].measures;
      const auto& b = ref[i].measures;
      for (std::size_t l = 0; l < a.line_utilisation_pct_wll.size(); ++l)
        d_line = std::max(d_line, std::abs(a.line_utilisation_pct_wll[l] / b.line_utilisation_pct_wll[l] - 1));
      for (std::size_t f = 0; f < a.fender_max_reaction_N.size(); ++f)
        if (b.fender_max_reaction_N[f] > 0) d_fender = std::max(d_fender, std::abs(a.fender_max_reaction_N[f] / b.fender_max_reaction_N[f] - 1));
      for (int k = 3; k < criteria::kMeasureCount; ++k)
        if (b.value[static_cast<std::size_t>(k)] > 0)
          d_motion = std::max(d_motion, std::abs(a.value[static_cast<std::size_t>(k)] / b.value[static_cast<std::size_t>(k)] - 1));
      if (std::max({d_line, d_fender, d_motion}) > d_case) {
        d_case = std::max({d_line, d_fender, d_motion});
        worst_case = i;
      }
    }
    return Differences{d_line, d_fender, d_motion, worst_case};
  };
  for (const auto& v : variants) {
    std::size_t nf = 0;
    const Differences d = differences(run(v, &nf), ref);
    std::printf("%8.4f %4d %5.0f %6zu   %.2e  %.2e  %.2e\n", v.step, v.ppb, v.each_side, nf, d.line, d.fender, d.motion);
  }
  // The slow-drift grid: its step against a fine one, the wave-frequency grid at the default.
  const Variant defaults{batch::BatchOptions{}.omega_step_rad_s, batch::BatchOptions{}.points_per_bandwidth,
                         batch::BatchOptions{}.bandwidths_each_side};
  const double drift_reference = 0.000625;
  std::size_t nf = 0;
  const auto drift_ref = run(defaults, &nf, drift_reference);
  std::printf("slow-drift grid, reference step %.6f rad/s (wave-frequency grid at its default, %zu frequencies)\n",
              drift_reference, nf);
  std::printf("%10s   max relative difference: lines %%WLL, fenders, manifold x/y/z, roll/pitch/yaw\n", "drift step");
  for (const double step : {0.00125, 0.0025, 0.005, 0.01, 0.02}) {
    const Differences d = differences(run(defaults, &nf, step), drift_ref);
    const batch::SeaCase& w = cases[d.worst_case];
    std::printf("%10.5f   %.2e  %.2e  %.2e   (worst: Hs %.2f m, Tp %.1f s, gamma %.1f, %.0f deg, %s)\n", step, d.line, d.fender,
                d.motion, w.hs_m, w.tp_s, w.gamma, w.direction_deg, w.spreading.c_str());
  }
  // Both grids at their defaults against both references (the residual a batch run carries).
  {
    batch::BatchJob job;
    job.design_file = root + "/designs/withnell-bay/design.json";
    job.options.hydro = root + "/hydro";
    job.options.omega_step_rad_s = reference.step;
    job.options.points_per_bandwidth = reference.ppb;
    job.options.bandwidths_each_side = reference.each_side;
    job.options.drift_step_rad_s = drift_reference;
    const auto both_ref = batch::BatchSession(job, cases).run();
    const Differences d = differences(run(defaults, &nf), both_ref);
    std::printf("defaults (step %.4f, %d per bandwidth, +-%.0f; drift step %.4f) against both references: %.2e  %.2e  %.2e\n",
                defaults.step, defaults.ppb, defaults.each_side, batch::BatchOptions{}.drift_step_rad_s, d.line, d.fender,
                d.motion);
  }
  return 0;
}
