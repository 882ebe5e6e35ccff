// Panel-solver results -> HydroDatabase (see bem_to_hydro.hpp).
#include "moorspec/bem/bem_to_hydro.hpp"
#include "moorspec/core/option_check.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace moorspec::bem {

HydroDatabase make_hydro_database(std::span<const FrequencyResult> results, const BemToHydroOptions& options) {
  require_valid(options, "bem::make_hydro_database options");
  HydroDatabase db;
  db.source = options.source;
  db.rho_kg_m3 = options.rho_kg_m3;
  db.g_m_s2 = options.gravity_m_s2;
  db.port_starboard_symmetric = options.port_starboard_symmetric;

  std::vector<const FrequencyResult*> waves;
  for (const auto& r : results) {
    if (r.omega_rad_s == 0.0) {
      db.added_mass_zero_frequency = r.added_mass;
    } else if (std::isinf(r.omega_rad_s)) {
      db.added_mass_infinite_frequency = r.added_mass;
    } else {
      waves.push_back(&r);
    }
  }
  std::sort(waves.begin(), waves.end(), [](auto* a, auto* b) { return a->omega_rad_s < b->omega_rad_s; });
  if (waves.empty()) throw ModelError("bem -> hydro: no finite-frequency results");

  // Heading order: normalised to [0, 2 pi) and sorted; every result must have the same set.
  const auto& headings = waves.front()->headings_rad;
  std::vector<double> normalised(headings.size());
  for (std::size_t b = 0; b < headings.size(); ++b) {
    double h = std::fmod(headings[b], 2 * units::pi);
    if (h < 0) h += 2 * units::pi;
    normalised[b] = h;
  }
  std::vector<std::size_t> order(headings.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return normalised[a] < normalised[b]; });
  for (std::size_t b : order) db.heading_rad.push_back(normalised[b]);

  const double depth = waves.front()->depth_m;
  db.water_depth_m = depth;
  db.zero_frequency_is_true_limit = std::isinf(depth);
  db.excitation.mode_present.fill(true);
  db.excitation_haskind.mode_present.fill(true);
  for (std::size_t i = 0; i < waves.size(); ++i) {
    const FrequencyResult& r = *waves[i];
    if (i > 0 && !(r.omega_rad_s > waves[i - 1]->omega_rad_s))
      throw ModelError("bem -> hydro: duplicate frequency " + format_option_value(r.omega_rad_s) + " rad/s");
    if (r.headings_rad != headings) throw ModelError("bem -> hydro: results have different heading sets");
    if (!(r.depth_m == depth)) throw ModelError("bem -> hydro: results have different water depths");
    if (r.excitation_diffraction.size() != headings.size() || r.excitation_haskind.size() != headings.size())
      throw ModelError("bem -> hydro: result without excitation for every heading (diffraction not solved?)");
    db.omega_rad_s.push_back(r.omega_rad_s);
    db.added_mass.push_back(r.added_mass);
    db.radiation_damping.push_back(r.damping);
    for (std::size_t b : order) {
      db.excitation.values.push_back(r.excitation_diffraction[b]);
      db.excitation_haskind.values.push_back(r.excitation_haskind[b]);
    }
  }
  db.notes.push_back(options.irregular_frequency_lid
                         ? "constant-panel source method, irregular frequencies removed by a waterplane lid"
                         : "constant-panel source method, no irregular-frequency removal");
  db.validate();
  return db;
}

}  // namespace moorspec::bem

namespace moorspec::bem {

bool BemToHydroOptions::is_valid(std::string* why) const {
  return OptionCheck("BemToHydroOptions", why)
      .greater("rho_kg_m3", rho_kg_m3, 0.0)
      .greater("gravity_m_s2", gravity_m_s2, 0.0);
}

}  // namespace moorspec::bem
