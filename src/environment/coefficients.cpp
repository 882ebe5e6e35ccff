#include "moorspec/environment/coefficients.hpp"
#include "core/format.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "moorspec/core/json_input.hpp"

namespace moorspec::environment {

namespace {

std::string fmt(double v, int precision = 4) { return format::significant(v, precision); }

double wrap_deg(double a) {
  double w = std::fmod(a, 360.0);
  if (w < 0) w += 360.0;
  return w;
}

// Index i with alpha_deg[i] <= a < alpha_deg[i + 1] on the closed circle.
std::size_t interval(const std::vector<double>& angles, double a) {
  const auto it = std::upper_bound(angles.begin(), angles.end(), a);
  const std::size_t hi = std::min<std::size_t>(angles.size() - 1, static_cast<std::size_t>(it - angles.begin()));
  return hi == 0 ? 0 : hi - 1;
}

double column_max(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

}  // namespace

const char* medium_name(Medium m) { return m == Medium::wind ? "wind" : "current"; }

CoefficientValues CoefficientTable::at(double alpha_rad) const {
  const double a = wrap_deg(units::to_deg(alpha_rad));
  const std::size_t i = interval(alpha_deg, a);
  const double t = (a - alpha_deg[i]) / (alpha_deg[i + 1] - alpha_deg[i]);
  auto lerp = [&](const std::vector<double>& c) { return c.empty() ? 0.0 : (1 - t) * c[i] + t * c[i + 1]; };
  return {lerp(surge), lerp(sway), lerp(yaw), lerp(roll)};
}

CoefficientValues CoefficientTable::slope(double alpha_rad) const {
  const double a = wrap_deg(units::to_deg(alpha_rad));
  const std::size_t i = interval(alpha_deg, a);
  const double h = units::to_rad(alpha_deg[i + 1] - alpha_deg[i]);
  auto d = [&](const std::vector<double>& c) { return c.empty() ? 0.0 : (c[i + 1] - c[i]) / h; };
  return {d(surge), d(sway), d(yaw), d(roll)};
}

CoefficientTable complete_table(CoefficientTable t, const std::string& file, const std::string& path,
                                bool asymmetric, const TableCheckOptions& o) {
  const std::size_t n = t.alpha_deg.size();
  auto fail = [&](const std::string& rule) { throw InputError(file, path, rule); };
  if (n < 2) fail("a coefficient table needs at least two angles");
  for (const auto* c : {&t.surge, &t.sway, &t.yaw})
    if (c->size() != n) fail("surge, sway and yaw need one value per angle (" + std::to_string(n) + ")");
  if (t.has_roll() && t.roll.size() != n) fail("roll needs one value per angle (" + std::to_string(n) + ")");
  for (std::size_t i = 0; i < n; ++i) {
    const double a = t.alpha_deg[i];
    if (!std::isfinite(a) || a < 0 || a > 360)
      fail("angle " + fmt(a) + " deg outside [0, 360] (alpha: direction the flow goes to, 0 = from astern)");
    for (const auto* c : {&t.surge, &t.sway, &t.yaw, &t.roll})
      if (!c->empty() && !std::isfinite((*c)[i])) fail("non-finite coefficient at " + fmt(a) + " deg");
    if (i > 0 && !(a > t.alpha_deg[i - 1]))
      fail("angles must be strictly ascending (" + fmt(t.alpha_deg[i - 1]) + " then " + fmt(a) + " deg)");
    if (i > 0 && a - t.alpha_deg[i - 1] > o.max_angle_step_deg + 1e-9)
      fail("gap in angle from " + fmt(t.alpha_deg[i - 1]) + " to " + fmt(a) + " deg (at most " +
           fmt(o.max_angle_step_deg) + " deg between tabulated angles)");
  }
  if (t.alpha_deg.front() != 0.0) fail("the table must start at 0 deg (found " + fmt(t.alpha_deg.front()) + " deg)");
  const double last = t.alpha_deg.back();
  const double sway_scale = std::max(column_max(t.sway), 1e-12), yaw_scale = std::max(column_max(t.yaw), 1e-12);
  const double roll_scale = std::max(column_max(t.roll), 1e-12), surge_scale = std::max(column_max(t.surge), 1e-12);
  const double tol = o.symmetry_tolerance;
  auto zero_check = [&](std::size_t i) {
    const double a = t.alpha_deg[i];
    if (std::abs(t.sway[i]) > tol * sway_scale || std::abs(t.yaw[i]) > tol * yaw_scale ||
        (t.has_roll() && std::abs(t.roll[i]) > tol * roll_scale))
      fail("wrong symmetry: a half-circle table (0..180 deg, mirrored to port and starboard) needs zero sway, yaw "
           "and roll at " + fmt(a) + " deg; found sway " + fmt(t.sway[i]) + ", yaw " + fmt(t.yaw[i]) +
           " (give the full circle 0..360 with \"asymmetric\": true for an asymmetric ship)");
  };
  if (last == 180.0) {
    if (asymmetric) fail("an asymmetric table must cover the full circle 0..360 deg");
    zero_check(0);
    zero_check(n - 1);
    // Mirror: C1(-a) = C1(a), C2(-a) = -C2(a), C6(-a) = -C6(a), C4(-a) = -C4(a).
    for (std::size_t k = n - 1; k-- > 0;) {
      t.alpha_deg.push_back(360.0 - t.alpha_deg[k]);
      t.surge.push_back(t.surge[k]);
      t.sway.push_back(-t.sway[k]);
      t.yaw.push_back(-t.yaw[k]);
      if (t.has_roll()) t.roll.push_back(-t.roll[k]);
    }
    return t;
  }
  if (last != 360.0)
    fail("the table must end at 180 deg (half circle, mirrored) or 360 deg (full circle); it ends at " + fmt(last) + " deg");
  auto same = [&](const std::vector<double>& c, double scale, const char* mode) {
    if (!c.empty() && std::abs(c.front() - c.back()) > tol * scale)
      fail(std::string("the values at 0 and 360 deg must be equal (") + mode + " " + fmt(c.front()) + " vs " +
           fmt(c.back()) + ")");
  };
  same(t.surge, surge_scale, "surge");
  same(t.sway, sway_scale, "sway");
  same(t.yaw, yaw_scale, "yaw");
  same(t.roll, roll_scale, "roll");
  if (!asymmetric) {
    // Port/starboard symmetry at the mirrored angle (interpolated if not tabulated).
    for (std::size_t i = 0; i < n; ++i) {
      const double a = t.alpha_deg[i];
      const CoefficientValues m = t.at(units::to_rad(360.0 - a));
      const bool bad = std::abs(t.surge[i] - m.surge) > tol * surge_scale ||
                       std::abs(t.sway[i] + m.sway) > tol * sway_scale || std::abs(t.yaw[i] + m.yaw) > tol * yaw_scale ||
                       (t.has_roll() && std::abs(t.roll[i] + m.roll) > tol * roll_scale);
      if (bad)
        fail("wrong symmetry at " + fmt(a) + " deg: a port/starboard symmetric ship has C1(a) = C1(360 - a) and "
             "C2, C6, C4 changing sign (surge " + fmt(t.surge[i]) + " vs " + fmt(m.surge) + ", sway " + fmt(t.sway[i]) +
             " vs " + fmt(m.sway) + ", yaw " + fmt(t.yaw[i]) + " vs " + fmt(m.yaw) +
             "); set \"asymmetric\": true if the ship is not symmetric");
    }
  }
  return t;
}

CoefficientTable CoefficientSet::at_loading(double loading_pct) const {
  const auto ballast = by_loading.find("ballast"), laden = by_loading.find("laden");
  const double f = std::clamp(loading_pct / 100.0, 0.0, 1.0);
  auto missing = [&](const char* which) {
    throw InputError(file, std::string("/loading/") + which,
                     std::string(medium_name(medium)) + " coefficients for the " + which +
                         " loading condition are missing (loading " + fmt(loading_pct) +
                         " % needs them; 0 % uses ballast, 100 % laden, between both)");
  };
  if (f > 0.0 && laden == by_loading.end()) missing("laden");
  if (f < 1.0 && ballast == by_loading.end()) missing("ballast");
  if (f == 0.0) return ballast->second;
  if (f == 1.0) return laden->second;
  // Both present: interpolate on the union of their angles.
  const CoefficientTable& b = ballast->second;
  const CoefficientTable& l = laden->second;
  CoefficientTable t;
  t.source = "interpolated " + fmt(100 * f) + " % between ballast (" + b.source + ") and laden (" + l.source + ")";
  std::vector<double> a = b.alpha_deg;
  a.insert(a.end(), l.alpha_deg.begin(), l.alpha_deg.end());
  std::sort(a.begin(), a.end());
  a.erase(std::unique(a.begin(), a.end()), a.end());
  const bool roll = b.has_roll() && l.has_roll();
  for (double ang : a) {
    const CoefficientValues vb = b.at(units::to_rad(ang)), vl = l.at(units::to_rad(ang));
    t.alpha_deg.push_back(ang);
    t.surge.push_back((1 - f) * vb.surge + f * vl.surge);
    t.sway.push_back((1 - f) * vb.sway + f * vl.sway);
    t.yaw.push_back((1 - f) * vb.yaw + f * vl.yaw);
    if (roll) t.roll.push_back((1 - f) * vb.roll + f * vl.roll);
  }
  // The angle 360 wraps to 0 in at(): keep the closing values equal to the first ones.
  return t;
}

// --- reading --------------------------------------------------------------------------------------

namespace {

Medium parse_medium(const std::string& s, const std::string& file, const std::string& path) {
  if (s == "wind") return Medium::wind;
  if (s == "current") return Medium::current;
  throw InputError(file, path, "expected \"wind\" or \"current\", got \"" + s + "\"");
}

bool parse_convention(const std::string& s, const std::string& file, const std::string& path) {
  if (s == "towards") return false;
  if (s == "from_bow") return true;
  throw InputError(file, path, "expected \"towards\" (moorspec: direction the flow goes to, 0 = from astern) or "
                               "\"from_bow\" (OCIMF: direction it comes from, clockwise from the bow), got \"" + s + "\"");
}

// Converts from the OCIMF angle (comes from, clockwise from the bow) and re-sorts.
void convert_from_bow(CoefficientTable& t) {
  const std::size_t n = t.alpha_deg.size();
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::vector<double> a(n);
  for (std::size_t i = 0; i < n; ++i) a[i] = wrap_deg(180.0 - t.alpha_deg[i]);
  // 180 - theta maps [0, 180] to [180, 0] and [0, 360] to [180, -180]: wrap, with 360 for the
  // closing angle of a full circle.
  const bool full = n > 0 && t.alpha_deg.back() > 180.0;
  if (full)
    for (std::size_t i = 0; i < n; ++i)
      if (t.alpha_deg[i] == 180.0) a[i] = 0.0;
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return a[x] < a[y]; });
  auto permute = [&](std::vector<double>& c) {
    if (c.empty()) return;
    std::vector<double> o(n);
    for (std::size_t i = 0; i < n; ++i) o[i] = c[order[i]];
    c = o;
  };
  permute(t.surge);
  permute(t.sway);
  permute(t.yaw);
  permute(t.roll);
  std::sort(a.begin(), a.end());
  t.alpha_deg = a;
  if (full && !t.alpha_deg.empty() && t.alpha_deg.front() == 0.0) {
    t.alpha_deg.push_back(360.0);
    t.surge.push_back(t.surge.front());
    t.sway.push_back(t.sway.front());
    t.yaw.push_back(t.yaw.front());
    if (!t.roll.empty()) t.roll.push_back(t.roll.front());
  }
}

CoefficientSet read_json(const nlohmann::json& j, const std::string& file, Medium expected, const TableCheckOptions& o) {
  const JsonView v(j, file);
  v.expect_object();
  v.allow_only({"medium", "source", "angle_convention", "asymmetric", "loading"});
  CoefficientSet set;
  set.file = file;
  set.medium = parse_medium(v.string("medium"), file, "/medium");
  if (set.medium != expected)
    v.fail_at("medium", std::string("this file holds ") + medium_name(set.medium) + " coefficients; " +
                            medium_name(expected) + " coefficients are needed here");
  const std::string source = v.string("source");
  if (source.empty()) v.fail_at("source", "state where the coefficients come from (e.g. \"OCIMF 1994 fig. ...\")");
  const bool from_bow = parse_convention(v.string_or("angle_convention", "towards"), file, "/angle_convention");
  const bool asym = v.boolean_or("asymmetric", false);
  const JsonView loading = v.at("loading");
  loading.expect_object();
  loading.allow_only({"ballast", "laden"});
  for (const char* key : {"ballast", "laden"}) {
    if (!loading.has(key)) continue;
    const JsonView e = loading.at(key);
    e.expect_object();
    e.allow_only({"angle_deg", "surge", "sway", "yaw", "roll"});
    CoefficientTable t;
    t.source = source + " (" + file + ", " + key + ")";
    t.alpha_deg = e.number_list("angle_deg", 2, "deg", 0.0, 360.0);
    const std::size_t n = t.alpha_deg.size();
    t.surge = e.number_list("surge", n, "-", -100, 100);
    t.sway = e.number_list("sway", n, "-", -100, 100);
    t.yaw = e.number_list("yaw", n, "-", -100, 100);
    if (e.has("roll")) t.roll = e.number_list("roll", n, "-", -100, 100);
    for (const auto* c : {&t.surge, &t.sway, &t.yaw, &t.roll})
      if (!c->empty() && c->size() != n)
        e.fail("angle_deg, surge, sway, yaw (and roll) need the same length (" + std::to_string(n) + ")");
    if (from_bow) convert_from_bow(t);
    set.by_loading[key] = complete_table(std::move(t), file, e.path(), asym, o);
  }
  if (set.by_loading.empty()) loading.fail("give at least one of \"ballast\", \"laden\"");
  return set;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(trim(cell));
  return out;
}

// CSV: comment lines "# key: value" (medium, source, angle_convention, asymmetric), a header
// "loading,angle_deg,surge,sway,yaw[,roll]", then one row per loading condition and angle.
CoefficientSet read_csv(const std::string& text, const std::string& file, Medium expected, const TableCheckOptions& o) {
  CoefficientSet set;
  set.file = file;
  std::string medium, source, convention = "towards";
  bool asym = false, header = false, roll = false;
  std::map<std::string, CoefficientTable> tables;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  auto fail = [&](const std::string& rule) { throw InputError(file, "line " + std::to_string(line_no), rule); };
  while (std::getline(in, line)) {
    ++line_no;
    const std::string l = trim(line);
    if (l.empty()) continue;
    if (l[0] == '#') {
      const std::string body = trim(l.substr(1));
      const auto colon = body.find(':');
      if (colon == std::string::npos) continue;
      const std::string key = trim(body.substr(0, colon)), value = trim(body.substr(colon + 1));
      if (key == "medium") medium = value;
      else if (key == "source") source = value;
      else if (key == "angle_convention") convention = value;
      else if (key == "asymmetric") asym = value == "true";
      continue;
    }
    const auto cells = split(l);
    if (!header) {
      if (cells.size() < 5 || cells[0] != "loading" || cells[1] != "angle_deg" || cells[2] != "surge" ||
          cells[3] != "sway" || cells[4] != "yaw" || (cells.size() == 6 && cells[5] != "roll") || cells.size() > 6)
        fail("expected the header \"loading,angle_deg,surge,sway,yaw[,roll]\"");
      roll = cells.size() == 6;
      header = true;
      continue;
    }
    if (cells.size() != (roll ? 6u : 5u)) fail("expected " + std::to_string(roll ? 6 : 5) + " columns");
    if (cells[0] != "ballast" && cells[0] != "laden")
      fail("loading condition must be \"ballast\" or \"laden\", got \"" + cells[0] + "\"");
    std::vector<double> x;
    for (std::size_t i = 1; i < cells.size(); ++i) {
      std::size_t used = 0;
      double val = 0;
      try {
        val = std::stod(cells[i], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != cells[i].size() || !std::isfinite(val)) fail("column " + std::to_string(i + 1) + " is not a finite number: \"" + cells[i] + "\"");
      x.push_back(val);
    }
    CoefficientTable& t = tables[cells[0]];
    t.alpha_deg.push_back(x[0]);
    t.surge.push_back(x[1]);
    t.sway.push_back(x[2]);
    t.yaw.push_back(x[3]);
    if (roll) t.roll.push_back(x[4]);
  }
  if (!header) throw InputError(file, "", "no header line \"loading,angle_deg,surge,sway,yaw[,roll]\"");
  if (medium.empty()) throw InputError(file, "# medium", "state \"# medium: wind\" or \"# medium: current\"");
  set.medium = parse_medium(medium, file, "# medium");
  if (set.medium != expected)
    throw InputError(file, "# medium", std::string("this file holds ") + medium_name(set.medium) + " coefficients; " +
                                           medium_name(expected) + " coefficients are needed here");
  if (source.empty()) throw InputError(file, "# source", "state where the coefficients come from (\"# source: ...\")");
  const bool from_bow = parse_convention(convention, file, "# angle_convention");
  if (tables.empty()) throw InputError(file, "", "no coefficient rows");
  for (auto& [key, t] : tables) {
    t.source = source + " (" + file + ", " + key + ")";
    if (from_bow) convert_from_bow(t);
    set.by_loading[key] = complete_table(std::move(t), file, "loading " + key, asym, o);
  }
  return set;
}

std::string read_text(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw InputError(path, "", "cannot open the coefficient file");
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace

CoefficientSet read_coefficient_text(const std::string& text, const std::string& source_name, bool json,
                                     Medium expected, const TableCheckOptions& o) {
  if (json) return read_json(parse_json_text(text, source_name), source_name, expected, o);
  return read_csv(text, source_name, expected, o);
}

CoefficientSet read_coefficient_file(const std::string& path, Medium expected, const TableCheckOptions& o) {
  const bool json = path.size() >= 5 && path.substr(path.size() - 5) == ".json";
  if (json) return read_json(parse_json_file(path), path, expected, o);
  return read_csv(read_text(path), path, expected, o);
}

// --- built-in estimates -------------------------------------------------------------------------------

namespace {

// Isherwood (1972) Table 2: per incidence gamma (deg off the bow, the direction the wind comes from)
// A0..A6 (CX), B0..B6 (CY), C0..C5 (CN). CX positive ahead (negative for a head wind), CY towards
// the lee side, CN turning the bow towards the lee side, all about midship with Loa.
struct IsherwoodRow {
  double gamma;
  double a[7];
  double b[7];
  double c[6];
};
constexpr IsherwoodRow kIsherwood[] = {
    {0, {2.152, -5.00, 0.243, -0.164, 0, 0, 0}, {0, 0, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0}},
    {10, {1.714, -3.33, 0.145, -0.121, 0, 0, 0}, {0.096, 0.22, 0, 0, 0, 0, 0}, {0.0596, 0.061, 0, 0, 0, -0.074}},
    {20, {1.818, -3.97, 0.211, -0.143, 0, 0, 0.033}, {0.176, 0.71, 0, 0, 0, 0, 0}, {0.1106, 0.204, 0, 0, 0, -0.170}},
    {30, {1.965, -4.81, 0.243, -0.154, 0, 0, 0.041}, {0.225, 1.38, 0, 0.023, 0, -0.29, 0}, {0.2258, 0.245, 0, 0, 0, -0.380}},
    {40, {2.333, -5.99, 0.247, -0.190, 0, 0, 0.042}, {0.329, 1.82, 0, 0.043, 0, -0.59, 0}, {0.2017, 0.457, 0, 0.0067, 0, -0.472}},
    {50, {1.726, -6.54, 0.189, -0.173, 0.348, 0, 0.048}, {1.164, 1.26, 0.121, 0, -0.242, -0.95, 0}, {0.1759, 0.573, 0, 0.0118, 0, -0.523}},
    {60, {0.913, -4.68, 0, -0.104, 0.482, 0, 0.052}, {1.163, 0.96, 0.101, 0, -0.177, -0.88, 0}, {0.1925, 0.480, 0, 0.0115, 0, -0.546}},
    {70, {0.457, -2.88, 0, -0.068, 0.346, 0, 0.043}, {0.916, 0.53, 0.069, 0, 0, -0.65, 0}, {0.2133, 0.315, 0, 0.0081, 0, -0.526}},
    {80, {0.341, -0.91, 0, -0.031, 0, 0, 0.032}, {0.844, 0.55, 0.082, 0, 0, -0.54, 0}, {0.1827, 0.254, 0, 0.0053, 0, -0.443}},
    {90, {0.355, 0, 0, 0, -0.247, 0, 0.018}, {0.889, 0, 0.138, 0, 0, -0.66, 0}, {0.2627, 0, 0, 0, 0, -0.508}},
    {100, {0.601, 0, 0, 0, -0.372, 0, -0.020}, {0.799, 0, 0.155, 0, 0, -0.55, 0}, {0.2102, 0, -0.0195, 0, 0.0335, -0.492}},
    {110, {0.651, 1.29, 0, 0, -0.582, 0, -0.031}, {0.797, 0, 0.151, 0, 0, -0.55, 0}, {0.1567, 0, -0.0258, 0, 0.0497, -0.457}},
    {120, {0.564, 2.54, 0, 0, -0.748, 0, -0.024}, {0.996, 0, 0.184, 0, -0.212, -0.66, 0.34}, {0.0801, 0, -0.0311, 0, 0.0740, -0.396}},
    {130, {-0.142, 3.58, 0, 0.047, -0.700, 0, -0.028}, {1.014, 0, 0.191, 0, -0.280, -0.69, 0.44}, {-0.0189, 0, -0.0488, 0.0101, 0.1128, -0.420}},
    {140, {-0.677, 3.64, 0, 0.069, -0.529, 0, -0.032}, {0.784, 0, 0.166, 0, -0.209, -0.53, 0.38}, {0.0256, 0, -0.0422, 0.0100, 0.0889, -0.463}},
    {150, {-0.723, 3.14, 0, 0.064, -0.475, 0, -0.032}, {0.536, 0, 0.176, -0.029, -0.163, 0, 0.27}, {0.0552, 0, -0.0381, 0.0109, 0.0689, -0.476}},
    {160, {-2.148, 2.56, 0, 0.081, 0, 1.27, -0.027}, {0.251, 0, 0.106, -0.022, 0, 0, 0}, {0.0881, 0, -0.0306, 0.0091, 0.0366, -0.415}},
    {170, {-2.707, 3.97, -0.175, 0.126, 0, 1.81, 0}, {0.125, 0, 0.046, -0.012, 0, 0, 0}, {0.0851, 0, -0.0122, 0.0025, 0, -0.220}},
    {180, {-2.529, 3.76, -0.174, 0.128, 0, 1.55, 0}, {0, 0, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0}},
};

}  // namespace

CoefficientTable isherwood_wind(const Ship& ship, const LoadingCondition& c) {
  const double loa = ship.loa_m, b = ship.beam_m, al = c.lateral_windage_m2, at = c.frontal_windage_m2;
  if (!(al > 0) || !(at > 0))
    throw InputError("<design>", "/ship/loading", "the Isherwood wind estimate needs positive frontal_windage_m2 and "
                                                  "lateral_windage_m2 of the loading condition [m^2]");
  std::vector<std::string> estimated;
  const double centroid = c.lateral_windage_centroid_from_bow_m > 0 ? c.lateral_windage_centroid_from_bow_m : 0.5 * loa;
  if (!(c.lateral_windage_centroid_from_bow_m > 0)) estimated.push_back("C = Loa/2");
  // Perimeter of the lateral projection without the waterline: a rectangle of the same area.
  const double perimeter = c.windage_perimeter_m > 0 ? c.windage_perimeter_m : loa + 2.0 * al / loa;
  if (!(c.windage_perimeter_m > 0)) estimated.push_back("S = Loa + 2 A_L/Loa (rectangle)");
  const double a_ss = c.superstructure_lateral_area_m2 > 0 ? c.superstructure_lateral_area_m2 : 0.0;
  if (!(c.superstructure_lateral_area_m2 > 0)) estimated.push_back("A_SS = 0");
  const double masts = c.mast_groups >= 0 ? c.mast_groups : 1.0;
  if (c.mast_groups < 0) estimated.push_back("M = 1");
  const double x1 = 2 * al / (loa * loa), x2 = 2 * at / (b * b), x3 = loa / b, x4 = perimeter / loa, x5 = centroid / loa;
  CoefficientTable t;
  t.source = "Isherwood (1972) regression, Trans. RINA 115, Table 2 (2 A_L/Loa^2 = " + fmt(x1, 3) +
             ", 2 A_T/B^2 = " + fmt(x2, 3) + ", Loa/B = " + fmt(x3, 3) + ", S/Loa = " + fmt(x4, 3) + ", C/Loa = " +
             fmt(x5, 3) + ", M = " + fmt(masts, 2) + ")";
  if (!estimated.empty()) {
    t.source += "; estimated: ";
    for (std::size_t i = 0; i < estimated.size(); ++i) t.source += (i ? ", " : "") + estimated[i];
  }
  // Half circle in alpha = 180 - gamma (the wind comes from gamma off the bow, on the starboard
  // side: it blows to port, so the lee side is port and CY, CN keep their sign).
  for (int k = 18; k >= 0; --k) {
    const IsherwoodRow& r = kIsherwood[k];
    const double cx = -(r.a[0] + r.a[1] * x1 + r.a[2] * x2 + r.a[3] * x3 + r.a[4] * x4 + r.a[5] * x5 + r.a[6] * masts);
    const double cy = r.b[0] + r.b[1] * x1 + r.b[2] * x2 + r.b[3] * x3 + r.b[4] * x4 + r.b[5] * x5 + r.b[6] * a_ss / al;
    const double cn = r.c[0] + r.c[1] * x1 + r.c[2] * x2 + r.c[3] * x3 + r.c[4] * x4 + r.c[5] * x5;
    t.alpha_deg.push_back(180.0 - r.gamma);
    t.surge.push_back(cx);
    t.sway.push_back(cy);
    t.yaw.push_back(cn * loa / ship.lpp_m);  // eq. 4.10 normalises the moment with Lpp
  }
  return complete_table(std::move(t), "<built-in Isherwood>", "", false, TableCheckOptions{30.0, 1e-9});
}

CoefficientTable ufc_current(const Ship& ship, const LoadingCondition& c, double depth_m, const CurrentEstimateOptions& o) {
  const double t_m = c.draft_m, b = ship.beam_m, l = ship.lpp_m;
  if (!(depth_m > t_m))
    throw ModelError("current estimate: water depth " + fmt(depth_m) + " m is not larger than the draft " + fmt(t_m) + " m");
  const double volume = c.displacement_kg / units::rho_seawater_kg_m3;
  const double am = 0.98 * b * t_m;  // midship section (section coefficient 0.98 for a full hull)
  const double chi = l * l * am / (b * volume);                       // UFC eq. 13
  const double c0 = 0.22 * std::sqrt(chi);                             // UFC eq. 12
  const double ratio = t_m / depth_m;
  const double cyc = c0 + (o.shallow_water_c1 - c0) * std::pow(ratio, o.shallow_water_exponent);  // UFC eq. 11
  const double wetted = 1.7 * t_m * l + volume / t_m;                  // UFC eq. 18
  const double rn = o.reference_speed_m_s * l / o.kinematic_viscosity_m2_s;
  const double cf = 0.075 / std::pow(std::log10(rn) - 2.0, 2);         // UFC eq. 19 (ITTC-57)
  // Longitudinal: form drag 0.1 B T plus friction on S (eq. 16-17), as C1 on T B (eq. 4.9).
  const double c1_head = 0.1 + cf * wetted / (b * t_m);
  CoefficientTable tab;
  tab.source = "UFC 4-159-03 (2005) 4-5: C_yc = C0 + (C1 - C0)(T/d)^K with C0 = 0.22 sqrt(chi) = " + fmt(c0, 3) +
               ", C1 = " + fmt(o.shallow_water_c1, 3) + ", K = " + fmt(o.shallow_water_exponent, 2) + ", T/d = " +
               fmt(ratio, 3) + " -> C_yc = " + fmt(cyc, 3) + "; surge form 0.1 + ITTC-57 friction (Cf " + fmt(cf, 3) +
               " at " + fmt(o.reference_speed_m_s, 2) + " m/s), no propeller drag; yaw: e/L linear in angle, " +
               fmt(o.eccentricity_bow_on, 3) + " bow-on (moorspec default, not UFC Table 4-10); A_m = 0.98 B T";
  for (int k = 0; k <= 36; ++k) {
    const double alpha = 5.0 * k;  // towards; the flow comes from theta = 180 - alpha off the bow
    const double a = units::to_rad(alpha);
    // surge: flow to the bow (alpha 0) pushes the ship ahead: C1 = c1_head cos(alpha) (eq. 16: cos theta)
    const double c1 = c1_head * std::cos(a);
    const double c2 = cyc * std::sin(a);
    // e/L from +e0 (flow from ahead, alpha 180: centre of pressure forward) to -e0 (from astern).
    const double e = o.eccentricity_bow_on * (1.0 - 2.0 * (180.0 - alpha) / 180.0);
    tab.alpha_deg.push_back(alpha);
    tab.surge.push_back(std::abs(c1) < 1e-15 ? 0.0 : c1);
    tab.sway.push_back(std::abs(c2) < 1e-15 ? 0.0 : c2);
    tab.yaw.push_back(std::abs(c2) < 1e-15 ? 0.0 : c2 * e);  // F6 = F2 e = q T L C2 (e/L) L
  }
  return complete_table(std::move(tab), "<built-in UFC current>", "", false, TableCheckOptions{30.0, 1e-9});
}

}  // namespace moorspec::environment
