// Mooring elements: non-linear line segments in series, fenders and dolphins.
//
// Each element is a plain object you can inspect (MoorPy style). Forces are in N, lengths in m.
// Lines act in tension only (slack below their unstretched length), fenders in compression only.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "moorspec/core/core.hpp"
#include "moorspec/mooring/gaussian_linearisation.hpp"
#include "moorspec/mooring/working_load_limit.hpp"

namespace moorspec {

/// Which ordinates a tabulated curve accepts.
enum class CurveShape {
  non_decreasing,      ///< y non-decreasing (line characteristics; monotone fender curves)
  piecewise_monotone,  ///< any y: the interpolant is monotone between consecutive points, with its
                       ///< extrema at the points (fender curves with a buckling plateau)
};

/// A smooth curve y(x) through tabulated points (Fritsch-Carlson shape-preserving cubic Hermite,
/// SIAM J. Numer. Anal. 17, 1980): monotone between consecutive points (zero tangent at a local
/// extremum of the data), so a non-decreasing table gives a monotone curve and a curve that rises,
/// falls and rises again (a buckling fender) never overshoots its points; tangents (stiffnesses)
/// are continuous so that Newton iterations and finite-difference checks behave. Beyond the last
/// point it continues linearly with the end slope; below the first point (x < x0) it is not defined
/// and callers must handle it (slack line, fender out of contact).
class MonotoneCurve {
 public:
  MonotoneCurve() = default;
  /// x strictly increasing, y per `shape`; throws std::invalid_argument otherwise.
  MonotoneCurve(std::vector<double> x, std::vector<double> y, CurveShape shape = CurveShape::non_decreasing);

  double value(double x) const;
  double slope(double x) const;
  /// Inverse x(y) for a strictly increasing curve (Newton with bisection safeguard).
  double inverse(double y) const;
  /// Every x >= x0 with value(x) = y, ascending (one per monotone piece that crosses y, the
  /// linear continuation included) [x units].
  std::vector<double> solutions(double y) const;
  /// True when the ordinates never fall.
  bool non_decreasing() const;

  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  double x_max() const { return x_.back(); }
  double y_max() const { return y_.back(); }

 private:
  std::vector<double> x_, y_, m_;  // m_: Hermite tangents
};

/// Load-elongation characteristic of a rope type, OCIMF style: strain [-] as a function of
/// tension [N] (from a table of strain in % against load in % of MBL).
struct LineType {
  std::string name;
  double mbl_N = 0.0;          // minimum breaking load
  LineMaterial material = LineMaterial::unspecified;  // sets the working load limit (MEG4)
  MonotoneCurve strain_of_tension;  // x: tension [N], y: strain [-]

  double strain(double tension_N) const;
  /// d(strain)/d(tension) [1/N]; its inverse times the length is the axial stiffness.
  double compliance(double tension_N) const;
};

/// One piece of a mooring line (e.g. 42 mm steel wire, 11 m polyester tail).
struct LineSegment {
  std::shared_ptr<const LineType> type;  // immutable, shared with the Design's table
  double unstretched_length_m = 0.0;
  bool length_from_pretension = false;  // this segment takes up the length set by the pretension
};

/// A mooring line from a ship fairlead to a dolphin hook: segments in series, straight (the short,
/// heavy-tension jetty lines have negligible sag: for 42 mm wire at 10 t the catenary sag over
/// 60 m is ~0.1 m, changing the span by < 1 mm).
struct MooringLine {
  int id = 0;
  std::string group;            // "head", "breast fwd", ...
  std::string fairlead_name;
  Vec3 fairlead_from_keel_midship_m = Vec3::Zero();  // x fwd of midship, y to port, z above keel
  int dolphin_index = -1;
  std::vector<LineSegment> segments;
  std::optional<double> pretension_N;  // target at the design's pretension reference state

  double unstretched_length_m() const;
  /// Tension [N] for a fairlead-hook distance [m]; 0 when slack. Optionally dT/dD [N/m].
  double tension(double distance_m, double* dtension_ddistance = nullptr) const;
  /// The same from a starting tension [N] for the Newton iteration (> 0; e.g. the tension at a
  /// nearby distance when a law is swept, response/element_maxima.hpp): the root is the same to
  /// the iteration's tolerance (1e-12 of the distance), in fewer iterations.
  double tension_from(double distance_m, double tension_guess_N, double* dtension_ddistance = nullptr) const;
  /// Equivalent linearisation for a Gaussian distance D ~ N(mean, std^2) [m]: E[T(D)] [N] and
  /// E[dT/dD] [N/m] (slack below the unstretched length; gaussian_linearisation.hpp).
  GaussianLinearisation expected_tension(double mean_distance_m, double distance_std_m) const;
  /// The breakpoints of expected_tension's quadrature: the distances [m] at which a segment's
  /// table has a knot (the stretched length at its tension), where dT/dD has a kink in its slope;
  /// ascending, at most kMaxLawBreakpoints (the rest dropped), written to `distances_m`. Returns
  /// the count. The one definition for every Gaussian expectation of a line's law (the Newton law
  /// here, LineLawTable::expected_tension). No allocation.
  static constexpr std::size_t kMaxLawBreakpoints = 62;
  std::size_t law_breakpoints(double (&distances_m)[kMaxLawBreakpoints]) const;
  /// Total length [m] at tension T (the sum of stretched segment lengths).
  double stretched_length(double tension_N) const;
  /// Smallest MBL of its segments [N].
  double mbl_N() const;
  /// Working load limit [N]: the smallest WLL fraction x MBL over its segments (MEG4: 55 % for
  /// steel wire, 50 % for synthetic ropes and tails). `governing` (optional) receives that segment.
  double working_load_limit_N(const LineSegment** governing = nullptr) const;
  /// The segment whose length the pretension sets (or nullptr).
  LineSegment* free_segment();
  const LineSegment* free_segment() const;
};

/// Reaction-deflection characteristic of one fender unit.
struct FenderType {
  std::string name;
  MonotoneCurve reaction_of_deflection;  // x: deflection [m], y: reaction [N]
  double rated_deflection_m = 0.0;
  double rated_reaction_N = 0.0;
  /// Where the rating comes from (e.g. the manufacturer's rated performance data, PIANC WG33
  /// 2002 guidelines): printed with the rating checks.
  std::string rating_source;
  double friction_coefficient = 0.0;     // hull-fender friction; shear capacity mu * R
  double panel_area_m2 = 0.0;            // for hull pressure (0: unknown)
};

/// A fender on a breasting dolphin: its face at rest is a point in the earth frame, pressing
/// along `normal` (unit, horizontal, pointing from the jetty towards the ship).
struct Fender {
  std::string id;
  int dolphin_index = -1;
  std::shared_ptr<const FenderType> type;  // immutable, shared with the Design's table
  int units = 1;                     // identical units behind one panel (report 6.2.3: two)
  Vec3 face_position_m = Vec3::Zero();  // X1, X2, elevation above datum
  Vec3 normal = Vec3::UnitY();

  /// Reaction [N] at compression [m] (0 when out of contact); optionally dR/d(deflection) [N/m].
  double reaction(double deflection_m, double* stiffness_N_m = nullptr) const;
  /// Equivalent linearisation for a Gaussian deflection ~ N(mean, std^2) [m]: E[R] [N] and
  /// E[dR/d(deflection)] [N/m] (out of contact below zero deflection; gaussian_linearisation.hpp).
  GaussianLinearisation expected_reaction(double mean_deflection_m, double deflection_std_m) const;
};

/// A mooring or breasting dolphin: a hook position and a horizontal spring to the sea bed.
struct Dolphin {
  std::string id;
  bool breasting = false;
  Vec3 hook_position_m = Vec3::Zero();  // X1, X2, hook elevation above datum
  double horizontal_stiffness_N_m = 0.0;
};

}  // namespace moorspec
