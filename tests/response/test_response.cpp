// Spectral response solver: closed-form SDOF, energy by quadrature, reference-point transport,
// the tanker's own WAMIT RAOs, free-floating natural periods, symmetry, Jacobian quadratic form,
// Monte-Carlo 10-minute maxima, bad input.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>

#include "moorspec/response/response.hpp"
#include "moorspec/hydro/wamit.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::response;

namespace {

constexpr double kPi = units::pi;

// Tolerances, each with where it comes from.
/// Two evaluations of the same algebra (the closed-form SDOF transfer function and the solver's
/// solve; two exact rigid-body transports): they differ by double round-off only.
constexpr double kRoundOffRelTol = 1e-12;
/// The same exact transport through 6x6 complex solves of different conditioning (CoG system moved
/// to the origin vs the hydro module's solve about the origin; a database re-referenced 20 m away):
/// round-off amplified by the systems' condition numbers, well inside 1e-8.
constexpr double kTransportRelTol = 1e-8;
/// The solver's integration grid (refined at the resonance, zeta 0.01) against an exact or
/// 400 000-interval Simpson integral of the same closed-form spectrum: the grid's quadrature error
/// at the peak is held to 0.2 %.
constexpr double kGridQuadratureRelTol = 2e-3;
/// The tanker's RAOs solved here from its WAMIT .1/.3/.frc against WAMIT's own .4: the same data,
/// the .4 printed to a few significant digits; median and 90th percentile within 1 %.
constexpr double kWamitRaoRelTol = 0.01;
/// Trapezoidal m0 of the Jacobian quadratic form on the response grid vs the solver's line std: the
/// same sum in another order (round-off of a few hundred terms).
constexpr double kQuadraticFormRelTol = 1e-9;
/// Fixed-point natural periods: the iteration stops at a relative period change below 1e-7
/// (natural_modes), an order of magnitude inside this.
constexpr double kFixedPointPeriodRelTol = 1e-6;
/// The CoG mass matrix's static-moment couplings m zG, m xG after the exact transport: they cancel
/// to round-off of m zG (measured exactly 0, -s on 2026-12-25); 1e-6 of m is a margin, not derived.
constexpr double kCogCouplingRoundOffRel = 1e-6;
/// natural_modes (stops at 1e-7 period change) against hydro's natural_periods (stops at 1e-9) on
/// the same decoupled fixed point: measured 3.3e-9 (-s, 2026-12-25); no derivation of 1e-4.
constexpr double kDecoupledFixedPointRel = 1e-4;
/// Coupled CoG eigen-periods against the uncoupled estimates: the physical coupling effect, not an
/// error. Measured heave 1.6 %, roll 3.1 % (-s, 2026-12-25); the 3 % and 5 % are not derived.
constexpr double kHeaveCouplingShiftRel = 0.03;
constexpr double kRollCouplingShiftRel = 0.05;
/// Head and following seas: sway, roll, yaw vanish by symmetry; what remains is the WAMIT file's
/// small antisymmetric excitation at 0 and 180 deg (measured 1.1e-7 of the symmetric motions, -s,
/// 2026-12-25); 1e-3 not derived.
constexpr double kHeadSeaAntisymmetricRel = 1e-3;
/// Monte-Carlo 10-minute maxima (144 intervals): the mean within 3.5 standard errors (two-sided
/// 5e-4 under a normal sample mean) plus 1 % for eq. 6.3's independent-amplitude idealisation;
/// measured 1.0 standard error (1.2 %). The sample std of 144 maxima has a relative standard error
/// ~1/sqrt(2*143) = 6 % for a normal sample (more for the skewed maxima), so 20 % is about 3
/// standard errors; measured 2.9 % (-s, 2026-12-25).
constexpr double kMonteCarloMeanStandardErrors = 3.5;
constexpr double kMaximaIndependenceBiasRel = 0.01;
constexpr double kMonteCarloStdRel = 0.2;
/// A labelled coupled period against its own eigen-problem at A(2 pi / T): the fixed point stops at
/// a 1e-7 relative change per iteration (natural_modes), measured 2.9e-9 (-s, 2026-12-25); 1e-5 not
/// derived.
constexpr double kCoupledFixedPointRel = 1e-5;

// A body with no hydrodynamics: constant mass, stiffness, damping per mode; excitation F0 in one
// mode only (the same for every heading unless `heading_dependent`).
HydroDatabase synthetic_database(const std::vector<double>& omega, const std::vector<double>& headings, int mode,
                                 double f0, bool symmetric = true) {
  HydroDatabase db;
  db.source = "synthetic";
  db.water_depth_m = std::numeric_limits<double>::infinity();
  db.omega_rad_s = omega;
  db.heading_rad = headings;
  db.port_starboard_symmetric = symmetric;
  db.added_mass.assign(omega.size(), Mat6::Zero());
  db.radiation_damping.assign(omega.size(), Mat6::Zero());
  db.excitation.values.assign(omega.size() * headings.size(), Vec6c::Zero());
  db.excitation.mode_present.fill(true);
  for (auto& x : db.excitation.values) x[mode] = f0;
  db.has_hydrostatics = true;
  return db;
}

std::vector<double> linspace(double a, double b, int n) {
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i) v[i] = a + (b - a) * i / (n - 1);
  return v;
}

MotionSystem sdof_system(double m, double k, double c) {
  MotionSystem s;
  // Heave is the SDOF; the other modes get inertia and stiffness so Z stays regular (no excitation).
  s.mass = Mat6::Identity() * m;
  s.hydrostatic_stiffness = Mat6::Identity() * k;
  s.linear_damping = Mat6::Identity() * c;
  return s;
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * (v.size() - 1))];
}

}  // namespace

TEST_CASE("SDOF mass-spring-damper matches its closed form", "[response]") {
  const double m = 2.0e6, k = 8.0e6, c = 2.0e5, f0 = 1.0e5;  // wn = 2 rad/s, zeta = 0.025
  const auto omega = linspace(0.2, 6.0, 300);
  const HydroDatabase db = synthetic_database(omega, {0.0, kPi}, 2, f0);
  const MotionSystem s = sdof_system(m, k, c);
  Eigen::VectorXd w = Eigen::Map<const Eigen::VectorXd>(omega.data(), 300);
  const TransferTable t = compute_transfer(db, s, w, Eigen::MatrixXd::Zero(0, 6));
  double worst = 0;
  for (Eigen::Index f = 0; f < w.size(); ++f) {
    const Complex exact = f0 / Complex(k - m * w[f] * w[f], c * w[f]);
    const Complex xi = t.motion[f * t.heading_count()][2];
    worst = std::max(worst, std::abs(xi - exact) / std::abs(exact));
    for (int i : {0, 1, 3, 4, 5}) REQUIRE(std::abs(t.motion[f * t.heading_count()][i]) == 0.0);
  }
  CHECK(worst < kRoundOffRelTol);
}

TEST_CASE("response variance by the solver's grid equals quadrature of the closed form", "[response]") {
  const double m = 2.0e6, k = 8.0e6, c = 8.0e4, f0 = 1.0e5;  // wn = 2 rad/s, zeta = 0.01
  const double wn = std::sqrt(k / m), zeta = c / (2 * std::sqrt(k * m));
  const auto omega = linspace(0.05, 8.0, 200);
  const HydroDatabase db = synthetic_database(omega, {0.0, kPi}, 2, f0);
  const MotionSystem s = sdof_system(m, k, c);
  auto h2 = [&](double x) { return f0 * f0 / (std::pow(k - m * x * x, 2) + c * c * x * x); };
  // Heave variance m0 by the solver's own chain: integration grid over 0.05-8 rad/s refined at the
  // resonance, transfer functions, response spectra, moments. `grid` receives the frequencies.
  auto solver_m0 = [&](const waves::DirectionalSeaState& sea, Eigen::VectorXd* grid) {
    waves::FrequencyGridOptions g;
    g.omega_min_rad_s = 0.05;
    g.omega_max_rad_s = 8.0;
    g.resonance_frequencies_rad_s = {wn};
    g.resonance_damping_ratios = {zeta};
    *grid = waves::integration_frequencies(sea, g);
    const TransferTable t = compute_transfer(db, s, *grid, Eigen::MatrixXd::Identity(6, 6));
    SpectrumWorkspace ws;
    response_spectra(t, sea, ws);
    return row_moments(*grid, ws.spectra, 2).m0;
  };

  SECTION("white noise over a wide band vs pi S0 F0^2 / (2 k c)") {
    const double s0 = 0.01;  // m^2 s/rad
    auto spec = std::make_shared<waves::TabulatedSpectrum>(std::vector<double>{0.05, 8.0}, std::vector<double>{s0, s0},
                                                           waves::FrequencyUnit::rad_per_s, "white");
    waves::WaveSystem sys;
    sys.spectrum = spec;
    sys.direction_rad = kPi;
    const auto sea = waves::make_sea_state({sys});
    Eigen::VectorXd w;
    const double m0 = solver_m0(sea, &w);
    // Closed form over (0, inf) minus the (tiny) parts outside the band, by fine quadrature.
    double outside = 0;
    for (int i = 0; i < 20000; ++i) {
      const double x = 0.05 * (i + 0.5) / 20000;
      outside += h2(x) * 0.05 / 20000;
    }
    for (int i = 0; i < 200000; ++i) {
      const double x = 8.0 + 400.0 * (i + 0.5) / 200000;
      outside += h2(x) * 400.0 / 200000;
    }
    const double exact = s0 * (f0 * f0 * kPi / (2 * k * c) - outside);
    INFO("grid points " << w.size() << " m0 " << m0 << " exact " << exact);
    CHECK(std::abs(m0 / exact - 1) < kGridQuadratureRelTol);
  }

  SECTION("narrow JONSWAP near the resonance vs composite Simpson") {
    waves::WaveSystem sys;
    sys.spectrum = waves::make_jonswap({1.0, 2 * kPi / 1.9, 7.0});
    sys.direction_rad = kPi;
    const auto sea = waves::make_sea_state({sys});
    Eigen::VectorXd w;
    const double m0 = solver_m0(sea, &w);
    const int n = 400000;
    const double a = 0.05, b = 8.0, hstep = (b - a) / n;
    double simpson = 0;
    for (int i = 0; i <= n; ++i) {
      const double x = a + i * hstep;
      const double wgt = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      simpson += wgt * h2(x) * sea.density_m2s_rad(x);
    }
    simpson *= hstep / 3;
    INFO("grid points " << w.size() << " m0 " << m0 << " simpson " << simpson);
    CHECK(std::abs(m0 / simpson - 1) < kGridQuadratureRelTol);
  }
}

TEST_CASE("tanker: WAMIT .4 RAOs through the solver, transport to the origin", "[response][tanker]") {
  const HydroDatabase db = wamit::read_database(test::shared_data("wamit/mss-tanker/tanker"));
  REQUIRE(db.mass_matrix);
  REQUIRE(db.centre_of_gravity_m);
  REQUIRE(!db.reference_rao.empty());
  const MotionSystem s = database_motion_system(db);  // zero mooring, .frc mass and damping
  // The CoG system is the database system moved by T: the static-moment couplings m zG (surge-pitch,
  // sway-roll) and m xG (heave-pitch) vanish. (The tanker .frc omits the sway-yaw term m xG, so
  // M_G(1,5) = -m xG remains: the .4 was computed with that matrix, so it is used as read.)
  CHECK(std::abs(s.mass(0, 4)) < kCogCouplingRoundOffRel * s.mass(0, 0));
  CHECK(std::abs(s.mass(1, 3)) < kCogCouplingRoundOffRel * s.mass(0, 0));
  CHECK(std::abs(s.mass(2, 4)) < kCogCouplingRoundOffRel * s.mass(0, 0));
  const Eigen::VectorXd w = Eigen::Map<const Eigen::VectorXd>(db.omega_rad_s.data(), db.frequency_count());
  const TransferTable t = compute_transfer(db, s, w, Eigen::MatrixXd::Zero(0, 6));
  // The solver completes the 19 stored headings (0..180) by symmetry; map back to the .4 grid.
  std::vector<std::size_t> index;
  for (double beta : db.heading_rad) {
    const FrequencyBracket hb = t.heading_bracket(beta);
    REQUIRE(hb.weight_upper == 0.0);
    index.push_back(hb.lower);
  }
  ModeTable at_origin;
  at_origin.mode_present.fill(true);
  at_origin.values.resize(db.frequency_count() * db.heading_count());
  double transport_error = 0;
  for (std::size_t f = 0; f < db.frequency_count(); ++f)
    for (std::size_t h = 0; h < db.heading_count(); ++h) {
      const Vec6c xi_o = s.transport.cast<Complex>() * t.motion[f * t.heading_count() + index[h]];  // xi_O = T xi_G
      at_origin.values[db.flat_index(f, h)] = xi_o;
      // Independent: the hydro module solves about the origin with M_O, C_O directly.
      if (2 * kPi / db.omega_rad_s[f] >= 5.0) {
        const Vec6c ref = free_floating_rao(db, f, h);
        transport_error = std::max(transport_error, (xi_o - ref).norm() / ref.norm());
      }
    }
  INFO("max |T xi_G - xi_O(hydro)| / |xi_O| = " << transport_error);
  CHECK(transport_error < kTransportRelTol);
  const RaoComparison cmp = compare_raos(db, at_origin, db.reference_rao, 5.0, 0.01);
  INFO("components " << cmp.component_count << " median " << cmp.median_relative_error << " p90 "
                     << cmp.p90_relative_error << " p99 " << cmp.p99_relative_error);
  CHECK(cmp.component_count > 2000);
  CHECK(cmp.median_relative_error < kWamitRaoRelTol);
  CHECK(cmp.p90_relative_error < kWamitRaoRelTol);

  SECTION("the CoG RAO of a database referenced elsewhere equals the rigid-body transport") {
    // Re-reference the whole database to a point P (r_P = 20 m aft, 3 m to starboard, 5 m down):
    // the solver must give the same CoG motions.
    const Vec3 p(-20.0, -3.0, -5.0);
    const Mat6 tp = rigid_body_transport(p);  // xi_O = T(P - O) xi_P
    HydroDatabase moved = db;
    for (std::size_t f = 0; f < db.frequency_count(); ++f) {
      moved.added_mass[f] = tp.transpose() * db.added_mass[f] * tp;
      moved.radiation_damping[f] = tp.transpose() * db.radiation_damping[f] * tp;
    }
    for (auto& x : moved.excitation.values) x = tp.transpose().cast<Complex>() * x;
    moved.hydrostatic_stiffness = tp.transpose() * db.hydrostatic_stiffness * tp;
    moved.mass_matrix = tp.transpose() * *db.mass_matrix * tp;
    moved.external_damping = tp.transpose() * *db.external_damping * tp;
    moved.centre_of_gravity_m = *db.centre_of_gravity_m - p;
    // Off the centreline the coefficients lose the port/starboard pattern: no mirror completion.
    moved.port_starboard_symmetric = false;
    const MotionSystem s2 = database_motion_system(moved);
    const TransferTable t2 = compute_transfer(moved, s2, w, Eigen::MatrixXd::Zero(0, 6));
    REQUIRE(t2.heading_count() == db.heading_count());
    double worst = 0;
    for (std::size_t f = 0; f < db.frequency_count(); ++f)
      for (std::size_t h = 0; h < db.heading_count(); ++h) {
        const Vec6c& a = t.motion[f * t.heading_count() + index[h]];
        const Vec6c& b = t2.motion[f * t2.heading_count() + h];
        worst = std::max(worst, (b - a).norm() / std::max(1e-12, a.norm()));
      }
    CHECK(worst < kTransportRelTol);
  }
}

TEST_CASE("tanker: free-floating heave and roll periods match the database's own", "[response][tanker]") {
  const HydroDatabase db = wamit::read_database(test::shared_data("wamit/mss-tanker/tanker"));
  const auto own = natural_periods(db);  // uncoupled fixed point about the origin (hydro module)
  SECTION("decoupled system about the origin reproduces the uncoupled fixed point") {
    HydroDatabase diag = db;
    for (auto& a : diag.added_mass) a = Mat6(a.diagonal().asDiagonal());
    MotionSystem s;
    s.mass = Mat6(db.mass_matrix->diagonal().asDiagonal());
    s.hydrostatic_stiffness = Mat6(db.hydrostatic_stiffness.diagonal().asDiagonal());
    const NaturalModes modes = natural_modes(diag, s);
    for (int i : {2, 3, 4}) CHECK(modes.period_s[i] == Approx(own[i].period_s).epsilon(kDecoupledFixedPointRel));
  }
  SECTION("coupled periods about the CoG: heave and roll within the coupling effect") {
    const MotionSystem s = database_motion_system(db);
    const NaturalModes modes = natural_modes(db, s);
    INFO("heave " << modes.period_s[2] << " vs " << own[2].period_s << ", roll " << modes.period_s[3] << " vs "
                  << own[3].period_s << ", pitch " << modes.period_s[4] << " vs " << own[4].period_s);
    // Heave-pitch and sway-roll-yaw coupling (A, C off-diagonals, free sway and yaw) shift the
    // eigen-periods from the uncoupled estimates by a few percent.
    CHECK(modes.period_s[2] == Approx(own[2].period_s).epsilon(kHeaveCouplingShiftRel));
    CHECK(modes.period_s[3] == Approx(own[3].period_s).epsilon(kRollCouplingShiftRel));
    CHECK(!std::isfinite(modes.period_s[0]));  // free floating: no surge, sway, yaw restoring
    CHECK(!std::isfinite(modes.period_s[5]));
  }
}

TEST_CASE("tanker: head and following seas give no sway, roll, yaw", "[response][tanker]") {
  const HydroDatabase db = wamit::read_database(test::shared_data("wamit/mss-tanker/tanker"));
  REQUIRE(db.port_starboard_symmetric);
  Mat6 k = Mat6::Zero();
  k(0, 0) = 2e6;
  k(1, 1) = 3e6;
  k(5, 5) = 4e10;  // a symmetric mooring
  const MotionSystem s = database_motion_system(db, k);
  Eigen::VectorXd w = Eigen::VectorXd::LinSpaced(60, 0.2, 1.5);
  const TransferTable t = compute_transfer(db, s, w, Eigen::MatrixXd::Zero(0, 6));
  for (double beta : {0.0, kPi}) {
    const FrequencyBracket hb = t.heading_bracket(beta);
    REQUIRE(hb.weight_upper == 0.0);
    double anti = 0, sym = 0;
    for (Eigen::Index f = 0; f < w.size(); ++f) {
      const Vec6c& xi = t.motion[f * t.heading_count() + hb.lower];
      anti = std::max({anti, std::abs(xi[1]), std::abs(xi[3]) * 100, std::abs(xi[5]) * 100});
      sym = std::max({sym, std::abs(xi[0]), std::abs(xi[2]), std::abs(xi[4]) * 100});
    }
    INFO("beta " << beta << ": antisymmetric " << anti << " symmetric " << sym);
    CHECK(anti < kHeadSeaAntisymmetricRel * sym);
  }
}

TEST_CASE("Withnell design + tanker database: line std is the Jacobian quadratic form", "[response][tanker]") {
  Design design = load_design(test::source_path("designs/withnell-bay/design.json"));
  set_lengths_from_pretension(design);
  const HydroDatabase db = wamit::read_database(test::shared_data("wamit/mss-tanker/tanker"));
  const auto sea = waves::sea_state_from_parameters(0.3, 14.0, 5.0, 189.0, "cos2s:20:9");
  ResponseOptions o;
  o.low_frequency = false;
  BerthCondition c;
  c.loading_pct = 50;
  const ResponseResult r = analyse(design, c, db, sea, o);
  REQUIRE(r.equilibrium.lines.size() == 16);
  // Independent of the solver's quantity rows: the motion cross-spectral matrix from the motion
  // transfer functions of a separate run, contracted with each line's Jacobian.
  const TransferTable t = compute_transfer(db, r.system, r.omega_rad_s, Eigen::MatrixXd::Zero(0, 6));
  std::vector<Eigen::Matrix<Complex, 6, 6>> sxx(r.omega_rad_s.size(), Mat6c::Zero());
  for (const auto& comp : sea.components) {
    const FrequencyBracket hb = t.heading_bracket(comp.heading_rad);
    for (Eigen::Index f = 0; f < r.omega_rad_s.size(); ++f) {
      const Vec6c xi = (1 - hb.weight_upper) * t.motion[f * t.heading_count() + hb.lower] +
                       hb.weight_upper * t.motion[f * t.heading_count() + hb.upper];
      sxx[f] += comp.spectrum->density_m2s_rad(r.omega_rad_s[f]) * xi * xi.adjoint();
    }
  }
  int checked = 0;
  for (const auto& q : r.quantities) {
    if (q.quantity.kind != QuantityKind::line) continue;
    const Vec6 j = r.equilibrium.lines[q.quantity.index].tension_jacobian;
    double m0 = 0;
    for (Eigen::Index f = 0; f + 1 < r.omega_rad_s.size(); ++f) {
      const double a = (j.cast<Complex>().transpose() * sxx[f] * j.cast<Complex>())(0, 0).real();
      const double b = (j.cast<Complex>().transpose() * sxx[f + 1] * j.cast<Complex>())(0, 0).real();
      m0 += 0.5 * (a + b) * (r.omega_rad_s[f + 1] - r.omega_rad_s[f]);
    }
    CHECK(q.wave_frequency.std == Approx(std::sqrt(m0)).epsilon(kQuadraticFormRelTol));
    ++checked;
  }
  CHECK(checked == 16);
  // The mass, draft and depth mismatch is reported.
  bool mass_warning = false;
  for (const auto& w : messages(r.warnings)) mass_warning |= w.find("database displacement") != std::string::npos;
  CHECK(mass_warning);
}

TEST_CASE("10-minute maxima of a synthesised record match eq. 6.3", "[response][montecarlo]") {
  // Response spectrum of an SDOF (narrow) under a JONSWAP; random-phase synthesis; 10-min maxima as
  // deviations from the interval mean (eq. 6.1), compared with the solver's statistics.
  // Resonance at 0.5 rad/s (12.6 s), swell Tp 12 s: periods long against the 0.5 s sampling of
  // eq. 6.1 (TERMSIM's), so the sampled maxima are not biased low. Heavily damped (zeta 0.3) so
  // the response is not so narrow that successive amplitudes are correlated: eq. 6.3 assumes N
  // independent Rayleigh amplitudes. (With zeta 0.05 the same synthesis gives 10-min maxima ~10 %
  // below eq. 6.3: amplitude clustering of a very narrow process; see docs/response.md.)
  const double m = 2.0e6, k = 0.5e6, c = 6.0e5, f0 = 1.0e5;
  const auto omega = linspace(0.05, 3.0, 100);
  const HydroDatabase db = synthetic_database(omega, {0.0, kPi}, 2, f0);
  const MotionSystem s = sdof_system(m, k, c);
  waves::WaveSystem sys;
  sys.spectrum = waves::make_jonswap({1.0, 12.0, 1.0});
  sys.direction_rad = kPi;
  const auto sea = waves::make_sea_state({sys});
  // Uniform grid: dw = 0.0027 rad/s, record period 2 pi/dw = 2300 s > one interval.
  const Eigen::VectorXd w = Eigen::VectorXd::LinSpaced(500, 0.2, 1.55);
  const TransferTable t = compute_transfer(db, s, w, Eigen::MatrixXd::Identity(6, 6));
  SpectrumWorkspace ws;
  response_spectra(t, sea, ws);
  const QuantityStatistics st = quantity_statistics(row_moments(w, ws.spectra, 2), 0.0);

  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> phase(0, 2 * kPi);
  const double dw = w[1] - w[0], dt = 0.5;
  const int per_interval = 1200, intervals = 144;  // 24 h
  std::vector<double> amp(w.size()), ph(w.size());
  for (Eigen::Index i = 0; i < w.size(); ++i) amp[i] = std::sqrt(2 * ws.spectra(2, i) * dw);
  std::vector<double> maxima;
  std::vector<double> x(per_interval);
  for (int iv = 0; iv < intervals; ++iv) {
    // Fresh random phases per interval: independent 10-min records (the uniform grid repeats
    // after 2 pi/dw, longer than one interval).
    for (auto& p : ph) p = phase(rng);
    double avg = 0;
    for (int j = 0; j < per_interval; ++j) {
      const double time = dt * j;
      double v = 0;
      for (Eigen::Index i = 0; i < w.size(); ++i) v += amp[i] * std::cos(w[i] * time + ph[i]);
      x[j] = v;
      avg += v / per_interval;
    }
    maxima.push_back(*std::max_element(x.begin(), x.end()) - avg);  // eq. 6.1
  }
  double mean = 0;
  for (double v : maxima) mean += v / maxima.size();
  double var = 0;
  for (double v : maxima) var += (v - mean) * (v - mean) / (maxima.size() - 1);
  const double se = std::sqrt(var / maxima.size());
  INFO("MC mean of 10-min maxima " << mean << " +- " << se << ", eq. 6.3 " << st.mean_max_interval
                                   << "; MC std " << std::sqrt(var) << " eq. 6.3 " << st.std_max_interval);
  CHECK(std::abs(mean - st.mean_max_interval) < kMonteCarloMeanStandardErrors * se + kMaximaIndependenceBiasRel * st.mean_max_interval);
  CHECK(std::sqrt(var) == Approx(st.std_max_interval).epsilon(kMonteCarloStdRel));
}

TEST_CASE("bad input gives clear errors", "[response][errors]") {
  const auto omega = linspace(0.3, 3.0, 40);
  const MotionSystem s = sdof_system(2e6, 8e6, 2e5);
  const HydroDatabase db = synthetic_database(omega, {0.0, kPi}, 2, 1e5);

  SECTION("frequency outside the database") {
    Eigen::VectorXd w(2);
    w << 0.5, 4.0;
    REQUIRE_THROWS_WITH(compute_transfer(db, s, w, Eigen::MatrixXd::Zero(0, 6)),
                        Catch::Contains("4 rad/s") && Catch::Contains("outside the database range"));
  }
  SECTION("missing headings of an asymmetric hull") {
    const HydroDatabase one = synthetic_database(omega, {kPi}, 2, 1e5, false);
    Eigen::VectorXd w(1);
    w << 1.0;
    const TransferTable t = compute_transfer(one, s, w, Eigen::MatrixXd::Zero(0, 6));
    REQUIRE_THROWS_WITH(t.heading_bracket(units::to_rad(150.0)),
                        Catch::Contains("150 deg") && Catch::Contains("missing headings"));
  }
  SECTION("singular system at a frequency") {
    MotionSystem bad = s;
    bad.mass(3, 3) = 0;
    bad.hydrostatic_stiffness(3, 3) = 0;
    bad.linear_damping(3, 3) = 0;  // roll: no inertia, stiffness or damping
    Eigen::VectorXd w(1);
    w << 1.25;
    REQUIRE_THROWS_WITH(compute_transfer(db, bad, w, Eigen::MatrixXd::Zero(0, 6)),
                        Catch::Contains("singular at 1.25 rad/s"));
  }
  SECTION("spectrum with no energy in the database range") {
    Design design = load_design(test::source_path("designs/withnell-bay/design.json"));
    set_lengths_from_pretension(design);
    const auto sea = waves::sea_state_from_parameters(0.3, 60.0, 3.3, 180.0, "none");  // 60 s waves
    HydroDatabase dbc = db;
    dbc.mass_matrix = Mat6::Identity() * 1e8;
    REQUIRE_THROWS_WITH(analyse(design, BerthCondition{}, dbc, sea), Catch::Contains("energy") || Catch::Contains("range"));
  }
}

TEST_CASE("grids ending on the database's end points are accepted for any period set (issue 15)", "[response][grid]") {
  // Issue 15: periods 3.2-60 s gave "frequency 1.9635 rad/s is outside 0.10472..1.9635": the grid
  // computed to end at omega_max overshot it by an ulp. Random period sets (end points random in
  // [2, 8] s and [25, 200] s, 5-40 periods), seas with energy across the range, grid clipped to the
  // database: the transfer must be computed and stay inside the table.
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> t_short(2.0, 8.0), t_long(25.0, 200.0), unit(0.0, 1.0);
  std::uniform_int_distribution<int> count(5, 40);
  int overshooting_grids = 0;
  const MotionSystem s = sdof_system(2.0e6, 8.0e6, 2.0e5);
  for (int trial = 0; trial < 400; ++trial) {
    const double ta = t_short(rng), tb = t_long(rng);
    const int n = count(rng);
    std::vector<double> periods = {ta, tb};
    for (int i = 0; i < n - 2; ++i) periods.push_back(ta + (tb - ta) * unit(rng));
    std::vector<double> omega;
    for (double t : periods) omega.push_back(2 * kPi / t);
    std::sort(omega.begin(), omega.end());
    omega.erase(std::unique(omega.begin(), omega.end()), omega.end());
    const HydroDatabase db = synthetic_database(omega, {0.0, kPi}, 2, 1.0e5);
    waves::FrequencyGridOptions g;
    g.omega_min_rad_s = omega.front();
    g.omega_max_rad_s = omega.back();
    const auto sea = waves::sea_state_from_parameters(1.0, 2 * kPi / (0.5 * (omega.front() + omega.back())), 1.0, 180.0, "none");
    const Eigen::VectorXd raw = waves::integration_frequencies(sea, g);
    if (raw.maxCoeff() > omega.back() || raw.minCoeff() < omega.front()) ++overshooting_grids;
    const Eigen::VectorXd w = snap_to_range(raw, omega.front(), omega.back());
    REQUIRE(w.maxCoeff() <= omega.back());
    REQUIRE(w.minCoeff() >= omega.front());
    REQUIRE_NOTHROW(compute_transfer(db, s, raw, Eigen::MatrixXd::Zero(0, 6)));
  }
  INFO("grids overshooting the table by rounding: " << overshooting_grids << " of 400");
  // The grid's uniform part now ends exactly on its end point (waves/sea_state.cpp add_uniform):
  // no raw grid overshoots any more (before that fix, 4 of these 400 did); snap_to_range stays as
  // the guard and is exercised by the synthetic excursion below.
  CHECK(overshooting_grids == 0);
  // A real excursion is still an error.
  const HydroDatabase db = synthetic_database(linspace(0.2, 2.0, 10), {0.0, kPi}, 2, 1.0e5);
  Eigen::VectorXd w(2);
  w << 0.5, 2.0 * (1 + 1e-9);
  CHECK_THROWS_AS(compute_transfer(db, s, w, Eigen::MatrixXd::Zero(0, 6)), ModelError);
}

TEST_CASE("natural modes: labelled by energy, followed by shape through the fixed point", "[response][modes]") {
  // Decoupled modes with a frequency-dependent added mass a_i(w) = a0_i (1 + 0.5 w): each period
  // solves T = 2 pi sqrt((m_i + a_i(2 pi / T)) / k_i) (the fixed point), labels exact.
  const auto omega = linspace(0.05, 3.0, 120);
  HydroDatabase db = synthetic_database(omega, {0.0, kPi}, 2, 0.0);
  const Vec6 m = (Vec6() << 1e8, 1.2e8, 1.1e8, 3e10, 4e12, 4.5e12).finished();
  const Vec6 a0 = (Vec6() << 1e7, 6e7, 9e7, 5e9, 3e12, 2e12).finished();
  const Vec6 k = (Vec6() << 4e6, 2e7, 2.5e7, 6e9, 3.2e12, 1.1e11).finished();
  for (std::size_t f = 0; f < omega.size(); ++f) db.added_mass[f] = Mat6((a0 * (1 + 0.5 * omega[f])).asDiagonal());
  MotionSystem s;
  s.mass = Mat6(m.asDiagonal());
  s.hydrostatic_stiffness = Mat6(k.asDiagonal());
  const NaturalModes nm = natural_modes(db, s);
  for (int i = 0; i < 6; ++i) {
    const double t = nm.period_s[i], w = 2 * kPi / t;
    INFO("mode " << i << " T " << t);
    CHECK(t == Approx(2 * kPi * std::sqrt((m[i] + a0[i] * (1 + 0.5 * w)) / k[i])).epsilon(kFixedPointPeriodRelTol));
    CHECK(nm.energy_fraction(i, i) == Approx(1.0).epsilon(kRoundOffRelTol));
    CHECK(nm.shape(i, i) == 1.0);
  }
  SECTION("coupled sway-roll-yaw: labels follow the dominant energy, fractions sum to 1") {
    s.hydrostatic_stiffness(1, 3) = s.hydrostatic_stiffness(3, 1) = 0.6 * std::sqrt(k[1] * k[3]);
    s.hydrostatic_stiffness(1, 5) = s.hydrostatic_stiffness(5, 1) = 0.3 * std::sqrt(k[1] * k[5]);
    const NaturalModes c = natural_modes(db, s);
    for (int i = 0; i < 6; ++i) {
      CHECK(c.energy_fraction.col(i).sum() == Approx(1.0).epsilon(kRoundOffRelTol));
      Eigen::Index dom = 0;
      c.energy_fraction.col(i).maxCoeff(&dom);
      CHECK(c.shape(dom, i) == 1.0);
      // Each labelled period is a fixed point of its own eigen-problem at A(2 pi / T).
      Mat6 a, b;
      radiation_at_cog(db, s.transport, 2 * kPi / c.period_s[i], a, b);
      const Eigen::GeneralizedEigenSolver<Mat6> ges(s.stiffness(), s.mass + a);
      double nearest = 1e300;
      for (int j = 0; j < 6; ++j)
        nearest = std::min(nearest, std::abs(2 * kPi / std::sqrt(ges.eigenvalues()[j].real()) - c.period_s[i]));
      CHECK(nearest < kCoupledFixedPointRel * c.period_s[i]);
    }
  }
}

TEST_CASE("high-frequency tail: short waves left out when the ship provably does not respond", "[response][tail]") {
  // Issue 15: a Tp 6 s wind sea needs periods below the database's shortest. The tail above the
  // database is taken as giving no response, with its energy fraction and an upper bound of the
  // omitted variance (transfer functions held at the highest frequency) stated; refused only when
  // the bound exceeds the tolerance (default: the omitted part could match the computed one).
  Design design = load_design(test::source_path("designs/withnell-bay/design.json"));
  set_lengths_from_pretension(design);
  HydroDatabase db = wamit::read_database(test::source_path("hydro/nw-laden-t10.95-h16.5"));
  BerthCondition c;
  c.loading_pct = 100;
  ResponseOptions o;
  o.low_frequency = false;
  const auto sea = waves::sea_state_from_parameters(1.0, 6.0, 3.3, 90.0, "none");
  const ResponseResult r = analyse(design, c, db, sea, o);
  INFO("inside " << r.energy_fraction_in_range << ", above " << r.energy_fraction_above_range);
  CHECK(r.energy_fraction_in_range < 0.95);  // the old rule refused this sea
  CHECK(r.energy_fraction_above_range > 0.05);
  CHECK(r.high_frequency_tail_bound > 0);
  CHECK(r.high_frequency_tail_bound < o.high_frequency_tail_tolerance);
  bool stated = false;
  for (const auto& w : r.warnings) stated |= w.message.find("high-frequency tail left out") != std::string::npos;
  CHECK(stated);
  SECTION("the bound holds against the database's own 5-6 s band") {
    // Independent check: drop the 5 s row, so the database ends at 6 s. Its tail bound (RAOs held
    // at 6 s) must cover what the full database computes in the 5-6 s band for every quantity.
    HydroDatabase cut = db;
    const std::size_t nf = cut.omega_rad_s.size(), nh = cut.heading_count();
    REQUIRE(2 * kPi / cut.omega_rad_s.back() == Approx(5.0));
    cut.omega_rad_s.pop_back();
    cut.added_mass.pop_back();
    cut.radiation_damping.pop_back();
    for (ModeTable* t : {&cut.excitation, &cut.excitation_haskind, &cut.mean_drift_momentum})
      if (t->values.size() == nf * nh) t->values.resize((nf - 1) * nh);
    // Tp 8 s: the 6 s database answers it too (with a Tp 6 s sea its bound reaches ~100 %).
    const auto sea8 = waves::sea_state_from_parameters(1.0, 8.0, 3.3, 90.0, "none");
    const ResponseResult r = analyse(design, c, db, sea8, o);
    const ResponseResult rc = analyse(design, c, cut, sea8, o);
    INFO("bound from 6 s: " << rc.high_frequency_tail_bound);
    REQUIRE(rc.high_frequency_tail_bound > 0);
    CHECK(rc.high_frequency_tail_bound < o.high_frequency_tail_tolerance);
    double worst = 0;
    for (std::size_t q = 0; q < r.quantities.size(); ++q) {
      const double full = std::pow(r.quantities[q].wave_frequency.std, 2), part = std::pow(rc.quantities[q].wave_frequency.std, 2);
      if (part > 0) worst = std::max(worst, (full - part) / part);
    }
    INFO("largest 5-6 s band share of the 6 s database's variance: " << worst);
    CHECK(worst <= rc.high_frequency_tail_bound);
  }
  SECTION("option: require the database to cover the sea (the old rule)") {
    ResponseOptions strict = o;
    strict.high_frequency_tail_without_response = false;
    CHECK_THROWS_WITH(analyse(design, c, db, sea, strict), Catch::Contains("95"));
  }
  SECTION("refused when the response there cannot be neglected (tolerance below the bound)") {
    ResponseOptions tight = o;
    tight.high_frequency_tail_tolerance = 0.5 * r.high_frequency_tail_bound;
    CHECK_THROWS_WITH(analyse(design, c, db, sea, tight), Catch::Contains("cannot be neglected"));
  }
}
