// Wind gusts in the spectral solver (issue 11): the low-frequency gust response of a single degree
// of freedom against the closed-form integral of |H|^2 (2 F / U)^2 S_u, and the grid convergence.
#include <catch2/catch.hpp>
#include <cmath>

#include "moorspec/core/json_input.hpp"
#include "moorspec/response/response.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::response;

namespace {

// Tolerances, each with where it comes from (measured: build/test_response_environment -s, 2026-12-25).
/// The solver's low-frequency grid (5e-4 rad/s steps to 4 wn) against a 400 000-point midpoint
/// rule of the same closed-form integrand on the same range: the grid's quadrature error, measured
/// 5.7e-5 (Harris), 7.7e-5 (API), 5.4e-5 with the Vickery admittance; 1e-3 not derived.
constexpr double kLowFrequencyGridQuadratureRel = 1e-3;
/// What the range [mu_min, 4 wn] leaves out: the closed form from 1e-6 to 40 wn adds this much at
/// most (measured 0.20 % Harris, 0.16 % API, unchanged on 2026-12-25); 0.5 % not derived.
constexpr double kLowFrequencyRangeTruncationRel = 0.005;
/// The admitted force spectrum is the plain one times chi^2, evaluated here independently: the
/// same products in another order, round-off only (measured 3.9e-16).
constexpr double kAdmittanceRoundOffRel = 1e-12;
/// December 1 wind std with the LF step halved and the points doubled: grid convergence, measured
/// 0.126 % worst over the lines (docs/wind-current.md states 0.083 %); 1 % not derived.
constexpr double kWindGridConvergenceRel = 0.01;
/// B22 = 2 F2 / V read back as the difference of two systems' damping (with and without current):
/// cancellation of the shared radiation/viscous part, measured 6.3e-13; 1e-4 not derived.
constexpr double kCurrentDampingDifferenceRel = 1e-4;

HydroDatabase still_database() {
  HydroDatabase db;
  db.source = "synthetic, no hydrodynamics";
  db.water_depth_m = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 50; ++i) db.omega_rad_s.push_back(0.01 + 0.06 * i);
  db.heading_rad = {0.0, units::pi};
  db.added_mass.assign(db.omega_rad_s.size(), Mat6::Zero());
  db.radiation_damping.assign(db.omega_rad_s.size(), Mat6::Zero());
  db.excitation.values.assign(db.omega_rad_s.size() * 2, Vec6c::Zero());
  db.excitation.mode_present.fill(true);
  db.has_hydrostatics = true;
  return db;
}

// Sway SDOF: m = 1.5e8 kg (LNG carrier + added mass), k = 3e6 N/m -> Tn = 44 s, zeta = 5 %, under
// a mean sway wind force f2 = 1.2 MN at U10 = 11.6 m/s.
struct SwaySdof {
  double m = 1.5e8, k = 3.0e6, wn = std::sqrt(k / m), c = 2 * 0.05 * m * wn;
  double u10 = 11.6, f2 = 1.2e6;  // [m/s], mean sway wind force [N]
  MotionSystem sys;
  NaturalModes modes;
  EnvironmentSetup env;
  SwaySdof() {
    sys.mass = Mat6::Identity() * m;
    sys.hydrostatic_stiffness = Mat6::Identity() * k;
    sys.linear_damping = Mat6::Identity() * c;
    modes.period_s[1] = 2 * units::pi / wn;
    modes.damping_ratio[1] = 0.05;
    env.wind = env.gusts = true;
    env.wind_speed_10m_m_s = u10;
    env.wind_load[1] = f2;
  }
};

}  // namespace

TEST_CASE("gust response of a single degree of freedom matches the closed-form integral", "[response][wind]") {
  SwaySdof sdof;
  const double m = sdof.m, k = sdof.k, wn = sdof.wn, c = sdof.c, u10 = sdof.u10, f2 = sdof.f2;
  const MotionSystem& sys = sdof.sys;
  const NaturalModes& modes = sdof.modes;
  EnvironmentSetup& env = sdof.env;
  Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(1, 6);
  rows(0, 1) = 1.0;  // sway displacement
  const HydroDatabase db = still_database();
  for (auto kind : {environment::GustSpectrumKind::harris_dnv, environment::GustSpectrumKind::api}) {
    env.load_case.wind.spectrum = kind;
    environment::GustSpectrum g;
    g.kind = kind;
    g.mean_speed_10m_m_s = u10;
    const double mu_max = 4 * wn, step = 5e-4;
    DriftOptions o;
    const auto force = wind_force_spectrum(env, step, static_cast<std::size_t>(mu_max / step) + 2);
    const LowFrequencyResponse lf = low_frequency_response(db, sys, force, rows, modes, mu_max, o);
    const double solver = row_moments(lf.mu_rad_s, lf.spectra, 0).m0;
    // Closed form of the same integral on the same range, by a fine independent midpoint rule.
    const double a = lf.mu_rad_s[0], b = lf.mu_rad_s[lf.mu_rad_s.size() - 1];
    const int n = 400000;
    double exact = 0;
    for (int i = 0; i < n; ++i) {
      const double w = a + (b - a) * (i + 0.5) / n;
      const double h2 = 1.0 / ((k - m * w * w) * (k - m * w * w) + (c * w) * (c * w));
      exact += h2 * (2 * f2 / u10) * (2 * f2 / u10) * g.density(w) * (b - a) / n;
    }
    INFO(environment::gust_spectrum_name(kind) << ": solver " << solver << " m^2, closed form " << exact);
    CHECK(solver == Approx(exact).epsilon(kLowFrequencyGridQuadratureRel));
    // The range [mu_min, 4 wn] misses little: the closed form from 1e-6 to 40 wn adds < 0.5 %.
    double wide = 0;
    const int nw = 800000;
    const double la = std::log(1e-6), lb = std::log(40 * wn);
    for (int i = 0; i < nw; ++i) {
      const double w = std::exp(la + (lb - la) * (i + 0.5) / nw);
      const double h2 = 1.0 / ((k - m * w * w) * (k - m * w * w) + (c * w) * (c * w));
      wide += h2 * (2 * f2 / u10) * (2 * f2 / u10) * g.density(w) * w * (lb - la) / nw;
    }
    CHECK(wide / exact - 1.0 < kLowFrequencyRangeTruncationRel);
  }
}

TEST_CASE("gust admittance: SDOF closed form with chi^2, frontal area for surge, lateral for sway and yaw",
          "[response][wind][admittance]") {
  SwaySdof sdof;  // the system of the test above
  const double m = sdof.m, k = sdof.k, wn = sdof.wn, c = sdof.c, u10 = sdof.u10, f2 = sdof.f2;
  const double lateral = 9000.0, frontal = 1100.0;
  const MotionSystem& sys = sdof.sys;
  const NaturalModes& modes = sdof.modes;
  EnvironmentSetup& env = sdof.env;
  env.wind_load[0] = 0.3e6;
  env.wind_load[5] = 4.0e7;
  env.ship.lateral_windage_m2 = lateral;
  env.ship.frontal_windage_m2 = frontal;
  env.load_case.wind.spectrum = environment::GustSpectrumKind::harris_dnv;
  environment::GustSpectrum g;
  g.mean_speed_10m_m_s = u10;
  const double mu_max = 4 * wn, step = 5e-4;
  const std::size_t count = static_cast<std::size_t>(mu_max / step) + 2;
  const auto plain = wind_force_spectrum(env, step, count);
  env.load_case.wind.admittance = environment::GustAdmittance::vickery;
  const auto admitted = wind_force_spectrum(env, step, count);
  // chi^2 written out here, independently of environment::admittance_squared.
  auto chi2 = [&](double w, double area) {
    const double x = 2.0 * (w / (2 * units::pi)) * std::sqrt(area) / u10;
    return 1.0 / ((1.0 + std::pow(x, 4.0 / 3.0)) * (1.0 + std::pow(x, 4.0 / 3.0)));
  };
  for (std::size_t j : {std::size_t(10), count / 3, count - 1}) {
    const double w = step * static_cast<double>(j);
    CHECK(admitted.s[j](0, 0) == Approx(plain.s[j](0, 0) * chi2(w, frontal)).epsilon(kAdmittanceRoundOffRel));
    CHECK(admitted.s[j](1, 1) == Approx(plain.s[j](1, 1) * chi2(w, lateral)).epsilon(kAdmittanceRoundOffRel));
    CHECK(admitted.s[j](2, 2) == Approx(plain.s[j](2, 2) * chi2(w, lateral)).epsilon(kAdmittanceRoundOffRel));
    CHECK(admitted.s[j](0, 1) == Approx(plain.s[j](0, 1) * std::sqrt(chi2(w, frontal) * chi2(w, lateral))).epsilon(kAdmittanceRoundOffRel));
  }
  Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(1, 6);
  rows(0, 1) = 1.0;
  DriftOptions o;
  const HydroDatabase db = still_database();
  const LowFrequencyResponse lf = low_frequency_response(db, sys, admitted, rows, modes, mu_max, o);
  const double solver = row_moments(lf.mu_rad_s, lf.spectra, 0).m0;
  const double a = lf.mu_rad_s[0], b = lf.mu_rad_s[lf.mu_rad_s.size() - 1];
  const int n = 400000;
  double exact = 0, quasi_steady = 0;
  for (int i = 0; i < n; ++i) {
    const double w = a + (b - a) * (i + 0.5) / n;
    const double h2 = 1.0 / ((k - m * w * w) * (k - m * w * w) + (c * w) * (c * w));
    const double s = h2 * (2 * f2 / u10) * (2 * f2 / u10) * g.density(w) * (b - a) / n;
    exact += s * chi2(w, lateral);
    quasi_steady += s;
  }
  INFO("solver " << solver << " m^2, closed form " << exact << ", without admittance " << quasi_steady);
  CHECK(solver == Approx(exact).epsilon(kLowFrequencyGridQuadratureRel));  // the bound of the test above
  CHECK(exact < 0.9 * quasi_steady);             // a 44 s mode on 9000 m^2: a real reduction
}

TEST_CASE("December 1 wind: LF grid convergence and the report's findings (7.2)", "[response][wind][withnell]") {
  Design design = load_design(test::source_path("designs/withnell-bay/design.json"));
  set_lengths_from_pretension(design);
  const BerthCondition c{1.3, 100.0, Vec6::Zero()};
  const LoadingCondition loading = design.ship.at_loading(100.0);
  const DatabaseChoice db = choose_database(test::source_path("hydro"), loading.draft_m, 1.3 - design.jetty.bottom_level_m);
  const auto sea = waves::read_sea_state(JsonView(nlohmann::json::parse(R"({"hs_m": 0.12, "tm01_s": 13.0,
      "gamma": 3.3, "direction_deg": 192})"), "dec1"));
  auto run = [&](environment::GustSpectrumKind kind, int points, double step) {
    ResponseOptions o;
    o.environment.wind.speed_m_s = 11.6;
    o.environment.wind.direction_rad = units::to_rad(273.0);
    o.environment.wind.spectrum = kind;
    o.drift.low_frequency_points = points;
    o.drift.omega_step_rad_s = step;
    return analyse(design, c, db.database, sea, o);
  };
  const ResponseResult base = run(environment::GustSpectrumKind::harris_dnv, 160, 0.002);
  const ResponseResult fine = run(environment::GustSpectrumKind::harris_dnv, 320, 0.001);
  const ResponseResult api = run(environment::GustSpectrumKind::api, 160, 0.002);
  for (std::size_t i = 0; i < base.quantities.size(); ++i) {
    const auto& q = base.quantities[i];
    if (q.quantity.kind != QuantityKind::line) continue;
    // Grid: halving the difference-frequency step and doubling the LF points moves the wind std
    // by less than 1 % (measured: docs/wind-current.md).
    CHECK(q.wind_low_frequency.std == Approx(fine.quantities[i].wind_low_frequency.std).epsilon(kWindGridConvergenceRel));
    const int id = q.quantity.index + 1;
    if ((id >= 3 && id <= 5) || (id >= 12 && id <= 14)) {
      INFO("breast line " << id);
      // 7.2: the wave part of the breast-line dynamics exceeds the wind part ...
      CHECK(q.wave_frequency.std > q.wind_low_frequency.std);
      // ... and the API spectrum gives larger gust loads than Harris-DNV.
      CHECK(api.quantities[i].wind_low_frequency.std > 1.2 * q.wind_low_frequency.std);
    }
  }
}

TEST_CASE("current from a sea-state file: steady force in the statics and linear damping", "[response][current]") {
  Design design = load_design(test::source_path("designs/withnell-bay/design.json"));
  set_lengths_from_pretension(design);
  const BerthCondition c{1.3, 100.0, Vec6::Zero()};
  const LoadingCondition loading = design.ship.at_loading(100.0);
  const DatabaseChoice db = choose_database(test::source_path("hydro"), loading.draft_m, 1.3 - design.jetty.bottom_level_m);
  const auto sea = waves::read_sea_state(JsonView(nlohmann::json::parse(R"({"hs_m": 0.12, "tm01_s": 13.0,
      "gamma": 3.3, "direction_deg": 192, "current": {"speed_m_s": 0.4, "direction_deg": 90, "linear_damping": true}})"),
                                                   "current.json"));
  REQUIRE(sea.current);
  ResponseOptions o;
  o.environment.current.speed_m_s = sea.current->speed_m_s;
  o.environment.current.direction_rad = units::to_rad(sea.current->direction_deg);
  o.environment.current.linear_damping = sea.current->linear_damping;
  const ResponseResult with = analyse(design, c, db.database, sea, o);
  const ResponseResult without = analyse(design, c, db.database, sea, ResponseOptions{});
  const double f2 = with.environment.current_load[1];
  CHECK(f2 > 0);  // flows to port: pushes the ship off the jetty
  CHECK(with.equilibrium.displacement[1] > without.equilibrium.displacement[1]);
  // Beam current: B22 = 2 F2 / V added to the system's linear damping.
  CHECK(with.system.linear_damping(1, 1) - without.system.linear_damping(1, 1) == Approx(2 * f2 / 0.4).epsilon(kCurrentDampingDifferenceRel));
  // A sea-state wind without a height is bad input.
  CHECK_THROWS_WITH(waves::read_sea_state(JsonView(nlohmann::json::parse(R"({"hs_m": 0.1, "tp_s": 12, "direction_deg": 180,
      "wind": {"speed_m_s": 10, "direction_deg": 90}})"), "nowind.json")), Catch::Contains("unknown height"));
}
