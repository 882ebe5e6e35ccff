// Moored RAOs in a report: the `rao --json` object (amplitudes per metre of wave amplitude: m/m,
// deg/m, kN/m at the database frequencies), as a page of its own (kind "rao") and as the RAO
// section of a response report (`report --design` attaches them as "raos").
#include <cmath>

#include "moorspec/report/svg.hpp"
#include "report_kinds.hpp"

namespace moorspec::report {

namespace {

std::vector<double> amplitudes(const nlohmann::json& heading, const std::string& quantity) {
  if (!heading.contains(quantity) || !heading[quantity].contains("amplitude")) return {};
  std::vector<double> v;
  for (const auto& a : heading[quantity]["amplitude"]) v.push_back(a.is_number() ? a.get<double>() : std::nan(""));
  return v;
}

}  // namespace

std::string rao_plots(const nlohmann::json& rao, std::size_t max_headings) {
  // Against the wave frequency, as the spectra (a period axis squeezes the wave band into its left
  // end: the databases reach 60 s and more).
  const std::vector<double> omega = rao["omega_rad_s"].get<std::vector<double>>();
  const nlohmann::json& headings = rao["headings"];
  const std::size_t n = headings.size();
  const std::size_t stride = n > max_headings ? (n + max_headings - 1) / max_headings : 1;
  std::string h = "<p class=\"note\">" + xml_escape(rao.value("units", "")) + "; " + xml_escape(rao.value("equation", "")) +
                  ". " + std::to_string(n) + " heading(s)" +
                  (stride > 1 ? ", every " + std::to_string(stride) + "th plotted" : std::string()) + ".</p>\n";
  for (std::size_t k = 0; k < n; k += stride) {
    const auto& hd = headings[k];
    const std::string dir = "direction " + fmt(number(hd, "direction_deg"), 1) + " deg";
    std::vector<Series> translations, rotations, manifold, lines;
    for (const char* q : {"surge", "sway", "heave"}) translations.push_back({q, omega, amplitudes(hd, q), "", false});
    for (const char* q : {"roll", "pitch", "yaw"}) rotations.push_back({q, omega, amplitudes(hd, q), "", false});
    for (const char* q : {"manifold.x", "manifold.y", "manifold.z"})
      if (hd.contains(q)) manifold.push_back({q, omega, amplitudes(hd, q), "", false});
    for (int id : {1, 4, 8, 12, 15}) {
      const std::string q = "line " + std::to_string(id);
      if (hd.contains(q)) lines.push_back({q, omega, amplitudes(hd, q), "", false});
    }
    h += "<h3>RAOs, " + dir + "</h3>\n";
    h += line_plot(translations, {"CoG translations, " + dir, "wave frequency ω [rad/s]", "amplitude [m/m]", false, 660, 300});
    h += line_plot(rotations, {"Rotations, " + dir, "wave frequency ω [rad/s]", "amplitude [deg/m]", false, 660, 300});
    if (!manifold.empty())
      h += line_plot(manifold, {"Manifold motions, " + dir, "wave frequency ω [rad/s]", "amplitude [m/m]", false, 660, 300});
    if (!lines.empty())
      h += line_plot(lines, {"Line tensions, " + dir, "wave frequency ω [rad/s]", "amplitude [kN/m]", false, 660, 300});
  }
  return h;
}

std::string render_rao(const nlohmann::json& r, const ReportContext&) {
  std::string h = "<h2>Moored RAOs</h2>\n<p>water level " + fmt(number(r, "water_level_m"), 2) + " m (chart datum), loading " +
                  fmt(number(r, "loading_pct"), 0) + " %, draft " + fmt(number(r, "draft_m"), 2) + " m; hydro database: " +
                  xml_escape(text(r, "hydro")) + "</p>\n";
  h += rao_plots(r);
  std::vector<std::vector<std::string>> rows;
  if (r.contains("natural_periods_s"))
    for (auto& [mode, t] : r["natural_periods_s"].items()) rows.push_back({mode, t.is_number() ? fmt(t.get<double>(), 2) : "–"});
  h += "<h2>Natural periods</h2>\n" + html_table({"mode", "period [s]"}, rows);
  h += warnings_section(r);
  return h;
}

}  // namespace moorspec::report
