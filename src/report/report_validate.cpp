// Report of a `moorspec validate --json` result: the periods used, error tables per line group
// (moorspec, TERMSIM, the extended model), measured-against-predicted scatter per line group for
// the 10-minute mean maxima and the 3-hour maxima, the diagnosis of candidate causes and the
// extension's decision.
#include <algorithm>
#include <cmath>
#include <map>

#include "moorspec/report/svg.hpp"
#include "report_kinds.hpp"

namespace moorspec::report {

namespace {

// Error table rows of one model: overall, per line group, per loading.
void error_rows(const std::string& model, const nlohmann::json& table, std::vector<std::vector<std::string>>& rows) {
  auto row = [&](const std::string& label, const nlohmann::json& m) {
    rows.push_back({model, label, std::to_string(m.value("count", 0)), fmt(number(m, "mean_abs_pct"), 1), fmt(number(m, "bias_pct"), 1),
                    fmt(number(m, "rms_log_ratio"), 3)});
  };
  if (!table.is_object()) return;
  if (table.contains("overall")) row("all lines", table["overall"]);
  if (table.contains("per_group"))
    for (auto& [g, m] : table["per_group"].items()) row(g, m);
  if (table.contains("per_loading"))
    for (auto& [g, m] : table["per_loading"].items()) row("loading " + g, m);
}

// Measured (x) against predicted (y) per line group over the periods used: one series per group,
// and the line y = x.
std::string scatter(const nlohmann::json& periods, const char* statistic, const char* predicted_key, const std::string& title) {
  std::map<std::string, Series> by_group;
  std::vector<std::string> order;
  double top = 0;
  for (const auto& p : periods) {
    if (p.value("status", "") != "used" || !p.contains("lines")) continue;  // the diagnosed periods
    for (const auto& l : p["lines"]) {
      if (!l.contains(statistic)) continue;
      const double m = number(l[statistic], "measured_t"), q = number(l[statistic], predicted_key);
      if (!std::isfinite(m) || !std::isfinite(q)) continue;
      const std::string g = l.value("group", "");
      if (!by_group.count(g)) {
        by_group[g] = Series{g, {}, {}, "", true};
        order.push_back(g);
      }
      by_group[g].x.push_back(m);
      by_group[g].y.push_back(q);
      top = std::max({top, m, q});
    }
  }
  std::vector<Series> series;
  for (const auto& g : order) series.push_back(by_group[g]);
  series.push_back({"predicted = measured", {0, top}, {0, top}, "#7f7f7f", false});
  return line_plot(series, {title, "measured [t]", "predicted [t]", false, 660, 420});
}

}  // namespace

std::string render_validate(const nlohmann::json& r, const ReportContext&) {
  const nlohmann::json& periods = r["periods"];
  std::string h = "<h2>Validation</h2>\n<p>campaign: " + xml_escape(r.value("campaign", "")) + "; " +
                  std::to_string(r.value("periods_used", 0)) + " periods diagnosed";
  if (r.contains("performance"))
    h += "; " + std::to_string(r["performance"].value("response_analyses", 0)) + " response analyses in " +
         fmt(number(r["performance"], "wall_time_s"), 0) + " s";
  h += "</p>\n<p class=\"note\">Line tensions in tonnes-force (1 t = 9.80665 kN). Predicted: moorspec's mean + mean of the "
       "10-minute maxima (eq. 6.3) and mean + expected 3-hour maximum (eq. 6.4/6.5) at each period's measured conditions.</p>\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& p : periods)
    rows.push_back({p.value("id", ""), p.value("category", ""), fmt(number(p, "loading_pct"), 0), fmt(number(p, "water_level_m"), 2),
                    p.value("status", ""), p.value("reason", "")});
  h += "<h2>Periods</h2>\n" + html_table({"period", "category", "loading [%]", "water level [m]", "status", "reason"}, rows);
  for (const auto& [statistic, label] : {std::pair<const char*, const char*>{"max_10min", "10-minute mean maxima"},
                                         std::pair<const char*, const char*>{"max_3h", "3-hour maxima"}}) {
    rows.clear();
    if (r.contains("errors_baseline")) error_rows("moorspec", r["errors_baseline"].value(statistic, nlohmann::json()), rows);
    if (r.contains("errors_termsim")) error_rows("TERMSIM", r["errors_termsim"].value(statistic, nlohmann::json()), rows);
    if (r.contains("errors_extended")) error_rows("extended", r["errors_extended"].value(statistic, nlohmann::json()), rows);
    if (r.contains("errors_cross_validated"))
      error_rows("extended, cross-validated", r["errors_cross_validated"].value(statistic, nlohmann::json()), rows);
    h += std::string("<h2>Errors of the ") + label + "</h2>\n<p class=\"note\">error = predicted / measured - 1 per line; bias: "
         "mean error; rms ln: root-mean-square of ln(predicted / measured).</p>\n" +
         html_table({"model", "lines", "n", "mean |error| [%]", "bias [%]", "rms ln [-]"}, rows);
  }
  h += "<h2>Measured against predicted, per line group</h2>\n<p class=\"note\">One point per line and diagnosed period "
       "(status used); periods only compared (e.g. wind-dominated, not modelled) are in the table above.</p>\n";
  h += scatter(periods, "max_10min", "predicted_t", "moorspec: 10-minute mean maxima of the line tensions");
  h += scatter(periods, "max_3h", "predicted_t", "moorspec: 3-hour maxima of the line tensions");
  h += scatter(periods, "max_10min", "termsim_t", "TERMSIM (the report's runs): 10-minute mean maxima");
  rows.clear();
  for (const auto& d : r.value("diagnosis", nlohmann::json::array()))
    rows.push_back({d.value("cause", ""), d.value("extension", ""), fmt(100 * number(d, "explained_variance"), 1),
                    fmt(number(d, "p_value"), 3), fmt(number(d, "cross_validated_gain_pct"), 1),
                    d.value("parameter", "") + " = " + fmt(number(d, "estimate"), 3) + " ± " + fmt(number(d, "uncertainty"), 3) +
                        (d.value("at_range_bound", false) ? " (at range bound)" : ""),
                    d.value("significant", false) ? "yes" : "no"});
  h += "<h2>Diagnosis of candidate causes</h2>\n";
  if (r.contains("diagnosis_method"))
    h += "<p class=\"note\">p: " + xml_escape(r["diagnosis_method"].value("p_value", "")) + "; significant: " +
         xml_escape(r["diagnosis_method"].value("significant", "")) + "</p>\n";
  h += html_table({"cause", "extension", "explained [%]", "p (family-wise)", "CV gain [%]", "fitted parameter", "significant"}, rows);
  rows.clear();
  for (const auto& c : r.value("confounded", nlohmann::json::array()))
    rows.push_back({c.contains("causes") ? c["causes"].dump() : "", fmt(number(c, "sensitivity_correlation"), 2)});
  if (!rows.empty()) h += "<p>Causes that cannot be told apart:</p>\n" + html_table({"causes", "sensitivity correlation"}, rows);
  if (r.contains("extension")) {
    const auto& e = r["extension"];
    h += "<h2>Extension</h2>\n<p>" + xml_escape(e.value("decision", "")) + "</p>\n";
    if (r.contains("gain"))
      h += "<p>gain: in-sample " + fmt(number(r["gain"], "in_sample_pct"), 1) + " %, cross-validated " +
           fmt(number(r["gain"], "cross_validated_pct"), 1) + " % (" + xml_escape(r["gain"].value("definition", "")) + ")</p>\n";
  }
  h += warnings_section(r);
  return h;
}

}  // namespace moorspec::report
