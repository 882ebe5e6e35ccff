// Which rigid-body mode is "sway", which "roll": labels for the coupled modes of a moored ship.
//
// A moored ship's modes couple (sway with roll and yaw, surge with pitch), so a mode is named by the
// degree of freedom that carries most of its kinetic energy, (M + A)_jj v_j^2 (about the CoG, so
// translations [m] and rotations [rad] compare as energies). Two modes may share their dominant
// degree of freedom; the mode in which it is clearest keeps the label. Modes are therefore taken in
// decreasing order of their largest energy fraction, each given its largest-energy degree of freedom
// not yet taken. The result does not depend on the order in which an eigen-solver returns the modes
// (a greedy pass in that order let a coupled mode take the label of a purer one).
#pragma once

#include <array>

#include "moorspec/core/core.hpp"

namespace moorspec {

/// Kinetic-energy fractions of a mode shape per degree of freedom [-]: |inertia_jj| v_j^2 / sum.
/// `inertia`: M + A about the CoG [kg, kg m^2]; `shape`: [m, rad]. All zero for a zero shape.
Vec6 mode_energy_fractions(const Mat6& inertia, const Vec6& shape);

/// label[dof] = the column (mode) of `fractions` (dof x mode, each column a mode's
/// mode_energy_fractions) that carries that degree of freedom's label; a permutation of 0..5.
std::array<int, 6> label_modes(const Mat6& fractions);

}  // namespace moorspec
