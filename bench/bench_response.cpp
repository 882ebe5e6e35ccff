// Benchmark of the spectral response solver (docs/response.md §8):
//  1. one sea state: 200 frequencies x 36 headings x 16 lines (Withnell design, tanker database);
//  2. a scatter table of 10,000 sea states reusing the per-frequency transfer functions.
// Usage: bench_response [n_sea_states]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "source_dir.hpp"
#include "moorspec/response/response.hpp"
#include "moorspec/hydro/wamit.hpp"

using namespace moorspec;
using namespace moorspec::response;
using Clock = std::chrono::steady_clock;

static double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

int main(int argc, char** argv) {
  const int n_batch = argc > 1 ? std::atoi(argv[1]) : 10000;
  const std::string root = moorspec::configured_source_dir();
  Design design = load_design(root + "/designs/withnell-bay/design.json");
  set_lengths_from_pretension(design);
  const HydroDatabase db = wamit::read_database(root + "/../shared/data/wamit/mss-tanker/tanker");
  BerthCondition c;
  const Equilibrium eq = solve_equilibrium(MooringModel(design, c));
  const MotionSystem sys = make_motion_system(design, eq, db);
  const auto qs = standard_quantities(design, eq, {manifold_point(design, eq.loading)});
  const Eigen::MatrixXd rows = quantity_rows(qs);
  const Eigen::VectorXd w = Eigen::VectorXd::LinSpaced(200, 0.2, 2.5);

  // 1. Transfer functions: 200 LUs, 36 right-hand sides each.
  auto t0 = Clock::now();
  const int reps = 20;
  TransferTable table;
  for (int r = 0; r < reps; ++r) table = compute_transfer(db, sys, w, rows);
  const double t_transfer = seconds_since(t0) / reps;
  const auto sea1 = waves::sea_state_from_parameters(0.3, 14.0, 5.0, 189.0, "cos2s:20:15");
  SpectrumWorkspace ws;
  t0 = Clock::now();
  for (int r = 0; r < reps; ++r) response_spectra(table, sea1, ws);
  const double t_spectra = seconds_since(t0) / reps;
  const double table_bytes = static_cast<double>(table.output.size() * sizeof(Complex) + table.motion.size() * sizeof(Vec6c));
  std::printf("single sea state: %d frequencies x %zu headings x %zu quantities (%zu lines), %zu components\n",
              static_cast<int>(w.size()), table.heading_count(), qs.size(), eq.lines.size(), sea1.components.size());
  std::printf("  transfer functions (one LU per frequency): %.3f ms\n", 1e3 * t_transfer);
  std::printf("  response spectra:                           %.3f ms\n", 1e3 * t_spectra);
  std::printf("  transfer table memory:                      %.2f MB\n", table_bytes / 1e6);

  // 2. Batch: sea states built first (JONSWAP normalisation is set-up, timed apart).
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> hs(0.1, 2.0), tp(5.0, 18.0), dir(150.0, 210.0), gam(1.0, 5.0);
  t0 = Clock::now();
  std::vector<waves::DirectionalSeaState> seas;
  seas.reserve(n_batch);
  for (int i = 0; i < n_batch; ++i)
    seas.push_back(waves::sea_state_from_parameters(hs(rng), tp(rng), gam(rng), dir(rng), i % 2 ? "cos2s:15:9" : "two-direction:10"));
  const double t_build = seconds_since(t0);
  double checksum = 0;
  std::size_t components = 0;
  t0 = Clock::now();
  for (const auto& sea : seas) {
    response_spectra(table, sea, ws);
    components += sea.components.size();
    for (Eigen::Index q = 0; q < rows.rows(); ++q) checksum += row_moments(w, ws.spectra, q).m0;
  }
  const double t_batch_spectra = seconds_since(t0);
  StatisticsOptions so;
  t0 = Clock::now();
  for (const auto& sea : seas) {
    response_spectra(table, sea, ws);
    for (Eigen::Index q = 0; q < rows.rows(); ++q) {
      const auto st = quantity_statistics(row_moments(w, ws.spectra, q), qs[q].mean, so);
      checksum += st.max_duration;
    }
  }
  const double t_batch_stats = seconds_since(t0);
  const double ws_bytes = static_cast<double>((ws.density.size() + ws.spectra.size()) * sizeof(double));
  std::printf("batch of %d sea states (mean %.1f components), reusing the transfer table:\n", n_batch,
              static_cast<double>(components) / n_batch);
  std::printf("  sea-state construction (set-up):            %.3f ms per sea state\n", 1e3 * t_build / n_batch);
  std::printf("  spectra + moments:                          %.3f ms per sea state\n", 1e3 * t_batch_spectra / n_batch);
  std::printf("  spectra + moments + eq. 6.3-6.5 statistics: %.3f ms per sea state\n", 1e3 * t_batch_stats / n_batch);
  std::printf("  workspace memory:                           %.1f kB (reused, no allocation per sea state)\n", ws_bytes / 1e3);
  std::printf("  checksum %.6e\n", checksum);
  return 0;
}
