// The batch's tabulated JONSWAP scale and spreading equal the library's sea state.
#include <catch2/catch.hpp>

#include <random>

#include "moorspec/batch/fast_sea_state.hpp"
#include "moorspec/waves/sea_state.hpp"
#include "moorspec/waves/spectrum.hpp"

using namespace moorspec;

namespace {
// fast_sea_state.hpp: cubic Lagrange on nodes 0.05 apart in gamma, relative error < 1e-7 (its
// stated bound); measured 3.2e-8 (-s on 2026-12-18).
constexpr double kAlphaTableRelTol = 1e-7;
// The same JONSWAP formula and spreading weights evaluated twice: round-off only (measured 0).
// No derivation of 1e-12. The 1e-300 margin only lets underflowed zero densities compare equal.
constexpr double kSameFormulaRoundOffRelTol = 1e-12;
constexpr double kUnderflowMargin = 1e-300;
}  // namespace

TEST_CASE("alpha(gamma) from the table equals the numerically normalised JONSWAP (relative < 1e-7)") {
  batch::JonswapScaleTable table;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> g(1.0, 20.0);
  double worst = 0;
  for (int i = 0; i < 40; ++i) {
    const double gamma = i == 0 ? 20.0 : (i == 1 ? 1.001 : g(rng));
    const double exact = waves::JonswapSpectrum({1.0, 10.0, gamma, 0.07, 0.09}).normalisation();
    worst = std::max(worst, std::abs(table.alpha(gamma) / exact - 1));
  }
  CHECK(worst < kAlphaTableRelTol);
  CHECK(table.alpha(1.0) == 1.0);
  CHECK_THROWS_AS(table.alpha(0.9), ModelError);
}

TEST_CASE("the batch JONSWAP density equals waves::JonswapSpectrum") {
  batch::JonswapScaleTable table;
  const waves::JonswapSpectrum s({1.7, 12.5, 3.3, 0.07, 0.09});
  for (double w = 0.1; w < 2.5; w += 0.037) {
    const double exact = s.density_m2s_rad(w);
    const double fast = batch::jonswap_density(w, 1.7, 12.5, 3.3, s.normalisation());
    CHECK(fast == Approx(exact).epsilon(kSameFormulaRoundOffRelTol).margin(kUnderflowMargin));
  }
}

TEST_CASE("spreading offsets about 0 reproduce the sea state's components at any mean direction") {
  batch::SpreadingTable table;
  for (const char* text : {"none", "cos2s:15:9", "two-direction:10", "wrapped-normal:20:7"}) {
    const auto sea = waves::sea_state_from_parameters(1.0, 12.0, 3.3, 197.0, text);
    const auto& off = table.offsets(text);
    REQUIRE(off.size() == sea.components.size());
    for (std::size_t k = 0; k < off.size(); ++k) {
      const double heading_rad = units::to_rad(197.0) + off[k].heading_rad;
      CHECK(heading_rad == Approx(sea.components[k].heading_rad).epsilon(kSameFormulaRoundOffRelTol));
      CHECK(off[k].weight == Approx(sea.components[k].weight).epsilon(kSameFormulaRoundOffRelTol));
    }
  }
  CHECK_THROWS(table.offsets("cos2s:-1"));
}
