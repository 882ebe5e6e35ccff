// The bad-input catalogue: a few hundred bad designs, sea states, command lines, WAMIT files and
// meshes, each run through the real `moorspec` executable. Every case must end with exit status 2,
// exactly one line on stderr that starts "moorspec:" and names the file, option or JSON path it
// is about (plus, where given, words of the rule), and nothing on stdout that looks like a number
// gone wrong ("nan", "inf", "null"). Cases run four at a time (each is a process of ~10 ms CPU).
// docs/reliability.md describes the catalogue; add a case for every new input.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <future>
#include <nlohmann/json.hpp>
#include <regex>
#include <unistd.h>

#include "run_cli.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {

struct BadCase {
  std::string args;                  ///< command line after `moorspec`
  std::vector<std::string> expected;  ///< substrings of the one stderr line
};

struct Outcome {
  int status = 0;
  std::string out, err;
};

const std::string& work_dir() {
  static const std::string dir = [] {
    const std::string d = "/tmp/moorspec_catalogue_" + std::to_string(getpid());
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = work_dir() + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

void run_catalogue(const std::vector<BadCase>& cases) {
  std::vector<Outcome> outcomes(cases.size());
  const std::size_t workers = 4;
  std::vector<std::future<void>> pool;
  for (std::size_t w = 0; w < workers; ++w)
    pool.push_back(std::async(std::launch::async, [&, w] {
      for (std::size_t i = w; i < cases.size(); i += workers)
        outcomes[i].status = moorspec::test::run_cli(cases[i].args, &outcomes[i].out, &outcomes[i].err);
    }));
  for (auto& f : pool) f.get();
  static const std::regex bad_number(R"((^|[^A-Za-z_])(nan|-?inf|null)([^A-Za-z_]|$))", std::regex::icase);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Outcome& o = outcomes[i];
    INFO("moorspec " << cases[i].args << "\nstderr: " << o.err << "stdout: " << o.out.substr(0, 300));
    CHECK(o.status == 2);
    CHECK(std::count(o.err.begin(), o.err.end(), '\n') == 1);
    CHECK(o.err.rfind("moorspec: ", 0) == 0);
    CHECK(o.err.find("internal error") == std::string::npos);
    for (const std::string& e : cases[i].expected) CHECK(o.err.find(e) != std::string::npos);
    CHECK_FALSE(std::regex_search(o.out, bad_number));
    // Printable ASCII only (binary bytes of a bad token are escaped).
    CHECK(std::all_of(o.err.begin(), o.err.empty() ? o.err.end() : o.err.end() - 1, [](unsigned char c) { return c >= 0x20 && c < 0x7f; }));
  }
}

std::string design_path() { return moorspec::test::source_path("designs/withnell-bay/design.json"); }
std::string hull_path() { return moorspec::test::source_path("designs/withnell-bay/hull-northwest.json"); }
std::string hydro_stem() { return moorspec::test::source_path("hydro/nw-ballast-t9.00-h15.0"); }

nlohmann::json design_json() {
  std::ifstream in(design_path());
  return nlohmann::json::parse(in);
}

std::string pointer(const std::vector<std::string>& tokens) {
  std::string p;
  for (const auto& t : tokens) p += "/" + t;
  return p;
}

void numeric_leaves(const nlohmann::json& v, std::vector<std::string>& path, std::vector<std::vector<std::string>>& out) {
  if (v.is_object()) {
    for (auto it = v.begin(); it != v.end(); ++it) {
      path.push_back(it.key());
      numeric_leaves(it.value(), path, out);
      path.pop_back();
    }
  } else if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      path.push_back(std::to_string(i));
      numeric_leaves(v[i], path, out);
      path.pop_back();
    }
  } else if (v.is_number()) {
    out.push_back(path);
  }
}

}  // namespace

TEST_CASE("catalogue: non-finite and out-of-range command-line values", "[bad-input][catalogue]") {
  const std::string d = design_path();
  const std::vector<std::pair<std::string, std::vector<std::string>>> commands = {
      {"static " + d, {"--water-level", "--loading"}},
      {"response " + d + " --hs 1 --tp 10", {"--hs", "--tp", "--gamma", "--direction", "--water-level", "--loading", "--lf-damping-pct"}},
      {"rao " + d, {"--water-level", "--loading", "--heading"}},
      {"report --out " + work_dir() + "/never_report --design " + d + " --hs 1 --tp 10",
       {"--hs", "--tp", "--gamma", "--direction", "--water-level", "--loading"}},
      {"yaw-estimate --depth 16 --direction 160 --tp 14 --hs 1", {"--depth", "--direction", "--tp", "--hs", "--tz", "--c-yaw"}},
      {"hull mesh --hull " + hull_path() + " --draft 9 --out " + work_dir() + "/never.gdf", {"--draft", "--kg", "--depth", "--min-period"}},
      {"hydro rao " + hydro_stem(), {"--min-period", "--heading"}},
      {"hydro solve --hull " + hull_path() + " --draft 9 --depth 15 --periods 8 --headings 180 --out " + work_dir() + "/never",
       {"--kg", "--roll-damping", "--draft"}},
  };
  std::vector<BadCase> cases;
  for (const auto& [command, options] : commands)
    for (const std::string& option : options)
      for (const char* value : {"nan", "inf", "-inf", "1e400"})
        cases.push_back({command + " " + option + " " + value, {option, "finite"}});
  for (const char* value : {"nan", "inf", "1e400", "abc"}) {
    cases.push_back({"tide " + d + " --levels 0," + std::string(value), {"--levels"}});
    cases.push_back({"hydro solve --hull " + hull_path() + " --draft 9 --depth 15 --periods 8," + value +
                         " --headings 180 --out " + work_dir() + "/never",
                     {"--periods"}});
  }
  run_catalogue(cases);
}

TEST_CASE("catalogue: values the library rejects, reported under the option's name", "[bad-input][catalogue]") {
  const std::string d = design_path(), h = hull_path(), out = work_dir();
  const std::string solve = "hydro solve --hull " + h + " --draft 9 --periods 8 --headings 180 --out " + out + "/never --quiet";
  run_catalogue({
      // One rule for --hs and the sea-state file: at least 1e-6 m (1e-300 used to hang).
      {"response " + d + " --hs 1e-300 --tp 12", {"--hs", "1e-06"}},
      {"response " + d + " --hs 1e-7 --tp 12", {"--hs"}},
      {"response " + d + " --hs 0 --tp 12", {"--hs"}},
      {"response " + d + " --hs 1 --tp 0.1", {"--tp"}},
      {"response " + d + " --hs 1 --tp 12 --gamma 0.5", {"--gamma"}},
      {"response " + d + " --hs 1 --tp 12 --direction 1e300", {"--direction"}},
      {"response " + d + " --hs 1 --tp 12 --spreading cos2s:0", {"--spreading"}},
      {"response " + d + " --hs 1 --tp 12 --spreading banana", {"--spreading"}},
      {"response " + d + " --hs 1 --tp 12 --lf-damping-pct 150", {"--lf-damping-pct 150", "extra_damping_ratio"}},
      {"response " + d + " --hs 1 --tp 12 --lf-damping-pct -1", {"--lf-damping-pct", "must be in [0, 1]"}},
      {"response " + d + " --hs 1 --tp 12 --slow-drift maybe", {"--slow-drift"}},
      {"response " + d + " --hs 1 --tp 12 --hydrostatics wamit", {"--hydrostatics"}},
      // --linearisation and --maxima (docs/linearisation.md §7, §8): the choices are named.
      {"response " + d + " --hs 1 --tp 12 --linearisation gaussian", {"--linearisation", "tangent or equivalent"}},
      {"response " + d + " --hs 1 --tp 12 --linearisation ''", {"--linearisation"}},
      {"response " + d + " --hs 1 --tp 12 --maxima rayleigh", {"--maxima", "gaussian-force or element-law"}},
      {"response " + d + " --hs 1 --tp 12 --wind-speed 10 --wind-height 10 --wind-spectrum api --wind-admittance 1",
       {"--wind-admittance", "none (full coherence) or vickery"}},
      {"response " + d + " --sea " + write_file("admittance_sea.json", R"({"hs_m": 1, "tp_s": 12, "direction_deg": 180,
          "wind": {"speed_m_s": 10, "direction_deg": 90, "height_m": 10, "spectrum": "harris", "admittance": "plate"}})"),
       {"/wind/admittance", "none (full coherence) or vickery"}},
      {"simulate " + d + " --hs 1 --tp 12 --duration 1200 --linearisation Equivalent", {"--linearisation"}},
      {"report --design " + d + " --hs 1 --tp 12 --maxima element_law --out " + out + "/never_report", {"--maxima"}},
      {"validate " + moorspec::test::source_path("designs/withnell-bay/campaign-1996.json") + " --maxima rayleigh",
       {"--maxima", "gaussian-force or element-law"}},
      {"campaign synth " + moorspec::test::source_path("designs/withnell-bay/campaign-1996.json") + " --maxima gumbel",
       {"--maxima", "gaussian-force or element-law"}},
      {"batch " + d + " --cases " + write_file("lin_cases.json", R"({"cases": []})") + " --linearisation equivalent --out " + out +
           "/never.json", {"--linearisation", "needs --full"}},
      // --maxima on optimise and sweep (the evaluator's maxima): the same choices as response.
      {"optimise " + d + " --spec " + moorspec::test::source_path("designs/withnell-bay/optimisation-swell.json") +
           " --out " + out + "/never_opt.json --maxima gaussian --quiet", {"--maxima", "gaussian-force or element-law"}},
      {"sweep " + d + " --vary k66 --from 50 --to 150 --steps 3 --hs 0.5 --tp 16 --maxima ''", {"--maxima"}},
      // --maxima is taken on the batch fast path too (the same choices as response).
      {"batch " + d + " --cases " + write_file("lin_cases.json", R"({"cases": []})") + " --maxima rayleigh --out " + out +
           "/never.json", {"--maxima", "gaussian-force or element-law"}},
      {"operability " + d + " --hindcast " + write_file("lin_hindcast.csv", "id,hs_m,tp_s\n") + " --criteria " +
           moorspec::test::source_path("designs/withnell-bay/criteria.json") + " --maxima Element-Law", {"--maxima"}},
      {"response " + d + " --hs 1", {"--tp"}},
      {"response " + d, {"--sea"}},
      // Water level at or below the sea bed (-16.5 m) used to crash rao and response.
      {"response " + d + " --hs 1 --tp 12 --water-level -17", {"water level must be above the sea bed"}},
      {"rao " + d + " --water-level -16.5", {"water level must be above the sea bed"}},
      {"rao " + d + " --water-level -40", {"above the sea bed"}},
      {"static " + d + " --water-level -17", {"water depth"}},
      {"static " + d + " --water-level 30", {"hook", "30"}},
      {"tide " + d + " --levels 30", {"hook", "30"}},  // alone: a study with good rows keeps them (exit 0)
      {"static " + d + " --loading 101", {"loading"}},
      {"static " + d + " --loading -1", {"loading"}},
      {"static " + d + " --external-force 1,2,3", {"--external-force"}},
      // --tending (issue 15): held | retensioned on every command that sets up a berth condition.
      {"static " + d + " --tending sometimes", {"--tending", "held or retensioned"}},
      {"rao " + d + " --tending Held", {"--tending", "held or retensioned"}},
      {"response " + d + " --hs 1 --tp 12 --tending retension", {"--tending", "held or retensioned"}},
      {"simulate " + d + " --hs 1 --tp 12 --duration 1200 --tending 1", {"--tending", "held or retensioned"}},
      {"ocimf " + d + " --tending both", {"--tending", "held or retensioned"}},
      {"sweep " + d + " --vary k66 --from 50 --to 150 --steps 3 --hs 0.5 --tp 16 --tending loose", {"--tending", "held or retensioned"}},
      {"optimise " + d + " --spec " + moorspec::test::source_path("designs/withnell-bay/optimisation-swell.json") +
           " --seas " + moorspec::test::source_path("designs/withnell-bay/swell-seas.json") + " --out " + out +
           "/never_opt.json --quiet --tending slack", {"--tending", "held or retensioned"}},
      {"batch " + d + " --cases " + write_file("lin_cases.json", R"({"cases": []})") + " --tending always --out " + out +
           "/never.json", {"--tending", "held or retensioned"}},
      {"operability " + d + " --hindcast " + write_file("lin_hindcast.csv", "id,hs_m,tp_s\n") + " --criteria " +
           moorspec::test::source_path("designs/withnell-bay/criteria.json") + " --tending Retensioned",
       {"--tending", "held or retensioned"}},
      // Re-tensioned at a level where a line cannot reach its hook: the reach check names this condition.
      {"static " + d + " --water-level 30 --tending retensioned", {"hook", "30"}},
      {"rao " + d + " --heading 1e300", {"--heading", "720"}},
      // CSV outputs (rao --csv, response --csv-spectra): an unwritable path names the option and file.
      {"rao " + d + " --heading 190 --csv " + out + "/no-such-dir/raos.csv", {"--csv", "no-such-dir/raos.csv", "cannot write"}},
      {"response " + d + " --hs 1 --tp 12 --no-drift --csv-spectra " + out + "/no-such-dir/s.csv",
       {"--csv-spectra", "no-such-dir/s.csv"}},
      // report: a result file or --design with the response options, not both, not neither.
      {"report --out " + out + "/never_report", {"result", "--design"}},
      {"report " + d + " --design " + d + " --hs 1 --tp 12 --out " + out + "/never_report", {"--design", "not both"}},
      {"report --design " + d + " --out " + out + "/never_report", {"--sea"}},
      {"report --design " + d + " --hs 1 --out " + out + "/never_report", {"--tp"}},
      {"report --design " + d + " --hs 1 --tp 12 --slow-drift maybe --out " + out + "/never_report", {"--slow-drift"}},
      {"report " + write_file("report_static.json", R"({"kind": "static", "lines": [], "fenders": []})") + " --hs 1 --out " + out +
           "/never_report", {"--hs", "--design"}},
      {"report " + write_file("report_static2.json", R"({"kind": "static", "lines": [], "fenders": []})") + " --raos " +
           write_file("report_rao.json", R"({"kind": "rao"})") + " --out " + out + "/never_report", {"--raos", "response"}},
      {"report " + write_file("report_resp.json", R"({"kind": "response"})") + " --raos " +
           write_file("report_notrao.json", R"({"kind": "sweep", "vary": "k66", "points": []})") + " --out " + out + "/never_report",
       {"report_notrao.json", "rao"}},
      {"yaw-estimate --depth 16 --direction 160 --tp 14 --hs 1 --c-yaw -1", {"--c-yaw"}},
      {"yaw-estimate --depth 16 --direction 160 --tp 14 --hs 1 --c-yaw 0", {"--c-yaw"}},
      {"yaw-estimate --depth 16 --direction 160 --tp 14 --hs 1 --c-yaw 1", {"--c-yaw"}},
      {"yaw-estimate --depth 16 --direction 160 --tp 14 --hs 1 --c-yaw ''", {"--c-yaw"}},
      {"yaw-estimate --depth 16 --direction 1e300 --tp 14 --hs 1", {"--direction"}},
      {"yaw-estimate --depth 16 --direction 160 --tp 6 --hs 1", {"--tp"}},
      {"yaw-estimate --depth -1 --direction 160 --tp 14 --hs 1", {"--depth"}},
      {"yaw-estimate --depth 16 --direction 160 --tp 14 --hs 1 --tz 0", {"--tz"}},
      {"hull mesh --hull " + h + " --draft 9 --out " + out + "/never.gdf --panels-length 3", {"--panels-length", "panels_length"}},
      {"hull mesh --hull " + h + " --draft 9 --out " + out + "/never.gdf --panels-girth 2", {"--panels-girth"}},
      {"hull mesh --hull " + h + " --draft -9 --out " + out + "/never.gdf", {"--draft"}},
      {"hull mesh --hull " + h + " --draft 9 --out " + out + "/never.gdf --min-period 1e-300", {"--min-period", "min_wave_period_s"}},
      {"hull mesh --hull " + h + " --draft 9 --out " + out + "/never.gdf --depth 0", {"--depth"}},
      {solve + " --depth 0", {"--depth"}},
      {solve + " --depth -5", {"--depth"}},
      {solve + " --depth 1e6", {"--depth", "deep water"}},  // k h > 300: advice, not a class name
      {solve + " --depth 15 --roll-damping -1", {"--roll-damping"}},
      {solve + " --depth 15 --gyration 1,2", {"--gyration"}},
      {solve + " --depth 15 --gyration 10,-1,10", {"--gyration", "kyy_m"}},
      {"hydro solve --hull " + h + " --draft 9 --depth 15 --periods 0 --headings 180 --out " + out + "/never", {"--periods"}},
      {"hydro solve --hull " + h + " --draft 9 --depth 15 --periods 8 --headings 1e300 --out " + out + "/never", {"--headings"}},
      {"hydro solve --draft 9 --depth 15 --periods 8 --headings 180 --out " + out + "/never", {"--mesh/--hull"}},
      // hydro build (the databases of a berth): request fields under their options.
      {"hydro build " + d + " --hull " + h + " --loadings 120 --list", {"--loadings", "loadings_pct"}},
      {"hydro build " + d + " --hull " + h + " --loadings nan --list", {"--loadings"}},
      {"hydro build " + d + " --hull " + h + " --depth-step 0 --list", {"--depth-step", "max_depth_step_m"}},
      {"hydro build " + d + " --hull " + h + " --panels-length 3 --list", {"--panels-length", "panels_length"}},
      {"hydro build " + d + " --hull " + h + " --shortest-period 30 --list", {"--shortest-period", "shortest_period_s"}},
      {"hydro build " + d + " --hull " + h + " --levels=-20 --list", {"sea bed"}},
      {"hydro build " + d + " --list", {"--hull"}},
      // Commands and usage.
      {"respose " + d, {"unknown command \"respose\"", "static", "response"}},
      {"hydro slove", {"unknown command \"slove\"", "solve", "info"}},
      {"", {"a command is required", "static"}},
      {"static", {"design"}},
      {"static " + d + " --no-such-option", {"--no-such-option"}},
      {"static " + out + "/missing.json", {"missing.json", "cannot open"}},
  });
}

TEST_CASE("catalogue: design files", "[bad-input][catalogue]") {
  const nlohmann::json base = design_json();
  std::vector<BadCase> cases;
  int n = 0;
  auto add_json = [&](const nlohmann::json& j, std::vector<std::string> expected) {
    const std::string path = write_file("design" + std::to_string(n++) + ".json", j.dump(1));
    expected.push_back(path);
    cases.push_back({"static " + path + " --json", expected});
  };
  auto add_text = [&](const std::string& text, std::vector<std::string> expected) {
    const std::string path = write_file("design" + std::to_string(n++) + ".json", text);
    expected.push_back(path);
    cases.push_back({"static " + quoted(path) + " --json", expected});
  };
  // Every third numeric field as a string (the wrong type): the message names its JSON path.
  std::vector<std::vector<std::string>> leaves;
  std::vector<std::string> path;
  numeric_leaves(base, path, leaves);
  REQUIRE(leaves.size() > 200);
  for (std::size_t i = 0; i < leaves.size(); i += 3) {
    nlohmann::json j = base;
    j[nlohmann::json::json_pointer(pointer(leaves[i]))] = "x";
    add_json(j, {pointer(leaves[i])});
  }
  // Ranges, units, counts and ids.
  auto with = [&](const std::string& p, const nlohmann::json& v) {
    nlohmann::json j = base;
    j[nlohmann::json::json_pointer(p)] = v;
    return j;
  };
  add_json(with("/lines/0/id", 1.5), {"/lines/0/id", "whole number"});
  add_json(with("/line_types/wire-42mm/material", "nylon"), {"/line_types/wire-42mm/material", "synthetic"});
  add_json(with("/berth/side", "port"), {"/jetty/dolphins/0", "mirror"});  // side flipped, jetty not mirrored
  add_json(with("/lines/0/id", 0), {"/lines/0/id"});
  add_json(with("/lines/1/id", 1), {"/lines/1/id", "duplicate"});
  add_json(with("/jetty/bottom_level_m", 5.0), {"/jetty/bottom_level_m"});
  add_json(with("/jetty/dolphins/0/stiffness_kN_per_m", -1), {"/jetty/dolphins/0/stiffness_kN_per_m", "kN/m"});
  add_json(with("/jetty/dolphins/0/type", "floating"), {"/jetty/dolphins/0/type"});
  add_json(with("/lines/0/dolphin", "Z"), {"/lines/0/dolphin"});
  add_json(with("/lines/0/fairlead", "F99"), {"/lines/0/fairlead"});
  add_json(with("/lines/0/segments/0/type", "rope"), {"/lines/0/segments/0/type"});
  add_json(with("/lines/0/pretension_t", -3), {"/lines/0/pretension_t"});
  add_json(with("/lines/0/pretension_t", 500), {"/lines/0/pretension", "MBL"});  // above any line's MBL
  add_json(with("/water_density_kg_m3", 0), {"/water_density_kg_m3"});
  add_json(with("/ship/colour", "red"), {"/ship/colour", "unknown key"});
  add_json(with("/pretension_reference/loading_pct", 150), {"/pretension_reference/loading_pct"});
  add_json(with("/berth/side", "port-ish"), {"/berth/side"});
  if (base.contains("fender_types") && base["fender_types"].contains("airblock-double")) {
    // Buckling (non-monotone) fender curves are accepted; what the physics refuses is not (issue 15).
    const std::string ft = "/fender_types/airblock-double";
    add_json(with(ft + "/reaction_t", {0, 5.0, 11.5, 0.0, 46.0, 70.0, 100.0}),
             {ft + "/reaction_t", "positive", "entry 3", "a compressed fender pushes"});
    add_json(with(ft + "/reaction_t", {0, 5.0, 11.5, 27.0, 46.0, 70.0, 60.0}),
             {ft + "/reaction_t", "last segment", "must rise", "entry 6"});
    add_json(with(ft + "/reaction_t", {0, 5.0, 11.5, 27.0, 46.0, 100.0, 100.0}), {ft + "/reaction_t", "last segment"});
    add_json(with(ft + "/reaction_t", {0, 5.0, 11.5, -2.0, 46.0, 70.0, 100.0}), {ft + "/reaction_t"});
    add_json(with(ft + "/deflection_m", {0, 0.05, 0.1, 0.1, 0.3, 0.4, 0.5}), {ft + "/deflection_m", "increase strictly"});
  }
  if (base.contains("jetty") && base["jetty"].contains("fenders") && !base["jetty"]["fenders"].empty()) {
    add_json(with("/jetty/fenders/0/units", 1.5), {"/jetty/fenders/0/units", "whole number"});
    add_json(with("/jetty/fenders/0/units", 9), {"/jetty/fenders/0/units"});
  }
  {
    nlohmann::json j = base;
    j["ship"].erase("beam_m");
    add_json(j, {"beam_m", "missing"});
  }
  {
    nlohmann::json j = base;
    j["lines"] = nlohmann::json::array();
    add_json(j, {"/lines"});
  }
  // Text-level corruptions the JSON library itself would accept or crash on.
  const std::string text = base.dump(1);
  add_text(std::string(text).replace(text.find("\"name\""), 6, "\"name\": \"a\", \"name\""), {"duplicate key \"name\""});
  {
    std::string t = text;
    const auto at = t.find("\"stiffness_kN_per_m\": ") + 22;
    t.replace(at, t.find(',', at) - at, "1e400");
    add_text(t, {"number overflow", "line"});
  }
  add_text(std::string(60000, '[') + std::string(60000, ']'), {"nested deeper than 64"});
  add_text("{\"name\": " + std::string(60000, '[') + std::string(60000, ']') + "}", {"nested deeper"});
  add_text(text.substr(0, text.size() / 2), {"malformed JSON", "line"});
  add_text("", {"malformed JSON"});
  add_text("\x7f" "ELF\x02\x01\x01\x00\x00\x00binary", {"malformed JSON"});
  add_text("{\"name\": \"\xff\xfe\"}", {"\\x"});  // invalid UTF-8: escaped, not echoed
  add_text("[]", {"expected"});
  add_text("{\"name\": NaN}", {"malformed JSON"});
  add_text("{\"name\": Infinity}", {"malformed JSON"});
  REQUIRE(cases.size() > 100);
  run_catalogue(cases);
}

TEST_CASE("catalogue: named points (ship.points) and point criteria", "[bad-input][catalogue]") {
  nlohmann::json base = design_json();
  auto pt = [](const std::string& name, const nlohmann::json& x, double y, double z) {
    return nlohmann::json{{"name", name}, {"x_from_midship_m", x}, {"y_from_centreline_m", y}, {"z_above_keel_m", z}};
  };
  base["ship"]["points"] = {pt("bow", 125.0, 0.0, 26.0), pt("stern", -125.0, 0.0, 26.0)};
  std::vector<BadCase> cases;
  int n = 0;
  auto add_design = [&](const nlohmann::json& j, std::vector<std::string> expected) {
    const std::string path = write_file("points" + std::to_string(n++) + ".json", j.dump(1));
    expected.push_back(path);
    cases.push_back({"static " + path + " --json", expected});
  };
  auto with = [&](const std::string& p, const nlohmann::json& v) {
    nlohmann::json j = base;
    j[nlohmann::json::json_pointer(p)] = v;
    return j;
  };
  add_design(with("/ship/points/0/x_from_midship_m", "x"), {"/ship/points/0/x_from_midship_m"});
  add_design(with("/ship/points/0/x_from_midship_m", 500.0), {"/ship/points/0/x_from_midship_m", "m forward of midship"});
  add_design(with("/ship/points/0/y_from_centreline_m", -80.0), {"/ship/points/0/y_from_centreline_m", "to port"});
  add_design(with("/ship/points/0/z_above_keel_m", -3.0), {"/ship/points/0/z_above_keel_m", "above keel"});
  add_design(with("/ship/points/0/z_above_keel_m", 400.0), {"/ship/points/0/z_above_keel_m"});
  add_design(with("/ship/points/1/name", "bow"), {"/ship/points/1/name", "duplicate"});
  add_design(with("/ship/points/0/name", "manifold"), {"/ship/points/0/name", "reserved"});
  add_design(with("/ship/points/0/name", " "), {"/ship/points/0/name", "non-empty"});
  add_design(with("/ship/points/0/name", 3), {"/ship/points/0/name"});
  add_design(with("/ship/points/0/colour", "red"), {"/ship/points/0/colour", "unknown key"});
  add_design(with("/ship/points", {{"bow", 1}}), {"/ship/points"});
  add_design(with("/ship/points/0", 7), {"/ship/points/0"});
  {
    nlohmann::json j = base;
    j["ship"]["points"][0].erase("z_above_keel_m");
    add_design(j, {"/ship/points/0", "z_above_keel_m", "missing"});
  }
  {
    std::string t = base.dump(1);
    const auto at = t.find("\"x_from_midship_m\": 125") + 20;
    t.replace(at, 3, "1e400");
    const std::string path = write_file("points" + std::to_string(n++) + ".json", t);
    cases.push_back({"static " + quoted(path) + " --json", {path, "number overflow"}});
  }
  // Criteria on points (read by batch before any case runs).
  const std::string design = write_file("points-design.json", base.dump(1));
  const std::string sea_cases = write_file("points-cases.csv", "hs_m,tp_s,direction_deg\n1,10,180\n");
  const nlohmann::json good = {{"id", "bow-x"}, {"measure", "point_translation_m"}, {"point", "bow"}, {"component", "x"},
                               {"statistic", "peak_to_peak"}, {"limit", 2.0}, {"unit", "m"}, {"source", "terminal"},
                               {"clause", "loading-arm envelope"}};
  auto add_criterion = [&](const std::string& key, const nlohmann::json& v, std::vector<std::string> expected) {
    nlohmann::json c = good;
    if (v.is_null()) c.erase(key);
    else c[key] = v;
    const std::string path = write_file("points-criteria" + std::to_string(n++) + ".json",
                                        nlohmann::json{{"criteria", {c}}}.dump(1));
    expected.push_back(path);
    cases.push_back({"batch " + design + " --cases " + sea_cases + " --criteria " + path + " --out " + work_dir() + "/o.csv",
                     expected});
  };
  add_criterion("point", "bridge", {"/criteria/0/point", "\"bridge\"", "\"manifold\", \"bow\", \"stern\""});
  add_criterion("point", nullptr, {"/criteria/0", "point"});
  add_criterion("component", "w", {"/criteria/0/component", "horizontal"});
  add_criterion("component", nullptr, {"/criteria/0", "component"});
  add_criterion("statistic", "rms", {"/criteria/0/statistic", "peak_to_peak"});
  add_criterion("statistic", nullptr, {"/criteria/0", "statistic"});
  add_criterion("unit", "deg", {"/criteria/0/unit"});
  add_criterion("limit", -1.0, {"/criteria/0/limit"});
  {
    nlohmann::json c = good;
    c["component"] = "horizontal";
    const std::string path = write_file("points-criteria" + std::to_string(n++) + ".json", nlohmann::json{{"criteria", {c}}}.dump(1));
    cases.push_back({"batch " + design + " --cases " + sea_cases + " --criteria " + path + " --out " + work_dir() + "/o.csv",
                     {path, "/criteria/0/statistic", "radius"}});
    c = good;
    c["measure"] = "roll_peak_to_peak_deg";
    c["unit"] = "deg";
    const std::string path2 = write_file("points-criteria" + std::to_string(n++) + ".json", nlohmann::json{{"criteria", {c}}}.dump(1));
    cases.push_back({"batch " + design + " --cases " + sea_cases + " --criteria " + path2 + " --out " + work_dir() + "/o.csv",
                     {path2, "/criteria/0/point", "point_translation_m"}});
  }
  {
    // report --design: the same unknown point, named against the design's points.
    nlohmann::json c = good;
    c["point"] = "bridge";
    const std::string path = write_file("points-criteria" + std::to_string(n++) + ".json", nlohmann::json{{"criteria", {c}}}.dump(1));
    cases.push_back({"report --design " + design + " --hydro " + moorspec::test::source_path("hydro") +
                         " --hs 0.5 --tp 10 --direction 150 --criteria " + path + " --out " +
                         work_dir() + "/report",
                     {path, "/criteria/0/point", "\"bridge\"", "\"stern\""}});
  }
  run_catalogue(cases);
}

TEST_CASE("catalogue: sea-state files", "[bad-input][catalogue]") {
  const std::string d = design_path();
  const nlohmann::json base = {{"name", "swell"},
                               {"components", {{{"spectrum", "jonswap"}, {"hs_m", 1.0}, {"tp_s", 14.0}, {"direction_deg", 160.0}}}}};
  std::vector<BadCase> cases;
  int n = 0;
  auto add = [&](const std::string& text, std::vector<std::string> expected) {
    const std::string path = write_file("sea" + std::to_string(n++) + ".json", text);
    expected.push_back(path);
    cases.push_back({"response " + d + " --sea " + path + " --json", expected});
  };
  auto with = [&](const std::string& p, const nlohmann::json& v) {
    nlohmann::json j = base;
    j[nlohmann::json::json_pointer(p)] = v;
    return j.dump();
  };
  add(with("/components/0/hs_m", 1e-300), {"/components/0/hs_m", "1e-06"});
  add(with("/components/0/hs_m", 0), {"/components/0/hs_m"});
  add(with("/components/0/hs_m", -1), {"/components/0/hs_m"});
  add(with("/components/0/hs_m", "1"), {"/components/0/hs_m"});
  add(with("/components/0/tp_s", 0.1), {"/components/0/tp_s"});
  add(with("/components/0/gamma", 50), {"/components/0/gamma"});
  add(with("/components/0/direction_deg", 1e300), {"/components/0/direction_deg"});
  add(with("/components/0/spectrum", "bretschneider"), {"/components/0/spectrum"});
  add(with("/components/0/colour", "blue"), {"/components/0/colour", "unknown key"});
  add(with("/components/0/spreading", {{"type", "cos2s"}, {"s", 0}}), {"/components/0/spreading/s"});
  add(with("/components/0/spreading", {{"type", "cos2s"}, {"s", 10}, {"headings", 2.5}}), {"/components/0/spreading/headings"});
  add(with("/components/0/spreading", {{"type", "fan"}}), {"/components/0/spreading/type"});
  add(with("/components/0/shoaling_factor", -1), {"/components/0/shoaling_factor"});
  add(with("/components", nlohmann::json::array()), {"/components"});
  {
    nlohmann::json j = base;
    j["components"][0].erase("tp_s");
    add(j.dump(), {"tp_s"});
  }
  {
    nlohmann::json j = base;
    j["components"][0]["tz_s"] = 10.0;
    add(j.dump(), {"exactly one"});
  }
  {
    nlohmann::json j = base;
    j["components"][0] = {{"spectrum", "tabulated"}, {"frequencies_rad_s", {0.3, 0.4, 0.5}}, {"density_m2_s_per_rad", {1e-300, 1e-300, 1e-300}},
                       {"direction_deg", 180.0}};
    add(j.dump(), {"density_m2_s_per_rad", "Hs"});
    j["components"][0]["density_m2_s_per_rad"] = {0.0, 0.0, 0.0};
    add(j.dump(), {"no wave energy"});
    j["components"][0]["density_m2_s_per_rad"] = {1.0, 2.0};
    add(j.dump(), {"density_m2_s_per_rad"});
    j["components"][0]["density_m2_s_per_rad"] = {1.0, 2.0, 1.0};
    j["components"][0]["frequencies_rad_s"] = {0.3, 0.3, 0.5};
    add(j.dump(), {"frequencies_rad_s/1", "increasing"});
  }
  add("{\"name\": \"a\", \"name\": \"b\", \"systems\": []}", {"duplicate key"});
  add(with("/components/0/hs_m", 1.0).replace(with("/components/0/hs_m", 1.0).find("1.0"), 3, "1e400"), {"number overflow"});
  add("{\"systems\": [", {"malformed JSON"});
  REQUIRE(cases.size() >= 20);
  run_catalogue(cases);
}

TEST_CASE("catalogue: WAMIT files", "[bad-input][catalogue]") {
  // Each case: the default ballast database copied to a fresh stem with one file corrupted.
  const std::string source = hydro_stem();
  std::vector<BadCase> cases;
  int n = 0;
  auto read = [](const std::string& p) { return moorspec::test::slurp(p); };
  auto add = [&](const std::string& ext, const std::function<std::string(std::string)>& corrupt,
                 std::vector<std::string> expected) {
    const std::string dir = work_dir() + "/wamit" + std::to_string(n++);
    fs::create_directories(dir);
    const std::string stem = dir + "/db";
    for (const char* e : {".1", ".2", ".3", ".8", ".hst", ".frc", ".json"})
      if (fs::exists(source + e)) fs::copy_file(source + e, stem + e, fs::copy_options::overwrite_existing);
    std::ofstream(stem + ext, std::ios::binary) << corrupt(read(source + ext));
    expected.push_back(stem + ext);
    cases.push_back({"hydro info " + stem + " --json", expected});
  };
  auto replace_first_number_on_line = [](std::string text, int line_no, const std::string& value) {
    std::size_t pos = 0;
    for (int i = 1; i < line_no; ++i) pos = text.find('\n', pos) + 1;
    const auto start = text.find_first_not_of(" \t", pos);
    const auto end = text.find_first_of(" \t\n", start);
    return text.replace(start, end - start, value);
  };
  auto nth_field = [](std::string text, int line_no, int field, const std::string& value) {
    std::size_t pos = 0;
    for (int i = 1; i < line_no; ++i) pos = text.find('\n', pos) + 1;
    std::size_t start = pos;
    for (int f = 0; f <= field; ++f) {
      start = text.find_first_not_of(" \t", start);
      if (f < field) start = text.find_first_of(" \t", start);
    }
    const auto end = text.find_first_of(" \t\n", start);
    return text.replace(start, end - start, value);
  };
  auto truncate_lines = [](std::string text, int keep) {
    std::size_t pos = 0;
    for (int i = 0; i < keep; ++i) pos = text.find('\n', pos) + 1;
    return text.substr(0, pos);
  };
  for (const char* ext : {".1", ".3", ".hst"}) {
    add(ext, [&](std::string t) { return replace_first_number_on_line(t, 2, "nan"); }, {});
    add(ext, [&](std::string t) { return replace_first_number_on_line(t, 2, "1e400"); }, {});
    add(ext, [&](std::string t) { return replace_first_number_on_line(t, 2, "abc"); }, {"line 2"});
    add(ext, [&](std::string t) { return replace_first_number_on_line(t, 3, std::string("\x01\xfe\xff")); }, {"\\x"});
    add(ext, [&](std::string) { return std::string(); }, {});
  }
  add(".3", [&](std::string t) { return nth_field(t, 2, 1, "1e300"); }, {"heading", "720"});
  add(".3", [&](std::string t) { return nth_field(t, 2, 3, "12345.6"); }, {"disagree", "modulus"});  // |X| vs Re, Im
  add(".3", [&](std::string t) { return nth_field(t, 2, 3, "-1.0"); }, {"modulus"});
  add(".3", [&](std::string t) { return nth_field(t, 2, 2, "0"); }, {"mode index"});
  add(".3", [&](std::string t) { return t + t.substr(0, t.find('\n') + 1); }, {"duplicate"});
  add(".1", [&](std::string t) { return t + t.substr(0, t.find('\n') + 1); }, {"duplicate"});
  add(".hst", [&](std::string t) { return truncate_lines(t, 10); }, {"truncated"});  // heave, roll, pitch missing
  add(".hst", [&](std::string t) { return t + t.substr(0, t.find('\n') + 1); }, {"duplicate"});
  add(".frc", [&](std::string t) {
    // All-zero mass matrix (IMASS = 1): the RAOs of a massless body.
    std::regex number(R"([-+]?[0-9]*\.?[0-9]+([eE][-+]?[0-9]+)?)");
    std::string out;
    std::size_t line_start = 0;
    int line_no = 0;
    while (line_start < t.size()) {
      const std::size_t end = t.find('\n', line_start);
      std::string line = t.substr(line_start, end == std::string::npos ? std::string::npos : end - line_start);
      ++line_no;
      if (line_no >= 6 && line_no <= 11) line = std::regex_replace(line, number, "0.0");
      out += line + "\n";
      if (end == std::string::npos) break;
      line_start = end + 1;
    }
    return out;
  }, {"mass matrix"});
  add(".frc", [&](std::string t) { return truncate_lines(t, 3); }, {});
  add(".json", [&](std::string) { return std::string("{\"water_depth_m\": 15, \"water_depth_m\": 16}"); }, {"duplicate key"});
  add(".json", [&](std::string t) { return t.substr(0, t.size() / 2); }, {"malformed JSON"});
  REQUIRE(cases.size() >= 25);
  run_catalogue(cases);
}

TEST_CASE("catalogue: mesh files", "[bad-input][catalogue]") {
  const std::string good = moorspec::test::shared_data("hydro/mss_tanker_wamit_deep/tanker.gdf");
  const std::string text = moorspec::test::slurp(good);
  REQUIRE(!text.empty());
  std::vector<BadCase> cases;
  int n = 0;
  auto add = [&](const std::string& mesh_text, std::vector<std::string> expected, const std::string& ext = ".gdf") {
    const std::string path = write_file("mesh" + std::to_string(n++) + ext, mesh_text);
    expected.push_back(path);
    cases.push_back({"mesh check " + path + " --json", expected});
  };
  auto line_start = [&](int line_no) {
    std::size_t pos = 0;
    for (int i = 1; i < line_no; ++i) pos = text.find('\n', pos) + 1;
    return pos;
  };
  auto replace_line = [&](int line_no, const std::string& line) {
    const std::size_t a = line_start(line_no), b = text.find('\n', a);
    return std::string(text).replace(a, b - a, line);
  };
  add(replace_line(2, "nan 9.80665"), {"line 2"});
  add(replace_line(2, "-1 9.80665"), {"line 2"});
  add(replace_line(3, "2 2"), {"line 3"});
  add(replace_line(4, "99999999 0"), {});
  add(replace_line(4, "-3 0"), {"line 4"});
  add(replace_line(5, "1e400 0 0"), {"line 5"});
  add(replace_line(5, "nan 0 0"), {"line 5"});
  add(replace_line(5, "abc 0 0"), {"line 5"});
  add(replace_line(6, std::string("\x01\x02\xff 0 0")), {"\\x"});
  add(text.substr(0, line_start(20)), {});  // truncated panel list
  add("", {});
  add("not a mesh\n", {});
  add("title\n1 9.81\n0 0\n1\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n", {});  // a panel on z = 0 only: no wetted surface
  add("0 0 0 1\n", {}, ".pnl");
  add(std::string(200, '\xff'), {}, ".gdf");
  cases.push_back({"mesh check " + work_dir() + "/missing.gdf", {"missing.gdf"}});
  cases.push_back({"mesh check " + good + " --min-period 1e-300", {"--min-period", "min_wave_period_s"}});
  cases.push_back({"mesh check " + good + " --depth -1", {"--depth"}});
  cases.push_back({"mesh check " + good + " --depth inf", {"--depth", "finite"}});
  cases.push_back({"mesh check " + good + " --min-period nan", {"--min-period", "finite"}});
  run_catalogue(cases);
}

TEST_CASE("catalogue: the optimiser's linearisation (optimise, sweep --linearisation)", "[bad-input][catalogue]") {
  // docs/optimisation.md §1: tangent | equivalent, as response; k66 set directly needs the tangent.
  const std::string d = design_path(), out = work_dir();
  const std::string spec = moorspec::test::source_path("designs/withnell-bay/optimisation-swell.json");
  run_catalogue({
      {"optimise " + d + " --spec " + spec + " --out " + out + "/never_opt.json --linearisation gaussian --quiet",
       {"--linearisation", "tangent or equivalent"}},
      {"optimise " + d + " --spec " + spec + " --out " + out + "/never_opt.json --linearisation '' --quiet", {"--linearisation"}},
      {"sweep " + d + " --vary lines.stiffness_scale --from 0.5 --to 2 --steps 3 --hs 0.5 --tp 16 --linearisation Equivalent",
       {"--linearisation", "tangent or equivalent"}},
      {"sweep " + d + " --vary k66 --from 50 --to 150 --steps 3 --hs 0.5 --tp 16 --linearisation equivalent",
       {"--linearisation", "--vary k66", "tangent"}},
  });
}
