// One diagnostic type: messages, codes, JSON, case outcomes and ModelError codes.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "moorspec/core/diagnostics.hpp"

using namespace moorspec;

TEST_CASE("diagnostics keep code, subject, value, limit and unit; messages() gives the readable lines", "[core][diagnostics]") {
  Diagnostics d;
  d.push_back(warning("line_slack", "line 3", "line 3 (head) is slack", 0.0, 0.0, "N"));
  d.push_back(note("slow_drift", "slow drift", "Newman's approximation"));
  CHECK(messages(d) == std::vector<std::string>{"line 3 (head) is slack", "Newman's approximation"});
  CHECK(has_code(d, "line_slack"));
  CHECK_FALSE(has_code(d, "low_damping"));
  Diagnostics all;
  append(all, d, "statics: ");
  REQUIRE(all.size() == 2);
  CHECK(all[0].message == "statics: line 3 (head) is slack");
  CHECK(all[0].code == "line_slack");  // the code is not prefixed: programs group by it
  const nlohmann::json j = to_json(d[0]);
  CHECK(j["severity"] == "warning");
  CHECK(j["code"] == "line_slack");
  CHECK(j["subject"] == "line 3");
  CHECK(j["value"].get<double>() == 0.0);
  CHECK(j["unit"] == "N");
  CHECK(to_json(d[1])["value"].is_null());  // NaN is not valid JSON: null
  CHECK(to_json(d[1])["severity"] == "info");
  CHECK(diagnostics_json(d).size() == 2);
}

TEST_CASE("ModelError carries a stable code; run_case keeps a failure instead of throwing", "[core][diagnostics]") {
  const ModelError plain("x");
  CHECK(plain.code() == ModelErrorCode::unspecified);
  CHECK(std::string(to_string(plain.code())) == "model_error");
  const ModelError e(ModelErrorCode::not_converged, "equilibrium did not converge");
  CHECK(std::string(to_string(e.code())) == "not_converged");

  const CaseOutcome<double> good = run_case<double>("case 1", [] { return 2.5; });
  REQUIRE(good.ok());
  CHECK(*good.value == 2.5);
  CHECK_FALSE(good.failure);

  const CaseOutcome<double> bad = run_case<double>("case 2", []() -> double {
    throw ModelError(ModelErrorCode::singular_system, "singular Z at 0.5 rad/s");
  });
  REQUIRE_FALSE(bad.ok());
  REQUIRE(bad.failure);
  CHECK(bad.failure->severity == Severity::error);
  CHECK(bad.failure->code == "singular_system");
  CHECK(bad.failure->subject == "case 2");
  CHECK(bad.failure->message == "case 2: singular Z at 0.5 rad/s");

  const CaseOutcome<int> input = run_case<int>("case 3", []() -> int { throw InputError("f.json", "/a", "bad"); });
  REQUIRE(input.failure);
  CHECK(input.failure->code == "bad_input");

  // Anything else is a bug, not a case failure: it propagates.
  CHECK_THROWS_AS(run_case<int>("case 4", []() -> int { throw std::logic_error("bug"); }), std::logic_error);
}
