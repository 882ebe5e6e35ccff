// Constant-panel source method for the linear radiation and diffraction problems (bem module).
//
// Formulation (docs/panel-method.md). Time factor e^{+i omega t} (WAMIT). The potential is a
// source distribution over the mean wetted surface S of the body,
//     phi(x) = int_S sigma(xi) G(x, xi) dS(xi),
// with G the free-surface Green function (green_function.hpp, G ~ 1/r). With n the unit normal out
// of the body INTO the fluid (Mesh convention) the Neumann condition at a collocation point
// (panel centroid) on the fluid side is
//     -2 pi sigma(x) + PV int_S sigma(xi) dG/dn_x(x, xi) dS = V_n(x).
// Radiation, mode j = 1..6 per unit velocity: V_n = n_j, (n_1..n_3) = n, (n_4..n_6) = (x - x_ref) x n.
// Diffraction: V_n = -d phi_0/dn with the incident potential per unit amplitude
//     phi_0 = (i g / omega) cosh k(z + h)/cosh kh e^{-i k (x cos beta + y sin beta)}   (e^{kz} deep).
// Loads (p = -rho i omega phi, F_k = -int p n_k dS):
//     A_kj - (i/omega) B_kj  =  -rho int_S phi_j n_k dS
//     X_k  = i omega rho int_S (phi_0 + phi_7) n_k dS                       (pressure integration)
//     X_k  = i omega rho int_S (phi_0 n_k - phi_k d phi_0/dn) dS            (Haskind, notes sec. 6)
// X is per unit wave amplitude, phase relative to the incident elevation at x = y = 0.
//
// Influence coefficients: each Rankine image of G is integrated exactly over the image of the
// source panel (panel_integrals.hpp); the smooth regular part is integrated with one point, or with
// the panel's Gauss points when the field point is close to the panel or its free-surface image.
// A y-symmetric mesh (half hull y <= 0) gives two half-size systems (symmetric, antisymmetric).
// One dense complex LU per parity and frequency serves 6 radiation + N_beta diffraction problems.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "moorspec/bem/green_function.hpp"
#include "moorspec/bem/mesh.hpp"
#include "moorspec/bem/panel_integrals.hpp"
#include "moorspec/core/core.hpp"

namespace moorspec::bem {

struct PanelSolverOptions {
  double rho_kg_m3 = units::rho_seawater_kg_m3;
  double gravity_m_s2 = units::gravity_m_s2;
  /// Point about which moments and rotational modes are taken [m] (body frame).
  Vec3 reference_point_m = Vec3::Zero();
  /// Wave headings beta [rad] of the diffraction problems (direction of propagation from +x).
  std::vector<double> headings_rad;
  /// Solve the diffraction problems (pressure-integration X). Haskind X is always computed.
  bool solve_diffraction = true;
  /// Where exact Rankine integration gives way to quadrature / monopole.
  PanelIntegralOptions integrals;
  /// The regular part is integrated at the panel's Gauss points (instead of its centroid) when the
  /// field point lies within this many source-panel diameters of the source centroid or of its
  /// free-surface image (logarithmic behaviour of G near the free surface).
  double regular_quadrature_within_diameters = 2.0;
  /// Irregular-frequency removal (docs/panel-method.md, "Irregular-frequency removal"): an
  /// interior free-surface lid, flat panels on z = 0 inside the waterline (lid_mesh.hpp), with the
  /// same symmetric_y as the hull mesh. Sources are also placed on the lid, whose rows require
  /// the interior flow to have no vertical velocity under the lid, d phi/dz(0-) = 0, i.e.
  /// 4 pi sigma + K int sigma G dS = 0 at the lid centroids (extended boundary condition).
  /// Empty (the default): no lid, the plain source method, results bit-identical to before.
  Mesh lid;

  /// True when every field is usable; otherwise false with "Struct::field = value: rule" in
  /// *why (if non-null). The entry points taking these options call it (core/option_check.hpp).
  bool is_valid(std::string* why) const;
};

/// Results at one frequency. Matrices in SI, modes surge, sway, heave, roll, pitch, yaw.
struct FrequencyResult {
  double omega_rad_s = 0.0;
  double wavenumber_rad_m = 0.0;
  double depth_m = 0.0;                       // +inf for deep water
  Mat6 added_mass = Mat6::Zero();             // A_kj [kg, kg m, kg m^2]
  Mat6 damping = Mat6::Zero();                // B_kj [N s/m, N s, N m s] (0 for the Rankine limits)
  std::vector<double> headings_rad;
  std::vector<Vec6c> excitation_diffraction;  // X_k(beta) per unit amplitude [N/m, N m/m]
  std::vector<Vec6c> excitation_haskind;      // same from the radiation potentials
  /// Radiation potentials per unit velocity phi_j [m^2/s / (m/s)] = [m] at the centroid of every
  /// panel of the full body (the stored half first, then its mirror images), 6 columns.
  Eigen::Matrix<Complex, Eigen::Dynamic, 6> radiation_potential_m;
  /// Source strengths sigma (phi = int sigma G dS) on the full body, same panel order: 6 radiation
  /// columns (per unit velocity, [-]) then one per diffraction heading (per unit amplitude [1/s]).
  /// With a lid (PanelSolverOptions::lid) the full lid's strengths follow the body rows (stored
  /// half, then mirror). Used by the far-field (Kochin) post-processing.
  Eigen::Matrix<Complex, Eigen::Dynamic, Eigen::Dynamic> source_strength;
  double assembly_s = 0.0, factorization_s = 0.0, total_s = 0.0;  // wall time [s]
};

/// Memory [bytes] of the dense influence matrices S and D for `unknowns` panels per system (hull
/// plus lid, stored half with y-symmetry: two parity systems). The constructor refuses a mesh
/// whose matrices exceed 80 % of physical_memory_bytes() (ModelError with the number).
double dense_system_bytes(std::size_t unknowns, bool symmetric_y);
/// Physical memory of this machine [bytes] (sysconf), 8 GB when unknown.
double physical_memory_bytes();

class PanelSolver {
 public:
  /// Prepares the flat panels of `mesh`. Throws InputError-free ModelError for an empty or
  /// degenerate mesh or invalid options.
  PanelSolver(const Mesh& mesh, PanelSolverOptions options);

  /// Solves radiation (and diffraction) at the frequency of `green` (omega, k, h from it).
  /// For pure-Rankine limits (no regular part) only A is meaningful (B = 0, no X).
  FrequencyResult solve(const GreenFunction& green) const;

  /// Haskind exciting force for any heading beta [rad] from a solved frequency [N/m, N m/m].
  Vec6c haskind_excitation(const FrequencyResult& result, double heading_rad) const;

  /// Far-field wave elevation amplitude a(theta) of problem `column` (0..5: radiation mode per unit
  /// velocity [m / (m/s)], 6 + b: diffraction at heading b per unit amplitude [-]):
  ///   eta(r, theta) ~ a(theta) e^{-i k r} / sqrt(k r)   (r -> inf, e^{+i omega t}),
  /// from the far field of the source distribution, G ~ 2 pi C0 cosh k(z+h) cosh k(zeta+h)
  /// (-i) H0^(2)(k R) (John 1950; notes/finite-depth-bem.md sec. 3, conjugated).
  Complex far_field_elevation(const FrequencyResult& result, int column, double theta_rad) const;

  /// Far-field elevation a(theta) and its derivative da/dtheta [-, 1/rad] at every angle of
  /// `theta_rad` for the combination sum_c column_weights[c] * (problem c) of the solved problems
  /// (columns as in far_field_elevation; weights sized source_strength.cols()). One pass over the
  /// panels per angle; used by the mean-drift post-processing (mean_drift.hpp).
  void far_field_pattern(const FrequencyResult& result, const Eigen::VectorXcd& column_weights,
                         const std::vector<double>& theta_rad, std::vector<Complex>& elevation,
                         std::vector<Complex>& elevation_derivative) const;

  /// Potential phi [m^2/s per unit of the weights] and fluid velocity grad(phi) [m/s per unit]
  /// at the centroid of every panel of the full body (fluid side; stored half, then mirror) of
  /// the combination phi = sum_c column_weights[c] phi_c of the solved disturbance potentials
  /// (radiation per unit velocity, scattering per unit amplitude; the incident wave is NOT
  /// included). `green` must be the Green function `result` was solved with. Costs one more pass
  /// of N_full^2 kernel evaluations (a post-processing step for near-field drift, not part of
  /// solve()).
  struct BodyFlow {
    Eigen::VectorXcd potential;                          ///< [m^2/s]
    Eigen::Matrix<Complex, Eigen::Dynamic, 3> velocity;  ///< [m/s]
  };
  BodyFlow body_flow(const GreenFunction& green, const FrequencyResult& result,
                     const Eigen::VectorXcd& column_weights) const;

  /// Panels of the full hull (stored half, then mirror images; no lid), in the order of the
  /// FrequencyResult rows.
  std::vector<FlatPanel> full_body_panels() const;
  /// Generalised normals (n, (x - x_ref) x n) at the full-body centroids (same order).
  const std::vector<Vec6>& full_generalised_normals() const { return full_generalised_normal_; }

  /// Number of panels of the full body (twice the stored ones for a y-symmetric mesh).
  int full_panel_count() const { return static_cast<int>(full_centroid_.size()); }
  /// Number of lid panels of the full lid (0 without irregular-frequency removal).
  int full_lid_panel_count() const { return static_cast<int>(full_lid_centroid_.size()); }
  /// Unknowns per linear system (hull plus lid panels stored).
  int system_size() const { return static_cast<int>(panels_.size()); }
  const PanelSolverOptions& options() const { return options_; }

 private:
  PanelSolverOptions options_;
  bool symmetric_ = false;
  int n_body_ = 0;                  // stored hull panels; panels_[n_body_..] are lid panels
  std::vector<FlatPanel> panels_;   // stored panels (the half for a symmetric mesh), hull then lid
  std::vector<FlatPanel> mirrors_;  // their y-mirror images (symmetric mesh only)
  // Full-body collocation data: centroid, unit normal, area, generalised normals n_1..n_6.
  std::vector<Vec3> full_centroid_, full_normal_;
  std::vector<double> full_area_;
  std::vector<Vec6> full_generalised_normal_;
  std::vector<Vec3> full_lid_centroid_;  // full lid (stored half, then mirror)
  std::vector<double> full_lid_area_;
};

/// Incident potential per unit amplitude and its gradient at x [m] (WAMIT convention, see above).
/// depth_m = +inf for deep water. phi0 [m^2/s], gradient [m/s].
void incident_potential(const Vec3& x_m, double omega_rad_s, double wavenumber_rad_m, double depth_m,
                        double heading_rad, double gravity_m_s2, Complex& phi0, Vec3c& gradient);

/// Group velocity c_g [m/s] of the propagating mode (deep water when depth is +inf).
double group_velocity_m_s(double omega_rad_s, double wavenumber_rad_m, double depth_m);

}  // namespace moorspec::bem
