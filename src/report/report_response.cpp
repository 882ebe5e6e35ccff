// Report of a `moorspec response` result: berth plan, lines against MBL and WLL, fenders, manifold
// motions against criteria, natural periods, response spectra.
#include <cmath>

#include "moorspec/report/svg.hpp"
#include "report_kinds.hpp"

namespace moorspec::report {

double number(const nlohmann::json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_number() ? j[key].get<double>() : std::nan("");
}

std::string text(const nlohmann::json& j, const char* key) {
  if (!j.is_object() || !j.contains(key) || j[key].is_null()) return "";
  return j[key].is_string() ? j[key].get<std::string>() : j[key].dump();
}

std::string warnings_section(const nlohmann::json& r) {
  if (!r.is_object() || !r.contains("warnings") || !r["warnings"].is_array() || r["warnings"].empty()) return "";
  std::string h = "<h2>Warnings</h2>\n<ul>";
  for (const auto& w : r["warnings"])
    h += "<li>" + xml_escape(w.is_string() ? w.get<std::string>() : w.is_object() ? text(w, "message") : w.dump()) + "</li>";
  return h + "</ul>\n";
}

std::string linearisation_paragraph(const nlohmann::json& r) {
  if (!r.is_object() || (!r.contains("linearisation") && !r.contains("maxima"))) return "";
  const std::string method = text(r, "linearisation"), maxima = text(r, "maxima");
  std::string h = "<p class=\"linearisation\">Lines and fenders: ";
  if (method == "tangent")
    h += "tangent linearisation at the static mean";
  else if (method == "equivalent")
    h += "equivalent (Gaussian) linearisation, iterated to consistency with each sea state's response";
  else
    h += "linearisation " + xml_escape(method.empty() ? "not recorded" : method);
  h += " (docs/linearisation.md &sect;7); maxima ";
  if (maxima == "element_law")
    h += "through the element laws";
  else if (maxima == "gaussian_force")
    h += "of the linearised force taken Gaussian";
  else
    h += xml_escape(maxima.empty() ? "not recorded" : maxima);
  h += " (&sect;8)";
  const double unconverged = number(r, "linearisation_not_converged_evaluations");
  if (unconverged > 0) h += "; " + fmt(unconverged, 0) + " evaluations did not converge (the last iterate used)";
  return h + ".</p>\n";
}

Equilibrium equilibrium_at(const Design& design, const nlohmann::json& r) {
  BerthCondition c;
  if (r.contains("water_level_m") && r["water_level_m"].is_number()) c.water_level_m = r["water_level_m"];
  if (r.contains("loading_pct") && r["loading_pct"].is_number()) c.loading_pct = r["loading_pct"];
  return solve_equilibrium(MooringModel(design, c));
}

std::vector<std::pair<double, std::string>> line_wll(const Design& d) {
  std::vector<std::pair<double, std::string>> out;
  for (const auto& l : d.lines) {
    const LineSegment* gov = nullptr;
    const double wll = l.working_load_limit_N(&gov);
    const WorkingLoadLimit rule = working_load_limit(gov ? gov->type->material : LineMaterial::unspecified);
    out.emplace_back(wll, fmt(100 * rule.fraction_of_mbl, 0) + " % MBL (" + rule.material + ")");
  }
  return out;
}

std::string criteria_table(const nlohmann::json& crit) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& c : crit)
    rows.push_back({c.value("id", ""), c.value("measure", ""), fmt(number(c, "limit"), 2) + " " + c.value("unit", ""),
                    c.value("statistic", ""), c.value("source", "") + "; " + c.value("clause", ""), c.value("note", "")});
  return html_table({"criterion", "measure", "limit", "statistic", "source; clause", "note"}, rows);
}

std::string render_response(const nlohmann::json& r, const ReportContext& ctx) {
  std::string h;
  h += "<h2>Case</h2>\n<p>water level " + fmt(number(r, "water_level_m"), 2) + " m (chart datum), loading " +
       fmt(number(r, "loading_pct"), 0) + " %, draft " + fmt(number(r, "draft_m"), 2) + " m; hydro database: " +
       xml_escape(text(r, "hydro")) + "</p>\n";
  if (r.contains("sea") && r["sea"].contains("systems"))
    for (const auto& s : r["sea"]["systems"]) h += "<p>sea: " + xml_escape(s.dump()) + "</p>\n";
  const nlohmann::json& lines = r["lines"];
  std::vector<std::pair<double, std::string>> wll;
  if (ctx.design) wll = line_wll(*ctx.design);
  std::vector<double> util;
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto& l = lines[i];
    const double total_t = number(l, "max_3h_total_t");
    const double wll_t = i < wll.size() ? units::N_to_tonnef(wll[i].first) : std::nan("");
    util.push_back(total_t / wll_t);
    const double pre = ctx.design && i < ctx.design->lines.size() && ctx.design->lines[i].pretension_N
                           ? units::N_to_tonnef(*ctx.design->lines[i].pretension_N) : std::nan("");
    rows.push_back({std::to_string(l.value("id", 0)), fmt(pre, 1), fmt(number(l, "mean_t"), 2), fmt(number(l, "std_t"), 2),
                    fmt(number(l, "mean_t") + number(l, "mean_max_10min_t"), 2), fmt(total_t, 2),
                    fmt(number(l, "utilisation_pct_mbl"), 1), fmt(100 * total_t / wll_t, 1),
                    i < wll.size() ? wll[i].second : "design not read"});
  }
  if (ctx.design) {
    h += "<h2>Berth plan</h2>\n" +
         berth_plan_svg(*ctx.design, equilibrium_at(*ctx.design, r), util, "Berth plan: lines coloured by 3-h maximum / WLL");
  }
  h += "<h2>Mooring lines</h2>\n<p class=\"note\">Tensions in tonnes-force (1 t = 9.80665 kN). 10-min: mean + mean of the "
       "10-minute maxima (eq. 6.3); 3-h: mean + expected 3-hour maximum (eq. 6.4/6.5). WLL per OCIMF MEG4 of the governing "
       "segment.</p>\n";
  h += html_table({"line", "pretension [t]", "mean [t]", "std [t]", "10-min mean max [t]", "3-h max [t]", "% MBL", "% WLL",
                   "WLL rule"}, rows);
  h += "<p class=\"note\">WLL source: " + xml_escape(working_load_limit(LineMaterial::steel_wire).source + ", " +
                                                working_load_limit(LineMaterial::steel_wire).clause) + "</p>\n";
  rows.clear();
  for (const auto& f : r["fenders"])
    rows.push_back({f.value("name", ""), fmt(number(f, "mean_kN"), 0), fmt(number(f, "std_kN"), 1), fmt(number(f, "max_3h_kN"), 0),
                    fmt(number(f, "mean_kN") + number(f, "max_3h_kN"), 0)});
  h += "<h2>Fenders</h2>\n" + html_table({"fender", "mean [kN]", "std [kN]", "3-h max dynamic [kN]", "mean + 3-h max [kN]"}, rows);
  // Manifold and ship motions, against the criteria when given.
  const auto& p = r["points"];
  const auto& m = r["motions"];
  auto max3h = [](const nlohmann::json& j, const char* k) { return j.contains(k) ? number(j[k], "max_3h") : std::nan(""); };
  std::vector<std::pair<std::string, double>> meas = {
      {"manifold_surge_peak_to_peak_m", 2 * max3h(p, "manifold.x")}, {"manifold_sway_zero_to_peak_m", max3h(p, "manifold.y")},
      {"manifold_heave_peak_to_peak_m", 2 * max3h(p, "manifold.z")}, {"roll_peak_to_peak_deg", 2 * max3h(m, "roll")},
      {"pitch_peak_to_peak_deg", 2 * max3h(m, "pitch")}, {"yaw_peak_to_peak_deg", 2 * max3h(m, "yaw")}};
  rows.clear();
  for (const auto& [name, v] : meas) {
    criteria::Measure k;
    criteria::parse_measure(name, &k);
    std::string limit = "–", verdict = "–", source = "no criteria given (--criteria)";
    if (ctx.criteria)
      for (const auto& c : ctx.criteria->criteria)
        if (c.measure == k) {
          limit = fmt(c.limit, 2) + " " + c.unit;
          verdict = v <= c.limit ? "pass" : "FAIL";
          source = c.source + "; " + c.clause;
        }
    rows.push_back({name, fmt(v, 3), criteria::statistic_of(k), limit, verdict, source});
  }
  // Criteria on named points (point_translation_m), from the result's point_translations.
  if (ctx.criteria && r.contains("point_translations"))
    for (const auto& c : ctx.criteria->criteria) {
      if (c.measure != criteria::Measure::point_translation_m) continue;
      const char* comp[4] = {"x", "y", "z", "horizontal"};
      const std::string axis = comp[static_cast<int>(c.component)];
      double v = std::nan("");
      if (r["point_translations"].contains(c.point) && r["point_translations"][c.point].contains(axis)) {
        const auto& a = r["point_translations"][c.point][axis];
        v = axis == "horizontal" ? number(a, "max_3h_upper_bound_m")
                                 : (c.statistic == criteria::PointStatistic::peak_to_peak ? 2.0 : 1.0) * number(a, "max_3h_m");
      }
      const std::string stat = axis == "horizontal" ? "upper bound of the resultant's expected 3-h maximum"
                               : c.statistic == criteria::PointStatistic::peak_to_peak ? "2 x expected 3-h maximum"
                                                                                       : "expected 3-h maximum";
      rows.push_back({c.point + " " + axis + " (" + c.id + ")", fmt(v, 3), stat + " (deviation from the mean)",
                      fmt(c.limit, 2) + " " + c.unit, std::isfinite(v) ? (v <= c.limit ? "pass" : "FAIL") : "no such point",
                      c.source + "; " + c.clause});
    }
  h += "<h2>Manifold and ship motions</h2>\n" + html_table({"measure", "value", "statistic", "limit", "verdict", "source"}, rows);
  if (r.contains("point_translations") && !r["point_translations"].empty()) {
    std::vector<std::vector<std::string>> prow;
    for (const auto& [name, p] : r["point_translations"].items())
      for (const char* axis : {"x", "y", "z"})
        if (p.contains(axis))
          prow.push_back({name, axis, fmt(number(p[axis], "std_m"), 3), fmt(number(p[axis], "mean_max_10min_m"), 3),
                          fmt(number(p[axis], "max_3h_m"), 3),
                          axis == std::string("y") && p.contains("horizontal")
                              ? fmt(number(p["horizontal"], "max_3h_lower_bound_m"), 3) + " – " +
                                    fmt(number(p["horizontal"], "max_3h_upper_bound_m"), 3)
                              : ""});
    h += "<h2>Named points</h2>\n<p class=\"note\">Translations in ship axes (x to the bow, y to port, z up); every "
         "column is a deviation from the mean position. Horizontal: bounds of the expected 3-h maximum of "
         "sqrt(x² + y²) (docs/criteria.md).</p>\n" +
         html_table({"point", "axis", "std [m]", "10-min mean max [m]", "3-h max [m]", "horizontal 3-h max [m]"}, prow);
  }
  // Each wave system's share (components[], docs/response.md): only where the sea has several.
  if (r.contains("components") && r["components"].is_array() && r["components"].size() > 1) {
    const auto& comps = r["components"];
    std::vector<std::string> head{"quantity"};
    for (const auto& c : comps) {
      const std::string label = c.value("label", std::string("system"));
      head.push_back(label + ": wave-frequency variance [%]");
      head.push_back(label + ": slow drift alone [%]");
    }
    std::vector<std::string> names{"surge", "sway", "heave", "roll", "pitch", "yaw"};
    if (r.contains("lines"))
      for (const auto& l : r["lines"]) names.push_back(l.value("name", std::string()));
    if (r.contains("fenders"))
      for (const auto& f : r["fenders"]) names.push_back(f.value("name", std::string()));
    std::vector<std::vector<std::string>> crow;
    for (const auto& name : names) {
      if (!comps[0].contains("quantities") || !comps[0]["quantities"].contains(name)) continue;
      std::vector<std::string> row{name};
      for (const auto& c : comps) {
        const auto& e = c["quantities"][name];
        row.push_back(fmt(number(e, "share_wave_frequency_variance_pct"), 1));
        row.push_back(e.contains("share_slow_drift_variance_pct") ? fmt(number(e, "share_slow_drift_variance_pct"), 1) : "–");
      }
      crow.push_back(row);
    }
    std::string systems;
    for (const auto& c : comps)
      systems += (systems.empty() ? "" : "; ") + c.value("label", std::string("system")) + " Hs " +
                 fmt(number(c, "hs_m"), 2) + " m, Tp " + fmt(number(c, "tp_s"), 1) + " s, to " +
                 fmt(number(c, "direction_deg"), 0) + " deg";
    h += "<h2>Wave systems</h2>\n<p class=\"note\">" + xml_escape(systems) +
         ". Shares of the wave-frequency variance (exact: the systems are independent, their variances "
         "add) and of the slow-drift variance of each system alone (cross terms between systems are "
         "not in the model; docs/response.md).</p>\n" + html_table(head, crow);
  }
  rows.clear();
  if (r.contains("natural_periods_s"))
    for (auto& [mode, t] : r["natural_periods_s"].items())
      rows.push_back({mode, t.is_number() ? fmt(t.get<double>(), 2) : "–",
                      r.contains("damping_ratio") ? fmt(100 * number(r["damping_ratio"], mode.c_str()), 2) : "–"});
  h += "<h2>Natural periods</h2>\n" + html_table({"mode", "period [s]", "damping [% critical]"}, rows);
  h += "<h2>Response spectra</h2>\n";
  if (r.contains("spectra") && r["spectra"].contains("wave_frequency")) {
    const auto& s = r["spectra"];
    const auto w = s["omega_rad_s"].get<std::vector<double>>();
    std::vector<Series> motions, tensions;
    for (const char* q : {"surge", "sway", "heave"})
      if (s["wave_frequency"].contains(q)) motions.push_back({q, w, s["wave_frequency"][q].get<std::vector<double>>(), "", false});
    for (const char* q : {"manifold.x", "manifold.y", "manifold.z"})
      if (s["wave_frequency"].contains(q)) motions.push_back({q, w, s["wave_frequency"][q].get<std::vector<double>>(), "", false});
    h += line_plot(motions, {"Wave-frequency motion spectra", "wave frequency ω [rad/s]", "S(ω) [m² s/rad]", false, 660, 340});
    for (int id : {1, 4, 8, 12, 15})
      if (s["wave_frequency"].contains("line " + std::to_string(id))) {
        auto v = s["wave_frequency"]["line " + std::to_string(id)].get<std::vector<double>>();
        for (double& x : v) x /= 1e6;  // N^2 -> kN^2
        tensions.push_back({"line " + std::to_string(id), w, v, "", false});
      }
    h += line_plot(tensions, {"Line tension spectra", "wave frequency ω [rad/s]", "S_T(ω) [kN² s/rad]", false, 660, 340});
    if (s.contains("mu_rad_s") && !s["mu_rad_s"].empty() && s.contains("low_frequency") && !s["low_frequency"].empty()) {
      const auto mu = s["mu_rad_s"].get<std::vector<double>>();
      const auto& lf = s["low_frequency"];
      std::vector<Series> lf_motions, lf_tensions;
      for (const char* q : {"surge", "sway", "manifold.x", "manifold.y"})
        if (lf.contains(q)) lf_motions.push_back({q, mu, lf[q].get<std::vector<double>>(), "", false});
      for (int id : {1, 4, 8, 12, 15})
        if (lf.contains("line " + std::to_string(id))) {
          auto v = lf["line " + std::to_string(id)].get<std::vector<double>>();
          for (double& x : v) x /= 1e6;  // N^2 -> kN^2
          lf_tensions.push_back({"line " + std::to_string(id), mu, v, "", false});
        }
      h += line_plot(lf_motions, {"Low-frequency (slow-drift) motion spectra", "difference frequency μ [rad/s]", "S(μ) [m² s/rad]",
                                  false, 660, 340});
      h += line_plot(lf_tensions, {"Low-frequency line tension spectra", "difference frequency μ [rad/s]", "S_T(μ) [kN² s/rad]",
                                   false, 660, 340});
    }
  } else {
    h += "<p class=\"note\">The result has no spectra: run <code>moorspec response ... --json --spectra</code>, or "
         "<code>moorspec report --design DESIGN ...</code>.</p>\n";
  }
  h += "<h2>RAOs</h2>\n";
  if (r.contains("raos") && r["raos"].contains("headings"))
    h += rao_plots(r["raos"]);
  else
    h += "<p class=\"note\">The result has no RAOs: <code>moorspec report --design DESIGN [response options]</code> computes "
         "them at the sea's directions, or give a <code>moorspec rao --json</code> file with <code>--raos</code>.</p>\n";
  h += warnings_section(r);
  return h;
}

}  // namespace moorspec::report
