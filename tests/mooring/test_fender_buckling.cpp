// Fender curves with a buckling plateau (cone and cell fenders: the reaction rises to the
// buckling peak, falls, stays on a plateau and rises again near full compression; issue 15). The
// curve keeps its points (shape-preserving Hermite: the flat plateau is exactly flat, the peak is
// exactly the tabulated one), the statics find equilibria on every branch and say when one is on
// the falling branch (negative stiffness, not unique) or unstable.
#include <catch2/catch.hpp>

#include <cmath>

#include "moorspec/mooring/design.hpp"
#include "moorspec/mooring/statics.hpp"
#include "small_design.hpp"

using namespace moorspec;

namespace {

// Tolerances, each with where it comes from (measured: build/test_fender_buckling -s, 2026-12-25).
/// The shape-preserving Hermite keeps a flat segment exactly flat: round-off only (measured exactly
/// 0), and never overshoots the largest tabulated reaction (measured: at most 0.995 of 3000 kN on
/// the 0.001 m scan below 0.45 m).
constexpr double kFlatSegmentRoundOffRel = 1e-12;
constexpr double kCurveOvershootRoundOffRel = 1e-12;
/// MonotoneCurve::solutions brackets each root to 1e-14 of the deflection; the reaction there is
/// then exact to the slope times that width (measured 1.9e-14); 1e-9 is a margin, not derived.
constexpr double kCurveRootReactionRel = 1e-9;
/// The two fenders of the symmetric berth under pure sway: the Newton equilibrium stops at
/// force_tolerance_N = 0.5 N per component (StaticOptions), a few um of deflection on the stiff
/// rising branches; measured 3.6e-15 m (the symmetric Newton keeps the symmetry). 2 mm not derived.
constexpr double kSymmetricFenderDeflectionAbs_m = 2e-3;
/// Continuation steps: deflection never falls along the loading path. Origin not recorded: the
/// number equals the statics' step tolerance (step_tolerance_m = 1e-9, StaticOptions); measured:
/// the smallest rise per 100 kN step is 2.5 mm, so the allowance is never used.
constexpr double kLoadPathStepAbs_m = 1e-9;
/// On the plateau each fender carries the tabulated 800 kN: flat segment evaluated at the
/// equilibrium, round-off only (measured 1.1e-16).
constexpr double kPlateauReactionRel = 1e-9;
/// Sway balance of the ship: the statics' force tolerance, 0.5 N per generalised component
/// (StaticOptions::force_tolerance_N), summed over fenders and lines here (measured 0.14 N).
constexpr double kSwayBalanceAbs_N = 2.0;

// Per unit: rises to the buckling peak 1000 kN at 0.10 m, falls to 800 kN at 0.15 m, a plateau
// of 800 kN to 0.30 m, then rises to 3000 kN at 0.45 m.
nlohmann::json buckling_design() {
  nlohmann::json j = test::small_design_json();
  j["fender_types"]["cell"] = {{"deflection_m", {0, 0.10, 0.15, 0.30, 0.45}},
                               {"reaction_kN", {0, 1000, 800, 800, 3000}},
                               {"rated_reaction_kN", 1000},
                               {"rated_deflection_m", 0.40}};
  return j;
}

bool has(const Diagnostics& d, const std::string& code) {
  for (const auto& w : d)
    if (w.code == code) return true;
  return false;
}

// Sway balance of the ship in earth axes: fender reactions + line forces + external load = 0.
double sway_residual_N(const MooringModel& model, const Equilibrium& eq) {
  double sum = eq.condition.external_force[1];
  for (const auto& l : eq.lines) sum += l.tension_N * (l.hook_m - l.fairlead_m).normalized().y();
  for (const auto& f : eq.fenders) sum -= f.force_N;  // the ship's starboard side presses on faces pushing +y... sign below
  (void)model;
  return sum;
}

}  // namespace

TEST_CASE("buckling fender curve: flat plateau, exact peak, monotone pieces", "[mooring][fender]") {
  const Design d = design_from_json(buckling_design(), "buckling.json");
  const MonotoneCurve& c = d.fender_types.at("cell")->reaction_of_deflection;
  CHECK_FALSE(c.non_decreasing());
  CHECK(c.value(0.10) == Approx(1000e3));
  for (double x = 0.15; x <= 0.30; x += 0.01) CHECK(c.value(x) == Approx(800e3).epsilon(kFlatSegmentRoundOffRel));
  for (double x = 0.0; x < 0.45; x += 0.001) {
    CHECK(c.value(x) >= 0.0);
    CHECK(c.value(x) <= 3000e3 * (1 + kCurveOvershootRoundOffRel));
  }
  for (double x = 0.101; x < 0.15; x += 0.005) CHECK(c.slope(x) < 0.0);
  for (double x = 0.100; x < 0.15; x += 0.005) CHECK(c.value(x + 0.001) <= c.value(x));  // falls monotonically
  // 900 kN is reached three times: rising, falling, and on the last rise.
  const auto at900 = c.solutions(900e3);
  REQUIRE(at900.size() == 3);
  CHECK(at900[0] < 0.10);
  CHECK(at900[1] > 0.10);
  CHECK(at900[1] < 0.15);
  CHECK(at900[2] > 0.30);
  for (double x : at900) CHECK(c.value(x) == Approx(900e3).epsilon(kCurveRootReactionRel));
}

namespace {

struct Path {
  std::vector<double> load_kN, deflection_m;
  std::vector<Equilibrium> eq;
};

// Quasi-static load path: a sway load towards the jetty stepped up (or down), each step started
// from the previous equilibrium (continuation: the ship stays on its branch while it exists).
Path load_path(const Design& d, const std::vector<double>& loads_kN) {
  Path p;
  Eigen::VectorXd u;
  for (double f : loads_kN) {
    BerthCondition c;
    c.external_force[1] = -f * 1e3;  // the jetty is at -X2 (starboard side to)
    const MooringModel model(d, c);
    const Equilibrium eq = solve_equilibrium(model, StaticOptions{}, u.size() ? &u : nullptr);
    u = eq.state;
    p.load_kN.push_back(f);
    p.deflection_m.push_back(eq.fenders[0].deflection_m);
    p.eq.push_back(eq);
  }
  return p;
}

}  // namespace

TEST_CASE("buckling fender in statics: snap-through, plateau by hand, two equilibria at one load", "[mooring][fender]") {
  Design d = design_from_json(buckling_design(), "buckling.json");
  set_lengths_from_pretension(d);
  std::vector<double> up, down;
  for (double f = 0; f <= 4000; f += 100) up.push_back(f);
  for (double f = 4000; f >= 0; f -= 20) down.push_back(f);
  const Path load = load_path(d, up), unload = load_path(d, down);
  // Symmetric berth, pure sway load: both fenders deflect alike.
  for (const auto& eq : load.eq) CHECK(eq.fenders[1].deflection_m == Approx(eq.fenders[0].deflection_m).margin(kSymmetricFenderDeflectionAbs_m));
  // Loading: the deflection grows on the first branch up to the buckling peak (0.10 m), then the
  // ship snaps through to the last rising branch (beyond 0.30 m) in one load step.
  std::size_t jump = 0;
  for (std::size_t i = 1; i < load.deflection_m.size(); ++i) {
    CHECK(load.deflection_m[i] >= load.deflection_m[i - 1] - kLoadPathStepAbs_m);
    if (load.deflection_m[i - 1] < 0.10 && load.deflection_m[i] > 0.30) jump = i;
  }
  INFO("snap-through between " << load.load_kN[jump - 1] << " and " << load.load_kN[jump] << " kN");
  REQUIRE(jump > 0);
  // Unloading from the last branch the ship rests on the plateau (0.15 .. 0.30 m): there each fender
  // carries exactly the tabulated plateau, 800 kN (hand: the flat segment of the table), and the
  // sway balance of the ship is load + line pull = 2 x 800 kN.
  int on_plateau = 0;
  for (std::size_t i = 0; i < unload.eq.size(); ++i) {
    const Equilibrium& eq = unload.eq[i];
    const double delta = eq.fenders[0].deflection_m;
    if (!(delta > 0.151 && delta < 0.299)) continue;
    ++on_plateau;
    const Mat3 R = rotation_matrix(eq.displacement[3], eq.displacement[4], eq.displacement[5]);
    double sway = eq.condition.external_force[1];
    for (const auto& l : eq.lines) sway += l.tension_N * (l.hook_m - l.fairlead_m).normalized().y();
    for (const auto& f : eq.fenders) {
      CHECK(f.force_N == Approx(800e3).epsilon(kPlateauReactionRel));
      sway += f.force_N * R(1, 1);  // the reaction acts along the hull normal R e_y
    }
    CHECK(std::abs(sway) < kSwayBalanceAbs_N);
    CHECK(eq.stable);
  }
  std::string unload_path;
  for (std::size_t i = 0; i < unload.eq.size(); i += 5)
    unload_path += std::to_string(static_cast<int>(unload.load_kN[i])) + " kN: " + std::to_string(unload.deflection_m[i]) + " m; ";
  INFO("unloading: " << unload_path);
  CHECK(on_plateau >= 2);
  // Hysteresis: at the load just before the snap-through the loading path is on the first
  // branch and the unloading path on the plateau or beyond: two equilibria at one load.
  const double f_before = load.load_kN[jump - 1];
  for (std::size_t i = 0; i < unload.load_kN.size(); ++i)
    if (unload.load_kN[i] == f_before) CHECK(unload.deflection_m[i] - load.deflection_m[jump - 1] > 0.05);
}

TEST_CASE("buckling fender in statics: the falling branch is named and an unstable state is said", "[mooring][fender]") {
  Design d = design_from_json(buckling_design(), "buckling.json");
  set_lengths_from_pretension(d);
  // Start on the falling branch (deflection 0.125 m: u_sway = -0.125 m) at loads between the
  // plateau and the peak; wherever Newton stops on the falling branch the statics must say so.
  int falling = 0;
  for (double f = 1000; f <= 2000; f += 100) {
    BerthCondition c;
    c.external_force[1] = -f * 1e3;
    const MooringModel model(d, c);
    Eigen::VectorXd u0 = Eigen::VectorXd::Zero(model.dof_count());
    u0[1] = -0.125;
    const Equilibrium eq = solve_equilibrium(model, StaticOptions{}, &u0);
    const double delta = eq.fenders[0].deflection_m;
    if (!(delta > 0.1005 && delta < 0.1495)) continue;
    ++falling;
    INFO("load " << f << " kN: deflection " << delta << " m, stiffness " << eq.fenders[0].stiffness_N_m << " N/m");
    CHECK(eq.fenders[0].stiffness_N_m < 0);
    CHECK(has(eq.warnings, "fender_negative_stiffness"));
    // Its own stiffness against the lines: unstable when the total stiffness has a negative eigenvalue.
    CHECK(eq.stable == (eq.min_stiffness_eigenvalue_N_m > 0));
    CHECK(has(eq.warnings, "equilibrium_unstable") == !eq.stable);
  }
  WARN("equilibria found on the falling branch: " << falling);
}

TEST_CASE("buckling fender curve: what the physics refuses is bad input naming the path", "[mooring][fender]") {
  auto with_reaction = [](const std::vector<double>& r) {
    nlohmann::json j = buckling_design();
    j["fender_types"]["cell"]["reaction_kN"] = r;
    return j;
  };
  auto message = [](const nlohmann::json& j) {
    try {
      design_from_json(j, "bad.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string zero = message(with_reaction({0, 1000, 0, 800, 3000}));
  CHECK(zero.find("/fender_types/cell/reaction_kN") != std::string::npos);
  CHECK(zero.find("a compressed fender pushes") != std::string::npos);
  CHECK(zero.find("entry 2") != std::string::npos);
  const std::string falling_end = message(with_reaction({0, 1000, 800, 900, 850}));
  CHECK(falling_end.find("/fender_types/cell/reaction_kN") != std::string::npos);
  CHECK(falling_end.find("last segment") != std::string::npos);
  CHECK(message(with_reaction({0, 1000, 800, 900, 900})).find("last segment") != std::string::npos);
  CHECK(message(with_reaction({0, 1000, -5, 900, 3000})).find("/fender_types/cell/reaction_kN") != std::string::npos);
  CHECK(message(with_reaction({0, 1000, 800, 900, 3000})) == "accepted");
}
