// Wind and current in the time domain (environment_force.hpp) against the frequency domain's model
// of them and the statics: at rest it is the statics' mean load; its derivatives are response's
// linearisation (2 F / U per gust m/s, the coefficient-slope yaw stiffness plus the rotation of the
// load with the heading, the current damping, environment::coefficient_damping for the
// aerodynamic damping); and a steady wind and current move the ship in the time domain from the
// unloaded equilibrium to the statics' loaded one.
#include <catch2/catch.hpp>

#include <cmath>

#include "moorspec/hydro/wamit.hpp"
#include "moorspec/response/response.hpp"
#include "moorspec/timedomain/simulation.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::timedomain;

namespace {

// Central differences of a load that is quadratic in the speed and linear in the coefficient inside
// one tabulated angle interval: the remainder is O(step^2) of cos/sin terms and rounding;
// measured agreement 1e-9 .. 1e-7 relative.
constexpr double kDerivativeRelTol = 1e-5;
// Measured values below: build/test_environment_force -s, 2026-12-25.
/// The time domain's quadratic law at rest, or at a constant gust at a fixed incidence, against
/// the statics' load (times (1 + u/U)^2): the same coefficient evaluation, round-off only
/// (measured exactly 0 at rest, at most 5e-16 with the gust).
constexpr double kSameLoadRoundOffRel = 1e-12;
/// "The roll column matters": the roll moment with the table's roll column differs by more than
/// this from Isherwood's (measured 32 % apart); a threshold, not an error bound.
constexpr double kRollColumnDiffersRel = 0.01;
/// Beam-wind sway damping against 2 F2 / U: the incidence change with the sway velocity adds to it
/// (measured 7.7e-5: at this incidence it adds little); 10 % not derived.
constexpr double kBeamWindDampingRel = 0.1;

struct WindCase {
  Design design;
  BerthCondition condition;
  response::EnvironmentOptions options;
};

WindCase december1(bool current_damping) {
  WindCase c;
  c.design = load_design(test::source_path("designs/withnell-bay/design.json"));
  set_lengths_from_pretension(c.design);
  c.condition.water_level_m = 1.3;
  c.condition.loading_pct = 100.0;
  c.options.wind.speed_m_s = 11.6;  // report Table 6.3, December 1 (273 deg: across the ship)
  c.options.wind.direction_rad = units::to_rad(273.0);
  c.options.wind.spectrum = environment::GustSpectrumKind::harris_dnv;
  c.options.current.speed_m_s = 0.4;
  c.options.current.direction_rad = units::to_rad(37.0);  // inside a 5 deg interval of the UFC table (no kink)
  c.options.current.linear_damping = current_damping;
  return c;
}

Eigen::VectorXd constant_gust(double u) { return Eigen::VectorXd::Constant(2, u); }

double rel_err(const Vec6& a, const Vec6& b) { return (a - b).norm() / std::max(b.norm(), 1e-300); }

}  // namespace

TEST_CASE("environment force: at rest it is the statics' mean load", "[timedomain][wind]") {
  const WindCase c = december1(false);
  const response::EnvironmentSetup env = response::prepare_environment(c.design, c.condition, c.options);
  const EnvironmentForce f(env);
  const Vec6 at_rest = f.force(12.0, Vec6::Zero(), Vec6::Zero());
  INFO("time domain " << at_rest.transpose() << "\nstatics     " << env.mean_load.transpose());
  CHECK(rel_err(at_rest, env.mean_load) < kSameLoadRoundOffRel);
  CHECK(rel_err(f.wind(0, Vec6::Zero(), Vec6::Zero()), env.wind_load) < kSameLoadRoundOffRel);
  CHECK(rel_err(f.current(Vec6::Zero(), Vec6::Zero()), env.current_load) < kSameLoadRoundOffRel);
}

TEST_CASE("environment force: linearised it is the frequency domain's model", "[timedomain][wind]") {
  const WindCase c = december1(true);
  const response::EnvironmentSetup env = response::prepare_environment(c.design, c.condition, c.options);
  const Vec6 zero = Vec6::Zero();
  const double U = env.wind_speed_10m_m_s;

  SECTION("gust: dF/du = 2 F / U (gust.hpp), quadratic law") {
    const double du = 1e-3;
    EnvironmentForceOptions o;
    o.gust_roll_moment = EnvironmentForceOptions::GustRoll::always;
    const EnvironmentForce plus(env, o, constant_gust(du)), minus(env, o, constant_gust(-du));
    const Vec6 dfdu = (plus.wind(0, zero, zero) - minus.wind(0, zero, zero)) / (2 * du);
    CHECK(rel_err(dfdu, Vec6(2.0 * env.wind_load / U)) < kDerivativeRelTol);
    // second order: F(U + u) = F (1 + u/U)^2 exactly at a fixed incidence
    const double u = 3.0;
    const EnvironmentForce gusty(env, o, constant_gust(u));
    CHECK(rel_err(gusty.wind(0, zero, zero), Vec6(env.wind_load * std::pow(1 + u / U, 2))) < kSameLoadRoundOffRel);
    // default: Isherwood has no roll column, so the roll moment stays at the mean speed's
    REQUIRE_FALSE(env.load_case.wind_coefficients.has_roll());
    const EnvironmentForce by_default(env, EnvironmentForceOptions{}, constant_gust(u));
    Vec6 expected = env.wind_load * std::pow(1 + u / U, 2);
    expected[3] = env.wind_load[3];
    CHECK(rel_err(by_default.wind(0, zero, zero), expected) < kSameLoadRoundOffRel);
    // a table with a roll column: the gusts act on roll too (the quadratic law in every mode)
    response::EnvironmentSetup with_roll = env;
    auto& table = with_roll.load_case.wind_coefficients;
    table.roll.assign(table.alpha_deg.size(), 0.0);
    for (std::size_t i = 0; i < table.roll.size(); ++i) table.roll[i] = 0.05 * std::sin(units::to_rad(table.alpha_deg[i]));
    with_roll.wind_load = environment::coefficient_load(environment::Medium::wind, table, env.ship, U,
                                                        env.load_case.wind.direction_rad);
    const EnvironmentForce tabulated(with_roll, EnvironmentForceOptions{}, constant_gust(u));
    CHECK(rel_err(tabulated.wind(0, zero, zero), Vec6(with_roll.wind_load * std::pow(1 + u / U, 2))) < kSameLoadRoundOffRel);
    CHECK(with_roll.wind_load[3] != Approx(env.wind_load[3]).epsilon(kRollColumnDiffersRel));  // the roll column matters
  }
  SECTION("yaw: the coefficient slope stiffness of response plus the load turning with the ship") {
    const EnvironmentForce f(env);
    const double d = 1e-5;
    Vec6 xp = zero, xm = zero;
    xp[5] = d;
    xm[5] = -d;
    const Vec6 dfdpsi = (f.force(0, xp, zero) - f.force(0, xm, zero)) / (2 * d);
    Vec6 expected = -env.stiffness.col(5);  // K(:, 5) = -dF/dpsi from the slopes (response_environment.cpp)
    const Vec6& F = env.mean_load;          // earth components of a ship-axes load turned by psi
    expected[0] += -F[1];
    expected[1] += F[0];
    expected[4] += F[3];
    INFO("dF/dpsi " << dfdpsi.transpose() << "\nexpected " << expected.transpose());
    CHECK(rel_err(dfdpsi, expected) < kDerivativeRelTol);
  }
  SECTION("velocity: current damping of response, aerodynamic damping of coefficient_damping") {
    EnvironmentForceOptions with, without;
    without.wind_relative_velocity = false;
    const EnvironmentForce f(env, with), g(env, without);
    const double dv = 1e-4;
    Mat6 b_current = Mat6::Zero(), b_wind = Mat6::Zero();
    for (int j : {0, 1}) {
      Vec6 vp = zero, vm = zero;
      vp[j] = dv;
      vm[j] = -dv;
      b_current.col(j) = -(g.current(zero, vp) - g.current(zero, vm)) / (2 * dv);
      b_wind.col(j) = -(f.wind(0, zero, vp) - f.wind(0, zero, vm)) / (2 * dv);
      // without the relative velocity the wind does not depend on it
      CHECK(g.wind(0, zero, vp) == g.wind(0, zero, vm));
    }
    INFO("current damping\n" << b_current << "\nresponse\n" << env.damping);
    CHECK((b_current - env.damping).norm() < kDerivativeRelTol * env.damping.norm());
    const Mat6 b_aero = environment::coefficient_damping(environment::Medium::wind, env.load_case.wind_coefficients,
                                                         env.ship, U, env.load_case.wind.direction_rad);
    INFO("aerodynamic damping\n" << b_wind << "\ncoefficient_damping\n" << b_aero);
    CHECK((b_wind - b_aero).norm() < kDerivativeRelTol * b_aero.norm());
    // beam wind: sway damping about 2 F2 / U (the incidence change adds a little)
    CHECK(b_wind(1, 1) == Approx(2 * std::abs(env.wind_load[1]) / U).epsilon(kBeamWindDampingRel));
  }
}

TEST_CASE("environment force: a steady wind and current take the ship to the statics' loaded equilibrium",
          "[timedomain][wind]") {
  // Start at the unloaded equilibrium, no waves, steady wind + current (no gusts), the non-linear
  // lines, fenders, dolphins and friction; after the transient the ship rests where the statics
  // put it under the mean load, up to the first-order effect of the load's dependence on the
  // small equilibrium yaw (predicted and added).
  WindCase c = december1(false);
  c.options.wind.spectrum = environment::GustSpectrumKind::none;
  const HydroDatabase db = wamit::read_database(test::source_path("hydro/nw-laden-t10.95-h16.5"));
  const auto sea = waves::sea_state_from_parameters(0.3, 10.0, 3.3, 180.0, "none");  // for the statics only
  response::ResponseOptions ro;
  ro.low_frequency = false;
  const response::ResponseResult unloaded = response::analyse(c.design, c.condition, db, sea, ro);
  ro.environment = c.options;
  const response::ResponseResult loaded = response::analyse(c.design, c.condition, db, sea, ro);

  CumminsSystem sys;
  sys.mass = loaded.system.mass;
  RetardationOptions kro;
  kro.time_step_s = 0.1;
  sys.kernel = make_retardation_kernel(db, loaded.system.transport, kro);
  sys.linear_damping = loaded.system.linear_damping;
  const MooringModel model(c.design, c.condition);  // without the environment: EnvironmentForce brings it
  MooringRestoring restoring(model, loaded.system.hydrostatic_stiffness, unloaded.equilibrium.state);
  const EnvironmentForce wind(loaded.environment);
  const ForceSampler no_waves = [](double, double, Eigen::Index n, Eigen::MatrixXd& f, Eigen::VectorXd& eta) {
    f.setZero(6, n);
    eta.setZero(n);
  };
  IntegrationOptions io;
  io.duration_s = 600;
  io.transient_s = 2400;  // surge: zeta 0.04 at 41 s, e^(-zeta w t) = 5e-7 after 2400 s
  const SimulationRecord r = integrate(sys, restoring, no_waves, unloaded.equilibrium.displacement, io, &wind);

  const Vec6 x_s = loaded.equilibrium.displacement;
  const Mat6 k = loaded.system.stiffness() - loaded.environment.stiffness;  // mooring + hydrostatics
  const Eigen::PartialPivLU<Mat6> k_lu(k);
  // First-order shift by the load's change between the reference heading and x_s (yaw, rotation).
  const Vec6 shift = k_lu.solve(Vec6(wind.force(0, x_s, Vec6::Zero()) - loaded.environment.mean_load));
  // Tolerance: the force residuals the two solutions leave, through K^-1: the statics' Newton
  // tolerance (0.5 N, moments 0.5 N x 100 m) and the dolphin heads' 1 N each in the time domain
  // (moments with the lever of one Lpp, an upper bound of any attachment's distance to the CoG);
  // plus the record's own remaining motion (max - min) for what is left of the transient.
  const double n_dolphins = static_cast<double>(c.design.jetty.dolphins.size());
  const double eps_force = StaticOptions{}.force_tolerance_N + n_dolphins * MooringRestoringOptions{}.dolphin_force_tolerance_N;
  const double eps_moment = 100.0 * StaticOptions{}.force_tolerance_N +
                            n_dolphins * MooringRestoringOptions{}.dolphin_force_tolerance_N * c.design.ship.lpp_m;
  const Vec6 eps = (Vec6() << eps_force, eps_force, eps_force, eps_moment, eps_moment, eps_moment).finished();
  const Mat6 k_inv = k_lu.inverse();
  for (int i = 0; i < 6; ++i) {
    const double mean = r.motion.col(i).mean();
    const double spread = r.motion.col(i).maxCoeff() - r.motion.col(i).minCoeff();
    const double tol = (k_inv.row(i).cwiseAbs() * eps)(0) + spread;
    const double moved = x_s[i] - unloaded.equilibrium.displacement[i];
    INFO("dof " << i << ": time domain " << mean << ", statics " << x_s[i] << " + shift " << shift[i] << ", moved by the load "
                << moved << ", tolerance " << tol << " (spread " << spread << ")");
    CHECK(std::abs(mean - (x_s[i] + shift[i])) <= tol);
    // the test can fail: the load moves the ship much more than the tolerance in sway and yaw
    if (i == 1 || i == 5) CHECK(std::abs(moved) > 100 * tol);
  }
}
