// Equivalent (Gaussian) linearisation of the lines and fenders in the frequency domain (issue 15;
// Roberts & Spanos 1990, ch. 5): the fixed point is reached and is self-consistent (the element
// stds it was linearised with are the response's), it tends to the tangent linearisation in small
// seas, it softens the fenders by their contact probability in large ones, and an iteration cap
// that is too small is a named Diagnostic.
#include <catch2/catch.hpp>

#include <cmath>

#include "moorspec/hydro/wamit.hpp"
#include "moorspec/response/response.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::response;

namespace {

// Tolerances, each with where it comes from (measured: build/test_equivalent_linearisation -s,
// 2026-12-25).
/// Force std against k_eq times the deflection std it was linearised with: the fixed point stops
/// at a change below relative_tolerance 0.5 % S + 1e-4 m (LinearisationOptions), so k_eq lags the
/// final std by up to that; measured 0.37 %; 2 % is four stopping steps, not derived.
constexpr double kFixedPointSelfConsistencyRel = 0.02;
/// The contact-probability bounds of k_eq, with a 0.1 % margin for the Gaussian quadrature of
/// E[k(x)] (not derived; measured: k_eq at least 1.32 times the lower bound, at most 0.60 times the
/// upper, so the margin does not bind).
constexpr double kContactBoundLowerFactor = 0.999;
constexpr double kContactBoundUpperFactor = 1.001;
/// Hs 0.05 m: the equivalent linearisation tends to the tangent one; what is left is the
/// curvature of the laws over the small element stds (measured std 0.14 %, mean 0.062 %). 2 % and
/// 1 % not derived.
constexpr double kSmallSeaTangentStdRel = 0.02;
constexpr double kSmallSeaTangentMeanRel = 0.01;

struct Case {
  Design design;
  HydroDatabase db;
  BerthCondition condition;
};

const Case& laden() {
  static const Case c = [] {
    Case k{load_design(test::source_path("designs/withnell-bay/design.json")), {}, {}};
    set_lengths_from_pretension(k.design);
    k.db = wamit::read_database(test::source_path("hydro/nw-laden-t10.95-h16.5"));
    k.condition.loading_pct = 100.0;
    return k;
  }();
  return c;
}

ResponseResult run(double hs, MooringLinearisation method, int max_iterations = 40) {
  ResponseOptions o;
  o.linearisation.method = method;
  o.linearisation.max_iterations = max_iterations;
  return analyse(laden().design, laden().condition, laden().db,
                 waves::sea_state_from_parameters(hs, 14.0, 3.3, 189.0, "cos2s:6.3:9"), o);
}

double normal_cdf(double a) { return 0.5 * std::erfc(-a / std::sqrt(2.0)); }

}  // namespace

TEST_CASE("equivalent linearisation: converges to a self-consistent fixed point", "[response][linearisation]") {
  const ResponseResult tan = run(1.0, MooringLinearisation::tangent);
  const ResponseResult eq = run(1.0, MooringLinearisation::equivalent);
  CHECK(tan.linearisation.iterations == 0);
  REQUIRE(eq.linearisation.converged);
  CHECK(eq.linearisation.iterations >= 2);
  CHECK(eq.linearisation.last_change <= 1.0);
  CHECK_FALSE(has_code(eq.warnings, "equivalent_linearisation_not_converged"));
  const std::size_t nl = eq.equilibrium.lines.size(), nf = eq.equilibrium.fenders.size();
  REQUIRE(eq.linearisation.line_distance_std_m.size() == nl);
  REQUIRE(eq.linearisation.fender_deflection_std_m.size() == nf);
  int softened = 0;
  for (std::size_t k = 0; k < nf; ++k) {
    const FenderState& f = eq.equilibrium.fenders[k];
    const double s = eq.linearisation.fender_deflection_std_m[k];
    INFO("fender " << f.id << " mean deflection " << f.deflection_m << " m, std " << s << " m, k_eq " << f.stiffness_N_m
                   << " N/m, tangent " << eq.linearisation.fender_tangent_stiffness_N_m[k]);
    CHECK(s > 0);
    // The reported fender force quantity is the equivalent one: E[R] and the k_eq row.
    for (const auto& q : eq.quantities)
      if (q.quantity.kind == QuantityKind::fender && q.quantity.index == static_cast<int>(k)) {
        CHECK(q.quantity.mean == Approx(f.force_N));
        // Self-consistency: the force std is k_eq times the deflection std it was linearised with.
        CHECK(q.combined.std == Approx(std::abs(f.stiffness_N_m) * s).epsilon(kFixedPointSelfConsistencyRel));
      }
    // The contact probability bounds the softening: the fender curve stiffens with deflection
    // (convex), so k_eq >= k(0+) P(contact) and <= k(mean + 8 std) P(contact).
    const double p = normal_cdf(f.deflection_m / s);
    const MonotoneCurve& curve = laden().design.jetty.fenders[k].type->reaction_of_deflection;
    const double units = laden().design.jetty.fenders[k].units;
    CHECK(f.stiffness_N_m >= kContactBoundLowerFactor * units * curve.slope(0.0) * p);
    CHECK(f.stiffness_N_m <= kContactBoundUpperFactor * units * curve.slope(f.deflection_m + 8 * s) * p);
    if (f.stiffness_N_m < 0.9 * eq.linearisation.fender_tangent_stiffness_N_m[k]) ++softened;
  }
  CHECK(softened >= 1);  // at Hs 1 m the fenders are open in most cycles (docs/linearisation.md)
}

TEST_CASE("equivalent linearisation: the tangent limit in a small sea, a named warning when capped",
          "[response][linearisation]") {
  const ResponseResult tan = run(0.05, MooringLinearisation::tangent);
  const ResponseResult eq = run(0.05, MooringLinearisation::equivalent);
  REQUIRE(eq.linearisation.converged);
  REQUIRE(tan.quantities.size() == eq.quantities.size());
  for (std::size_t q = 0; q < tan.quantities.size(); ++q) {
    if (tan.quantities[q].quantity.kind != QuantityKind::line) continue;
    INFO(tan.quantities[q].quantity.name);
    CHECK(eq.quantities[q].combined.std == Approx(tan.quantities[q].combined.std).epsilon(kSmallSeaTangentStdRel));
    CHECK(eq.quantities[q].quantity.mean == Approx(tan.quantities[q].quantity.mean).epsilon(kSmallSeaTangentMeanRel));
  }
  const ResponseResult capped = run(1.0, MooringLinearisation::equivalent, 1);
  CHECK_FALSE(capped.linearisation.converged);
  CHECK(has_code(capped.warnings, "equivalent_linearisation_not_converged"));
}

TEST_CASE("linearisation options are checked", "[response][linearisation]") {
  ResponseOptions o;
  std::string why;
  CHECK(o.is_valid(&why));
  o.linearisation.relaxation = 0.0;
  CHECK_FALSE(o.is_valid(&why));
  CHECK(why.find("relaxation") != std::string::npos);
  o = ResponseOptions{};
  o.linearisation.max_iterations = 0;
  CHECK_FALSE(o.is_valid(&why));
  CHECK(why.find("max_iterations") != std::string::npos);
  o = ResponseOptions{};
  o.linearisation.relative_tolerance = std::nan("");
  CHECK_FALSE(o.is_valid(&why));
  CHECK(why.find("relative_tolerance") != std::string::npos);
}
