// Reports of `moorspec batch` (JSON) and `moorspec operability` results.
#include <cmath>

#include "moorspec/report/svg.hpp"
#include "report_kinds.hpp"

namespace moorspec::report {

std::string render_batch(const nlohmann::json& r, const ReportContext& ctx) {
  std::string h = "<h2>Batch</h2>\n<p>" + xml_escape(r.value("model", "")) + "</p>\n<p>" + std::to_string(r["summary"].value("cases", 0)) +
                  " cases, " + std::to_string(r["summary"].value("failed", 0)) + " failed, " +
                  std::to_string(r["summary"].value("passed_all_criteria", 0)) + " pass every criterion.</p>\n";
  if (!r["criteria"].empty()) h += "<h2>Criteria</h2>\n" + criteria_table(r["criteria"]);
  Series worst{"worst line", {}, {}, "#d62728", true};
  std::vector<double> max_pct(r["lines"].size(), 0.0);
  std::vector<std::vector<std::string>> failed;
  for (const auto& c : r["cases"]) {
    if (c["status"] != "ok") {
      failed.push_back({std::to_string(c.value("row", 0)), c.value("id", ""), c.value("reason", "")});
      continue;
    }
    worst.x.push_back(number(c["input"], "hs_m"));
    worst.y.push_back(number(c["measures"], "line_utilisation_pct_wll"));
    const auto p = c["lines_pct_wll"].get<std::vector<double>>();
    for (std::size_t i = 0; i < p.size() && i < max_pct.size(); ++i) max_pct[i] = std::max(max_pct[i], p[i]);
  }
  h += line_plot({worst}, {"Worst line per case", "significant wave height Hs [m]", "mean + 3-h max / WLL [%]", false, 660, 340});
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < r["lines"].size(); ++i)
    rows.push_back({std::to_string(r["lines"][i].value("id", 0)), r["lines"][i].value("group", ""), fmt(number(r["lines"][i], "wll_kN"), 0),
                    fmt(max_pct[i], 1), r["lines"][i].value("wll_rule", "") + "; " + r["lines"][i].value("wll_source", "")});
  if (ctx.design) {
    std::vector<double> util;
    for (double p : max_pct) util.push_back(p / 100);
    const auto& conds = r["conditions"];
    nlohmann::json at = conds.empty() ? nlohmann::json::object() : conds[0];
    h += berth_plan_svg(*ctx.design, equilibrium_at(*ctx.design, at), util, "Berth plan: largest line load over the batch / WLL");
  }
  h += "<h2>Lines: largest utilisation over the batch</h2>\n" + html_table({"line", "group", "WLL [kN]", "max % WLL", "WLL rule; source"}, rows);
  if (!failed.empty()) {
    if (failed.size() > 50) failed.resize(50);
    h += "<h2>Failed cases</h2>\n" + html_table({"row", "id", "reason"}, failed);
  }
  return h;
}

std::string render_operability(const nlohmann::json& r, const ReportContext&) {
  std::string h = "<h2>Operability</h2>\n<p>" + xml_escape(r.value("definition", "")) + "</p>\n<p>" + xml_escape(r.value("model", "")) + "</p>\n";
  h += "<h2>Criteria</h2>\n" + criteria_table(r["criteria"]);
  std::vector<std::string> ids;
  for (const auto& c : r["criteria"]) ids.push_back(c.value("id", ""));
  std::vector<std::string> header = {"group", "cases", "weight"};
  for (const auto& id : ids) header.push_back(id + " [%]");
  header.push_back("overall [%]");
  auto row = [&](const nlohmann::json& g) {
    std::vector<std::string> cells = {g.value("label", ""), std::to_string(g.value("cases", 0)), fmt(number(g, "weight"), 2)};
    for (const auto& id : ids) cells.push_back(fmt(number(g["downtime_pct"], id.c_str()), 2));
    cells.push_back(fmt(number(g, "overall_downtime_pct"), 2));
    return cells;
  };
  std::vector<std::vector<std::string>> rows = {row(r["total"])};
  std::vector<double> centre, overall;
  double width = 30;
  for (const auto& s : r["direction_sectors"]) {
    centre.push_back(number(s, "centre_deg"));
    overall.push_back(number(s, "overall_downtime_pct"));
    width = number(s, "width_deg");
    if (s.value("cases", 0) > 0) rows.push_back(row(s));
  }
  h += "<h2>Downtime</h2>\n" + html_table(header, rows);
  h += downtime_rose(centre, overall, width, "Overall downtime per wave direction sector");
  if (!r["months"].empty()) {
    std::vector<std::string> labels;
    std::vector<double> v;
    rows.clear();
    for (const auto& m : r["months"]) {
      labels.push_back(m.value("label", "").substr(6));
      v.push_back(number(m, "overall_downtime_pct"));
      rows.push_back(row(m));
    }
    h += bar_chart(labels, v, {"Overall downtime per month", "month [-]", "downtime [%]", false, 660, 300});
    h += html_table(header, rows);
  }
  const auto& f = r["failed"];
  h += "<p class=\"note\">" + std::to_string(f.value("cases", 0)) + " cases failed and are left out of the downtime (weight " +
       fmt(number(f, "weight"), 2) + ").</p>\n";
  return h;
}

}  // namespace moorspec::report
