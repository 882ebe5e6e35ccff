// Panel method against WAMIT's own truncated cylinder (WEC-Sim example: WAMIT 7.2 low order,
// R 0.35 m, T 0.63 m, h 3 m, GRAV 9.81, IRR = 1, 1008 hull panels, 48 around the waterline;
// ../shared/data/wamit/wecsim-cylinder-h3/README.txt) and against a second, semi-analytic method,
// the matched eigenfunction expansion (test::CylinderEigenfunctionSolution, bem_test_meshes.hpp).
// Moments about the body origin on the waterline (WAMIT XBODY = 0; A15 < 0 in cyl.1 confirms it).
//
// Tolerances come from the measured study (tools/study_wamit_cylinder.cpp, docs/panel-method.md
// sec. 4 and 8):
//  - eigenfunction expansion vs WAMIT: <= 2.7 % (A55), 1.2 % (A33): WAMIT's own discretisation
//    error on 1008 panels (our constant panels err by 2-3 % at that count); 60 vs 120 modes changes
//    the expansion by <= 0.15 % (A33) -> 3.5 %.
//  - panel method, first-order Richardson from 240/960 full panels vs the expansion at omega 1 and
//    4 rad/s: <= 0.85 % (B15 at 1 rad/s; A33, A55, A15, B55, |X5| <= 0.5 %); the three-mesh study
//    shows order 0.8-1.0 for A, B (order 2 for |X3|) -> 1 %.
//  - with the lid at the heave irregular frequency (omega 8.2 rad/s): 960 -> 3840 panels moves
//    |X3| by 5.5 % and B33 by 7 %, WAMIT and the expansion differ by 4 % / 10 % -> 12 %; without the
//    lid |X3| is 3.7 times too large on the same mesh (checked to fail).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

#include "bem_test_meshes.hpp"
#include "moorspec/bem/green_finite_depth.hpp"
#include "moorspec/bem/lid_mesh.hpp"
#include "moorspec/bem/panel_solver.hpp"
#include "moorspec/hydro/wamit.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::bem;

namespace {

constexpr double kRadius = 0.35, kDraft = 0.63, kDepth = 3.0, kG = 9.81;  // GRAV of the WAMIT run
const double kRho = units::rho_seawater_kg_m3;

// Tolerances (origins in the header; measured values: build/test_bem_wamit_cylinder -s on
// 2026-12-25, worst over each loop).
// WAMIT's own discretisation error on its 1008 panels (header: the expansion is within 2.7 % of
// WAMIT, 60 vs 120 modes 0.15 %): expansion and panel method vs WAMIT (measured 2.95 % and 2.5 %).
constexpr double kVersusWamitRel = 0.035;
// First-order Richardson (240/960 panels) vs the eigenfunction expansion (measured 0.85 %, B at
// 1 rad/s).
constexpr double kRichardsonVersusExpansionRel = 0.01;
// X phase vs WAMIT (cyl.3 prints 7 digits): the "whole-degree class" bound of the header, a
// discretisation allowance (measured 0.26 deg). No derivation of 1 deg.
constexpr double kWamitPhaseAbs_deg = 1.0;
// Heave at the irregular frequency with the lid (960 -> 3840 panels moves |X3| by 5.5 %, B33 by 7 %;
// measured 9.5 %, Haskind vs pressure |X3|).
constexpr double kLidIrregularFrequencyRel = 0.12;
// Pitch with the lid, far from its own irregular frequency: 960-panel discretisation plus WAMIT's
// (measured 2.7 %).
constexpr double kLidPitchVersusWamitRel = 0.035;
// Without the lid |X3| is 3.7 times WAMIT's at 8.2 rad/s (header; measured 3.74); the check asks
// for 2.
constexpr double kNoLidFailureFactorMin = 2.0;
// README volume 0.24176 m^3 (5 digits, 2e-5) against our 48-gon mesh (measured 2.5e-6).
constexpr double kReadmeVolumeRel = 2e-4;
// omega_irr typed as 8.21 rad/s: one unit of the last digit (measured 1.4e-3 off).
constexpr double kTypedTwoDecimalsAbs_rad_s = 0.01;
// cyl.1 frequencies are found by value: its periods are printed to 7 digits, far inside 1e-4 rad/s.
constexpr double kFrequencyLookupAbs_rad_s = 1e-4;

const HydroDatabase& wamit_cylinder() {
  static const HydroDatabase db = [] {
    wamit::ReadOptions o;
    o.g_m_s2 = kG;
    return wamit::read_database(test::shared_data("wamit/wecsim-cylinder-h3/cyl"), o);
  }();
  return db;
}

std::size_t wamit_index(double omega) {
  const auto& w = wamit_cylinder().omega_rad_s;
  for (std::size_t i = 0; i < w.size(); ++i)
    if (std::abs(w[i] - omega) < kFrequencyLookupAbs_rad_s) return i;
  FAIL("omega " << omega << " not in cyl.1");
  return 0;
}

PanelSolverOptions solver_options(const Mesh& hull, bool lid) {
  PanelSolverOptions o;
  o.gravity_m_s2 = kG;
  o.headings_rad = {0.0};
  if (lid) o.lid = make_lid_mesh(hull);
  return o;
}

FrequencyResult solve(const PanelSolver& s, double omega) {
  FiniteDepthGreenOptions g;
  g.gravity_m_s2 = kG;
  return s.solve(FiniteDepthGreenFunction(omega, kDepth, g));
}

// |X_k| [N/m, N m/m] from B_kk by Haskind-Newman for an axisymmetric body:
// B33 = k |X3|^2/(4 rho g c_g), B11 = k |X1|^2/(8 rho g c_g) (X1 ~ cos theta), pitch like surge.
double haskind_modulus(double b_kk, int mode, double omega) {
  const double k = propagating_wavenumber_rad_m(omega * omega / kG, kDepth);
  const double factor = mode == 2 ? 4.0 : 8.0;
  return std::sqrt(factor * kRho * kG * group_velocity_m_s(omega, k, kDepth) * b_kk / k);
}

double rel(double value, double reference) { return std::abs(value / reference - 1.0); }

}  // namespace

TEST_CASE("WAMIT cylinder: mesh and eigenfunction expansion reproduce WAMIT cyl.1 / cyl.3", "[bem][wamit]") {
  const Mesh hull = test::truncated_cylinder_mesh(kRadius, kDraft, 24, 12, 8, true);
  // The 48-gon waterline of WAMIT's mesh: same displaced volume (README 0.24176 m^3).
  CHECK(test::mesh_volume_m3(hull) == Approx(0.24176).epsilon(kReadmeVolumeRel));
  const HydroDatabase& db = wamit_cylinder();
  // Reference point on the waterline: surge-pitch coupling A15 < 0 (force below the origin).
  CHECK((*db.added_mass_infinite_frequency)(0, 4) < 0.0);

  const test::CylinderEigenfunctionSolution eem(kRadius, kDraft, kDepth, 60);
  for (double omega : {2.0, 5.0}) {
    const std::size_t i = wamit_index(omega);
    const test::EigenfunctionResult r = eem.solve(omega, kG);
    for (auto [k, j] : {std::pair{0, 0}, {2, 2}, {4, 4}, {3, 3}, {0, 4}, {1, 3}}) {
      const double a = r.added_mass_over_rho(k, j) * kRho, b = r.damping_over_rho_omega(k, j) * kRho * omega;
      INFO("omega " << omega << " A" << k + 1 << j + 1 << " " << a << " WAMIT " << db.added_mass[i](k, j) << "; B " << b
                    << " WAMIT " << db.radiation_damping[i](k, j));
      CHECK(rel(a, db.added_mass[i](k, j)) < kVersusWamitRel);
      CHECK(rel(b, db.radiation_damping[i](k, j)) < kVersusWamitRel);
    }
    const Vec6c x = db.excitation_at(omega, 0.0);
    for (int k : {0, 2, 4}) {
      const double xh = haskind_modulus(r.damping_over_rho_omega(k, k) * kRho * omega, k, omega);
      INFO("omega " << omega << " |X" << k + 1 << "| Haskind(EEM) " << xh << " WAMIT " << std::abs(x[k]));
      CHECK(rel(xh, std::abs(x[k])) < kVersusWamitRel);
    }
  }
  const test::EigenfunctionResult inf = eem.solve(std::numeric_limits<double>::infinity(), kG);
  for (int k : {0, 2, 4})
    CHECK(rel(inf.added_mass_over_rho(k, k) * kRho, (*db.added_mass_infinite_frequency)(k, k)) < kVersusWamitRel);
}

TEST_CASE("WAMIT cylinder: rotational modes of the panel method agree with both references", "[bem][wamit]") {
  // Corner-graded meshes 240 and 960 full panels (the second has WAMIT's 48-gon); first-order
  // Richardson 2 f_fine - f_coarse. X phases against WAMIT (whole-degree class: 1 deg).
  const Mesh coarse_hull = test::truncated_cylinder_mesh(kRadius, kDraft, 12, 6, 4, true);
  const Mesh fine_hull = test::truncated_cylinder_mesh(kRadius, kDraft, 24, 12, 8, true);
  const PanelSolver coarse(coarse_hull, solver_options(coarse_hull, false));
  const PanelSolver fine(fine_hull, solver_options(fine_hull, false));
  const test::CylinderEigenfunctionSolution eem(kRadius, kDraft, kDepth, 60);
  const HydroDatabase& db = wamit_cylinder();
  for (double omega : {1.0, 4.0}) {
    const FrequencyResult rc = solve(coarse, omega), rf = solve(fine, omega);
    const test::EigenfunctionResult e = eem.solve(omega, kG);
    const std::size_t i = wamit_index(omega);
    for (auto [k, j] : {std::pair{4, 4}, {3, 3}, {0, 4}, {2, 2}}) {
      const double a = 2 * rf.added_mass(k, j) - rc.added_mass(k, j);
      const double b = 2 * rf.damping(k, j) - rc.damping(k, j);
      const double a_eem = e.added_mass_over_rho(k, j) * kRho, b_eem = e.damping_over_rho_omega(k, j) * kRho * omega;
      INFO("omega " << omega << " A" << k + 1 << j + 1 << " " << rc.added_mass(k, j) << " " << rf.added_mass(k, j)
                    << " -> " << a << " EEM " << a_eem << " WAMIT " << db.added_mass[i](k, j));
      INFO("B" << k + 1 << j + 1 << " " << rc.damping(k, j) << " " << rf.damping(k, j) << " -> " << b << " EEM "
               << b_eem << " WAMIT " << db.radiation_damping[i](k, j));
      CHECK(rel(a, a_eem) < kRichardsonVersusExpansionRel);
      CHECK(rel(b, b_eem) < kRichardsonVersusExpansionRel);
      CHECK(rel(a, db.added_mass[i](k, j)) < kVersusWamitRel);
      CHECK(rel(b, db.radiation_damping[i](k, j)) < kVersusWamitRel);
    }
    const Vec6c x_ref = db.excitation_at(omega, 0.0);
    for (int k : {0, 4}) {
      const double x = 2 * std::abs(rf.excitation_diffraction[0][k]) - std::abs(rc.excitation_diffraction[0][k]);
      const double x_eem = haskind_modulus(e.damping_over_rho_omega(k, k) * kRho * omega, k, omega);
      INFO("omega " << omega << " |X" << k + 1 << "| -> " << x << " EEM " << x_eem << " WAMIT " << std::abs(x_ref[k]));
      CHECK(rel(x, x_eem) < kRichardsonVersusExpansionRel);
      CHECK(rel(x, std::abs(x_ref[k])) < kVersusWamitRel);
      CHECK(std::abs(std::arg(rf.excitation_diffraction[0][k] / x_ref[k])) * 180 / units::pi < kWamitPhaseAbs_deg);
    }
  }
}

TEST_CASE("WAMIT cylinder: heave at and below the irregular frequency needs the lid", "[bem][wamit][lid]") {
  // First interior Dirichlet eigenvalue (m = 0): K = (j01/R) coth(j01 T/R) = 6.873 1/m,
  // omega = sqrt(K g) = 8.21 rad/s; WAMIT removed it (IRR = 1). Values here are small (kR 2.1-2.4,
  // |X3| ~ 0.4 % of C33), which makes them a sharp test of the short-wave solution.
  const double j01 = 2.404825557695773;
  const double omega_irr = std::sqrt(j01 / kRadius / std::tanh(j01 * kDraft / kRadius) * kG);
  CHECK(omega_irr == Approx(8.21).margin(kTypedTwoDecimalsAbs_rad_s));
  const Mesh hull = test::truncated_cylinder_mesh(kRadius, kDraft, 24, 12, 8, true);
  const PanelSolver plain(hull, solver_options(hull, false)), lidded(hull, solver_options(hull, true));
  const test::CylinderEigenfunctionSolution eem(kRadius, kDraft, kDepth, 60);
  const HydroDatabase& db = wamit_cylinder();
  for (double omega : {7.6, 8.2}) {
    const FrequencyResult r = solve(lidded, omega);
    const std::size_t i = wamit_index(omega);
    const double b33_eem = eem.solve(omega, kG).damping_over_rho_omega(2, 2) * kRho * omega;
    const double x3 = std::abs(r.excitation_diffraction[0][2]);
    const double x3_wamit = std::abs(db.excitation_at(omega, 0.0)[2]);
    const double x3_eem = haskind_modulus(b33_eem, 2, omega);
    INFO("omega " << omega << " lid: B33 " << r.damping(2, 2) << " EEM " << b33_eem << " WAMIT "
                  << db.radiation_damping[i](2, 2) << "; |X3| " << x3 << " Haskind " << std::abs(r.excitation_haskind[0][2])
                  << " EEM " << x3_eem << " WAMIT " << x3_wamit);
    CHECK(rel(r.damping(2, 2), db.radiation_damping[i](2, 2)) < kLidIrregularFrequencyRel);
    CHECK(rel(r.damping(2, 2), b33_eem) < kLidIrregularFrequencyRel);
    CHECK(rel(x3, x3_wamit) < kLidIrregularFrequencyRel);
    CHECK(rel(x3, x3_eem) < kLidIrregularFrequencyRel);
    CHECK(rel(std::abs(r.excitation_haskind[0][2]), x3) < kLidIrregularFrequencyRel);
    // Pitch, far from its own (m = 1) irregular frequency at 10.4 rad/s: 2 % on this mesh.
    CHECK(rel(r.added_mass(4, 4), db.added_mass[i](4, 4)) < kLidPitchVersusWamitRel);
    CHECK(rel(std::abs(r.excitation_diffraction[0][4]), std::abs(db.excitation_at(omega, 0.0)[4])) < kLidPitchVersusWamitRel);
  }
  // Without the lid the same mesh is far off at the irregular frequency.
  const FrequencyResult r0 = solve(plain, 8.2);
  const double x3_wamit = std::abs(db.excitation_at(8.2, 0.0)[2]);
  INFO("no lid at 8.2 rad/s: |X3| " << std::abs(r0.excitation_diffraction[0][2]) << " WAMIT " << x3_wamit);
  CHECK(std::abs(r0.excitation_diffraction[0][2]) > kNoLidFailureFactorMin * x3_wamit);
}
