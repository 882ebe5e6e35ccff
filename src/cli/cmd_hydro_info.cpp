// moorspec hydro info FILE_STEM: summary of a WAMIT hydrodynamic database (grid, limits, mass,
// hydrostatics, plausibility warnings, uncoupled natural periods with an optional extra
// diagonal stiffness, e.g. a mooring estimate).
#include <cstdio>
#include <iostream>

#include "hydro_cli_common.hpp"
#include "moorspec/hydro.hpp"
#include "registry.hpp"

namespace moorspec::cli {
namespace {

struct InfoArgs {
  std::shared_ptr<hydro::ReadArgs> read = std::make_shared<hydro::ReadArgs>();
  std::string stiffness_diag;
  bool json = false;
};

std::string g6(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

void run(const InfoArgs& a) {
  const HydroDatabase db = wamit::read_database(a.read->stem, hydro::read_options(*a.read));
  FreeFloatingOptions ff;
  if (!a.stiffness_diag.empty()) ff.additional_stiffness = hydro::parse_diagonal(a.stiffness_diag, "--stiffness-diag");
  const auto warnings = check_database(db);
  const auto periods = natural_periods(db, ff);
  const double two_pi = 2 * units::pi;
  std::vector<double> heading_deg;
  for (double b : db.heading_rad) heading_deg.push_back(units::to_deg(b));

  if (a.json) {
    nlohmann::json j;
    j["source"] = db.source;
    j["rho_kg_m3"] = db.rho_kg_m3;
    j["g_m_s2"] = db.g_m_s2;
    j["ulen_m"] = db.ulen_m;
    j["water_depth_m"] = std::isnan(db.water_depth_m) ? nlohmann::json(nullptr)
                         : std::isinf(db.water_depth_m) ? nlohmann::json("infinite")
                                                        : nlohmann::json(db.water_depth_m);
    j["frequency_count"] = db.frequency_count();
    j["omega_min_rad_s"] = db.omega_rad_s.front();
    j["omega_max_rad_s"] = db.omega_rad_s.back();
    j["period_min_s"] = two_pi / db.omega_rad_s.back();
    j["period_max_s"] = two_pi / db.omega_rad_s.front();
    j["headings_deg"] = heading_deg;
    j["headings_cover_circle"] = db.headings_cover_circle();
    j["port_starboard_symmetric"] = db.port_starboard_symmetric;
    j["has_zero_frequency_limit"] = db.added_mass_zero_frequency.has_value();
    j["has_infinite_frequency_limit"] = db.added_mass_infinite_frequency.has_value();
    j["zero_frequency_is_true_limit"] = db.zero_frequency_is_true_limit;
    j["files"] = {{"excitation", !db.excitation.empty()},          {"haskind", !db.excitation_haskind.empty()},
                  {"reference_rao", !db.reference_rao.empty()},    {"drift_momentum", !db.mean_drift_momentum.empty()},
                  {"drift_pressure", !db.mean_drift_pressure.empty()}, {"hydrostatics", db.has_hydrostatics},
                  {"mass", db.mass_matrix.has_value()}};
    j["mass_kg"] = db.mass_matrix ? nlohmann::json((*db.mass_matrix)(0, 0)) : nlohmann::json(nullptr);
    if (db.centre_of_gravity_m)
      j["centre_of_gravity_m"] = {db.centre_of_gravity_m->x(), db.centre_of_gravity_m->y(), db.centre_of_gravity_m->z()};
    nlohmann::json c = nlohmann::json::array();
    for (int r = 0; r < 6; ++r) {
      nlohmann::json row = nlohmann::json::array();
      for (int k = 0; k < 6; ++k) row.push_back(db.hydrostatic_stiffness(r, k));
      c.push_back(row);
    }
    j["hydrostatic_stiffness"] = c;
    j["stiffness_units"] = "SI: N/m, N, N m/rad; modes surge, sway, heave, roll, pitch, yaw";
    nlohmann::json np = nlohmann::json::object();
    for (int i = 0; i < 6; ++i)
      np[kModeNames[i]] = {{"period_s", hydro::number_or_null(periods[i].period_s)}, {"note", periods[i].note}};
    j["natural_periods"] = np;
    j["notes"] = db.notes;
    j["warnings"] = warnings;
    print_json(j);
    return;
  }
  std::cout << "Hydrodynamic database " << db.source << "\n";
  std::cout << "  rho " << g6(db.rho_kg_m3) << " kg/m^3, g " << g6(db.g_m_s2) << " m/s^2, ULEN " << g6(db.ulen_m)
            << " m, water depth "
            << (std::isnan(db.water_depth_m) ? std::string("unknown")
                : std::isinf(db.water_depth_m) ? std::string("infinite")
                                               : g6(db.water_depth_m) + " m")
            << "\n";
  std::cout << "  " << db.frequency_count() << " frequencies " << g6(db.omega_rad_s.front()) << " .. "
            << g6(db.omega_rad_s.back()) << " rad/s (periods " << g6(two_pi / db.omega_rad_s.back()) << " .. "
            << g6(two_pi / db.omega_rad_s.front()) << " s); limits: A(0) "
            << (db.added_mass_zero_frequency ? "yes" : "no") << ", A(inf) "
            << (db.added_mass_infinite_frequency ? "yes" : "no") << "\n";
  std::cout << "  " << db.heading_count() << " headings [deg]:";
  for (double h : heading_deg) std::cout << " " << g6(h);
  std::cout << (db.headings_cover_circle() ? " (full circle)" : "")
            << (db.port_starboard_symmetric ? "; port/starboard symmetric" : "") << "\n";
  if (db.mass_matrix) std::cout << "  mass " << g6((*db.mass_matrix)(0, 0)) << " kg";
  else std::cout << "  mass unknown (no .frc mass matrix)";
  if (db.centre_of_gravity_m)
    std::cout << ", CoG (" << g6(db.centre_of_gravity_m->x()) << ", " << g6(db.centre_of_gravity_m->y()) << ", "
              << g6(db.centre_of_gravity_m->z()) << ") m";
  std::cout << "\n  hydrostatics: C33 " << g6(db.hydrostatic_stiffness(2, 2)) << " N/m, C44 "
            << g6(db.hydrostatic_stiffness(3, 3)) << " N m/rad, C55 " << g6(db.hydrostatic_stiffness(4, 4))
            << " N m/rad, C35 " << g6(db.hydrostatic_stiffness(2, 4)) << " N\n";
  std::cout << "  natural periods [s]:";
  for (int i = 0; i < 6; ++i)
    std::cout << " " << kModeNames[i] << " " << (std::isfinite(periods[i].period_s) ? g6(periods[i].period_s) : "-");
  std::cout << "\n";
  for (int i = 0; i < 6; ++i)
    if (!periods[i].note.empty()) std::cout << "    " << kModeNames[i] << ": " << periods[i].note << "\n";
  for (const auto& n : db.notes) std::cout << "  note: " << n << "\n";
  for (const auto& w : warnings) std::cout << "  warning: " << w << "\n";
}

CommandRegistration reg([](CLI::App& app) {
  CLI::App* hydro_group = subcommand(app, "hydro", "Hydrodynamic databases (WAMIT format): info, RAOs, BEM");
  auto args = std::make_shared<InfoArgs>();
  CLI::App* sub = hydro_group->add_subcommand("info", "Summarise a WAMIT database: grid, mass, hydrostatics, checks, natural periods");
  hydro::add_read_options(sub, args->read);
  sub->add_option("--stiffness-diag", args->stiffness_diag,
                  "extra diagonal stiffness k11,..,k66 added to C for the natural periods [N/m, N m/rad]");
  sub->add_flag("--json", args->json, "print one JSON object (SI units)");
  sub->callback([args] { run(*args); });
});

}  // namespace
}  // namespace moorspec::cli
