// Report of a `moorspec sweep --json` result: the curves of the report's figure 8.5 (yaw, sway and
// breast-line maxima and the natural periods against the varied parameter), line maxima per group,
// and the table of points.
#include <cmath>
#include <map>

#include "moorspec/report/svg.hpp"
#include "report_kinds.hpp"

namespace moorspec::report {

namespace {

// Value of `key` in each evaluated point (NaN where the point failed or the value is absent).
std::vector<double> column(const nlohmann::json& points, const char* key) {
  std::vector<double> v;
  for (const auto& p : points) v.push_back(number(p, key));
  return v;
}

std::vector<double> period_column(const nlohmann::json& points, const char* mode) {
  std::vector<double> v;
  for (const auto& p : points)
    v.push_back(p.contains("natural_periods_s") ? number(p["natural_periods_s"], mode) : std::nan(""));
  return v;
}

}  // namespace

std::string render_sweep(const nlohmann::json& r, const ReportContext&) {
  const std::string vary = r.value("vary", "");
  const std::string unit = r.value("unit", "-");
  const std::string x_label = vary + " [" + unit + "]";
  const nlohmann::json& points = r["points"];
  std::string h = "<h2>Sweep</h2>\n<p>" + xml_escape(vary) + " from " + fmt(number(points.front(), "value"), 3) + " to " +
                  fmt(number(points.back(), "value"), 3) + " " + xml_escape(unit) + " in " + std::to_string(points.size()) +
                  " steps; water level " + fmt(number(r, "water_level_m"), 2) + " m (chart datum), loading " +
                  fmt(number(r, "loading_pct"), 0) + " %; hydro database: " + xml_escape(text(r, "hydro")) + "</p>\n";
  if (r.contains("sea") && r["sea"].contains("systems"))
    for (const auto& s : r["sea"]["systems"])
      h += "<p>sea: " + xml_escape(s.value("spectrum", "")) + ", direction " + fmt(number(s, "direction_deg"), 0) + " deg (" +
           xml_escape(s.value("spreading", "")) + ")</p>\n";
  h += "<p class=\"note\">" + xml_escape(r.value("first_order_only", "")) + ". Maxima: expected 3-hour maxima of the deviation "
       "from the mean (eq. 6.4/6.5); line totals add the static tension.</p>\n" + linearisation_paragraph(r);
  const std::vector<double> x = column(points, "value");
  h += line_plot({{"yaw, expected 3-h max [deg]", x, column(points, "yaw_max_3h_deg"), "", false},
                  {"yaw, significant [deg]", x, column(points, "yaw_significant_deg"), "", false}},
                 {"Yaw against " + vary, x_label, "yaw [deg]", false, 660, 320});
  h += line_plot({{"sway at the CoG, expected 3-h max [m]", x, column(points, "sway_max_3h_m"), "", false},
                  {"manifold surge, expected 3-h max [m]", x, column(points, "manifold_surge_max_3h_m"), "", false},
                  {"manifold sway, expected 3-h max [m]", x, column(points, "manifold_sway_max_3h_m"), "", false}},
                 {"Sway and manifold motions against " + vary, x_label, "motion [m]", false, 660, 320});
  // Line maxima: the worst line of each group, dynamic part.
  std::map<std::string, std::vector<double>> by_group;
  std::vector<std::string> group_order;
  const auto groups = r.contains("line_groups") ? r["line_groups"].get<std::vector<std::string>>() : std::vector<std::string>{};
  for (const auto& g : groups)
    if (!by_group.count(g)) {
      by_group[g] = std::vector<double>(points.size(), std::nan(""));
      group_order.push_back(g);
    }
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!points[k].contains("line_max_3h_t")) continue;
    const auto t = points[k]["line_max_3h_t"].get<std::vector<double>>();
    for (std::size_t i = 0; i < t.size() && i < groups.size(); ++i) {
      double& m = by_group[groups[i]][k];
      m = std::isnan(m) ? t[i] : std::max(m, t[i]);
    }
  }
  std::vector<Series> line_series;
  for (const auto& g : group_order) line_series.push_back({g, x, by_group[g], "", false});
  h += line_plot(line_series, {"Largest line load per group (dynamic, expected 3-h max)", x_label, "tension [t]", false, 660, 340});
  // Natural periods and the sea's peak period (the resonance of fig. 8.5).
  const double tp = number(r, "sea_peak_period_s");
  h += line_plot({{"sway natural period", x, period_column(points, "sway"), "", false},
                  {"yaw natural period", x, period_column(points, "yaw"), "", false},
                  {"surge natural period", x, period_column(points, "surge"), "", false},
                  {"sea peak period", {x.front(), x.back()}, {tp, tp}, "#7f7f7f", false}},
                 {"Natural periods against " + vary, x_label, "period [s]", false, 660, 320});
  std::vector<std::vector<std::string>> peaks;
  for (const char* k : {"yaw_peak", "sway_peak", "breast_peak"})
    if (r.contains(k))
      peaks.push_back({k, fmt(number(r[k], "value"), 3) + " " + unit, fmt(number(r[k], "yaw_period_s"), 2),
                       fmt(number(r[k], "sway_period_s"), 2)});
  h += "<h2>Peaks</h2>\n" + html_table({"largest", "at", "yaw period [s]", "sway period [s]"}, peaks) +
       "<p class=\"note\">sea peak period " + fmt(tp, 2) + " s</p>\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& p : points) {
    if (p.contains("failure")) {
      rows.push_back({fmt(number(p, "value"), 3), "no solution: " + p.value("failure", ""), "", "", "", "", "", ""});
      continue;
    }
    rows.push_back({fmt(number(p, "value"), 3), fmt(number(p, "k66_GN_m_rad"), 1), fmt(number(p["natural_periods_s"], "sway"), 2),
                    fmt(number(p["natural_periods_s"], "yaw"), 2), fmt(number(p, "yaw_significant_deg"), 3),
                    fmt(number(p, "yaw_max_3h_deg"), 3), fmt(number(p, "sway_max_3h_m"), 3), fmt(number(p, "breast_max_3h_t"), 2)});
  }
  h += "<h2>Points</h2>\n" + html_table({x_label, "k66 [GN m/rad]", "T sway [s]", "T yaw [s]", "yaw signif. [deg]",
                                         "yaw 3-h max [deg]", "sway 3-h max [m]", "breast 3-h max [t]"}, rows);
  if (r.contains("notes") && !r["notes"].empty()) {
    h += "<h2>Notes</h2>\n<ul>";
    for (const auto& n : r["notes"]) h += "<li>" + xml_escape(n.get<std::string>()) + "</li>";
    h += "</ul>\n";
  }
  h += warnings_section(r);
  return h;
}

}  // namespace moorspec::report
