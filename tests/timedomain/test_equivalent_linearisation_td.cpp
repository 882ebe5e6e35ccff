// The equivalent linearisation of the lines and fenders (issue 15) against the non-linear time
// domain (issue 10) on a short case: the Withnell Bay berth laden, wave-frequency forcing only (no
// slow drift, so a 20-minute record resolves the stds), fender friction off (the frequency domain
// has none), in a sea where the fenders lose contact. The equivalent stds of the fender forces
// and line tensions must be nearer the time domain's than the tangent ones, and within a stated
// tolerance (measured: docs/linearisation.md §7).
#include <catch2/catch.hpp>

#include <cmath>

#include "moorspec/hydro/wamit.hpp"
#include "moorspec/response/response.hpp"
#include "moorspec/timedomain/simulation.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::timedomain;

namespace {
// Tolerances, each with where it comes from (measured: build/test_equivalent_linearisation_td -s,
// 2026-12-25; docs/linearisation.md §7-8).
/// Mean |error| of the equivalent element stds against the time domain: measured 2.45 % (tangent
/// 15.06 %; docs/linearisation.md §7 says 3.0 % and 15.5 %); a 20-minute record scatters the stds
/// by ~2-3 %, so 6 % is about two scatters.
constexpr double kEquivalentStdMeanErrorRel = 0.06;
/// The worst element: measured 5.9 % (docs/linearisation.md §7: 8.2 %, fender G); 15 % not derived.
constexpr double kEquivalentStdWorstErrorRel = 0.15;
/// Line mean 10-minute maxima through the element laws: requirement fixed before the first run
/// (15 %; two intervals per element scatter each mean maximum by ~5-8 %); measured 2.0 %.
constexpr double kElementLawLineMaximaRel = 0.15;
/// Fender maxima not low on average by more than this (the same requirement; measured +32.8 %, high).
constexpr double kElementLawFenderLowRel = 0.10;
}  // namespace

TEST_CASE("equivalent linearisation: fender and line stds against the non-linear time domain", "[timedomain][linearisation]") {
  Design design = load_design(test::source_path("designs/withnell-bay/design.json"));
  set_lengths_from_pretension(design);
  const HydroDatabase db = wamit::read_database(test::source_path("hydro/nw-laden-t10.95-h16.5"));
  BerthCondition condition;
  condition.loading_pct = 100.0;
  const auto sea = waves::sea_state_from_parameters(1.0, 10.0, 3.3, 240.0, "none");
  SimulationOptions o;
  o.response.low_frequency = false;
  o.mooring.fender_friction = false;
  o.integration.duration_s = 1200;
  o.integration.transient_s = 300;
  o.waves.seed = 1;
  const SimulationResult td = simulate_case(design, condition, db, sea, o);
  response::ResponseOptions eo = o.response;
  eo.linearisation.method = response::MooringLinearisation::equivalent;
  eo.linearisation.maxima = response::ElementMaxima::gaussian_force;  // the stds do not depend on it
  const response::ResponseResult eq = response::analyse(design, condition, db, sea, eo);
  REQUIRE(eq.linearisation.converged);
  double err_tan = 0, err_eq = 0, worst_eq = 0;
  int n = 0;
  for (const auto& c : td.quantities) {
    if (c.quantity.kind != response::QuantityKind::fender && c.quantity.kind != response::QuantityKind::line) continue;
    const double s_td = c.time_domain.std;
    const double s_tan = c.frequency_domain.combined.std;
    double s_eq = 0;
    for (const auto& q : eq.quantities)
      if (q.quantity.name == c.quantity.name) s_eq = q.combined.std;
    INFO(c.quantity.name << ": TD " << s_td << " N, FD tangent " << s_tan << " N (" << 100 * (s_tan / s_td - 1)
                         << " %), FD equivalent " << s_eq << " N (" << 100 * (s_eq / s_td - 1) << " %)");
    CHECK(s_eq > 0);
    err_tan += std::abs(s_tan / s_td - 1);
    err_eq += std::abs(s_eq / s_td - 1);
    worst_eq = std::max(worst_eq, std::abs(s_eq / s_td - 1));
    ++n;
  }
  err_tan /= n;
  err_eq /= n;
  INFO("mean |error| of the element stds: tangent " << 100 * err_tan << " %, equivalent " << 100 * err_eq
                                                     << " %; worst equivalent " << 100 * worst_eq << " %");
  CHECK(n >= 10);
  CHECK(err_eq < err_tan);
  CHECK(err_eq < kEquivalentStdMeanErrorRel);
  CHECK(worst_eq < kEquivalentStdWorstErrorRel);
  WARN("element std errors vs TD: tangent " << 100 * err_tan << " %, equivalent " << 100 * err_eq << " %, worst eq "
                                            << 100 * worst_eq << " %");

  // Maxima through the element laws (docs/linearisation.md §8), on the same record: the line mean
  // 10-minute maxima (mean + mean of the interval maxima, eq. 6.1) of the equivalent linearisation
  // with element-law maxima against the Gaussian-force ones. Requirement fixed before the first
  // run: element-law nearer the time domain on the mean |error| over the lines, and within 15 %;
  // the fender maxima not low on average by more than 10 % (the swell study found them high).
  // Only 2 intervals per element: each mean maximum scatters by ~5-8 %, the mean over 16 lines less.
  response::ResponseOptions lo = eo;
  lo.linearisation.maxima = response::ElementMaxima::element_law;
  const response::ResponseResult law = response::analyse(design, condition, db, sea, lo);
  double line_err_gauss = 0, line_err_law = 0, fender_signed_law = 0;
  int lines = 0, fenders = 0;
  for (const auto& c : td.quantities) {
    const bool line = c.quantity.kind == response::QuantityKind::line;
    if (!line && c.quantity.kind != response::QuantityKind::fender) continue;
    const double m_td = c.time_domain.mean + c.time_domain.mean_max_interval;
    double m_gauss = 0, m_law = 0;
    for (const auto& q : eq.quantities)
      if (q.quantity.name == c.quantity.name) m_gauss = q.quantity.mean + q.combined.mean_max_interval;
    for (const auto& q : law.quantities)
      if (q.quantity.name == c.quantity.name) m_law = q.quantity.mean + q.combined.mean_max_interval;
    INFO(c.quantity.name << " mean 10-min max: TD " << m_td << " N, gaussian " << 100 * (m_gauss / m_td - 1)
                         << " %, element law " << 100 * (m_law / m_td - 1) << " %");
    if (line) {
      line_err_gauss += std::abs(m_gauss / m_td - 1);
      line_err_law += std::abs(m_law / m_td - 1);
      ++lines;
    } else {
      fender_signed_law += m_law / m_td - 1;
      ++fenders;
    }
  }
  line_err_gauss /= lines;
  line_err_law /= lines;
  fender_signed_law /= fenders;
  INFO("line mean-max |error|: gaussian " << 100 * line_err_gauss << " %, element law " << 100 * line_err_law
                                          << " %; fender mean signed error, element law " << 100 * fender_signed_law << " %");
  CHECK(line_err_law < line_err_gauss);
  CHECK(line_err_law < kElementLawLineMaximaRel);
  CHECK(fender_signed_law > -kElementLawFenderLowRel);
  WARN("line mean-max |error| vs TD: gaussian " << 100 * line_err_gauss << " %, element law " << 100 * line_err_law
                                                << " %; fenders element law " << 100 * fender_signed_law << " % (signed)");
}
