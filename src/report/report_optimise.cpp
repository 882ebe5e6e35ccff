// Report of a `moorspec optimise --json` result: variables, objective, constraints and natural
// periods before and after, the line loads of both designs, the convergence history, and the
// berth plans of the baseline and the optimised design.
#include <cmath>

#include "moorspec/batch/session.hpp"
#include "moorspec/report/svg.hpp"
#include "report_kinds.hpp"

namespace moorspec::report {

namespace {

std::string value_text(const nlohmann::json& v) {
  if (v.is_number()) return fmt(v.get<double>(), 3);
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

// Utilisation (fraction of WLL) of each line of an assessment, in the design's line order.
std::vector<double> utilisation(const nlohmann::json& assessment) {
  std::vector<double> u;
  if (assessment.contains("lines_worst_over_sea_states"))
    for (const auto& l : assessment["lines_worst_over_sea_states"]) u.push_back(number(l, "utilisation_pct_wll") / 100);
  return u;
}

}  // namespace

std::string render_optimise(const nlohmann::json& r, const ReportContext& ctx) {
  const nlohmann::json& base = r["baseline"];
  const nlohmann::json& best = r["optimised"];
  const nlohmann::json berth = r.value("berth", nlohmann::json::object());
  std::string h = "<h2>Optimisation</h2>\n<p>specification " + xml_escape(r.value("spec", "")) + "; optimised design written to " +
                  xml_escape(r.value("optimised_design", "")) + "; water level " + fmt(number(berth, "water_level_m"), 2) +
                  " m (chart datum), loading " + fmt(number(berth, "loading_pct"), 0) + " %, depth " +
                  fmt(number(berth, "water_depth_m"), 2) + " m; hydro database: " + xml_escape(text(r, "hydro")) + "</p>\n";
  const auto& alg = r.value("algorithm", nlohmann::json::object());
  h += "<p>" + std::to_string(r.value("evaluations", 0)) + " evaluations in " + fmt(number(r, "seconds"), 1) + " s (" +
       xml_escape(alg.value("global", "")) + " then " + xml_escape(alg.value("local", "")) + ", seed " +
       std::to_string(alg.value("seed", 0)) + ")";
  if (r.contains("stages"))
    for (const auto& s : r["stages"]) h += "; " + xml_escape(s.get<std::string>());
  h += ".</p>\n<p class=\"note\">" + xml_escape(r.value("first_order_only", "")) + "</p>\n" + linearisation_paragraph(r);
  std::vector<std::vector<std::string>> rows;
  for (const auto& s : r.value("sea_states", nlohmann::json::array()))
    rows.push_back({s.value("name", ""), fmt(number(s, "probability"), 3)});
  h += "<h2>Design sea states</h2>\n" + html_table({"sea state", "probability"}, rows);
  rows.clear();
  for (const auto& v : r["variables"]) {
    std::string range = v.contains("bounds") ? "[" + value_text(v["bounds"][0]) + ", " + value_text(v["bounds"][1]) + "]"
                                             : v.contains("choices") ? v["choices"].dump() : "";
    rows.push_back({v.value("name", ""), v.value("unit", ""), range, value_text(v["baseline"]), value_text(v["optimised"])});
  }
  h += "<h2>Variables: before and after</h2>\n" + html_table({"variable", "unit", "range", "baseline", "optimised"}, rows);
  rows.clear();
  const double obj0 = base.contains("objective") ? number(base["objective"], "value_normalised") : std::nan("");
  const double obj1 = best.contains("objective") ? number(best["objective"], "value_normalised") : std::nan("");
  rows.push_back({"objective (normalised to the baseline)", "-", "", fmt(obj0, 4), fmt(obj1, 4), "", ""});
  if (base.contains("objective") && base["objective"].contains("terms"))
    for (std::size_t k = 0; k < base["objective"]["terms"].size(); ++k) {
      const auto& t0 = base["objective"]["terms"][k];
      const auto t1 = best["objective"]["terms"].size() > k ? best["objective"]["terms"][k] : nlohmann::json::object();
      std::string groups;
      for (const auto& g : t0.value("groups", nlohmann::json::array())) groups += (groups.empty() ? "" : ", ") + g.get<std::string>();
      rows.push_back({"objective term " + t0.value("quantity", "") + (groups.empty() ? "" : " (" + groups + ")"), "", "",
                      fmt(number(t0, "value"), 3), fmt(number(t1, "value"), 3), "", t0.value("over_sea_states", "")});
    }
  const auto& c0 = base.value("constraints", nlohmann::json::array());
  const auto& c1 = best.value("constraints", nlohmann::json::array());
  for (std::size_t k = 0; k < c0.size(); ++k) {
    const auto after = k < c1.size() ? c1[k] : nlohmann::json::object();
    rows.push_back({c0[k].value("name", ""), c0[k].value("unit", ""), fmt(number(c0[k], "limit"), 2), fmt(number(c0[k], "value"), 2),
                    fmt(number(after, "value"), 2), after.value("satisfied", false) ? "pass" : "FAIL",
                    after.value("governing", "") + "; " + c0[k].value("source", "")});
  }
  h += "<h2>Objective and constraints: before and after</h2>\n" +
       html_table({"quantity", "unit", "limit", "baseline", "optimised", "optimised verdict", "governing; source"}, rows);
  rows.clear();
  for (const char* mode : {"surge", "sway", "heave", "roll", "pitch", "yaw"}) {
    const double t0 = base.contains("natural_periods_s") ? number(base["natural_periods_s"], mode) : std::nan("");
    const double t1 = best.contains("natural_periods_s") ? number(best["natural_periods_s"], mode) : std::nan("");
    rows.push_back({mode, fmt(t0, 2), fmt(t1, 2)});
  }
  h += "<h2>Natural periods: before and after</h2>\n" + html_table({"mode", "baseline [s]", "optimised [s]"}, rows);
  // Line loads of both designs (worst over the sea states).
  const std::vector<double> u0 = utilisation(base), u1 = utilisation(best);
  std::vector<double> ids;
  for (const auto& l : base.value("lines_worst_over_sea_states", nlohmann::json::array())) ids.push_back(number(l, "id"));
  std::vector<double> p0, p1;
  for (double u : u0) p0.push_back(100 * u);
  for (double u : u1) p1.push_back(100 * u);
  h += "<h2>Line loads: before and after</h2>\n" +
       line_plot({{"baseline", ids, p0, "#7f7f7f", true}, {"optimised", ids, p1, "#d62728", true}},
                 {"Mean + expected 3-h maximum, worst design sea state", "line number [-]", "utilisation [% WLL]", false, 660, 320});
  rows.clear();
  const auto& l0 = base.value("lines_worst_over_sea_states", nlohmann::json::array());
  const auto& l1 = best.value("lines_worst_over_sea_states", nlohmann::json::array());
  for (std::size_t i = 0; i < l0.size(); ++i) {
    const auto after = i < l1.size() ? l1[i] : nlohmann::json::object();
    rows.push_back({std::to_string(l0[i].value("id", 0)), l0[i].value("group", ""), fmt(number(l0[i], "wll_t"), 1),
                    fmt(number(l0[i], "mean_t"), 2), fmt(number(l0[i], "max_3h_t"), 2), fmt(number(l0[i], "utilisation_pct_wll"), 1),
                    fmt(number(after, "mean_t"), 2), fmt(number(after, "max_3h_t"), 2), fmt(number(after, "utilisation_pct_wll"), 1)});
  }
  h += html_table({"line", "group", "WLL [t]", "baseline mean [t]", "baseline 3-h max [t]", "baseline % WLL", "optimised mean [t]",
                   "optimised 3-h max [t]", "optimised % WLL"}, rows);
  // Convergence.
  Series tried{"objective of each evaluation", {}, {}, "#1f77b4", true}, feasible{"best feasible so far", {}, {}, "#d62728", false};
  for (const auto& e : r.value("history", nlohmann::json::array())) {
    if (e.value("failed", false)) continue;
    tried.x.push_back(number(e, "evaluation"));
    tried.y.push_back(number(e, "objective"));
    feasible.x.push_back(number(e, "evaluation"));
    feasible.y.push_back(number(e, "best_feasible"));
  }
  h += "<h2>Convergence</h2>\n" +
       line_plot({tried, feasible}, {"Objective against evaluations", "evaluation [-]", "objective / baseline [-]", false, 660, 320});
  // Berth plans of both designs.
  if (ctx.design) {
    const nlohmann::json at = {{"water_level_m", number(berth, "water_level_m")}, {"loading_pct", number(berth, "loading_pct")}};
    h += "<h2>Berth plans</h2>\n" +
         berth_plan_svg(*ctx.design, equilibrium_at(*ctx.design, at), u0, "Baseline: worst mean + 3-h maximum / WLL");
    const std::string optimised_path = r.value("optimised_design", "");
    try {
      const Design optimised = batch::load_prepared_design(optimised_path);
      h += berth_plan_svg(optimised, equilibrium_at(optimised, at), u1, "Optimised: worst mean + 3-h maximum / WLL");
    } catch (const std::exception& e) {
      h += "<p class=\"note\">optimised design not readable from here (" + xml_escape(e.what()) + ")</p>\n";
    }
  }
  if (r.contains("notes") && !r["notes"].empty()) {
    h += "<h2>Notes</h2>\n<ul>";
    for (const auto& n : r["notes"]) h += "<li>" + xml_escape(n.is_string() ? n.get<std::string>() : n.dump()) + "</li>";
    h += "</ul>\n";
  }
  h += warnings_section(r);
  return h;
}

}  // namespace moorspec::report
