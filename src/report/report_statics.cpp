// Reports of `moorspec static` and `moorspec tide` results.
#include "moorspec/report/svg.hpp"
#include "report_kinds.hpp"

namespace moorspec::report {

std::string render_static(const nlohmann::json& r, const ReportContext& ctx) {
  std::string h = "<h2>Static equilibrium</h2>\n<p>water level " + fmt(number(r, "water_level_m"), 2) + " m, loading " +
                  fmt(number(r, "loading_pct"), 0) + " %, draft " + fmt(number(r, "draft_m"), 2) + " m</p>\n";
  std::vector<std::pair<double, std::string>> wll;
  if (ctx.design) wll = line_wll(*ctx.design);
  std::vector<double> util;
  std::vector<std::vector<std::string>> rows;
  const auto& lines = r["lines"];
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const double t = number(lines[i], "tension_kN") * units::kN;
    util.push_back(i < wll.size() ? t / wll[i].first : std::nan(""));
    rows.push_back({std::to_string(lines[i].value("id", 0)), lines[i].value("group", ""), fmt(number(lines[i], "tension_t"), 2),
                    fmt(number(lines[i], "utilisation_pct_mbl"), 1), fmt(100 * util.back(), 1),
                    i < wll.size() ? wll[i].second : "design not read"});
  }
  if (ctx.design)
    h += berth_plan_svg(*ctx.design, equilibrium_at(*ctx.design, r), util, "Berth plan: static tension / WLL");
  h += "<h2>Mooring lines</h2>\n" + html_table({"line", "group", "tension [t]", "% MBL", "% WLL", "WLL rule (source)"}, rows);
  rows.clear();
  for (const auto& f : r["fenders"]) {
    std::vector<std::string> row;
    for (auto& [k, v] : f.items()) row.push_back(k + ": " + (v.is_number() ? fmt(v.get<double>(), 2) : v.dump()));
    rows.push_back({f.value("id", ""), row.empty() ? "" : nlohmann::json(row).dump()});
  }
  h += "<h2>Fenders</h2>\n" + html_table({"fender", "values"}, rows);
  rows.clear();
  if (r.contains("natural_periods_s") && r["natural_periods_s"].is_array()) {
    const char* modes[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
    for (std::size_t i = 0; i < r["natural_periods_s"].size() && i < 6; ++i)
      rows.push_back({modes[i], r["natural_periods_s"][i].is_number() ? fmt(r["natural_periods_s"][i].get<double>(), 2) : "–"});
  }
  h += "<h2>Natural periods</h2>\n" + html_table({"mode", "period [s]"}, rows);
  return h;
}

std::string render_tide(const nlohmann::json& r, const ReportContext&) {
  std::string h = "<h2>Line-force changes with water level and loading (Table B.1 method)</h2>\n";
  const auto ids = r["line_ids"].get<std::vector<int>>();
  std::vector<std::string> header = {"case"};
  for (int id : ids) header.push_back("line " + std::to_string(id) + " [t]");
  std::vector<std::vector<std::string>> rows;
  std::vector<Series> series;
  std::size_t n = 0;
  for (const auto& row : r["table"]) {
    std::vector<std::string> cells = {"level " + fmt(number(row, "water_level_m"), 2) + " m, loading " + fmt(number(row, "loading_pct"), 0) + " %"};
    const auto dt = row.contains("delta_tension_t") ? row["delta_tension_t"].get<std::vector<double>>() : std::vector<double>{};
    for (double v : dt) cells.push_back(fmt(v, 2));
    rows.push_back(cells);
    std::vector<double> x;
    for (std::size_t i = 0; i < dt.size(); ++i) x.push_back(static_cast<double>(ids[i]));
    if (n++ < 10) series.push_back({cells[0], x, dt, "", true});
  }
  h += line_plot(series, {"Change of line tension from the reference state", "line number [-]", "ΔT [t]", false, 660, 340});
  h += html_table(header, rows);
  return h;
}

}  // namespace moorspec::report
