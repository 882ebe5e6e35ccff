// Criteria files (every criterion with its source and clause) and the measures of a case.
#include <catch2/catch.hpp>

#include "moorspec/criteria/criteria.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::criteria;

namespace {

/// A maximum set to exactly the WLL gives 100 % through one sum and one ratio: round-off.
constexpr double kUtilisationRoundOffRel = 1e-12;

std::string message_of(const std::string& text) {
  try {
    read_criteria(JsonView(parse_json_text(text, "crit.json"), "crit.json"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kGood = R"J({"criteria": [{"id": "lines", "measure": "line_utilisation_pct_wll", "limit": 100, "unit": "%",
  "source": "OCIMF MEG4 (2018)", "clause": "WLL"}]})J";

}  // namespace

TEST_CASE("the Withnell criteria file reads, every criterion with a source and clause") {
  const CriteriaSet set = read_criteria_file(test::source_path("designs/withnell-bay/criteria.json"));
  REQUIRE(set.criteria.size() >= 4);
  for (const auto& c : set.criteria) {
    CHECK(!c.source.empty());
    CHECK(!c.clause.empty());
    CHECK(c.unit == unit_of(c.measure));
  }
  CHECK(message_of(kGood).empty());
}

TEST_CASE("a criterion without a source, with a wrong unit or an unknown measure is bad input") {
  const std::string no_source = R"J({"criteria": [{"id": "lines", "measure": "line_utilisation_pct_wll", "limit": 100, "unit": "%", "clause": "WLL"}]})J";
  const std::string m1 = message_of(no_source);
  CHECK(m1.find("crit.json") != std::string::npos);
  CHECK(m1.find("source") != std::string::npos);
  const std::string blank = R"J({"criteria": [{"id": "a", "measure": "yaw_peak_to_peak_deg", "limit": 2, "unit": "deg", "source": " ", "clause": "x"}]})J";
  CHECK(message_of(blank).find("source") != std::string::npos);
  const std::string unit = R"J({"criteria": [{"id": "a", "measure": "yaw_peak_to_peak_deg", "limit": 2, "unit": "rad", "source": "P", "clause": "x"}]})J";
  CHECK(message_of(unit).find("deg") != std::string::npos);
  const std::string measure = R"J({"criteria": [{"id": "a", "measure": "yaw_pp", "limit": 2, "unit": "deg", "source": "P", "clause": "x"}]})J";
  CHECK(message_of(measure).find("unknown measure") != std::string::npos);
  const std::string no_clause = R"J({"criteria": [{"id": "a", "measure": "yaw_peak_to_peak_deg", "limit": 2, "unit": "deg", "source": "P"}]})J";
  CHECK(message_of(no_clause).find("clause") != std::string::npos);
  const std::string dup = R"J({"criteria": [{"id": "a", "measure": "yaw_peak_to_peak_deg", "limit": 2, "unit": "deg", "source": "P", "clause": "x"},
                                           {"id": "a", "measure": "roll_peak_to_peak_deg", "limit": 2, "unit": "deg", "source": "P", "clause": "x"}]})J";
  CHECK(message_of(dup).find("unique") != std::string::npos);
  const std::string zero = R"J({"criteria": [{"id": "a", "measure": "yaw_peak_to_peak_deg", "limit": 0, "unit": "deg", "source": "P", "clause": "x"}]})J";
  CHECK(message_of(zero).find("positive") != std::string::npos);
}

TEST_CASE("case measures: line utilisation against the MEG4 WLL of the governing segment, motions as stated") {
  Design design = load_design(test::source_path("designs/withnell-bay/design.json"));
  set_lengths_from_pretension(design);
  const Equilibrium eq = solve_equilibrium(MooringModel(design, BerthCondition{}));
  const auto qs = response::standard_quantities(design, eq, {response::manifold_point(design, eq.loading)});
  std::vector<QuantityExtreme> ex(qs.size());
  // Line 3 gets a 3-h maximum that puts it at exactly its WLL; yaw a 1 deg maximum.
  int line3 = -1;
  for (std::size_t i = 0; i < qs.size(); ++i) {
    ex[i].mean = qs[i].mean;
    if (qs[i].kind == response::QuantityKind::line && qs[i].index == 2) {
      line3 = static_cast<int>(i);
      ex[i].max_3h = design.lines[2].working_load_limit_N() - qs[i].mean;
    }
    if (qs[i].name == "yaw") ex[i].max_3h = units::to_rad(1.0);
    if (qs[i].name == "manifold.x") ex[i].max_3h = 0.4;
    if (qs[i].name == "manifold.y") ex[i].max_3h = 0.3;
  }
  REQUIRE(line3 >= 0);
  const CaseMeasures m = case_measures(design, qs, ex);
  CHECK(m.worst_line == 2);
  CHECK(m.line_utilisation_pct_wll[2] == Approx(100.0).epsilon(kUtilisationRoundOffRel));
  CHECK(m.at(Measure::line_utilisation_pct_wll) == Approx(100.0).epsilon(kUtilisationRoundOffRel));
  // The WLL is 50 % (synthetic) or 55 % (steel) of an MBL: the % MBL follows.
  const double fraction = design.lines[2].working_load_limit_N() / design.lines[2].mbl_N();
  CHECK((fraction == Approx(0.5) || fraction == Approx(0.55)));
  CHECK(m.at(Measure::yaw_peak_to_peak_deg) == Approx(2.0));
  CHECK(m.at(Measure::manifold_surge_peak_to_peak_m) == Approx(0.8));
  CHECK(m.at(Measure::manifold_sway_zero_to_peak_m) == Approx(0.3));
  CriteriaSet set = read_criteria_file(test::source_path("designs/withnell-bay/criteria.json"));
  const auto r = evaluate(set, m);
  for (std::size_t i = 0; i < set.criteria.size(); ++i) {
    if (set.criteria[i].measure == Measure::line_utilisation_pct_wll) CHECK(r[i].pass);  // 100 <= 100
    if (set.criteria[i].measure == Measure::yaw_peak_to_peak_deg) CHECK(r[i].pass == (2.0 <= set.criteria[i].limit));
  }
  ex[static_cast<std::size_t>(line3)].max_3h *= 1.01;
  const auto r2 = evaluate(set, case_measures(design, qs, ex));
  for (std::size_t i = 0; i < set.criteria.size(); ++i)
    if (set.criteria[i].measure == Measure::line_utilisation_pct_wll) CHECK(!r2[i].pass);
}
