// A line's tension-distance law T(D) tabulated for hot loops (issue 12: the element-law maxima of
// the batch fast path evaluate each line's law ~50 times per sea state).
//
// MooringLine::tension solves stretched_length(T) = D by Newton, each step evaluating every
// segment's strain table. The inverse is explicit: D(T) = sum of L_i (1 + strain_i(T)), each strain
// a shape-preserving cubic between the tensions of its table. Between consecutive knots of the
// union of the segments' tables D is one cubic in T, so T(D) is smooth there and a cubic Hermite
// interpolant in D with the exact slopes dT/dD = 1 / sum L_i strain_i'(T) converges as h^4. The
// table bisects each knot interval until the interpolant meets the exact inverse (D evaluated at
// the tension, no iteration) at the quarter, mid and three-quarter points of the interval to
// `tolerance_mbl` x MBL, and is exact at its nodes and C1 everywhere.
#pragma once

#include <cstddef>
#include <vector>

#include "moorspec/mooring/mooring.hpp"

namespace moorspec {

class LineLawTable {
 public:
  LineLawTable() = default;
  /// Tabulates `line` (its segment lengths as they are now; a copy is kept for distances beyond
  /// the table) from slack to `max_tension_mbl` x its MBL. tolerance_mbl > 0, max_tension_mbl > 0
  /// (std::invalid_argument otherwise).
  explicit LineLawTable(const MooringLine& line, double tolerance_mbl = 1e-10, double max_tension_mbl = 3.0);

  /// Tension [N] at fairlead-hook distance `distance_m` [m]: 0 when slack (D <= unstretched
  /// length), the Hermite interpolant up to the last node, MooringLine::tension beyond it.
  /// Optionally dT/dD [N/m] (0 when slack): the line's stiffness 1 / sum L_i strain_i'(T) at the
  /// interpolated tension, within 4e-10 relative of MooringLine::tension's. (The interpolant's own
  /// derivative, a power of h less accurate, was within 1.5e-7 and saved a search of each
  /// segment's table per call, 13 % of an equivalent optimiser evaluation, but a fixed point
  /// amplifies the stiffness error: fender sigma moved by 1.4e-6 on the product tanker.)
  double tension(double distance_m, double* dtension_ddistance = nullptr) const;
  /// Equivalent linearisation of the tabulated law for a Gaussian distance D ~ N(mean, std^2) [m]:
  /// E[T(D)] [N] and E[dT/dD] [N/m], the quadrature of MooringLine::expected_tension
  /// (gaussian_linearisation.hpp, the same breakpoints) with the table in place of the Newton
  /// solve at each node. No allocation.
  GaussianLinearisation expected_tension(double mean_distance_m, double distance_std_m) const;
  /// True when `line` has the segments this table was built from (the same line types and
  /// unstretched lengths): the table is its law.
  bool tabulates(const MooringLine& line) const;
  /// Number of nodes (for the benchmark and the tests).
  std::size_t size() const { return distance_m_.size(); }

 private:
  MooringLine line_;
  std::vector<double> distance_m_, tension_N_, slope_N_m_;
  double breakpoints_m_[MooringLine::kMaxLawBreakpoints] = {};  // MooringLine::law_breakpoints
  std::size_t breakpoint_count_ = 0;
};

}  // namespace moorspec
