// A line's tabulated tension law (mooring/line_law_table.hpp) against MooringLine::tension (the
// Newton solution of stretched_length(T) = D) on the lines of both example designs: every line,
// distances from slack to beyond the table, and at the segment knots where the law has a kink in
// its curvature.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "moorspec/mooring/line_law_table.hpp"
#include "moorspec/mooring/statics.hpp"
#include "test_paths.hpp"

using namespace moorspec;

namespace {

/// The table's construction tolerance (1e-10 MBL, checked at quarter points of every interval)
/// plus the Newton solution's own tolerance (1e-12 of the distance, times the stiffness
/// dT/dD <= ~1e8 N/m at 60-100 m: ~1e-2 N, ~1e-8 MBL for a 1-MN line). Requirement: 2e-8 MBL.
constexpr double kTableVsNewtonMbl = 2e-8;
/// The stiffness through the table is the line's own at the interpolated tension: it moves by
/// dk/dT x the tension's 1e-10 MBL, ~k x 1e-10 / T for a stiffening rope, 2e-9 relative at 5 %
/// MBL (measured: <= 4e-10 pointwise, 9e-11 in the Gaussian expectation). Requirement 1e-8 [-].
constexpr double kSlopeRelative = 1e-8;

void check_design(const std::string& path) {
  Design d = load_design(test::source_path(path));
  set_lengths_from_pretension(d);
  std::mt19937_64 rng(3);
  double worst = 0, worst_slope = 0, worst_expected = 0, worst_expected_slope = 0;
  for (const MooringLine& line : d.lines) {
    const LineLawTable table(line);
    CHECK(table.size() > 2);
    const double l0 = line.unstretched_length_m(), mbl = line.mbl_N();
    // From 1 m slack to the stretch at 3.5 x MBL (beyond the table: Newton itself).
    const double d_max = line.stretched_length(3.5 * mbl);
    std::uniform_real_distribution<double> u(l0 - 1.0, d_max);
    for (int i = 0; i < 2000; ++i) {
      const double x = u(rng);
      worst = std::max(worst, std::abs(table.tension(x) - line.tension(x)) / mbl);
    }
    // At and around every segment knot.
    for (const auto& s : line.segments)
      for (double t : s.type->strain_of_tension.x())
        for (double f : {0.999, 1.0, 1.001}) {
          const double x = line.stretched_length(t * f);
          worst = std::max(worst, std::abs(table.tension(x) - line.tension(x)) / mbl);
        }
    CHECK(table.tension(l0) == 0.0);
    CHECK(table.tension(l0 - 0.5) == 0.0);
    double k_slack = 1.0;
    CHECK(table.tension(l0 - 0.5, &k_slack) == 0.0);
    CHECK(k_slack == 0.0);
    // The stiffness and the Gaussian expectations (the equivalent linearisation's statics): means
    // from slack to 40 % MBL, stds 0.02-0.3 m (the Withnell Bay swell's coordinate stds).
    for (int i = 0; i < 200; ++i) {
      const double x = u(rng);
      if (x <= l0) continue;  // slack: both 0 (checked above)
      double k_table = 0.0, k_newton = 0.0;
      (void)table.tension(x, &k_table);
      (void)line.tension(x, &k_newton);
      worst_slope = std::max(worst_slope, std::abs(k_table - k_newton) / k_newton);
    }
    for (double mean_mbl : {-0.01, 0.0, 0.02, 0.05, 0.1, 0.2, 0.4})
      for (double sigma_m : {0.02, 0.1, 0.3}) {
        const double mean_m = mean_mbl < 0 ? l0 - 0.1 : line.stretched_length(mean_mbl * mbl);
        const GaussianLinearisation a = table.expected_tension(mean_m, sigma_m);
        const GaussianLinearisation b = line.expected_tension(mean_m, sigma_m);
        worst_expected = std::max(worst_expected, std::abs(a.expected_force - b.expected_force) / mbl);
        worst_expected_slope = std::max(worst_expected_slope, std::abs(a.equivalent_stiffness - b.equivalent_stiffness) /
                                                                  std::max(b.equivalent_stiffness, 1e-300));
      }
  }
  WARN(path << ": table against Newton, worst |dT| / MBL " << worst << ", |dk| / k " << worst_slope << "; E[T] "
            << worst_expected << " MBL, E[dT/dD] " << worst_expected_slope << " relative");
  CHECK(worst < kTableVsNewtonMbl);
  CHECK(worst_slope < kSlopeRelative);
  // Weighted means of the laws (Gaussian weights summing to <= 1): no larger than the laws' own.
  CHECK(worst_expected < kTableVsNewtonMbl);
  CHECK(worst_expected_slope < kSlopeRelative);
}

}  // namespace

TEST_CASE("line law table: Withnell Bay lines (wire with nylon tails)", "[line_law_table]") {
  check_design("designs/withnell-bay/design.json");
}

TEST_CASE("line law table: product tanker lines (HMPE with nylon tails)", "[line_law_table]") {
  check_design("designs/product-tanker/design.json");
}

TEST_CASE("line law table: bad arguments", "[line_law_table]") {
  Design d = load_design(test::source_path("designs/withnell-bay/design.json"));
  set_lengths_from_pretension(d);
  CHECK_THROWS_AS(LineLawTable(d.lines.front(), 0.0), std::invalid_argument);
  CHECK_THROWS_AS(LineLawTable(d.lines.front(), 1e-10, -1.0), std::invalid_argument);
  CHECK_THROWS_AS(LineLawTable(d.lines.front(), std::nan("")), std::invalid_argument);
  CHECK_THROWS_AS(LineLawTable(MooringLine{}), std::invalid_argument);
}

TEST_CASE("tabulated line laws: the model builds them for the smoothed laws only and drops stale ones",
          "[line_law_table]") {
  Design design = load_design(test::source_path("designs/withnell-bay/design.json"));
  set_lengths_from_pretension(design);
  MooringModel model(design, BerthCondition{});
  CHECK(model.line_law_tables() == nullptr);  // the tangent laws need none
  ElementMotionStd s;
  s.line_distance_m.assign(model.lines().size(), 0.1);
  s.fender_deflection_m.assign(design.jetty.fenders.size(), 0.0);
  s.tabulated_line_laws = false;
  model.set_element_std(s);
  CHECK(model.line_law_tables() == nullptr);
  s.tabulated_line_laws = true;
  model.set_element_std(s);
  REQUIRE(model.line_law_tables() != nullptr);
  CHECK(model.line_law_tables()->size() == model.lines().size());
  // The expectation through the table is the Newton law's to the laws' difference.
  const double d = design.lines[0].stretched_length(0.1 * design.lines[0].mbl_N());
  double k = 0.0;
  const double t_table = model.line_tension(0, d, &k);
  const GaussianLinearisation g = model.lines()[0].expected_tension(d, 0.1);
  CHECK(std::abs(t_table - g.expected_force) <= kTableVsNewtonMbl * design.lines[0].mbl_N());
  CHECK(k == Approx(g.equivalent_stiffness).epsilon(kSlopeRelative));
  // A line whose length changes after the tables were built: its table no longer applies, the
  // model falls back to the Newton law.
  model.lines()[0].free_segment()->unstretched_length_m += 0.5;
  CHECK(model.line_law_tables() == nullptr);
  const GaussianLinearisation moved = model.lines()[0].expected_tension(d, 0.1);
  CHECK(model.line_tension(0, d, nullptr) == moved.expected_force);
  model.set_element_std(s);  // rebuilds the one that changed
  REQUIRE(model.line_law_tables() != nullptr);
  CHECK(std::abs(model.line_tension(0, d, nullptr) - moved.expected_force) <= kTableVsNewtonMbl * design.lines[0].mbl_N());
}
