// moorspec rao DESIGN --hydro STEM: moored transfer functions (CoG motions, manifold, line
// tensions) per heading at the database frequencies, Z(w) xi = X with the mooring stiffness of the
// static equilibrium (docs/response.md).
#include <iostream>
#include "source_dir.hpp"

#include "common.hpp"
#include "moorspec/response/response.hpp"
#include "registry.hpp"

namespace moorspec::cli {
namespace {

using namespace moorspec::response;

struct RaoArgs {
  std::string design, hydro, hydrostatics = "design";
  double water_level_m = 0.0, loading_pct = 50.0;
  std::vector<double> headings_deg;
  bool json = false;
};

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<RaoArgs>();
  CLI::App* sub = app.add_subcommand("rao", "Moored transfer functions (motions, manifold, line tensions) per heading");
  sub->add_option("design", a->design, "berth design file (JSON)")->required();
  sub->add_option("--hydro", a->hydro, "hydro database stem or directory (default: hydro/ in the repository)");
  sub->add_option("--water-level", a->water_level_m, "water level relative to chart datum [m]");
  sub->add_option("--loading", a->loading_pct, "loading condition [%]");
  sub->add_option("--heading", a->headings_deg, "wave direction(s) relative to the ship [deg] (default: the database's)");
  sub->add_option("--hydrostatics", a->hydrostatics, "design | database");
  sub->add_flag("--json", a->json, "print one JSON object");
  sub->callback([a] {
    if (a->hydrostatics != "design" && a->hydrostatics != "database")
      throw InputError("<command line>", "--hydrostatics", "expected design or database");
    Design design = load_design(a->design);
    set_lengths_from_pretension(design);
    const LoadingCondition loading = design.ship.at_loading(a->loading_pct);
    const double depth = a->water_level_m - design.jetty.bottom_level_m;
    const DatabaseChoice choice =
        choose_database(a->hydro.empty() ? std::string(moorspec::configured_source_dir()) + "/hydro" : a->hydro, loading.draft_m, depth);
    BerthCondition c;
    c.water_level_m = a->water_level_m;
    c.loading_pct = a->loading_pct;
    const Equilibrium eq = solve_equilibrium(MooringModel(design, c));
    SystemOptions so;
    so.hydrostatics = a->hydrostatics == "database" ? HydrostaticsSource::database : HydrostaticsSource::design;
    const MotionSystem sys = make_motion_system(design, eq, choice.database, so);
    const std::vector<Quantity> qs = standard_quantities(design, eq, {manifold_point(design, eq.loading)});
    const Eigen::VectorXd omega = Eigen::Map<const Eigen::VectorXd>(choice.database.omega_rad_s.data(),
                                                                   static_cast<Eigen::Index>(choice.database.frequency_count()));
    const TransferTable t = compute_transfer(choice.database, sys, omega, quantity_rows(qs));
    std::vector<double> headings = a->headings_deg;
    if (headings.empty())
      for (double b : t.heading_rad) headings.push_back(units::to_deg(b));
    for (double h : headings)
      if (!(std::abs(h) <= 720.0)) throw InputError("<command line>", "--heading", "heading must be in [-720, 720] deg, got " + std::to_string(h).substr(0, 12));
    const NaturalModes modes = natural_modes(choice.database, sys);

    nlohmann::json out;
    out["design"] = a->design;
    out["hydro"] = choice.description;
    out["equation"] = "[-w^2 (M + A) + i w (B + B_visc) + C + K_mooring] xi = X about the CoG, e^{+i w t}; phases "
                      "relative to the incident elevation at the database origin (positive = lead)";
    out["units"] = "amplitude per metre of wave amplitude: m/m, deg/m (rotations), kN/m (lines, fenders)";
    out["omega_rad_s"] = vector_json(omega);
    nlohmann::json per;
    for (int i = 0; i < 6; ++i) per[kModeNames[i]] = modes.period_s[i];
    out["natural_periods_s"] = per;
    nlohmann::json cases = nlohmann::json::array();
    const std::size_t nh = t.heading_count();
    for (double h : headings) {
      const FrequencyBracket hb = t.heading_bracket(units::to_rad(h));
      nlohmann::json cj;
      cj["direction_deg"] = h;
      for (std::size_t q = 0; q < qs.size(); ++q) {
        const double scale = qs[q].unit == "rad" ? 1.0 / units::deg : (qs[q].unit == "N" ? 1.0 / units::kN : 1.0);
        nlohmann::json amp = nlohmann::json::array(), ph = nlohmann::json::array();
        for (Eigen::Index f = 0; f < omega.size(); ++f) {
          const Complex v = (1 - hb.weight_upper) * t.output(static_cast<Eigen::Index>(q), f * nh + hb.lower) +
                            hb.weight_upper * t.output(static_cast<Eigen::Index>(q), f * nh + hb.upper);
          amp.push_back(std::abs(v) * scale);
          ph.push_back(units::to_deg(std::arg(v)));
        }
        cj[qs[q].name] = {{"amplitude", amp}, {"phase_deg", ph}};
      }
      cases.push_back(cj);
    }
    out["headings"] = cases;
    std::vector<std::string> warnings = choice.warnings;
    for (const auto& w : sys.warnings) warnings.push_back(w);
    out["warnings"] = warnings;
    if (a->json) {
      print_json(out);
      return;
    }
    for (const auto& cj : cases) {
      std::cout << "direction " << fixed(cj["direction_deg"].get<double>(), 1) << " deg\n   period_s   surge m/m  sway m/m  heave m/m  roll deg/m pitch deg/m yaw deg/m\n";
      for (Eigen::Index f = omega.size(); f-- > 0;) {
        std::cout << std::setw(10) << fixed(2 * units::pi / omega[f], 2);
        for (int i = 0; i < 6; ++i) std::cout << std::setw(11) << fixed(cj[kModeNames[i]]["amplitude"][f].get<double>(), 4);
        std::cout << "\n";
      }
    }
    for (const auto& w : warnings) std::cout << " warning: " << w << "\n";
  });
});

}  // namespace
}  // namespace moorspec::cli
