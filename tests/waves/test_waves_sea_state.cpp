// Sea states: components and weights, JSON files with precise errors, CLI parameters, energy
// checks and integration frequencies (against a finely integrated lightly damped resonance).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "moorspec/waves/sea_state.hpp"

using namespace moorspec;
using namespace moorspec::waves;

namespace {
constexpr double pi = units::pi;

// Measured values below: build/test_waves_sea_state -s on 2026-12-25.
// Sums of weights and densities over components: a few roundings (measured 1.1e-16 and 0).
constexpr double kWeightSumRoundOffRel = 1e-15;
constexpr double kDensitySumRoundOffRel = 1e-14;
// Hs, Tz and energy fractions through the adaptive spectral moments (1e-12 requested,
// spectrum.cpp): measured 3.6e-16. The fractions over [0, 100] rad/s also miss the omega^-5 tail
// above 100 rad/s, 5 A wp^4 / (4 w^4) = 3.3e-10 of m0 (A the JONSWAP normalisation, Tp 14 s;
// measured 3.3e-10). The same origin held at two bounds; no derivation of either.
constexpr double kSpectralMomentLooseRel = 1e-8;
constexpr double kSpectralMomentRel = 1e-9;
// A piecewise-linear table integrated panel by panel (GK15 exact): round-off (measured 5.8e-16).
constexpr double kPiecewiseLinearRoundOffRel = 1e-12;
// The refined grid's trapezoid against the 4e5-interval Simpson of a lightly damped resonance
// (measured 0.044 %, printed by the test). No derivation of 1 %.
constexpr double kRefinedGridRel = 0.01;
// The uniform grid of the same size must be worse by this factor (measured 290: 13 % off).
constexpr double kUniformGridWorseFactor = 3.0;

DirectionalSeaState from_text(const std::string& text) {
  const auto doc = parse_json_text(text, "sea.json");
  return read_sea_state(JsonView(doc, "sea.json"));
}

// The error message of reading `text`, or "" if it reads.
std::string error_of(const std::string& text) {
  try {
    from_text(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kTwoSystems = R"({
  "name": "July 21 run 8",
  "components": [
    {"label": "sea", "spectrum": "jonswap", "hs_m": 1.1, "tp_s": 6.3, "gamma": 3.3,
     "direction_deg": 195, "spreading": {"type": "cos2s", "s": 10, "headings": 9}},
    {"label": "swell", "hs_m": 0.24, "tp_s": 15.7, "gamma": 5, "direction_deg": 198,
     "spreading": {"type": "two-direction", "delta_deg": 11}, "shoaling_factor": 0.9}
  ]
})";
}  // namespace

TEST_CASE("two-system sea state: components, weights and energy", "[sea_state]") {
  const auto sea = from_text(kTwoSystems);
  CHECK(sea.name == "July 21 run 8");
  REQUIRE(sea.systems.size() == 2);
  REQUIRE(sea.components.size() == 9 + 2);
  double sea_weights = 0;
  for (int i = 0; i < 9; ++i) sea_weights += sea.components[i].weight;
  CHECK(sea_weights == Approx(1.0).epsilon(kWeightSumRoundOffRel));
  // Swell: two directions 187 and 209 deg, each half of the shoaled energy (K_s^2 = 0.81).
  CHECK(units::to_deg(sea.components[9].heading_rad) == Approx(187.0));
  CHECK(units::to_deg(sea.components[10].heading_rad) == Approx(209.0));
  CHECK(sea.components[9].weight == Approx(0.5 * 0.81));
  // Total Hs = sqrt(Hs_sea^2 + (K_s Hs_swell)^2).
  CHECK(sea.significant_wave_height_m() == Approx(std::sqrt(1.1 * 1.1 + 0.81 * 0.24 * 0.24)).epsilon(kSpectralMomentLooseRel));
  // The densities sampled on a grid match the component spectra.
  Eigen::VectorXd w = Eigen::VectorXd::LinSpaced(50, 0.2, 2.0);
  const Eigen::MatrixXd d = sea.sample_densities(w);
  REQUIRE(d.rows() == 50);
  REQUIRE(d.cols() == 11);
  CHECK(d.row(10).sum() == Approx(sea.density_m2s_rad(w[10])).epsilon(kDensitySumRoundOffRel));
  // JSON summary for --json outputs.
  const nlohmann::json j = sea_state_summary_json(sea);
  CHECK(j.at("components").size() == 11);
  CHECK(j.at("systems").at(1).at("hs_m").get<double>() == Approx(0.9 * 0.24).epsilon(kSpectralMomentLooseRel));
  CHECK(j.at("components").at(9).at("heading_deg").get<double>() == Approx(187.0));
  CHECK(j.at("components").at(9).at("hs_m").get<double>() == Approx(0.9 * 0.24 / std::sqrt(2.0)).epsilon(kSpectralMomentLooseRel));
}

TEST_CASE("single-system files, tabulated spectra and period alternatives", "[sea_state]") {
  const auto a = from_text(R"({"hs_m": 0.31, "tz_s": 10.0, "gamma": 3.3, "direction_deg": 192})");
  REQUIRE(a.components.size() == 1);
  CHECK(spectral_periods(*a.components[0].spectrum).tz_s == Approx(10.0).epsilon(kSpectralMomentLooseRel));
  const auto pm = from_text(R"({"spectrum": "pierson-moskowitz", "hs_m": 2, "tp_s": 9, "direction_deg": 180})");
  CHECK(pm.significant_wave_height_m() == Approx(2.0).epsilon(kSpectralMomentRel));
  const auto tab = from_text(R"({"spectrum": "tabulated", "direction_deg": 183,
      "frequencies_hz": [0.05, 0.06, 0.07, 0.08], "density_m2_per_hz": [0.0, 0.4, 0.2, 0.0]})");
  // Trapezoid in Hz: 0.01 * (0.2 + 0.3 + 0.1) = 0.006 m^2.
  CHECK(spectral_moment(*tab.components[0].spectrum, 0) == Approx(0.006).epsilon(kPiecewiseLinearRoundOffRel));
}

TEST_CASE("sea-state files: every error names the JSON path and the rule", "[sea_state][errors]") {
  CHECK_THAT(error_of(R"({"hs_m": 1, "tp_s": 8, "direction_deg": 180, "hs": 2})"),
             Catch::Contains("/hs") && Catch::Contains("unknown key"));
  CHECK_THAT(error_of(R"({"hs_m": -1, "tp_s": 8, "direction_deg": 180})"),
             Catch::Contains("/hs_m") && Catch::Contains("[m]"));
  CHECK_THAT(error_of(R"({"hs_m": 1, "tp_s": 8})"), Catch::Contains("direction_deg"));
  CHECK_THAT(error_of(R"({"hs_m": 1, "tp_s": 8, "tz_s": 6, "direction_deg": 180})"),
             Catch::Contains("exactly one of tp_s, tz_s, tm01_s"));
  CHECK_THAT(error_of(R"({"hs_m": 1, "tp_s": 8, "gamma": 0.5, "direction_deg": 180})"),
             Catch::Contains("/gamma") && Catch::Contains("[1, 20]"));
  CHECK_THAT(error_of(R"({"components": [{"hs_m": 1, "tp_s": 8, "direction_deg": 180,
             "spreading": {"type": "cos2s", "s": 20, "headings": 7.5}}]})"),
             Catch::Contains("/components/0/spreading/headings"));
  CHECK_THAT(error_of(R"({"components": [{"hs_m": 1, "tp_s": 8, "direction_deg": 180,
             "spreading": {"type": "cos3s"}}]})"),
             Catch::Contains("/components/0/spreading/type") && Catch::Contains("cos2s"));
  CHECK_THAT(error_of(R"({"components": [{"hs_m": 1, "tp_s": 8, "direction_deg": 180,
             "spreading": {"type": "two-direction", "delta_deg": 11, "s": 3}}]})"),
             Catch::Contains("/components/0/spreading/s"));
  CHECK_THAT(error_of(R"({"spectrum": "tabulated", "direction_deg": 183,
      "frequencies_hz": [0.05, 0.06], "density_m2_per_hz": [0, 0]})"),
             Catch::Contains("/density_m2_per_hz") && Catch::Contains("no wave energy"));
  CHECK_THAT(error_of(R"({"spectrum": "tabulated", "direction_deg": 183,
      "frequencies_hz": [0.05, 0.06], "density_m2_s_per_rad": [1, 2]})"),
             Catch::Contains("density_m2_per_hz"));
  CHECK_THAT(error_of(R"({"spectrum": "tabulated", "direction_deg": 183,
      "frequencies_hz": [0.05, 0.07, 0.06], "density_m2_per_hz": [1, 2, 1]})"),
             Catch::Contains("/frequencies_hz/2") && Catch::Contains("increasing"));
  CHECK_THAT(error_of(R"({"components": []})"), Catch::Contains("/components"));
  CHECK_THAT(error_of(R"({"components": [{"hs_m": 1, "tp_s": 8, "direction_deg": 180, "name": "x"}]})"),
             Catch::Contains("/components/0/name"));
  CHECK_THAT(error_of(R"({"spectrum": "bretschneider", "hs_m": 1, "tp_s": 8, "direction_deg": 180})"),
             Catch::Contains("/spectrum"));
}

TEST_CASE("sea-state file errors name the file", "[sea_state][errors]") {
  const auto path = std::filesystem::temp_directory_path() / "moorspec_test_sea_state.json";
  {
    std::ofstream out(path);
    out << "{\"hs_m\": 1, \"tp_s\": 8,\n \"direction_deg\": 180, }";
  }
  CHECK_THROWS_WITH(read_sea_state_file(path.string()),
                    Catch::Contains(path.string()) && Catch::Contains("line 2"));
  {
    std::ofstream out(path);
    out << kTwoSystems;
  }
  CHECK(read_sea_state_file(path.string()).components.size() == 11);
  std::filesystem::remove(path);
  CHECK_THROWS_WITH(read_sea_state_file("/nonexistent/sea.json"), Catch::Contains("cannot open"));
}

TEST_CASE("CLI parameters build a single-system sea state", "[sea_state][cli]") {
  const auto sea = sea_state_from_parameters(0.3, 14.0, 3.3, 189.0, "cos2s:20:15");
  CHECK(sea.components.size() == 15);
  CHECK(sea.significant_wave_height_m() == Approx(0.3).epsilon(kSpectralMomentRel));
  const auto pm = sea_state_from_parameters(1.0, 8.0, 1.0, 180.0, "none");
  CHECK(pm.systems[0].spectrum->describe().find("Pierson-Moskowitz") != std::string::npos);
  const auto two = sea_state_from_parameters(0.26, 14.0, 3.3, 189.0, "two-direction:6", 0.9);
  REQUIRE(two.components.size() == 2);
  CHECK(two.significant_wave_height_m() == Approx(0.9 * 0.26).epsilon(kSpectralMomentRel));
  CHECK_THROWS_WITH(sea_state_from_parameters(-1, 14, 3.3, 189, "none"), Catch::Contains("--hs"));
  CHECK_THROWS_WITH(sea_state_from_parameters(1, 0.1, 3.3, 189, "none"), Catch::Contains("--tp"));
  CHECK_THROWS_WITH(sea_state_from_parameters(1, 8, 0.5, 189, "none"), Catch::Contains("--gamma"));
  CHECK_THROWS_WITH(sea_state_from_parameters(1, 8, 3.3, 189, "cos2s"), Catch::Contains("--spreading"));
  CHECK_THROWS_WITH(sea_state_from_parameters(1, 8, 3.3, 189, "cos2s:abc"), Catch::Contains("--spreading"));
  CHECK_THROWS_WITH(sea_state_from_parameters(1, 8, 3.3, 189, "cos2s:20:0"), Catch::Contains("headings"));
  CHECK_THROWS_AS(sea_state_from_parameters(1, 8, 3.3, 189, "two-direction:95"), InputError);
}

TEST_CASE("energy outside the database frequency range is a clear error", "[sea_state]") {
  const auto swell = sea_state_from_parameters(0.3, 14.0, 3.3, 189.0, "none");
  const double wp = 2 * pi / 14.0;
  CHECK(energy_fraction_in_range(swell, 0.0, 100.0) == Approx(1.0).epsilon(kSpectralMomentRel));
  CHECK(energy_fraction_in_range(swell, 0.0, wp) + energy_fraction_in_range(swell, wp, 100.0) ==
        Approx(1.0).epsilon(kSpectralMomentRel));
  REQUIRE_NOTHROW(require_energy_in_range(swell, 0.2, 3.0));
  // A database starting at 0.6 rad/s (T < 10.5 s) misses the swell.
  CHECK_THROWS_WITH(require_energy_in_range(swell, 0.6, 3.0), Catch::Contains("% of the wave energy"));
}

TEST_CASE("integration frequencies resolve a lightly damped resonance", "[sea_state][grid]") {
  // Response of a one-degree-of-freedom oscillator, |H|^2 = 1 / ((1 - r^2)^2 + (2 zeta r)^2), to a
  // swell with the resonance on the spectral flank. Reference: adaptive integration of S |H|^2
  // (Simpson, 4e5 intervals, resolves the 2 zeta wn = 0.008 rad/s peak with ~700 points).
  const auto sea = sea_state_from_parameters(0.3, 14.0, 3.3, 189.0, "none");
  const double wn = 0.40, zeta = 0.01;
  auto response = [&](double w) {
    const double r = w / wn;
    return sea.density_m2s_rad(w) / ((1 - r * r) * (1 - r * r) + 4 * zeta * zeta * r * r);
  };
  const double a = 0.1, b = 3.0;
  double reference = 0;
  {
    const int n = 400000;
    const double h = (b - a) / n;
    reference = response(a) + response(b);
    for (int i = 1; i < n; ++i) reference += (i % 2 ? 4.0 : 2.0) * response(a + i * h);
    reference *= h / 3;
  }
  auto trapezoid = [&](const Eigen::VectorXd& w) {
    double m0 = 0;
    for (Eigen::Index i = 1; i < w.size(); ++i) m0 += 0.5 * (response(w[i]) + response(w[i - 1])) * (w[i] - w[i - 1]);
    return m0;
  };
  FrequencyGridOptions options;
  options.omega_min_rad_s = a;
  options.omega_max_rad_s = b;
  options.resonance_frequencies_rad_s = {wn};
  options.resonance_damping_ratios = {zeta};
  const Eigen::VectorXd grid = integration_frequencies(sea, options);
  for (Eigen::Index i = 1; i < grid.size(); ++i) REQUIRE(grid[i] > grid[i - 1]);
  CHECK(grid[0] >= a);
  CHECK(grid[grid.size() - 1] <= b);
  const double refined = trapezoid(grid);
  const double uniform = trapezoid(Eigen::VectorXd::LinSpaced(grid.size(), a, b));
  std::printf("  %ld frequencies: refined grid error %.3f %%, uniform grid of the same size %.1f %%\n",
              static_cast<long>(grid.size()), 100 * (refined / reference - 1), 100 * (uniform / reference - 1));
  CHECK(refined == Approx(reference).epsilon(kRefinedGridRel));
  CHECK(std::abs(uniform / reference - 1) > kUniformGridWorseFactor * std::abs(refined / reference - 1));
  // Invalid ranges and options are errors.
  options.omega_max_rad_s = a;
  CHECK_THROWS_AS(integration_frequencies(sea, options), ModelError);
}
