// moorspec static DESIGN: non-linear equilibrium, line and fender forces, stiffness, natural periods.
#include <iostream>

#include "source_dir.hpp"
#include "common.hpp"
#include "moorspec/response/response.hpp"
#include "moorspec/mooring/statics.hpp"
#include "registry.hpp"

namespace moorspec::cli {
namespace {

struct StaticArgs {
  std::string design;
  double water_level_m = 0.0;
  double loading_pct = 50.0;
  std::string force;
  std::string hydro;
  bool json = false;
};

nlohmann::json equilibrium_json(const Design& design, const Equilibrium& eq, const Vec6& periods,
                                const std::string& added_mass_source) {
  nlohmann::json out;
  out["design"] = design.file;
  out["water_level_m"] = eq.condition.water_level_m;
  out["loading_pct"] = eq.condition.loading_pct;
  out["draft_m"] = eq.loading.draft_m;
  out["displacement_t"] = eq.loading.displacement_kg / 1000.0;
  nlohmann::json e;
  const char* keys[6] = {"surge_m", "sway_m", "heave_m", "roll_deg", "pitch_deg", "yaw_deg"};
  for (int k = 0; k < 6; ++k) e[keys[k]] = k < 3 ? eq.displacement[k] : units::to_deg(eq.displacement[k]);
  out["equilibrium"] = e;
  out["iterations"] = eq.iterations;
  nlohmann::json lines = nlohmann::json::array();
  for (const auto& s : eq.lines) {
    lines.push_back({{"id", s.id}, {"group", s.group}, {"tension_kN", s.tension_N / units::kN},
                     {"tension_t", units::N_to_tonnef(s.tension_N)}, {"utilisation_pct_mbl", s.utilisation_pct_mbl},
                     {"horizontal_angle_deg", s.horizontal_angle_deg}, {"vertical_angle_deg", s.vertical_angle_deg},
                     {"length_m", s.distance_m}, {"unstretched_length_m", s.unstretched_length_m},
                     {"axial_stiffness_kN_per_m", s.axial_stiffness_N_m / units::kN}, {"slack", s.slack}});
  }
  out["lines"] = lines;
  nlohmann::json fenders = nlohmann::json::array();
  for (const auto& f : eq.fenders)
    fenders.push_back({{"id", f.id}, {"force_kN", f.force_N / units::kN}, {"force_t", units::N_to_tonnef(f.force_N)},
                       {"deflection_m", f.deflection_m}, {"in_contact", f.in_contact},
                       {"stiffness_kN_per_m", f.stiffness_N_m / units::kN},
                       {"friction_capacity_kN", f.friction_capacity_N / units::kN},
                       {"utilisation_pct_rated", f.utilisation_pct_rated}});
  out["fenders"] = fenders;
  out["mooring_stiffness"] = matrix_json(eq.mooring_stiffness);
  out["mooring_stiffness_b4"] = matrix_json(eq.mooring_stiffness_b4);
  out["hydrostatic_stiffness"] = matrix_json(eq.hydrostatic_stiffness);
  out["stiffness_units"] = "SI: N/m, N/rad (= N m/m), N m/rad; rows/cols surge, sway, heave, roll, pitch, yaw about the CoG";
  nlohmann::json per = nlohmann::json::array();
  for (int k = 0; k < 6; ++k) per.push_back(std::isfinite(periods[k]) ? nlohmann::json(periods[k]) : nlohmann::json(nullptr));
  out["natural_periods_s"] = per;
  out["natural_periods_added_mass"] = added_mass_source;
  out["warnings"] = eq.warnings;
  return out;
}

void print_table(const Equilibrium& eq, const Vec6& periods) {
  std::cout << "Equilibrium at water level " << fixed(eq.condition.water_level_m, 2) << " m, loading "
            << fixed(eq.condition.loading_pct, 0) << " % (draft " << fixed(eq.loading.draft_m, 2) << " m)\n";
  std::cout << "  surge " << fixed(eq.displacement[0], 3) << " m  sway " << fixed(eq.displacement[1], 3) << " m  heave "
            << fixed(eq.displacement[2], 3) << " m  roll " << fixed(units::to_deg(eq.displacement[3]), 3) << " deg  pitch "
            << fixed(units::to_deg(eq.displacement[4]), 3) << " deg  yaw " << fixed(units::to_deg(eq.displacement[5]), 3)
            << " deg\n\n";
  std::cout << " line  group         tension_t  tension_kN  %MBL   horiz_deg  vert_deg  k_kN/m\n";
  for (const auto& s : eq.lines)
    std::cout << std::setw(5) << s.id << "  " << std::left << std::setw(12) << s.group << std::right << std::setw(10)
              << fixed(units::N_to_tonnef(s.tension_N), 2) << std::setw(12) << fixed(s.tension_N / units::kN, 1)
              << std::setw(7) << fixed(s.utilisation_pct_mbl, 1) << std::setw(11) << fixed(s.horizontal_angle_deg, 1)
              << std::setw(10) << fixed(s.vertical_angle_deg, 1) << std::setw(9) << fixed(s.axial_stiffness_N_m / units::kN, 0)
              << (s.slack ? "  SLACK" : "") << "\n";
  std::cout << "\n fender  force_t  deflection_m  contact\n";
  for (const auto& f : eq.fenders)
    std::cout << std::setw(7) << f.id << std::setw(9) << fixed(units::N_to_tonnef(f.force_N), 2) << std::setw(14)
              << fixed(f.deflection_m, 4) << "  " << (f.in_contact ? "yes" : "NO") << "\n";
  std::cout << "\n natural periods [s]:";
  for (int k = 0; k < 6; ++k) std::cout << " " << kModeNames[k] << " " << fixed(periods[k], 1);
  std::cout << "\n k66 = " << fixed(eq.mooring_stiffness(5, 5) / 1e9, 1) << " GN m/rad (B.4: "
            << fixed(eq.mooring_stiffness_b4(5, 5) / 1e9, 1) << ")\n";
  for (const auto& w : eq.warnings) std::cout << " warning: " << w << "\n";
}

CommandRegistration reg([](CLI::App& app) {
  auto args = std::make_shared<StaticArgs>();
  CLI::App* sub = app.add_subcommand("static", "Static equilibrium, line/fender forces, 6x6 stiffness, natural periods");
  sub->add_option("design", args->design, "berth design file (JSON)")->required();
  sub->add_option("--water-level", args->water_level_m, "water level relative to chart datum [m]");
  sub->add_option("--loading", args->loading_pct, "loading condition [%]: 0 ballast .. 100 laden");
  sub->add_option("--external-force", args->force, "constant external load Fx,Fy,Fz,Mx,My,Mz [N, N m] (earth axes, about the CoG)");
  sub->add_option("--hydro", args->hydro,
                  "hydro database stem or directory for the natural periods' added mass (default: hydro/ in the "
                  "repository when it holds databases, else the design's added-mass estimate)");
  sub->add_flag("--json", args->json, "print one JSON object (SI units)");
  sub->callback([args] {
    Design design = load_design(args->design);
    const PretensionResult pre = set_lengths_from_pretension(design);
    BerthCondition c;
    c.water_level_m = args->water_level_m;
    c.loading_pct = args->loading_pct;
    if (!args->force.empty()) {
      const auto f = parse_number_list(args->force, "--external-force");
      if (f.size() != 6) throw InputError("<command line>", "--external-force", "expected 6 numbers [N, N m]");
      for (int k = 0; k < 6; ++k) c.external_force[k] = f[k];
    }
    const MooringModel model(design, c);
    Equilibrium eq = solve_equilibrium(model);
    for (const auto& w : pre.warnings) eq.warnings.push_back(w);
    std::vector<std::string> notes;
    Vec6 periods = natural_periods_s(eq.mass + eq.added_mass_estimate, eq.mooring_stiffness + eq.hydrostatic_stiffness, &notes);
    std::string added_mass_source = "design estimate (added_mass_factors)";
    // Natural periods with a hydrodynamic database's A(w) at the CoG when one is given or the
    // repository's default database exists; a missing default is not an error (estimate kept).
    const std::string default_hydro = std::string(moorspec::configured_source_dir()) + "/hydro";
    const std::string hydro = args->hydro.empty() ? default_hydro : args->hydro;
    try {
      const double depth = c.water_level_m - design.jetty.bottom_level_m;
      const response::DatabaseChoice choice = response::choose_database(hydro, eq.loading.draft_m, depth);
      const response::MotionSystem system = response::make_motion_system(design, eq, choice.database);
      const response::NaturalModes modes = response::natural_modes(choice.database, system);
      periods = modes.period_s;
      notes = modes.notes;
      added_mass_source = "hydro database: " + choice.description;
      for (const auto& w : choice.warnings) eq.warnings.push_back(w);
    } catch (const InputError& e) {
      if (!args->hydro.empty()) throw;
      eq.warnings.push_back("no default hydro database usable (" + std::string(e.what()) +
                            "): natural periods use the design's added-mass estimate");
    }
    for (const auto& n : notes) eq.warnings.push_back(n);
    if (args->json) print_json(equilibrium_json(design, eq, periods, added_mass_source));
    else print_table(eq, periods);
  });
});

}  // namespace
}  // namespace moorspec::cli
