// Campaign files and the report's reduction of raw 10-minute records (section 5.3.2).
#include "moorspec/validation/campaign.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "moorspec/core/json_input.hpp"
#include "moorspec/statistics/statistics.hpp"

namespace moorspec::validation {
namespace fs = std::filesystem;

namespace {

constexpr double kMaxForceN = 1e8;  // 10,000 t: anything beyond is a unit error

bool given(const JsonView& v, const std::string& key) { return v.has(key) && !v.value()[key].is_null(); }

std::optional<double> optional_given(const JsonView& v, const std::string& key, const std::string& unit, double lo,
                                     double hi) {
  if (!given(v, key)) return std::nullopt;
  return v.number(key, unit, lo, hi);
}

// A force statistic `<name>_t` or `<name>_kN` [N]; both at once, or a unit other than the file's
// declared force unit, is an inconsistent-units error.
double force(const JsonView& v, const std::string& name, const std::string& unit, double lo_t, double hi_t) {
  const bool t = v.has(name + "_t"), kn = v.has(name + "_kN");
  if (t && kn) v.fail_at(name + "_t", "give " + name + " in one unit (_t or _kN), not both");
  if ((t && unit == "kN") || (kn && unit == "t"))
    v.fail_at(t ? name + "_t" : name + "_kN", "inconsistent units: the file declares force_unit \"" + unit + "\"");
  if (t && !v.value()[name + "_t"].is_null())
    return units::tonnef_to_N(v.number(name + "_t", "t", lo_t, hi_t));
  if (kn && !v.value()[name + "_kN"].is_null())
    return v.number(name + "_kN", "kN", lo_t * 9.80665, hi_t * 9.80665) * units::kN;
  return kMissing;
}

LineStatistics read_line(const JsonView& v, const std::string& unit) {
  v.expect_object();
  LineStatistics s;
  s.id = static_cast<int>(v.number("id", "-", 1, 1000));
  if (s.id != v.number("id", "-", 1, 1000)) v.fail_at("id", "expected an integer line id");
  const double big = kMaxForceN / units::tonnef_to_N(1.0);
  s.overall_mean_N = force(v, "overall_mean", unit, -big, big);
  s.avg_mean_N = force(v, "avg_mean", unit, -big, big);
  s.avg_std_N = force(v, "avg_std", unit, 0, big);
  s.min_mean_N = force(v, "min_mean", unit, -big, 0);
  s.min_std_N = force(v, "min_std", unit, 0, big);
  s.max_mean_N = force(v, "max_mean", unit, 0, big);
  s.max_std_N = force(v, "max_std", unit, 0, big);
  s.max_3h_N = force(v, "max_3h", unit, 0, big);
  return s;
}

std::vector<LineStatistics> read_lines(const JsonView& v, const std::string& unit, bool termsim) {
  std::vector<LineStatistics> out;
  v.expect_array();
  std::set<int> seen;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const JsonView l = v.at(i);
    if (termsim)
      l.allow_only({"id", "overall_mean_t", "avg_mean_t", "avg_std_t", "min_mean_t", "min_std_t", "max_mean_t",
                    "max_std_t", "max_3h_t", "pretension_t", "std_t", "overall_mean_kN", "avg_mean_kN", "avg_std_kN",
                    "min_mean_kN", "min_std_kN", "max_mean_kN", "max_std_kN", "max_3h_kN", "pretension_kN", "std_kN"});
    else
      l.allow_only({"id", "overall_mean_t", "avg_mean_t", "avg_std_t", "min_mean_t", "min_std_t", "max_mean_t",
                    "max_std_t", "max_3h_t", "overall_mean_kN", "avg_mean_kN", "avg_std_kN", "min_mean_kN",
                    "min_std_kN", "max_mean_kN", "max_std_kN", "max_3h_kN"});
    LineStatistics s = read_line(l, unit);
    if (!seen.insert(s.id).second) l.fail_at("id", "line " + std::to_string(s.id) + " appears twice");
    out.push_back(s);
  }
  return out;
}

std::optional<FlowRecord> read_flow(const JsonView& parent, const std::string& key, bool wind) {
  if (!given(parent, key)) return std::nullopt;
  const JsonView v = parent.at(key);
  if (wind)
    v.allow_only({"speed_m_s", "direction_deg", "spectrum", "source"});
  else
    v.allow_only({"speed_m_s", "direction_deg", "source"});
  FlowRecord f;
  f.speed_m_s = v.number("speed_m_s", "m/s", 0, 100);
  f.direction_deg = v.number("direction_deg", "deg", -360, 360);
  return f;
}

std::vector<WaveRecord> read_waves(const JsonView& v) {
  v.expect_array();
  std::vector<WaveRecord> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const JsonView w = v.at(i);
    w.allow_only({"label", "hs_m", "tm_s", "tp_s", "spectrum", "gamma", "direction_deg", "spreading_deg", "source"});
    WaveRecord r;
    r.label = w.string_or("label", "waves");
    r.hs_m = w.number("hs_m", "m", 0, 30);
    const bool tm = given(w, "tm_s"), tp = given(w, "tp_s");
    if (tm == tp) w.fail("give exactly one of tm_s (mean period Tm01) or tp_s (peak period) [s]");
    r.period_is_tm01 = tm;
    r.period_s = w.number(tm ? "tm_s" : "tp_s", "s", 1, 40);
    const std::string spectrum = w.string_or("spectrum", "jonswap");
    if (spectrum != "jonswap") w.fail_at("spectrum", "only \"jonswap\" is supported (gamma 1 = Pierson-Moskowitz)");
    r.gamma = w.number_or("gamma", 3.3, "-", 1, 20);
    r.direction_deg = w.number("direction_deg", "deg", -360, 360);
    r.spreading_deg = optional_given(w, "spreading_deg", "deg", 0, 90);
    out.push_back(r);
  }
  return out;
}

std::string resolve(const std::string& base_file, const std::string& relative) {
  if (relative.empty()) return relative;
  fs::path p(relative);
  if (p.is_absolute()) return p.string();
  return (fs::path(base_file).parent_path() / p).lexically_normal().string();
}

bool is_spring(const Campaign& c, int line) {
  for (const auto& g : c.groups)
    for (int l : g.lines)
      if (l == line) return g.name.find("spring") != std::string::npos;
  return false;
}

}  // namespace

const ReferenceRun* Period::find_run(const std::string& run_id) const {
  for (const auto& r : runs)
    if (r.run == run_id) return &r;
  return nullptr;
}

const LineStatistics* Period::find_line(int line_id) const {
  for (const auto& l : lines)
    if (l.id == line_id) return &l;
  return nullptr;
}

Campaign campaign_from_json(const nlohmann::json& j, const std::string& source) {
  const JsonView root(j, source);
  root.allow_only({"name", "design", "hydro", "force_unit", "line_groups", "source", "periods", "note"});
  Campaign c;
  c.file = source;
  c.name = root.string_or("name", "");
  c.design_path = resolve(source, root.string("design"));
  if (given(root, "hydro")) c.hydro_path = resolve(source, root.string("hydro"));
  const std::string unit = root.string_or("force_unit", "t");
  if (unit != "t" && unit != "kN") root.fail_at("force_unit", "expected \"t\" (tonnes force) or \"kN\"");

  const JsonView groups = root.at("line_groups");
  groups.expect_array(1);
  std::set<int> grouped;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const JsonView g = groups.at(i);
    g.allow_only({"name", "lines"});
    LineGroup lg;
    lg.name = g.string("name");
    for (double v : g.number_list("lines", 1, "-", 1, 1000)) {
      if (v != std::floor(v)) g.fail_at("lines", "expected integer line ids");
      if (!grouped.insert(static_cast<int>(v)).second)
        g.fail_at("lines", "line " + std::to_string(static_cast<int>(v)) + " is in two groups");
      lg.lines.push_back(static_cast<int>(v));
    }
    c.groups.push_back(lg);
  }

  const JsonView periods = root.at("periods");
  periods.expect_array(1);
  std::set<std::string> ids;
  for (std::size_t i = 0; i < periods.size(); ++i) {
    const JsonView v = periods.at(i);
    v.allow_only({"id", "category", "date", "time", "intervals", "intervals_source", "loading_pct", "loading_source",
                  "water_level_m", "water_level_source", "waves", "wind", "current", "maxima_reference",
                  "dominant_load", "note", "lines", "lines_source", "raw_csv", "termsim"});
    Period p;
    p.id = v.string("id");
    if (!ids.insert(p.id).second) v.fail_at("id", "period \"" + p.id + "\" appears twice");
    p.category = v.string_or("category", "swell");
    p.date = v.string_or("date", "");
    p.time = v.string_or("time", "");
    p.intervals = static_cast<int>(v.number("intervals", "-", 2, 100000));
    p.loading_pct = v.number("loading_pct", "%", 0, 100);
    p.water_level_m = v.number("water_level_m", "m", -20, 20);
    p.waves = read_waves(v.at("waves"));
    p.wind = read_flow(v, "wind", true);
    p.current = read_flow(v, "current", false);
    p.maxima_reference = v.string_or("maxima_reference", "interval_average");
    if (p.maxima_reference != "interval_average" && p.maxima_reference != "overall_mean")
      v.fail_at("maxima_reference", "expected \"interval_average\" or \"overall_mean\"");
    p.dominant_load = v.string_or("dominant_load", "");
    p.note = v.string_or("note", "");
    p.lines_source = v.string_or("lines_source", "");
    if (given(v, "lines") && given(v, "raw_csv")) v.fail("give lines or raw_csv, not both");
    if (given(v, "lines")) p.lines = read_lines(v.at("lines"), unit, false);
    if (given(v, "raw_csv")) {
      const std::string csv = resolve(source, v.string("raw_csv"));
      const auto records = read_interval_csv(csv);
      std::map<int, std::vector<IntervalRecord>> by_line;
      for (const auto& r : records) by_line[r.line].push_back(r);
      for (auto& [line, recs] : by_line) p.lines.push_back(reduce_intervals(line, recs, is_spring(c, line)));
      p.intervals = static_cast<int>(by_line.begin()->second.size());
      p.lines_source = csv + " (reduced as report 5.3.2)";
    }
    for (const auto& l : p.lines)
      if (!grouped.count(l.id))
        v.fail_at("lines", "line " + std::to_string(l.id) + " is in no line group");
    if (given(v, "termsim")) {
      const JsonView t = v.at("termsim");
      t.allow_only({"reference_run", "runs", "inputs_source"});
      p.reference_run = t.string_or("reference_run", "");
      const JsonView runs = t.at("runs");
      runs.expect_array();
      for (std::size_t k = 0; k < runs.size(); ++k) {
        const JsonView r = runs.at(k);
        r.allow_only({"run", "water_level_m", "hyd_file", "wind", "current", "waves", "softer_tails", "note", "lines",
                      "lines_source"});
        ReferenceRun rr;
        rr.run = r.string("run");
        rr.water_level_m = r.number("water_level_m", "m", -20, 20);
        rr.hyd_file = r.string_or("hyd_file", "");
        rr.waves = read_waves(r.at("waves"));
        rr.wind = read_flow(r, "wind", true);
        rr.current = read_flow(r, "current", false);
        rr.softer_tails = r.boolean_or("softer_tails", false);
        if (given(r, "lines")) rr.lines = read_lines(r.at("lines"), unit, true);
        p.runs.push_back(rr);
      }
      if (!p.reference_run.empty() && !p.find_run(p.reference_run))
        t.fail_at("reference_run", "no run \"" + p.reference_run + "\" in runs");
    }
    c.periods.push_back(std::move(p));
  }
  return c;
}

Campaign read_campaign(const std::string& path) {
  if (!fs::exists(path)) throw InputError(path, "", "campaign file not found");
  return campaign_from_json(parse_json_file(path), path);
}

namespace {
nlohmann::json t_or_null(double v) { return present(v) ? nlohmann::json(units::N_to_tonnef(v)) : nlohmann::json(nullptr); }

nlohmann::json lines_json(const std::vector<LineStatistics>& lines) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& l : lines)
    a.push_back({{"id", l.id}, {"overall_mean_t", t_or_null(l.overall_mean_N)}, {"avg_mean_t", t_or_null(l.avg_mean_N)},
                 {"avg_std_t", t_or_null(l.avg_std_N)}, {"min_mean_t", t_or_null(l.min_mean_N)},
                 {"min_std_t", t_or_null(l.min_std_N)}, {"max_mean_t", t_or_null(l.max_mean_N)},
                 {"max_std_t", t_or_null(l.max_std_N)}, {"max_3h_t", t_or_null(l.max_3h_N)}});
  return a;
}

nlohmann::json waves_json(const std::vector<WaveRecord>& waves) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& w : waves) {
    nlohmann::json o = {{"label", w.label}, {"hs_m", w.hs_m}, {"spectrum", "jonswap"}, {"gamma", w.gamma},
                        {"direction_deg", w.direction_deg}};
    o[w.period_is_tm01 ? "tm_s" : "tp_s"] = w.period_s;
    o["spreading_deg"] = w.spreading_deg ? nlohmann::json(*w.spreading_deg) : nlohmann::json(nullptr);
    a.push_back(o);
  }
  return a;
}

nlohmann::json flow_json(const std::optional<FlowRecord>& f) {
  if (!f) return nullptr;
  return {{"speed_m_s", f->speed_m_s}, {"direction_deg", f->direction_deg}};
}
}  // namespace

nlohmann::json campaign_json(const Campaign& c) {
  nlohmann::json j;
  j["name"] = c.name;
  // Absolute paths: the written file may live anywhere.
  j["design"] = fs::absolute(c.design_path).lexically_normal().string();
  j["hydro"] = c.hydro_path.empty() ? nlohmann::json(nullptr)
                                    : nlohmann::json(fs::absolute(c.hydro_path).lexically_normal().string());
  j["force_unit"] = "t";
  nlohmann::json groups = nlohmann::json::array();
  for (const auto& g : c.groups) groups.push_back({{"name", g.name}, {"lines", g.lines}});
  j["line_groups"] = groups;
  nlohmann::json periods = nlohmann::json::array();
  for (const auto& p : c.periods) {
    nlohmann::json o = {{"id", p.id}, {"category", p.category}, {"date", p.date}, {"time", p.time},
                        {"intervals", p.intervals}, {"loading_pct", p.loading_pct},
                        {"water_level_m", p.water_level_m}, {"waves", waves_json(p.waves)},
                        {"wind", flow_json(p.wind)}, {"current", flow_json(p.current)},
                        {"maxima_reference", p.maxima_reference}, {"lines_source", p.lines_source}};
    if (!p.dominant_load.empty()) o["dominant_load"] = p.dominant_load;
    if (!p.note.empty()) o["note"] = p.note;
    o["lines"] = p.lines.empty() ? nlohmann::json(nullptr) : lines_json(p.lines);
    if (!p.runs.empty()) {
      nlohmann::json runs = nlohmann::json::array();
      for (const auto& r : p.runs)
        runs.push_back({{"run", r.run}, {"water_level_m", r.water_level_m}, {"hyd_file", r.hyd_file},
                        {"waves", waves_json(r.waves)}, {"wind", flow_json(r.wind)}, {"current", flow_json(r.current)},
                        {"softer_tails", r.softer_tails},
                        {"lines", r.lines.empty() ? nlohmann::json(nullptr) : lines_json(r.lines)}});
      o["termsim"] = {{"reference_run", p.reference_run}, {"runs", runs}};
    }
    periods.push_back(o);
  }
  j["periods"] = periods;
  return j;
}

// --- raw records ------------------------------------------------------------------------------------

LineStatistics reduce_intervals(int line, const std::vector<IntervalRecord>& records, bool gumbel_3h,
                                std::optional<double> reference_N) {
  const std::size_t n = records.size();
  if (n < 2) throw ModelError("line " + std::to_string(line) + ": at least 2 ten-minute intervals are needed, got " +
                              std::to_string(n));
  auto mean_std = [n](const std::vector<double>& x, double& m, double& s) {
    m = 0;
    for (double v : x) m += v;
    m /= static_cast<double>(n);
    double ss = 0;
    for (double v : x) ss += (v - m) * (v - m);
    s = std::sqrt(ss / static_cast<double>(n - 1));
  };
  std::vector<double> avg(n), dmin(n), dmax(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double ref = reference_N ? *reference_N : records[i].avg_N;  // 5.3.2: tide case uses the overall mean
    avg[i] = records[i].avg_N;
    dmin[i] = records[i].min_N - ref;
    dmax[i] = records[i].max_N - ref;
  }
  LineStatistics s;
  s.id = line;
  mean_std(avg, s.avg_mean_N, s.avg_std_N);
  mean_std(dmin, s.min_mean_N, s.min_std_N);
  mean_std(dmax, s.max_mean_N, s.max_std_N);
  if (reference_N) s.overall_mean_N = *reference_N;
  const auto summary = statistics::summarise_maxima(dmax, 18);
  s.max_3h_N = gumbel_3h ? summary.expected_max_eq_6_5 : summary.expected_max_eq_6_4;  // eq. 6.5 / 6.4
  return s;
}

std::vector<IntervalRecord> read_interval_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the raw-interval CSV");
  std::string header;
  std::getline(in, header);
  double scale = 0;
  if (header.find("avg_t") != std::string::npos && header.find("min_t") != std::string::npos &&
      header.find("max_t") != std::string::npos)
    scale = units::tonnef_to_N(1.0);
  else if (header.find("avg_kN") != std::string::npos && header.find("min_kN") != std::string::npos &&
           header.find("max_kN") != std::string::npos)
    scale = units::kN;
  else
    throw InputError(path, "line 1", "expected the header interval,line,avg_t,min_t,max_t (or _kN columns)");
  std::vector<IntervalRecord> out;
  std::string row;
  int number = 1;
  std::set<std::pair<int, int>> seen;
  while (std::getline(in, row)) {
    ++number;
    if (row.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::stringstream ss(row);
    std::string cell;
    std::vector<double> v;
    while (std::getline(ss, cell, ',')) {
      try {
        std::size_t used = 0;
        const double x = std::stod(cell, &used);
        if (!std::isfinite(x)) throw std::invalid_argument(cell);
        v.push_back(x);
      } catch (const std::exception&) {
        throw InputError(path, "line " + std::to_string(number), "expected a number, got \"" + cell + "\"");
      }
    }
    if (v.size() != 5)
      throw InputError(path, "line " + std::to_string(number), "expected 5 columns interval,line,avg,min,max");
    IntervalRecord r{static_cast<int>(v[0]), static_cast<int>(v[1]), v[2] * scale, v[3] * scale, v[4] * scale};
    if (!(r.min_N <= r.avg_N && r.avg_N <= r.max_N))
      throw InputError(path, "line " + std::to_string(number), "expected min <= avg <= max");
    if (!seen.insert({r.interval, r.line}).second)
      throw InputError(path, "line " + std::to_string(number), "interval and line given twice");
    out.push_back(r);
  }
  if (out.empty()) throw InputError(path, "", "no interval rows");
  return out;
}

}  // namespace moorspec::validation
