// The validation report's warnings are structured diagnostics (docs/diagnostics.md): `--json` keeps
// `warnings` (the messages) and adds `diagnostics` (code, subject, value, limit, unit), for the
// whole run and per period.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "moorspec/validation/diagnosis.hpp"

using namespace moorspec;
using namespace moorspec::validation;

TEST_CASE("validation JSON carries warnings as messages and as diagnostics") {
  ValidationResult r;
  r.campaign = "test";
  r.warnings.push_back(warning("candidate_range_trimmed", "candidate pretension",
                               "candidate pretension range trimmed to [0.6, 1.3]", 7, 8, "nodes"));
  PeriodReport p;
  p.id = "jul21";
  p.status = "used";
  p.warnings.push_back(warning("reference_inputs_failed", "period jul21", "period jul21: failed"));
  r.periods.push_back(p);
  const nlohmann::json j = validation_json(r);
  REQUIRE(j["warnings"].size() == 1);
  CHECK(j["warnings"][0] == "candidate pretension range trimmed to [0.6, 1.3]");
  REQUIRE(j["diagnostics"].size() == 1);
  CHECK(j["diagnostics"][0]["code"] == "candidate_range_trimmed");
  CHECK(j["diagnostics"][0]["subject"] == "candidate pretension");
  CHECK(j["diagnostics"][0]["value"] == 7);
  CHECK(j["diagnostics"][0]["limit"] == 8);
  CHECK(j["diagnostics"][0]["unit"] == "nodes");
  CHECK(j["periods"][0]["warnings"][0] == "period jul21: failed");
  CHECK(j["periods"][0]["diagnostics"][0]["code"] == "reference_inputs_failed");
}
