// Slow drift (Newman's approximation) and the maxima table; the response CLI end to end.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "moorspec/response/response.hpp"
#include "moorspec/hydro/wamit.hpp"
#include "run_cli.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::response;

namespace {
constexpr double kPi = units::pi;

// Tolerances, each with where it comes from (measured: build/test_response_drift -s, 2026-12-25).
/// The solver's mean drift against the 150-component record's deterministic part sum a_i^2 D_i: a
/// 150-interval midpoint rule of 2 int S D dw against the solver's quadrature (measured 1.9e-4);
/// 5e-3 not derived.
constexpr double kRecordMeanDriftDiscretisationRel = 5e-3;
/// The force variance against the 3000-sample ensemble: 3.5 standard errors (two-sided 5e-4
/// under a normal estimate); measured 0.66 standard errors.
constexpr double kRecordVarianceStandardErrors = 3.5;
/// The solver's mean drift against a 20 000-point midpoint rule of 2 int S D dw: the solver's
/// frequency quadrature (measured 2.6e-4); 2e-3 not derived.
constexpr double kMeanDriftQuadratureRel = 2e-3;
/// Heading-independent D or T: the pair sum is (sum_k p_k)^2 = 1 exactly, so any spreading gives
/// the long-crested variance up to round-off of the weight sums (measured 7.8e-16 at most).
constexpr double kPairSumRoundOffRel = 1e-9;
/// Heading-dependent D, cos-2s s = 10 with N directions against N = 121: stated discretisation
/// tolerances per N (measured 0.54 % at 15, 0.10 % at 31, 0.020 % at 61, worst of surge and sway).
constexpr double kSpreadingN15ConvergenceRel = 1e-2;
constexpr double kSpreadingN31ConvergenceRel = 2e-3;
constexpr double kSpreadingN61ConvergenceRel = 5e-4;
/// The N-error must fall at least this much per doubling (1/N^2 would give 4; measured 5.4 from 15
/// to 31).
constexpr double kSpreadingErrorFallPerDoubling = 3.0;
/// maxima_moments interpolates a table of the exact eq. 6.3 integrals linearly in ln N (step
/// 0.02): interpolation error, stated < 1e-5 in response.cpp; measured mean 2.3e-6, std 4.7e-5
/// (the std, a difference of moments, loses digits to cancellation).
constexpr double kMaximaTableMeanRel = 1e-5;
constexpr double kMaximaTableStdRel = 1e-4;
/// "Changes the answer": the line std with another water level and loading must differ by more
/// than this (measured: 24 % apart); a threshold well above the CLI's printed digits, not derived.
constexpr double kAnswerChangedRel = 1e-3;

HydroDatabase drift_database(double d0) {
  // D_surge(w) = d0 w^2 (a smooth rising drift coefficient), heading-independent.
  HydroDatabase db;
  db.source = "synthetic drift";
  for (int i = 0; i < 80; ++i) db.omega_rad_s.push_back(0.1 + 0.03 * i);
  db.heading_rad = {0.0, kPi};
  db.port_starboard_symmetric = true;
  const std::size_t n = db.omega_rad_s.size() * 2;
  db.added_mass.assign(db.omega_rad_s.size(), Mat6::Zero());
  db.radiation_damping.assign(db.omega_rad_s.size(), Mat6::Zero());
  db.excitation.values.assign(n, Vec6c::Zero());
  db.mean_drift_pressure.values.assign(n, Vec6c::Zero());
  db.mean_drift_pressure.mode_present.fill(true);
  for (std::size_t f = 0; f < db.omega_rad_s.size(); ++f)
    for (std::size_t h = 0; h < 2; ++h) db.mean_drift_pressure.values[f * 2 + h][0] = d0 * std::pow(db.omega_rad_s[f], 2);
  return db;
}
}  // namespace

TEST_CASE("Newman slow-drift spectrum: mean and variance against a synthesised force record", "[response][drift]") {
  const double d0 = 1.0e5;  // N/m^2 per (rad/s)^2
  const HydroDatabase db = drift_database(d0);
  waves::WaveSystem sys;
  // Band-limited (tabulated, zero outside 0.4..1.2 rad/s) so the record below covers all the energy.
  sys.spectrum = std::make_shared<waves::TabulatedSpectrum>(std::vector<double>{0.4, 0.6, 0.8, 1.2},
                                                            std::vector<double>{0.0, 0.3, 0.1, 0.0},
                                                            waves::FrequencyUnit::rad_per_s, "band");
  sys.direction_rad = kPi;
  const auto sea = waves::make_sea_state({sys});
  const Vec3 r = Vec3::Zero();
  const Vec6 mean = mean_drift_force(db, r, sea);
  const DriftForceSpectrum sf = drift_force_spectrum(db, r, sea);
  double var = 0;
  for (std::size_t j = 0; j + 1 < sf.s.size(); ++j) var += 0.5 * (sf.s[j](0, 0) + sf.s[j + 1](0, 0)) * sf.mu_step_rad_s;

  // Time-domain reference: components a_i cos(w_i t + phi_i); Newman force
  // F(t) = [sum_i a_i sqrt(D_i) cos(w_i t + phi_i)]^2 + [same with sin]^2 low-pass... written
  // exactly as the double sum sum_ij a_i a_j D((w_i + w_j)/2) cos((w_i - w_j) t + phi_i - phi_j).
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 2 * kPi);
  const int nw = 150;
  const double w0 = 0.4, w1 = 1.2, dw = (w1 - w0) / nw;
  std::vector<double> a(nw), w(nw);
  for (int i = 0; i < nw; ++i) {
    w[i] = w0 + (i + 0.5) * dw;
    a[i] = std::sqrt(2 * sea.density_m2s_rad(w[i]) * dw);
  }
  // Ensemble over phases at t = 0 (stationary: any t): mean and variance of F.
  double sum = 0, sum2 = 0, sum4 = 0;
  double deterministic_mean = 0;  // the i = j terms: sum a_i^2 D_i = 2 sum S D dw
  for (int i = 0; i < nw; ++i) deterministic_mean += a[i] * a[i] * d0 * w[i] * w[i];
  const int samples = 3000;
  std::vector<double> ph(nw);
  for (int s = 0; s < samples; ++s) {
    for (auto& p : ph) p = u(rng);
    double f = 0;
    for (int i = 0; i < nw; ++i)
      for (int j = 0; j < nw; ++j)
        if (j != i) f += a[i] * a[j] * d0 * std::pow(0.5 * (w[i] + w[j]), 2) * std::cos(ph[i] - ph[j]);
    sum += f;
    sum2 += f * f;
    sum4 += f * f * f * f;
  }
  const double mc_mean = deterministic_mean, mc_var = sum2 / samples;  // fluctuating part has zero mean
  const double var_se = std::sqrt((sum4 / samples - mc_var * mc_var) / samples);
  INFO("mean drift " << mean[0] << " vs record " << mc_mean << "; variance " << var << " vs record " << mc_var);
  INFO("record variance standard error " << var_se << ", fluctuating-part mean " << sum / samples);
  CHECK(mean[0] == Approx(mc_mean).epsilon(kRecordMeanDriftDiscretisationRel));
  CHECK(std::abs(var - mc_var) < kRecordVarianceStandardErrors * var_se);  // the factor 8: a factor 2 error is ~ 10 standard errors
  // Exact mean: 2 int S D dw.
  double exact_mean = 0;
  for (int i = 0; i < 20000; ++i) {
    const double x = 0.05 + 3.0 * (i + 0.5) / 20000;
    exact_mean += 2 * sea.density_m2s_rad(x) * d0 * x * x * 3.0 / 20000;
  }
  CHECK(mean[0] == Approx(exact_mean).epsilon(kMeanDriftQuadratureRel));
}

namespace {

/// Drift database on 0..180 deg every 10 deg (symmetric hull): D_surge = d0 w^2 cos(beta) + d0 w^2 / 2
/// (heading dependent) or d0 w^2 (heading independent), D_sway = d0 w^2 sin(beta).
HydroDatabase heading_drift_database(double d0, bool heading_dependent) {
  HydroDatabase db = drift_database(d0);
  db.heading_rad.clear();
  for (int b = 0; b <= 18; ++b) db.heading_rad.push_back(units::to_rad(10.0 * b));
  const std::size_t nh = db.heading_rad.size(), n = db.omega_rad_s.size() * nh;
  db.excitation.values.assign(n, Vec6c::Zero());
  db.mean_drift_pressure.values.assign(n, Vec6c::Zero());
  for (std::size_t f = 0; f < db.omega_rad_s.size(); ++f)
    for (std::size_t h = 0; h < nh; ++h) {
      const double w2 = std::pow(db.omega_rad_s[f], 2), b = db.heading_rad[h];
      Vec6c& v = db.mean_drift_pressure.values[f * nh + h];
      v[0] = heading_dependent ? d0 * w2 * (0.5 + std::cos(b)) : d0 * w2;
      v[1] = heading_dependent ? d0 * w2 * std::sin(b) : 0.0;
    }
  return db;
}

/// Difference QTF on 0..350 deg every 10 deg, T_surge(w1, w2) = t0 w1 w2 (heading independent).
HydroDatabase heading_independent_qtf_database(double t0) {
  HydroDatabase db = drift_database(1.0);
  db.mean_drift_pressure = ModeTable{};
  QuadraticTransferFunction& q = db.qtf_difference;
  q.source = "synthetic QTF";
  for (int i = 0; i < 30; ++i) q.omega_rad_s.push_back(0.2 + 0.05 * i);
  for (int b = 0; b < 36; ++b) {
    q.heading_rad.push_back(units::to_rad(10.0 * b));
    q.heading_pairs.push_back({static_cast<std::size_t>(b), static_cast<std::size_t>(b)});
  }
  const std::size_t n = q.omega_rad_s.size();
  q.values.assign(q.heading_pairs.size() * n * n, Vec6c::Zero());
  q.stored.assign(q.values.size(), true);
  q.mode_present.fill(true);
  for (std::size_t p = 0; p < q.heading_pairs.size(); ++p)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) q.values[q.flat_index(p, i, j)][0] = t0 * q.omega_rad_s[i] * q.omega_rad_s[j];
  return db;
}

waves::DirectionalSeaState spread_sea(const std::string& spreading, double direction_deg = 162.0) {
  return waves::sea_state_from_parameters(1.0, 16.0, 3.3, direction_deg, spreading);
}

Eigen::Matrix3d force_variance(const DriftForceSpectrum& sf) {
  Eigen::Matrix3d v = Eigen::Matrix3d::Zero();
  for (std::size_t j = 0; j + 1 < sf.s.size(); ++j) v += 0.5 * (sf.s[j] + sf.s[j + 1]) * sf.mu_step_rad_s;
  return v;
}

}  // namespace

TEST_CASE("slow drift in a spread sea: pairs of directions, independent of the number of headings",
          "[response][drift][spreading]") {
  const Vec3 r(-3.0, 0.0, 2.0);
  SECTION("heading-independent D: every spread sea has the long-crested force spectrum (Newman)") {
    // With T independent of heading, the pair sum is (sum_k p_k)^2 = 1 times the long-crested
    // spectrum whatever the spreading and N: per-component sums gave sum_k p_k^2 (1/N-like).
    const HydroDatabase db = heading_drift_database(1.0e5, false);
    const double v1 = force_variance(drift_force_spectrum(db, r, spread_sea("none")))(0, 0);
    for (const char* sp : {"cos2s:10:15", "cos2s:10:61", "cosn:4:31", "wrapped-normal:25:9"}) {
      INFO(sp);
      CHECK(force_variance(drift_force_spectrum(db, r, spread_sea(sp)))(0, 0) == Approx(v1).epsilon(kPairSumRoundOffRel));
    }
    // Two-direction split (report §6.4.4): two independent wave trains, no cross terms, so the
    // variance is (1/2)^2 + (1/2)^2 = 1/2 of the long-crested one (TERMSIM's model, kept).
    CHECK(force_variance(drift_force_spectrum(db, r, spread_sea("two-direction:20")))(0, 0) ==
          Approx(0.5 * v1).epsilon(kPairSumRoundOffRel));
  }
  SECTION("heading-independent QTF: the full-QTF spectrum too") {
    const HydroDatabase db = heading_independent_qtf_database(2.0e5);
    DriftOptions o;
    o.slow_drift_method = SlowDriftMethod::full_qtf;
    const DriftForceSpectrum one = drift_force_spectrum(db, r, spread_sea("none", 150.0), o);
    REQUIRE(one.method == SlowDriftMethod::full_qtf);
    const double v1 = force_variance(one)(0, 0);
    REQUIRE(v1 > 0);
    for (const char* sp : {"cos2s:10:15", "cos2s:10:41"}) {
      INFO(sp);
      CHECK(force_variance(drift_force_spectrum(db, r, spread_sea(sp, 150.0), o))(0, 0) == Approx(v1).epsilon(kPairSumRoundOffRel));
    }
  }
  SECTION("heading-dependent D: converges in N (cos-2s s = 10, N = 15, 31, 61, 121)") {
    const HydroDatabase db = heading_drift_database(1.0e5, true);
    std::vector<Eigen::Matrix3d> v;
    for (int n : {15, 31, 61, 121}) v.push_back(force_variance(drift_force_spectrum(db, r, spread_sea("cos2s:10:" + std::to_string(n)))));
    for (int p = 0; p < 2; ++p) {
      INFO("mode " << p << ": N=15 " << v[0](p, p) << ", 31 " << v[1](p, p) << ", 61 " << v[2](p, p) << ", 121 " << v[3](p, p));
      // Stated tolerances against N = 121: 1 % at 15, 0.2 % at 31, 0.05 % at 61; and the error
      // falls at least ~1/N^2-like (factor 3 per doubling; measured 0.54 / 0.10 / 0.02 % in sway).
      CHECK(v[0](p, p) == Approx(v[3](p, p)).epsilon(kSpreadingN15ConvergenceRel));
      CHECK(v[1](p, p) == Approx(v[3](p, p)).epsilon(kSpreadingN31ConvergenceRel));
      CHECK(v[2](p, p) == Approx(v[3](p, p)).epsilon(kSpreadingN61ConvergenceRel));
      CHECK(std::abs(v[1](p, p) - v[3](p, p)) < std::abs(v[0](p, p) - v[3](p, p)) / kSpreadingErrorFallPerDoubling);
    }
    // Without pairs the variance would fall like sum_k p_k^2: check it is far from that scaling.
    const auto sea = spread_sea("cos2s:10:61");
    double p2 = 0;
    for (const auto& c : sea.components) p2 += c.weight * c.weight;
    const double v_long = force_variance(drift_force_spectrum(db, r, spread_sea("none")))(0, 0);
    CHECK(v[2](0, 0) > 3.0 * p2 * v_long);
  }
}

TEST_CASE("eq. 6.3 maxima table matches the exact integrals", "[response][statistics]") {
  for (double n : {2.5, 10.0, 47.0, 350.0, 1e4, 3e5}) {
    const statistics::RayleighMaximaDistribution d(1.7, n);
    double mean = 0, std = 0;
    maxima_moments(1.7, n, mean, std);
    CHECK(mean == Approx(d.mean_exact()).epsilon(kMaximaTableMeanRel));
    CHECK(std == Approx(d.std_exact()).epsilon(kMaximaTableStdRel));
  }
}

TEST_CASE("moorspec response CLI: Withnell design with the tanker database", "[response][cli]") {
  // The tanker database is of another ship (displacement 10.2 % off at 50 % loading): refused
  // unless forced (response/berth_case.hpp); this test exercises the CLI plumbing, so it forces.
  const std::string base = test::source_path("designs/withnell-bay/design.json") + " --hydro " +
                           test::shared_data("wamit/mss-tanker/tanker") + " --force-hydro";
  std::string out, err;
  const int rc = test::run_cli("response " + base + " --hs 0.3 --tp 14 --gamma 5 --direction 189 --spreading cos2s:20:9 --json",
                               &out, &err);
  INFO(err);
  REQUIRE(rc == 0);
  const auto j = nlohmann::json::parse(out);
  CHECK(j["lines"].size() == 16);
  CHECK(j["motions"]["yaw"]["unit"] == "deg");
  CHECK(j["motions"]["surge"]["std"].get<double>() > 0);
  for (const auto& l : j["lines"]) {
    CHECK(std::isfinite(l["max_3h_t"].get<double>()));
    CHECK(l["mean_max_10min_t"].get<double>() < l["max_3h_t"].get<double>());
    CHECK(l.contains("utilisation_pct_mbl"));
  }
  CHECK(!j.contains("spectra"));
  bool depth_warning = false;
  for (const auto& w : j["warnings"]) depth_warning |= w.get<std::string>().find("hydro database used") != std::string::npos;
  CHECK(depth_warning);

  SECTION("water level and loading change the answer") {
    std::string out2;
    REQUIRE(test::run_cli("response " + base + " --hs 0.3 --tp 14 --gamma 5 --direction 189 --loading 100 --water-level 2 --json",
                          &out2) == 0);
    const auto j2 = nlohmann::json::parse(out2);
    CHECK(j2["lines"][0]["std_kN"].get<double>() != Approx(j["lines"][0]["std_kN"].get<double>()).epsilon(kAnswerChangedRel));
  }
  SECTION("bad input exits 2 with one line") {
    CHECK(test::run_cli("response " + base + " --json", nullptr, &err) == 2);
    CHECK(err.find("--sea") != std::string::npos);
    CHECK(test::run_cli("response " + base + " --hs 0.3 --tp 0.8 --direction 180 --json", nullptr, &err) == 2);
    const std::string empty = "/tmp/moorspec_empty_hydro_dir";
    std::filesystem::create_directories(empty);
    CHECK(test::run_cli("response " + test::source_path("designs/withnell-bay/design.json") + " --hydro " + empty +
                            " --hs 0.3 --tp 14 --direction 180",
                        nullptr, &err) == 2);
    CHECK(err.find("no hydro databases") != std::string::npos);
  }
  SECTION("rao command") {
    std::string o;
    REQUIRE(test::run_cli("rao " + base + " --heading 180 --heading 200 --json", &o) == 0);
    const auto r = nlohmann::json::parse(o);
    CHECK(r["headings"].size() == 2);
    CHECK(r["headings"][0]["line 1"]["amplitude"].size() == r["omega_rad_s"].size());
  }
}
