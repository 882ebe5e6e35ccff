// Panel solver with the finite-depth wave Green function: WAMIT hemisphere in 50 m, HAMS
// truncated cylinder in 10 m, Haskind-Newman energy identity, reciprocity, Haskind vs pressure X.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "bem_test_meshes.hpp"
#include "raw_numeric_files.hpp"
#include "moorspec/bem/gdf.hpp"
#include "moorspec/bem/green_deep_water.hpp"
#include "moorspec/bem/green_finite_depth.hpp"
#include "moorspec/bem/panel_solver.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::bem;
using test::period_key;
using test::read_dot1;
using test::read_dot3;

namespace {

const double kRho = units::rho_seawater_kg_m3;
const double kG = units::gravity_m_s2;

// Measured values below: build/test_bem_solver_waves -s on 2026-12-18 (worst over the checks).
// WAMIT hemisphere, constant panels converge at first order: the two-mesh Richardson value is held
// tightly, the finer mesh loosely. Measured Richardson 0.56 % (A), 1.25 % (B), 0.66 % (|X|); finer
// mesh 2.3 % (A), 2.9 % (B), 0.64 % (|X|). No derivation of the bounds beyond these.
constexpr double kRichardsonAddedMassRelTol = 0.01;
constexpr double kRichardsonDampingRelTol = 0.015;
constexpr double kRichardsonExcitationRelTol = 0.01;
constexpr double kFineMeshRadiationRelTol = 0.035;
constexpr double kFineMeshExcitationRelTol = 0.02;
// WAMIT prints phases in whole degrees (sphere.out, +-0.5 deg rounding); 1.5 deg leaves 1 deg for the
// solver (measured 0.66 deg).
constexpr double kWamitPhaseAbs_deg = 1.5;
// HAMS on its own 276-panel mesh: measured 1.65 % (A), 1.9 % (B), 1.8 % (|X|) and 0.35 deg
// (phase). Two codes on the same panels; no derivation of 2 % and 1.5 deg.
constexpr double kVersusHamsRelTol = 0.02;
constexpr double kVersusHamsPhaseAbs_deg = 1.5;
// Identities the solver does not impose, on the 48 x 12 x 12 cylinder: energy (measured 1.6 %),
// far-field B (1.5 %), reciprocity (0.32 % of the largest diagonal), Haskind vs pressure X (0.52 of
// the bound, floor 10 % of the largest force). Discretisation level; no derivation of the bounds.
constexpr double kEnergyIdentityRelTol = 0.02;
constexpr double kFarFieldDampingRelTol = 0.02;
constexpr double kReciprocityRel = 0.01;
constexpr double kHaskindVsPressureRelTol = 0.015;
constexpr double kHaskindVsPressureFloorRel = 0.1;
// The A15 coupling checked by reciprocity must not be trivially 0: measured >= 5.8 % of the diagonal.
constexpr double kNonTrivialCouplingMin = 0.02;
// Zero by port-starboard symmetry of the half mesh: round-off only (-s prints 0 to 10 decimals).
constexpr double kSymmetryZeroRel = 1e-8;
constexpr double kMirrorHeadingRel = 1e-9;
// Dispersion relation: Newton stops at 4 eps (dispersion.cpp); measured 0. No derivation of 1e-9.
constexpr double kWavenumberRelTol = 1e-9;
// Capytaine a33 (notes/finite-depth-bem.md sec. 5, printed to 0.001 = 0.07 %): measured 0.59 % and
// 0.22 % (slope); the 0.375 asymptote is leading order only (measured 2.3 %). No derivation of the
// bounds.
constexpr double kVersusCapytaineRelTol = 0.02;
constexpr double kLeadingOrderSlopeRelTol = 0.03;
// Optical theorem with a 180-point periodic trapezoid (spectral): measured 5.6e-6.
constexpr double kOpticalTheoremRelTol = 1e-3;
// Finite depth -> deep water: "vanish (< 0.5 %)" at h/R = 40 (measured 1.9e-5); at h/R = 2 the bed
// must matter (> 5 %; measured 82 %). No derivation of either bound.
constexpr double kDeepLimitRelTol = 0.005;
constexpr double kShallowEffectMin = 0.05;

// One period block of a WAMIT .out file: A(I,J), B(I,J) (divided by rho, rho omega) and the
// diffraction exciting forces |X|/(rho g), phase [deg].
struct WamitOutBlock {
  std::map<int, std::pair<double, double>> ab;  // key 10 I + J
  std::map<int, std::pair<double, double>> x;   // key I -> (mod, phase deg)
};

WamitOutBlock read_wamit_out_period(const std::string& path, const std::string& period_text) {
  std::ifstream in(path);
  REQUIRE(in.good());
  std::string line;
  WamitOutBlock block;
  bool inside = false, in_x = false;
  while (std::getline(in, line)) {
    if (line.find("Wave period (sec) =") != std::string::npos) {
      if (inside) break;
      inside = line.find(period_text) != std::string::npos;
      continue;
    }
    if (!inside) continue;
    if (line.find("DIFFRACTION EXCITING") != std::string::npos) in_x = true;
    std::istringstream s(line);
    if (!in_x) {
      int i, j;
      double a, b;
      if (s >> i >> j >> a >> b) block.ab[10 * i + j] = {a, b};
    } else {
      int i;
      double mod, phase;
      if (s >> i >> mod >> phase) block.x[i] = {mod, phase};
    }
  }
  REQUIRE(!block.ab.empty());
  return block;
}


double phase_deg(const Complex& c) { return std::arg(c) / units::deg; }

}  // namespace

TEST_CASE("WAMIT hemisphere R 5 m in 50 m: A, B, X converge to WAMIT", "[bem][wave]") {
  // sphere.out (WAMIT 6.415, 3943 panels, IRR = 1): body reference point at z = -2 m.
  // Periods away from the first irregular frequency of the hemisphere (~2.5 s). Constant source
  // panels converge at first order (test_bem_solver_limits), so the two-mesh Richardson value is
  // compared tightly and the finer mesh loosely.
  const std::string file = test::shared_data("hydro/wamit_hemisphere_h50/sphere.out");
  PanelSolverOptions options;
  options.headings_rad = {0.0};
  options.reference_point_m = Vec3(0, 0, -2);
  const PanelSolver coarse(test::hemisphere_mesh(5.0, 10, 20, true), options);
  const PanelSolver fine(test::hemisphere_mesh(5.0, 20, 40, true), options);
  for (const auto& [period, text] : {std::pair{5.0, "5.000000E+00"}, std::pair{12.0, "1.200000E+01"}}) {
    const WamitOutBlock ref = read_wamit_out_period(file, text);
    const double omega = 2 * units::pi / period;
    const FiniteDepthGreenFunction green(omega, 50.0);
    const FrequencyResult rc = coarse.solve(green);
    const FrequencyResult rf = fine.solve(green);
    for (int ij : {11, 33, 15}) {
      const int i = ij / 10 - 1, j = ij % 10 - 1;
      const double a_f = rf.added_mass(i, j) / kRho, a_c = rc.added_mass(i, j) / kRho;
      const double b_f = rf.damping(i, j) / (kRho * omega), b_c = rc.damping(i, j) / (kRho * omega);
      const auto [a_ref, b_ref] = ref.ab.at(ij);
      INFO("T " << period << " A" << ij << " " << a_c << " " << a_f << " -> " << 2 * a_f - a_c << " WAMIT " << a_ref
                << "; B" << ij << " " << b_c << " " << b_f << " -> " << 2 * b_f - b_c << " WAMIT " << b_ref);
      CHECK(2 * a_f - a_c == Approx(a_ref).epsilon(kRichardsonAddedMassRelTol));
      CHECK(a_f == Approx(a_ref).epsilon(kFineMeshRadiationRelTol));
      if (b_ref > 1.0) {  // skip the tiny surge damping at 12 s (relative noise)
        CHECK(2 * b_f - b_c == Approx(b_ref).epsilon(kRichardsonDampingRelTol));
        CHECK(b_f == Approx(b_ref).epsilon(kFineMeshRadiationRelTol));
      }
    }
    for (int i : {1, 3, 5}) {
      const Complex xf = rf.excitation_diffraction[0][i - 1] / (kRho * kG);
      const Complex xc = rc.excitation_diffraction[0][i - 1] / (kRho * kG);
      const auto [mod_ref, pha_ref] = ref.x.at(i);
      const double mod_extrapolated = 2 * std::abs(xf) - std::abs(xc);
      INFO("T " << period << " |X" << i << "| " << std::abs(xc) << " " << std::abs(xf) << " -> " << mod_extrapolated
                << " WAMIT " << mod_ref << "; phase " << phase_deg(xf) << " WAMIT " << pha_ref);
      CHECK(mod_extrapolated == Approx(mod_ref).epsilon(kRichardsonExcitationRelTol));
      CHECK(std::abs(xf) == Approx(mod_ref).epsilon(kFineMeshExcitationRelTol));
      CHECK(std::abs(phase_deg(xf) - pha_ref) < kWamitPhaseAbs_deg);
    }
  }
}

TEST_CASE("HAMS truncated cylinder R 1 T 0.5 in 10 m on the HAMS mesh", "[bem][wave]") {
  // Same 276-panel mesh as the HAMS certification run; periods T >= 2.8 s, well above the first
  // irregular frequency (~1.18 s), which HAMS removes with a lid and this solver does not.
  const std::string dir = test::shared_data("hydro/hams_cylinder_h10/");
  const Mesh mesh = read_hams_pnl(dir + "Input/HullMesh.pnl");
  const auto ab = read_dot1(dir + "Output_Benchmark/Wamit_format/Buoy.1");
  const auto x = read_dot3(dir + "Output_Benchmark/Wamit_format/Buoy.3");
  PanelSolverOptions options;
  options.headings_rad = {0.0, 30.0 * units::deg};
  const PanelSolver solver(mesh, options);
  for (double nu : {0.1, 0.3, 0.5}) {  // HAMS input: deep-water wavenumber omega^2/g
    const double omega = std::sqrt(nu * kG);
    const long key = period_key(2 * units::pi / omega);
    const FrequencyResult r = solver.solve(FiniteDepthGreenFunction(omega, 10.0));
    for (int ij : {11, 22, 33}) {
      const int i = ij / 10 - 1;
      const auto [a_ref, b_ref] = ab.at({key, ij});
      INFO("nu " << nu << " A" << ij << " " << r.added_mass(i, i) / kRho << " HAMS " << a_ref << "; B "
                 << r.damping(i, i) / (kRho * omega) << " HAMS " << b_ref);
      CHECK(r.added_mass(i, i) / kRho == Approx(a_ref).epsilon(kVersusHamsRelTol));
      CHECK(r.damping(i, i) / (kRho * omega) == Approx(b_ref).epsilon(kVersusHamsRelTol));
    }
    INFO("not asserted (see docs/panel-method.md): A55 " << r.added_mass(4, 4) / kRho << " HAMS "
                                                         << ab.at({key, 55}).first);
    for (int b = 0; b < 2; ++b)
      for (int i : {1, 3}) {
        const Complex ref = x.at({key, b == 0 ? 0L : 30L, i});
        const Complex got = r.excitation_diffraction[b][i - 1] / (kRho * kG);
        INFO("nu " << nu << " beta " << b * 30 << " X" << i << " " << got << " HAMS " << ref);
        CHECK(std::abs(got) == Approx(std::abs(ref)).epsilon(kVersusHamsRelTol));
        CHECK(std::abs(phase_deg(got) - phase_deg(ref)) < kVersusHamsPhaseAbs_deg);
      }
  }
}

TEST_CASE("Haskind-Newman energy identity, reciprocity and Haskind vs pressure X", "[bem][wave]") {
  // A body without axial symmetry and with couplings: the truncated cylinder with an offset
  // reference point, half mesh. B_jj = k/(8 pi rho g c_g) int_0^2pi |X_j(theta)|^2 d theta.
  PanelSolverOptions options;
  options.reference_point_m = Vec3(0.3, 0.0, -0.2);
  options.headings_rad = {0.0, 45.0 * units::deg, 90.0 * units::deg, 150.0 * units::deg};
  const PanelSolver solver(test::truncated_cylinder_mesh(1.0, 0.5, 48, 12, 12, true), options);
  for (double period : {2.5, 4.0}) {
    const double omega = 2 * units::pi / period;
    const FrequencyResult r = solver.solve(FiniteDepthGreenFunction(omega, 10.0));
    const double k = r.wavenumber_rad_m;
    const double cg = group_velocity_m_s(omega, k, 10.0);
    const int n_theta = 72;
    Eigen::Matrix<double, 6, 1> energy = Eigen::Matrix<double, 6, 1>::Zero();
    for (int t = 0; t < n_theta; ++t) {
      const Vec6c X = solver.haskind_excitation(r, 2 * units::pi * t / n_theta);
      energy += X.cwiseAbs2() * (2 * units::pi / n_theta);  // periodic trapezoid: spectral accuracy
    }
    energy *= k / (8 * units::pi * kRho * kG * cg);
    for (int j : {0, 1, 2, 3, 4}) {
      INFO("T " << period << " mode " << j + 1 << " B " << r.damping(j, j) << " energy " << energy[j]);
      CHECK(energy[j] == Approx(r.damping(j, j)).epsilon(kEnergyIdentityRelTol));
    }
    // Reciprocity A_kj = A_jk, B_kj = B_jk (not imposed anywhere in the solver).
    const double a_scale = r.added_mass.diagonal().cwiseAbs().maxCoeff();
    const double b_scale = r.damping.diagonal().cwiseAbs().maxCoeff();
    CHECK((r.added_mass - r.added_mass.transpose()).cwiseAbs().maxCoeff() < kReciprocityRel * a_scale);
    CHECK((r.damping - r.damping.transpose()).cwiseAbs().maxCoeff() < kReciprocityRel * b_scale);
    CHECK(std::abs(r.added_mass(0, 4)) > kNonTrivialCouplingMin * a_scale);  // the coupling tested is not trivially 0
    // Haskind vs pressure integration of the diffraction solution.
    for (std::size_t b = 0; b < options.headings_rad.size(); ++b) {
      const Vec6c& xd = r.excitation_diffraction[b];
      const Vec6c& xh = r.excitation_haskind[b];
      const double scale = xd.head<3>().cwiseAbs().maxCoeff();
      for (int i = 0; i < 6; ++i) {
        INFO("T " << period << " beta " << b << " mode " << i + 1 << " diffraction " << xd[i] << " Haskind " << xh[i]);
        CHECK(std::abs(xd[i] - xh[i]) <
              kHaskindVsPressureRelTol * std::max(std::abs(xd[i]), kHaskindVsPressureFloorRel * scale));
      }
    }
    // Head/following seas: no sway, roll, yaw excitation; port-starboard sign symmetry.
    CHECK(std::abs(r.excitation_diffraction[0][1]) < kSymmetryZeroRel * std::abs(r.excitation_diffraction[0][0]));
    const Vec6c plus = solver.haskind_excitation(r, 40 * units::deg), minus = solver.haskind_excitation(r, -40 * units::deg);
    CHECK(std::abs(plus[0] - minus[0]) < kMirrorHeadingRel * std::abs(plus[0]));
    CHECK(std::abs(plus[1] + minus[1]) < kMirrorHeadingRel * std::abs(plus[1]));
  }
}

TEST_CASE("low frequency in shallow water: heave added mass grows like ln(1/kh)", "[bem][wave]") {
  // Hemisphere R 1 m in h = 2 m (notes/finite-depth-bem.md sec. 5): Capytaine a33/(rho V) = 1.490,
  // 1.758, 2.109 at kh = 0.10, 0.05, 0.02; the slope per unit ln(1/kh) is rho A_wp^2/(2 pi h) / (rho V)
  // = (pi^2/(4 pi)) / (2 pi/3) = 0.375 (a net vertical flux spreading as a 2-D source).
  const double h = 2.0, rhoV = kRho * 2.0 / 3.0 * units::pi;
  const PanelSolver solver(test::hemisphere_mesh(1.0, 12, 24, true), {});
  const double khs[3] = {0.1, 0.05, 0.02}, capytaine[3] = {1.490, 1.758, 2.109};
  double a33[3];
  for (int i = 0; i < 3; ++i) {
    const double k = khs[i] / h, omega = std::sqrt(kG * k * std::tanh(khs[i]));
    const FrequencyResult r = solver.solve(FiniteDepthGreenFunction(omega, h));
    CHECK(r.wavenumber_rad_m == Approx(k).epsilon(kWavenumberRelTol));
    a33[i] = r.added_mass(2, 2) / rhoV;
    INFO("kh " << khs[i] << " a33/rhoV " << a33[i] << " Capytaine " << capytaine[i]);
    CHECK(a33[i] == Approx(capytaine[i]).epsilon(kVersusCapytaineRelTol));
  }
  const double slope = (a33[2] - a33[0]) / std::log(khs[0] / khs[2]);
  const double capytaine_slope = (capytaine[2] - capytaine[0]) / std::log(khs[0] / khs[2]);
  INFO("slope " << slope << " Capytaine " << capytaine_slope);
  CHECK(slope == Approx(capytaine_slope).epsilon(kVersusCapytaineRelTol));
  CHECK(slope == Approx(0.375).epsilon(kLeadingOrderSlopeRelTol));  // ln(1/kh) + const
}

TEST_CASE("far field: radiated energy equals B, optical theorem", "[bem][wave]") {
  // The far-field elevation a(theta) of the source distribution: radiated power
  // B_jj / 2 = (1/2) rho g c_g / k int |a_j|^2 d theta (checks the normalisation and the
  // vertical eigenfunction of the Kochin function against pressure-integrated B); for the fixed
  // body, energy conservation int |a_7|^2 = -2 sqrt(2 pi) Re(a_7*(beta) e^{i pi/4}) (checks the
  // phase convention of the forward-scattering term). Mean drift: tests/test_bem_mean_drift.cpp.
  PanelSolverOptions options;
  options.reference_point_m = Vec3(0.3, 0.0, -0.2);
  options.headings_rad = {0.0, 1.0};
  const PanelSolver solver(test::truncated_cylinder_mesh(1.0, 0.5, 48, 12, 12, true), options);
  for (double period : {2.5, 4.0}) {
    const double omega = 2 * units::pi / period;
    const FrequencyResult r = solver.solve(FiniteDepthGreenFunction(omega, 10.0));
    const double k = r.wavenumber_rad_m, cg = group_velocity_m_s(omega, k, 10.0);
    const int n = 180;
    auto integral_a2 = [&](int column) {
      double s = 0.0;
      for (int t = 0; t < n; ++t) s += std::norm(solver.far_field_elevation(r, column, 2 * units::pi * t / n));
      return s * 2 * units::pi / n;
    };
    for (int j = 0; j < 6; ++j) {
      const double b_far = kRho * kG * cg / k * integral_a2(j);
      INFO("T " << period << " mode " << j + 1 << " B " << r.damping(j, j) << " far field " << b_far);
      CHECK(b_far == Approx(r.damping(j, j)).epsilon(kFarFieldDampingRelTol));
    }
    for (int b = 0; b < 2; ++b) {
      const Complex forward = solver.far_field_elevation(r, 6 + b, options.headings_rad[b]);
      const double optical = -2 * std::sqrt(2 * units::pi) * (std::conj(forward) * std::polar(1.0, units::pi / 4)).real();
      CHECK(integral_a2(6 + b) == Approx(optical).epsilon(kOpticalTheoremRelTol));
    }
  }
}

TEST_CASE("finite depth converges to the deep-water solution as the depth grows", "[bem][wave]") {
  // Same mesh and frequency (nu R = 0.4), the finite-depth Green function at h/R = 2, 4, 10, 40
  // against the deep-water one: the largest difference in A, B (diagonals) and |X| must fall
  // with depth and vanish (< 0.5 %) once the wave no longer feels the bed (kh = 16).
  const double R = 1.0, omega = std::sqrt(0.4 * kG / R);
  PanelSolverOptions options;
  options.headings_rad = {0.0};
  const PanelSolver solver(test::hemisphere_mesh(R, 8, 16, true), options);
  const FrequencyResult deep = solver.solve(DeepWaterGreenFunction(omega));
  double previous = std::numeric_limits<double>::infinity();
  for (double h : {2.0, 4.0, 10.0, 40.0}) {
    const FrequencyResult r = solver.solve(FiniteDepthGreenFunction(omega, h * R));
    double worst = 0.0;
    for (int j : {0, 2, 4}) {
      worst = std::max(worst, std::abs(r.added_mass(j, j) - deep.added_mass(j, j)) / std::abs(deep.added_mass(j, j)));
      worst = std::max(worst, std::abs(r.damping(j, j) - deep.damping(j, j)) / std::abs(deep.damping(j, j)));
      worst = std::max(worst, std::abs(std::abs(r.excitation_diffraction[0][j]) - std::abs(deep.excitation_diffraction[0][j])) /
                                  std::abs(deep.excitation_diffraction[0][j]));
    }
    INFO("h/R " << h << ": largest relative difference from deep water " << worst);
    CHECK(worst < previous);
    previous = worst;
    if (h >= 40.0) CHECK(worst < kDeepLimitRelTol);
    if (h <= 2.0) CHECK(worst > kShallowEffectMin);  // and the bed does matter in shallow water
  }
}
