// moorspec hydro info FILE_STEM: summary of a WAMIT hydrodynamic database (grid, limits, mass,
// hydrostatics, plausibility warnings, uncoupled natural periods with an optional extra
// diagonal stiffness, e.g. a mooring estimate).
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "hydro_cli_common.hpp"
#include "moorspec/hydro/hydro.hpp"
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

nlohmann::json matrix_json(const Mat6& m) {
  nlohmann::json c = nlohmann::json::array();
  for (int r = 0; r < 6; ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int k = 0; k < 6; ++k) row.push_back(m(r, k));
    c.push_back(row);
  }
  return c;
}

// Summary of a QTF (null when absent) with, for the difference QTF, the diagonal check.
nlohmann::json qtf_json(const HydroDatabase& db, const QuadraticTransferFunction& q) {
  if (q.empty()) return nullptr;
  nlohmann::json j;
  j["source"] = q.source;
  j["frequency_count"] = q.frequency_count();
  j["omega_min_rad_s"] = q.omega_rad_s.front();
  j["omega_max_rad_s"] = q.omega_rad_s.back();
  nlohmann::json pairs = nlohmann::json::array();
  for (const auto& p : q.heading_pairs)
    pairs.push_back({units::to_deg(q.heading_rad[p[0]]), units::to_deg(q.heading_rad[p[1]])});
  j["heading_pairs_deg"] = pairs;
  std::vector<int> modes;
  for (int i = 0; i < 6; ++i)
    if (q.mode_present[i]) modes.push_back(i + 1);
  j["modes"] = modes;
  std::size_t stored = 0;
  for (bool b : q.stored) stored += b ? 1 : 0;
  j["stored_fraction"] = q.stored.empty() ? 1.0 : static_cast<double>(stored) / static_cast<double>(q.stored.size());
  j["units"] = "N/m^2 (forces), N m/m^2 (moments) per unit wave amplitude product";
  if (q.kind == QtfKind::difference) {
    nlohmann::json checks = nlohmann::json::array();
    for (const auto& c : check_qtf_diagonal(db))
      checks.push_back({{"drift_table", c.table.empty() ? nlohmann::json(nullptr) : nlohmann::json(c.table)},
                        {"compared", c.compared},
                        {"max_relative_difference", c.max_relative_difference},
                        {"max_relative_imaginary", c.max_relative_imaginary}});
    j["diagonal_check"] = checks;
    // Surge mean drift coefficient T11(w, w) at beta1 = beta2 = first equal-heading pair.
    for (std::size_t k = 0; k < q.heading_rad.size(); ++k) {
      const int p = q.equal_heading_pair(k);
      if (p < 0) continue;
      std::vector<double> diag;
      for (std::size_t i = 0; i < q.frequency_count(); ++i)
        diag.push_back(q.values[q.flat_index(static_cast<std::size_t>(p), i, i)][0].real());
      j["surge_diagonal_heading_deg"] = units::to_deg(q.heading_rad[k]);
      j["surge_diagonal_N_m2"] = diag;
      break;
    }
  }
  return j;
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
                  {"mass", db.mass_matrix.has_value()},
                  {"drift_control_surface", !db.mean_drift_control_surface.empty()},
                  {"qtf_difference", !db.qtf_difference.empty()},
                  {"qtf_sum", !db.qtf_sum.empty()},
                  {"frc", std::filesystem::is_regular_file(a.read->stem + ".frc")},
                  {"mmx", std::filesystem::is_regular_file(a.read->stem + ".mmx")}};
    j["mass_matrix"] = db.mass_matrix ? matrix_json(*db.mass_matrix) : nlohmann::json(nullptr);
    j["external_damping"] = db.external_damping ? matrix_json(*db.external_damping) : nlohmann::json(nullptr);
    j["external_stiffness"] = db.external_stiffness ? matrix_json(*db.external_stiffness) : nlohmann::json(nullptr);
    j["matrix_units"] = "SI: kg, kg m, kg m^2 (mass); N s/m, N s, N m s/rad (damping); N/m, N, N m/rad (stiffness)";
    j["displaced_volume_m3"] = db.displaced_volume_m3 ? nlohmann::json(*db.displaced_volume_m3) : nlohmann::json(nullptr);
    j["qtf_difference"] = qtf_json(db, db.qtf_difference);
    j["qtf_sum"] = qtf_json(db, db.qtf_sum);
    j["mass_kg"] = db.mass_matrix ? nlohmann::json((*db.mass_matrix)(0, 0)) : nlohmann::json(nullptr);
    if (db.centre_of_gravity_m)
      j["centre_of_gravity_m"] = {db.centre_of_gravity_m->x(), db.centre_of_gravity_m->y(), db.centre_of_gravity_m->z()};
    j["hydrostatic_stiffness"] = matrix_json(db.hydrostatic_stiffness);
    j["stiffness_units"] = "SI: N/m, N, N m/rad; modes surge, sway, heave, roll, pitch, yaw";
    nlohmann::json np = nlohmann::json::object();
    for (int i = 0; i < 6; ++i)
      np[kModeNames[i]] = {{"period_s", hydro::number_or_null(periods[i].period_s)}, {"note", periods[i].note}};
    j["natural_periods"] = np;
    j["notes"] = db.notes;
    j["warnings"] = messages(warnings);
    j["diagnostics"] = diagnostics_json(warnings);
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
  if (db.external_damping) {
    // Every diagonal term with its unit (translations N s/m, rotations N m s/rad).
    static const char* const names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
    std::cout << "  external damping diagonal:";
    for (int i = 0; i < 6; ++i)
      std::cout << (i ? ", " : " ") << names[i] << " " << g6((*db.external_damping)(i, i)) << (i < 3 ? " N s/m" : " N m s/rad");
    std::cout << "\n";
  }
  {
    std::vector<std::string> drift;
    if (!db.mean_drift_control_surface.empty()) drift.push_back(".7 control surface");
    if (!db.mean_drift_momentum.empty()) drift.push_back(".8 momentum");
    if (!db.mean_drift_pressure.empty()) drift.push_back(".9 pressure");
    std::cout << "  mean drift: ";
    if (drift.empty()) std::cout << "none";
    for (std::size_t k = 0; k < drift.size(); ++k) std::cout << (k ? ", " : "") << drift[k];
    std::cout << "\n";
  }
  for (const QuadraticTransferFunction* q : {&db.qtf_difference, &db.qtf_sum}) {
    if (q->empty()) continue;
    std::cout << "  " << (q->kind == QtfKind::difference ? "difference" : "sum") << " QTF: " << q->frequency_count()
              << " frequencies " << g6(q->omega_rad_s.front()) << " .. " << g6(q->omega_rad_s.back()) << " rad/s, "
              << q->heading_pairs.size() << " heading pair(s)\n";
  }
  for (const auto& c : check_qtf_diagonal(db)) {
    std::cout << "  QTF diagonal vs " << (c.table.empty() ? std::string("(no drift table)") : c.table)
              << ": max rel. difference / |Im| per mode";
    for (int i = 0; i < 6; ++i)
      std::cout << " " << (i + 1) << ":" << g6(c.max_relative_difference[i]) << "/" << g6(c.max_relative_imaginary[i]);
    std::cout << "\n";
  }
  std::cout << "  natural periods [s]:";
  for (int i = 0; i < 6; ++i)
    std::cout << " " << kModeNames[i] << " " << (std::isfinite(periods[i].period_s) ? g6(periods[i].period_s) : "-");
  std::cout << "\n";
  for (int i = 0; i < 6; ++i)
    if (!periods[i].note.empty()) std::cout << "    " << kModeNames[i] << ": " << periods[i].note << "\n";
  for (const auto& n : db.notes) std::cout << "  note: " << n << "\n";
  for (const auto& w : warnings) std::cout << "  warning: " << w.message << "\n";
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
