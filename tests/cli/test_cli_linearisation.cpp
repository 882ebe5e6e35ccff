// --linearisation and --maxima through the CLI (docs/linearisation.md §7, §8): the JSON states the
// method used, the options change the answer where they should (and only there), batch takes them
// with --full only; the library's response JSON carries non-convergence as its Diagnostic.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "moorspec/response/berth_case.hpp"
#include "run_cli.hpp"
#include "test_paths.hpp"

using moorspec::test::run_cli;
using moorspec::test::slurp;
using moorspec::test::source_path;

namespace {

/// --maxima changes only how the maxima are taken: the stds are the same computation in both runs,
/// printed with 17 significant digits: equal to round-off.
constexpr double kSameStdRel = 1e-12;

nlohmann::json response_json(const std::string& extra) {
  std::string out, err;
  const std::string design = source_path("designs/withnell-bay/design.json");
  REQUIRE(run_cli("response " + design + " --hs 1 --tp 12 --direction 200 --no-drift --json " + extra, &out, &err) == 0);
  return nlohmann::json::parse(out);
}

}  // namespace

TEST_CASE("response --linearisation / --maxima: stated in the JSON, acting on forces' maxima", "[cli][linearisation]") {
  const auto def = response_json("");
  CHECK(def["linearisation"]["method"] == "tangent");
  CHECK(def["linearisation"]["maxima"] == "element_law");
  const auto gauss = response_json("--maxima gaussian-force");
  CHECK(gauss["linearisation"]["maxima"] == "gaussian_force");
  const auto eq = response_json("--linearisation equivalent");
  CHECK(eq["linearisation"]["method"] == "equivalent");
  CHECK(eq["linearisation"]["converged"] == true);
  CHECK(eq["linearisation"]["iterations"].get<int>() >= 1);
  // The maxima option changes the line maxima, not the stds or the motions.
  REQUIRE(def["lines"].size() == gauss["lines"].size());
  bool some_line_differs = false;
  for (std::size_t i = 0; i < def["lines"].size(); ++i) {
    CHECK(def["lines"][i]["std_t"].get<double>() == Approx(gauss["lines"][i]["std_t"].get<double>()).epsilon(kSameStdRel));
    some_line_differs = some_line_differs || std::abs(def["lines"][i]["max_3h_t"].get<double>() -
                                                      gauss["lines"][i]["max_3h_t"].get<double>()) > 1e-3;
  }
  CHECK(some_line_differs);
  CHECK(def["motions"]["sway"]["std"].get<double>() == Approx(gauss["motions"]["sway"]["std"].get<double>()).epsilon(kSameStdRel));
}

TEST_CASE("batch: --maxima on the fast and full paths, --linearisation with --full only", "[cli][linearisation]") {
  const std::string design = source_path("designs/withnell-bay/design.json");
  const std::string cases = "/tmp/moorspec_lin_cases_" + std::to_string(getpid()) + ".csv";
  std::ofstream(cases) << "id,hs_m,tp_s,gamma,direction_deg,spreading,water_level_m,loading_pct\none,0.6,13,3.3,195,none,0,50\n";
  const std::string out_file = "/tmp/moorspec_lin_batch_" + std::to_string(getpid()) + ".json";
  std::string out, err;
  auto fast = [&](const std::string& maxima) {
    REQUIRE(run_cli("batch " + design + " --cases " + cases + maxima + " --quiet --out " + out_file, &out, &err) == 0);
    return nlohmann::json::parse(slurp(out_file));
  };
  const auto law = fast(""), gauss = fast(" --maxima gaussian-force");
  CHECK(law["model"].get<std::string>().find("through the element laws") != std::string::npos);
  CHECK(gauss["model"].get<std::string>().find("Gaussian-force") != std::string::npos);
  // The option acts on the line maxima of the fast path (the default is response's).
  const auto a = law["cases"][0]["lines_pct_wll"], b = gauss["cases"][0]["lines_pct_wll"];
  REQUIRE(a.size() == b.size());
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) differs = differs || std::abs(a[i].get<double>() - b[i].get<double>()) > 1e-3 * b[i].get<double>();
  CHECK(differs);
  CHECK(run_cli("batch " + design + " --cases " + cases + " --linearisation equivalent --quiet --out " + out_file, &out, &err) == 2);
  CHECK(err.find("--linearisation") != std::string::npos);
  REQUIRE(run_cli("batch " + design + " --cases " + cases + " --full --linearisation equivalent --quiet --out " + out_file,
                  &out, &err) == 0);
}

TEST_CASE("equivalent linearisation not converged: its Diagnostic is in the response JSON", "[cli][linearisation]") {
  moorspec::response::CaseRequest request;
  request.design_path = source_path("designs/withnell-bay/design.json");
  request.hydro = source_path("hydro");
  request.require_database = true;
  const auto c = moorspec::response::prepare_case(request);
  const auto sea = moorspec::waves::sea_state_from_parameters(1.0, 12.0, 3.3, 200.0, "none");
  moorspec::response::ResponseOptions o;
  o.low_frequency = false;
  o.linearisation.method = moorspec::response::MooringLinearisation::equivalent;
  o.linearisation.max_iterations = 1;  // one pass cannot meet the 0.5 % tolerance from the tangent start
  const auto r = moorspec::response::run_response_case(c, sea, o);
  const nlohmann::json j = moorspec::response::to_json(c, sea, r);
  CHECK(j["linearisation"]["converged"] == false);
  bool found = false;
  for (const auto& d : j["diagnostics"]) found = found || d["code"] == "equivalent_linearisation_not_converged";
  CHECK(found);
}
