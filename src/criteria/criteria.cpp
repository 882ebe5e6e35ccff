// Acceptance criteria: reading criteria files (every criterion with its source and clause), the
// measures of a case from its response statistics, and the pass/fail evaluation.
#include "moorspec/criteria/criteria.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace moorspec::criteria {

namespace {

struct MeasureInfo {
  Measure measure;
  const char* name;
  const char* unit;
  const char* statistic;
};

constexpr MeasureInfo kMeasures[kMeasureCount] = {
    {Measure::line_utilisation_pct_wll, "line_utilisation_pct_wll", "%",
     "worst line: (mean + expected 3-h maximum, eq. 6.4/6.5) / working load limit"},
    {Measure::line_utilisation_pct_mbl, "line_utilisation_pct_mbl", "%",
     "worst line: (mean + expected 3-h maximum, eq. 6.4/6.5) / MBL"},
    {Measure::fender_reaction_pct_rated, "fender_reaction_pct_rated", "%",
     "worst fender: (mean + expected 3-h maximum) / rated reaction"},
    {Measure::manifold_surge_peak_to_peak_m, "manifold_surge_peak_to_peak_m", "m",
     "manifold x translation: 2 x expected 3-h maximum (deviation from the mean)"},
    {Measure::manifold_sway_zero_to_peak_m, "manifold_sway_zero_to_peak_m", "m",
     "manifold y translation: expected 3-h maximum (deviation from the mean)"},
    {Measure::manifold_heave_peak_to_peak_m, "manifold_heave_peak_to_peak_m", "m",
     "manifold z translation: 2 x expected 3-h maximum (deviation from the mean)"},
    {Measure::roll_peak_to_peak_deg, "roll_peak_to_peak_deg", "deg", "roll: 2 x expected 3-h maximum"},
    {Measure::pitch_peak_to_peak_deg, "pitch_peak_to_peak_deg", "deg", "pitch: 2 x expected 3-h maximum"},
    {Measure::yaw_peak_to_peak_deg, "yaw_peak_to_peak_deg", "deg", "yaw: 2 x expected 3-h maximum"},
    {Measure::point_translation_m, "point_translation_m", "m",
     "named point translation (component and statistic in the criterion; deviation from the mean): x, y, z "
     "2 x (peak_to_peak) or 1 x (zero_to_peak) the expected 3-h maximum; horizontal: upper bound of the resultant's "
     "expected 3-h maximum"},
};

const char* kComponentNames[4] = {"x", "y", "z", "horizontal"};

std::string point_names(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += std::string(s.empty() ? "" : ", ") + "\"" + n + "\"";
  return s;
}

[[noreturn]] void unknown_point(const Criterion& c, const std::vector<std::string>& names, const std::string& file,
                                std::size_t index) {
  throw InputError(file, "/criteria/" + std::to_string(index) + "/point",
                   "criterion \"" + c.id + "\": no point \"" + c.point + "\" in the design; its points are " +
                       point_names(names) + " (the manifold and ship.points)");
}

const MeasureInfo& info(Measure m) { return kMeasures[static_cast<int>(m)]; }

std::string measure_list() {
  std::string s;
  for (const auto& m : kMeasures) s += std::string(s.empty() ? "" : ", ") + m.name;
  return s;
}

}  // namespace

const char* to_string(Measure m) { return info(m).name; }
const char* unit_of(Measure m) { return info(m).unit; }
const char* statistic_of(Measure m) { return info(m).statistic; }

bool parse_measure(const std::string& word, Measure* measure) {
  for (const auto& m : kMeasures)
    if (word == m.name) {
      *measure = m.measure;
      return true;
    }
  return false;
}

CriteriaSet read_criteria_file(const std::string& path) {
  const nlohmann::json j = parse_json_file(path);
  CriteriaSet set = read_criteria(JsonView(j, path));
  set.file = path;
  return set;
}

CriteriaSet read_criteria(const JsonView& v) {
  v.expect_object();
  v.allow_only({"kind", "name", "criteria"});
  if (v.has("kind") && v.string("kind") != "criteria") v.fail_at("kind", "expected \"criteria\"");
  CriteriaSet set;
  set.file = v.file();
  set.name = v.string_or("name", "");
  const JsonView list = v.at("criteria");
  list.expect_array(1);
  std::set<std::string> ids;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const JsonView c = list.at(i);
    c.expect_object();
    c.allow_only({"id", "measure", "limit", "unit", "source", "clause", "note", "point", "component", "statistic"});
    Criterion k;
    k.id = c.string("id");
    if (k.id.empty() || !ids.insert(k.id).second) c.fail_at("id", "expected a unique, non-empty id");
    const std::string word = c.string("measure");
    if (!parse_measure(word, &k.measure)) c.fail_at("measure", "unknown measure \"" + word + "\"; expected one of " + measure_list());
    k.unit = c.string("unit");
    if (k.unit != unit_of(k.measure))
      c.fail_at("unit", std::string("measure ") + to_string(k.measure) + " is in \"" + unit_of(k.measure) + "\", got \"" +
                            k.unit + "\"");
    k.limit = c.number("limit", k.unit, 0.0, 1e9);
    if (!(k.limit > 0.0)) c.fail_at("limit", "expected a positive limit in " + k.unit);
    // A criterion nobody can trace is not a criterion: source and clause are required.
    if (!c.has("source")) c.fail_at("source", "every criterion needs its source (publication), e.g. \"OCIMF MEG4 (2018)\"");
    if (!c.has("clause")) c.fail_at("clause", "every criterion needs the clause or table of its source");
    k.source = c.string("source");
    k.clause = c.string("clause");
    auto blank = [](const std::string& s) { return s.find_first_not_of(" \t") == std::string::npos; };
    if (blank(k.source)) c.fail_at("source", "the source must not be empty");
    if (blank(k.clause)) c.fail_at("clause", "the clause must not be empty");
    k.note = c.string_or("note", "");
    if (k.measure == Measure::point_translation_m) {
      k.point = c.string("point");
      const std::string comp = c.string("component");
      const auto at = std::find(std::begin(kComponentNames), std::end(kComponentNames), comp);
      if (at == std::end(kComponentNames))
        c.fail_at("component", "expected \"x\", \"y\", \"z\" or \"horizontal\" (ship axes), got \"" + comp + "\"");
      k.component = static_cast<PointComponent>(at - std::begin(kComponentNames));
      const std::string stat = c.string("statistic");
      if (stat == "peak_to_peak") k.statistic = PointStatistic::peak_to_peak;
      else if (stat == "zero_to_peak") k.statistic = PointStatistic::zero_to_peak;
      else c.fail_at("statistic", "expected \"peak_to_peak\" or \"zero_to_peak\", got \"" + stat + "\"");
      if (k.component == PointComponent::horizontal && k.statistic != PointStatistic::zero_to_peak)
        c.fail_at("statistic", "the horizontal translation is a radius sqrt(x^2 + y^2): only \"zero_to_peak\" applies");
    } else {
      for (const char* key : {"point", "component", "statistic"})
        if (c.has(key))
          c.fail_at(key, std::string("\"") + key + "\" belongs to measure point_translation_m, not " + word);
    }
    set.criteria.push_back(std::move(k));
  }
  return set;
}

CaseMeasures case_measures(const Design& design, const std::vector<response::Quantity>& quantities,
                           const std::vector<QuantityExtreme>& extremes) {
  using response::QuantityKind;
  if (quantities.size() != extremes.size()) throw ModelError("case_measures: one extreme per quantity expected");
  CaseMeasures m;
  m.line_utilisation_pct_wll.assign(design.lines.size(), 0.0);
  m.line_wll_N.assign(design.lines.size(), 0.0);
  m.fender_reaction_pct_rated.assign(design.jetty.fenders.size(), 0.0);
  m.fender_max_reaction_N.assign(design.jetty.fenders.size(), 0.0);
  auto set_max = [&](Measure k, double v) {
    double& slot = m.value[static_cast<int>(k)];
    slot = std::max(slot, v);
  };
  for (std::size_t i = 0; i < quantities.size(); ++i) {
    const auto& q = quantities[i];
    const double peak = extremes[i].mean + extremes[i].max_3h;
    const double dyn = extremes[i].max_3h;
    switch (q.kind) {
      case QuantityKind::line: {
        const auto li = static_cast<std::size_t>(q.index);
        if (li >= design.lines.size()) break;
        const double wll = design.lines[li].working_load_limit_N();
        m.line_wll_N[li] = wll;
        m.line_utilisation_pct_wll[li] = 100.0 * peak / wll;
        set_max(Measure::line_utilisation_pct_mbl, 100.0 * peak / design.lines[li].mbl_N());
        if (m.worst_line < 0 || m.line_utilisation_pct_wll[li] > m.line_utilisation_pct_wll[static_cast<std::size_t>(m.worst_line)])
          m.worst_line = q.index;
        break;
      }
      case QuantityKind::fender: {
        const auto fi = static_cast<std::size_t>(q.index);
        if (fi >= design.jetty.fenders.size()) break;
        const Fender& f = design.jetty.fenders[fi];
        const double rated = f.units * f.type->rated_reaction_N;
        m.fender_max_reaction_N[fi] = peak;
        m.fender_reaction_pct_rated[fi] = rated > 0 ? 100.0 * peak / rated : 0.0;
        if (m.worst_fender < 0 || m.fender_reaction_pct_rated[fi] > m.fender_reaction_pct_rated[static_cast<std::size_t>(m.worst_fender)])
          m.worst_fender = q.index;
        break;
      }
      case QuantityKind::point: {
        // "NAME.x|y|z": the axis is the last character after the last dot.
        const std::size_t dot = q.name.rfind('.');
        if (dot != std::string::npos && dot + 2 == q.name.size() && q.name[dot + 1] >= 'x' && q.name[dot + 1] <= 'z')
          m.points[q.name.substr(0, dot)].max_3h_m[q.name[dot + 1] - 'x'] = dyn;
        if (q.name == "manifold.x") set_max(Measure::manifold_surge_peak_to_peak_m, 2.0 * dyn);
        if (q.name == "manifold.y") set_max(Measure::manifold_sway_zero_to_peak_m, dyn);
        if (q.name == "manifold.z") set_max(Measure::manifold_heave_peak_to_peak_m, 2.0 * dyn);
        break;
      }
      case QuantityKind::motion:
        if (q.index == 3) set_max(Measure::roll_peak_to_peak_deg, 2.0 * units::to_deg(dyn));
        if (q.index == 4) set_max(Measure::pitch_peak_to_peak_deg, 2.0 * units::to_deg(dyn));
        if (q.index == 5) set_max(Measure::yaw_peak_to_peak_deg, 2.0 * units::to_deg(dyn));
        break;
    }
  }
  // Horizontal bounds of each point from its x and y quantities.
  for (std::size_t i = 0; i < quantities.size(); ++i) {
    const auto& q = quantities[i];
    if (q.kind != QuantityKind::point || q.name.size() < 2 || q.name.compare(q.name.size() - 2, 2, ".x") != 0) continue;
    const std::string name = q.name.substr(0, q.name.size() - 2);
    for (std::size_t j = 0; j < quantities.size(); ++j)
      if (quantities[j].kind == QuantityKind::point && quantities[j].name == name + ".y") {
        PointMeasure& p = m.points[name];
        response::horizontal_maximum_bounds(extremes[i].std, extremes[i].tz_s, extremes[i].max_3h, extremes[j].std, extremes[j].tz_s,
                                  extremes[j].max_3h, extremes[i].duration_s, &p.horizontal_lower_m, &p.horizontal_bound_m);
      }
  }
  if (m.worst_line >= 0) m.value[static_cast<int>(Measure::line_utilisation_pct_wll)] = m.line_utilisation_pct_wll[static_cast<std::size_t>(m.worst_line)];
  if (m.worst_fender >= 0)
    m.value[static_cast<int>(Measure::fender_reaction_pct_rated)] = m.fender_reaction_pct_rated[static_cast<std::size_t>(m.worst_fender)];
  return m;
}

CaseMeasures case_measures(const Design& design, const response::ResponseResult& r) {
  std::vector<response::Quantity> q;
  std::vector<QuantityExtreme> e;
  for (const auto& x : r.quantities) {
    q.push_back(x.quantity);
    e.push_back({x.quantity.mean, x.combined.max_duration, x.combined.std, x.combined.tz_s, r.duration_s});
  }
  return case_measures(design, q, e);
}

double value_of(const Criterion& c, const CaseMeasures& measures, const std::string& file, std::size_t index) {
  if (c.measure != Measure::point_translation_m) return measures.at(c.measure);
  const auto it = measures.points.find(c.point);
  if (it == measures.points.end()) {
    std::vector<std::string> names;
    for (const auto& [name, p] : measures.points) names.push_back(name);
    unknown_point(c, names, file, index);
  }
  const PointMeasure& p = it->second;
  if (c.component == PointComponent::horizontal) return p.horizontal_bound_m;
  const double max3h = p.max_3h_m[static_cast<int>(c.component)];
  return c.statistic == PointStatistic::peak_to_peak ? 2.0 * max3h : max3h;
}

void check_points(const CriteriaSet& set, const Design& design) {
  std::vector<std::string> names = {"manifold"};
  for (const auto& p : design.ship.points) names.push_back(p.name);
  for (std::size_t i = 0; i < set.criteria.size(); ++i) {
    const Criterion& c = set.criteria[i];
    if (c.measure == Measure::point_translation_m && std::find(names.begin(), names.end(), c.point) == names.end())
      unknown_point(c, names, set.file, i);
  }
}

std::vector<CriterionResult> evaluate(const CriteriaSet& set, const CaseMeasures& measures) {
  std::vector<CriterionResult> out;
  out.reserve(set.criteria.size());
  for (std::size_t i = 0; i < set.criteria.size(); ++i) {
    const double v = value_of(set.criteria[i], measures, set.file, i);
    out.push_back({v, v <= set.criteria[i].limit});
  }
  return out;
}

}  // namespace moorspec::criteria
