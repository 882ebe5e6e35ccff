// Report pages rendered in a real browser (headless Chromium): the screenshot is not blank and the
// key elements are in the DOM (all 16 line labels of the berth plan, legends, axis titles).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#ifdef MOORSPEC_HAVE_PNG
#include <png.h>
#endif

#include "moorspec/validation/diagnosis.hpp"
#include "run_cli.hpp"
#include "test_paths.hpp"

using namespace moorspec;

namespace {

/// A rendered page is mostly white paper with a few per cent of ink (text, tables, the plan): more
/// than 2 % says something was drawn, less than 90 % that the page is not a dark or failed render.
/// Judgement bounds around the pages seen, no derivation.
constexpr double kPageInkMinFraction = 0.02, kPageInkMaxFraction = 0.9;

const std::string kFlags =
    "--headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking "
    "--disable-component-update --disable-sync --hide-scrollbars";

bool have_chromium() { return std::system("command -v chromium >/dev/null 2>&1") == 0; }

// Runs chromium on a file with a fresh, empty profile; returns its exit status.
int chromium(const std::string& args, const std::string& html, const std::string& out_file, const std::string& tag) {
  const std::string profile = "/tmp/moorspec_chromium_profile_" + tag;
  std::filesystem::remove_all(profile);
  std::filesystem::create_directories(profile);
  const std::string cmd = "timeout 180 chromium " + kFlags + " --user-data-dir=" + profile + " " + args + " file://" + html +
                          " > " + out_file + " 2>/tmp/moorspec_chromium_" + tag + ".log";
  const int status = std::system(cmd.c_str());
  std::filesystem::remove_all(profile);
  return status;
}

struct PixelStats {
  double non_white_fraction = 0;
  std::size_t distinct_colours = 0;
  int width = 0, height = 0;
};

#ifdef MOORSPEC_HAVE_PNG
PixelStats png_stats(const std::string& path) {
  PixelStats s;
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return s;
  image.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> px(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, px.data(), 0, nullptr)) return s;
  s.width = static_cast<int>(image.width);
  s.height = static_cast<int>(image.height);
  std::size_t non_white = 0;
  std::set<unsigned> colours;
  const std::size_t n = static_cast<std::size_t>(s.width) * static_cast<std::size_t>(s.height);
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned r = px[3 * i], g = px[3 * i + 1], b = px[3 * i + 2];
    if (r < 245 || g < 245 || b < 245) ++non_white;
    if (colours.size() < 100000) colours.insert((r << 16) | (g << 8) | b);
  }
  s.non_white_fraction = static_cast<double>(non_white) / static_cast<double>(n);
  s.distinct_colours = colours.size();
  return s;
}
#endif

}  // namespace

TEST_CASE("response report in headless Chromium: not blank, 16 line labels, legend, axis titles") {
  if (!have_chromium()) {
    WARN("chromium is not installed (scripts/setup installs it): browser test not run");
    return;
  }
  const std::string design = test::source_path("designs/withnell-bay/design.json");
  const std::string crit = test::source_path("designs/withnell-bay/criteria.json");
  std::string out, err;
  REQUIRE(test::run_cli("response " + design + " --hs 0.5 --tp 14 --gamma 3.3 --direction 190 --json --spectra", &out, &err) == 0);
  std::ofstream("/tmp/moorspec_report_response.json") << out;
  REQUIRE(test::run_cli("report /tmp/moorspec_report_response.json --out /tmp/moorspec_report_dir --criteria " + crit, &out, &err) == 0);
  const std::string html = "/tmp/moorspec_report_dir/report.html";
  const std::string page = test::slurp(html);
  CHECK(page.find("http://") == page.find("http://www.w3.org/2000/svg"));  // no network references but the SVG namespace
  CHECK(page.find("<script") == std::string::npos);
  REQUIRE(chromium("--dump-dom", html, "/tmp/moorspec_report_dom.html", "dom") == 0);
  const std::string dom = test::slurp("/tmp/moorspec_report_dom.html");
  REQUIRE(dom.size() > 1000);
  for (int id = 1; id <= 16; ++id) {
    INFO("line label " << id);
    CHECK(dom.find("font-weight=\"bold\">" + std::to_string(id) + "</text>") != std::string::npos);
  }
  CHECK(dom.find("class=\"legend\"") != std::string::npos);
  CHECK(dom.find("class=\"axis-title\"") != std::string::npos);
  CHECK(dom.find("wave frequency ω [rad/s]") != std::string::npos);
  CHECK(dom.find("Mooring lines") != std::string::npos);
  CHECK(dom.find("PIANC") != std::string::npos);
  REQUIRE(chromium("--window-size=900,2400 --screenshot=/tmp/moorspec_report_shot.png", html, "/dev/null", "shot") == 0);
#ifdef MOORSPEC_HAVE_PNG
  const PixelStats s = png_stats("/tmp/moorspec_report_shot.png");
  CHECK(s.width == 900);
  CHECK(s.height == 2400);
  // A blank page is all white; text, tables and the plan darken a few per cent of the pixels and
  // bring in the colours of the utilisation scale.
  CHECK(s.non_white_fraction > kPageInkMinFraction);
  CHECK(s.non_white_fraction < kPageInkMaxFraction);
  CHECK(s.distinct_colours > 50);
#else
  WARN("libpng not found at configure time: screenshot taken but not analysed");
#endif
}

TEST_CASE("operability report in headless Chromium shows the downtime rose and the month chart") {
  if (!have_chromium()) {
    WARN("chromium is not installed: browser test not run");
    return;
  }
  std::string csv = "hs_m,tp_s,direction_deg,time\n";
  for (int i = 0; i < 24; ++i)
    csv += std::to_string(0.3 + 0.1 * i) + ",13," + std::to_string(150 + 5 * (i % 12)) + ",2024-" + (i < 12 ? "03" : "09") + "-01\n";
  std::ofstream("/tmp/moorspec_report_hindcast.csv") << csv;
  const std::string design = test::source_path("designs/withnell-bay/design.json");
  const std::string crit = test::source_path("designs/withnell-bay/criteria.json");
  REQUIRE(test::run_cli("operability " + design + " --hindcast /tmp/moorspec_report_hindcast.csv --criteria " + crit +
                        " --out /tmp/moorspec_report_oper.json") == 0);
  REQUIRE(test::run_cli("report /tmp/moorspec_report_oper.json --out /tmp/moorspec_report_oper_dir") == 0);
  const std::string html = "/tmp/moorspec_report_oper_dir/report.html";
  REQUIRE(chromium("--dump-dom", html, "/tmp/moorspec_report_oper_dom.html", "oper") == 0);
  const std::string dom = test::slurp("/tmp/moorspec_report_oper_dom.html");
  CHECK(dom.find("class=\"plot rose\"") != std::string::npos);
  CHECK(dom.find("Overall downtime per month") != std::string::npos);
  CHECK(dom.find("OCIMF") != std::string::npos);
}

namespace {

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

// Renders RESULT into DIR with `moorspec report` (extra options appended) and returns Chromium's DOM.
std::string report_dom(const std::string& report_args, const std::string& dir, const std::string& tag) {
  std::string out, err;
  INFO("report " << report_args << ": " << err);
  REQUIRE(test::run_cli("report " + report_args + " --out " + dir, &out, &err) == 0);
  const std::string html = dir + "/report.html";
  const std::string page = test::slurp(html);
  CHECK(page.find("<script") == std::string::npos);
  CHECK(page.find("http://") == page.find("http://www.w3.org/2000/svg"));
  const std::string dom_file = "/tmp/moorspec_report_dom_" + tag + ".html";
  REQUIRE(chromium("--dump-dom", html, dom_file, tag) == 0);
  const std::string dom = test::slurp(dom_file);
  REQUIRE(dom.size() > 1000);
  CHECK(dom.find("class=\"legend\"") != std::string::npos);
  CHECK(dom.find("class=\"axis-title\"") != std::string::npos);
  return dom;
}

}  // namespace

TEST_CASE("sweep, optimise, validate and rao results and report --design render in headless Chromium") {
  if (!have_chromium()) {
    WARN("chromium is not installed: browser test not run");
    return;
  }
  const std::string design = test::source_path("designs/withnell-bay/design.json");
  const std::string dir = test::source_path("designs/withnell-bay");
  std::string out, err;
  SECTION("sweep: the fig. 8.5 curves and the table of points") {
    REQUIRE(test::run_cli("sweep " + design + " --vary k66 --from 2 --to 40 --steps 6 --hs 0.5 --tp 14 --direction 190 --json", &out,
                          &err) == 0);
    REQUIRE(nlohmann::json::parse(out).value("kind", "") == "sweep");
    std::ofstream("/tmp/moorspec_report_sweep.json") << out;
    const std::string dom = report_dom("/tmp/moorspec_report_sweep.json", "/tmp/moorspec_report_sweep_dir", "sweep");
    CHECK(dom.find("Yaw against k66") != std::string::npos);
    CHECK(dom.find("Natural periods against k66") != std::string::npos);
    CHECK(dom.find("k66 [GN m/rad]") != std::string::npos);
    CHECK(dom.find("breast fwd") != std::string::npos);
    CHECK(count_of(dom, "class=\"plot\"") + count_of(dom, "class=\"plot ") >= 4);
  }
  SECTION("optimise: before and after, convergence, both berth plans") {
    nlohmann::json spec = nlohmann::json::parse(test::slurp(dir + "/optimisation-swell.json"));
    spec["algorithm"]["max_evaluations"] = 30;
    // With element-law maxima (the default) the study has no feasible design: the WLL and the fender
    // rating are out of reach (docs/optimisation.md §5). The page needs a result, so they are left out.
    spec["constraints"].erase("fender_reaction");
    spec["constraints"]["working_load_limit"] = false;
    std::ofstream("/tmp/moorspec_report_opt_spec.json") << spec.dump();
    REQUIRE(test::run_cli("optimise " + design + " --spec /tmp/moorspec_report_opt_spec.json --seas " + dir +
                              "/swell-seas.json --out /tmp/moorspec_report_opt_design.json --json --quiet",
                          &out, &err) == 0);
    REQUIRE(nlohmann::json::parse(out).value("kind", "") == "optimise");
    std::ofstream("/tmp/moorspec_report_opt.json") << out;
    const std::string dom = report_dom("/tmp/moorspec_report_opt.json", "/tmp/moorspec_report_opt_dir", "opt");
    CHECK(dom.find("Variables: before and after") != std::string::npos);
    CHECK(dom.find("group:breast fwd.stiffness_scale") != std::string::npos);
    CHECK(dom.find("Objective against evaluations") != std::string::npos);
    CHECK(dom.find("Baseline: worst") != std::string::npos);
    CHECK(dom.find("Optimised: worst") != std::string::npos);
    CHECK(count_of(dom, "class=\"line-label\"") == 32);  // 16 lines in each of the two plans
    CHECK(dom.find("MEG4") != std::string::npos);
  }
  SECTION("validate: error tables and measured-against-predicted scatter per line group") {
    // The validation's own JSON writer on the baseline predictions of the Withnell Bay campaign (the
    // diagnosis search takes ~100 s and is left out here; its table is the same html_table, and
    // was looked at on a full `moorspec validate --json` run).
    // Two of its swell periods keep this to seconds.
    nlohmann::json campaign = nlohmann::json::parse(test::slurp(dir + "/campaign-1996.json"));
    campaign["design"] = design;
    nlohmann::json kept = nlohmann::json::array();
    for (const auto& p : campaign["periods"])
      if (p["id"] == "jul21" || p["id"] == "jul28") kept.push_back(p);
    REQUIRE(kept.size() == 2);
    campaign["periods"] = kept;
    std::ofstream("/tmp/moorspec_report_campaign.json") << campaign.dump();
    const validation::Campaign c = validation::read_campaign("/tmp/moorspec_report_campaign.json");
    validation::ValidationOptions o;
    o.prediction.sampled_intervals = 16;  // the record-sampling correction, short (not what is tested here)
    nlohmann::json j = validation::validation_json(validation::predict_campaign(c, {}, test::source_path("hydro"), o));
    j["kind"] = "validate";
    std::ofstream("/tmp/moorspec_report_validate.json") << j.dump();
    const std::string dom = report_dom("/tmp/moorspec_report_validate.json", "/tmp/moorspec_report_validate_dir", "validate");
    CHECK(dom.find("Measured against predicted, per line group") != std::string::npos);
    CHECK(dom.find("predicted = measured") != std::string::npos);
    CHECK(dom.find("measured [t]") != std::string::npos);
    for (const char* g : {"head", "breast fwd", "spring fwd", "spring aft", "breast aft", "stern"}) {
      INFO("group " << g);
      CHECK(count_of(dom, std::string(">") + g + "</text>") >= 2);  // in the legends of the scatters
    }
    CHECK(dom.find("Errors of the 10-minute mean maxima") != std::string::npos);
    CHECK(dom.find("TERMSIM") != std::string::npos);
  }
  SECTION("rao: moored RAOs at the requested heading") {
    REQUIRE(test::run_cli("rao " + design + " --heading 190 --json", &out, &err) == 0);
    std::ofstream("/tmp/moorspec_report_rao.json") << out;
    const std::string dom = report_dom("/tmp/moorspec_report_rao.json", "/tmp/moorspec_report_rao_dir", "rao");
    CHECK(dom.find("RAOs, direction 190.0 deg") != std::string::npos);
    CHECK(dom.find("amplitude [deg/m]") != std::string::npos);
    CHECK(dom.find("amplitude [kN/m]") != std::string::npos);
  }
  SECTION("report --design: the response run here, with spectra and RAOs") {
    const std::string crit = dir + "/criteria.json";
    const std::string dom = report_dom("--design " + design + " --hs 0.5 --tp 14 --direction 190 --criteria " + crit,
                                       "/tmp/moorspec_report_design_dir", "design");
    for (int id = 1; id <= 16; ++id) {
      INFO("line label " << id);
      CHECK(dom.find("font-weight=\"bold\">" + std::to_string(id) + "</text>") != std::string::npos);
    }
    CHECK(dom.find("Wave-frequency motion spectra") != std::string::npos);
    CHECK(dom.find("Low-frequency (slow-drift) motion spectra") != std::string::npos);
    CHECK(dom.find("difference frequency μ [rad/s]") != std::string::npos);
    CHECK(dom.find("RAOs, direction 190.0 deg") != std::string::npos);
    CHECK(dom.find("The result has no RAOs") == std::string::npos);
    CHECK(dom.find("PIANC") != std::string::npos);
  }
}

TEST_CASE("report of an unknown kind or a non-result file: exit 2 naming the file and the known kinds") {
  std::ofstream("/tmp/moorspec_report_unknown.json") << R"({"kind": "simulate", "x": 1})";
  std::string out, err;
  CHECK(test::run_cli("report /tmp/moorspec_report_unknown.json --out /tmp/moorspec_report_unknown_dir", &out, &err) == 2);
  CHECK(err.find("moorspec_report_unknown.json") != std::string::npos);
  CHECK(err.find("simulate") != std::string::npos);
  CHECK(err.find("response") != std::string::npos);
  CHECK(err.find("sweep") != std::string::npos);
  CHECK(std::count(err.begin(), err.end(), '\n') == 1);
  std::ofstream("/tmp/moorspec_report_nokind.json") << R"({"x": 1})";
  CHECK(test::run_cli("report /tmp/moorspec_report_nokind.json --out /tmp/moorspec_report_unknown_dir", &out, &err) == 2);
  CHECK(err.find("known kind") != std::string::npos);
}
