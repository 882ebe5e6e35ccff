// moorspec optimise / sweep / yaw-fit end to end with small budgets, and their bad input (exit 2).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"
#include "test_paths.hpp"

using namespace moorspec;

namespace {

const std::string kDesign = test::source_path("designs/withnell-bay/design.json");
const std::string kSeas = test::source_path("designs/withnell-bay/swell-seas.json");

std::string write_temp(const std::string& name, const nlohmann::json& j) {
  const std::string path = "/tmp/moorspec_test_optimise_" + name + ".json";
  std::ofstream(path) << j.dump(1);
  return path;
}

nlohmann::json small_spec() {
  return nlohmann::json::parse(R"({
    "variables": [{"name": "group:breast fwd.stiffness_scale", "lower": 0.5, "upper": 2.0},
                  {"name": "group:breast aft.stiffness_scale", "lower": 0.5, "upper": 2.0}],
    "objective": {"terms": [{"quantity": "line_max_3h_t", "groups": ["breast fwd", "breast aft"]}]},
    "constraints": {"working_load_limit": false,
                    "static_offsets": {"water_levels_m": [-1.89, 1.78], "loadings_pct": [0, 100],
                                       "manifold_sway_m": 1.0, "source": "test allowance"}},
    "algorithm": {"global": "direct-l", "local": "cobyla", "max_evaluations": 40, "seed": 3}})");
}

std::string optimise(const nlohmann::json& spec, const std::string& name, std::string* out, std::string* err,
                     const std::string& extra = "") {
  const std::string path = write_temp(name, spec);
  return std::to_string(test::run_cli("optimise " + kDesign + " --spec " + path + " --seas " + kSeas + " --out /tmp/moorspec_test_optimised_" +
                                          name + ".json --json --quiet " + extra,
                                      out, err));
}

}  // namespace

TEST_CASE("optimise lowers the worst breast-line maximum, meets every constraint, and writes a design that response reads") {
  std::string out, err;
  // With the maxima through the line laws (as `response`), the design's aft breast line 12 is at
  // 133 % of its WLL in the Tp 18 s, 200 deg swell: the two breast stiffness scales alone cannot
  // bring it under, and the optimiser says so. The run below leaves the WLL out.
  auto with_wll = small_spec();
  with_wll["constraints"]["working_load_limit"] = true;
  REQUIRE(optimise(with_wll, "wll", &out, &err) == "2");
  CHECK(err.find("no design found within the bounds meets \"working load limit (dynamic)\"") != std::string::npos);
  REQUIRE(optimise(small_spec(), "ok", &out, &err) == "0");
  const auto j = nlohmann::json::parse(out);
  const double before = j["baseline"]["objective"]["terms"][0]["value"];
  const double after = j["optimised"]["objective"]["terms"][0]["value"];
  INFO("worst breast-line expected 3-h max " << before << " -> " << after << " t");
  CHECK(after < before);
  for (const auto& c : j["optimised"]["constraints"]) CHECK(c["satisfied"].get<bool>());
  CHECK(j["evaluations"].get<int>() <= 40);
  CHECK(j["history"].size() == static_cast<std::size_t>(j["evaluations"].get<int>() - 1));
  CHECK(j["optimised"]["natural_periods_s"].contains("yaw"));
  CHECK(j["maxima"] == "element_law");  // as `response` (docs/linearisation.md §8)

  // The written design is an ordinary design: `response` at its defaults (element-law maxima, slow
  // and mean drift) over the same six sea states reproduces the optimiser's worst breast maximum.
  // Tolerance: the evaluator's fixed grid against response's refined grid, sigma within 1e-3 and
  // the maxima following sigma with an elasticity of at most 2 (measured 1.6 in
  // tests/optimise/test_spectral_evaluator: "the evaluator's element-law maxima ..."), so 2e-3;
  // plus, against the default, the first-order-only difference (slow and mean drift), which the
  // optimiser leaves out: measured here as default minus --no-drift and bounded by 1 %.
  constexpr double kGridMaximaRelTol = 2e-3;
  constexpr double kFirstOrderOnlyRelTol = 0.01;
  double breast_default = 0, breast_no_drift = 0;
  const auto seas = nlohmann::json::parse(test::slurp(kSeas))["sea_states"];
  REQUIRE(seas.size() == 6);
  for (const auto& sea : seas)
    for (const bool no_drift : {false, true}) {
      std::string rout;
      const std::string args = " --hs " + std::to_string(sea["hs_m"].get<double>()) + " --tp " + std::to_string(sea["tp_s"].get<double>()) +
                               " --gamma " + std::to_string(sea["gamma"].get<double>()) + " --direction " +
                               std::to_string(sea["direction_deg"].get<double>()) + (no_drift ? " --no-drift" : "") + " --json";
      REQUIRE(test::run_cli("response /tmp/moorspec_test_optimised_ok.json" + args, &rout) == 0);
      const auto r = nlohmann::json::parse(rout);
      REQUIRE(r["lines"].size() == j["optimised"]["lines_worst_over_sea_states"].size());
      for (std::size_t i = 0; i < r["lines"].size(); ++i) {
        const std::string group = j["optimised"]["lines_worst_over_sea_states"][i]["group"];
        if (group.find("breast") == std::string::npos) continue;
        double& worst = no_drift ? breast_no_drift : breast_default;
        worst = std::max(worst, r["lines"][i]["max_3h_t"].get<double>());
      }
    }
  WARN("optimised design, worst breast-line expected 3-h max: optimiser " << after << " t, response --no-drift "
       << breast_no_drift << " t, response (default) " << breast_default << " t");
  CHECK(std::abs(breast_no_drift - after) <= kGridMaximaRelTol * after);
  CHECK(std::abs(breast_default - breast_no_drift) <= kFirstOrderOnlyRelTol * after);
  CHECK(std::abs(breast_default - after) <= (kGridMaximaRelTol + kFirstOrderOnlyRelTol) * after);
  REQUIRE(test::run_cli("tide /tmp/moorspec_test_optimised_ok.json --json") == 0);
}

TEST_CASE("optimise --linearisation equivalent: the objective is response --linearisation equivalent's") {
  std::string out, err;
  REQUIRE(optimise(small_spec(), "equivalent", &out, &err, "--linearisation equivalent") == "0");
  const auto j = nlohmann::json::parse(out);
  CHECK(j["linearisation"] == "equivalent");
  CHECK(j["linearisation_not_converged_evaluations"] == 0);
  REQUIRE(j["optimised"]["linearisation_iterations"].size() == 6);
  for (const auto& n : j["optimised"]["linearisation_iterations"]) CHECK(n.get<int>() > 1);  // it iterated
  CHECK(j["optimised"]["linearisation_converged"].get<bool>());
  const double after = j["optimised"]["objective"]["terms"][0]["value"];
  // The written design through `response --linearisation equivalent --no-drift` (the optimiser's
  // first-order case) over the six sea states: the worst breast maximum to the grids' bound, 2e-3
  // as in the test above (the equivalent comparison in test_spectral_evaluator measured an
  // elasticity of 1.64 and sigma within 2.2e-4).
  constexpr double kGridMaximaRelTol = 2e-3;
  double breast = 0;
  const auto seas = nlohmann::json::parse(test::slurp(kSeas));
  REQUIRE(seas["sea_states"].size() == 6);
  for (const auto& sea : seas["sea_states"]) {
    std::string rout;
    REQUIRE(test::run_cli("response /tmp/moorspec_test_optimised_equivalent.json --linearisation equivalent --no-drift --hs " +
                              std::to_string(sea["hs_m"].get<double>()) + " --tp " + std::to_string(sea["tp_s"].get<double>()) +
                              " --gamma " + std::to_string(sea["gamma"].get<double>()) + " --direction " +
                              std::to_string(sea["direction_deg"].get<double>()) + " --json",
                          &rout) == 0);
    const auto r = nlohmann::json::parse(rout);
    for (std::size_t i = 0; i < r["lines"].size(); ++i)
      if (j["optimised"]["lines_worst_over_sea_states"][i]["group"].get<std::string>().find("breast") != std::string::npos)
        breast = std::max(breast, r["lines"][i]["max_3h_t"].get<double>());
  }
  WARN("equivalent: worst breast-line expected 3-h max, optimiser " << after << " t, response --linearisation equivalent "
       "--no-drift " << breast << " t");
  CHECK(std::abs(breast - after) <= kGridMaximaRelTol * after);
}

TEST_CASE("the written design's relative hydro field leads to the same database from its new directory") {
  namespace fs = std::filesystem;
  const fs::path dir = "/tmp/moorspec_test_optimise_elsewhere/deeper";
  fs::create_directories(dir);
  const std::string spec = write_temp("elsewhere", small_spec());
  std::string out, err;
  REQUIRE(test::run_cli("optimise " + kDesign + " --spec " + spec + " --seas " + kSeas + " --out " + (dir / "new.json").string() +
                            " --quiet",
                        &out, &err) == 0);
  const auto d = nlohmann::json::parse(test::slurp((dir / "new.json").string()));
  const auto original = nlohmann::json::parse(test::slurp(kDesign));
  REQUIRE(original["hydro"].is_string());
  REQUIRE(fs::path(original["hydro"].get<std::string>()).is_relative());  // the case this is about
  const fs::path written = d["hydro"].get<std::string>();
  INFO("hydro field " << original["hydro"] << " -> " << written);
  CHECK(written.is_relative());
  CHECK(fs::equivalent(dir / written, fs::path(kDesign).parent_path() / original["hydro"].get<std::string>()));
  // And `response` finds it by the design field alone (MOORSPEC_HYDRO, set by ctest, comes first).
  const char* env = std::getenv("MOORSPEC_HYDRO");
  const std::string saved = env ? env : "";
  unsetenv("MOORSPEC_HYDRO");
  const int status = test::run_cli("response " + (dir / "new.json").string() + " --hs 0.5 --tp 16 --direction 198 --json", &out, &err);
  if (env) setenv("MOORSPEC_HYDRO", saved.c_str(), 1);
  CHECK(status == 0);
  INFO(err);
}

TEST_CASE("optimise bad input: clear messages, exit 2") {
  std::string out, err;
  auto spec = small_spec();
  spec["variables"][0]["lower"] = 2.0;  // lower >= upper
  CHECK(optimise(spec, "bounds", &out, &err) == "2");
  CHECK(err.find("infeasible bounds") != std::string::npos);

  spec = small_spec();
  spec["variables"][0]["name"] = "group:breast middle.stiffness_scale";
  CHECK(optimise(spec, "group", &out, &err) == "2");
  CHECK(err.find("unknown line group \"breast middle\"") != std::string::npos);

  spec = small_spec();
  spec["variables"][0]["name"] = "group:head.colour";
  CHECK(optimise(spec, "property", &out, &err) == "2");
  CHECK(err.find("unknown property \"colour\"") != std::string::npos);

  spec = small_spec();
  spec["variables"].push_back({{"name", "group:head.tail_type"}, {"choices", {"tail-64mm", "tail-96mm"}}});
  CHECK(optimise(spec, "catalogue", &out, &err) == "2");
  CHECK(err.find("no line type \"tail-96mm\"") != std::string::npos);

  // A constraint no design within the bounds can meet: says which and by how much.
  spec = small_spec();
  spec["constraints"]["static_offsets"]["manifold_sway_m"] = 0.01;
  CHECK(optimise(spec, "impossible", &out, &err) == "2");
  CHECK(err.find("no design found within the bounds meets \"static manifold sway offset") != std::string::npos);
  CHECK(err.find("against the limit 0.01 m") != std::string::npos);

  // Empty sea-state set.
  const std::string empty = write_temp("empty_seas", nlohmann::json{{"sea_states", nlohmann::json::array()}});
  const std::string sp = write_temp("spec_for_empty", small_spec());
  CHECK(test::run_cli("optimise " + kDesign + " --spec " + sp + " --seas " + empty + " --out /tmp/x.json --quiet", &out, &err) == 2);
  CHECK(err.find("empty") != std::string::npos);

  // Unknown algorithm.
  spec = small_spec();
  spec["algorithm"]["global"] = "simulated-annealing";
  CHECK(optimise(spec, "algorithm", &out, &err) == "2");
  CHECK(err.find("expected none, direct-l, crs2 or isres") != std::string::npos);
}

TEST_CASE("discrete choices are enumerated: a catalogue tail and the line count") {
  std::string out, err;
  auto spec = nlohmann::json::parse(R"({
    "catalogue": {"line_types": {"tail-80mm": {"material": "synthetic", "mbl_t": 240,
                   "load_pct_mbl": [0, 10, 20, 40, 60, 80, 100], "strain_pct": [0, 2.5, 4.2, 6.0, 7.8, 9.5, 11.0]}}},
    "variables": [{"name": "group:breast aft.tail_type", "choices": ["tail-64mm", "tail-80mm"]},
                  {"name": "group:breast aft.line_count", "lower": 2, "upper": 3},
                  {"name": "group:breast aft.tail_length_m", "lower": 8, "upper": 20}],
    "objective": {"terms": [{"quantity": "line_max_3h_t", "groups": ["breast aft"], "over_sea_states": "expected"}]},
    "constraints": {"working_load_limit": false},
    "algorithm": {"global": "none", "local": "bobyqa", "max_evaluations": 41}})");
  // (WLL off: no breast-aft choice here brings line 12 under its WLL in the Tp 18 s swell with the
  // element-law maxima, least-violating 113 %; the test is of the enumeration.)
  REQUIRE(optimise(spec, "discrete", &out, &err) == "0");
  const auto j = nlohmann::json::parse(out);
  CHECK(j["algorithm"]["discrete_combinations"] == 4);
  CHECK(j["variables"][1]["baseline"] == 3);
  // The written design has the chosen count of breast aft lines and the chosen tail type.
  const auto d = nlohmann::json::parse(test::slurp("/tmp/moorspec_test_optimised_discrete.json"));
  int count = 0;
  for (const auto& l : d["lines"])
    if (l["group"] == "breast aft") {
      ++count;
      CHECK(l["segments"][1]["type"] == j["variables"][0]["optimised"]);
    }
  CHECK(count == j["variables"][1]["optimised"].get<int>());
}

TEST_CASE("sweep shows the yaw resonance moving to softer k66 for longer swell") {
  double previous_peak = 1e9;
  for (int tp : {14, 16, 18}) {
    std::string out;
    REQUIRE(test::run_cli("sweep " + kDesign + " --vary k66 --from 40 --to 200 --steps 33 --hs 0.5 --tp " + std::to_string(tp) +
                              " --direction 198 --json",
                          &out) == 0);
    const auto j = nlohmann::json::parse(out);
    const double k_peak = j["yaw_peak"]["value"];
    INFO("Tp " << tp << " s: yaw maximum at k66 " << k_peak << " GN m/rad, yaw period there " << j["yaw_peak"]["yaw_period_s"]);
    CHECK(k_peak > 40);   // an interior maximum: the resonance, not an end of the range
    CHECK(k_peak < 200);
    CHECK(k_peak < previous_peak);
    previous_peak = k_peak;
  }
  std::string out, err;
  CHECK(test::run_cli("sweep " + kDesign + " --vary group:nowhere.stiffness_scale --from 0.5 --to 2 --steps 3 --hs 0.5 --tp 16", &out, &err) == 2);
  CHECK(err.find("unknown line group") != std::string::npos);
  CHECK(test::run_cli("sweep " + kDesign + " --vary k66 --from 50 --to 150 --steps 1 --hs 0.5 --tp 16", &out, &err) == 2);
  // --linearisation on sweep: printed; k66 set directly does not combine with the equivalent one.
  REQUIRE(test::run_cli("sweep " + kDesign + " --vary lines.stiffness_scale --from 0.6 --to 1.2 --steps 2 --hs 0.5 --tp 16 "
                            "--direction 198 --linearisation equivalent --json",
                        &out, &err) == 0);
  CHECK(nlohmann::json::parse(out)["linearisation"] == "equivalent");
  CHECK(test::run_cli("sweep " + kDesign + " --vary k66 --from 50 --to 150 --steps 3 --hs 0.5 --tp 16 --linearisation equivalent",
                      &out, &err) == 2);
  CHECK(err.find("--linearisation tangent") != std::string::npos);
}

TEST_CASE("yaw-fit on a small box gives a finite C_yaw and rejects Tp <= 8 s") {
  std::string out, err;
  REQUIRE(test::run_cli("yaw-fit " + kDesign + " --depths 15,20 --directions 150,200 --tp 14,18 --json --quiet", &out, &err) == 0);
  const auto j = nlohmann::json::parse(out);
  CHECK(j["runs"].size() == 8);
  CHECK(j["c_yaw"]["mean"].get<double>() > 0);
  CHECK(j["c_yaw"]["min"].get<double>() <= j["c_yaw"]["mean"].get<double>());
  CHECK(test::run_cli("yaw-fit " + kDesign + " --tp 8 --quiet", &out, &err) == 2);
  CHECK(err.find("Tp > 8 s") != std::string::npos);
}

TEST_CASE("sweep --tending retensioned: every variant re-tensioned at the condition, as response") {
  // At +1.5 m laden (the design's reference is 0 m, 50 %) the held and re-tensioned lines differ;
  // the sweep's unscaled point (value 1) must give response --tending's line maxima for each
  // tending, within the evaluator-vs-response grid bound (2e-3, the optimise test above) times the
  // elasticity of element-law maxima to sigma, at most 2 (tests/batch/test_batch.cpp): 4e-3
  // (measured over all 16 lines 2.6e-3 for both tendings, 2026-12-25), and the two tendings must
  // differ by far more than that.
  constexpr double kGridElementMaximaRelTol = 2 * 2e-3;
  constexpr double kTendingDiffersRel = 0.02;  // held vs re-tensioned breast maxima: measured 7 %
  const std::string condition = " --hs 0.5 --tp 16 --water-level 1.5 --loading 100";
  std::vector<double> breast_max;
  for (const char* tending : {"held", "retensioned"}) {
    std::string sweep_out, response_out;
    REQUIRE(test::run_cli("sweep " + kDesign + " --vary 'group:breast fwd.stiffness_scale' --from 0.8 --to 1.2 --steps 3" +
                              condition + " --tending " + tending + " --json --quiet",
                          &sweep_out) == 0);
    REQUIRE(test::run_cli("response " + kDesign + condition + " --tending " + tending + " --json", &response_out) == 0);
    const auto sweep = nlohmann::json::parse(sweep_out);
    const auto response = nlohmann::json::parse(response_out);
    CHECK(sweep["line_tending"] == tending);
    CHECK(response["line_tending"] == tending);
    const auto& point = sweep["points"][1];
    REQUIRE(point["value"].get<double>() == 1.0);
    const auto& lines = response["lines"];
    REQUIRE(point["line_max_3h_t"].size() == lines.size());
    double worst = 0;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const double a = point["line_max_3h_t"][i], b = lines[i]["max_3h_t"];
      worst = std::max(worst, std::abs(a / b - 1));
    }
    INFO(tending << ": sweep vs response line maxima, worst relative " << worst);
    CHECK(worst < kGridElementMaximaRelTol);
    breast_max.push_back(point["breast_max_3h_t"]);
  }
  CHECK(std::abs(breast_max[1] / breast_max[0] - 1) > kTendingDiffersRel);
}
