// Downtime per criterion, direction sector and month from batch outcomes (see operability.hpp).
#include "moorspec/batch/operability.hpp"

#include "moorspec/batch/results.hpp"

#include <cmath>
#include <sstream>

namespace moorspec::batch {

namespace {

DowntimeRow empty_row(std::string label, std::size_t n_criteria) {
  DowntimeRow r;
  r.label = std::move(label);
  r.downtime_pct.assign(n_criteria, 0.0);
  return r;
}

void add(DowntimeRow& r, const CaseOutcome& o) {
  const double w = o.input.weight;
  r.weight += w;
  ++r.cases;
  bool any = false;
  for (std::size_t i = 0; i < o.criteria.size(); ++i)
    if (!o.criteria[i].pass) {
      r.downtime_pct[i] += w;  // summed weight for now, normalised in finish()
      any = true;
    }
  if (any) r.overall_pct += w;
}

void finish(DowntimeRow& r) {
  const double scale = r.weight > 0 ? 100.0 / r.weight : 0.0;
  for (double& d : r.downtime_pct) d *= scale;
  r.overall_pct *= scale;
}

nlohmann::json row_json(const DowntimeRow& r, const std::vector<std::string>& ids) {
  nlohmann::json per = nlohmann::json::object();
  for (std::size_t i = 0; i < ids.size(); ++i) per[ids[i]] = r.downtime_pct[i];
  return {{"label", r.label}, {"weight", r.weight}, {"cases", r.cases}, {"downtime_pct", per},
          {"overall_downtime_pct", r.overall_pct}};
}

}  // namespace

Operability operability(const BatchRunner& runner, const std::vector<CaseOutcome>& outcomes,
                        const OperabilityOptions& options) {
  if (!runner.criteria()) throw ModelError("operability needs criteria (--criteria FILE)");
  if (options.direction_sectors < 1 || options.direction_sectors > 360)
    throw InputError("<command line>", "--sectors", "expected 1..360 direction sectors");
  Operability r;
  for (const auto& c : runner.criteria()->criteria) r.criterion_ids.push_back(c.id);
  const std::size_t nc = r.criterion_ids.size();
  r.total = empty_row("all", nc);
  const int ns = options.direction_sectors;
  const double width = 360.0 / ns;
  for (int s = 0; s < ns; ++s) {
    r.sector_centre_deg.push_back(s * width);
    std::ostringstream label;
    label << "sector " << s * width << " deg";
    r.sectors.push_back(empty_row(label.str(), nc));
  }
  bool months = false;
  for (const auto& o : outcomes) months = months || o.input.month > 0;
  if (months)
    for (int m = 1; m <= 12; ++m) r.months.push_back(empty_row("month " + std::to_string(m), nc));
  for (const auto& o : outcomes) {
    if (!o.ok) {
      ++r.failed_cases;
      r.failed_weight += o.input.weight;
      if (r.failed_reasons.size() < 20) r.failed_reasons.push_back(o.reason);
      continue;
    }
    add(r.total, o);
    double d = std::fmod(o.input.direction_deg, 360.0);
    if (d < 0) d += 360.0;
    const int s = static_cast<int>(std::floor((d + 0.5 * width) / width)) % ns;
    add(r.sectors[static_cast<std::size_t>(s)], o);
    if (months && o.input.month > 0) add(r.months[static_cast<std::size_t>(o.input.month - 1)], o);
    const double u = o.measures.at(criteria::Measure::line_utilisation_pct_wll);
    if (u > r.worst_line_pct_wll) {
      r.worst_line_pct_wll = u;
      r.worst_line_row = o.input.row;
    }
  }
  finish(r.total);
  for (auto& s : r.sectors) finish(s);
  for (auto& m : r.months) finish(m);
  return r;
}

nlohmann::json operability_json(const BatchRunner& runner, const Operability& r, const std::string& design_file,
                                const std::string& input_file, const Diagnostics& warnings) {
  nlohmann::json doc;
  doc["kind"] = "operability";
  doc["design"] = design_file;
  doc["input"] = input_file;
  doc["model"] = runner.model_description();
  doc["conditions"] = conditions_json(runner);
  doc["warnings"] = messages(warnings);
  doc["diagnostics"] = diagnostics_json(warnings);
  doc["definition"] = "downtime = weight of analysed cases exceeding the criterion / weight of all analysed cases [%]; "
                      "overall = any criterion exceeded; no persistence analysis";
  nlohmann::json crit = nlohmann::json::array();
  for (const auto& c : runner.criteria()->criteria)
    crit.push_back({{"id", c.id}, {"measure", criteria::to_string(c.measure)}, {"limit", c.limit}, {"unit", c.unit},
                    {"statistic", criteria::statistic_of(c.measure)}, {"source", c.source}, {"clause", c.clause},
                    {"note", c.note}});
  doc["criteria"] = crit;
  doc["total"] = row_json(r.total, r.criterion_ids);
  nlohmann::json sectors = nlohmann::json::array();
  for (std::size_t i = 0; i < r.sectors.size(); ++i) {
    nlohmann::json s = row_json(r.sectors[i], r.criterion_ids);
    s["centre_deg"] = r.sector_centre_deg[i];
    s["width_deg"] = 360.0 / static_cast<double>(r.sectors.size());
    sectors.push_back(s);
  }
  doc["direction_sectors"] = sectors;
  doc["direction_convention"] = "direction waves travel to, relative to the ship: stern-on 0 deg, head-on 180 deg";
  nlohmann::json months = nlohmann::json::array();
  for (const auto& m : r.months) months.push_back(row_json(m, r.criterion_ids));
  doc["months"] = months;
  doc["failed"] = {{"cases", r.failed_cases}, {"weight", r.failed_weight}, {"first_reasons", r.failed_reasons}};
  doc["worst_line_pct_wll"] = {{"value", r.worst_line_pct_wll}, {"row", r.worst_line_row}};
  return doc;
}

}  // namespace moorspec::batch
