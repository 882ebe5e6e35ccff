// Mean-drift study on the MSS 246 m tanker mesh (docs/mean-drift.md): deep water, free floating,
// our far field against our free-floating near field and WAMIT's near-field .9 (with the
// near-field terms printed separately); and 16 m water, fixed hull, far field against our own
// near-field pressure integration (and free floating, far field). Prints one line per case.
//
//   cmake --build build --target study_mean_drift && build/study_mean_drift [DATA_DIR [deep]]
//
// Takes several minutes on 2 cores (one N_full^2 body-flow pass per near-field case, 9 in deep water).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "moorspec/bem/gdf.hpp"
#include "moorspec/bem/green_deep_water.hpp"
#include "moorspec/bem/green_finite_depth.hpp"
#include "moorspec/bem/mean_drift.hpp"
#include "moorspec/bem/panel_solver.hpp"
#include "moorspec/hydro/hydro.hpp"
#include "moorspec/hydro/wamit.hpp"

using namespace moorspec;
using namespace moorspec::bem;

int main(int argc, char** argv) {
  const std::string data = argc > 1 ? argv[1] : "../shared/data";
  const std::string stem = data + "/hydro/mss_tanker_wamit_deep/tanker";
  HydroDatabase db = wamit::read_database(stem);
  const Mesh mesh = read_gdf(stem + ".gdf");
  const double rho = units::rho_seawater_kg_m3, g = units::gravity_m_s2, s = rho * g;
  PanelSolverOptions options;
  // Deep water: headings WAMIT tabulated (0-180 every 10 deg), so .9 is compared at the same beta.
  options.headings_rad = {90 * units::deg, 130 * units::deg, 180 * units::deg};
  const PanelSolver solver(mesh, options);
  PanelSolverOptions shallow_options = options;
  shallow_options.headings_rad = {90 * units::deg, 135 * units::deg};
  const PanelSolver shallow_solver(mesh, shallow_options);
  auto index_of = [&](double omega) {
    std::size_t io = 0;
    for (std::size_t i = 0; i < db.omega_rad_s.size(); ++i)
      if (std::abs(db.omega_rad_s[i] - omega) < std::abs(db.omega_rad_s[io] - omega)) io = i;
    return io;
  };
  auto wamit_drift = [&](std::size_t io, double beta) {
    // .9 rows for beta (global axes); heading table index
    std::size_t ib = 0;
    for (std::size_t b = 0; b < db.heading_count(); ++b)
      if (std::abs(db.heading_rad[b] - beta) < std::abs(db.heading_rad[ib] - beta)) ib = b;
    if (std::abs(db.heading_rad[ib] - beta) > 1e-6) throw ModelError("WAMIT .9 has no heading " + std::to_string(beta / units::deg));
    return db.mean_drift_pressure.values[db.flat_index(io, ib)];
  };
  std::printf("# deep water, free floating (WAMIT mass, .hst, .frc roll damping; our A, B, X): far field vs our near field vs WAMIT .9\n");
  std::printf("# period_s beta_deg | far: Fx/rho g  Fy/rho g  Mz/rho g [m, m, m^2] | near (free) | WAMIT .9 | fixed far\n");
  const Mat6 mass = *db.mass_matrix;
  const Mat6 b_ext = db.external_damping.value_or(Mat6::Zero());
  for (double period : {8.63, 12.64, 16.88}) {
    const double omega = 2 * units::pi / period;
    const std::size_t io = index_of(omega);
    if (std::abs(db.omega_rad_s[io] - omega) > 1e-6) continue;
    const DeepWaterGreenFunction green(omega);
    const FrequencyResult r = solver.solve(green);
    db.added_mass[io] = r.added_mass;
    db.radiation_damping[io] = r.damping;
    for (std::size_t b = 0; b < options.headings_rad.size(); ++b) {
      const Vec6c xi = free_floating_rao(db, io, r.excitation_diffraction[b]);
      const MeanDrift f = mean_drift_far_field(solver, r, b, &xi);
      const MeanDrift fixed = mean_drift_far_field(solver, r, b);
      const Vec6c w = wamit_drift(io, options.headings_rad[b]);
      NearFieldDriftTerms t;
      const auto t0 = std::chrono::steady_clock::now();
      const MeanDrift nf = mean_drift_near_field_free(solver, green, r, b, xi, mass, &t);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("%6.2f %5.0f | %9.3f %9.3f %10.1f | %9.3f %9.3f %10.1f | %9.3f %9.3f %10.1f | %9.3f %9.3f %10.1f\n",
                  period, options.headings_rad[b] / units::deg, f.surge_N_m2 / s, f.sway_N_m2 / s, f.yaw_Nm_m2 / s,
                  nf.surge_N_m2 / s, nf.sway_N_m2 / s, nf.yaw_Nm_m2 / s, w[0].real() / s, w[1].real() / s,
                  w[5].real() / s, fixed.surge_N_m2 / s, fixed.sway_N_m2 / s, fixed.yaw_Nm_m2 / s);
      // Near-field terms (mean_drift.hpp): W1 waterline with the wave elevation, W2 waterline x
      // heave of the hull point, B Bernoulli, D displacement x pressure gradient, R rotation and
      // lever arm with the hydrodynamic first-order load. Pinkster's arrangement (relative
      // elevation, -w^2 M xi) differs by the external roll damper's <alpha x M_ext> (removed in
      // "Pinkster - ext") and by WAMIT's hydrostatics not being exactly our mesh's.
      const Vec6c l_ext = Complex(0.0, -omega) * (b_ext.cast<Complex>() * xi);  // external load -i w B_ext xi
      const double ext_yaw = 0.5 * (xi[0] * std::conj(l_ext[1]) - xi[1] * std::conj(l_ext[0]) +
                                    xi[3] * std::conj(l_ext[4]) - xi[4] * std::conj(l_ext[3])).real();
      std::printf("   yaw terms: W1 %8.1f W2 %8.1f B %8.1f D %8.1f R %8.1f | Pinkster %8.1f Pinkster - ext %8.1f | "
                  "sway terms: W1 %7.2f W2 %7.2f B %7.2f D %7.2f R %7.2f | near-field pass %.0f s\n",
                  t.waterline.yaw_Nm_m2 / s, t.waterline_motion.yaw_Nm_m2 / s, t.bernoulli.yaw_Nm_m2 / s,
                  t.displacement.yaw_Nm_m2 / s, t.rotation.yaw_Nm_m2 / s, t.pinkster.yaw_Nm_m2 / s,
                  (t.pinkster.yaw_Nm_m2 - ext_yaw) / s, t.waterline.sway_N_m2 / s, t.waterline_motion.sway_N_m2 / s,
                  t.bernoulli.sway_N_m2 / s, t.displacement.sway_N_m2 / s, t.rotation.sway_N_m2 / s, seconds);
      std::fflush(stdout);
    }
  }
  if (argc > 2 && std::string(argv[2]) == "deep") return 0;  // deep-water part only
  std::printf("# 16 m water: fixed hull far vs near; free floating far (WAMIT mass etc., our 16 m A, B, X)\n");
  std::printf("# period_s beta_deg | fixed far | fixed near | free far\n");
  for (double period : {12.64, 16.88, 22.61}) {
    const double omega = 2 * units::pi / period;
    const std::size_t io = index_of(omega);
    const FiniteDepthGreenFunction green(omega, 16.0);
    const FrequencyResult r = shallow_solver.solve(green);
    HydroDatabase shallow = db;
    shallow.added_mass[io] = r.added_mass;
    shallow.radiation_damping[io] = r.damping;
    shallow.omega_rad_s[io] = omega;
    for (std::size_t b = 0; b < 2; ++b) {
      const MeanDrift fixed = mean_drift_far_field(shallow_solver, r, b);
      const MeanDrift nf = mean_drift_near_field_fixed(shallow_solver, green, r, b);
      const Vec6c xi = free_floating_rao(shallow, io, r.excitation_diffraction[b]);
      const MeanDrift f = mean_drift_far_field(shallow_solver, r, b, &xi);
      std::printf("%6.2f %5.0f | %9.3f %9.3f %10.1f | %9.3f %9.3f %10.1f | %9.3f %9.3f %10.1f\n", period,
                  shallow_options.headings_rad[b] / units::deg, fixed.surge_N_m2 / s, fixed.sway_N_m2 / s, fixed.yaw_Nm_m2 / s,
                  nf.surge_N_m2 / s, nf.sway_N_m2 / s, nf.yaw_Nm_m2 / s, f.surge_N_m2 / s, f.sway_N_m2 / s,
                  f.yaw_Nm_m2 / s);
      std::fflush(stdout);
    }
  }
  return 0;
}
