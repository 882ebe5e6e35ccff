// Timing of the free-surface Green functions' regular_part() over a realistic pair spread:
// R in [0, 300] m (uniform in the ship plane, so mostly far pairs, as in the panel solver),
// z, zeta in [-11, 0] m, h = 16 m, periods 8-30 s; plus the per-frequency table build time.
// Run: cmake --build build-green --target bench_green && ./build-green/bench_green
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "moorspec/bem/green_deep_water.hpp"
#include "moorspec/bem/green_finite_depth.hpp"

using namespace moorspec;
using namespace moorspec::bem;

namespace {

struct Pair {
  Vec3 x, xi;
};

std::vector<Pair> make_pairs(int n, unsigned seed) {
  std::mt19937 rng(seed);
  // Hull-like spread: x within a 260 m ship and its 300 m surroundings, |y| < 25 m, drafts to 11 m.
  std::uniform_real_distribution<double> ux(-150.0, 150.0), uy(-25.0, 25.0), uz(-11.0, 0.0);
  std::vector<Pair> p(n);
  for (auto& q : p) {
    q.x = Vec3(ux(rng), uy(rng), uz(rng));
    q.xi = Vec3(ux(rng), uy(rng), uz(rng));
  }
  return p;
}

double time_calls(const GreenFunction& g, const std::vector<Pair>& pairs, double& checksum) {
  Complex v;
  Vec3c grad;
  const auto t0 = std::chrono::steady_clock::now();
  for (const Pair& q : pairs) {
    g.regular_part(q.x, q.xi, v, grad);
    checksum += v.real() + grad.z().imag();
  }
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / pairs.size();
}

}  // namespace

int main(int argc, char** argv) {
  FiniteDepthGreenOptions options;
  if (argc > 1) options.table_points_per_length = std::atoi(argv[1]);
  std::printf("table_points_per_length %d\n", options.table_points_per_length);
  const int n = 1000000;
  const auto pairs = make_pairs(n, 42);
  // Near-field share: pairs closer than h horizontally use the tabulated integral.
  int near = 0;
  for (const Pair& q : pairs) near += (q.x - q.xi).head<2>().norm() < 16.0;
  std::printf("pairs %d, R < h: %.1f %%\n", n, 100.0 * near / n);
  double checksum = 0.0;
  for (double period : {8.0, 12.0, 16.0, 22.0, 30.0}) {
    const double omega = 2.0 * units::pi / period;
    const auto t0 = std::chrono::steady_clock::now();
    const FiniteDepthGreenFunction fd(omega, 16.0, options);
    const auto t1 = std::chrono::steady_clock::now();
    const double ns = time_calls(fd, pairs, checksum);
    std::printf("finite depth h 16 m, T %5.1f s (kh %.3f): build %6.1f ms, regular_part %6.1f ns/call\n", period,
                fd.wavenumber_rad_m() * 16.0, std::chrono::duration<double, std::milli>(t1 - t0).count(), ns);
  }
  for (double period : {8.0, 16.0}) {
    const DeepWaterGreenFunction dw(2.0 * units::pi / period);
    const double ns = time_calls(dw, pairs, checksum);
    std::printf("deep water, T %5.1f s: regular_part %6.1f ns/call\n", period, ns);
  }
  std::printf("(checksum %g)\n", checksum);
  return 0;
}
