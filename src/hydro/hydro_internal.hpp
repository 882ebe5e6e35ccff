// Internal helpers shared by the hydro module's source files (not public API).
#pragma once

#include <string>

#include "moorspec/hydro/hydro.hpp"

namespace moorspec::hydro_internal {

/// Measures of port/starboard asymmetry of a database, each dimensionless and 0 for a
/// perfectly symmetric hull (y -> -y reflection).
struct SymmetryMeasures {
  /// max over frequencies of |M_ij| / sqrt(S_i S_j) (mode_scales) for A and B with i in
  /// {1,3,5} and j in {2,4,6} (these couplings vanish for a symmetric hull).
  double radiation_coupling = 0.0;
  double radiation_worst_omega_rad_s = 0.0;
  /// max over frequencies of |X_i| at beta = 0 and pi for i in {2,4,6}, relative to the class
  /// scale (excitation_class_scales); -1 when no such heading is stored.
  double excitation_antisymmetric = -1.0;
  int excitation_worst_mode = 0;  // 1-based
  /// max |X_i(beta) - s_i X_i(-beta)| / class scale over pairs stored on both sides; -1 if none.
  double excitation_mirror = -1.0;
  int excitation_mirror_worst_mode = 0;
  double excitation_mirror_worst_beta_deg = 0.0;
};

SymmetryMeasures measure_symmetry(const HydroDatabase& db);

/// Per-mode scale of a table of 6x6 matrices: S_i = max over frequencies of |M_ii|, floored at
/// 1e-6 of the largest S_j of the same class (translations / rotations). The floor keeps
/// relative measures meaningful for modes whose diagonal is numerical noise (yaw of an
/// axisymmetric body), so noise-level couplings are not divided by noise.
Vec6 mode_scales(const std::vector<Mat6>& tables);

/// Per-mode scale of an excitation table: the largest |X_j| over the table among the modes of
/// the same class as i (forces for 1..3, moments for 4..6).
std::array<double, 6> excitation_class_scales(const ModeTable& table);

/// Short number formatting for messages.
std::string fmt(double v, int precision = 6);

}  // namespace moorspec::hydro_internal
