// Conversion of panel-solver results into the HydroDatabase of the response solver.
#pragma once

#include <span>
#include <string>

#include "moorspec/bem/panel_solver.hpp"
#include "moorspec/hydro/hydro.hpp"

namespace moorspec::bem {

struct BemToHydroOptions {
  std::string source = "moorspec bem panel solver";
  double rho_kg_m3 = units::rho_seawater_kg_m3;  // must be the density the solver used
  double gravity_m_s2 = units::gravity_m_s2;
  bool port_starboard_symmetric = false;        // the mesh was y-symmetric
  bool irregular_frequency_lid = false;         // the solver used a waterplane lid (for the notes)
  /// True when every field is usable; otherwise false with "Struct::field = value: rule" in
  /// *why (if non-null). The entry points taking these options call it (core/option_check.hpp).
  bool is_valid(std::string* why) const;
};

/// Builds a validated HydroDatabase from per-frequency results (any order). Results with
/// omega = 0 or +inf (pure-Rankine limits) fill the zero/infinite-frequency added-mass rows; all
/// wave results must share the same headings and depth. The finite-depth "zero frequency" row is
/// flagged as not the true limit. Throws ModelError on inconsistent input (duplicate frequencies,
/// different heading sets or depths).
HydroDatabase make_hydro_database(std::span<const FrequencyResult> results, const BemToHydroOptions& options = {});

}  // namespace moorspec::bem
