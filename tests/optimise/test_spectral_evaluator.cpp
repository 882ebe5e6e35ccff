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
#include "moorspec/response/element_maxima.hpp"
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

// The fixed grid against response::analyse's refined grid: the sigma bound asserted below for the
// design and a softer mooring (measured 1.8e-4 and 0.9e-4), no derivation beyond "measured x5".
constexpr double kGridSigmaRelTol = 1e-3;
/// Force quantities below this fraction of the largest force sigma are left out of the comparison:
/// a relative difference of a near-zero sigma says nothing (a choice, not an error bound).
constexpr double kNegligibleForceFraction = 1e-3;
/// The evaluator's natural periods are response::natural_modes on the same system: round-off only
/// (measured exactly 0, build/test_spectral_evaluator -s, 2026-12-25).
constexpr double kSameModesRoundOffRel = 1e-9;
/// The fixed grid's step 0.004 -> 0.002 rad/s: the change in sigma, the requirement "< 0.1 %" of
/// the test's name (measured 6.4e-5).
constexpr double kStepHalvingSigmaRel = 1e-3;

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
      if (r.quantities[q].quantity.unit == "N" && ref < kNegligibleForceFraction * largest) continue;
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
  CHECK(d0 < kGridSigmaRelTol);  // measured 1.8e-4 (surge, long-crested Tp 16 s)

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
  CHECK(d1 < kGridSigmaRelTol);  // measured 0.9e-4

  // Natural periods are those of response::natural_modes on the same system.
  response::ResponseOptions o;
  o.low_frequency = false;
  o.mean_drift_in_statics = false;
  const auto r = response::analyse(soft, c, bc.database->database, seas[0].sea, o);
  for (int i : {0, 1, 5}) CHECK(relative(es.modes.period_s[i], r.modes.period_s[i]) < kSameModesRoundOffRel);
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
  CHECK(worst < kStepHalvingSigmaRel);
}

TEST_CASE("an empty sea-state set is bad input") {
  BerthCondition c;
  const response::BerthCase bc = withnell_bay_case(c);
  CHECK_THROWS_AS(SpectralEvaluator(bc.design, c, bc.database->database, {}), InputError);
}

namespace {

/// Largest elasticity d ln M / d ln sigma of the element-law maxima in one sea state, about the
/// equilibrium `eq` that state's statistics used and its moments `m` (rows: n_q quantities, then the
/// elements): a relative sigma difference r moves M by about elasticity x r. Central differences of
/// +-1 % in sigma (all moments x (1 +- 0.01)^2: Tz unchanged).
double sea_maxima_elasticity(const SpectralEvaluator& ev, const Design& d, const Equilibrium& eq,
                             const std::vector<statistics::SpectralMoments>& m, std::size_t nq) {
  const std::size_t n_lines = eq.lines.size(), n_elements = n_lines + eq.fenders.size();
  double worst = 0;
  for (std::size_t el = 0; el < n_elements; ++el) {
    const statistics::SpectralMoments& mo = m[nq + el];
    if (!(mo.m0 > 0)) continue;
    double maxima[2][2];
    for (int side = 0; side < 2; ++side) {
      const double f = std::pow(side == 0 ? 0.99 : 1.01, 2);
      response::QuantityStatistics force;  // mean 0: the maxima come out as absolute forces
      response::apply_element_law_maxima(d.lines, d.jetty.fenders, eq, el, {f * mo.m0, f * mo.m1, f * mo.m2, f * mo.m4},
                                         ev.options().statistics, force);
      const double f0 = el < n_lines ? eq.lines[el].tension_N : eq.fenders[el - n_lines].force_N;
      maxima[side][0] = force.mean_max_interval - f0;
      maxima[side][1] = force.max_duration - f0;
    }
    for (int k = 0; k < 2; ++k)
      if (maxima[0][k] > 0 && maxima[1][k] > 0)
        worst = std::max(worst, std::log(maxima[1][k] / maxima[0][k]) / std::log(1.01 / 0.99));
  }
  return worst;
}

/// The same over every sea state of an evaluation at its (tangent) equilibrium.
double largest_maxima_elasticity(const SpectralEvaluator& ev, const Design& d, const MooringEvaluation& e) {
  std::vector<statistics::SpectralMoments> m;
  ev.solve_moments(e.equilibrium.mooring_stiffness, ev.evaluation_rows(e), m);
  const std::size_t nq = e.quantities.size(), n_rows = static_cast<std::size_t>(ev.evaluation_rows(e).rows());
  double worst = 0;
  for (std::size_t s = 0; s < ev.sea_states().size(); ++s) {
    const std::vector<statistics::SpectralMoments> sea(m.begin() + static_cast<std::ptrdiff_t>(s * n_rows),
                                                       m.begin() + static_cast<std::ptrdiff_t>((s + 1) * n_rows));
    worst = std::max(worst, sea_maxima_elasticity(ev, d, e.equilibrium, sea, nq));
  }
  return worst;
}

}  // namespace

TEST_CASE("the evaluator's element-law maxima of lines and fenders are response::analyse's") {
  BerthCondition c;
  const response::BerthCase bc = withnell_bay_case(c);
  const auto seas = swell();
  const SpectralEvaluator ev(bc.design, c, bc.database->database, seas);  // default: element-law maxima
  REQUIRE(ev.options().linearisation.maxima == response::ElementMaxima::element_law);
  EvaluatorOptions gaussian;
  gaussian.linearisation.maxima = response::ElementMaxima::gaussian_force;
  const SpectralEvaluator ev_gaussian(bc.design, c, bc.database->database, seas, gaussian);
  const MooringEvaluation e = ev.evaluate(bc.design);
  const MooringEvaluation eg = ev_gaussian.evaluate(bc.design);
  // Tolerance: the grids' sigma bound times how strongly the maxima follow sigma through the laws.
  const double elasticity = largest_maxima_elasticity(ev, bc.design, e);
  const double tolerance = elasticity * kGridSigmaRelTol;
  response::ResponseOptions o;  // default maxima: element_law, as the evaluator
  o.low_frequency = false;
  o.mean_drift_in_statics = false;
  double worst_line = 0, worst_fender = 0, law_effect = 0;
  int lines = 0, fenders = 0;
  for (std::size_t s = 0; s < seas.size(); ++s) {
    const response::ResponseResult r = response::analyse(bc.design, c, bc.database->database, seas[s].sea, o);
    REQUIRE(r.quantities.size() == e.quantities.size());
    for (std::size_t q = 0; q < r.quantities.size(); ++q) {
      const auto& ref = r.quantities[q];
      const bool line = ref.quantity.kind == response::QuantityKind::line;
      if (!line && ref.quantity.kind != response::QuantityKind::fender) continue;
      if (!(ref.combined.std > 0)) continue;
      const double d = std::max(relative(e.stats[s][q].max_3h, ref.combined.max_duration),
                                relative(e.stats[s][q].mean_max_interval, ref.combined.mean_max_interval));
      (line ? worst_line : worst_fender) = std::max(line ? worst_line : worst_fender, d);
      ++(line ? lines : fenders);
      law_effect = std::max(law_effect, relative(e.stats[s][q].max_3h, eg.stats[s][q].max_3h));
      CHECK(relative(e.stats[s][q].std, eg.stats[s][q].std) == 0.0);  // the option changes the maxima only
    }
  }
  WARN("evaluator vs response::analyse, element-law maxima (10-min mean and 3-h): worst relative difference lines "
       << worst_line << " (" << lines << "), fenders " << worst_fender << " (" << fenders << "); tolerance " << tolerance
       << " = elasticity " << elasticity << " x " << kGridSigmaRelTol << "; element law vs Gaussian force: up to " << law_effect);
  CHECK(lines > 0);
  CHECK(fenders > 0);
  CHECK(elasticity > 0.5);  // the maxima do follow sigma (a linear law has 1)
  CHECK(worst_line < tolerance);
  CHECK(worst_fender < tolerance);
  CHECK(law_effect > 10 * tolerance);  // the comparison can tell the two kinds of maxima apart
}


TEST_CASE("with the equivalent linearisation the evaluator's sigma and element-law maxima are response::analyse's") {
  BerthCondition c;
  const response::BerthCase bc = withnell_bay_case(c);
  const auto seas = swell();
  EvaluatorOptions eo;
  eo.linearisation.method = response::MooringLinearisation::equivalent;  // element-law maxima (default)
  const SpectralEvaluator ev(bc.design, c, bc.database->database, seas, eo);
  const SpectralEvaluator ev_tangent(bc.design, c, bc.database->database, seas);
  const MooringEvaluation e = ev.evaluate(bc.design);
  const MooringEvaluation et = ev_tangent.evaluate(bc.design);
  REQUIRE(e.sea_equilibria.size() == seas.size());
  REQUIRE(e.linearisation.size() == seas.size());
  CHECK(e.warnings.empty());

  response::ResponseOptions o;  // first order, no mean drift: what the evaluator computes
  o.low_frequency = false;
  o.mean_drift_in_statics = false;
  o.linearisation.method = response::MooringLinearisation::equivalent;
  // Tolerances as in the tangent comparisons: the grids' sigma bound, and for the maxima that bound
  // times the largest elasticity of the maxima through the laws in this case (measured below about
  // each sea state's own equivalent equilibrium). Both sides stop the same fixed point by the same
  // rule after the same number of passes (asserted), so the grid difference is what remains.
  double elasticity = 0;
  const std::size_t nq = e.quantities.size();
  for (std::size_t s = 0; s < seas.size(); ++s) {
    const Equilibrium& eq = e.sea_equilibria[s];
    const auto q = response::standard_quantities(bc.design, eq, {response::manifold_point(bc.design, eq.loading)});
    Eigen::MatrixXd rows(static_cast<Eigen::Index>(q.size() + eq.lines.size() + eq.fenders.size()), 6);
    rows.topRows(static_cast<Eigen::Index>(q.size())) = response::quantity_rows(q);
    rows.bottomRows(static_cast<Eigen::Index>(eq.lines.size() + eq.fenders.size())) = response::element_coordinate_rows(eq);
    std::vector<statistics::SpectralMoments> m;
    ev.solve_sea_moments(eq.mooring_stiffness, rows, s, m);
    elasticity = std::max(elasticity, sea_maxima_elasticity(ev, bc.design, eq, m, nq));
  }
  const double maxima_tolerance = elasticity * kGridSigmaRelTol;
  double worst_sigma = 0, worst_mean = 0, worst_line = 0, worst_fender = 0, method_effect = 0;
  int lines = 0, fenders = 0;
  for (std::size_t s = 0; s < seas.size(); ++s) {
    const response::ResponseResult r = response::analyse(bc.design, c, bc.database->database, seas[s].sea, o);
    REQUIRE(r.linearisation.converged);
    REQUIRE(e.linearisation[s].converged);
    CHECK(e.linearisation[s].iterations == r.linearisation.iterations);
    CHECK(e.linearisation[s].iterations > 1);  // the fixed point did iterate
    REQUIRE(r.quantities.size() == nq);
    for (std::size_t q = 0; q < nq; ++q) {
      const auto& ref = r.quantities[q];
      const bool line = ref.quantity.kind == response::QuantityKind::line;
      if (!line && ref.quantity.kind != response::QuantityKind::fender) continue;
      if (!(ref.combined.std > 0)) continue;
      const auto& st = e.stats[s][q];
      worst_sigma = std::max(worst_sigma, relative(st.std, ref.combined.std));
      worst_mean = std::max(worst_mean, relative(st.mean, ref.quantity.mean));  // E[F]: the mean offset shift
      const double d = std::max(relative(st.max_3h, ref.combined.max_duration),
                                relative(st.mean_max_interval, ref.combined.mean_max_interval));
      (line ? worst_line : worst_fender) = std::max(line ? worst_line : worst_fender, d);
      ++(line ? lines : fenders);
      const auto& tangent = et.stats[s][q];
      method_effect = std::max({method_effect, relative(st.std, tangent.std), relative(st.max_3h, tangent.max_3h)});
    }
  }
  WARN("equivalent linearisation, evaluator vs response::analyse: worst relative difference sigma " << worst_sigma
       << ", mean " << worst_mean << ", maxima lines " << worst_line << " (" << lines << "), fenders " << worst_fender << " ("
       << fenders << "); tolerance sigma " << kGridSigmaRelTol << ", maxima " << maxima_tolerance << " = elasticity "
       << elasticity << " x " << kGridSigmaRelTol << "; passes " << e.linearisation[0].iterations << ", "
       << e.linearisation[1].iterations << "; equivalent vs tangent: up to " << method_effect);
  CHECK(lines > 0);
  CHECK(fenders > 0);
  CHECK(elasticity > 0.5);  // the maxima do follow sigma (a linear law has 1)
  CHECK(worst_sigma < kGridSigmaRelTol);
  CHECK(worst_mean < kGridSigmaRelTol);
  CHECK(worst_line < maxima_tolerance);
  CHECK(worst_fender < maxima_tolerance);
  CHECK(method_effect > 10 * maxima_tolerance);  // the comparison can tell the two linearisations apart
}

TEST_CASE("the equivalent linearisation's non-convergence is a diagnostic of the evaluation") {
  BerthCondition c;
  const response::BerthCase bc = withnell_bay_case(c);
  EvaluatorOptions eo;
  eo.linearisation.method = response::MooringLinearisation::equivalent;
  eo.linearisation.max_iterations = 1;  // one relaxed step cannot meet the 0.5 % tolerance from the tangent
  const SpectralEvaluator ev(bc.design, c, bc.database->database, swell(), eo);
  const MooringEvaluation e = ev.evaluate(bc.design);
  REQUIRE(e.linearisation.size() == 2);
  CHECK_FALSE(e.linearisation[0].converged);
  CHECK(has_code(e.warnings, "equivalent_linearisation_not_converged"));
  CHECK(e.warnings.size() == 2);  // one per sea state, naming it
  CHECK(e.warnings[0].message.find("Tp 16 s 198 deg") != std::string::npos);
  // Options the fixed point cannot use are bad input.
  eo.linearisation.relaxation = 0.0;
  CHECK_THROWS_AS(SpectralEvaluator(bc.design, c, bc.database->database, swell(), eo), InputError);
}
