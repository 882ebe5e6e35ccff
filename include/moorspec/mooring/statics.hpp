// Statics of a moored ship (report Appendix B, done properly): non-linear equilibrium of ship,
// lines, fenders and dolphins; the tangent stiffness assembled as a sparse matrix and condensed
// to the ship's 6x6 mooring stiffness; hydrostatics; the pretension inverse problem; tide and
// loading studies (Table B.1).
//
// Generalised coordinates u = [X1, X2, X3 of the CoG relative to its reference berth position
// (m), roll, pitch, yaw (rad, R = Rz Ry Rx), then per dolphin its horizontal head displacement
// (dX1, dX2) (m)]. Generalised forces are forces (N) and moments about the CoG (N m) in earth
// axes, and the horizontal forces on each dolphin head (N). Stiffness K = -dF/du.
#pragma once

#include <Eigen/Sparse>
#include <string>
#include <vector>

#include "moorspec/core/diagnostics.hpp"
#include "moorspec/mooring/design.hpp"
#include "moorspec/mooring/line_law_table.hpp"

namespace moorspec {

/// The environment of one static case.
struct BerthCondition {
  double water_level_m = 0.0;  // still-water level relative to chart datum
  double loading_pct = 50.0;   // 0 = ballast, 100 = laden
  Vec6 external_force = Vec6::Zero();  // constant force [N] and moment about the CoG [N m], earth axes
};

/// Rigid-body mass matrix about the CoG [kg, kg m^2] (diagonal: m, m, m, m kxx^2, m kyy^2, m kzz^2).
Mat6 rigid_body_mass(const LoadingCondition& c);

/// Hydrostatic restoring matrix about the CoG [N/m, N, N m/rad]:
/// C33 = rho g Aw, C35 = C53 = -rho g Aw (x_F - x_G), C44 = rho g V GM, C55 = rho g V GML.
/// (Report eq. B.3 omits g and approximates C55 by -kyy^2 rho A_s: both corrected here.)
Mat6 hydrostatic_stiffness(const LoadingCondition& c, double rho_kg_m3, double g_m_s2 = units::gravity_m_s2);

/// Report eq. B.3 exactly as printed (k33 = rho A_s, k44 = rho V GM, k55 = kyy^2 rho A_s; signs made
/// positive, no g), for comparison only.
Mat6 hydrostatic_stiffness_report_b3(const LoadingCondition& c, double rho_kg_m3);

struct LineState {
  int id = 0;
  std::string group;
  double tension_N = 0.0;
  double distance_m = 0.0;          // fairlead-hook distance
  double unstretched_length_m = 0.0;
  double axial_stiffness_N_m = 0.0;  // dT/dD of the line alone
  double horizontal_angle_deg = 0.0; // angle of the line's plan projection with the ship's x axis
  double vertical_angle_deg = 0.0;   // angle below the horizontal from fairlead to hook
  double utilisation_pct_mbl = 0.0;
  double utilisation_pct_wll = 0.0;  // tension / working load limit of the governing segment (MEG4)
  bool slack = false;
  Vec3 fairlead_m = Vec3::Zero(), hook_m = Vec3::Zero();  // earth frame
  /// dT/du_ship [N/m, N/rad] with the dolphins condensed (their quasi-static deflection included).
  Vec6 tension_jacobian = Vec6::Zero();
  /// dD/du_ship [-, m/rad]: the fairlead-hook distance per unit ship motion, dolphins condensed
  /// (tension_jacobian = axial_stiffness_N_m * distance_jacobian).
  Vec6 distance_jacobian = Vec6::Zero();
};

struct FenderState {
  std::string id;
  double deflection_m = 0.0;
  double force_N = 0.0;
  double stiffness_N_m = 0.0;
  bool in_contact = false;
  double friction_capacity_N = 0.0;   // mu R: available shear (not in the static balance)
  double utilisation_pct_rated = 0.0;
  Vec6 force_jacobian = Vec6::Zero();  // dR/du_ship with the dolphins condensed
  Vec6 deflection_jacobian = Vec6::Zero();  // d(deflection)/du_ship [-, m/rad], dolphins condensed
};

/// Standard deviations of the element coordinates (fairlead-hook distance of each line, deflection
/// of each fender) [m] under which the model's element laws are replaced by their Gaussian
/// expectations (equivalent linearisation, mooring/gaussian_linearisation.hpp): the tangent of
/// every element is E[dF/dx] and, with `expected_forces`, its force E[F(x)] (the equilibrium then
/// includes the mean offset shift of the non-linear laws). Empty lists or zeros: the laws
/// themselves (tangent linearisation at the mean).
struct ElementMotionStd {
  std::vector<double> line_distance_m;     ///< per line of the model [m]
  std::vector<double> fender_deflection_m; ///< per fender of the design [m]
  bool expected_forces = true;
  /// The lines' expectations through a LineLawTable per line (within 1e-10 MBL of the Newton
  /// law; built by MooringModel::set_element_std and reused while the lines keep their segments)
  /// instead of a Newton solve per quadrature node; false: the Newton law (for comparison).
  bool tabulated_line_laws = true;
};

struct StaticOptions {
  int max_iterations = 200;
  double force_tolerance_N = 0.5;        // on every generalised force component (moments / 100 m)
  double step_tolerance_m = 1e-9;
  bool include_hydrostatics = true;
  bool check_line_lengths = true;        // reject lines that cannot reach their hooks (bad input)
  /// True when every field is usable; otherwise false with "Struct::field = value: rule" in
  /// *why (if non-null). The entry points taking these options call it (core/option_check.hpp).
  bool is_valid(std::string* why) const;
};

struct Equilibrium {
  BerthCondition condition;
  LoadingCondition loading;
  Vec6 displacement = Vec6::Zero();     // ship CoG displacement and rotations from the reference
  Eigen::VectorXd dolphin_displacement_m;  // (dX1, dX2) per dolphin
  std::vector<LineState> lines;
  std::vector<FenderState> fenders;
  Mat6 mooring_stiffness = Mat6::Zero();       // lines + fenders + dolphins, condensed, incl. geometric terms
  Mat6 mooring_stiffness_b4 = Mat6::Zero();    // report eq. B.4/B.5 (axial line stiffness, fenders in y)
  Mat6 hydrostatic_stiffness = Mat6::Zero();
  Mat6 mass = Mat6::Zero();
  Mat6 added_mass_estimate = Mat6::Zero();
  int iterations = 0;
  double residual_norm = 0.0;
  /// Smallest eigenvalue of the symmetric part of the scaled total stiffness (mooring +
  /// hydrostatics, condensed; rotations as forces at 100 m) [N/m]; negative: an unstable
  /// equilibrium (a fender on the falling branch of a buckling curve), warned as
  /// `equilibrium_unstable`.
  double min_stiffness_eigenvalue_N_m = 0.0;
  bool stable = true;
  Eigen::VectorXd state;                 // full generalised displacement u (ship + dolphins)
  Diagnostics warnings;
};

/// The non-linear static model of one berth condition. Holds its own copy of the lines so that
/// line lengths can be changed (pretension inverse problem) without touching the design.
class MooringModel {
 public:
  MooringModel(const Design& design, const BerthCondition& condition);
  /// The model keeps a reference to the design: a temporary would dangle.
  MooringModel(Design&&, const BerthCondition&) = delete;

  const Design& design() const { return *design_; }
  const BerthCondition& condition() const { return condition_; }
  const LoadingCondition& loading() const { return loading_; }
  std::vector<MooringLine>& lines() { return lines_; }
  const std::vector<MooringLine>& lines() const { return lines_; }
  int dof_count() const { return 6 + 2 * static_cast<int>(design_->jetty.dolphins.size()); }

  /// CoG reference position in the earth frame [m]: berth placement, floating at the water level.
  Vec3 reference_cog_m() const { return cog0_; }
  /// Fairlead of line i in the ship frame (origin at the CoG) [m].
  Vec3 fairlead_ship_frame(int line_index) const;

  /// Generalised forces F(u) [N, N m]; fills the sparse tangent K = -dF/du when requested.
  Eigen::VectorXd forces(const Eigen::VectorXd& u, Eigen::SparseMatrix<double>* tangent = nullptr,
                         bool include_hydrostatics = true) const;

  /// Per-line and per-fender state at u (no Jacobians).
  std::vector<LineState> line_states(const Eigen::VectorXd& u) const;
  std::vector<FenderState> fender_states(const Eigen::VectorXd& u) const;

  /// Checks that every line reaches its hook without exceeding its MBL with the ship at state u
  /// (generalised displacements, m and rad; nullptr: the reference position); throws InputError
  /// naming the line, its length and the strain it would need.
  void check_line_lengths(const Eigen::VectorXd* u = nullptr) const;

  /// Equivalent linearisation of the element laws (see ElementMotionStd); sizes must match the
  /// lines and fenders (ModelError otherwise), values finite and >= 0. With
  /// `tabulated_line_laws` and a line std > 0, tabulates every line whose table is missing or no
  /// longer matches its segments (LineLawTable::tabulates), so the passes of a fixed point and the
  /// sea states of one model build them once.
  void set_element_std(ElementMotionStd element_std);
  const ElementMotionStd& element_std() const { return element_std_; }
  /// The line laws set_element_std tabulated, one per line in the order of lines(); nullptr
  /// before it needed them or when a line's segments changed since (e.g. for
  /// response::ElementLawEvaluation::line_laws).
  const std::vector<LineLawTable>* line_law_tables() const;
  /// Tension [N] of line i at distance D [m] and its stiffness dT/dD [N/m], under the element std.
  double line_tension(std::size_t line_index, double distance_m, double* stiffness_N_m) const;
  /// Reaction [N] of fender i at a deflection [m] and its stiffness [N/m], under the element std.
  double fender_reaction(std::size_t fender_index, double deflection_m, double* stiffness_N_m) const;

 private:
  const Design* design_;
  BerthCondition condition_;
  LoadingCondition loading_;
  Mat6 hydrostatic_;
  Vec3 cog0_;
  std::vector<MooringLine> lines_;
  ElementMotionStd element_std_;
  std::vector<LineLawTable> line_laws_;  // set_element_std: per line, or empty
};

/// Newton equilibrium of the full non-linear model (lines tension-only, fenders compression-only).
/// Throws ModelError for an unrestrained degree of freedom (named) or non-convergence (naming slack
/// lines and fenders out of contact).
Equilibrium solve_equilibrium(const MooringModel& model, const StaticOptions& options = {},
                              const Eigen::VectorXd* initial_state = nullptr);

/// Condenses the dolphin degrees of freedom of a global tangent (sparse Cholesky, CHOLMOD):
/// K_ss - K_sd K_dd^-1 K_ds. Returns the 6x6 ship stiffness and fills T = -K_dd^-1 K_ds (the
/// dolphin displacements per unit ship displacement) when requested.
Mat6 condense_dolphins(const Eigen::SparseMatrix<double>& K, Eigen::MatrixXd* dolphin_response = nullptr);

struct PretensionResult {
  std::vector<double> free_length_m;  // per line (NaN for lines without a target)
  double max_error_N = 0.0;
  int iterations = 0;
  Diagnostics warnings;
};

/// The inverse problem the report's users solve by hand: set the free segment of every line with a
/// pretension target so that, at the design's pretension reference state, the equilibrium tensions
/// equal the targets (damped Gauss-Newton on the lengths with analytic sensitivities). Modifies
/// the design's lines.
PretensionResult set_lengths_from_pretension(Design& design, const StaticOptions& options = {});

/// Natural periods [s] per mode (surge..yaw order: each eigenmode assigned to the degree of freedom
/// that dominates its kinetic energy) of (M + A) x'' + (K + C) x = 0. Modes without stiffness: inf.
Vec6 natural_periods_s(const Mat6& mass_plus_added, const Mat6& stiffness, std::vector<std::string>* notes = nullptr);

struct TideRow {
  double water_level_m = 0.0;
  double loading_pct = 0.0;
  std::vector<double> delta_tension_N;  // per line, relative to the reference state
  Vec6 displacement = Vec6::Zero();
  Diagnostics warnings;
};

/// The method of Table B.1: line-force changes per leg for water-level and loading changes relative
/// to the pretension reference state (line lengths fixed at that state). One outcome per
/// (level, loading) pair, levels outermost: a case whose equilibrium fails (no convergence, a draft
/// deeper than the water, ...) keeps its failure and the study goes on. The reference state itself
/// must solve (ModelError otherwise: nothing to compare with).
std::vector<CaseOutcome<TideRow>> tide_study(const Design& design_with_lengths, const std::vector<double>& levels_m,
                                             const std::vector<double>& loadings_pct,
                                             const StaticOptions& options = {});

}  // namespace moorspec

namespace moorspec {

/// A reference table of line-force changes (e.g. the report's Table B.1), read from JSON:
/// {"reference": {"water_level_m", "loading_pct"}, "rows": [{"case", "water_level_m", "loading_pct",
/// "delta_tension_t": [per line]}]}.
struct TideReferenceTable {
  std::string source;
  PretensionReference reference;
  struct Row {
    std::string name;
    double water_level_m = 0.0, loading_pct = 0.0;
    std::vector<double> delta_tension_N;
  };
  std::vector<Row> rows;
};
TideReferenceTable load_tide_reference(const std::string& path);

struct TideComparison {
  std::vector<TideReferenceTable::Row> reference, model;  // same layout
  double rms_error_t = 0.0, max_abs_error_t = 0.0, sum_squared_error_t2 = 0.0;
  double reference_k66_N_m_rad = 0.0;  // mooring yaw stiffness at the reference state
  Diagnostics warnings;
};

/// Runs the tide study at the table's cases and compares per leg (errors in tonnes-force).
TideComparison compare_tide_table(const Design& design_with_lengths, const TideReferenceTable& table,
                                  const StaticOptions& options = {});

}  // namespace moorspec
