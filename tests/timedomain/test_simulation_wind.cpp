// Wind gusts in the time domain against the frequency domain's gust response (docs/timedomain.md
// §11): a gust-only case (no waves) in the linear regime, several seeds; the record std of the
// motions and of the breast lines against `response`'s wind_low_frequency std within the sampling
// error of a Gaussian record of that length, computed from the frequency domain's own spectrum.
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
constexpr double kStandardErrorsCovered = 3.0;  // 99.7 % two-sided for a Gaussian mean
/// The gust band cut at 1 against 3 rad/s, same seeds: the harmonics above 1 rad/s in the response
/// std, held to a third of the 3 % sampling error of the seed mean (measured at most 0.07 %;
/// 0.065 % on 2026-12-25, build/test_simulation_wind -s).
constexpr double kGustBandCutResidualRel = 1e-2;

struct Run {
  std::vector<std::string> names;
  std::vector<double> fd_std, fd_se_rel;          // FD std, relative SE of one record's std
  std::vector<double> fd_expected_std;            // FD std with the record-mean removal
  std::vector<std::vector<double>> td_std;        // per quantity, per seed
};

// The December 1 berth: Withnell Bay laden at +1.3 m (report Table 6.3), its laden database.
struct DecemberBerth {
  Design design;
  HydroDatabase db;
  BerthCondition condition;
};

const DecemberBerth& december_berth() {
  static const DecemberBerth berth = [] {
    DecemberBerth b;
    b.design = load_design(test::source_path("designs/withnell-bay/design.json"));
    set_lengths_from_pretension(b.design);
    b.db = wamit::read_database(test::source_path("hydro/nw-laden-t10.95-h16.5"));
    b.condition.water_level_m = 1.3;
    b.condition.loading_pct = 100.0;
    return b;
  }();
  return berth;
}

Run gust_runs(bool linear, bool aerodynamic_damping, EnvironmentForceOptions::GustRoll gust_roll, int seeds, double duration_s,
              double wind_m_s, double gust_max_frequency_rad_s = GustRealisationOptions{}.max_frequency_rad_s) {
  const DecemberBerth& berth = december_berth();
  const Design& design = berth.design;
  const HydroDatabase& db = berth.db;
  const BerthCondition& condition = berth.condition;
  // no waves: the smallest sea state accepted (Hs 1e-6 m: wave forces ~1e-6 of a 1 m sea's)
  const auto sea = waves::sea_state_from_parameters(waves::min_significant_wave_height_m, 13.0, 3.3, 192.0, "none");
  Run run;
  for (int seed = 1; seed <= seeds; ++seed) {
    SimulationOptions o;
    o.linear = linear;
    o.mooring.fender_friction = false;  // the frequency domain has no friction
    o.response.environment.wind.speed_m_s = wind_m_s;
    o.response.environment.wind.direction_rad = units::to_rad(273.0);
    o.response.environment.wind.spectrum = environment::GustSpectrumKind::harris_dnv;
    o.environment.wind_relative_velocity = aerodynamic_damping;
    o.environment.gust_roll_moment = gust_roll;
    o.gusts.max_frequency_rad_s = gust_max_frequency_rad_s;
    o.integration.duration_s = duration_s;
    o.integration.transient_s = 600;
    o.waves.seed = static_cast<std::uint64_t>(seed);
    const SimulationResult r = simulate_case(design, condition, db, sea, o);
    const auto& fd = r.frequency_domain;
    if (seed == 1) {
      run.td_std.resize(r.quantities.size());
      for (std::size_t q = 0; q < r.quantities.size(); ++q) {
        run.names.push_back(r.quantities[q].quantity.name);
        const double s = r.quantities[q].frequency_domain.wind_low_frequency.std;
        run.fd_std.push_back(s);
        const Eigen::VectorXd spectrum = fd.wind_spectra.row(static_cast<Eigen::Index>(q)).transpose();
        run.fd_se_rel.push_back(0.5 * variance_relative_standard_error(fd.mu_rad_s, spectrum, duration_s));
        // E[sample variance] = m0 - Var(record mean) = m0 - pi S(0+) / T (one-sided S)
        const double var_mean = units::pi * spectrum[0] / duration_s;
        run.fd_expected_std.push_back(std::sqrt(std::max(0.0, s * s - var_mean)));
      }
    }
    for (std::size_t q = 0; q < r.quantities.size(); ++q) run.td_std[q].push_back(r.quantities[q].time_domain.std);
  }
  return run;
}

}  // namespace

TEST_CASE("simulation: gust response std equals the frequency domain's within sampling error", "[timedomain][wind]") {
  const int seeds = 4;
  const double duration = 2400;
  const Run run = gust_runs(true, false, EnvironmentForceOptions::GustRoll::when_tabulated, seeds, duration, 11.6);
  int checked = 0;
  for (std::size_t q = 0; q < run.names.size(); ++q) {
    const std::string& n = run.names[q];
    const bool wanted = n == "surge" || n == "sway" || n == "yaw" || n == "line 3" || n == "line 12";
    if (!wanted) continue;
    double mean = 0;
    for (double s : run.td_std[q]) mean += s / seeds;
    const double expected = run.fd_expected_std[q];
    const double se = run.fd_se_rel[q] * expected / std::sqrt(static_cast<double>(seeds));
    INFO(n << ": TD std " << mean << ", FD " << run.fd_std[q] << " (with the record mean removed " << expected << "), "
           << 100 * (mean / expected - 1) << " %, SE of the seed mean " << 100 * se / expected << " %");
    CHECK(std::abs(mean - expected) < kStandardErrorsCovered * se);
    ++checked;
  }
  CHECK(checked == 5);
}

TEST_CASE("simulation: gust response of the non-linear mooring (no friction) in the linear regime", "[timedomain][wind]") {
  // The same with the statics' full line, fender and dolphin model: at these motions (sway std
  // 7 mm) the tangent stiffness holds, so the std must agree within the same sampling error.
  const int seeds = 3;  // the non-linear model costs 6x the linearised one
  const double duration = 2400;
  const Run run = gust_runs(false, false, EnvironmentForceOptions::GustRoll::when_tabulated, seeds, duration, 11.6);
  int checked = 0;
  for (std::size_t q = 0; q < run.names.size(); ++q) {
    const std::string& n = run.names[q];
    if (!(n == "sway" || n == "yaw" || n == "line 3" || n == "line 12")) continue;
    double mean = 0;
    for (double s : run.td_std[q]) mean += s / seeds;
    const double expected = run.fd_expected_std[q];
    const double se = run.fd_se_rel[q] * expected / std::sqrt(static_cast<double>(seeds));
    INFO(n << ": TD std " << mean << ", FD " << expected << ", " << 100 * (mean / expected - 1) << " %, SE "
           << 100 * se / expected << " %");
    CHECK(std::abs(mean - expected) < kStandardErrorsCovered * se);
    ++checked;
  }
  CHECK(checked == 4);
}

TEST_CASE("simulation: the gust band's cut at 1 rad/s is converged", "[timedomain][wind]") {
  // The same seeds with the band to 1 and to 3 rad/s: the bins are the same (dw = 2 pi / duration)
  // and the draws go bin by bin, so the records differ only by the harmonics above 1 rad/s. Their
  // share of the response std must be well below the sampling error (3 % of the seed mean, above):
  // < 1 %, a third of it (measured here: at most 0.07 %).
  const Run low = gust_runs(true, false, EnvironmentForceOptions::GustRoll::when_tabulated, 2, 1200, 11.6, 1.0);
  const Run high = gust_runs(true, false, EnvironmentForceOptions::GustRoll::when_tabulated, 2, 1200, 11.6, 3.0);
  for (std::size_t q = 0; q < low.names.size(); ++q) {
    const std::string& n = low.names[q];
    if (!(n == "sway" || n == "yaw" || n == "line 3" || n == "line 12")) continue;
    for (std::size_t s = 0; s < 2; ++s) {
      INFO(n << " seed " << s + 1 << ": to 1 rad/s " << low.td_std[q][s] << ", to 3 rad/s " << high.td_std[q][s]);
      CHECK(std::abs(high.td_std[q][s] / low.td_std[q][s] - 1) < kGustBandCutResidualRel);
    }
  }
}

TEST_CASE("simulation: the default step 0.1 s is converged with wind, gusts and current", "[timedomain][wind]") {
  // As the wave-only step test (test_cummins): the same seed at 0.25, 0.1 and 0.05 s, non-linear
  // mooring with fender friction, now with the December 1 wind (11.6 m/s across the ship, Harris-DNV
  // gusts, relative-velocity aerodynamic damping) and a 0.3 m/s current on a 0.8 m swell. The
  // environment forces are evaluated each step from the ship's velocity (EnvironmentForce), so
  // they enter the integrator's error like the mooring does.
  /// Line-tension change from 0.1 to 0.05 s over the line std: the step residual; the wave-only
  /// bound of test_cummins (2 %, not derived; measured here 0.18 % on 2026-12-25, 1.2 % from 0.25
  /// to 0.1 s; wave-only 0.15 %).
  constexpr double kWindTimeStepResidualOfStd = 0.02;
  const DecemberBerth& berth = december_berth();
  const Design& design = berth.design;
  const HydroDatabase& db = berth.db;
  const BerthCondition& condition = berth.condition;
  const auto sea = waves::sea_state_from_parameters(0.8, 14, 3.3, 192, "none");
  Eigen::MatrixXd previous;
  std::vector<double> change;
  for (double dt : {0.25, 0.1, 0.05}) {
    SimulationOptions o;
    o.response.low_frequency = false;
    o.response.environment.wind.speed_m_s = 11.6;
    o.response.environment.wind.direction_rad = units::to_rad(273.0);
    o.response.environment.wind.spectrum = environment::GustSpectrumKind::harris_dnv;
    o.response.environment.current.speed_m_s = 0.3;
    o.response.environment.current.direction_rad = units::to_rad(200.0);
    o.environment.wind_relative_velocity = true;
    o.integration.time_step_s = dt;
    o.integration.transient_s = 0;
    o.integration.duration_s = 600;
    o.integration.ramp_s = 50;
    o.statistics.interval_s = 250;  // only the record is compared here
    o.waves.seed = 3;
    const SimulationResult r = simulate_case(design, condition, db, sea, o);
    std::vector<int> lines;
    for (std::size_t q = 0; q < r.quantities.size(); ++q)
      if (r.quantities[q].quantity.kind == response::QuantityKind::line) lines.push_back(static_cast<int>(q));
    REQUIRE(lines.size() == 16);
    Eigen::MatrixXd tensions(r.quantities[static_cast<std::size_t>(lines[0])].series.size(), 16);
    for (int l = 0; l < 16; ++l) tensions.col(l) = r.quantities[static_cast<std::size_t>(lines[static_cast<std::size_t>(l)])].series;
    if (previous.size()) {
      REQUIRE(previous.rows() == tensions.rows());  // same output step whatever the time step
      change.push_back(test::worst_change_over_std(tensions, previous));
    }
    previous = tensions;
  }
  WARN("wind, gusts and current: line-tension change / std, 0.25 -> 0.1 s: " << change[0] << ", 0.1 -> 0.05 s: " << change[1]);
  CHECK(change[1] < kWindTimeStepResidualOfStd);
  CHECK(change[1] < change[0]);
}
