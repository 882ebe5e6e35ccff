// Reading the optimisation file and turning design points into design files
// (optimisation_spec.hpp, format in docs/optimisation.md).
#include "moorspec/optimise/optimisation_spec.hpp"
#include "core/format.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

namespace moorspec::optimise {

namespace {

std::string num(double v, int precision = 6) { return format::significant(v, precision); }

constexpr const char* kAllLines = "*";  // target of "lines.stiffness_scale" / "lines.pretension_scale"

std::vector<std::string> design_groups(const nlohmann::json& d) {
  std::vector<std::string> g;
  if (!d.contains("lines")) return g;
  for (const auto& l : d["lines"]) {
    const std::string name = l.value("group", "");
    if (std::find(g.begin(), g.end(), name) == g.end()) g.push_back(name);
  }
  return g;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "\"" : ", \"") + x + "\"";
  return s;
}

double pretension_t_of(const nlohmann::json& line) {
  if (line.contains("pretension_t")) return line["pretension_t"].get<double>();
  if (line.contains("pretension_kN")) return line["pretension_kN"].get<double>() * units::kN / units::tonne_force_N;
  return 0.0;
}

}  // namespace

const char* to_string(ObjectiveQuantity q) {
  switch (q) {
    case ObjectiveQuantity::line_utilisation_pct_wll: return "line_utilisation_pct_wll";
    case ObjectiveQuantity::line_max_3h_t: return "line_max_3h_t";
    case ObjectiveQuantity::yaw_max_3h_deg: return "yaw_max_3h_deg";
    case ObjectiveQuantity::manifold_surge_max_3h_m: return "manifold_surge_max_3h_m";
    case ObjectiveQuantity::manifold_sway_max_3h_m: return "manifold_sway_max_3h_m";
  }
  return "?";
}

const char* to_string(GlobalAlgorithm a) {
  switch (a) {
    case GlobalAlgorithm::none: return "none";
    case GlobalAlgorithm::direct_l: return "direct-l";
    case GlobalAlgorithm::crs2: return "crs2";
    case GlobalAlgorithm::isres: return "isres";
  }
  return "?";
}

const char* to_string(LocalAlgorithm a) {
  switch (a) {
    case LocalAlgorithm::none: return "none";
    case LocalAlgorithm::cobyla: return "cobyla";
    case LocalAlgorithm::bobyqa: return "bobyqa";
    case LocalAlgorithm::slsqp: return "slsqp";
  }
  return "?";
}

GlobalAlgorithm parse_global_algorithm(const std::string& w, const std::string& where) {
  if (w == "none") return GlobalAlgorithm::none;
  if (w == "direct-l") return GlobalAlgorithm::direct_l;
  if (w == "crs2") return GlobalAlgorithm::crs2;
  if (w == "isres") return GlobalAlgorithm::isres;
  throw InputError(where, "algorithm.global", "expected none, direct-l, crs2 or isres, got \"" + w + "\"");
}

LocalAlgorithm parse_local_algorithm(const std::string& w, const std::string& where) {
  if (w == "none") return LocalAlgorithm::none;
  if (w == "cobyla") return LocalAlgorithm::cobyla;
  if (w == "bobyqa") return LocalAlgorithm::bobyqa;
  if (w == "slsqp") return LocalAlgorithm::slsqp;
  throw InputError(where, "algorithm.local", "expected none, cobyla, bobyqa or slsqp, got \"" + w + "\"");
}

// --- variables ---------------------------------------------------------------------------------

DesignVariable parse_variable_name(const std::string& name, const nlohmann::json& d, const std::string& file,
                                   const std::string& where) {
  DesignVariable v;
  v.name = name;
  auto fail = [&](const std::string& rule) { throw InputError(file, where, rule); };
  const std::size_t dot = name.rfind('.');
  if (dot == std::string::npos)
    fail("unknown variable \"" + name + "\": expected group:NAME.PROPERTY, fenders.type, fender:ID.type or dolphin:ID.X1_m|X2_m");
  const std::string head = name.substr(0, dot), prop = name.substr(dot + 1);
  if (head == "lines" && prop != "stiffness_scale" && prop != "pretension_scale")
    fail("\"lines.\" (every line) takes stiffness_scale or pretension_scale, not \"" + prop + "\"");
  if (head.rfind("group:", 0) == 0 || head == "lines") {
    v.target = head == "lines" ? std::string(kAllLines) : head.substr(6);
    const auto groups = design_groups(d);
    if (v.target != kAllLines && std::find(groups.begin(), groups.end(), v.target) == groups.end())
      fail("unknown line group \"" + v.target + "\" (the design's groups: " + joined(groups) + ")");
    std::vector<const nlohmann::json*> lines;
    for (const auto& l : d["lines"])
      if (v.target == kAllLines || l.value("group", "") == v.target) lines.push_back(&l);
    const nlohmann::json* tail = nullptr;
    for (const auto& s : (*lines.front())["segments"])
      if (s.contains("length_m")) { tail = &s; break; }
    if (prop == "stiffness_scale") {
      v.kind = VariableKind::stiffness_scale; v.baseline = 1.0; v.unit = "-";
    } else if (prop == "pretension_scale") {
      v.kind = VariableKind::pretension_scale; v.baseline = 1.0; v.unit = "-";
    } else if (prop == "pretension_t") {
      v.kind = VariableKind::pretension_t; v.unit = "t";
      for (const auto* l : lines) v.baseline += pretension_t_of(*l) / static_cast<double>(lines.size());
    } else if (prop == "tail_length_m" || prop == "tail_type") {
      if (!tail) fail("group \"" + v.target + "\" has no fixed-length segment (tail) to change");
      v.kind = prop == "tail_type" ? VariableKind::tail_type : VariableKind::tail_length;
      v.discrete = v.kind == VariableKind::tail_type;
      v.unit = v.discrete ? "" : "m";
      v.baseline = v.discrete ? -1.0 : (*tail)["length_m"].get<double>();
      if (v.discrete) v.choices = {(*tail)["type"].get<std::string>()};  // replaced by the file's choices
    } else if (prop == "line_count") {
      v.kind = VariableKind::line_count; v.discrete = true; v.unit = "";
      v.choices = {std::to_string(lines.size())};
    } else {
      fail("unknown property \"" + prop + "\" of group \"" + v.target +
           "\": expected stiffness_scale, tail_length_m, tail_type, pretension_t, pretension_scale or line_count");
    }
    return v;
  }
  if (head == "fenders" || head.rfind("fender:", 0) == 0) {
    if (prop != "type") fail("unknown fender property \"" + prop + "\": expected type");
    v.kind = VariableKind::fender_type; v.discrete = true;
    v.target = head == "fenders" ? "" : head.substr(7);
    const nlohmann::json* first = nullptr;
    std::vector<std::string> ids;
    if (d.contains("jetty") && d["jetty"].contains("fenders"))
      for (const auto& f : d["jetty"]["fenders"]) {
        ids.push_back(f.value("id", ""));
        if (v.target.empty() || f.value("id", "") == v.target) { if (!first) first = &f; }
      }
    if (!first) fail(v.target.empty() ? "the design has no fenders" : "unknown fender \"" + v.target + "\" (the design's: " + joined(ids) + ")");
    v.choices = {(*first)["type"].get<std::string>()};
    return v;
  }
  if (head.rfind("dolphin:", 0) == 0) {
    v.target = head.substr(8);
    if (prop != "X1_m" && prop != "X2_m") fail("unknown dolphin property \"" + prop + "\": expected X1_m or X2_m");
    v.kind = prop == "X1_m" ? VariableKind::dolphin_x : VariableKind::dolphin_y;
    v.unit = "m";
    std::vector<std::string> ids;
    for (const auto& dol : d["jetty"]["dolphins"]) {
      ids.push_back(dol.value("id", ""));
      if (dol.value("id", "") == v.target) {
        v.baseline = dol["position_m"][v.kind == VariableKind::dolphin_x ? 0 : 1].get<double>();
        return v;
      }
    }
    fail("unknown dolphin \"" + v.target + "\" (the design's: " + joined(ids) + ")");
  }
  throw InputError(file, where, "unknown variable \"" + name + "\": expected group:NAME.PROPERTY, fenders.type, fender:ID.type or dolphin:ID.X1_m|X2_m");
}

namespace {

struct PhysicalRange { double lo, hi; };

PhysicalRange physical_range(VariableKind k) {
  switch (k) {
    case VariableKind::stiffness_scale: return {1e-2, 100.0};
    case VariableKind::pretension_scale: return {1e-2, 10.0};
    case VariableKind::pretension_t: return {0.1, 500.0};
    case VariableKind::tail_length: return {0.5, 300.0};
    case VariableKind::dolphin_x: case VariableKind::dolphin_y: return {-2000.0, 2000.0};
    default: return {0, 0};
  }
}

DesignVariable read_variable(const JsonView& e, const nlohmann::json& design, const std::string& file,
                             const OptimisationSpec& spec) {
  e.allow_only({"name", "lower", "upper", "choices", "notes"});
  DesignVariable v = parse_variable_name(e.string("name"), design, file, e.path() + ".name");
  if (!v.discrete) {
    const PhysicalRange r = physical_range(v.kind);
    v.lower = e.number("lower", v.unit, r.lo, r.hi);
    v.upper = e.number("upper", v.unit, r.lo, r.hi);
    if (!(v.lower < v.upper))
      e.fail_at("upper", "infeasible bounds for \"" + v.name + "\": lower " + num(v.lower) + " >= upper " + num(v.upper) + " " + v.unit);
    if (e.has("choices")) e.fail_at("choices", "a continuous variable takes lower and upper, not choices");
    return v;
  }
  if (e.has("lower") || e.has("upper")) {
    if (v.kind != VariableKind::line_count) e.fail_at("lower", "a discrete variable takes \"choices\"");
    const int lo = static_cast<int>(e.number("lower", "lines", 1, 50));
    const int hi = static_cast<int>(e.number("upper", "lines", 1, 50));
    if (lo > hi) e.fail_at("upper", "infeasible bounds for \"" + v.name + "\": lower " + std::to_string(lo) + " > upper " + std::to_string(hi));
    const std::string design_value = v.choices.front();
    v.choices.clear();
    for (int n = lo; n <= hi; ++n) v.choices.push_back(std::to_string(n));
    const auto it = std::find(v.choices.begin(), v.choices.end(), design_value);
    v.baseline = it == v.choices.end() ? -1 : static_cast<double>(it - v.choices.begin());
    return v;
  }
  const JsonView c = e.at("choices");
  c.expect_array(1);
  const std::string design_value = v.choices.front();
  v.choices.clear();
  for (std::size_t i = 0; i < c.size(); ++i) {
    const JsonView ci = c.at(i);
    std::string word;
    if (v.kind == VariableKind::line_count) {
      word = std::to_string(static_cast<int>(ci.as_number("lines", 1, 50)));
    } else {
      if (!ci.value().is_string()) ci.fail("expected a catalogue name (string)");
      word = ci.value().get<std::string>();
      const bool line = v.kind == VariableKind::tail_type;
      const nlohmann::json& own = design.contains(line ? "line_types" : "fender_types") ? design[line ? "line_types" : "fender_types"]
                                                                                       : nlohmann::json::object();
      const nlohmann::json& cat = line ? spec.catalogue_line_types : spec.catalogue_fender_types;
      if (!own.contains(word) && !cat.contains(word))
        ci.fail(std::string("no ") + (line ? "line" : "fender") + " type \"" + word +
                "\" in the design's " + (line ? "line_types" : "fender_types") + " or the optimisation file's catalogue");
    }
    if (std::find(v.choices.begin(), v.choices.end(), word) != v.choices.end()) ci.fail("duplicate choice \"" + word + "\"");
    v.choices.push_back(word);
  }
  const auto it = std::find(v.choices.begin(), v.choices.end(), design_value);
  v.baseline = it == v.choices.end() ? -1 : static_cast<double>(it - v.choices.begin());
  return v;
}

std::optional<SourcedLimit> read_limit(const JsonView& c, const std::string& key, const std::string& unit, double scale,
                                       double lo, double hi) {
  if (!c.has(key)) return std::nullopt;
  if (!c.has("source")) c.fail_at("source", "a limit (\"" + key + "\") needs the \"source\" it comes from");
  SourcedLimit l;
  l.value = c.number(key, unit, lo, hi) * scale;
  l.source = c.string("source");
  return l;
}

int mode_index(const JsonView& e) {
  if (!e.value().is_string()) e.fail("expected a mode name: surge, sway, heave, roll, pitch or yaw");
  const std::string m = e.value().get<std::string>();
  for (int i = 0; i < 6; ++i)
    if (m == kModeNames[i]) return i;
  e.fail("unknown mode \"" + m + "\": expected surge, sway, heave, roll, pitch or yaw");
}

ConstraintSpec read_constraints(const JsonView& c) {
  ConstraintSpec s;
  c.allow_only({"working_load_limit", "fender_reaction", "manifold_motion", "static_offsets", "natural_period_margin", "notes"});
  s.working_load_limit = c.boolean_or("working_load_limit", true);
  if (c.has("fender_reaction")) {
    const JsonView f = c.at("fender_reaction");
    f.allow_only({"limit_kN", "rated", "source", "notes"});
    s.fender_reaction_rated = f.boolean_or("rated", false);
    s.fender_reaction = read_limit(f, "limit_kN", "kN", units::kN, 1.0, 1e6);
    if (s.fender_reaction_rated == s.fender_reaction.has_value())
      f.fail("give either \"limit_kN\" with its \"source\" or \"rated\": true (each fender type's rated reaction)");
    if (s.fender_reaction_rated) s.fender_reaction = SourcedLimit{0.0, f.string_or("source", "rated reaction of the fender type (design file)")};
  }
  if (c.has("manifold_motion")) {
    const JsonView m = c.at("manifold_motion");
    m.allow_only({"surge_m", "sway_m", "source", "notes"});
    s.manifold_surge = read_limit(m, "surge_m", "m", 1.0, 1e-3, 100.0);
    s.manifold_sway = read_limit(m, "sway_m", "m", 1.0, 1e-3, 100.0);
  }
  if (c.has("static_offsets")) {
    const JsonView t = c.at("static_offsets");
    t.allow_only({"water_levels_m", "loadings_pct", "manifold_surge_m", "manifold_sway_m", "source", "notes"});
    s.static_water_levels_m = t.number_list("water_levels_m", 1, "m", -50, 50);
    s.static_loadings_pct = t.number_list("loadings_pct", 1, "%", 0, 100);
    s.static_manifold_surge = read_limit(t, "manifold_surge_m", "m", 1.0, 1e-3, 100.0);
    s.static_manifold_sway = read_limit(t, "manifold_sway_m", "m", 1.0, 1e-3, 100.0);
  }
  if (c.has("natural_period_margin")) {
    const JsonView n = c.at("natural_period_margin");
    n.allow_only({"modes", "margin_pct", "band_energy_fraction", "notes"});
    const JsonView modes = n.at("modes");
    modes.expect_array(1);
    for (std::size_t i = 0; i < modes.size(); ++i) s.margin_modes.push_back(mode_index(modes.at(i)));
    s.period_margin = n.number("margin_pct", "%", 0.0, 200.0) / 100.0;
    s.band_energy_fraction = n.number_or("band_energy_fraction", 0.9, "-", 0.1, 0.999);
  }
  return s;
}

AlgorithmSpec read_algorithm(const JsonView& a, const std::string& file) {
  AlgorithmSpec s;
  a.allow_only({"global", "local", "max_evaluations", "max_time_s", "global_fraction", "seed", "xtol_rel", "ftol_rel",
                "penalty", "fd_step", "max_discrete_combinations", "notes"});
  if (a.has("global")) s.global = parse_global_algorithm(a.string("global"), file);
  if (a.has("local")) s.local = parse_local_algorithm(a.string("local"), file);
  s.max_evaluations = static_cast<int>(a.number_or("max_evaluations", s.max_evaluations, "evaluations", 1, 1e7));
  s.max_time_s = a.number_or("max_time_s", s.max_time_s, "s", 0.01, 1e6);
  s.global_fraction = a.number_or("global_fraction", s.global_fraction, "-", 0.0, 1.0);
  s.seed = static_cast<unsigned>(a.number_or("seed", s.seed, "-", 0, 4e9));
  s.xtol_rel = a.number_or("xtol_rel", s.xtol_rel, "-", 1e-12, 0.5);
  s.ftol_rel = a.number_or("ftol_rel", s.ftol_rel, "-", 0.0, 0.5);
  s.penalty = a.number_or("penalty", s.penalty, "-", 0.0, 1e9);
  s.fd_step = a.number_or("fd_step", s.fd_step, "-", 1e-9, 0.1);
  s.max_discrete_combinations = static_cast<int>(a.number_or("max_discrete_combinations", s.max_discrete_combinations, "-", 1, 1e5));
  return s;
}

ObjectiveQuantity parse_quantity(const JsonView& e) {
  const std::string q = e.string("quantity");
  for (auto k : {ObjectiveQuantity::line_utilisation_pct_wll, ObjectiveQuantity::line_max_3h_t, ObjectiveQuantity::yaw_max_3h_deg,
                 ObjectiveQuantity::manifold_surge_max_3h_m, ObjectiveQuantity::manifold_sway_max_3h_m})
    if (q == to_string(k)) return k;
  e.fail_at("quantity", "unknown objective quantity \"" + q +
                            "\": expected line_utilisation_pct_wll, line_max_3h_t, yaw_max_3h_deg, "
                            "manifold_surge_max_3h_m or manifold_sway_max_3h_m");
}

DesignSeaState parametric_sea(const JsonView& e, const std::string& name, double p) {
  DesignSeaState s;
  s.name = name;
  s.probability = p;
  s.sea = waves::sea_state_from_parameters(e.number("hs_m", "m", 1e-4, 30), e.number("tp_s", "s", 1, 40),
                                           e.number_or("gamma", 3.3, "-", 1, 20), e.number("direction_deg", "deg", -360, 720),
                                           e.string_or("spreading", "none"));
  return s;
}

}  // namespace

// --- sea states --------------------------------------------------------------------------------

std::vector<DesignSeaState> read_design_sea_states(const JsonView& v) {
  std::vector<DesignSeaState> out;
  if (v.has("sea_states")) {
    const JsonView list = v.at("sea_states");
    list.expect_array();
    for (std::size_t i = 0; i < list.size(); ++i) {
      const JsonView e = list.at(i);
      e.allow_only({"name", "probability", "file", "sea", "hs_m", "tp_s", "gamma", "direction_deg", "spreading", "notes"});
      const std::string name = e.string_or("name", "sea state " + std::to_string(i + 1));
      const double p = e.number_or("probability", 1.0, "-", 0.0, 1e9);
      if (e.has("file")) {
        std::filesystem::path f = e.string("file");
        if (f.is_relative()) f = std::filesystem::path(v.file()).parent_path() / f;
        out.push_back({name, p, waves::read_sea_state_file(f.string())});
      } else if (e.has("sea")) {
        out.push_back({name, p, waves::read_sea_state(e.at("sea"))});
      } else {
        out.push_back(parametric_sea(e, name, p));
      }
    }
  } else if (v.has("scatter")) {
    const JsonView s = v.at("scatter");
    s.allow_only({"hs_m", "tp_s", "probability", "gamma", "direction_deg", "spreading", "notes"});
    const auto hs = s.number_list("hs_m", 1, "m", 1e-4, 30);
    const auto tp = s.number_list("tp_s", 1, "s", 1, 40);
    const JsonView p = s.at("probability");
    p.expect_array(hs.size());
    if (p.size() != hs.size()) p.fail("expected one row per hs_m (" + std::to_string(hs.size()) + ")");
    const double gamma = s.number_or("gamma", 3.3, "-", 1, 20);
    const double dir = s.number("direction_deg", "deg", -360, 720);
    const std::string spreading = s.string_or("spreading", "none");
    for (std::size_t i = 0; i < hs.size(); ++i) {
      const JsonView row = p.at(i);
      row.expect_array(tp.size());
      if (row.size() != tp.size()) row.fail("expected one probability per tp_s (" + std::to_string(tp.size()) + ")");
      for (std::size_t j = 0; j < tp.size(); ++j) {
        const double pij = row.at(j).as_number("-", 0.0, 1e9);
        if (pij == 0.0) continue;
        out.push_back({"Hs " + num(hs[i], 3) + " m Tp " + num(tp[j], 3) + " s", pij,
                       waves::sea_state_from_parameters(hs[i], tp[j], gamma, dir, spreading)});
      }
    }
  } else {
    v.fail("expected \"sea_states\" (a list) or \"scatter\" (Hs x Tp table with probabilities)");
  }
  if (out.empty()) v.fail("the set of design sea states is empty (or every probability is zero)");
  double sum = 0;
  for (const auto& s : out) sum += s.probability;
  if (!(sum > 0)) v.fail("the sea-state probabilities sum to zero");
  return out;
}

std::vector<DesignSeaState> read_design_sea_states_file(const std::string& path) {
  const nlohmann::json j = parse_json_file(path);
  const JsonView v(j, path);
  v.expect_object();
  v.allow_only({"sea_states", "scatter", "notes", "name"});
  return read_design_sea_states(v);
}

// --- the file -------------------------------------------------------------------------------------

OptimisationSpec optimisation_spec_from_json(const nlohmann::json& j, const std::string& source,
                                             const nlohmann::json& design, const std::string& design_file) {
  (void)design_file;
  OptimisationSpec s;
  s.file = source;
  const JsonView v(j, source);
  v.expect_object();
  v.allow_only({"name", "notes", "berth", "sea_states", "scatter", "variables", "objective", "constraints", "algorithm",
                "catalogue", "frequency_step_rad_s"});
  if (v.has("catalogue")) {
    const JsonView c = v.at("catalogue");
    c.allow_only({"line_types", "fender_types", "notes"});
    if (c.has("line_types")) { c.at("line_types").expect_object(); s.catalogue_line_types = c.at("line_types").value(); }
    if (c.has("fender_types")) { c.at("fender_types").expect_object(); s.catalogue_fender_types = c.at("fender_types").value(); }
  }
  if (v.has("berth")) {
    const JsonView b = v.at("berth");
    b.allow_only({"water_level_m", "loading_pct", "notes"});
    s.berth.water_level_m = b.number_or("water_level_m", 0.0, "m", -50, 50);
    s.berth.loading_pct = b.number_or("loading_pct", 50.0, "%", 0, 100);
  }
  if (v.has("sea_states") || v.has("scatter")) s.seas = read_design_sea_states(v);
  const JsonView vars = v.at("variables");
  vars.expect_array(1);
  if (vars.size() == 0) vars.fail("no design variables");
  std::set<std::string> names;
  for (std::size_t i = 0; i < vars.size(); ++i) {
    s.variables.push_back(read_variable(vars.at(i), design, source, s));
    if (!names.insert(s.variables.back().name).second) vars.at(i).fail_at("name", "variable \"" + s.variables.back().name + "\" given twice");
  }
  const JsonView obj = v.at("objective");
  obj.allow_only({"terms", "notes"});
  const JsonView terms = obj.at("terms");
  terms.expect_array(1);
  if (terms.size() == 0) terms.fail("no objective terms");
  const auto groups = design_groups(design);
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const JsonView e = terms.at(i);
    e.allow_only({"quantity", "groups", "weight", "over_sea_states", "notes"});
    ObjectiveTerm t;
    t.quantity = parse_quantity(e);
    t.weight = e.number_or("weight", 1.0, "-", 0.0, 1e6);
    const std::string agg = e.string_or("over_sea_states", "worst");
    if (agg != "worst" && agg != "expected") e.fail_at("over_sea_states", "expected worst or expected (probability-weighted)");
    t.over_sea_states = agg == "worst" ? SeaAggregate::worst : SeaAggregate::expected;
    if (e.has("groups")) {
      const JsonView g = e.at("groups");
      g.expect_array(1);
      for (std::size_t k = 0; k < g.size(); ++k) {
        if (!g.at(k).value().is_string()) g.at(k).fail("expected a group name");
        const std::string name = g.at(k).value().get<std::string>();
        if (std::find(groups.begin(), groups.end(), name) == groups.end())
          g.at(k).fail("unknown line group \"" + name + "\" (the design's groups: " + joined(groups) + ")");
        t.groups.push_back(name);
      }
    }
    s.objective.push_back(t);
  }
  if (v.has("constraints")) s.constraints = read_constraints(v.at("constraints"));
  if (v.has("algorithm")) s.algorithm = read_algorithm(v.at("algorithm"), source);
  s.frequency_step_rad_s = v.number_or("frequency_step_rad_s", s.frequency_step_rad_s, "rad/s", 1e-4, 0.05);
  return s;
}

OptimisationSpec read_optimisation_spec(const std::string& path, const nlohmann::json& design, const std::string& design_file) {
  return optimisation_spec_from_json(parse_json_file(path), path, design, design_file);
}

std::vector<double> baseline_point(const OptimisationSpec& spec) {
  std::vector<double> x;
  for (const auto& v : spec.variables)
    x.push_back(v.discrete ? std::max(0.0, v.baseline) : std::clamp(v.baseline, v.lower, v.upper));
  return x;
}

nlohmann::json variable_value_json(const DesignVariable& v, double value) {
  if (!v.discrete) return value;
  const int i = std::clamp(static_cast<int>(std::lround(value)), 0, static_cast<int>(v.choices.size()) - 1);
  if (v.kind == VariableKind::line_count) return std::stoi(v.choices[static_cast<std::size_t>(i)]);
  return v.choices[static_cast<std::size_t>(i)];
}

// --- applying a point ----------------------------------------------------------------------------

nlohmann::json apply_design_point(const nlohmann::json& design, const OptimisationSpec& spec, const std::vector<double>& x) {
  if (x.size() != spec.variables.size()) throw ModelError("design point has the wrong number of values");
  nlohmann::json d = design;
  auto choice = [&](std::size_t i) {
    const auto& v = spec.variables[i];
    return v.choices[static_cast<std::size_t>(std::clamp(static_cast<int>(std::lround(x[i])), 0, static_cast<int>(v.choices.size()) - 1))];
  };
  auto ensure_type = [&](const std::string& key, const nlohmann::json& catalogue, const std::string& name) {
    if (!d[key].contains(name)) d[key][name] = catalogue.at(name);
  };
  auto group_lines = [&](const std::string& g) {
    std::vector<nlohmann::json*> l;
    for (auto& line : d["lines"])
      if (g == kAllLines || line.value("group", "") == g) l.push_back(&line);
    return l;
  };
  // Order: line counts, tail types, tail lengths, stiffness scales, pretensions, fenders, dolphins.
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto& v = spec.variables[i];
    if (v.kind != VariableKind::line_count) continue;
    const std::size_t n = static_cast<std::size_t>(std::stoi(choice(i)));
    nlohmann::json kept = nlohmann::json::array();
    std::size_t seen = 0;
    nlohmann::json last;
    int max_id = 0;
    for (const auto& line : d["lines"]) max_id = std::max(max_id, line["id"].get<int>());
    for (const auto& line : d["lines"]) {
      if (line.value("group", "") == v.target) {
        last = line;
        if (++seen > n) continue;
      }
      kept.push_back(line);
    }
    for (std::size_t k = seen; k < n; ++k) {  // copies of the group's last line (same fairlead and hook)
      nlohmann::json c = last;
      c["id"] = ++max_id;
      c["notes"] = "added by moorspec optimise: copy of line " + std::to_string(last["id"].get<int>());
      kept.push_back(c);
    }
    d["lines"] = kept;
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto& v = spec.variables[i];
    if (v.kind == VariableKind::tail_type) {
      ensure_type("line_types", spec.catalogue_line_types, choice(i));
      for (auto* l : group_lines(v.target))
        for (auto& s : (*l)["segments"])
          if (s.contains("length_m")) s["type"] = choice(i);
    }
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto& v = spec.variables[i];
    if (v.kind == VariableKind::tail_length)
      for (auto* l : group_lines(v.target))
        for (auto& s : (*l)["segments"])
          if (s.contains("length_m")) s["length_m"] = x[i];
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto& v = spec.variables[i];
    if (v.kind != VariableKind::stiffness_scale) continue;
    // Axial stiffness T' = 1 / (L0 eps'(T)): dividing the strain table by s multiplies it by s at
    // every tension (MBL unchanged).
    for (auto* l : group_lines(v.target))
      for (auto& s : (*l)["segments"]) {
        const std::string base = s["type"].get<std::string>();
        const std::string scaled = base + "@" + (v.target == kAllLines ? std::string("all lines") : v.target);
        const nlohmann::json& def = d["line_types"].contains(base) ? d["line_types"][base] : spec.catalogue_line_types.at(base);
        nlohmann::json t = def;
        for (auto& e : t["strain_pct"]) e = e.get<double>() / x[i];
        t["description"] = def.value("description", base) + "; stiffness x " + num(x[i], 6) + " (moorspec optimise, group " + v.target + ")";
        d["line_types"][scaled] = t;
        s["type"] = scaled;
      }
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto& v = spec.variables[i];
    if (v.kind != VariableKind::pretension_t && v.kind != VariableKind::pretension_scale) continue;
    for (auto* l : group_lines(v.target)) {
      const double t = v.kind == VariableKind::pretension_t ? x[i] : pretension_t_of(*l) * x[i];
      l->erase("pretension_kN");
      (*l)["pretension_t"] = t;
    }
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto& v = spec.variables[i];
    if (v.kind == VariableKind::fender_type) {
      ensure_type("fender_types", spec.catalogue_fender_types, choice(i));
      for (auto& f : d["jetty"]["fenders"])
        if (v.target.empty() || f.value("id", "") == v.target) f["type"] = choice(i);
    }
    if (v.kind == VariableKind::dolphin_x || v.kind == VariableKind::dolphin_y)
      for (auto& dol : d["jetty"]["dolphins"])
        if (dol.value("id", "") == v.target) dol["position_m"][v.kind == VariableKind::dolphin_x ? 0 : 1] = x[i];
  }
  return d;
}

}  // namespace moorspec::optimise
