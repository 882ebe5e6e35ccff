// Panel-solver benchmark and long verification on the 246 m MSS tanker (2375 half-hull panels).
//
//   bench_panel_solver [depth_m|deep] [n_periods] [n_headings]
//     depth 16 (default), 20 or "deep"; the first n_periods of the 10 HAMS periods (default 10);
//     headings 0:10:180 deg (19, default) or the first n_headings of them.
// Prints per-frequency wall times, the peak resident memory and the comparison with HAMS
// (tanker246_shallow_hams_capytaine/hams_h16, hams_h20, hams_deep), Capytaine (16 m) and WAMIT
// (deep, mss_tanker_wamit_deep, including the omega -> 0 / inf rows): diagonal A and B, |X1|, |X2|,
// |X6| at 30/60/90/120/150 deg (and |X1|, |X3|, |X5| at 180 deg).
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <tuple>

#include "source_dir.hpp"
#include "moorspec/bem/gdf.hpp"
#include "moorspec/bem/green_deep_water.hpp"
#include "moorspec/bem/green_finite_depth.hpp"
#include "moorspec/bem/panel_solver.hpp"
#include "moorspec/bem/rankine_limits.hpp"

using namespace moorspec;
using namespace moorspec::bem;

namespace {
std::string data_dir() {
  if (const char* env = std::getenv("MOORSPEC_SHARED_DATA")) return env;
  return std::string(moorspec::configured_source_dir()) + "/../shared/data";
}
long key(double per) { return std::lround(per * 100); }
}  // namespace

struct Reference {
  std::string name;
  std::vector<double> periods;
  std::map<std::pair<long, int>, std::pair<double, double>> ab;  // (period, 10 I + J) -> (A, B)
  std::map<std::pair<long, int>, double> limit;                 // (PER = -1 or 0, 10 I + J) -> A
  std::map<std::tuple<long, long, int>, double> xmod;           // (period, beta deg, I) -> |X|
};

// WAMIT-format .1 (PER I J A [B]) and .3 (PER BETA I MOD PHA RE IM), nondimensional, ULEN = 1.
Reference read_reference(const std::string& name, const std::string& stem) {
  Reference ref;
  ref.name = name;
  std::ifstream in(stem + ".1");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    double per, a, b;
    int i, j;
    if (!(s >> per >> i >> j >> a)) continue;
    if (!(s >> b)) {
      ref.limit[{per < 0 ? -1 : 0, 10 * i + j}] = a;
      continue;
    }
    if (per > 0 && (ref.periods.empty() || key(ref.periods.back()) != key(per))) ref.periods.push_back(per);
    ref.ab[{key(per), 10 * i + j}] = {a, b};
  }
  std::ifstream in3(stem + ".3");
  while (std::getline(in3, line)) {
    std::istringstream s(line);
    double per, beta, mod, pha, re, im;
    int i;
    if (s >> per >> beta >> i >> mod >> pha >> re >> im) ref.xmod[{key(per), std::lround(beta), i}] = mod;
  }
  return ref;
}

int main(int argc, char** argv) {
  const std::string depth_arg = argc > 1 ? argv[1] : "16";
  const bool deep = depth_arg == "deep";
  const double depth = deep ? std::numeric_limits<double>::infinity() : std::stod(depth_arg);
  const int n_periods = argc > 2 ? std::stoi(argv[2]) : 10;
  const int n_headings = argc > 3 ? std::stoi(argv[3]) : 19;
  const std::string base = data_dir() + "/hydro/tanker246_shallow_hams_capytaine/";
  std::vector<Reference> refs;
  refs.push_back(read_reference("HAMS", base + (deep ? std::string("hams_deep") : "hams_h" + depth_arg) + "/Buoy"));
  if (deep) refs.push_back(read_reference("WAMIT", data_dir() + "/hydro/mss_tanker_wamit_deep/tanker"));
  if (depth_arg == "16") refs.push_back(read_reference("Capytaine", base + "capytaine_h16/tanker"));
  std::vector<double> periods = refs.front().periods;
  if (periods.empty()) {
    std::fprintf(stderr, "no reference periods for depth %s\n", depth_arg.c_str());
    return 1;
  }
  periods.resize(std::min<std::size_t>(periods.size(), n_periods));

  const auto t0 = std::chrono::steady_clock::now();
  const Mesh mesh = read_gdf(data_dir() + "/hydro/mss_tanker_wamit_deep/tanker.gdf");
  PanelSolverOptions options;
  for (int b = 0; b < n_headings; ++b) options.headings_rad.push_back(10.0 * b * units::deg);
  const PanelSolver solver(mesh, options);
  std::printf("tanker: %zu stored panels, symmetric %d, depth %s, %zu periods x %d headings\n", mesh.panels.size(),
              mesh.symmetric_y ? 1 : 0, depth_arg.c_str(), periods.size(), n_headings);

  const double rho = units::rho_seawater_kg_m3, g = units::gravity_m_s2;
  std::vector<double> worst_ab(refs.size(), 0.0), worst_x(refs.size(), 0.0);
  for (double per : periods) {
    const double omega = 2 * units::pi / per;
    const auto tg = std::chrono::steady_clock::now();
    std::unique_ptr<GreenFunction> green;
    if (deep)
      green = std::make_unique<DeepWaterGreenFunction>(omega);
    else
      green = std::make_unique<FiniteDepthGreenFunction>(omega, depth);
    const double t_green = std::chrono::duration<double>(std::chrono::steady_clock::now() - tg).count();
    const FrequencyResult r = solver.solve(*green);
    std::printf("T %6.2f s: green %.2f s, assembly %.2f s, LU+solve %.2f s, total %.2f s\n", per, t_green, r.assembly_s,
                r.factorization_s, r.total_s);
    for (int ij : {11, 22, 33, 44, 55, 66, 15, 24, 26}) {
      const int i = ij / 10 - 1, j = ij % 10 - 1;
      const double a = r.added_mass(i, j) / rho, b = r.damping(i, j) / (rho * omega);
      std::printf("   A%d %11.4e  B%d %11.4e ", ij, a, ij, b);
      for (std::size_t q = 0; q < refs.size(); ++q) {
        const auto it = refs[q].ab.find({key(per), ij});
        if (it == refs[q].ab.end()) continue;
        const auto [a_ref, b_ref] = it->second;
        const double ea = a / a_ref - 1, eb = b / b_ref - 1;
        if (i == j) worst_ab[q] = std::max({worst_ab[q], std::abs(ea), ij == 44 ? 0.0 : std::abs(eb)});
        std::printf(" | %s A %+6.2f %% B %+6.2f %%", refs[q].name.c_str(), 100 * ea, 100 * eb);
      }
      std::printf("\n");
    }
    for (int beta : {30, 60, 90, 120, 150, 180}) {
      const int ib = beta / 10;
      if (ib >= n_headings) continue;
      std::printf("   beta %3d:", beta);
      static const int head_modes[3] = {1, 3, 5}, oblique_modes[3] = {1, 2, 6};
      for (int i : beta == 180 ? head_modes : oblique_modes) {
        const double m = std::abs(r.excitation_diffraction[ib][i - 1]) / (rho * g);
        const double mh = std::abs(r.excitation_haskind[ib][i - 1]) / (rho * g);
        std::printf("  |X%d| %10.4e (Haskind %10.4e", i, m, mh);
        for (std::size_t q = 0; q < refs.size(); ++q) {
          const auto it = refs[q].xmod.find({key(per), beta, i});
          if (it == refs[q].xmod.end()) continue;
          const double e = m / it->second - 1;
          worst_x[q] = std::max(worst_x[q], std::abs(e));
          std::printf(", %s %+6.2f %%", refs[q].name.c_str(), 100 * e);
        }
        std::printf(")");
      }
      std::printf("\n");
    }
    std::fflush(stdout);
  }
  if (deep) {
    // Limit rows: omega -> 0 (rigid lid) and omega -> inf (phi = 0 on z = 0), WAMIT PER = -1, 0.
    for (const auto& [per_key, green] :
         {std::pair{-1L, RankineLimitGreenFunction::zero_frequency_deep()},
          std::pair{0L, RankineLimitGreenFunction::infinite_frequency_deep()}}) {
      const FrequencyResult r = solver.solve(green);
      std::printf("omega %s:", per_key < 0 ? "-> 0  " : "-> inf");
      for (int ij : {11, 22, 33, 44, 55, 66}) {
        const double a = r.added_mass(ij / 10 - 1, ij % 10 - 1) / rho;
        const auto it = refs[1].limit.find({per_key, ij});
        std::printf("  A%d %10.4e", ij, a);
        if (it != refs[1].limit.end()) std::printf(" (WAMIT %+6.2f %%)", 100 * (a / it->second - 1));
      }
      std::printf("\n");
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("wall time %.1f s for %zu periods x %d headings; peak RSS %.0f MB\n", wall, periods.size(), n_headings,
              usage.ru_maxrss / 1024.0);
  for (std::size_t q = 0; q < refs.size(); ++q)
    std::printf("worst relative difference to %s: diagonal A/B (B44 excluded) %.2f %%, |X| listed %.2f %%\n",
                refs[q].name.c_str(), 100 * worst_ab[q], 100 * worst_x[q]);
  return 0;
}
