// Bad input: each case gives a clear message naming the file, JSON path and rule, and the CLI exits 2.
#include <catch2/catch.hpp>

#include <fstream>

#include "moorspec/mooring/statics.hpp"
#include "run_cli.hpp"
#include "small_design.hpp"

using namespace moorspec;

namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/moorspec_bad_" + name + ".json";
  std::ofstream(path) << text;
  return path;
}

// Expects the design to fail to load or solve; returns the message.
std::string failure_message(const nlohmann::json& j, const std::string& name) {
  const std::string path = write_temp(name, j.dump(1));
  try {
    Design d = load_design(path);
    set_lengths_from_pretension(d);
    solve_equilibrium(MooringModel(d, BerthCondition{0.0, 50.0, Vec6::Zero()}));
  } catch (const InputError& e) {
    return e.what();
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

void cli_exits_2(const std::string& path) {
  std::string out, err;
  const int status = test::run_cli("static " + path + " --json", &out, &err);
  CHECK(status == 2);
  CHECK(err.find("moorspec:") != std::string::npos);
  CHECK(std::count(err.begin(), err.end(), '\n') == 1);  // one line
}

}  // namespace

TEST_CASE("malformed JSON names the file and line", "[bad-input]") {
  const std::string path = write_temp("malformed", "{\n \"name\": \"x\",\n \"ship\": {,}\n}");
  try {
    load_design(path);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find(path) != std::string::npos);
    CHECK(std::string(e.what()).find("line 3") != std::string::npos);
  }
  cli_exits_2(path);
}

TEST_CASE("unknown keys, missing fields, wrong units and ranges", "[bad-input]") {
  auto j = test::small_design_json();
  j["ship"]["colour"] = "red";
  std::string m = failure_message(j, "unknown");
  CHECK(m.find("/ship/colour") != std::string::npos);
  CHECK(m.find("unknown key") != std::string::npos);

  j = test::small_design_json();
  j["ship"].erase("beam_m");
  m = failure_message(j, "missing");
  CHECK(m.find("beam_m") != std::string::npos);
  CHECK(m.find("missing") != std::string::npos);

  j = test::small_design_json();
  j["jetty"]["dolphins"][0]["stiffness_kN_per_m"] = -100;
  m = failure_message(j, "negative_stiffness");
  CHECK(m.find("/jetty/dolphins/0/stiffness_kN_per_m") != std::string::npos);
  CHECK(m.find("kN/m") != std::string::npos);

  j = test::small_design_json();
  j["line_types"]["wire"]["mbl_kN"] = -5;
  m = failure_message(j, "negative_mbl");
  CHECK(m.find("/line_types/wire/mbl_kN") != std::string::npos);

  j = test::small_design_json();
  j["ship"]["laden"]["draft_m"] = "deep";
  m = failure_message(j, "draft_type");
  CHECK(m.find("/ship/laden/draft_m") != std::string::npos);
  cli_exits_2("/tmp/moorspec_bad_draft_type.json");
}

TEST_CASE("draft deeper than the water", "[bad-input]") {
  auto j = test::small_design_json();
  j["jetty"]["bottom_level_m"] = -8.0;  // 8 m of water at datum, 9 m draft at 50 %
  const std::string m = failure_message(j, "too_deep");
  CHECK(m.find("draft") != std::string::npos);
  CHECK(m.find("water depth") != std::string::npos);
  cli_exits_2("/tmp/moorspec_bad_too_deep.json");
}

TEST_CASE("fairlead outside the hull", "[bad-input]") {
  auto j = test::small_design_json();
  j["fairleads"]["fwd"]["y_m"] = -25.0;  // B/2 = 16 m
  const std::string m = failure_message(j, "fairlead");
  CHECK(m.find("/fairleads/fwd/y_m") != std::string::npos);
  CHECK(m.find("outside the hull") != std::string::npos);
}

TEST_CASE("line too short to reach its hook, and fixed segments longer than the span", "[bad-input]") {
  auto j = test::small_design_json();
  j["lines"][1].erase("pretension_kN");
  j["lines"][1]["segments"][0]["length_m"] = 5.0;  // far too short for a ~40 m span
  std::string m = failure_message(j, "short");
  CHECK(m.find("line 2 is too short") != std::string::npos);
  CHECK(m.find("/lines/1") != std::string::npos);

  j = test::small_design_json();
  j["lines"][2]["segments"][1]["length_m"] = 300.0;  // tail longer than the fairlead-hook distance
  m = failure_message(j, "tail");
  CHECK(m.find("fixed segments") != std::string::npos);
}

TEST_CASE("unrestrained degrees of freedom are named", "[bad-input]") {
  // One slack line of fixed length and the fenders not pressed: nothing restrains surge, sway or yaw.
  auto j = test::small_design_json();
  nlohmann::json line = j["lines"][0];
  line.erase("pretension_kN");
  line["segments"][0]["length_m"] = 80.0;  // longer than the ~55 m span: slack
  j["lines"] = nlohmann::json::array({line});
  const std::string m = failure_message(j, "unrestrained");
  CHECK(m.find("unrestrained") != std::string::npos);
  CHECK(m.find("surge") != std::string::npos);
  CHECK(m.find("sway") != std::string::npos);
  CHECK(m.find("yaw") != std::string::npos);
  CHECK(m.find("slack lines at the start: 1") != std::string::npos);
  cli_exits_2("/tmp/moorspec_bad_unrestrained.json");
}

TEST_CASE("transverse lines restrain surge only by their geometric stiffness T/L", "[statics]") {
  // Not an error: a taut line perpendicular to the ship resists surge with k = T/D.
  auto j = test::small_design_json();
  nlohmann::json lines = nlohmann::json::array();
  for (auto& l : j["lines"])
    if (l["group"].get<std::string>().find("breast") != std::string::npos) lines.push_back(l);
  j["jetty"]["dolphins"][0]["position_m"] = {60, -30};
  j["jetty"]["dolphins"][1]["position_m"] = {-60, -30};
  j["lines"] = lines;
  Design d = design_from_json(j, "transverse.json");
  set_lengths_from_pretension(d);
  const Equilibrium eq = solve_equilibrium(MooringModel(d, BerthCondition{0.0, 50.0, Vec6::Zero()}));
  double geometric = 0;
  for (const auto& s : eq.lines) {
    const Vec3 e = (s.hook_m - s.fairlead_m) / s.distance_m;
    geometric += s.tension_N / s.distance_m * (1 - e.x() * e.x()) + s.axial_stiffness_N_m * e.x() * e.x();
  }
  // The hand formula sums each line's T/D across and k_axial along; measured -2.5e-4 against the
  // assembled k11 (the WARN, 2026-12-25): no derivation of the 2 % bound, far looser than measured.
  constexpr double kGeometricEstimateRel = 0.02;
  // "Surge only by T/L": small against sway; measured k11 / k22 = 0.0016.
  constexpr double kSurgeOverSwayMax = 0.05;
  WARN("transverse lines: k11 / geometric estimate - 1 = " << eq.mooring_stiffness(0, 0) / geometric - 1
                                                           << ", k11 / k22 = "
                                                           << eq.mooring_stiffness(0, 0) / eq.mooring_stiffness(1, 1));
  CHECK(eq.mooring_stiffness(0, 0) == Approx(geometric).epsilon(kGeometricEstimateRel));
  CHECK(eq.mooring_stiffness(0, 0) < kSurgeOverSwayMax * eq.mooring_stiffness(1, 1));
}

TEST_CASE("non-converging equilibrium reports slack lines and open fenders", "[bad-input]") {
  // The reporting path: a very large offshore load from a barely pretensioned state cannot be solved
  // within three Newton iterations; the message must say which lines are slack and which fenders open.
  auto j = test::small_design_json();
  for (auto& l : j["lines"]) l["pretension_kN"] = 5.0;
  Design d = design_from_json(j, "slack.json");
  set_lengths_from_pretension(d);
  Vec6 offshore = Vec6::Zero();
  offshore[1] = 2e7;  // 20 MN offshore
  StaticOptions opts;
  opts.max_iterations = 3;
  try {
    solve_equilibrium(MooringModel(d, BerthCondition{0.0, 50.0, offshore}), opts);
    FAIL("expected no convergence in 3 iterations");
  } catch (const ModelError& e) {
    const std::string m = e.what();
    CHECK(m.find("did not converge") != std::string::npos);
    CHECK(m.find("slack lines:") != std::string::npos);
    CHECK(m.find("fenders out of contact: B1, B2") != std::string::npos);
  }
}

TEST_CASE("bad command-line values", "[bad-input]") {
  std::string out, err;
  CHECK(test::run_cli("yaw-estimate --depth -3 --direction 198 --tp 16 --hs 0.2", &out, &err) == 2);
  CHECK(err.find("--depth") != std::string::npos);
  CHECK(test::run_cli("yaw-estimate --depth 17 --direction 198 --tp 7 --hs 0.2", &out, &err) == 2);
  CHECK(test::run_cli("tide " + test::source_path("designs/withnell-bay/design.json") + " --levels a,b", &out, &err) == 2);
  CHECK(err.find("--levels") != std::string::npos);
  CHECK(test::run_cli("static /nonexistent/design.json", &out, &err) == 2);
  CHECK(err.find("cannot open") != std::string::npos);
}
