// Cummins' equation solver against the frequency domain: a single sine at steady state equals the
// transfer function Z(w)^-1 X; free decay gives the natural period and damping of the moored
// system; the step is converged (the default 0.1 s against 0.05 s, non-linear model with friction).
#include <catch2/catch.hpp>

#include <cmath>

#include "moorspec/hydro/wamit.hpp"
#include "moorspec/response/response.hpp"
#include "moorspec/timedomain/simulation.hpp"
#include "record_comparison.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::timedomain;

namespace {

// Tolerances, each with where it comes from (measured: build/test_cummins -s, 2026-12-25).
/// RK4 at 0.1 s with the sampled kernel against the transfer function built from the kernel's own
/// reconstructed A, B: the integrator's error at 8 and 14 s (measured 0.53 %); 1 % not derived.
constexpr double kIntegratorAgainstKernelRel = 0.01;
/// The same against the database's A, B: adds the kernel's reconstruction error (retardation.hpp,
/// 5 % on B, 10 % on A at worst; measured 4.4 % here); 6 % not derived.
constexpr double kIntegratorAgainstDatabaseRel = 0.06;
/// Free decay period (zero up-crossings over 8 periods) against natural_modes' fixed point:
/// measured 0.44 % (surge, roll); 3 % not derived.
constexpr double kDecayPeriodRel = 0.03;
/// Decay damping from the logarithmic decrement against natural_modes' diagonal B(w_n) only: the
/// decay has the couplings and the memory (measured 26 %, closest to its bound of the file); 30 %
/// not derived.
constexpr double kDecayDampingRel = 0.3;
/// Line-tension change from 0.1 to 0.05 s as a fraction of the line std: the time-step residual
/// (measured 0.15 %); 2 % not derived.
constexpr double kTimeStepResidualOfStd = 0.02;

struct Case {
  Design design;
  HydroDatabase db;
  response::ResponseResult fd;
  BerthCondition condition;
};

const Case& laden_case() {
  static const Case c = [] {
    Case k;
    k.design = load_design(test::source_path("designs/withnell-bay/design.json"));
    set_lengths_from_pretension(k.design);
    k.db = wamit::read_database(test::source_path("hydro/nw-laden-t10.95-h16.5"));
    k.condition.water_level_m = 0.0;
    k.condition.loading_pct = 100.0;
    response::ResponseOptions o;
    o.low_frequency = false;
    k.fd = response::analyse(k.design, k.condition, k.db, waves::sea_state_from_parameters(0.3, 14, 5, 189, "none"), o);
    return k;
  }();
  return c;
}

CumminsSystem cummins_system(const Case& c, double dt) {
  CumminsSystem s;
  s.mass = c.fd.system.mass;
  RetardationOptions ro;
  ro.time_step_s = dt;
  s.kernel = make_retardation_kernel(c.db, c.fd.system.transport, ro);
  s.linear_damping = c.fd.system.linear_damping;
  return s;
}

/// Complex amplitude of x(t) at w over the record (an integer number of periods): (2/T) int x e^{-i w t}.
Complex harmonic(const Eigen::VectorXd& t, const Eigen::VectorXd& x, double w) {
  Complex s = 0;
  for (Eigen::Index i = 0; i + 1 < t.size(); ++i) s += x[i] * std::exp(Complex(0, -w * t[i]));
  return 2.0 * s / static_cast<double>(t.size() - 1);
}

}  // namespace

TEST_CASE("cummins: a single sine at steady state equals the transfer function", "[timedomain]") {
  const Case& c = laden_case();
  const double dt = 0.1;
  const CumminsSystem sys = cummins_system(c, dt);
  LinearRestoring lin(c.fd.system.stiffness());
  const HydroDatabase p = response::prepare_headings(c.db);
  for (double period : {8.0, 14.0}) {
    const double w = 2 * units::pi / period;
    const double beta = units::to_rad(189.0);
    const Vec6c x_g = c.fd.system.transport.transpose().cast<Complex>() * p.excitation_at(w, beta);
    Mat6 a, b;
    response::radiation_at_cog(c.db, c.fd.system.transport, w, a, b);
    const Mat6c z = (-w * w * (c.fd.system.mass + a) + c.fd.system.stiffness()).cast<Complex>() +
                    Complex(0, w) * (b + c.fd.system.linear_damping).cast<Complex>();
    const Vec6c expected = z.partialPivLu().solve(x_g);
    // what the solver sees: A and B reconstructed from the sampled kernel (retardation.hpp)
    Mat6 a_rec, b_rec;
    reconstruct_radiation(sys.kernel, w, a_rec, b_rec);
    const Mat6c z_rec = (-w * w * (c.fd.system.mass + a_rec) + c.fd.system.stiffness()).cast<Complex>() +
                        Complex(0, w) * (b_rec + c.fd.system.linear_damping).cast<Complex>();
    const Vec6c expected_rec = z_rec.partialPivLu().solve(x_g);
    const ForceSampler sine = [&](double t0, double h, Eigen::Index n, Eigen::MatrixXd& f, Eigen::VectorXd& eta) {
      f.resize(6, n);
      eta.resize(n);
      for (Eigen::Index k = 0; k < n; ++k) {
        const Complex e = std::exp(Complex(0, w * (t0 + k * h)));
        for (int m = 0; m < 6; ++m) f(m, k) = (x_g[m] * e).real();
        eta[k] = e.real();
      }
    };
    IntegrationOptions io;
    io.time_step_s = dt;
    io.output_step_s = dt;
    io.ramp_s = 200;
    io.transient_s = 1800;  // the lightly damped horizontal modes must die out
    io.duration_s = 10 * period;
    const SimulationRecord r = integrate(sys, lin, sine, Vec6::Zero(), io);
    // the record starts at t = 0 of the sine (end of the transient)
    for (int m : {0, 2, 3, 4, 5}) {
      const Complex got = harmonic(r.time_s, r.motion.col(m), w);
      INFO("T " << period << " s " << kModeNames[m] << ": TD " << std::abs(got) << " FD " << std::abs(expected[m]) << " phase "
                << std::arg(got) << " / " << std::arg(expected[m]) << "; |TD - FD(kernel A,B)|/|FD| "
                << std::abs(got - expected_rec[m]) / std::abs(expected_rec[m]));
      // integrator: against the kernel's own A, B (tight); database: within the reconstruction error
      CHECK(std::abs(got - expected_rec[m]) < kIntegratorAgainstKernelRel * std::abs(expected_rec[m]));
      CHECK(std::abs(got - expected[m]) < kIntegratorAgainstDatabaseRel * std::abs(expected[m]));
    }
  }
}

TEST_CASE("cummins: free decay in surge and roll gives the natural periods and damping", "[timedomain]") {
  // surge (41 s, 3 % critical) and roll (22 s, 7 %) are the clean modes of the laden berth; sway and
  // yaw are coupled and 18-28 % damped (no clean decay to compare)
  const Case& c = laden_case();
  const CumminsSystem sys = cummins_system(c, 0.1);
  LinearRestoring lin(c.fd.system.stiffness());
  const ForceSampler none = [](double, double, Eigen::Index n, Eigen::MatrixXd& f, Eigen::VectorXd& eta) {
    f.setZero(6, n);
    eta.setZero(n);
  };
  for (int mode : {0, 3}) {
    IntegrationOptions io;
    io.transient_s = 0;
    io.duration_s = 8 * c.fd.modes.period_s[mode];
    io.output_step_s = 0.1;
    Vec6 x0 = Vec6::Zero();
    x0[mode] = mode < 3 ? 0.5 : units::to_rad(0.5);
    const SimulationRecord r = integrate(sys, lin, none, x0, io);
    std::vector<double> ups, peaks;
    const Eigen::VectorXd y = r.motion.col(mode);
    for (Eigen::Index i = 1; i + 1 < y.size(); ++i) {
      if (y[i - 1] < 0 && y[i] >= 0)
        ups.push_back(r.time_s[i - 1] + (r.time_s[i] - r.time_s[i - 1]) * (-y[i - 1]) / (y[i] - y[i - 1]));
      if (y[i] > y[i - 1] && y[i] >= y[i + 1] && y[i] > 0) peaks.push_back(y[i]);
    }
    REQUIRE(ups.size() >= 3);
    REQUIRE(peaks.size() >= 3);
    const double period = (ups.back() - ups.front()) / static_cast<double>(ups.size() - 1);
    const double expected = c.fd.modes.period_s[mode];
    const double delta = std::log(peaks[0] / peaks[2]) / 2.0;  // logarithmic decrement per cycle
    const double zeta = delta / std::sqrt(4 * units::pi * units::pi + delta * delta);
    INFO(kModeNames[mode] << " decay period " << period << " s (natural_modes " << expected << " s), zeta " << zeta
                          << " (natural_modes " << c.fd.modes.damping_ratio[mode] << ")");
    CHECK(std::abs(period - expected) < kDecayPeriodRel * expected);
    // natural_modes uses the diagonal B(w_n) only; the decay has the couplings and the memory
    CHECK(std::abs(zeta - c.fd.modes.damping_ratio[mode]) < kDecayDampingRel * c.fd.modes.damping_ratio[mode]);
  }
}

TEST_CASE("cummins: the default step 0.1 s is converged for the non-linear model with friction", "[timedomain]") {
  const Case& c = laden_case();
  const auto sea = waves::sea_state_from_parameters(0.6, 14, 5, 189, "none");
  Eigen::MatrixXd previous;
  std::vector<double> change;
  for (double dt : {0.25, 0.1, 0.05}) {
    SimulationOptions o;
    o.response.low_frequency = false;
    o.integration.time_step_s = dt;
    o.integration.transient_s = 0;
    o.integration.duration_s = 600;
    o.integration.ramp_s = 50;
    o.statistics.interval_s = 250;  // only the record is compared here
    const SimulationResult r = simulate_case(c.design, c.condition, c.db, sea, o);
    Eigen::MatrixXd lines(r.columns.rows(), 16);
    for (int l = 0; l < 16; ++l) lines.col(l) = r.quantities[9 + l].series;
    if (previous.size()) change.push_back(test::worst_change_over_std(lines, previous));
    previous = lines;
  }
  INFO("line-tension change / std, 0.25 -> 0.1 s: " << change[0]);
  INFO("line-tension change / std, 0.1 -> 0.05 s: " << change[1]);
  CHECK(change[1] < kTimeStepResidualOfStd);
  CHECK(change[1] < change[0]);
}
