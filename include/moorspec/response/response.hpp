// Spectral response of the moored ship (issue 3): the linear 6-DOF system per frequency
//
//     Z(w) xi = X(w, beta),   Z(w) = -w^2 (M + A(w)) + i w (B(w) + B_visc) + C_hydrostatic + K_mooring,
//
// with motions xi of the CoG (ship axes at the berth: x1 to the bow, x2 to port, x3 up; rotations in
// rad), e^{+i w t} time dependence as in the hydro database, X per unit wave amplitude. Every output
// quantity (CoG motions, translations of named points, line tensions, fender forces) is a real
// linear functional of xi, y = L xi (line tensions: L = dT/du, the static tension Jacobian), so
// response spectra are S_y(w) = sum_k S_k(w) |L xi(w, beta_k)|^2 over the directional components k
// of the sea state (report ch. 6.3 for the statistics, notes/mooring-and-statistics.md §2, §6).
//
// Reference points. The hydro database refers to its own origin O (WAMIT body origin, midship on
// the waterline); everything here refers to the CoG G. With r = G - O (database axes) the rigid-body
// transport is xi_O = T xi_G, T = [[I, skew(r)], [0, I]] (u_O = u_G + theta x (O - G)), and by
// virtual work the generalised forces transform with T^T: A_G = T^T A_O T, B_G = T^T B_O T,
// C_G = T^T C_O T, X_G = T^T X_O. Details and the verification: docs/response.md.
//
// Second order: slow drift from the full difference-frequency QTF T(w1, w2) when the database has
// one covering the sea's headings, S_F(mu) = 8 int S(w) S(w + mu) |T(w + mu, w)|^2 dw, else by
// Newman's approximation T = D((w1 + w2)/2) from the mean drift coefficients D(w) per unit
// amplitude squared (.8, .9, .7), S_F(mu) = 8 int S(w) S(w + mu) D(w + mu/2)^2 dw; low-frequency
// response of the full 6-DOF system forced in surge, sway and yaw; reported apart from the
// wave-frequency part and combined for the maxima (both forms of notes §6).
#pragma once

#include <Eigen/Dense>
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "moorspec/core/core.hpp"
#include "moorspec/environment/coefficients.hpp"
#include "moorspec/environment/loads.hpp"
#include "moorspec/mooring/design.hpp"
#include "moorspec/hydro/hydro.hpp"
#include "moorspec/waves/sea_state.hpp"
#include "moorspec/mooring/statics.hpp"
#include "moorspec/statistics/statistics.hpp"

namespace moorspec::response {

// --- rigid-body transport ------------------------------------------------------------------------

/// T(r) with xi_O = T xi_G for r = G - O [m] (6x6, dimensionless / m): translations at O from the
/// motions of G. Generalised forces about G from those about O: F_G = T^T F_O.
Mat6 rigid_body_transport(const Vec3& r_m);

/// Rows of the translation (3 x 6) of a point P (ship frame relative to G, p_m = P - G [m]) from
/// the CoG motions: u_P = u_G + theta x p.
Eigen::Matrix<double, 3, 6> point_translation_rows(const Vec3& p_m);

// --- the linear system ---------------------------------------------------------------------------

/// Where the hydrostatic restoring comes from.
enum class HydrostaticsSource {
  design,    ///< the design's loading condition (statics: GM, GML, Aw about the CoG). Default: it is
             ///< consistent with the equilibrium and the mass, whatever database stands in.
  database,  ///< the database's C (.hst), transported to the CoG (T^T C T)
};

struct SystemOptions {
  HydrostaticsSource hydrostatics = HydrostaticsSource::design;
  /// Use the database's mass matrix (.frc, transported to the CoG) instead of the design's
  /// loading condition (verification against the database's own RAOs).
  bool mass_from_database = false;
  bool include_database_external_damping = false;    ///< .frc B_ext (transported) [SI]
  bool include_database_external_stiffness = false;  ///< .frc C_ext (transported) [SI]
  /// Position of the database origin relative to midship on the still waterline, ship axes [m]
  /// (WAMIT convention: zero). The CoG in database axes is then (lcg, 0, KG - T) - origin.
  Vec3 database_origin_from_midship_waterline_m = Vec3::Zero();
  double hydrostatics_tolerance = 0.05;  ///< warn when C33, C44, C55 differ by more [-]
  double mass_tolerance = 0.03;          ///< warn when the displacements differ by more [-]
  double cog_tolerance_m = 1.0;          ///< warn when the database's CoG differs by more [m]
  /// True when every field is usable; otherwise false with "Struct::field = value: rule" in
  /// *why (if non-null). The entry points taking these options call it (core/option_check.hpp).
  bool is_valid(std::string* why) const;
};

/// The frequency-independent parts of Z(w), all about the CoG in ship axes [SI].
struct MotionSystem {
  Mat6 mass = Mat6::Zero();                   ///< M [kg, kg m^2]
  Mat6 hydrostatic_stiffness = Mat6::Zero();  ///< C [N/m, N, N m/rad]
  Mat6 mooring_stiffness = Mat6::Zero();      ///< K (lines, fenders, dolphins condensed) [SI]
  Mat6 linear_damping = Mat6::Zero();         ///< B_visc (+ database external damping) [SI]
  Vec3 cog_from_database_origin_m = Vec3::Zero();  ///< r = G - O [m]
  Mat6 transport = Mat6::Identity();          ///< T(r)
  std::string hydrostatics_source;            ///< "design" / "database" (for reports)
  Diagnostics warnings;
  Mat6 stiffness() const { return hydrostatic_stiffness + mooring_stiffness; }
};

/// System of the moored ship: mass and hydrostatics of the design's loading condition (or the
/// database's, per options), the mooring stiffness of the equilibrium, the design's viscous damping.
/// Warns when the database's displacement, hydrostatics or CoG differ from the design's.
MotionSystem make_motion_system(const Design& design, const Equilibrium& equilibrium,
                                const HydroDatabase& db, const SystemOptions& options = {});

/// System of the database alone (its mass, hydrostatics, external damping and stiffness, all
/// transported to its CoG) plus an extra mooring stiffness about the CoG: verification against the
/// database's own RAOs. ModelError without a mass matrix or CoG.
MotionSystem database_motion_system(const HydroDatabase& db, const Mat6& mooring_stiffness = Mat6::Zero());

/// A(w), B(w) at the CoG for any w >= 0 [SI]: linear inside the table; below it A goes linearly
/// to the w = 0 row (when a true limit) and B linearly to 0 at w = 0; above it A goes to the
/// w = inf row (in 1/w) and B is held (the solver never needs it: the WF grid stays inside).
void radiation_at_cog(const HydroDatabase& db, const Mat6& transport, double omega_rad_s,
                      Mat6& added_mass, Mat6& damping);

/// Natural periods [s] of the moored system with the database's added mass: fixed point per
/// mode, T_i from the eigen-analysis of (M + A(2 pi/T_i), C + K); each mode is followed through
/// the fixed point by its shape (one-to-one MAC), and the converged modes are then labelled by
/// kinetic energy: the most clearly identified mode first, each its largest untaken DOF.
/// Also the modal damping ratios zeta_i = (B_ii + B_visc,ii) / (2 w_i (M + A)_ii) [-].
struct NaturalModes {
  Vec6 period_s = Vec6::Constant(std::numeric_limits<double>::infinity());
  Vec6 damping_ratio = Vec6::Zero();
  /// Mode shapes about the CoG (column i = the mode labelled i), 1 in the degree of freedom with
  /// the largest kinetic energy [m or rad per unit of it].
  Mat6 shape = Mat6::Zero();
  /// Kinetic-energy fraction of each degree of freedom (row) in each mode (column) [-], columns sum to 1.
  Mat6 energy_fraction = Mat6::Zero();
  std::vector<std::string> notes;
};
NaturalModes natural_modes(const HydroDatabase& db, const MotionSystem& system);

// --- output quantities ---------------------------------------------------------------------------

enum class QuantityKind { motion, point, line, fender };

/// One response quantity y = L xi + mean (a real linear functional of the CoG motions).
struct Quantity {
  QuantityKind kind = QuantityKind::motion;
  std::string name;    ///< e.g. "surge", "manifold.x", "line 3", "fender F2"
  std::string unit;    ///< SI unit of y: m, rad, N
  Eigen::Matrix<double, 1, 6> row = Eigen::Matrix<double, 1, 6>::Zero();  ///< L [unit per m or rad]
  double mean = 0.0;   ///< static value [unit] (tension, fender force; 0 for motions)
  int index = -1;      ///< line/fender/point index in its list, mode for motions
  double mbl_N = 0.0;  ///< lines: minimum breaking load [N]
  double limit_N = 0.0;  ///< lines: working load limit (MEG4, per material); fenders: rated reaction of its units [N]
  double rated_deflection_m = 0.0;  ///< fenders: rated deflection [m]
  double stiffness_N_m = 0.0;       ///< fenders: linearised stiffness at the mean [N/m]
  std::string limit_source;         ///< where limit_N comes from
};

/// A named point of the ship whose translations are reported (ship frame relative to the CoG).
struct NamedPoint {
  std::string name;
  Vec3 from_cog_m = Vec3::Zero();
};

/// The 6 motions, 3 translations per point, every line tension and fender force of an equilibrium.
std::vector<Quantity> standard_quantities(const Design& design, const Equilibrium& equilibrium,
                                          const std::vector<NamedPoint>& points);
/// The manifold point (ship.manifold_from_midship_m forward of midship, centreline, deck level).
NamedPoint manifold_point(const Design& design, const LoadingCondition& loading);
/// The design's own points (ship.points) at a loading, relative to its CoG (lcg, 0, KG) like the
/// manifold: p - G = (x - LCG, y, z - KG) [m], so they move with the loading condition.
std::vector<NamedPoint> design_points(const Design& design, const LoadingCondition& loading);
/// The points every command reports: the manifold first, then the design's points in file order.
std::vector<NamedPoint> reported_points(const Design& design, const LoadingCondition& loading);
/// The rows of the quantities stacked (n x 6).
Eigen::MatrixXd quantity_rows(const std::vector<Quantity>& quantities);

// --- transfer functions ----------------------------------------------------------------------------

/// Motions xi_G and quantity transfer functions H_q = L_q xi per unit amplitude on a frequency grid
/// and the database's heading set (completed by symmetry if the hull is symmetric; heading
/// interpolation is linear in complex H, the same as interpolating X).
struct TransferTable {
  Eigen::VectorXd omega_rad_s;        ///< grid [rad/s]
  std::vector<double> heading_rad;    ///< headings [rad], ascending in [0, 2 pi)
  bool periodic = false;              ///< headings close the circle
  /// motion[i_omega * n_heading + i_heading] = xi_G [m/m, rad/m]
  std::vector<Vec6c> motion;
  /// output(q, i_omega * n_heading + i_heading) = H_q [unit/m]
  Eigen::MatrixXcd output;
  std::size_t heading_count() const { return heading_rad.size(); }
  /// Bracket of a heading: value = (1 - w) * h[lower] + w * h[upper]. ModelError (naming the
  /// heading and the stored range) when the headings do not cover it.
  FrequencyBracket heading_bracket(double heading_rad) const;
};

struct TransferOptions {
  ExcitationInterpolation interpolation = ExcitationInterpolation::modulus_phase;
  double min_rcond = 1e-13;  ///< reciprocal condition of Z below which a frequency is singular
  /// True when every field is usable; otherwise false with "Struct::field = value: rule" in
  /// *why (if non-null). The entry points taking these options call it (core/option_check.hpp).
  bool is_valid(std::string* why) const;
};

/// One LU of Z(w) per frequency (partial pivoting), all headings as right-hand sides. ModelError
/// for a frequency outside the database (naming it and the range) or a singular Z (naming w).
/// `quantity_rows` is n_q x 6 (may be 0 x 6).
TransferTable compute_transfer(const HydroDatabase& db, const MotionSystem& system,
                               const Eigen::VectorXd& omega_rad_s, const Eigen::MatrixXd& quantity_rows,
                               const TransferOptions& options = {});

/// Frequencies [rad/s] within 1e-12 (relative to the range) outside [lo, hi] moved onto the end
/// point: a grid computed to end at lo or hi may miss it by an ulp. Farther ones are left as they are.
Eigen::VectorXd snap_to_range(const Eigen::VectorXd& omega_rad_s, double lo_rad_s, double hi_rad_s);

/// Indices of the directional components of each wave system of `sea`, in the layout of
/// waves::make_sea_state (each system's spreading discretised in turn); nullopt when the
/// components do not map onto the systems (a sea assembled by hand).
std::optional<std::vector<std::vector<std::size_t>>> components_of_systems(const waves::DirectionalSeaState& sea);

/// Heading set used by compute_transfer: the database's, completed by port/starboard symmetry.
HydroDatabase prepare_headings(const HydroDatabase& db);

// --- spectra and statistics -------------------------------------------------------------------------

/// Reusable buffers of the spectral sum (sized on first use; a batch allocates nothing after).
struct SpectrumWorkspace {
  Eigen::MatrixXd density;  ///< component densities (n_omega x n_components)
  Eigen::MatrixXd spectra;  ///< (n_q x n_omega)
};

/// S_q(w) = sum_k S_k(w) |H_q(w, beta_k)|^2 [unit^2 s/rad], written to ws.spectra (n_q x n_omega).
void response_spectra(const TransferTable& table, const waves::DirectionalSeaState& sea,
                      SpectrumWorkspace& ws);

/// Which extreme-value form gave the 3-hour maximum.
enum class MaximumForm { eq_6_4_narrow_band, eq_6_5_gumbel };

struct StatisticsOptions {
  double interval_s = 600.0;          ///< eq. 6.1 interval (10 min)
  double duration_s = 3.0 * 3600.0;   ///< target duration (3 h = 18 intervals)
  /// Narrow band (eq. 6.4) when the bandwidth parameter eps = sqrt(1 - m2^2/(m0 m4)) is at most
  /// this, else eq. 6.5 (report ch. 6.3: narrow for head/breast/stern lines, not for springs).
  double narrow_band_epsilon = 0.6;
  /// True when every field is usable; otherwise false with "Struct::field = value: rule" in
  /// *why (if non-null). The entry points taking these options call it (core/option_check.hpp).
  bool is_valid(std::string* why) const;
};

/// Statistics of one quantity (dynamic part zero-mean Gaussian; maxima as deviations from the mean,
/// eq. 6.1) [unit of the quantity].
struct QuantityStatistics {
  double mean = 0;                  ///< static value
  double std = 0;                   ///< sigma = sqrt(m0)
  double significant = 0;           ///< 2 sigma (eq. 8.7, significant amplitude)
  double tz_s = 0;                  ///< 2 pi sqrt(m0/m2)
  double bandwidth_epsilon = 0;
  double cycles_per_interval = 0;   ///< N = interval / Tz
  double most_probable_max = 0;     ///< sigma sqrt(2 ln N), per interval
  double mean_max_interval = 0;     ///< mean of the interval maxima (eq. 6.3, exact)
  double std_max_interval = 0;      ///< std of the interval maxima (eq. 6.3, exact)
  double max_duration = 0;          ///< expected maximum over the duration (eq. 6.4 or 6.5)
  MaximumForm form = MaximumForm::eq_6_4_narrow_band;
  double max_duration_exact = 0;    ///< eq. 6.3 with (duration/interval) N cycles, for comparison
  double mpm_duration = 0;          ///< sigma sqrt(2 ln(duration/Tz))
  statistics::SpectralMoments moments;
};

/// Mean and std of the largest of N Rayleigh amplitudes (eq. 6.3) [unit of sigma], from a table of
/// the exact moments (relative error < 1e-5); N below 2 is held at 2.
void maxima_moments(double sigma, double n_cycles, double& mean, double& std);

/// Bounds of the expected maximum over `duration_s` [s] of the horizontal resultant
/// r(t) = sqrt(x(t)^2 + y(t)^2) of two translations (deviations from the mean) from their std [m],
/// zero-crossing periods [s] and expected maxima [m]. The maximum of r is bracketed, not computed:
///   lower: r >= |x| >= x at every instant, so E max r >= max(E max x, E max y) (the larger of the
///          two axes: a lower bound, NOT the resultant's maximum);
///   upper: max r^2 <= max x^2 + max y^2 in every record, so by Jensen
///          E max r <= sqrt(E[X^2] + E[Y^2]), X, Y the maxima of |x|, |y|: each the largest of 2N
///          Rayleigh amplitudes (both signs of N = duration / Tz cycles; eq. 6.3 exact moments,
///          E[X^2] = mean^2 + std^2). It holds for any correlation of x and y.
/// Verified against random-phase records of correlated x, y (tests/response/test_points.cpp).
void horizontal_maximum_bounds(double std_x_m, double tz_x_s, double max_x_m, double std_y_m, double tz_y_s,
                               double max_y_m, double duration_s, double* lower_m, double* upper_m);

/// Statistics from the moments of the dynamic part (eq. 6.3-6.5, 8.7). m0 = 0 gives zeros.
QuantityStatistics quantity_statistics(const statistics::SpectralMoments& moments, double mean,
                                       const StatisticsOptions& options = {});

/// Moments of row q of spectra over omega (trapezoidal, no allocation).
statistics::SpectralMoments row_moments(const Eigen::VectorXd& omega_rad_s, const Eigen::MatrixXd& spectra,
                                        Eigen::Index row);

// --- second order (slow drift) ---------------------------------------------------------------------

/// Which slow-drift force spectrum (docs/response.md §5).
enum class SlowDriftMethod {
  automatic,  ///< full QTF when the database has a difference QTF covering every wave heading, else Newman
  newman,     ///< Newman's approximation T(w1, w2) = D((w1 + w2)/2) from the mean drift coefficients
  full_qtf,   ///< the difference QTF (ModelError when the database has none for the sea's headings)
};

struct DriftOptions {
  double omega_step_rad_s = 0.002;  ///< uniform step of the difference-frequency integral [rad/s]
  double energy_tail = 1e-5;        ///< integrate over the sea's energy quantiles [tail, 1 - tail]
  int low_frequency_points = 160;   ///< base points of the LF response grid
  /// Extra critical-damping ratio [-] added to surge, sway, yaw in the LF solve only (wave-drift
  /// and viscous hull damping are not in a linear database). 0 = database + design only.
  double extra_damping_ratio = 0.0;
  SlowDriftMethod slow_drift_method = SlowDriftMethod::automatic;
  /// True when every field is usable; otherwise false with "Struct::field = value: rule" in
  /// *why (if non-null). The entry points taking these options call it (core/option_check.hpp).
  bool is_valid(std::string* why) const;
};

/// Mean drift coefficients at the CoG for (surge, sway, yaw) per unit amplitude squared
/// [N/m^2, N m/m^2] at w and heading beta (real part; .8 preferred, else .9 global axes, else
/// .7, else the difference-QTF diagonal T(w, w)). False when the database has none of these.
bool has_drift(const HydroDatabase& db);

/// Those coefficients D(w, beta) (the same table and interpolation as the slow-drift spectrum) at
/// each w of `omega_rad_s` for one heading: rows = frequencies, columns = surge, sway, yaw about the
/// CoG [N/m^2, N m/m^2]. ModelError without drift data or for an uncovered heading.
Eigen::MatrixXd mean_drift_coefficients(const HydroDatabase& db, const Vec3& cog_from_origin_m,
                                        const Eigen::VectorXd& omega_rad_s, double beta_rad);

/// True when the database's difference QTF can give the slow-drift spectrum of `sea` (it exists
/// and its equal-heading pairs, with port/starboard reflection for a symmetric hull, cover every
/// directional component); otherwise `why_not` (if given) says why.
bool full_qtf_applies(const HydroDatabase& db, const waves::DirectionalSeaState& sea, std::string* why_not = nullptr);

/// Mean drift force and moment about the CoG [N, N m] (6-vector, heave/roll/pitch zero) of the sea:
/// F = sum_k 2 int S_k(w) D(w, beta_k) dw.
Vec6 mean_drift_force(const HydroDatabase& db, const Vec3& cog_from_origin_m,
                      const waves::DirectionalSeaState& sea, const DriftOptions& options = {});

/// Slow-drift force cross-spectra (one-sided) for p, r in (surge, sway, yaw about the CoG)
/// [N^2 s/rad, N^2 m s/rad, N^2 m^2 s/rad]. Every pair of directions of one spread wave system
/// interacts, with T (or D) at the pair's mean heading; separate wave systems and the two
/// directions of a two-direction split do not (docs/response.md §5). Per pair of directions:
/// full QTF S_pr(mu) = 8 int S(w) S(w + mu) T_p(w + mu, w) conj(T_r(w + mu, w)) dw (Hermitian:
/// co-spectrum `s` + i quadrature), or Newman S_pr = 8 int S S D_p(w + mu/2) D_r(w + mu/2) dw (real).
/// The factor 8 follows from |A|^2 = 2 S dw and the amplitude convention of
/// QuadraticTransferFunction (derivation: src/response/response_drift.cpp, docs/response.md §5). Sampled on
/// mu = j * step, j = 0..n-1.
struct DriftForceSpectrum {
  double mu_step_rad_s = 0;
  /// s[j](p, r) = Re S_pr for p, r in {0: surge, 1: sway, 2: yaw} (symmetric)
  std::vector<Eigen::Matrix3d> s;
  /// quadrature[j](p, r) = Im S_pr (antisymmetric); empty for Newman (real T)
  std::vector<Eigen::Matrix3d> quadrature;
  SlowDriftMethod method = SlowDriftMethod::newman;  ///< which form was used (never automatic)
  std::vector<std::string> notes;
  /// Linear interpolation of the co-spectrum at mu (0 beyond the last sample).
  Eigen::Matrix3d at(double mu_rad_s) const;
  /// Linear interpolation of the quadrature spectrum at mu (0 when empty or beyond the samples).
  Eigen::Matrix3d quadrature_at(double mu_rad_s) const;
};
DriftForceSpectrum drift_force_spectrum(const HydroDatabase& db, const Vec3& cog_from_origin_m,
                                        const waves::DirectionalSeaState& sea,
                                        const DriftOptions& options = {});

/// Low-frequency response spectra of the quantities [unit^2 s/rad] on mu_rad_s.
struct LowFrequencyResponse {
  Eigen::VectorXd mu_rad_s;
  Eigen::MatrixXd spectra;  ///< n_q x n_mu
  std::vector<std::string> notes;
};
LowFrequencyResponse low_frequency_response(const HydroDatabase& db, const MotionSystem& system,
                                            const DriftForceSpectrum& force, const Eigen::MatrixXd& quantity_rows,
                                            const NaturalModes& modes, double mu_max_rad_s,
                                            const DriftOptions& options = {});

// --- wind and current (issue 11; src/response/response_environment.cpp, docs/wind-current.md) ------

/// Wind and current of the case. Speeds 0: none (the analysis is then unchanged).
struct EnvironmentOptions {
  environment::WindCondition wind;
  environment::CurrentCondition current;
  /// User coefficient tables; absent: the built-in estimates (Isherwood 1972 wind, UFC 4-159-03 current).
  std::optional<environment::CoefficientSet> wind_coefficients, current_coefficients;
  /// Add K(:, yaw) = -dF/dpsi from the coefficient slopes (the incidence changes as the ship yaws).
  bool yaw_stiffness_from_coefficient_slope = true;
};

/// Everything the analysis needs of the environment at one berth condition.
struct EnvironmentSetup {
  bool wind = false, current = false, gusts = false;
  environment::EnvironmentLoadCase load_case;
  environment::ShipLoadGeometry ship;
  Vec6 mean_load = Vec6::Zero();   ///< wind + current about the CoG [N, N m]
  Vec6 wind_load = Vec6::Zero(), current_load = Vec6::Zero();
  Mat6 stiffness = Mat6::Zero();   ///< coefficient-slope yaw stiffness [N/rad, N m/rad]
  Mat6 damping = Mat6::Zero();     ///< current linear damping (when asked) [N s/m, N m s/m]
  double wind_speed_10m_m_s = 0;   ///< U10 [m/s]
  std::vector<std::string> notes;  ///< coefficient sources, profile conversion
};

/// Coefficients (tables at the loading, or the estimates), mean loads, slope stiffness, damping.
/// InputError for bad wind/current values or missing loading conditions in the tables.
EnvironmentSetup prepare_environment(const Design& design, const BerthCondition& condition,
                                     const EnvironmentOptions& options);

/// Linearised wind force cross-spectrum S_pr = (2 F_p/U)(2 F_r/U) S_u(mu) on mu = j step,
/// j = 0..count-1, for (surge, sway, yaw) [N^2 s/rad, ...] (gust.hpp), in the slow-drift layout.
DriftForceSpectrum wind_force_spectrum(const EnvironmentSetup& env, double step_rad_s, std::size_t count);

// --- linearisation of the lines and fenders ---------------------------------------------------------------

/// How the non-linear lines and fenders enter the linear system (docs/linearisation.md §7).
enum class MooringLinearisation {
  tangent,     ///< tangent stiffness of every element at the static mean (two-sided springs)
  equivalent,  ///< equivalent (Gaussian, statistical) linearisation, iterated to consistency
};

/// How the maxima of the line tensions and fender reactions are obtained (docs/linearisation.md §8).
enum class ElementMaxima {
  gaussian_force,  ///< eq. 6.3-6.5 applied to the linearised force, taken Gaussian
  element_law,     ///< eq. 6.3-6.5 applied to the Gaussian element coordinate, mapped through the
                   ///< element's law (response/element_maxima.hpp)
};

/// Equivalent linearisation (Roberts & Spanos 1990, ch. 5; mooring/gaussian_linearisation.hpp):
/// each line's fairlead-hook distance and each fender's deflection is taken Gaussian with the
/// static mean and the response's std (wave + low frequency); its stiffness becomes E[dF/dx]
/// (k P(contact) for a linear fender with a gap) and, with `mean_offset_shift`, its mean force
/// E[F(x)], so that the static equilibrium balances the expected forces (the mean offset shift).
/// Fixed point on the element stds: s_{n+1} = s_n + relaxation (S(s_n) - s_n), S the response's
/// std with the stiffnesses of s_n; converged when every element has |S(s_n) - s_n| <=
/// relative_tolerance S(s_n) + absolute_tolerance_m; not converged after max_iterations: the last
/// iterate is used and a warning `equivalent_linearisation_not_converged` is given.
struct LinearisationOptions {
  MooringLinearisation method = MooringLinearisation::tangent;
  /// Maxima (mean and std of the interval maxima, duration maximum) of the line and fender forces
  /// in the combined statistics, with either method; the stds and the motions do not change.
  /// Default element_law: against the non-linear time domain (Withnell Bay swell, Hs 0.25-2 m,
  /// 3-hour records, docs/linearisation.md §8) the mean |error| of the line-group mean maxima went
  /// from 6-49 % (low) to 2-9.4 %; the fender maxima become high (conservative), most with the
  /// tangent linearisation.
  ElementMaxima maxima = ElementMaxima::element_law;
  bool mean_offset_shift = true;       ///< equilibrium of E[F(x)] (equivalent only)
  /// Equivalent only: the lines' Gaussian expectations in the statics and their element-law
  /// maxima through a LineLawTable per line (ElementMotionStd::tabulated_line_laws; within 1e-10
  /// MBL of the Newton law) built once per model; false: a Newton solve per quadrature node.
  bool tabulated_line_laws = true;
  double relaxation = 0.6;             ///< (0, 1] [-]
  double relative_tolerance = 0.005;   ///< (0, 1) [-]
  double absolute_tolerance_m = 1e-4;  ///< >= 0 [m]
  int max_iterations = 40;             ///< >= 1
  /// True when every field is usable; otherwise false with "Struct::field = value: rule" in
  /// *why (if non-null). The entry points taking these options call it (core/option_check.hpp).
  bool is_valid(std::string* why) const;
};

/// What the equivalent linearisation did (method tangent: iterations 0, converged true).
struct LinearisationReport {
  MooringLinearisation method = MooringLinearisation::tangent;
  ElementMaxima maxima = ElementMaxima::gaussian_force;
  int iterations = 0;        ///< response passes after the tangent one
  bool converged = true;
  double last_change = 0.0;  ///< max over the elements of |S - s| / (rel S + abs) at the end [-]
  std::vector<double> line_distance_std_m;      ///< element stds of the final pass [m]
  std::vector<double> fender_deflection_std_m;
  std::vector<double> line_tangent_stiffness_N_m;  ///< at the static mean without smoothing [N/m]
  std::vector<double> fender_tangent_stiffness_N_m;
};

// --- the whole analysis ------------------------------------------------------------------------------

struct ResponseOptions {
  EnvironmentOptions environment;            ///< wind and current (none by default)
  SystemOptions system;
  TransferOptions transfer;
  StatisticsOptions statistics;
  DriftOptions drift;
  bool low_frequency = true;                 ///< slow drift when the database has drift coefficients
  bool mean_drift_in_statics = true;         ///< add the mean drift to the static equilibrium
  waves::FrequencyGridOptions grid;          ///< range filled from the database
  /// Error when less than this fraction of m0 is covered: inside the database range, plus the
  /// high-frequency tail when `high_frequency_tail_without_response` (long waves beyond the table
  /// always count as missing) [-].
  double min_energy_fraction = 0.95;
  double clip_warning_fraction = 0.999;      ///< warn below this fraction (when the tail is not treated)
  /// Waves shorter than the database's shortest period are taken as giving no response; the
  /// warning states their energy fraction and an upper bound of what is left out: every transfer
  /// function held at its value at the database's highest frequency over the whole tail. ModelError
  /// when that bound exceeds `high_frequency_tail_tolerance` of a quantity's wave-frequency
  /// variance. false: the strict rule, the tail counts against min_energy_fraction.
  bool high_frequency_tail_without_response = true;
  /// [-] of the variance. Default 1: refuse only when the omitted part could match the computed
  /// one (the answer is then not determined); set e.g. 0.01 to require the tail to be provably small.
  double high_frequency_tail_tolerance = 1.0;
  /// Extra named points besides the design's (the manifold and ship.points are always reported);
  /// a name the design already has is an InputError in analyse().
  std::vector<NamedPoint> points;
  /// Combination used for the combined maxima (both are reported).
  statistics::LfWfCombination combination = statistics::LfWfCombination::root_sum_square;
  /// Tangent (default) or equivalent linearisation of the lines and fenders.
  LinearisationOptions linearisation;
  /// True when every field is usable; otherwise false with "Struct::field = value: rule" in
  /// *why (if non-null). The entry points taking these options call it (core/option_check.hpp).
  bool is_valid(std::string* why) const;
};

struct QuantityResult {
  Quantity quantity;
  QuantityStatistics wave_frequency;   ///< first order
  QuantityStatistics low_frequency;    ///< slow drift + wind gusts (zeros without either)
  QuantityStatistics wind_low_frequency;  ///< the wind-gust part of low_frequency alone
  QuantityStatistics combined;         ///< WF + LF spectra summed (root-sum-square form)
  double dnv_extreme = 0;              ///< max(MPM_wf + 2 s_lf, 2 s_wf + MPM_lf) over the duration
  double rss_extreme = 0;              ///< sigma_tot sqrt(2 ln(duration/Tz_tot))
};

/// One wave system's part of the response (issue 15: swell vs wind sea). Wave-frequency response
/// spectra add over independent systems, S_q = sum_s S_q,s, so each system's m0 is exact and the
/// systems' m0 sum to the total. Slow drift is quadratic in the wave field: `low_frequency_variance`
/// is the slow drift of the system alone; the model has no swell x wind-sea cross terms
/// (docs/response.md §5), so the remainder total - sum of the systems' is the difference of their
/// own integration grids, reported as ResponseResult::slow_drift_remainder_variance.
struct SystemContribution {
  std::string label;          ///< the wave system's label ("swell", "wind sea")
  double hs_m = 0;            ///< its significant wave height (shoaling applied) [m]
  double tp_s = 0;            ///< its peak period [s]
  double direction_deg = 0;   ///< its mean direction (waves travel to; 180 = head-on) [deg]
  /// Per quantity (ResponseResult::quantities order): m0 of the wave-frequency response to this
  /// system alone [unit^2].
  std::vector<double> wave_frequency_variance;
  /// n_q x n_omega: the wave-frequency response spectra to this system alone on
  /// ResponseResult::omega_rad_s [unit^2 s/rad]; the systems' spectra sum to wave_spectra.
  Eigen::MatrixXd wave_frequency_spectra;
  /// Per quantity: m0 of the slow drift of this system alone [unit^2]; empty without slow drift
  /// or with a single system (then it is the total).
  std::vector<double> slow_drift_variance;
};

struct ResponseResult {
  Equilibrium equilibrium;
  MotionSystem system;
  NaturalModes modes;
  Vec6 mean_drift = Vec6::Zero();     ///< [N, N m] about the CoG
  std::vector<QuantityResult> quantities;
  Eigen::VectorXd omega_rad_s;        ///< WF grid
  Eigen::MatrixXd wave_spectra;       ///< n_q x n_omega
  Eigen::VectorXd mu_rad_s;           ///< LF grid (empty without drift)
  Eigen::MatrixXd low_frequency_spectra;  ///< slow drift + wind gusts on mu_rad_s
  Eigen::MatrixXd wind_spectra;           ///< the wind-gust part on mu_rad_s (empty without gusts)
  EnvironmentSetup environment;
  double energy_fraction_in_range = 1.0;
  double energy_fraction_above_range = 0.0;  ///< high-frequency tail left out (periods below the database's) [-]
  /// Largest over the quantities of the omitted tail variance bound / computed WF variance [-]
  /// (transfer functions held at the database's highest frequency; 0 without a tail).
  double high_frequency_tail_bound = 0.0;
  LinearisationReport linearisation;
  double duration_s = 10800.0;  ///< duration of the maxima (StatisticsOptions::duration_s) [s]
  /// Per wave system of the sea (one per directional component when the components do not map
  /// onto the sea's systems).
  std::vector<SystemContribution> systems;
  /// Per quantity: slow-drift m0 of the whole sea minus the sum of the systems' alone [unit^2]
  /// (empty when slow_drift_variance is). Wind gusts are not wave systems and are not in it.
  std::vector<double> slow_drift_remainder_variance;
  Diagnostics warnings;
};

/// The chain of issue 3: (mean drift ->) static equilibrium at the condition, the linear system,
/// transfer functions on a grid refined at the spectral peaks and the moored resonances, response
/// spectra, slow drift, statistics, warnings (database/draft/depth, clipping, slack lines, fenders
/// losing contact: mean - 3 std across the threshold). `design` must have its line lengths set.
ResponseResult analyse(const Design& design, const BerthCondition& condition, const HydroDatabase& db,
                       const waves::DirectionalSeaState& sea, const ResponseOptions& options = {});

// --- database selection ---------------------------------------------------------------------------------

struct DatabaseChoice {
  HydroDatabase database;
  std::string description;   ///< which file(s), draft, depth, interpolation weight
  std::vector<std::string> stems;  ///< the database stem(s) read (two when blended in draft)
  Diagnostics warnings;
};

/// Reads STEM, or picks from a directory of databases with JSON sidecars (stem.json) by draft and
/// depth [m]: at each depth the two databases that bracket the draft are interpolated linearly in
/// draft when their grids agree (else the nearest draft); between two stored finite depths the
/// two results are interpolated linearly in depth (same grid and draft required, else the nearest
/// depth); a stored depth is read exactly; outside the stored depths the nearest (log scale), with
/// a mismatch warning. `description` says which (the CLI's first warning). InputError for an
/// empty directory or a path that is neither.
DatabaseChoice choose_database(const std::string& stem_or_directory, double draft_m, double water_depth_m);

}  // namespace moorspec::response
