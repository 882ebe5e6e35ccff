// The precomputed re-solve gives what the full response chain gives (response::analyse, first
// order, no mean drift in the statics), for the design and for a modified mooring; the fixed grid
// is converged; the natural periods are the response module's.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "moorspec/core/json_input.hpp"
#include "moorspec/optimise/optimisation_spec.hpp"
#include "moorspec/optimise/spectral_evaluator.hpp"
#include "moorspec/response/berth_case.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::optimise;

namespace {

std::vector<DesignSeaState> swell() {
  return {{"Tp 16 s 198 deg", 1.0, waves::sea_state_from_parameters(0.5, 16.0, 3.3, 198.0, "none")},
          {"Tp 14 s 190 deg spread", 1.0, waves::sea_state_from_parameters(0.5, 14.0, 3.3, 190.0, "cos2s:20:9")}};
}

double relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

/// Largest relative difference in sigma between the evaluator and analyse over motions, manifold,
/// lines and fenders with a non-negligible response.
double max_sigma_difference(const MooringEvaluation& e, const std::vector<DesignSeaState>& seas, const Design& d,
                            const BerthCondition& c, const HydroDatabase& db) {
  response::ResponseOptions o;
  o.low_frequency = false;
  o.mean_drift_in_statics = false;
  double worst = 0;
  for (std::size_t s = 0; s < seas.size(); ++s) {
    const response::ResponseResult r = response::analyse(d, c, db, seas[s].sea, o);
    REQUIRE(r.quantities.size() == e.quantities.size());
    double largest = 0;
    for (std::size_t q = 0; q < r.quantities.size(); ++q)
      if (r.quantities[q].quantity.unit == "N") largest = std::max(largest, r.quantities[q].wave_frequency.std);
    for (std::size_t q = 0; q < r.quantities.size(); ++q) {
      const double ref = r.quantities[q].wave_frequency.std;
      if (r.quantities[q].quantity.unit == "N" && ref < 1e-3 * largest) continue;
      if (ref == 0) continue;
      if (std::getenv("MOORSPEC_DEBUG_EVALUATOR"))
        std::printf("%zu %s %.6g %.6g %.3g\n", s, r.quantities[q].quantity.name.c_str(), e.stats[s][q].std, ref,
                    relative(e.stats[s][q].std, ref));
      worst = std::max(worst, relative(e.stats[s][q].std, ref));
    }
  }
  return worst;
}

// The optimise commands' case: the repository's design and hydro/, the line reach checked at the
// converged pretension lengths.
response::BerthCase withnell_bay_case(const BerthCondition& c) {
  response::CaseRequest r;
  r.design_path = test::source_path("designs/withnell-bay/design.json");
  r.hydro = test::source_path("hydro");
  r.water_level_m = c.water_level_m;
  r.loading_pct = c.loading_pct;
  r.require_database = true;
  r.check_reach_at_converged_lengths_only = true;
  return response::prepare_case(r);
}

}  // namespace

TEST_CASE("the fixed-grid re-solve matches response::analyse for the design and a softer mooring") {
  BerthCondition c;
  c.water_level_m = 0.0;
  c.loading_pct = 50.0;
  const response::BerthCase bc = withnell_bay_case(c);
  const auto seas = swell();
  const SpectralEvaluator ev(bc.design, c, bc.database->database, seas);
  const MooringEvaluation e = ev.evaluate(bc.design);
  const double d0 = max_sigma_difference(e, seas, bc.design, c, bc.database->database);
  INFO("design: largest sigma difference " << d0);
  CHECK(d0 < 1e-3);  // measured 1.8e-4 (surge, long-crested Tp 16 s)

  // A modified mooring: breast lines 40 % softer, only K, the states and Jacobians change.
  const nlohmann::json spec_json = nlohmann::json::parse(R"({
    "variables": [{"name": "group:breast fwd.stiffness_scale", "lower": 0.3, "upper": 2},
                  {"name": "group:breast aft.stiffness_scale", "lower": 0.3, "upper": 2}],
    "objective": {"terms": [{"quantity": "yaw_max_3h_deg"}]}})");
  const OptimisationSpec spec = optimisation_spec_from_json(spec_json, "test", bc.design_json, "design.json");
  Design soft = design_from_json(apply_design_point(bc.design_json, spec, {0.6, 0.6}), "soft");
  set_lengths_from_pretension(soft);
  const MooringEvaluation es = ev.evaluate(soft);
  CHECK(es.equilibrium.mooring_stiffness(5, 5) < 0.95 * e.equilibrium.mooring_stiffness(5, 5));
  const double d1 = max_sigma_difference(es, seas, soft, c, bc.database->database);
  INFO("softer breast lines: largest sigma difference " << d1);
  CHECK(d1 < 1e-3);  // measured 0.9e-4

  // Natural periods are those of response::natural_modes on the same system.
  response::ResponseOptions o;
  o.low_frequency = false;
  o.mean_drift_in_statics = false;
  const auto r = response::analyse(soft, c, bc.database->database, seas[0].sea, o);
  for (int i : {0, 1, 5}) CHECK(relative(es.modes.period_s[i], r.modes.period_s[i]) < 1e-9);
}

TEST_CASE("the fixed frequency grid is converged: halving the step changes sigma by < 0.1 %") {
  BerthCondition c;
  const response::BerthCase bc = withnell_bay_case(c);
  const auto seas = swell();
  EvaluatorOptions coarse, fine;
  coarse.omega_step_rad_s = 0.004;
  fine.omega_step_rad_s = 0.002;
  const MooringEvaluation a = SpectralEvaluator(bc.design, c, bc.database->database, seas, coarse).evaluate(bc.design);
  const MooringEvaluation b = SpectralEvaluator(bc.design, c, bc.database->database, seas, fine).evaluate(bc.design);
  double worst = 0;
  for (std::size_t s = 0; s < seas.size(); ++s)
    for (std::size_t q = 0; q < a.quantities.size(); ++q)
      if (b.stats[s][q].std > 0) worst = std::max(worst, relative(a.stats[s][q].std, b.stats[s][q].std));
  INFO("largest change in sigma, step 0.004 -> 0.002 rad/s: " << worst);
  CHECK(worst < 1e-3);
}

TEST_CASE("an empty sea-state set is bad input") {
  BerthCondition c;
  const response::BerthCase bc = withnell_bay_case(c);
  CHECK_THROWS_AS(SpectralEvaluator(bc.design, c, bc.database->database, {}), InputError);
}
