// Small mean wind loads move the Withnell Bay statics as the tangent stiffness predicts
// (finite-difference check of the loaded equilibrium), with the Isherwood estimate of the design.
#include <catch2/catch.hpp>

#include "moorspec/environment/coefficients.hpp"
#include "moorspec/environment/loads.hpp"
#include "moorspec/mooring/statics.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::environment;

namespace {
/// The loaded equilibrium against the tangent prediction K^-1 F at 4, 2, 1 m/s: the second-order
/// remainder of the statics (measured 2.3e-3, 5.7e-4, 1.4e-4 on 2026-12-25 as before: first order
/// in the load); 1 % not derived.
constexpr double kTangentPredictionRel = 0.01;
}  // namespace

TEST_CASE("small wind loads move the equilibrium by K^-1 F (tangent at the unloaded state)", "[environment][statics]") {
  Design d = load_design(test::source_path("designs/withnell-bay/design.json"));
  set_lengths_from_pretension(d);
  const BerthCondition base{1.3, 100.0, Vec6::Zero()};
  const Equilibrium e0 = solve_equilibrium(MooringModel(d, base));
  const Mat6 k = e0.mooring_stiffness + e0.hydrostatic_stiffness;
  const LoadingCondition loading = d.ship.at_loading(100.0);
  const CoefficientTable t = isherwood_wind(d.ship, loading);
  const ShipLoadGeometry s = load_geometry(d, loading, true);
  // A quartering wind onto the jetty (to starboard and astern: alpha 240 deg), at falling speeds:
  // the relative error of the linear prediction falls with the load (second-order remainder).
  double previous = 1e9;
  for (double speed : {4.0, 2.0, 1.0}) {
    const Vec6 f = coefficient_load(Medium::wind, t, s, speed, units::to_rad(240.0));
    BerthCondition c = base;
    c.external_force = f;
    const Equilibrium e1 = solve_equilibrium(MooringModel(d, c), StaticOptions{200, 1e-4, 1e-12}, &e0.state);
    const Vec6 du = e1.displacement - e0.displacement;
    const Vec6 predicted = k.fullPivLu().solve(f);
    const double err = (du - predicted).norm() / predicted.norm();
    INFO("wind " << speed << " m/s: load " << f.transpose() << "\n du " << du.transpose() << "\n K^-1 F "
                 << predicted.transpose());
    CHECK(err < kTangentPredictionRel);
    CHECK(err < previous);
    previous = err;
  }
}
