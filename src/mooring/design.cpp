#include "moorspec/mooring/design.hpp"
#include "moorspec/core/option_check.hpp"

#include <filesystem>

#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

#include "core/format.hpp"
#include "moorspec/core/json_input.hpp"

namespace moorspec {

namespace {

std::string fmt_number(double v) { return format::fixed(v, 2); }

constexpr double kInf = std::numeric_limits<double>::infinity();

double lerp(double a, double b, double f) { return a + (b - a) * f; }

/// Reads a force given either in kN (`<stem>_kN`) or in tonnes-force (`<stem>_t`): exactly one.
double force_kN_or_t(const JsonView& v, const std::string& stem, double min_N, double max_N) {
  const bool kn = v.has(stem + "_kN"), t = v.has(stem + "_t");
  if (kn && t) v.fail_at(stem + "_t", "give either " + stem + "_kN or " + stem + "_t, not both");
  if (!kn && !t) v.fail("missing required field \"" + stem + "_kN\" (or \"" + stem + "_t\" in tonnes-force)");
  if (kn) return units::kN * v.number(stem + "_kN", "kN", min_N / units::kN, max_N / units::kN);
  return units::tonne_force_N * v.number(stem + "_t", "t", min_N / units::tonne_force_N, max_N / units::tonne_force_N);
}

std::optional<double> optional_force_kN_or_t(const JsonView& v, const std::string& stem, double min_N, double max_N) {
  if (!v.has(stem + "_kN") && !v.has(stem + "_t")) return std::nullopt;
  return force_kN_or_t(v, stem, min_N, max_N);
}

LoadingCondition read_condition(const JsonView& v, const Ship& ship, double rho) {
  v.allow_only({"displacement_t", "draft_m", "kg_m", "lcg_m", "gm_m", "gml_m", "kxx_m", "kyy_m", "kzz_m",
                "waterplane_area_m2", "waterplane_il_m4", "kb_m", "lcf_m", "frontal_windage_m2",
                "lateral_windage_m2", "lateral_windage_centroid_from_bow_m", "windage_perimeter_m",
                "superstructure_lateral_area_m2", "mast_groups"});
  LoadingCondition c;
  c.displacement_kg = 1000.0 * v.number("displacement_t", "t", 1.0, 1e7);
  c.draft_m = v.number("draft_m", "m", 0.1, 40.0);
  if (c.draft_m >= ship.depth_m)
    v.fail_at("draft_m", "draft " + format_option_value(c.draft_m) + " m must be less than the ship's depth " +
                             format_option_value(ship.depth_m) + " m");
  c.kg_m = v.number("kg_m", "m", 0.0, ship.depth_m * 2);
  c.lcg_m = v.number_or("lcg_m", 0.0, "m", -ship.lpp_m / 2, ship.lpp_m / 2);
  c.kxx_m = v.number("kxx_m", "m", 0.01, ship.beam_m * 2);
  c.kyy_m = v.number("kyy_m", "m", 0.01, ship.lpp_m);
  c.kzz_m = v.number_or("kzz_m", c.kyy_m, "m", 0.01, ship.lpp_m);
  if (!v.has("kzz_m")) c.estimates.push_back("kzz taken equal to kyy");
  const double volume = c.displacement_kg / rho;
  // Waterplane: given, or estimated from the waterplane coefficient.
  if (v.has("waterplane_area_m2")) {
    c.waterplane_area_m2 = v.number("waterplane_area_m2", "m^2", 1.0, ship.lpp_m * ship.beam_m * 1.05);
  } else {
    if (ship.waterplane_coefficient <= 0)
      v.fail("missing \"waterplane_area_m2\" and no ship.waterplane_coefficient to estimate it");
    c.waterplane_area_m2 = ship.waterplane_coefficient * ship.lpp_m * ship.beam_m;
    c.estimates.push_back("waterplane area = Cwp Lpp B");
  }
  c.lcf_m = v.number_or("lcf_m", c.lcg_m, "m", -ship.lpp_m / 2, ship.lpp_m / 2);
  if (!v.has("lcf_m")) c.estimates.push_back("LCF taken at the LCG");
  c.gm_m = v.number("gm_m", "m", -5.0, 50.0);
  // Longitudinal metacentric height: given; or from the waterplane's longitudinal inertia about
  // the LCF (GML = KB + I_L / V - KG); or estimated from the waterplane coefficient.
  const double cwp = c.waterplane_area_m2 / (ship.lpp_m * ship.beam_m);
  const double cb = ship.block_coefficient > 0 ? ship.block_coefficient : volume / (ship.lpp_m * ship.beam_m * c.draft_m);
  const double kb_morrish = c.draft_m * (5.0 / 6.0 - cb / (3.0 * cwp));  // Morrish
  if (v.has("gml_m") && v.has("waterplane_il_m4"))
    v.fail_at("waterplane_il_m4", "give either gml_m or waterplane_il_m4 (with kb_m), not both");
  if (v.has("gml_m")) {
    c.gml_m = v.number("gml_m", "m", 1.0, 5000.0);
  } else if (v.has("waterplane_il_m4")) {
    const double il = v.number("waterplane_il_m4", "m^4", 1.0, 1e12);
    const double kb = v.number_or("kb_m", kb_morrish, "m", 0.0, c.draft_m);
    if (!v.has("kb_m")) c.estimates.push_back("KB from Morrish's formula");
    c.gml_m = kb + il / volume - c.kg_m;
  } else {
    // I_L ~ (0.350 Cwp^2 - 0.405 Cwp + 0.146) B L^3 (exact 1/12 B L^3 for a rectangle within 9 %).
    const double c_il = 0.350 * cwp * cwp - 0.405 * cwp + 0.146;
    const double il = c_il * ship.beam_m * std::pow(ship.lpp_m, 3);
    c.gml_m = kb_morrish + il / volume - c.kg_m;
    c.estimates.push_back("GML from waterplane-coefficient estimate of I_L and Morrish KB");
  }
  c.frontal_windage_m2 = v.number_or("frontal_windage_m2", 0.0, "m^2", 0.0, 1e5);
  c.lateral_windage_m2 = v.number_or("lateral_windage_m2", 0.0, "m^2", 0.0, 1e6);
  c.lateral_windage_centroid_from_bow_m =
      v.number_or("lateral_windage_centroid_from_bow_m", 0.0, "m", 0.0, ship.loa_m);
  c.windage_perimeter_m = v.number_or("windage_perimeter_m", 0.0, "m", 0.0, 10.0 * ship.loa_m);
  c.superstructure_lateral_area_m2 =
      v.number_or("superstructure_lateral_area_m2", 0.0, "m^2", 0.0, std::max(0.0, c.lateral_windage_m2));
  c.mast_groups = v.number_or("mast_groups", -1.0, "-", 0.0, 20.0);
  return c;
}

/// ship.points: named points of the hull. The box a point must lie in: half a beam beyond either
/// end of the LOA, half a beam outboard of either side (|y| <= B), keel to depth + 60 m (a
/// loading-arm envelope reaches well above the deck). A point outside it is a typing error (a
/// sign, a unit, a coordinate from another origin), not a point of this ship.
std::vector<ShipPoint> read_points(const JsonView& v, const Ship& ship) {
  v.expect_array();
  std::vector<ShipPoint> out;
  std::set<std::string> names;
  const double x_max = 0.5 * ship.loa_m + 0.5 * ship.beam_m, y_max = ship.beam_m, z_max = ship.depth_m + 60.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const JsonView e = v.at(i);
    e.expect_object();
    e.allow_only({"name", "x_from_midship_m", "y_from_centreline_m", "z_above_keel_m", "notes"});
    ShipPoint p;
    p.name = e.string("name");
    if (p.name.find_first_not_of(" \t") == std::string::npos) e.fail_at("name", "a point needs a non-empty name");
    if (p.name == "manifold")
      e.fail_at("name", "\"manifold\" is reserved: the manifold point is always reported (ship.manifold_from_midship_m); "
                        "name a flange or arm point otherwise, e.g. \"manifold flange\"");
    if (!names.insert(p.name).second) e.fail_at("name", "duplicate point name \"" + p.name + "\"");
    p.x_from_midship_m = e.number("x_from_midship_m", "m forward of midship", -x_max, x_max);
    p.y_from_centreline_m = e.number("y_from_centreline_m", "m to port of the centreline", -y_max, y_max);
    p.z_above_keel_m = e.number("z_above_keel_m", "m above keel", 0.0, z_max);
    out.push_back(std::move(p));
  }
  return out;
}

std::shared_ptr<LineType> read_line_type(const JsonView& v, const std::string& name) {
  v.allow_only({"mbl_kN", "mbl_t", "strain_pct", "load_pct_mbl", "description", "material"});
  auto t = std::make_shared<LineType>();
  t->name = name;
  if (v.has("material")) {
    const std::string word = v.string("material");
    if (!parse_line_material(word, &t->material))
      v.fail_at("material", "must be \"steel_wire\", \"synthetic\" or \"unspecified\" (got \"" + word + "\")");
  }
  t->mbl_N = force_kN_or_t(v, "mbl", 1.0, 1e9);
  const auto strain = v.number_list("strain_pct", 2, "%", 0.0, 100.0);
  const auto load = v.number_list("load_pct_mbl", 2, "% MBL", 0.0, 200.0);
  if (strain.size() != load.size())
    v.fail_at("load_pct_mbl", "needs as many entries as strain_pct (" + std::to_string(strain.size()) + ")");
  if (strain[0] != 0.0 || load[0] != 0.0) v.fail_at("strain_pct", "the characteristic must start at (0 %, 0 % MBL)");
  std::vector<double> tension, eps;
  for (std::size_t i = 0; i < strain.size(); ++i) {
    if (i > 0 && !(load[i] > load[i - 1]))
      v.fail_at("load_pct_mbl", "loads must increase strictly (entry " + std::to_string(i) + ")");
    if (i > 0 && !(strain[i] > strain[i - 1]))
      v.fail_at("strain_pct", "strains must increase strictly (entry " + std::to_string(i) + ")");
    tension.push_back(load[i] / 100.0 * t->mbl_N);
    eps.push_back(strain[i] / 100.0);
  }
  t->strain_of_tension = MonotoneCurve(tension, eps);
  return t;
}

std::shared_ptr<FenderType> read_fender_type(const JsonView& v, const std::string& name) {
  v.allow_only({"deflection_m", "reaction_kN", "reaction_t", "rated_deflection_m", "rated_reaction_kN",
                "rating_source", "friction", "panel_area_m2", "description"});
  auto f = std::make_shared<FenderType>();
  f->name = name;
  const auto defl = v.number_list("deflection_m", 2, "m", 0.0, 10.0);
  std::vector<double> reaction;
  if (v.has("reaction_kN") == v.has("reaction_t"))
    v.fail("give exactly one of \"reaction_kN\" or \"reaction_t\" (per fender unit)");
  if (v.has("reaction_kN")) {
    for (double r : v.number_list("reaction_kN", 2, "kN", 0.0, 1e6)) reaction.push_back(r * units::kN);
  } else {
    for (double r : v.number_list("reaction_t", 2, "t", 0.0, 1e5)) reaction.push_back(r * units::tonne_force_N);
  }
  if (reaction.size() != defl.size()) v.fail("deflection_m and reaction lists must have the same length");
  if (defl[0] != 0.0 || reaction[0] != 0.0) v.fail_at("deflection_m", "the characteristic must start at (0 m, 0 kN)");
  // A fender curve may rise, fall and rise again (buckling cone and cell fenders: the rated
  // reaction is the buckling peak, the reaction drops past it and rises again near full
  // compression). What the physics does not allow is refused: a compressed fender always pushes
  // (reaction > 0 beyond the first point) and the curve cannot end falling (beyond its last point
  // it continues with its end slope, which would reach zero and pull).
  const std::string key = v.has("reaction_kN") ? "reaction_kN" : "reaction_t";
  for (std::size_t i = 1; i < defl.size(); ++i) {
    if (!(defl[i] > defl[i - 1])) v.fail_at("deflection_m", "deflections must increase strictly (entry " + std::to_string(i) + ")");
    if (!(reaction[i] > 0.0))
      v.fail_at(key, "reaction must be positive at every deflection beyond the first point (entry " + std::to_string(i) +
                         " is 0 at " + fmt_number(defl[i]) + " m): a compressed fender pushes");
  }
  if (!(reaction[reaction.size() - 1] > reaction[reaction.size() - 2]))
    v.fail_at(key, "the last segment of the reaction curve must rise (entry " + std::to_string(reaction.size() - 1) +
                       " is not above entry " + std::to_string(reaction.size() - 2) +
                       "): beyond its last point the curve continues with its end slope");
  f->reaction_of_deflection = MonotoneCurve(defl, reaction, CurveShape::piecewise_monotone);
  f->rated_deflection_m = v.number_or("rated_deflection_m", defl.back(), "m", 0.0, 10.0);
  f->rated_reaction_N = units::kN * v.number_or("rated_reaction_kN", reaction.back() / units::kN, "kN", 0.0, 1e6);
  f->rating_source = v.string_or("rating_source", v.has("rated_reaction_kN") || v.has("rated_deflection_m")
                                                      ? "design file (rated_reaction_kN, rated_deflection_m)"
                                                      : "end of the design file's reaction table (no rating given)");
  f->friction_coefficient = v.number_or("friction", 0.0, "-", 0.0, 1.5);
  f->panel_area_m2 = v.number_or("panel_area_m2", 0.0, "m^2", 0.0, 1000.0);
  return f;
}

}  // namespace

LoadingCondition Ship::at_loading(double pct) const {
  const double f = pct / 100.0;
  LoadingCondition c;
  c.displacement_kg = lerp(ballast.displacement_kg, laden.displacement_kg, f);
  c.draft_m = lerp(ballast.draft_m, laden.draft_m, f);
  c.kg_m = lerp(ballast.kg_m, laden.kg_m, f);
  c.lcg_m = lerp(ballast.lcg_m, laden.lcg_m, f);
  c.gm_m = lerp(ballast.gm_m, laden.gm_m, f);
  c.gml_m = lerp(ballast.gml_m, laden.gml_m, f);
  c.kxx_m = lerp(ballast.kxx_m, laden.kxx_m, f);
  c.kyy_m = lerp(ballast.kyy_m, laden.kyy_m, f);
  c.kzz_m = lerp(ballast.kzz_m, laden.kzz_m, f);
  c.waterplane_area_m2 = lerp(ballast.waterplane_area_m2, laden.waterplane_area_m2, f);
  c.lcf_m = lerp(ballast.lcf_m, laden.lcf_m, f);
  c.frontal_windage_m2 = lerp(ballast.frontal_windage_m2, laden.frontal_windage_m2, f);
  c.lateral_windage_m2 = lerp(ballast.lateral_windage_m2, laden.lateral_windage_m2, f);
  c.lateral_windage_centroid_from_bow_m =
      lerp(ballast.lateral_windage_centroid_from_bow_m, laden.lateral_windage_centroid_from_bow_m, f);
  c.windage_perimeter_m = lerp(ballast.windage_perimeter_m, laden.windage_perimeter_m, f);
  c.superstructure_lateral_area_m2 = lerp(ballast.superstructure_lateral_area_m2, laden.superstructure_lateral_area_m2, f);
  c.mast_groups = f < 0.5 ? ballast.mast_groups : laden.mast_groups;
  c.estimates = ballast.estimates;
  return c;
}

int Design::dolphin_index(const std::string& id) const {
  for (std::size_t i = 0; i < jetty.dolphins.size(); ++i)
    if (jetty.dolphins[i].id == id) return static_cast<int>(i);
  return -1;
}

void Design::replace_line_type(const std::string& name, LineType type) {
  if (!line_types.count(name)) throw InputError(file, "/line_types", "no line type \"" + name + "\"");
  type.name = name;
  auto shared = std::make_shared<const LineType>(std::move(type));
  for (auto& l : lines)
    for (auto& s : l.segments)
      if (s.type->name == name) s.type = shared;
  line_types[name] = std::move(shared);
}

void Design::replace_fender_type(const std::string& name, FenderType type) {
  if (!fender_types.count(name)) throw InputError(file, "/fender_types", "no fender type \"" + name + "\"");
  type.name = name;
  auto shared = std::make_shared<const FenderType>(std::move(type));
  for (auto& f : jetty.fenders)
    if (f.type->name == name) f.type = shared;
  fender_types[name] = std::move(shared);
}

Design design_from_json(const nlohmann::json& j, const std::string& source) {
  Design d;
  d.file = source;
  JsonView root(j, source);
  root.allow_only({"name", "description", "water_density_kg_m3", "ship", "berth", "jetty", "line_types",
                   "fender_types", "fairleads", "lines", "pretension_reference", "added_mass_factors",
                   "viscous_damping", "hydro", "notes"});
  d.name = root.string_or("name", source);
  if (root.has("hydro")) {
    const std::filesystem::path h(root.string("hydro"));
    d.hydro_path = (h.is_absolute() ? h : std::filesystem::path(source).parent_path() / h).lexically_normal().string();
  }
  d.water_density_kg_m3 = root.number_or("water_density_kg_m3", units::rho_seawater_kg_m3, "kg/m^3", 900, 1100);

  // --- ship
  {
    JsonView s = root.at("ship");
    s.allow_only({"name", "lpp_m", "beam_m", "depth_m", "loa_m", "block_coefficient", "waterplane_coefficient",
                  "manifold_from_midship_m", "ballast", "laden", "points", "notes"});
    Ship& ship = d.ship;
    ship.name = s.string_or("name", "ship");
    ship.lpp_m = s.number("lpp_m", "m", 10.0, 500.0);
    ship.beam_m = s.number("beam_m", "m", 1.0, 100.0);
    ship.depth_m = s.number("depth_m", "m", 1.0, 60.0);
    ship.loa_m = s.number_or("loa_m", ship.lpp_m, "m", ship.lpp_m, ship.lpp_m * 1.3);
    ship.block_coefficient = s.number_or("block_coefficient", 0.0, "-", 0.3, 1.0);
    ship.waterplane_coefficient = s.number_or("waterplane_coefficient", 0.0, "-", 0.4, 1.0);
    ship.manifold_from_midship_m = s.number_or("manifold_from_midship_m", 0.0, "m", -ship.lpp_m / 2, ship.lpp_m / 2);
    ship.ballast = read_condition(s.at("ballast"), ship, d.water_density_kg_m3);
    ship.laden = read_condition(s.at("laden"), ship, d.water_density_kg_m3);
    if (ship.laden.displacement_kg < ship.ballast.displacement_kg)
      s.fail_at("laden", "laden displacement must not be less than ballast displacement");
    if (s.has("points")) ship.points = read_points(s.at("points"), ship);
  }

  // --- rope and fender types
  {
    JsonView lt = root.at("line_types");
    lt.expect_object();
    for (auto it = lt.value().begin(); it != lt.value().end(); ++it)
      d.line_types[it.key()] = read_line_type(lt.at(it.key()), it.key());
  }
  if (root.has("fender_types")) {
    JsonView ft = root.at("fender_types");
    ft.expect_object();
    for (auto it = ft.value().begin(); it != ft.value().end(); ++it)
      d.fender_types[it.key()] = read_fender_type(ft.at(it.key()), it.key());
  }

  // --- jetty
  {
    JsonView jv = root.at("jetty");
    jv.allow_only({"name", "bottom_level_m", "dolphins", "fenders", "notes"});
    d.jetty.name = jv.string_or("name", "jetty");
    d.jetty.bottom_level_m = jv.number("bottom_level_m", "m relative to datum", -200.0, 0.0);
    JsonView dv = jv.at("dolphins");
    dv.expect_array(1);
    std::set<std::string> ids;
    for (std::size_t i = 0; i < dv.size(); ++i) {
      JsonView e = dv.at(i);
      e.allow_only({"id", "type", "position_m", "hook_level_m", "stiffness_kN_per_m", "notes"});
      Dolphin dol;
      dol.id = e.string("id");
      if (!ids.insert(dol.id).second) e.fail_at("id", "duplicate dolphin id \"" + dol.id + "\"");
      const std::string type = e.string("type");
      if (type != "mooring" && type != "breasting") e.fail_at("type", "expected \"mooring\" or \"breasting\", got \"" + type + "\"");
      dol.breasting = type == "breasting";
      const auto p = e.numbers("position_m", 2, "m", -5000, 5000);
      dol.hook_position_m = Vec3(p[0], p[1], e.number("hook_level_m", "m relative to datum", -50, 50));
      dol.horizontal_stiffness_N_m = units::kN * e.number("stiffness_kN_per_m", "kN/m", 1e-3, 1e9);
      d.jetty.dolphins.push_back(dol);
    }
    if (jv.has("fenders")) {
      JsonView fv = jv.at("fenders");
      fv.expect_array();
      for (std::size_t i = 0; i < fv.size(); ++i) {
        JsonView e = fv.at(i);
        e.allow_only({"id", "dolphin", "type", "units", "face_position_m", "normal", "notes"});
        Fender f;
        f.id = e.string_or("id", "fender " + std::to_string(i + 1));
        const std::string dol = e.string("dolphin");
        f.dolphin_index = d.dolphin_index(dol);
        if (f.dolphin_index < 0) e.fail_at("dolphin", "no dolphin with id \"" + dol + "\"");
        const std::string type = e.string("type");
        if (!d.fender_types.count(type)) e.fail_at("type", "no fender type \"" + type + "\" in /fender_types");
        f.type = d.fender_types.at(type);
        f.units = e.integer_or("units", 1, 1, 8);
        const auto p = e.numbers("face_position_m", 3, "m", -5000, 5000);
        f.face_position_m = Vec3(p[0], p[1], p[2]);
        if (e.has("normal")) {
          const auto n = e.numbers("normal", 2, "-", -1, 1);
          Vec3 nn(n[0], n[1], 0);
          if (nn.norm() < 0.5) e.fail_at("normal", "expected a horizontal unit vector [n1, n2]");
          f.normal = nn.normalized();
        }
        d.jetty.fenders.push_back(f);
      }
    }
  }

  // --- berth placement
  {
    JsonView b = root.at("berth");
    b.allow_only({"midship_X1_m", "centreline_X2_m", "side", "notes"});
    d.berth.midship_X1_m = b.number("midship_X1_m", "m", -5000, 5000);
    d.berth.side = b.string_or("side", "starboard");
    if (d.berth.side != "starboard" && d.berth.side != "port")
      b.fail_at("side", "expected \"starboard\" or \"port\"");
    if (b.has("centreline_X2_m")) {
      d.berth.centreline_X2_m = b.number("centreline_X2_m", "m", -5000, 5000);
    } else {
      if (d.jetty.fenders.empty()) b.fail("missing \"centreline_X2_m\" (no fenders to place the ship against)");
      // Hull side touching the fender faces with no compression.
      double face = d.berth.side == "starboard" ? -kInf : kInf;
      for (const auto& f : d.jetty.fenders)
        face = d.berth.side == "starboard" ? std::max(face, f.face_position_m.y()) : std::min(face, f.face_position_m.y());
      d.berth.centreline_X2_m = face + (d.berth.side == "starboard" ? 0.5 : -0.5) * d.ship.beam_m;
    }
    // Fender normals default to pointing at the ship.
    for (auto& f : d.jetty.fenders)
      if (!root.at("jetty").at("fenders").at(&f - d.jetty.fenders.data()).has("normal"))
        f.normal = d.berth.side == "starboard" ? Vec3::UnitY() : Vec3(-Vec3::UnitY());
    // The jetty lies on the berth side of the ship: earth -X2 of the centreline for "starboard"
    // (ship-frame y to port = earth +X2 at zero yaw), +X2 for "port". A dolphin on the other side
    // means the jetty was not mirrored with the side.
    const double toward_jetty = d.berth.side == "port" ? 1.0 : -1.0;
    for (std::size_t i = 0; i < d.jetty.dolphins.size(); ++i) {
      const double offset = toward_jetty * (d.jetty.dolphins[i].hook_position_m.y() - d.berth.centreline_X2_m);
      if (offset < 0)
        root.at("jetty").at("dolphins").at(i).fail(
            "dolphin \"" + d.jetty.dolphins[i].id + "\" (X2 = " + fmt_number(d.jetty.dolphins[i].hook_position_m.y()) +
            " m) lies on the far side of the ship's centreline (X2 = " + fmt_number(d.berth.centreline_X2_m) +
            " m): with berth.side \"" + d.berth.side + "\" the jetty must lie at " +
            (toward_jetty > 0 ? "larger" : "smaller") + " X2 than the ship; mirror the jetty's X2 and the fairleads' y_m "
            "when changing the side");
    }
  }

  // --- fairleads and lines
  {
    JsonView fl = root.at("fairleads");
    fl.expect_object();
    std::map<std::string, Vec3> fairleads;
    for (auto it = fl.value().begin(); it != fl.value().end(); ++it) {
      JsonView e = fl.at(it.key());
      e.allow_only({"x_from_midship_m", "y_m", "z_above_keel_m", "notes"});
      const double half_loa = 0.5 * d.ship.loa_m;
      Vec3 p(e.number("x_from_midship_m", "m", -1e4, 1e4), e.number("y_m", "m", -1e4, 1e4),
             e.number("z_above_keel_m", "m", -1e4, 1e4));
      if (std::abs(p.x()) > half_loa + 1.0)
        e.fail_at("x_from_midship_m", "fairlead outside the hull: |x| = " + format_option_value(std::abs(p.x())) +
                                          " m exceeds LOA/2 = " + format_option_value(half_loa) + " m");
      if (std::abs(p.y()) > 0.5 * d.ship.beam_m + 0.5)
        e.fail_at("y_m", "fairlead outside the hull: |y| = " + format_option_value(std::abs(p.y())) +
                             " m exceeds B/2 = " + format_option_value(0.5 * d.ship.beam_m) + " m (+0.5 m)");
      if (p.z() < 0 || p.z() > d.ship.depth_m + 5.0)
        e.fail_at("z_above_keel_m", "fairlead outside the hull: z must lie in [0, depth + 5 m] = [0, " +
                                        format_option_value(d.ship.depth_m + 5.0) + "] m above keel");
      fairleads[it.key()] = p;
    }
    JsonView lv = root.at("lines");
    lv.expect_array(1);
    std::set<int> ids;
    for (std::size_t i = 0; i < lv.size(); ++i) {
      JsonView e = lv.at(i);
      e.allow_only({"id", "group", "fairlead", "dolphin", "segments", "pretension_kN", "pretension_t", "notes"});
      MooringLine line;
      line.id = e.integer("id", 1, 1000000);
      if (!ids.insert(line.id).second) e.fail_at("id", "duplicate line id " + std::to_string(line.id));
      line.group = e.string_or("group", "");
      line.fairlead_name = e.string("fairlead");
      if (!fairleads.count(line.fairlead_name)) e.fail_at("fairlead", "no fairlead \"" + line.fairlead_name + "\" in /fairleads");
      line.fairlead_from_keel_midship_m = fairleads[line.fairlead_name];
      {
        // Fairleads are in the ship frame (y to port). The side alongside the jetty is berth.side:
        // a fairlead more than a quarter beam on the far side would run its line through the hull,
        // which a copied starboard-side design with side "port" otherwise reports as an unrelated
        // length error. Mirror y (y -> -y) when moving a design to the other side.
        const double y = line.fairlead_from_keel_midship_m.y();
        const double toward_jetty = d.berth.side == "port" ? 1.0 : -1.0;
        if (toward_jetty * y < -0.25 * d.ship.beam_m)
          e.fail_at("fairlead", "fairlead \"" + line.fairlead_name + "\" is on the " +
                                    (y > 0 ? std::string("port") : std::string("starboard")) + " side (y = " +
                                    fmt_number(y) + " m, y to port) but berth.side is \"" + d.berth.side +
                                    "\" (that side faces the jetty): the line would pass through the hull; "
                                    "mirror the fairleads' y_m for a " + d.berth.side + "-side berth");
      }
      const std::string dol = e.string("dolphin");
      line.dolphin_index = d.dolphin_index(dol);
      if (line.dolphin_index < 0) e.fail_at("dolphin", "no dolphin with id \"" + dol + "\"");
      JsonView sv = e.at("segments");
      sv.expect_array(1);
      int free_count = 0;
      for (std::size_t k = 0; k < sv.size(); ++k) {
        JsonView se = sv.at(k);
        se.allow_only({"type", "length_m"});
        LineSegment seg;
        const std::string type = se.string("type");
        if (!d.line_types.count(type)) se.fail_at("type", "no line type \"" + type + "\" in /line_types");
        seg.type = d.line_types.at(type);
        if (se.has("length_m")) {
          seg.unstretched_length_m = se.number("length_m", "m", 0.1, 2000.0);
        } else {
          seg.length_from_pretension = true;
          ++free_count;
        }
        line.segments.push_back(seg);
      }
      line.pretension_N = optional_force_kN_or_t(e, "pretension", 1.0, 1e8);
      if (free_count > 1) e.fail_at("segments", "at most one segment may omit length_m (its length follows from the pretension)");
      if (free_count == 1 && !line.pretension_N)
        e.fail("a segment without length_m needs a pretension (pretension_kN or pretension_t) to set it");
      if (free_count == 0 && line.pretension_N)
        e.fail("over-determined: all segment lengths are given and a pretension too; omit one segment's length_m");
      d.lines.push_back(std::move(line));
    }
  }

  if (root.has("pretension_reference")) {
    JsonView p = root.at("pretension_reference");
    p.allow_only({"water_level_m", "loading_pct"});
    d.pretension_reference.water_level_m = p.number_or("water_level_m", 0.0, "m relative to datum", -20, 20);
    d.pretension_reference.loading_pct = p.number_or("loading_pct", 50.0, "%", 0, 100);
  }
  if (root.has("added_mass_factors")) {
    JsonView a = root.at("added_mass_factors");
    a.allow_only({"surge", "sway", "heave", "roll", "pitch", "yaw", "note"});
    for (int k = 0; k < 6; ++k) d.added_mass.factors[k] = a.number_or(kModeNames[k], 0.0, "- (fraction of rigid-body inertia)", 0.0, 20.0);
    d.added_mass.note = a.string_or("note", "");
  }
  if (root.has("viscous_damping")) {
    JsonView vd = root.at("viscous_damping");
    vd.allow_only({"surge_kNs_per_m", "sway_kNs_per_m", "heave_kNs_per_m", "roll_kNms_per_rad",
                   "pitch_kNms_per_rad", "yaw_kNms_per_rad"});
    const char* keys[6] = {"surge_kNs_per_m", "sway_kNs_per_m", "heave_kNs_per_m", "roll_kNms_per_rad",
                           "pitch_kNms_per_rad", "yaw_kNms_per_rad"};
    for (int k = 0; k < 6; ++k) d.viscous_damping[k] = units::kN * vd.number_or(keys[k], 0.0, k < 3 ? "kN s/m" : "kN m s/rad", 0.0, 1e12);
  }
  return d;
}

Design load_design(const std::string& path) { return design_from_json(parse_json_file(path), path); }

}  // namespace moorspec
