// Fast subset of the tanker verification: the 246 m MSS tanker (2375 half-hull panels) in 16 m
// water at one period against HAMS and Capytaine (tanker246_shallow_hams_capytaine, cross-code
// references, not exact), and the conversion into a HydroDatabase. The full 10-period x 19-heading
// run (16 m, 20 m, deep) is bench/bench_panel_solver (docs/panel-method.md).
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "moorspec/bem/bem_to_hydro.hpp"
#include "moorspec/bem/gdf.hpp"
#include "moorspec/bem/green_deep_water.hpp"
#include "moorspec/bem/green_finite_depth.hpp"
#include "moorspec/bem/mean_drift.hpp"
#include "moorspec/bem/panel_solver.hpp"
#include "moorspec/hydro/hydro.hpp"
#include "moorspec/hydro/wamit.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::bem;

namespace {
// Measured values below: build/test_bem_solver_tanker -s on 2026-12-18.
// Against HAMS and Capytaine on the same 2375-panel hull (the test's "within 5 %"): measured
// 2.4 % (A), 0.74 % (B), 1.0 % (|X| pressure) and 1.05 % (|X| Haskind). No derivation of 5 %.
constexpr double kVersusHamsCapytaineRelTol = 0.05;
// The WAMIT file's 12.64 s row, found by omega: measured 0 to 10 decimals; no derivation of 1e-6.
constexpr double kWamitRowMatchAbs_rad_s = 1e-6;
// Far-field sway drift vs WAMIT .9 near-field (notes/finite-depth-bem.md sec. 7: the methods agree
// in beam seas at 12.64 s, Capytaine 19.0 vs WAMIT 19.4 = 2 %): measured 1.5 %; no derivation of 5 %.
constexpr double kFarVersusNearFieldDriftRelTol = 0.05;
// Optical theorem with a 360-point periodic trapezoid (spectral): measured 5.0e-6.
constexpr double kOpticalTheoremRelTol = 2e-3;

long period_key(double per) { return std::lround(per * 100); }

struct Reference {
  std::map<std::pair<long, int>, std::pair<double, double>> ab;  // (period, 10 I + J) -> (A, B)
  std::map<std::tuple<long, long, int>, double> xmod;           // (period, beta deg, I) -> |X|
};

Reference read_reference(const std::string& stem) {
  Reference ref;
  std::ifstream in1(stem + ".1"), in3(stem + ".3");
  REQUIRE(in1.good());
  REQUIRE(in3.good());
  std::string line;
  while (std::getline(in1, line)) {
    std::istringstream s(line);
    double per, a, b;
    int i, j;
    if (s >> per >> i >> j >> a >> b) ref.ab[{period_key(per), 10 * i + j}] = {a, b};
  }
  while (std::getline(in3, line)) {
    std::istringstream s(line);
    double per, beta, mod, pha, re, im;
    int i;
    if (s >> per >> beta >> i >> mod >> pha >> re >> im) ref.xmod[{period_key(per), std::lround(beta), i}] = mod;
  }
  return ref;
}
}  // namespace

TEST_CASE("MSS tanker in 16 m at 12.64 s: A, B, X within 5 % of HAMS and Capytaine", "[bem][tanker]") {
  const std::string dir = test::shared_data("hydro/tanker246_shallow_hams_capytaine/");
  const Reference hams = read_reference(dir + "hams_h16/Buoy");
  const Reference capy = read_reference(dir + "capytaine_h16/tanker");
  const Mesh mesh = read_gdf(test::shared_data("hydro/mss_tanker_wamit_deep/tanker.gdf"));
  REQUIRE(mesh.symmetric_y);
  REQUIRE(mesh.panels.size() == 2375);

  PanelSolverOptions options;
  options.headings_rad = {60 * units::deg, 90 * units::deg, 150 * units::deg};
  const PanelSolver solver(mesh, options);
  const double period = 12.64, omega = 2 * units::pi / period;
  const double rho = units::rho_seawater_kg_m3, g = units::gravity_m_s2;
  const FrequencyResult r = solver.solve(FiniteDepthGreenFunction(omega, 16.0));
  const long key = period_key(period);

  for (const Reference* ref : {&hams, &capy}) {
    const char* name = ref == &hams ? "HAMS" : "Capytaine";
    for (int ij : {11, 22, 33, 44, 55, 66}) {
      const int i = ij / 10 - 1;
      const auto [a_ref, b_ref] = ref->ab.at({key, ij});
      const double a = r.added_mass(i, i) / rho, b = r.damping(i, i) / (rho * omega);
      INFO(name << " A" << ij << " " << a << " ref " << a_ref << "; B " << b << " ref " << b_ref);
      CHECK(a == Approx(a_ref).epsilon(kVersusHamsCapytaineRelTol));
      // Roll wave damping is tiny at 12.6 s.
      if (ij != 44) CHECK(b == Approx(b_ref).epsilon(kVersusHamsCapytaineRelTol));
    }
    for (std::size_t b = 0; b < options.headings_rad.size(); ++b) {
      const long beta = std::lround(options.headings_rad[b] / units::deg);
      for (int i : {1, 2, 6}) {
        if (beta == 90 && i == 1) continue;  // surge force in beam seas is small (end effect)
        const double ref_mod = ref->xmod.at({key, beta, i});
        const double got = std::abs(r.excitation_diffraction[b][i - 1]) / (rho * g);
        const double haskind = std::abs(r.excitation_haskind[b][i - 1]) / (rho * g);
        INFO(name << " beta " << beta << " |X" << i << "| " << got << " Haskind " << haskind << " ref " << ref_mod);
        CHECK(got == Approx(ref_mod).epsilon(kVersusHamsCapytaineRelTol));
        CHECK(haskind == Approx(ref_mod).epsilon(kVersusHamsCapytaineRelTol));
      }
    }
  }

  // Into the response solver's database: same numbers, validated, headings sorted.
  BemToHydroOptions to_hydro;
  to_hydro.port_starboard_symmetric = true;
  const std::vector<FrequencyResult> results{r};
  const HydroDatabase db = make_hydro_database(results, to_hydro);
  REQUIRE(db.frequency_count() == 1);
  REQUIRE(db.heading_count() == 3);
  CHECK(db.water_depth_m == 16.0);
  CHECK_FALSE(db.zero_frequency_is_true_limit);
  CHECK(db.added_mass[0](5, 5) == r.added_mass(5, 5));
  CHECK(db.excitation.values[db.flat_index(0, 1)][1] == r.excitation_diffraction[1][1]);
}

TEST_CASE("MSS tanker, deep water, 12.64 s beam seas: free-floating far-field sway drift vs WAMIT .9", "[bem][tanker]") {
  // WAMIT .9 is near-field pressure integration (a different method); for this hull the two agree
  // in beam seas at 12.64 s (notes/finite-depth-bem.md sec. 7: Capytaine's far field 19.0 vs
  // WAMIT 19.4 rho g A^2), while they differ in short waves and head seas. Motions from the
  // WAMIT mass/hydrostatics/external roll damping (tanker.frc, .hst) with this solver's A, B, X.
  const std::string stem = test::shared_data("hydro/mss_tanker_wamit_deep/tanker");
  HydroDatabase db = wamit::read_database(stem);
  const Mesh mesh = read_gdf(stem + ".gdf");
  PanelSolverOptions options;
  options.headings_rad = {90 * units::deg};
  const PanelSolver solver(mesh, options);
  const double omega = 2 * units::pi / 12.64, rho = units::rho_seawater_kg_m3, g = units::gravity_m_s2;
  std::size_t io = 0;
  for (std::size_t i = 0; i < db.omega_rad_s.size(); ++i)
    if (std::abs(db.omega_rad_s[i] - omega) < std::abs(db.omega_rad_s[io] - omega)) io = i;
  REQUIRE(std::abs(db.omega_rad_s[io] - omega) < kWamitRowMatchAbs_rad_s);
  const FrequencyResult r = solver.solve(DeepWaterGreenFunction(omega));
  db.added_mass[io] = r.added_mass;
  db.radiation_damping[io] = r.damping;
  const Vec6c xi = free_floating_rao(db, io, r.excitation_diffraction[0]);
  const MeanDrift free = mean_drift_far_field(solver, r, 0, &xi);
  const MeanDrift fixed = mean_drift_far_field(solver, r, 0);
  INFO("sway drift free " << free.sway_N_m2 / (rho * g) << " fixed " << fixed.sway_N_m2 / (rho * g) << " rho g A^2; WAMIT .9 19.426");
  CHECK(free.sway_N_m2 / (rho * g) == Approx(19.426).epsilon(kFarVersusNearFieldDriftRelTol));
  CHECK(fixed.sway_N_m2 > free.sway_N_m2);  // a fixed hull reflects more than one moving with the wave
  // Energy conservation of the fixed-body scattering (optical theorem) on the real hull.
  double integral = 0.0;
  const int n = 360;
  for (int t = 0; t < n; ++t) integral += std::norm(solver.far_field_elevation(r, 6, 2 * units::pi * t / n));
  integral *= 2 * units::pi / n;
  const Complex forward = solver.far_field_elevation(r, 6, options.headings_rad[0]);
  const double optical = -2 * std::sqrt(2 * units::pi) * (std::conj(forward) * std::polar(1.0, units::pi / 4)).real();
  CHECK(integral == Approx(optical).epsilon(kOpticalTheoremRelTol));
}
