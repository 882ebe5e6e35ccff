// Mesh-convergence study of the panel method against WAMIT's own truncated cylinder
// (../shared/data/wamit/wecsim-cylinder-h3: WAMIT 7.2 low order, R 0.35 m, T 0.63 m, h 3 m,
// GRAV 9.81, IRR = 1, 1008 hull + 336 interior free-surface panels, 48 around the waterline).
// docs/panel-method.md sec. 4 and 8 quote its output.
//
//   cmake --build build-cyl --target study_wamit_cylinder
//   ./build-cyl/study_wamit_cylinder [--lid none|lid|both] [--omegas 1,4,8.2,inf]
//                                    [--meshes 12x6x4,24x12x8,48x24x16] [--uniform] [--hams]
//
// Meshes "NxZxR": N panels on the stored half azimuth (y <= 0, y-symmetric; N = 24 is WAMIT's
// 48-gon), Z over the draft, R bottom rings (tests/support/bem_test_meshes.hpp). --uniform uses
// equal spacing in z and r instead of the corner grading. "inf" is the omega -> inf limit
// (4h-periodic Rankine images) against WAMIT's PER = 0 row.
// Every quantity is non-dimensional as in WAMIT (ULEN = 1): A/rho, B/(rho omega), X/(rho g).
// With three meshes of ratio 2 the table gives the observed order p = log2(d12/d23) and the
// Richardson value f3 + (f3 - f2)/(2^p - 1) with p the observed order when 0.7 <= p <= 2.5, else
// p = 1 (constant source panels converge at first order, test_bem_solver_limits).
// Columns "EEM": the matched eigenfunction expansion (bem_test_meshes.hpp), an independent
// semi-analytic solution (|X| from B by Haskind-Newman, no phase), at two truncations.
// --hams: only the eigenfunction expansion for the HAMS cylinder R 1 T 0.5 h 10 (docs sec. 4, 8).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "bem_test_meshes.hpp"
#include "moorspec/bem/green_finite_depth.hpp"
#include "moorspec/bem/lid_mesh.hpp"
#include "moorspec/bem/panel_solver.hpp"
#include "moorspec/bem/rankine_limits.hpp"
#include "moorspec/hydro/wamit.hpp"

using namespace moorspec;
using namespace moorspec::bem;

namespace {

constexpr double kRadius_m = 0.35, kDraft_m = 0.63, kDepth_m = 3.0, kG = 9.81;
const double kRho = units::rho_seawater_kg_m3;

struct MeshLevel {
  int n_phi, n_z, n_r;
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, sep)) out.push_back(item);
  return out;
}

// Non-dimensional quantities compared with WAMIT (name, value from A, B, X at one frequency).
struct Row {
  const char* name;
  double (*of)(const Mat6& a, const Mat6& b, const Vec6c& x, double omega);
};

double phase_deg(Complex c) { return std::arg(c) * 180.0 / units::pi; }

const std::vector<Row>& rows() {
  static const std::vector<Row> r = {
      {"A11", [](const Mat6& a, const Mat6&, const Vec6c&, double) { return a(0, 0) / kRho; }},
      {"A22", [](const Mat6& a, const Mat6&, const Vec6c&, double) { return a(1, 1) / kRho; }},
      {"A33", [](const Mat6& a, const Mat6&, const Vec6c&, double) { return a(2, 2) / kRho; }},
      {"A44", [](const Mat6& a, const Mat6&, const Vec6c&, double) { return a(3, 3) / kRho; }},
      {"A55", [](const Mat6& a, const Mat6&, const Vec6c&, double) { return a(4, 4) / kRho; }},
      {"A15", [](const Mat6& a, const Mat6&, const Vec6c&, double) { return a(0, 4) / kRho; }},
      {"A24", [](const Mat6& a, const Mat6&, const Vec6c&, double) { return a(1, 3) / kRho; }},
      {"A66", [](const Mat6& a, const Mat6&, const Vec6c&, double) { return a(5, 5) / kRho; }},
      {"B11", [](const Mat6&, const Mat6& b, const Vec6c&, double w) { return b(0, 0) / (kRho * w); }},
      {"B22", [](const Mat6&, const Mat6& b, const Vec6c&, double w) { return b(1, 1) / (kRho * w); }},
      {"B33", [](const Mat6&, const Mat6& b, const Vec6c&, double w) { return b(2, 2) / (kRho * w); }},
      {"B44", [](const Mat6&, const Mat6& b, const Vec6c&, double w) { return b(3, 3) / (kRho * w); }},
      {"B55", [](const Mat6&, const Mat6& b, const Vec6c&, double w) { return b(4, 4) / (kRho * w); }},
      {"B15", [](const Mat6&, const Mat6& b, const Vec6c&, double w) { return b(0, 4) / (kRho * w); }},
      {"|X1|", [](const Mat6&, const Mat6&, const Vec6c& x, double) { return std::abs(x[0]) / (kRho * kG); }},
      {"|X3|", [](const Mat6&, const Mat6&, const Vec6c& x, double) { return std::abs(x[2]) / (kRho * kG); }},
      {"|X5|", [](const Mat6&, const Mat6&, const Vec6c& x, double) { return std::abs(x[4]) / (kRho * kG); }},
      {"ph X1", [](const Mat6&, const Mat6&, const Vec6c& x, double) { return phase_deg(x[0]); }},
      {"ph X3", [](const Mat6&, const Mat6&, const Vec6c& x, double) { return phase_deg(x[2]); }},
      {"ph X5", [](const Mat6&, const Mat6&, const Vec6c& x, double) { return phase_deg(x[4]); }},
  };
  return r;
}



// |X_k|/(rho g) from B_kk by Haskind-Newman for an axisymmetric body (one heading, finite depth):
// B33 = k |X3|^2/(4 rho g c_g); X1, X5 ~ cos(theta) so B11 = k |X1|^2/(8 rho g c_g), same for pitch.
Vec6c haskind_modulus_axisymmetric(const Mat6& b_over_rho_omega, double omega, double depth_m) {
  Vec6c x = Vec6c::Zero();
  const double k = propagating_wavenumber_rad_m(omega * omega / kG, depth_m);
  const double cg = group_velocity_m_s(omega, k, depth_m);
  auto modulus = [&](double b, double factor) { return std::sqrt(std::max(0.0, factor * kG * cg * b * omega / k)) / kG; };
  x[0] = modulus(b_over_rho_omega(0, 0), 8.0);
  x[2] = modulus(b_over_rho_omega(2, 2), 4.0);
  x[4] = modulus(b_over_rho_omega(4, 4), 8.0);
  return x;
}

}  // namespace

int main(int argc, char** argv) {
  std::string lid_mode = "both";
  std::vector<std::string> omega_text = split("1,2,3,4,5,6,7,7.6,8.2,9,10.4,12,inf", ',');
  std::vector<MeshLevel> levels = {{12, 6, 4}, {24, 12, 8}, {48, 24, 16}};
  bool uniform = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", arg.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (arg == "--lid") {
      lid_mode = next();
    } else if (arg == "--omegas") {
      omega_text = split(next(), ',');
    } else if (arg == "--meshes") {
      levels.clear();
      for (const auto& m : split(next(), ',')) {
        MeshLevel l{};
        if (std::sscanf(m.c_str(), "%dx%dx%d", &l.n_phi, &l.n_z, &l.n_r) != 3 || l.n_phi < 2 || l.n_z < 1 ||
            l.n_r < 1) {
          std::fprintf(stderr, "bad mesh '%s' (expected NxZxR, e.g. 24x14x7)\n", m.c_str());
          return 2;
        }
        levels.push_back(l);
      }
    } else if (arg == "--hams") {
      // The HAMS cylinder R 1, T 0.5, h 10 m (docs sec. 4 and 8): eigenfunction expansion only.
      const double depth = 10.0;
      const test::CylinderEigenfunctionSolution coarse(1.0, 0.5, depth, 80), fine(1.0, 0.5, depth, 160);
      std::printf("HAMS cylinder R 1 T 0.5 h 10, eigenfunction expansion N = 80 / 160 (A/rho, B/(rho omega), X/(rho g))\n");
      std::printf("%8s %8s %9s %9s %9s %9s %9s %9s %9s %9s %9s\n", "T [s]", "nu", "A11", "A33", "A55", "A15", "B33",
                  "B55", "|X1|", "|X3|", "|X5|");
      for (const double period : {0.0, 14.05, 6.344, 4.486, 3.663, 2.837, 1.586, 1.496, 1.419, 1.353, 1.178}) {
        const double omega = period == 0.0 ? std::numeric_limits<double>::infinity() : 2 * units::pi / period;
        for (const auto* e : {&coarse, &fine}) {
          const test::EigenfunctionResult r = e->solve(omega, kG);
          const Vec6c x = std::isinf(omega) ? Vec6c::Zero().eval()
                                            : haskind_modulus_axisymmetric(r.damping_over_rho_omega, omega, depth);
          const Mat6& a = r.added_mass_over_rho;
          const Mat6& b = r.damping_over_rho_omega;
          std::printf("%8.4g %8.4g %9.5g %9.5g %9.5g %9.5g %9.5g %9.5g %9.5g %9.5g %9.5g\n", period,
                      std::isinf(omega) ? INFINITY : omega * omega / kG, a(0, 0), a(2, 2), a(4, 4), a(0, 4), b(2, 2),
                      b(4, 4), x[0].real(), x[2].real(), x[4].real());
        }
      }
      return 0;
    } else if (arg == "--uniform") {
      uniform = true;
    } else {
      std::fprintf(stderr, "unknown argument %s\n", arg.c_str());
      return 2;
    }
  }
  if (lid_mode != "none" && lid_mode != "lid" && lid_mode != "both") {
    std::fprintf(stderr, "--lid must be none, lid or both\n");
    return 2;
  }

  const std::string data =
      (std::filesystem::path(__FILE__).parent_path() / "../../shared/data/wamit/wecsim-cylinder-h3/cyl").string();
  wamit::ReadOptions read;
  read.g_m_s2 = kG;
  read.rho_kg_m3 = kRho;
  const HydroDatabase db = wamit::read_database(data, read);

  // Two truncations of the eigenfunction expansion: their difference is its own error bar.
  const test::CylinderEigenfunctionSolution eem_coarse(kRadius_m, kDraft_m, kDepth_m, 60);
  const test::CylinderEigenfunctionSolution eem_fine(kRadius_m, kDraft_m, kDepth_m, 120);

  struct Solver {
    std::string label;
    PanelSolver solver;
  };
  std::vector<Solver> solvers;
  for (const auto& l : levels) {
    const Mesh hull = test::truncated_cylinder_mesh(kRadius_m, kDraft_m, l.n_phi, l.n_z, l.n_r, true,
                                                    uniform ? test::CylinderGrading::uniform
                                                            : test::CylinderGrading::corners);
    PanelSolverOptions o;
    o.gravity_m_s2 = kG;
    o.rho_kg_m3 = kRho;
    o.headings_rad = {0.0};
    char label[64];
    std::snprintf(label, sizeof label, "%dx%dx%d", l.n_phi, l.n_z, l.n_r);
    std::printf("mesh %s: %zu full hull panels, volume %.5f m^3 (WAMIT 0.24176)", label, 2 * hull.panels.size(),
                test::mesh_volume_m3(hull));
    if (lid_mode != "lid") solvers.push_back({std::string(label), PanelSolver(hull, o)});
    if (lid_mode != "none") {
      o.lid = make_lid_mesh(hull);
      std::printf(", lid %zu full panels", 2 * o.lid.panels.size());
      solvers.push_back({std::string(label) + "+lid", PanelSolver(hull, o)});
    }
    std::printf("\n");
  }

  for (const auto& text : omega_text) {
    const bool infinite = text == "inf";
    const double omega = infinite ? std::numeric_limits<double>::infinity() : std::atof(text.c_str());
    // WAMIT reference row (frequencies are multiples of 0.04 rad/s; PER = 0 for omega -> inf).
    Mat6 a_ref, b_ref = Mat6::Zero();
    Vec6c x_ref = Vec6c::Zero();
    if (infinite) {
      a_ref = *db.added_mass_infinite_frequency;
    } else {
      std::size_t k = 0;
      while (k < db.omega_rad_s.size() && std::abs(db.omega_rad_s[k] - omega) > 1e-4) ++k;
      if (k == db.omega_rad_s.size()) {
        std::fprintf(stderr, "omega %s is not a WAMIT frequency (multiples of 0.04 rad/s)\n", text.c_str());
        return 2;
      }
      a_ref = db.added_mass[k];
      b_ref = db.radiation_damping[k];
      x_ref = db.excitation_at(omega, 0.0);
    }
    // Eigenfunction-expansion rows in the same (dimensional) form as the panel results.
    struct Reference {
      Mat6 a, b;
      Vec6c x;
    };
    std::vector<Reference> eem;
    for (const auto* e : {&eem_coarse, &eem_fine}) {
      const test::EigenfunctionResult r = e->solve(omega, kG);
      eem.push_back({r.added_mass_over_rho * kRho, r.damping_over_rho_omega * kRho * (infinite ? 0.0 : omega),
                     infinite ? Vec6c::Zero().eval()
                              : (haskind_modulus_axisymmetric(r.damping_over_rho_omega, omega, kDepth_m) * kRho * kG)
                                    .eval()});
    }
    std::vector<FrequencyResult> results;
    std::vector<std::string> labels;
    for (const auto& s : solvers) {
      if (infinite) {
        if (s.label.find("+lid") != std::string::npos) continue;  // K = 0: the lid carries no source
        results.push_back(s.solver.solve(RankineLimitGreenFunction::infinite_frequency_finite_depth(kDepth_m, 8)));
      } else {
        FiniteDepthGreenOptions g;
        g.gravity_m_s2 = kG;
        results.push_back(s.solver.solve(FiniteDepthGreenFunction(omega, kDepth_m, g)));
      }
      labels.push_back(s.label);
    }
    const double nu = infinite ? 0.0 : omega * omega / kG;
    std::printf("\nomega %s rad/s  nu R %.3f  k R %.3f\n", text.c_str(), nu * kRadius_m,
                infinite ? 0.0 : results.front().wavenumber_rad_m * kRadius_m);
    std::printf("%-6s %11s %11s %11s", "qty", "WAMIT", "EEM N=60", "EEM N=120");
    for (const auto& l : labels) std::printf(" %15s", l.c_str());
    // Richardson per lid variant when three levels are given.
    const int n_variants = lid_mode == "both" && !infinite ? 2 : 1;
    const bool richardson = levels.size() == 3;
    if (richardson)
      for (int v = 0; v < n_variants; ++v)
        std::printf(" %8s %11s %8s %8s", v ? "p(lid)" : "p", "Richardson", "vs WAMIT", "vs EEM");
    std::printf("\n");
    for (const auto& row : rows()) {
      if (infinite && row.name[0] != 'A') continue;
      const double ref = row.of(a_ref, b_ref, x_ref, omega);
      const bool phase = row.name[0] == 'p';
      const double e1 = phase ? NAN : row.of(eem[0].a, eem[0].b, eem[0].x, omega);
      const double e2 = phase ? NAN : row.of(eem[1].a, eem[1].b, eem[1].x, omega);
      std::printf("%-6s %11.5g %11.5g %11.5g", row.name, ref, e1, e2);
      std::vector<double> v;
      for (const auto& r : results) {
        v.push_back(row.of(r.added_mass, r.damping, infinite ? Vec6c::Zero().eval() : r.excitation_diffraction[0],
                           omega));
        if (phase)  // phases: difference in degrees
          std::printf(" %8.5g(%+5.1f)", v.back(), v.back() - ref);
        else
          std::printf(" %8.5g(%+5.1f)", v.back(), 100.0 * (v.back() / ref - 1.0));
      }
      if (richardson)
        for (int var = 0; var < n_variants; ++var) {
          const double f1 = v[var], f2 = v[n_variants + var], f3 = v[2 * n_variants + var];
          const double p = std::log2(std::abs((f1 - f2) / (f3 - f2)));
          // Richardson with the observed order when it is plausible (0.7..2.5), else first order
          // (the constant-panel order; X3 converges at second order on these meshes).
          const double order = (p >= 0.7 && p <= 2.5) ? p : 1.0;
          const double extrapolated = f3 + (f3 - f2) / (std::pow(2.0, order) - 1.0);
          if (phase)
            std::printf(" %8.2f %11.5g %+7.2fdg %8s", p, extrapolated, extrapolated - ref, "-");
          else
            std::printf(" %8.2f %11.5g %+7.2f%% %+7.2f%%", p, extrapolated, 100.0 * (extrapolated / ref - 1.0),
                        100.0 * (extrapolated / e2 - 1.0));
        }
      std::printf("\n");
    }
    std::fflush(stdout);
  }
  return 0;
}
