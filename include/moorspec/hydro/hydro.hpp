// Hydrodynamic database of one hull at one loading condition and one water depth: the linear
// frequency-domain coefficients the response solver needs (added mass, radiation damping,
// wave excitation, hydrostatic restoring, mass) plus optional mean drift.
//
// Conventions (the same as WAMIT, see docs/hydro-format.md):
//  * SI throughout: kg, N, m, s, rad. Rotational modes use rad, moments N m.
//  * Modes 1..6 = surge, sway, heave, roll, pitch, yaw about the database origin (WAMIT body
//    axes: x forward, y to port, z up, z = 0 on the still waterline).
//  * Time dependence Re[X e^{+i w t}]; excitation phases are relative to the incident-wave
//    elevation at x = y = 0 (positive = lead).
//  * Heading beta = direction the waves travel TO, counter-clockwise from +x: 0 following seas,
//    pi/2 travelling to port, pi head seas. Stored headings are normalised to [0, 2 pi).
//  * Frequencies omega [rad/s] strictly ascending and finite; the omega = 0 and omega = inf
//    added-mass limits are stored apart.
//
// Table layout (exposed for the solver's hot loop): per-frequency 6x6 matrices are
// `std::vector<Mat6>` indexed by frequency; per-(frequency, heading) 6-vectors are a flat
// `std::vector<Vec6c>` indexed `i_omega * heading_count() + i_heading`.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "moorspec/core/core.hpp"
#include "moorspec/core/diagnostics.hpp"

namespace moorspec {

/// Complex 6-vectors per (frequency, heading) of a HydroDatabase grid, with a mask of the modes
/// the source actually provided (a WAMIT .8 gives only surge, sway and yaw).
struct ModeTable {
  /// values[i_omega * n_heading + i_heading]; units depend on the quantity (see the member).
  std::vector<Vec6c> values;
  /// Which of the six modes were present in the source (absent ones are stored as 0).
  std::array<bool, 6> mode_present{};

  bool empty() const { return values.empty(); }
};

/// How to interpolate the complex excitation between tabulated frequencies.
enum class ExcitationInterpolation {
  /// Linear interpolation of the real and imaginary parts. Simple, but under-estimates |X|
  /// between points where the phase turns quickly (long hulls, short waves).
  real_imag,
  /// Linear interpolation of |X| and of the phase along the shorter arc. Keeps the modulus
  /// between points; falls back to real/imag when one end is below 1e-9 of the other (phase
  /// undefined). Default: on the tanker leave-one-out test (tests/hydro/test_hydro_database.cpp,
  /// docs/hydro-format.md) it gives the smaller median complex error and the smaller modulus
  /// error; it loses on the mean complex error where the phase turns > 180 deg between points.
  modulus_phase,
};

/// Position of a frequency in the table: value = (1 - w) * table[lower] + w * table[upper].
struct FrequencyBracket {
  std::size_t lower = 0;
  std::size_t upper = 0;
  double weight_upper = 0.0;  // in [0, 1]
};

/// Which second-order quantity a QTF holds (WAMIT .10d/.11d/.12d vs .10s/.11s/.12s).
enum class QtfKind {
  difference,  ///< F-(w1, w2): slow drift at w1 - w2; Hermitian, F-(w2, w1) = conj F-(w1, w2)
  sum,         ///< F+(w1, w2): springing at w1 + w2; symmetric, F+(w2, w1) = F+(w1, w2)
};

/// Quadratic transfer function of the second-order wave force, dimensional (SI), on a square
/// (w1, w2) grid per heading pair, completed to the full square from a stored triangle.
///
/// Amplitude convention (WAMIT manual, second-order chapter; notes/wamit-format.md §2): for a
/// wave record eta(t) = Re sum_i A_i e^{i w_i t} (A_i complex amplitudes) the difference-
/// frequency force is F-(t) = Re sum_i sum_j A_i conj(A_j) T(w_i, w_j) e^{i (w_i - w_j) t}, so
/// in a regular wave of amplitude a the mean force is a^2 T(w, w): the diagonal is the mean
/// drift coefficient D(w) of .7/.8/.9 (same units, N/m^2 and N m/m^2).
struct QuadraticTransferFunction {
  QtfKind kind = QtfKind::difference;
  std::vector<double> omega_rad_s;  ///< common w1 and w2 grid, strictly ascending, > 0 [rad/s]
  std::vector<double> heading_rad;  ///< headings used by the pairs, ascending in [0, 2 pi) [rad]
  /// Heading pairs (index of beta1, index of beta2) in heading_rad; beta1 = beta2 for
  /// unidirectional seas (IEA-15 .12d: the single pair (0, 0)).
  std::vector<std::array<std::size_t, 2>> heading_pairs;
  /// values[(p * n + i) * n + j] = T(w_i, w_j) for pair p, n = omega count [N/m^2, N m/m^2].
  std::vector<Vec6c> values;
  std::array<bool, 6> mode_present{};  ///< modes present in the source
  /// Per (p, i, j) as in `values`: true where the file stored the entry, false where it was
  /// completed by the (Hermitian or symmetric) partner.
  std::vector<bool> stored;
  std::string source;  ///< file it was read from

  bool empty() const { return values.empty(); }
  std::size_t frequency_count() const { return omega_rad_s.size(); }
  std::size_t flat_index(std::size_t pair, std::size_t i, std::size_t j) const {
    return (pair * omega_rad_s.size() + i) * omega_rad_s.size() + j;
  }
  /// Index of the pair (beta1 = beta2 = heading_rad[k]) or -1 when not stored.
  int equal_heading_pair(std::size_t k) const;

  /// Throws ModelError naming the first broken invariant (sizes, ascending grid, finite values,
  /// Hermitian/symmetric completion consistent with `kind`).
  void validate() const;

  /// T(w1, w2) for unidirectional waves at heading beta (pairs beta1 = beta2), bilinear in
  /// (w1, w2) on the real and imaginary parts, linear in heading between equal-heading pairs
  /// (periodic when the stored headings close the circle), with the port/starboard reflection
  /// (signs kMirrorSigns) when `port_starboard_symmetric` and only -beta is stored.
  /// Outside the frequency table: ModelError unless `extrapolate`, which holds the edge value
  /// above it and scales it by sqrt(min(1, w1/w_min) min(1, w2/w_min)) below it (a QTF vanishes
  /// with both frequencies; on the diagonal this is the Newman table's linear-to-zero rule).
  /// ModelError for a heading neither the pairs nor symmetry provide.
  Vec6c at(double w1_rad_s, double w2_rad_s, double beta_rad, bool port_starboard_symmetric = false,
           bool extrapolate = false) const;
  /// True when `at` can provide heading beta (directly, by interpolation or by reflection).
  bool covers_heading(double beta_rad, bool port_starboard_symmetric = false) const;
};

/// The hydrodynamic coefficients of one hull/loading/water depth, dimensional (SI).
///
/// A plain value type: fill the tables (a reader or the BEM does it), then call validate().
/// Interpolating accessors throw ModelError outside the tabulated frequency range or for a
/// heading that neither the table nor port/starboard symmetry can provide.
struct HydroDatabase {
  // --- metadata -----------------------------------------------------------------------------
  std::string source;                  ///< where it came from (file stem, solver, version)
  std::vector<std::string> notes;      ///< informational notes written by readers
  double rho_kg_m3 = units::rho_seawater_kg_m3;  ///< water density used by the source [kg/m^3]
  double g_m_s2 = units::gravity_m_s2;           ///< gravity used by the source [m/s^2]
  double ulen_m = 1.0;                 ///< WAMIT length scale used for (non)dimensionalising [m]
  /// Water depth [m]; +inf for deep water; NaN when no source stated it.
  double water_depth_m = std::numeric_limits<double>::quiet_NaN();
  /// Hull is port/starboard symmetric (about y = 0): enables beta -> -beta completion.
  bool port_starboard_symmetric = false;

  // --- grid -----------------------------------------------------------------------------------
  std::vector<double> omega_rad_s;     ///< strictly ascending, finite, > 0 [rad/s]
  std::vector<double> heading_rad;     ///< strictly ascending in [0, 2 pi) [rad]

  // --- radiation ------------------------------------------------------------------------------
  std::vector<Mat6> added_mass;        ///< A(w) per frequency [kg, kg m, kg m^2]
  std::vector<Mat6> radiation_damping; ///< B(w) per frequency [N s/m, N s, N m s/rad]
  std::optional<Mat6> added_mass_zero_frequency;      ///< A(w -> 0) row (WAMIT PER = -1)
  std::optional<Mat6> added_mass_infinite_frequency;  ///< A(w -> inf) row (WAMIT PER = 0)
  /// False when the "zero frequency" row is not the true w -> 0 limit (finite depth: heave,
  /// roll and pitch are evaluated at a small but finite kh, see notes/finite-depth-bem.md).
  bool zero_frequency_is_true_limit = true;

  // --- excitation (per unit wave amplitude) ---------------------------------------------------
  ModeTable excitation;                ///< diffraction X(w, beta) (.3) [N/m, N m/m]
  ModeTable excitation_haskind;        ///< Haskind X(w, beta) (.2), optional [N/m, N m/m]

  // --- statics and mass -----------------------------------------------------------------------
  /// Hydrostatic (and, if the source included it, gravitational) restoring, kept exactly as
  /// read: not symmetrised (WAMIT C46 != C64 in general) [N/m, N, N m/rad].
  Mat6 hydrostatic_stiffness = Mat6::Zero();
  bool has_hydrostatics = false;
  std::optional<Mat6> mass_matrix;        ///< rigid-body mass about the origin [kg, kg m, kg m^2]
  std::optional<Mat6> external_damping;   ///< linear external damping (.frc) [SI]
  std::optional<Mat6> external_stiffness; ///< external stiffness (.frc) [SI]
  std::optional<Vec3> centre_of_gravity_m;
  std::optional<Vec3> centre_of_buoyancy_m;
  std::optional<double> displaced_volume_m3;

  // --- second order (mean drift per unit amplitude squared) and reference RAOs --------------
  ModeTable mean_drift_momentum;       ///< .8 (surge, sway, yaw) [N/m^2, N m/m^2]
  ModeTable mean_drift_pressure;       ///< .9, global axes [N/m^2, N m/m^2]
  ModeTable mean_drift_pressure_body;  ///< .9 negative indices: moments in body axes (4..6)
  ModeTable mean_drift_control_surface;  ///< .7 control-surface drift, 6 DOF [N/m^2, N m/m^2]
  /// Second-order QTFs (.12d/.11d/.10d and .12s/.11s/.10s), own (w1, w2) and heading grids.
  QuadraticTransferFunction qtf_difference;
  QuadraticTransferFunction qtf_sum;
  ModeTable reference_rao;             ///< .4 motions per unit amplitude [m/m, rad/m], compare only

  // --- sizes and raw access -------------------------------------------------------------------
  std::size_t frequency_count() const { return omega_rad_s.size(); }
  std::size_t heading_count() const { return heading_rad.size(); }
  std::size_t flat_index(std::size_t i_omega, std::size_t i_heading) const {
    return i_omega * heading_rad.size() + i_heading;
  }

  /// Throws ModelError naming the first broken invariant: sizes consistent with the grid,
  /// ascending grid, headings in [0, 2 pi), finite values, rho, g, ulen > 0.
  void validate() const;

  // --- interpolation --------------------------------------------------------------------------
  /// Bracket of omega in the table; ModelError outside [omega_min, omega_max] naming omega and
  /// the range. No allocation.
  FrequencyBracket bracket(double omega_rad_s) const;

  /// A(w) linearly interpolated [SI]. ModelError outside the table.
  Mat6 added_mass_at(double omega_rad_s) const;
  /// B(w) linearly interpolated [SI]. ModelError outside the table.
  Mat6 radiation_damping_at(double omega_rad_s) const;

  /// X(w, beta) per unit amplitude [N/m, N m/m]: frequency interpolation per `method`, then
  /// linear interpolation in heading (periodic when the table closes the circle), using the
  /// port/starboard reflection beta -> -beta with signs {+,-,+,-,+,-} for headings only the
  /// mirror image covers (symmetric hulls). ModelError when the heading cannot be provided.
  Vec6c excitation_at(double omega_rad_s, double beta_rad,
                      ExcitationInterpolation method = ExcitationInterpolation::modulus_phase) const;

  /// X at frequency omega for every stored heading, written into `out` (size heading_count(),
  /// caller-owned so the hot loop does not allocate).
  void excitation_all_headings(double omega_rad_s, std::span<Vec6c> out,
                               ExcitationInterpolation method =
                                   ExcitationInterpolation::modulus_phase) const;

  /// True when the stored headings close the circle (the wrap-around gap is no larger than
  /// the largest gap between neighbours), so heading interpolation is periodic.
  bool headings_cover_circle() const;
};

/// Port/starboard sign of mode i (0-based) under y -> -y: +1 for surge, heave, pitch; -1 for
/// sway, roll, yaw.
inline constexpr std::array<double, 6> kMirrorSigns = {+1, -1, +1, -1, +1, -1};

/// Returns a copy with the heading set completed by port/starboard reflection: every stored
/// beta gets its mirror -beta (mod 2 pi) with the mode signs kMirrorSigns, applied to all
/// heading-dependent tables. Headings present on both sides are kept as stored.
/// ModelError when db.port_starboard_symmetric is false.
HydroDatabase complete_headings_by_symmetry(const HydroDatabase& db);

// --- checks ---------------------------------------------------------------------------------

/// Thresholds of the plausibility checks (warnings, not errors).
struct HydroCheckOptions {
  /// max |M_ij - M_ji| / sqrt(S_i S_j) for A and B, with S_i = max over frequencies of |M_ii| [-]
  double asymmetry_tolerance = 0.02;
  /// B is flagged when an eigenvalue of sym(D^-1/2 B D^-1/2), D = diag(S), is below -tol [-]
  double damping_eigen_tolerance = 1e-3;
  double symmetric_excitation_tolerance = 1e-3;  ///< |X2,4,6| at beta 0/pi relative to max |X|
  double haskind_tolerance = 0.05;     ///< |X_haskind - X_diffraction| / max |X| per mode [-]
  /// Difference QTF diagonal vs mean drift (.7/.8/.9) and |Im T(w, w)|, relative to the mode's
  /// largest |D| [-]
  double qtf_diagonal_tolerance = 0.05;
  /// True when every field is usable; otherwise false with "Struct::field = value: rule" in
  /// *why (if non-null). The entry points taking these options call it (core/option_check.hpp).
  bool is_valid(std::string* why) const;
};

/// Diagonal of a difference QTF against a mean-drift table (.7, .8 or .9) at the frequencies and
/// equal-heading pairs both hold: T(w, w, beta, beta) must equal D(w, beta) (real).
struct QtfDiagonalCheck {
  std::size_t compared = 0;  ///< (frequency, heading, mode) triples compared
  /// max |T(w,w) - D(w)| / max |D| of that mode, per mode (0 where not compared) [-]
  std::array<double, 6> max_relative_difference{};
  /// max |Im T(w,w)| / max |T(w,w)| of that mode over the QTF diagonal (no table needed) [-]
  std::array<double, 6> max_relative_imaginary{};
  std::string table;  ///< which drift table was compared ("" when none)
};

/// Compares the difference-QTF diagonal with each mean-drift table db holds (.7, .9 global
/// axes, .8; one entry each, in that order) at the frequencies both hold (matched within 1e-6
/// relative) and the QTF's equal-heading pairs; with no drift table, one entry with table ""
/// carrying only the imaginary-part measure. Empty without a difference QTF.
std::vector<QtfDiagonalCheck> check_qtf_diagonal(const HydroDatabase& db);

/// Plausibility checks; each warning (subject "database", a stable code) has one human-readable
/// message with the numbers that triggered it: A/B asymmetry, B not positive semi-definite, A(0) < A(inf) on a diagonal,
/// non-zero X2/X4/X6 at beta 0 and pi for a symmetric hull, beta vs -beta mismatch, Haskind
/// vs diffraction disagreement, unknown water depth, missing mass.
Diagnostics check_database(const HydroDatabase& db, const HydroCheckOptions& options = {});

// --- free-floating response -----------------------------------------------------------------

/// Options of the free-floating RAO and natural-period computations.
struct FreeFloatingOptions {
  Mat6 additional_stiffness = Mat6::Zero();  ///< added to C (e.g. a mooring diagonal) [SI]
  Mat6 additional_damping = Mat6::Zero();    ///< added to B + B_ext [SI]
  bool include_external_damping = true;      ///< use db.external_damping when present
  bool include_external_stiffness = true;    ///< use db.external_stiffness when present
  /// True when every field is usable; otherwise false with "Struct::field = value: rule" in
  /// *why (if non-null). The entry points taking these options call it (core/option_check.hpp).
  bool is_valid(std::string* why) const;
};

/// The rigid-body motion equation at one frequency, factorised once for any number of
/// excitations: Z(w) xi = X, Z = -w^2 inertia + i w damping + stiffness (WAMIT manual ch. 3,
/// e^{+i w t}); SI matrices about one reference point, xi [m, rad] per unit of X [N, N m].
class MotionEquation {
 public:
  /// ModelError naming `label` and omega when Z is singular (rcond < 1e-14): an unrestrained
  /// mode without damping.
  MotionEquation(double omega_rad_s, const Mat6& inertia, const Mat6& damping, const Mat6& stiffness,
                 const std::string& label);
  Vec6c solve(const Vec6c& excitation) const { return lu_.solve(excitation); }

 private:
  Eigen::FullPivLU<Mat6c> lu_;
};

/// Free-floating RAO at the tabulated frequency i_omega and heading i_heading:
/// [-w^2 (M + A) + i w (B + B_ext) + C + C_ext] xi = X  (WAMIT manual ch. 3), xi per unit wave
/// amplitude [m/m, rad/m]. ModelError without a mass matrix or for a singular system.
Vec6c free_floating_rao(const HydroDatabase& db, std::size_t i_omega, std::size_t i_heading,
                        const FreeFloatingOptions& options = {});

/// Same system at the tabulated frequency i_omega for a given excitation `excitation` [N/m,
/// N m/m], e.g. db.excitation_at(db.omega_rad_s[i_omega], beta) for an untabulated heading.
Vec6c free_floating_rao(const HydroDatabase& db, std::size_t i_omega, const Vec6c& excitation,
                        const FreeFloatingOptions& options = {});

/// RAOs for every tabulated (frequency, heading) in the ModeTable layout of `db`.
ModeTable free_floating_raos(const HydroDatabase& db, const FreeFloatingOptions& options = {});

/// Relative-error statistics of a complex RAO table against a reference (e.g. WAMIT .4).
struct RaoComparison {
  std::size_t component_count = 0;  ///< components compared
  double median_relative_error = 0, p90_relative_error = 0, p99_relative_error = 0,
         max_relative_error = 0;   ///< |xi - xi_ref| / |xi_ref| [-]
};

/// Compares components with period >= min_period_s whose |xi_ref| exceeds
/// `relative_threshold` times the largest |xi_ref| of the same (frequency, heading).
/// Translations and rotations are compared as stored ([m/m], [rad/m]).
RaoComparison compare_raos(const HydroDatabase& db, const ModeTable& computed,
                           const ModeTable& reference, double min_period_s = 5.0,
                           double relative_threshold = 0.01);

/// Uncoupled natural period of one mode.
struct NaturalPeriod {
  double period_s = std::numeric_limits<double>::quiet_NaN();  ///< NaN if none
  bool converged = false;
  std::string note;  ///< why there is none, or that A was taken at a table end
};

/// Fixed point T = 2 pi sqrt((M_ii + A_ii(2 pi / T)) / C_ii) per mode, with C including
/// external and additional stiffness. A outside the table: the nearest limit row or table end
/// (noted). Modes with C_ii <= 0 have no period (note says so).
std::array<NaturalPeriod, 6> natural_periods(const HydroDatabase& db,
                                             const FreeFloatingOptions& options = {});

}  // namespace moorspec
