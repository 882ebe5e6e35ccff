// moorspec hydro rao FILE_STEM: free-floating RAOs [-w^2 (M + A) + i w (B + B_ext) + C + C_ext] xi = X
// with the .frc mass and external damping, per heading, period and mode; compared with the
// file's own .4 when there is one.
#include <cstdio>
#include <iostream>

#include "hydro_cli_common.hpp"
#include "moorspec/hydro/hydro.hpp"
#include "registry.hpp"

namespace moorspec::cli {
namespace {

struct RaoArgs {
  std::shared_ptr<hydro::ReadArgs> read = std::make_shared<hydro::ReadArgs>();
  std::vector<double> headings_deg;
  double min_period_s = 5.0;
  bool json = false;
};

// Amplitude per metre of wave amplitude: m/m for translations, rad/m for rotations.
const char* kAmplitudeUnits[6] = {"m/m", "m/m", "m/m", "rad/m", "rad/m", "rad/m"};

void run(const RaoArgs& a) {
  const HydroDatabase db = wamit::read_database(a.read->stem, hydro::read_options(*a.read));
  if (!db.mass_matrix)
    throw InputError(a.read->stem + ".frc", "", "free-floating RAOs need the mass matrix of a .frc file (IMASS = 1)");
  if (db.excitation.empty()) throw InputError(a.read->stem + ".3", "", "free-floating RAOs need the excitation (.3 or .2)");
  if (!(a.min_period_s >= 0)) throw InputError("<command line>", "--min-period", "expected a period >= 0 [s]");
  std::vector<double> headings = a.headings_deg;
  if (headings.empty())
    for (double b : db.heading_rad) headings.push_back(units::to_deg(b));
  for (double h : headings)
    if (!(std::abs(h) <= 720.0)) throw InputError("<command line>", "--heading", "heading must be in [-720, 720] deg, got " + std::to_string(h).substr(0, 12));

  // Periods ascending in the output (WAMIT order).
  std::vector<std::size_t> order;
  for (std::size_t f = db.frequency_count(); f-- > 0;) order.push_back(f);

  struct Case {
    double heading_deg;
    std::vector<Vec6c> xi;  // in `order`
  };
  std::vector<Case> cases;
  for (double h : headings) {
    Case c{h, {}};
    for (std::size_t f : order) {
      const Vec6c x = db.excitation_at(db.omega_rad_s[f], units::to_rad(h));  // throws if not covered
      c.xi.push_back(free_floating_rao(db, f, x));
    }
    cases.push_back(std::move(c));
  }
  std::optional<RaoComparison> cmp;
  if (!db.reference_rao.empty()) cmp = compare_raos(db, free_floating_raos(db), db.reference_rao, a.min_period_s, 0.01);

  if (a.json) {
    nlohmann::json j;
    j["source"] = db.source;
    j["equation"] = "[-w^2 (M + A) + i w (B + B_ext) + C + C_ext] xi = X, e^{+i w t}, phase relative to the incident "
                    "elevation at the origin (positive = lead)";
    nlohmann::json periods = nlohmann::json::array();
    for (std::size_t f : order) periods.push_back(2 * units::pi / db.omega_rad_s[f]);
    j["periods_s"] = periods;
    nlohmann::json units_j = nlohmann::json::object();
    for (int i = 0; i < 6; ++i) units_j[kModeNames[i]] = kAmplitudeUnits[i];
    j["amplitude_units"] = units_j;
    nlohmann::json hs = nlohmann::json::array();
    for (const Case& c : cases) {
      nlohmann::json modes = nlohmann::json::object();
      for (int i = 0; i < 6; ++i) {
        nlohmann::json amp = nlohmann::json::array(), ph = nlohmann::json::array();
        for (const Vec6c& x : c.xi) {
          amp.push_back(std::abs(x[i]));
          ph.push_back(units::to_deg(std::arg(x[i])));
        }
        modes[kModeNames[i]] = {{"amplitude", amp}, {"phase_deg", ph}};
      }
      hs.push_back({{"heading_deg", c.heading_deg}, {"modes", modes}});
    }
    j["headings"] = hs;
    if (cmp)
      j["comparison_with_wamit_rao"] = {{"min_period_s", a.min_period_s},
                                        {"threshold_fraction_of_case_max", 0.01},
                                        {"components", cmp->component_count},
                                        {"median_relative_error", cmp->median_relative_error},
                                        {"p90_relative_error", cmp->p90_relative_error},
                                        {"p99_relative_error", cmp->p99_relative_error},
                                        {"max_relative_error", cmp->max_relative_error}};
    else
      j["comparison_with_wamit_rao"] = nullptr;
    print_json(j);
    return;
  }
  char buf[256];
  std::cout << "Free-floating RAOs of " << db.source << " (amplitude m/m or rad/m, phase deg, lead on the incident "
            << "elevation at the origin)\n";
  for (const Case& c : cases) {
    std::cout << "\nheading " << c.heading_deg << " deg\n";
    std::snprintf(buf, sizeof buf, "%9s", "period_s");
    std::cout << buf;
    for (int i = 0; i < 6; ++i) {
      std::snprintf(buf, sizeof buf, " %11s %7s", kModeNames[i], "ph");
      std::cout << buf;
    }
    std::cout << "\n";
    for (std::size_t n = 0; n < order.size(); ++n) {
      std::snprintf(buf, sizeof buf, "%9.3f", 2 * units::pi / db.omega_rad_s[order[n]]);
      std::cout << buf;
      for (int i = 0; i < 6; ++i) {
        std::snprintf(buf, sizeof buf, " %11.4e %7.1f", std::abs(c.xi[n][i]), units::to_deg(std::arg(c.xi[n][i])));
        std::cout << buf;
      }
      std::cout << "\n";
    }
  }
  if (cmp) {
    std::snprintf(buf, sizeof buf,
                  "\nvs WAMIT .4 (periods >= %g s, components above 1 %% of each case max): n = %zu, median %.3f %%, "
                  "p90 %.3f %%, p99 %.3f %%, max %.3f %%\n",
                  a.min_period_s, cmp->component_count, 100 * cmp->median_relative_error, 100 * cmp->p90_relative_error,
                  100 * cmp->p99_relative_error, 100 * cmp->max_relative_error);
    std::cout << buf;
  }
}

CommandRegistration reg([](CLI::App& app) {
  CLI::App* hydro_group = subcommand(app, "hydro", "Hydrodynamic databases (WAMIT format): info, RAOs, BEM");
  auto args = std::make_shared<RaoArgs>();
  CLI::App* sub = hydro_group->add_subcommand("rao", "Free-floating RAOs from a WAMIT database (.1 .3 .hst .frc), compared with its .4");
  hydro::add_read_options(sub, args->read);
  sub->add_option("--heading", args->headings_deg, "wave heading(s) [deg], direction waves travel to (0 following, 180 head); default: all stored");
  sub->add_option("--min-period", args->min_period_s, "shortest period [s] in the comparison with the .4 (default 5)");
  sub->add_flag("--json", args->json, "print one JSON object (SI units)");
  sub->callback([args] { run(*args); });
});

}  // namespace
}  // namespace moorspec::cli
