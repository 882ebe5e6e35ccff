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

void check_design(const std::string& path) {
  Design d = load_design(test::source_path(path));
  set_lengths_from_pretension(d);
  std::mt19937_64 rng(3);
  double worst = 0;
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
  }
  WARN(path << ": table against Newton, worst |dT| / MBL " << worst);
  CHECK(worst < kTableVsNewtonMbl);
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
