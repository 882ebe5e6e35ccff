// moorspec hydro build DESIGN --hull HULL.json: the databases one berth needs (its loading range x
// its tide range), mass models and roll damping taken from the design, recommended periods and
// mesh for the ship, into one directory that `static` and `response` choose from
// (bem/berth_database.hpp).
#include <filesystem>
#include <iostream>
#include <memory>

#include "common.hpp"
#include "moorspec/bem/berth_database.hpp"
#include "hydro_set_cli.hpp"
#include "moorspec/bem/mesh_checks.hpp"
#include "registry.hpp"

namespace moorspec::cli {
namespace {

struct BuildArgs {
  std::string design, hull, out_dir, loadings = "0,100", levels;
  double depth_step_m = 1.5, shortest_period_s = 0.0;
  int panels_length = 60, panels_girth = 20;
  bool no_lid = false;
  hydro::DatabaseSetFlags set;
};

void run(const BuildArgs& a) {
  const Design design = load_design(a.design);
  bem::BerthDatabaseRequest req;
  req.hull_file = a.hull;
  req.loadings_pct = parse_number_list(a.loadings, "--loadings");
  if (!a.levels.empty()) req.water_levels_m = parse_number_list(a.levels, "--levels");
  req.max_depth_step_m = a.depth_step_m;
  req.panels_length = a.panels_length;
  req.panels_girth = a.panels_girth;
  req.irregular_frequency_lid = !a.no_lid;
  if (a.shortest_period_s != 0.0) req.shortest_period_s = a.shortest_period_s;
  if (std::string why; !req.is_valid(&why)) {
    // Map the request's field to the option that sets it.
    std::string option = "--hull";
    for (const auto& [field, opt] : {std::pair{"loadings_pct", "--loadings"}, {"water_levels_m", "--levels"},
                                     {"max_depth_step_m", "--depth-step"}, {"panels_length", "--panels-length"},
                                     {"panels_girth", "--panels-girth"}, {"shortest_period_s", "--shortest-period"}})
      if (why.find(field) != std::string::npos) option = opt;
    throw InputError("<command line>", option, why);
  }
  // The largest panel of the deepest-draft mesh sets the shortest usable period.
  double deepest = 0.0;
  for (double l : req.loadings_pct) deepest = std::max(deepest, design.ship.at_loading(l).draft_m);
  const bem::Mesh mesh = bem::hull_mesh_from_file(a.hull, deepest, a.panels_length, a.panels_girth);
  const double panel_m = bem::check_mesh(mesh).largest_panel_size_m;
  const bem::DefaultDatabaseSpec spec = bem::berth_database_spec(design, req, panel_m);
  const std::string out_dir =
      a.out_dir.empty() ? (std::filesystem::path(a.design).parent_path() / "hydro").string() : a.out_dir;

  if (a.set.list) {
    nlohmann::json dbs = nlohmann::json::array();
    for (const auto& c : spec.conditions)
      for (double h : spec.water_depths_m)
        dbs.push_back({{"stem", spec.stem(c, h)}, {"draft_m", c.draft_m}, {"water_depth_m", h}, {"condition", c.description}});
    const nlohmann::json j = {{"out_dir", out_dir}, {"databases", dbs}, {"periods_s", spec.periods_s},
                              {"headings_deg", spec.headings_deg}, {"panels_length", spec.panels_length},
                              {"panels_girth", spec.panels_girth}, {"largest_panel_m", panel_m},
                              {"irregular_frequency_lid", spec.irregular_frequency_lid},
                              {"roll_damping_Nms_rad", spec.roll_damping_Nms_rad}};
    if (a.set.json) {
      print_json(j);
      return;
    }
    std::cout << "databases for " << design.name << " into " << out_dir << " (mesh " << spec.panels_length << " x "
              << spec.panels_girth << ", largest panel " << fixed(panel_m, 2) << " m; " << spec.periods_s.size()
              << " periods " << fixed(spec.periods_s.front(), 1) << "-" << fixed(spec.periods_s.back(), 0) << " s; "
              << spec.headings_deg.size() << " headings; lid " << (spec.irregular_frequency_lid ? "on" : "off")
              << "; roll damping " << fixed(spec.roll_damping_Nms_rad / 1e3, 0) << " kN m s/rad from the design)\n";
    for (const auto& d : dbs)
      std::cout << "  " << d["stem"].get<std::string>() << ": T " << fixed(d["draft_m"].get<double>(), 2) << " m, h "
                << fixed(d["water_depth_m"].get<double>(), 1) << " m\n";
    return;
  }
  hydro::build_and_print(spec, out_dir, a.set, "", "moorspec hydro build " + a.design);
}

CommandRegistration reg([](CLI::App& app) {
  CLI::App* hydro_group = subcommand(app, "hydro", "Hydrodynamic databases (WAMIT format): info, RAOs, BEM");
  auto a = std::make_shared<BuildArgs>();
  CLI::App* sub = hydro_group->add_subcommand(
      "build", "Build the databases a berth needs (loading range x tide range) for any design, into one directory");
  sub->add_option("design", a->design, "design file (JSON)")->required();
  sub->add_option("--hull", a->hull, "hull JSON for the parametric generator (docs/hull-and-mesh.md)")->required();
  sub->add_option("--loadings", a->loadings, "loading conditions [%] (0 ballast, 100 laden), comma separated; default 0,100");
  sub->add_option("--levels", a->levels,
                  "water levels above datum spanning the tide [m], comma separated; default: the design's pretension "
                  "reference level");
  sub->add_option("--depth-step", a->depth_step_m, "largest spacing of the stored depths [m] (default 1.5)");
  sub->add_option("--panels-length", a->panels_length, "panels along the Lpp (default 60)");
  sub->add_option("--panels-girth", a->panels_girth, "panels around the half girth (default 20)");
  sub->add_option("--shortest-period", a->shortest_period_s,
                  "shortest period [s] (default: 6 panels per wavelength at the shallowest depth)");
  sub->add_flag("--no-lid", a->no_lid, "no irregular-frequency lid (2-3x faster; periods near the hull's interior "
                                       "eigenfrequencies then unusable)");
  sub->add_option("--out-dir", a->out_dir, "output directory (default: hydro/ beside the design file)");
  hydro::add_database_set_flags(sub, a->set);
  sub->callback([a] { run(*a); });
});

}  // namespace
}  // namespace moorspec::cli
