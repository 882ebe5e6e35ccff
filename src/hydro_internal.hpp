// Internal helpers shared by the hydro module's source files (not public API).
#pragma once

#include <string>

#include "moorspec/hydro.hpp"

namespace moorspec::hydro_internal {

/// Measures of port/starboard asymmetry of a database, each dimensionless and 0 for a
/// perfectly symmetric hull (y -> -y reflection).
struct SymmetryMeasures {
  /// max over frequencies of |M_ij| / sqrt(|M_ii M_jj|) for A and B with i in {1,3,5} and
  /// j in {2,4,6} (these couplings vanish for a symmetric hull).
  double radiation_coupling = 0.0;
  double radiation_worst_omega_rad_s = 0.0;
  /// max over frequencies of |X_i| at beta = 0 and pi for i in {2,4,6}, relative to max |X_i|
  /// over the whole table for that mode; -1 when no such heading is stored.
  double excitation_antisymmetric = -1.0;
  int excitation_worst_mode = 0;  // 1-based
  /// max |X_i(beta) - s_i X_i(-beta)| / max|X_i| over pairs stored on both sides; -1 if none.
  double excitation_mirror = -1.0;
  int excitation_mirror_worst_mode = 0;
  double excitation_mirror_worst_beta_deg = 0.0;
};

SymmetryMeasures measure_symmetry(const HydroDatabase& db);

/// Short number formatting for messages.
std::string fmt(double v, int precision = 6);

}  // namespace moorspec::hydro_internal
