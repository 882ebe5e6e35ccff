// Output of the tide study (include/moorspec/mooring/tide_report.hpp).
#include "moorspec/mooring/tide_report.hpp"

#include <nlohmann/json.hpp>
#include <sstream>

#include "core/format.hpp"

namespace moorspec {

namespace {

using format::fixed;
using format::pad;

}  // namespace

std::size_t TideStudyReport::failed_count() const {
  std::size_t n = 0;
  for (const auto& c : cases) n += c.ok() ? 0 : 1;
  return n;
}

TideStudyReport run_tide_study(const Design& design, const std::vector<double>& levels,
                               const std::vector<double>& loadings, const StaticOptions& options) {
  TideStudyReport r;
  r.levels_m = levels;
  r.loadings_pct = loadings;
  r.cases = tide_study(design, levels, loadings, options);
  if (!r.cases.empty() && r.failed_count() == r.cases.size()) {
    const Diagnostic& first = *r.cases.front().failure;
    throw ModelError(first.code == to_string(ModelErrorCode::not_converged) ? ModelErrorCode::not_converged
                                                                              : ModelErrorCode::unspecified,
                     "every case of the tide study failed; the first: " + first.message);
  }
  return r;
}

nlohmann::json to_json(const Design& design, const TideStudyReport& report) {
  nlohmann::json table = nlohmann::json::array();
  std::size_t k = 0;
  for (double level : report.levels_m)
    for (double loading : report.loadings_pct) {
      const CaseOutcome<TideRow>& c = report.cases[k++];
      if (!c.ok()) {
        table.push_back({{"water_level_m", level}, {"loading_pct", loading}, {"failure", to_json(*c.failure)}});
        continue;
      }
      const TideRow& r = *c.value;
      nlohmann::json t = nlohmann::json::array(), kn = nlohmann::json::array(), u = nlohmann::json::array();
      for (double d : r.delta_tension_N) {
        t.push_back(units::N_to_tonnef(d));
        kn.push_back(d / units::kN);
      }
      for (int i = 0; i < 6; ++i) u.push_back(r.displacement[i]);
      table.push_back({{"water_level_m", r.water_level_m}, {"loading_pct", r.loading_pct}, {"delta_tension_t", t},
                       {"delta_tension_kN", kn}, {"displacement", u}, {"warnings", messages(r.warnings)},
                       {"diagnostics", diagnostics_json(r.warnings)}});
    }
  nlohmann::json ids = nlohmann::json::array();
  for (const auto& l : design.lines) ids.push_back(l.id);
  return {{"design", design.file},
          {"reference", {{"water_level_m", design.pretension_reference.water_level_m},
                         {"loading_pct", design.pretension_reference.loading_pct}}},
          {"line_ids", ids},
          {"table", table},
          {"failed_cases", report.failed_count()},
          {"warnings", messages(report.warnings)},
          {"diagnostics", diagnostics_json(report.warnings)}};
}

std::string full_report(const Design& design, const TideStudyReport& report) {
  std::ostringstream o;
  const double depth0 = design.pretension_reference.water_level_m - design.jetty.bottom_level_m;
  o << "Line-force changes [t] relative to water level " << fixed(design.pretension_reference.water_level_m, 2)
    << " m (depth " << fixed(depth0, 2) << " m), loading " << fixed(design.pretension_reference.loading_pct, 0)
    << " % (draft " << fixed(design.ship.at_loading(design.pretension_reference.loading_pct).draft_m, 2) << " m)\n";
  o << " level_m  load_%";
  for (const auto& l : design.lines) pad(o, std::to_string(l.id), 7);
  o << "\n";
  std::size_t k = 0;
  for (double level : report.levels_m)
    for (double loading : report.loadings_pct) {
      const CaseOutcome<TideRow>& c = report.cases[k++];
      pad(o, fixed(level, 2), 8);
      pad(o, fixed(loading, 0), 8);
      if (!c.ok()) {
        o << "  FAILED (" << c.failure->code << "): " << c.failure->message << "\n";
        continue;
      }
      for (double d : c.value->delta_tension_N) pad(o, fixed(units::N_to_tonnef(d), 2), 7);
      o << "\n";
    }
  if (report.failed_count() > 0)
    o << " " << report.failed_count() << " of " << report.cases.size() << " cases failed (rows above)\n";
  for (const auto& w : report.warnings) o << " warning: " << w.message << "\n";
  return o.str();
}

nlohmann::json to_json(const Design& design, const std::string& table_path, const TideReferenceTable& table,
                       const TideComparison& cmp) {
  nlohmann::json rows = nlohmann::json::array();
  for (std::size_t r = 0; r < cmp.model.size(); ++r) {
    nlohmann::json ref = nlohmann::json::array(), mod = nlohmann::json::array();
    for (std::size_t i = 0; i < cmp.model[r].delta_tension_N.size(); ++i) {
      ref.push_back(units::N_to_tonnef(cmp.reference[r].delta_tension_N[i]));
      mod.push_back(units::N_to_tonnef(cmp.model[r].delta_tension_N[i]));
    }
    rows.push_back({{"case", cmp.model[r].name}, {"water_level_m", cmp.model[r].water_level_m},
                    {"loading_pct", cmp.model[r].loading_pct}, {"reference_delta_tension_t", ref},
                    {"model_delta_tension_t", mod}});
  }
  return {{"design", design.file},         {"reference_table", table_path},
          {"source", table.source},        {"rows", rows},
          {"rms_error_t", cmp.rms_error_t}, {"max_abs_error_t", cmp.max_abs_error_t},
          {"k66_N_m_per_rad", cmp.reference_k66_N_m_rad}, {"warnings", messages(cmp.warnings)},
          {"diagnostics", diagnostics_json(cmp.warnings)}};
}

std::string full_report(const Design& design, const std::string& table_path, const TideComparison& cmp) {
  std::ostringstream o;
  o << "Comparison with " << table_path << " (model / reference [t])\n leg";
  for (const auto& r : cmp.model) pad(o, r.name.substr(0, 16), 18);
  o << "\n";
  for (std::size_t i = 0; i < design.lines.size(); ++i) {
    pad(o, std::to_string(design.lines[i].id), 4);
    for (std::size_t r = 0; r < cmp.model.size(); ++r) {
      pad(o, fixed(units::N_to_tonnef(cmp.model[r].delta_tension_N[i]), 2), 9);
      o << " /";
      pad(o, fixed(units::N_to_tonnef(cmp.reference[r].delta_tension_N[i]), 2), 7);
    }
    o << "\n";
  }
  o << "rms error " << fixed(cmp.rms_error_t, 2) << " t, largest " << fixed(cmp.max_abs_error_t, 2)
    << " t; k66 at the reference state " << fixed(cmp.reference_k66_N_m_rad / 1e9, 1) << " GN m/rad\n";
  return o.str();
}

}  // namespace moorspec
