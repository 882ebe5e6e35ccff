// Report building blocks without a browser: kind dispatch, the SVG writer, the berth plan.
#include <catch2/catch.hpp>

#include "moorspec/report/report.hpp"
#include "moorspec/report/svg.hpp"
#include <filesystem>

#include "moorspec/response/berth_case.hpp"
#include "run_cli.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::report;

/// The report's document and the CLI's JSON come from the same library call; the JSON prints 17
/// significant digits: equal to round-off.
constexpr double kSameCallThroughJsonRel = 1e-12;

TEST_CASE("result kinds: the kind key, legacy keys, unknown kinds") {
  CHECK(result_kind({{"kind", "batch"}}, "x.json") == "batch");
  CHECK(result_kind({{"motions", 1}, {"natural_periods_s", 1}, {"lines", 1}}, "x.json") == "response");
  CHECK(result_kind({{"mooring_stiffness", 1}, {"equilibrium", 1}}, "x.json") == "static");
  CHECK(result_kind({{"table", 1}, {"line_ids", 1}}, "x.json") == "tide");
  CHECK(result_kind({{"kind", "optimise"}}, "x.json") == "optimise");
  CHECK(result_kind({{"vary", "k66"}, {"points", 1}}, "x.json") == "sweep");
  CHECK(result_kind({{"baseline", 1}, {"optimised", 1}, {"variables", 1}}, "x.json") == "optimise");
  CHECK(result_kind({{"diagnosis", 1}, {"periods", 1}, {"errors_baseline", 1}}, "x.json") == "validate");
  CHECK(result_kind({{"headings", 1}, {"omega_rad_s", 1}, {"equation", 1}}, "x.json") == "rao");
  CHECK_THROWS_AS(result_kind({{"kind", "simulate"}}, "x.json"), InputError);
  CHECK_THROWS_AS(result_kind(nlohmann::json::array(), "x.json"), InputError);
  try {
    result_kind({{"kind", "simulate"}}, "x.json");
  } catch (const InputError& e) {
    const std::string m = e.what();
    CHECK(m.find("x.json") != std::string::npos);
    for (const auto& k : report_kinds()) CHECK(m.find(k) != std::string::npos);
  }
}

TEST_CASE("nice ticks cover the range with 1-2-2.5-5 steps; XML is escaped") {
  const auto t = nice_ticks(0.0, 0.93);
  REQUIRE(t.size() >= 4);
  CHECK(t.front() == Approx(0.0));
  CHECK(t.back() >= 0.8);
  CHECK(t[1] - t[0] == Approx(0.2));
  CHECK(xml_escape("a<b & \"c\"") == "a&lt;b &amp; &quot;c&quot;");
  const std::string svg = line_plot({{"s<1>", {0, 1, 2}, {0, 1, 4}, "", false}}, {"T", "x [m]", "y [s]", false, 600, 300});
  CHECK(svg.find("s&lt;1&gt;") != std::string::npos);
  CHECK(svg.find("class=\"axis-title\"") != std::string::npos);
  CHECK(svg.find("x [m]") != std::string::npos);
}

TEST_CASE("a static result with a relative design path draws the berth plan with 16 labelled lines") {
  nlohmann::json r = {{"kind", "static"}, {"design", "designs/withnell-bay/design.json"}, {"water_level_m", 0.0},
                      {"loading_pct", 50.0}, {"lines", nlohmann::json::array()}, {"fenders", nlohmann::json::array()}};
  ReportOptions o;
  o.design_search_dirs = {test::source_path("")};
  const std::string html = render_report(r, "/tmp/elsewhere/result.json", o);
  CHECK(html.find("class=\"plot berth-plan\"") != std::string::npos);
  std::size_t labels = 0;
  for (std::size_t p = html.find("class=\"line-label\""); p != std::string::npos; p = html.find("class=\"line-label\"", p + 1)) ++labels;
  CHECK(labels == 16);
  CHECK(html.find("design file not readable") == std::string::npos);
  o.design_search_dirs.clear();
  const std::string without = render_report(r, "/tmp/elsewhere/result.json", o);
  if (!std::filesystem::exists("designs/withnell-bay/design.json")) CHECK(without.find("design file not readable") != std::string::npos);
}

TEST_CASE("utilisation colours: green at 0, red at 100 %, dark red above") {
  CHECK(utilisation_colour(0.0) == "#00be00");
  CHECK(utilisation_colour(1.0) == "#e60000");
  CHECK(utilisation_colour(1.2) == "#7f0000");
  CHECK(utilisation_colour(std::nan("")) == "#888888");
}

TEST_CASE("report --design runs the same case as `moorspec response --json --spectra` and adds RAOs at the sea's direction") {
  const std::string design = test::source_path("designs/withnell-bay/design.json");
  std::string out, err;
  REQUIRE(test::run_cli("response " + design + " --hs 0.6 --tp 13 --direction 200 --json --spectra", &out, &err) == 0);
  const nlohmann::json cli = nlohmann::json::parse(out);
  response::CaseRequest q;
  q.design_path = design;
  q.require_database = true;
  const response::BerthCase c = response::prepare_case(q);
  const auto sea = waves::sea_state_from_parameters(0.6, 13, 3.3, 200, "none");
  const nlohmann::json doc = response_document(c, sea);
  CHECK(doc["kind"] == "response");
  REQUIRE(doc["lines"].size() == cli["lines"].size());
  for (std::size_t i = 0; i < cli["lines"].size(); ++i) {
    INFO("line " << i + 1);
    // The same library call: equal to the printed digits (the CLI's JSON has 17 significant).
    CHECK(doc["lines"][i]["max_3h_t"].get<double>() == Approx(cli["lines"][i]["max_3h_t"].get<double>()).epsilon(kSameCallThroughJsonRel));
  }
  CHECK(doc["spectra"]["wave_frequency"].contains("line 1"));
  REQUIRE(doc["raos"]["headings"].size() == 1);
  CHECK(doc["raos"]["headings"][0]["direction_deg"].get<double>() == Approx(200.0));
  CHECK(result_kind(doc["raos"], "raos") == "rao");
  // The RAO's sway amplitude at the lowest frequency tends to the quasi-static offset per metre of
  // wave, finite and positive; the page has the RAO plots.
  const auto sway = doc["raos"]["headings"][0]["sway"]["amplitude"].get<std::vector<double>>();
  CHECK(std::isfinite(sway.front()));
  const std::string html = render_report(doc, "doc.json");
  CHECK(html.find("RAOs, direction 200.0 deg") != std::string::npos);
  CHECK(html.find("Low-frequency (slow-drift) motion spectra") != std::string::npos);
}

TEST_CASE("a sea of two systems gets the wave-systems table with each system's shares") {
  const std::string design = test::source_path("designs/product-tanker/design.json");
  const std::string sea = test::source_path("designs/product-tanker/sea-swell-windsea.json");
  // Its own databases: ctest's MOORSPEC_HYDRO points at the Withnell Bay set and comes first.
  const std::string hydro = " --hydro " + test::source_path("designs/product-tanker/hydro");
  std::string out, err;
  REQUIRE(test::run_cli("response " + design + hydro + " --sea " + sea + " --json", &out, &err) == 0);
  const nlohmann::json r = nlohmann::json::parse(out);
  REQUIRE(r["components"].size() == 2);
  const std::string html = render_report(r, "two-systems.json");
  CHECK(html.find("<h2>Wave systems</h2>") != std::string::npos);
  for (const auto& c : r["components"]) {
    const std::string label = c["label"].get<std::string>();
    INFO(label);
    CHECK(html.find(label + ": wave-frequency variance [%]") != std::string::npos);
    // The surge share as the table prints it (one decimal), next to the row's name.
    const std::string share = fmt(c["quantities"]["surge"]["share_wave_frequency_variance_pct"].get<double>(), 1);
    CHECK(html.find(share) != std::string::npos);
  }
  // A single-system sea has no such table (its shares are 100 % by definition).
  REQUIRE(test::run_cli("response " + design + hydro + " --hs 1 --tp 12 --direction 180 --json", &out, &err) == 0);
  CHECK(render_report(nlohmann::json::parse(out), "one.json").find("Wave systems") == std::string::npos);
}

TEST_CASE("sweep and optimise reports state the linearisation and the maxima their results record") {
  ReportOptions o;
  nlohmann::json points = nlohmann::json::array();
  points.push_back({{"value", 2.0}, {"failure", "not evaluated (report test)"}});
  points.push_back({{"value", 4.0}, {"failure", "not evaluated (report test)"}});
  const nlohmann::json sweep = {{"kind", "sweep"},        {"vary", "k66"},           {"unit", "GN m/rad"},
                                {"points", points},       {"linearisation", "equivalent"}, {"maxima", "element_law"}};
  const std::string html_sweep = render_report(sweep, "/tmp/sweep.json", o);
  CHECK(html_sweep.find("class=\"linearisation\"") != std::string::npos);
  CHECK(html_sweep.find("equivalent (Gaussian) linearisation") != std::string::npos);
  CHECK(html_sweep.find("through the element laws") != std::string::npos);
  const nlohmann::json optimise = {{"kind", "optimise"},
                                   {"baseline", nlohmann::json::object()},
                                   {"optimised", nlohmann::json::object()},
                                   {"variables", nlohmann::json::array()},
                                   {"linearisation", "tangent"},
                                   {"maxima", "gaussian_force"},
                                   {"linearisation_not_converged_evaluations", 3}};
  const std::string html_optimise = render_report(optimise, "/tmp/optimise.json", o);
  CHECK(html_optimise.find("tangent linearisation at the static mean") != std::string::npos);
  CHECK(html_optimise.find("of the linearised force taken Gaussian") != std::string::npos);
  CHECK(html_optimise.find("3 evaluations did not converge") != std::string::npos);
  // A result from before the keys were recorded: no paragraph rather than a guess.
  nlohmann::json old = sweep;
  old.erase("linearisation");
  old.erase("maxima");
  CHECK(render_report(old, "/tmp/sweep.json", o).find("class=\"linearisation\"") == std::string::npos);
}
