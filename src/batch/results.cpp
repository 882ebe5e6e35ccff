// Batch result files: CSV and JSON writers (one row per case) and the merge of shards.
#include "moorspec/batch/results.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "moorspec/core/json_input.hpp"

namespace moorspec::batch {

namespace {

std::string g9(double v) {
  if (!std::isfinite(v)) return "";
  char b[40];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

std::string csv_cell(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

const char* status_of(const CaseOutcome& o) { return o.ok ? "ok" : "failed"; }

/// The reported points of the design (the manifold, then ship.points), in that order.
std::vector<std::string> point_names(const Design& d) {
  std::vector<std::string> names = {"manifold"};
  for (const auto& p : d.ship.points) names.push_back(p.name);
  return names;
}

/// Per point: E max 3 h of x, y, z and the horizontal resultant's upper bound [m] (deviations from the mean).
std::vector<double> point_values(const criteria::CaseMeasures& m, const std::string& name) {
  const auto it = m.points.find(name);
  if (it == m.points.end()) return {0, 0, 0, 0};
  return {it->second.max_3h_m[0], it->second.max_3h_m[1], it->second.max_3h_m[2], it->second.horizontal_bound_m};
}

/// The case-wide measures (point_translation_m is per point: the point columns below).
constexpr criteria::Measure kAllMeasures[] = {
    criteria::Measure::line_utilisation_pct_wll,      criteria::Measure::line_utilisation_pct_mbl,
    criteria::Measure::fender_reaction_pct_rated,     criteria::Measure::manifold_surge_peak_to_peak_m,
    criteria::Measure::manifold_sway_zero_to_peak_m,  criteria::Measure::manifold_heave_peak_to_peak_m,
    criteria::Measure::roll_peak_to_peak_deg,         criteria::Measure::pitch_peak_to_peak_deg,
    criteria::Measure::yaw_peak_to_peak_deg};

}  // namespace

std::string case_csv(const BatchRunner& runner, const CaseOutcome& o) {
  const SeaCase& c = o.input;
  const Design& d = runner.design();
  const BerthCondition bc = runner.condition_of(c);
  std::vector<std::string> cells = {std::to_string(c.row), csv_cell(c.id), status_of(o), csv_cell(o.reason),
                                    g9(c.hs_m), g9(c.tp_s), g9(c.gamma), g9(c.direction_deg), csv_cell(c.spreading),
                                    g9(bc.water_level_m), g9(bc.loading_pct), g9(c.weight), std::to_string(c.month)};
  const bool ok = o.ok;
  cells.push_back(ok && o.measures.worst_line >= 0 ? std::to_string(d.lines[static_cast<std::size_t>(o.measures.worst_line)].id) : "");
  cells.push_back(ok && o.measures.worst_fender >= 0 ? d.jetty.fenders[static_cast<std::size_t>(o.measures.worst_fender)].id : "");
  for (auto m : kAllMeasures) cells.push_back(ok ? g9(o.measures.at(m)) : "");
  for (std::size_t i = 0; i < d.lines.size(); ++i) cells.push_back(ok ? g9(o.measures.line_utilisation_pct_wll[i]) : "");
  for (std::size_t i = 0; i < d.jetty.fenders.size(); ++i)
    cells.push_back(ok ? g9(o.measures.fender_max_reaction_N[i] / units::kN) : "");
  for (const auto& name : point_names(d))
    for (double v : point_values(o.measures, name)) cells.push_back(ok ? g9(v) : "");
  if (runner.criteria()) {
    for (std::size_t i = 0; i < runner.criteria()->criteria.size(); ++i)
      cells.push_back(ok ? (o.criteria[i].pass ? "1" : "0") : "");
    cells.push_back(ok ? (o.pass ? "1" : "0") : "");
  }
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) line += (i ? "," : "") + cells[i];
  return line;
}

std::string results_csv(const BatchRunner& runner, const std::vector<CaseOutcome>& outcomes) {
  const Design& d = runner.design();
  std::vector<std::string> h = {"row", "id", "status", "reason", "hs_m", "tp_s", "gamma", "direction_deg", "spreading",
                                "water_level_m", "loading_pct", "weight", "month", "worst_line", "worst_fender"};
  for (auto m : kAllMeasures) h.push_back(criteria::to_string(m));
  for (const auto& l : d.lines) h.push_back("line_" + std::to_string(l.id) + "_pct_wll");
  for (const auto& f : d.jetty.fenders) h.push_back("fender_" + f.id + "_max_kN");
  for (const auto& name : point_names(d))
    for (const char* k : {"_x_max_3h_m", "_y_max_3h_m", "_z_max_3h_m", "_horizontal_max_3h_upper_bound_m"})
      h.push_back("point_" + name + k);
  if (runner.criteria()) {
    for (const auto& c : runner.criteria()->criteria) h.push_back("pass_" + c.id);
    h.push_back("pass");
  }
  std::string text;
  for (std::size_t i = 0; i < h.size(); ++i) text += (i ? "," : "") + csv_cell(h[i]);
  text += "\n";
  for (const auto& o : outcomes) text += case_csv(runner, o) + "\n";
  return text;
}

nlohmann::json case_json(const BatchRunner& runner, const CaseOutcome& o) {
  const SeaCase& c = o.input;
  const Design& d = runner.design();
  nlohmann::json j;
  j["row"] = c.row;
  j["id"] = c.id;
  j["status"] = status_of(o);
  if (!o.ok) j["reason"] = o.reason;
  const BerthCondition bc = runner.condition_of(c);
  j["input"] = {{"hs_m", c.hs_m}, {"tp_s", c.tp_s}, {"gamma", c.gamma}, {"direction_deg", c.direction_deg},
                {"spreading", c.spreading}, {"water_level_m", bc.water_level_m}, {"loading_pct", bc.loading_pct},
                {"weight", c.weight}, {"month", c.month}};
  if (!o.ok) return j;
  nlohmann::json m;
  for (auto k : kAllMeasures) m[criteria::to_string(k)] = o.measures.at(k);
  j["measures"] = m;
  j["worst_line"] = o.measures.worst_line >= 0 ? nlohmann::json(d.lines[static_cast<std::size_t>(o.measures.worst_line)].id) : nlohmann::json(nullptr);
  j["worst_fender"] = o.measures.worst_fender >= 0 ? nlohmann::json(d.jetty.fenders[static_cast<std::size_t>(o.measures.worst_fender)].id) : nlohmann::json(nullptr);
  j["lines_pct_wll"] = o.measures.line_utilisation_pct_wll;
  std::vector<double> kn;
  for (double v : o.measures.fender_max_reaction_N) kn.push_back(v / units::kN);
  j["fenders_max_kN"] = kn;
  nlohmann::json pts = nlohmann::json::object();  // deviations from the mean position
  for (const auto& name : point_names(d)) {
    const auto v = point_values(o.measures, name);
    pts[name] = {{"x_max_3h_m", v[0]}, {"y_max_3h_m", v[1]}, {"z_max_3h_m", v[2]}, {"horizontal_max_3h_upper_bound_m", v[3]}};
  }
  j["points"] = pts;
  if (runner.criteria()) {
    nlohmann::json cr = nlohmann::json::object();
    for (std::size_t i = 0; i < runner.criteria()->criteria.size(); ++i)
      cr[runner.criteria()->criteria[i].id] = {{"value", o.criteria[i].value}, {"pass", o.criteria[i].pass}};
    j["criteria"] = cr;
    j["pass"] = o.pass;
  }
  return j;
}

void update_summary(nlohmann::json& doc) {
  std::size_t n = 0, failed = 0, passed = 0;
  for (const auto& c : doc["cases"]) {
    ++n;
    if (c["status"] != "ok") ++failed;
    else if (c.contains("pass") && c["pass"].get<bool>()) ++passed;
  }
  doc["summary"] = {{"cases", n}, {"failed", failed}, {"passed_all_criteria", passed}};
}

nlohmann::json conditions_json(const BatchRunner& runner) {
  nlohmann::json conds = nlohmann::json::array();
  for (const ConditionModel* m : runner.conditions()) {
    nlohmann::json c = {{"water_level_m", m->water_level_m}, {"loading_pct", m->loading_pct},
                        {"line_tending", response::to_string(runner.options().tending)},
                        {"database", m->database_description}};
    if (!m->error.empty()) c["error"] = m->error;
    c["warnings"] = messages(m->warnings);
    c["diagnostics"] = diagnostics_json(m->warnings);
    conds.push_back(c);
  }
  return conds;
}

nlohmann::json results_json(const BatchRunner& runner, const ResultContext& ctx, const std::vector<CaseOutcome>& outcomes) {
  const Design& d = runner.design();
  nlohmann::json doc;
  doc["kind"] = "batch";
  doc["design"] = ctx.design_file;
  doc["cases_file"] = ctx.cases_file;
  doc["shard"] = {{"index", ctx.shard.index}, {"count", ctx.shard.count}};
  doc["model"] = runner.model_description();
  doc["statistics"] = "per quantity: mean + expected 3-h maximum (eq. 6.4 narrow band or eq. 6.5), deviations from the 10-min mean (eq. 6.1)";
  nlohmann::json crit = nlohmann::json::array();
  if (runner.criteria())
    for (const auto& c : runner.criteria()->criteria)
      crit.push_back({{"id", c.id}, {"measure", criteria::to_string(c.measure)}, {"limit", c.limit}, {"unit", c.unit},
                      {"statistic", criteria::statistic_of(c.measure)}, {"source", c.source}, {"clause", c.clause},
                      {"note", c.note}});
  doc["criteria"] = crit;
  nlohmann::json lines = nlohmann::json::array();
  for (const auto& l : d.lines) {
    const LineSegment* gov = nullptr;
    const double wll = l.working_load_limit_N(&gov);
    const WorkingLoadLimit rule = working_load_limit(gov ? gov->type->material : LineMaterial::unspecified);
    lines.push_back({{"id", l.id}, {"group", l.group}, {"mbl_kN", l.mbl_N() / units::kN}, {"wll_kN", wll / units::kN},
                     {"wll_rule", rule.material + ": " + std::to_string(static_cast<int>(std::lround(100 * rule.fraction_of_mbl))) + " % MBL"},
                     {"wll_source", rule.source + ", " + rule.clause}});
  }
  doc["lines"] = lines;
  nlohmann::json fenders = nlohmann::json::array();
  for (const auto& f : d.jetty.fenders) fenders.push_back({{"id", f.id}, {"rated_reaction_kN", f.units * f.type->rated_reaction_N / units::kN}});
  doc["fenders"] = fenders;
  doc["conditions"] = conditions_json(runner);
  doc["warnings"] = messages(ctx.warnings);
  doc["diagnostics"] = diagnostics_json(ctx.warnings);
  nlohmann::json cases = nlohmann::json::array();
  for (const auto& o : outcomes) cases.push_back(case_json(runner, o));
  doc["cases"] = cases;
  update_summary(doc);
  return doc;
}

std::string json_text(const nlohmann::json& doc) { return doc.dump(1) + "\n"; }

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path, "", "cannot write the output file");
  out << text;
  if (!out) throw InputError(path, "", "writing the output file failed");
}

namespace {
bool ends_with(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}
std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the shard result file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

void write_results(const std::string& path, const BatchRunner& runner, const ResultContext& ctx,
                   const std::vector<CaseOutcome>& outcomes) {
  if (ends_with(path, ".csv")) return write_text_file(path, results_csv(runner, outcomes));
  if (ends_with(path, ".json")) return write_text_file(path, json_text(results_json(runner, ctx, outcomes)));
  throw InputError("<command line>", "--out", "the result file must end in .csv or .json, got \"" + path + "\"");
}

std::string merge_result_files(const std::vector<std::string>& paths) {
  std::vector<std::pair<std::string, std::string>> texts;
  for (const auto& p : paths) {
    if (!(ends_with(p, ".csv") || ends_with(p, ".json"))) throw InputError(p, "", "shard files must be .csv or .json");
    texts.emplace_back(p, read_all(p));
  }
  return merge_result_texts(texts);
}

std::string merge_result_texts(const std::vector<std::pair<std::string, std::string>>& named) {
  std::vector<std::string> paths;
  for (const auto& [name, text] : named) paths.push_back(name);
  if (paths.empty()) throw InputError("<command line>", "shards", "give the shard result files to merge");
  auto text_of = [&](std::size_t i) -> const std::string& { return named[i].second; };
  const bool csv = ends_with(paths[0], ".csv");
  for (const auto& p : paths)
    if (ends_with(p, ".csv") != csv || !(ends_with(p, ".csv") || ends_with(p, ".json")))
      throw InputError(p, "", "all shard files must be .csv or all .json");
  if (csv) {
    std::string header;
    std::vector<std::pair<long, std::string>> rows;
    for (std::size_t fi = 0; fi < paths.size(); ++fi) {
      const std::string& p = paths[fi];
      std::istringstream in(text_of(fi));
      std::string line, h;
      if (!std::getline(in, h)) throw InputError(p, "line 1", "empty shard file (no header)");
      if (header.empty()) header = h;
      else if (h != header) throw InputError(p, "line 1", "header differs from " + paths[0] + "'s (another design or criteria?)");
      int n = 1;
      while (std::getline(in, line)) {
        ++n;
        if (line.empty()) continue;
        char* end = nullptr;
        const long row = std::strtol(line.c_str(), &end, 10);
        if (end == line.c_str()) throw InputError(p, "line " + std::to_string(n), "expected a row number in the first column");
        rows.emplace_back(row, line);
      }
    }
    std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t i = 1; i < rows.size(); ++i)
      if (rows[i].first == rows[i - 1].first)
        throw InputError("<shards>", "row " + std::to_string(rows[i].first), "appears in more than one shard file");
    std::string text = header + "\n";
    for (const auto& r : rows) text += r.second + "\n";
    return text;
  }
  nlohmann::json merged;
  std::vector<int> seen;
  int count = 0;
  std::map<std::pair<double, double>, nlohmann::json> conditions;
  std::vector<nlohmann::json> cases;
  for (std::size_t fi = 0; fi < paths.size(); ++fi) {
    const std::string& p = paths[fi];
    const nlohmann::json j = parse_json_text(text_of(fi), p);
    if (!j.is_object() || j.value("kind", "") != "batch") throw InputError(p, "kind", "expected a batch result file (kind \"batch\")");
    const int k = j.at("shard").at("index").get<int>(), n = j.at("shard").at("count").get<int>();
    if (merged.is_null()) {
      merged = j;
      count = n;
      seen.assign(static_cast<std::size_t>(n) + 1, 0);
    } else {
      for (const char* key : {"design", "cases_file", "model", "criteria", "lines", "fenders"})
        if (j.at(key) != merged.at(key)) throw InputError(p, key, "differs from " + paths[0] + "'s: not shards of one batch");
    }
    if (n != count || k < 1 || k > n) throw InputError(p, "shard", "shard " + std::to_string(k) + "/" + std::to_string(n) + " does not belong to a split into " + std::to_string(count));
    if (seen[static_cast<std::size_t>(k)]++) throw InputError(p, "shard", "shard " + std::to_string(k) + "/" + std::to_string(n) + " given twice");
    for (const auto& c : j.at("conditions"))
      conditions.emplace(std::make_pair(c.at("water_level_m").get<double>(), c.at("loading_pct").get<double>()), c);
    for (const auto& c : j.at("cases")) cases.push_back(c);
  }
  for (int k = 1; k <= count; ++k)
    if (!seen[static_cast<std::size_t>(k)])
      throw InputError("<shards>", "shard", "shard " + std::to_string(k) + "/" + std::to_string(count) + " is missing");
  std::stable_sort(cases.begin(), cases.end(), [](const auto& a, const auto& b) { return a.at("row").template get<int>() < b.at("row").template get<int>(); });
  merged["shard"] = {{"index", 1}, {"count", 1}};
  nlohmann::json conds = nlohmann::json::array();
  for (auto& [key, c] : conditions) conds.push_back(c);
  merged["conditions"] = conds;
  merged["cases"] = cases;
  update_summary(merged);
  return json_text(merged);
}

}  // namespace moorspec::batch
