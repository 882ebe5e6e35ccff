// The library case layer's options used by optimisation and the time domain: a parsed (modified)
// design instead of its file, the optimisation's pretension rule, the depth-below-draft refusal,
// and the warnings a command lists first.
#include <catch2/catch.hpp>

#include <cmath>

#include "moorspec/core/json_input.hpp"
#include "moorspec/response/berth_case.hpp"
#include "test_paths.hpp"

using namespace moorspec;

namespace {

response::CaseRequest withnell_bay_request() {
  response::CaseRequest r;
  r.design_path = test::source_path("designs/withnell-bay/design.json");
  r.hydro = test::source_path("hydro");
  r.require_database = true;
  return r;
}

}  // namespace

TEST_CASE("prepare_case takes a parsed, modified design instead of reading its file", "[response][case]") {
  response::CaseRequest r = withnell_bay_request();
  nlohmann::json j = parse_json_file(r.design_path);
  j["pretension_reference"] = {{"water_level_m", 1.0}, {"loading_pct", 100.0}};
  r.design_json = j;
  r.design_path = "/nonexistent/variant.json";  // names the variant in messages only
  const response::BerthCase c = response::prepare_case(r);
  CHECK(c.design.file == "/nonexistent/variant.json");
  CHECK(c.design_json == j);
  // The condition defaults to the modified pretension reference, not the file's (0 m, 50 %).
  CHECK(c.condition.water_level_m == 1.0);
  CHECK(c.condition.loading_pct == 100.0);
  CHECK(c.water_depth_m == Approx(1.0 - c.design.jetty.bottom_level_m));
  REQUIRE(c.database);
}

TEST_CASE("the optimisation's pretension rule sets the same lengths when every iterate is in reach", "[response][case]") {
  // The rule only moves the line-reach check from the Gauss-Newton iterates to the converged
  // lengths; for the Withnell Bay lines no iterate overstretches, so the lengths are bit-identical.
  const response::BerthCase a = response::prepare_case(withnell_bay_request());
  response::CaseRequest r = withnell_bay_request();
  r.check_reach_at_converged_lengths_only = true;
  const response::BerthCase b = response::prepare_case(r);
  REQUIRE(a.pretension.free_length_m.size() == 16);
  REQUIRE(b.pretension.free_length_m.size() == a.pretension.free_length_m.size());
  int set = 0;
  for (std::size_t i = 0; i < a.pretension.free_length_m.size(); ++i) {
    if (std::isnan(a.pretension.free_length_m[i])) continue;
    CHECK(b.pretension.free_length_m[i] == a.pretension.free_length_m[i]);
    ++set;
  }
  CHECK(set > 0);
}

TEST_CASE("a berth depth not above the draft is refused when the case is run", "[response][case]") {
  // optimise/berth_case refused it before choosing a database; the case layer leaves it to the
  // statics' model (the same refusal as `static` and `response`), so the message is one.
  response::CaseRequest r = withnell_bay_request();
  r.loading_pct = 100.0;   // draft 10.95 m
  r.water_depth_m = 10.5;  // shallower than the draft
  r.hydro = "none";
  r.require_database = false;
  const response::BerthCase c = response::prepare_case(r);
  try {
    response::run_static_case(c);
    FAIL("expected InputError");
  } catch (const InputError& e) {
    CHECK(e.json_path() == "/ship");
    CHECK_THAT(e.rule(), Catch::Contains("is not less than the water depth"));
  }
}

TEST_CASE("case_warnings lists the database used first, then the case's warnings", "[response][case]") {
  const response::BerthCase c = response::prepare_case(withnell_bay_request());
  const Diagnostics w = response::case_warnings(c);
  REQUIRE(w.size() == c.warnings.size() + 1);
  CHECK(w[0].code == "hydro_database_used");
  CHECK(w[0].severity == Severity::info);
  CHECK_THAT(w[0].message, Catch::Contains("hydro database used: " + c.database->description));
  CHECK_THAT(w[0].message, Catch::Contains("ship draft"));
  for (std::size_t i = 0; i < c.warnings.size(); ++i) CHECK(w[i + 1].message == c.warnings[i].message);
}
