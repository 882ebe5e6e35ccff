// The equivalent linearisation with its line laws tabulated (issue 9; LinearisationOptions::
// tabulated_line_laws, mooring/line_law_table.hpp) against the same fixed point with a Newton solve
// per quadrature node: response::analyse on Withnell Bay (wire with nylon tails, one swell) and on
// the product tanker (HMPE with nylon tails, swell plus wind sea), every line and fender: the
// force's mean E[F], its sigma, its element-law maxima, and the number of passes.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "moorspec/response/berth_case.hpp"
#include "moorspec/response/response.hpp"
#include "moorspec/waves/sea_state.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::response;

namespace {

/// How far the two laws may be apart [MBL]: the table's construction tolerance against the exact
/// inverse of the segments' strain tables; the Newton law stops at 1e-12 of the distance but its
/// last step lands far below that (tests/mooring/test_line_law_table.cpp measures the two laws
/// 1.0e-10 MBL apart on both designs: the table's).
constexpr double kLawDifferenceMbl = 1e-10;
/// The least static line tension of the two designs [MBL] (checked below): a line's law, and its
/// stiffness at the interpolated tension (dk/dT x the tension error, ~k / T for a stiffening
/// rope), move by <= kLawDifferenceMbl / 0.05 = 2e-9 relative.
constexpr double kSmallestMeanTensionMbl = 0.05;
/// The gain from a relative change of the line laws to a line or fender statistic: the statics,
/// the linear response near the moored resonances and the relaxed fixed point (6 passes). Measured
/// on these two cases by a deliberate stiffness perturbation (the table's Hermite derivative as
/// the stiffness, 2.4e-8 relative in E[dT/dD]): fender F2's sigma on the product tanker moved by
/// 1.4e-6, a gain of ~60 [-].
constexpr double kFixedPointGain = 60.0;
/// Relative agreement [-]: 2e-9 x 60 = 1.2e-7, with a margin of 2.5: 3e-7 (measured 1.2e-9).
constexpr double kRelativeAgreement = 2.5 * kFixedPointGain * kLawDifferenceMbl / kSmallestMeanTensionMbl;
/// Absolute floor [N] for statistics near zero (a fender barely in contact): every line's law
/// moved by kLawDifferenceMbl x its MBL (<= 124 t, 1.22 MN) at once, the 16 lines summed, times
/// the gain: 16 x 1e-10 x 1.22e6 x 60 = 0.12 N; a margin of 2.
constexpr double kLargestLineMblN = 124.0 * units::tonne_force_N;
constexpr double kAbsoluteAgreementN = 2.0 * 16 * kLawDifferenceMbl * kLargestLineMblN * kFixedPointGain;

struct Case {
  BerthCase berth;
  waves::DirectionalSeaState sea;
};

BerthCase prepare(const std::string& design, const std::string& hydro) {
  CaseRequest request;
  request.design_path = test::source_path(design);
  request.hydro = test::source_path(hydro);
  request.require_database = true;
  BerthCase c = prepare_case(request);
  // The case's own database, not the MOORSPEC_HYDRO that ctest sets (Withnell Bay's).
  REQUIRE(c.hydro_found_by == "--hydro");
  REQUIRE(c.hydro_path.find(hydro) != std::string::npos);
  return c;
}

ResponseResult run(const Case& c, bool tabulated) {
  ResponseOptions o;
  o.linearisation.method = MooringLinearisation::equivalent;
  o.linearisation.tabulated_line_laws = tabulated;
  return analyse(c.berth.design, c.berth.condition, c.berth.database->database, c.sea, o);
}

void check_agreement(const Case& c, const char* label) {
  const ResponseResult newton = run(c, false);
  const ResponseResult table = run(c, true);
  REQUIRE(newton.linearisation.converged);
  REQUIRE(table.linearisation.converged);
  CHECK(table.linearisation.iterations == newton.linearisation.iterations);
  CHECK(table.linearisation.iterations >= 2);  // the smoothed laws were used at all
  REQUIRE(table.quantities.size() == newton.quantities.size());
  CHECK(table.equilibrium.lines.size() <= 16);  // kAbsoluteAgreementN's count
  for (const LineState& l : table.equilibrium.lines) {
    const MooringLine* line = nullptr;
    for (const MooringLine& m : c.berth.design.lines)
      if (m.id == l.id) line = &m;
    REQUIRE(line);
    CHECK(l.tension_N >= kSmallestMeanTensionMbl * line->mbl_N());
    CHECK(line->mbl_N() <= kLargestLineMblN * (1 + 1e-12));
  }
  double worst = 0.0;
  std::string worst_what;
  int compared = 0;
  for (std::size_t q = 0; q < table.quantities.size(); ++q) {
    const QuantityResult& a = table.quantities[q];
    const QuantityResult& b = newton.quantities[q];
    REQUIRE(a.quantity.name == b.quantity.name);
    if (a.quantity.kind != QuantityKind::line && a.quantity.kind != QuantityKind::fender) continue;
    const struct {
      const char* what;
      double tabulated, newton;
    } values[] = {{"E[F]", a.quantity.mean, b.quantity.mean},
                  {"sigma", a.combined.std, b.combined.std},
                  {"10-min mean maximum", a.combined.mean_max_interval, b.combined.mean_max_interval},
                  {"10-min maximum std", a.combined.std_max_interval, b.combined.std_max_interval},
                  {"3-h maximum", a.combined.max_duration, b.combined.max_duration}};
    for (const auto& v : values) {
      INFO(label << " " << a.quantity.name << " " << v.what << ": tabulated " << v.tabulated << " N, Newton " << v.newton
                 << " N");
      const double difference = std::abs(v.tabulated - v.newton);
      CHECK(difference <= kRelativeAgreement * std::abs(v.newton) + kAbsoluteAgreementN);
      if (std::abs(v.newton) > kAbsoluteAgreementN && difference / std::abs(v.newton) > worst) {
        worst = difference / std::abs(v.newton);
        worst_what = a.quantity.name + " " + v.what + " (" + std::to_string(difference) + " N of " +
                     std::to_string(v.newton) + " N)";
      }
      ++compared;
    }
  }
  CHECK(compared >= 5 * 8);
  WARN(label << ": tabulated against Newton line laws, " << compared << " line and fender statistics, worst relative "
             << "difference " << worst << " (" << worst_what << "), " << table.linearisation.iterations << " passes");
}

}  // namespace

TEST_CASE("equivalent linearisation with tabulated line laws: Withnell Bay", "[response][linearisation][line_law_table]") {
  Case c{prepare("designs/withnell-bay/design.json", "hydro"),
         waves::sea_state_from_parameters(1.5, 14.0, 3.3, 189.0, "cos2s:6.3:9")};
  check_agreement(c, "Withnell Bay, swell Hs 1.5 m Tp 14 s");
}

TEST_CASE("equivalent linearisation with tabulated line laws: product tanker",
          "[response][linearisation][line_law_table]") {
  Case c{prepare("designs/product-tanker/design.json", "designs/product-tanker/hydro"),
         waves::read_sea_state_file(test::source_path("designs/product-tanker/sea-swell-windsea.json"))};
  check_agreement(c, "product tanker, swell + wind sea");
}
