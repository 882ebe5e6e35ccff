// Named points of the ship (ship.points) and the part of each wave system in the response
// (issue 15, "Outputs users expect"): rigid-body kinematics of a point against a finite difference
// of the rotated hull, a point at the CoG against surge/sway/heave, the points following the
// loading, point criteria at and beyond their limit, the horizontal resultant's bounds against
// random-phase records, and the wave systems' variances against the total.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "moorspec/core/json_input.hpp"
#include "moorspec/criteria/criteria.hpp"
#include "moorspec/response/berth_case.hpp"
#include "test_paths.hpp"

using namespace moorspec;

namespace {

// Tolerances, each with where it comes from (measured: build/test_points -s, 2026-12-25).
/// Point RAOs against a central difference (eps = 1e-6) of the rotated hull: the difference's
/// round-off ~1e-16 / 1e-6 of the lever arm plus O(eps^2) truncation (measured 3.6e-15 m/m of the
/// largest |H| 22.4 m/m, printed by the test's WARN); 1e-6 not derived.
constexpr double kPointFiniteDifferenceRel = 1e-6;
/// A point at the CoG has the surge/sway/heave transfer functions: the same rows, round-off only
/// (measured exactly 0).
constexpr double kCogPointRoundOffRel = 1e-9;
/// "Differs": the bow sways more than the CoG by more than this (measured: 4.2 times the CoG's sway
/// std); a threshold, not an error bound.
constexpr double kBowDiffersRel = 0.01;
/// Tp echoed as 2 pi / wp of the system's own JONSWAP: round-off (measured exactly 0).
constexpr double kPeakPeriodRoundOffRel = 1e-6;
/// Exact wave-frequency shares of the systems (system_contributions.cpp): they sum to the total up
/// to round-off (measured 2.7e-15, printed by the test's WARN); same origin for one system alone
/// against the total (measured exactly 0).
constexpr double kSystemSharesRoundOffRel = 1e-10;
constexpr double kSingleSystemRoundOffRel = 1e-12;
/// total = systems alone + remainder, against the low-frequency m0: the same sum regrouped,
/// round-off (measured exactly 0).
constexpr double kSlowDriftSumRoundOffRel = 1e-9;
/// The slow-drift remainder (no inter-system cross terms) is only the difference of the systems'
/// integration grids (measured 2.9e-5 of the total, yaw, printed by the test's WARN); 0.1 % not
/// derived.
constexpr double kSlowDriftGridRemainderRel = 1e-3;
/// Swapping the systems' order swaps the rows: the same sums, round-off (measured 1.2e-14); the
/// absolute floor lets exact zeros (a system that does not excite a mode) compare equal.
constexpr double kSwappedOrderRoundOffRel = 1e-9;
constexpr double kZeroVarianceFloor = 1e-300;
/// The horizontal bounds must bracket the records' mean 3-h maximum beyond its sampling error: two
/// standard errors each side (one-sided 2.3 % under a normal mean; measured: the lower bound 11
/// standard errors below the records' mean, the upper 13 above).
constexpr double kBoundsBracketStandardErrors = 2.0;

nlohmann::json withnell_bay_json() { return parse_json_file(test::source_path("designs/withnell-bay/design.json")); }

response::BerthCase withnell_bay_case(const nlohmann::json& design) {
  response::CaseRequest r;
  r.design_path = test::source_path("designs/withnell-bay/design.json");
  r.design_json = design;
  r.hydro = test::source_path("hydro");
  r.require_database = true;
  return response::prepare_case(r);
}

nlohmann::json point_json(const std::string& name, double x, double y, double z) {
  return {{"name", name}, {"x_from_midship_m", x}, {"y_from_centreline_m", y}, {"z_above_keel_m", z}};
}

/// Bow, stern and (at the case's loading) the CoG itself as named points.
nlohmann::json design_with_points() {
  nlohmann::json j = withnell_bay_json();
  const response::BerthCase plain = withnell_bay_case(j);
  const double half = 0.5 * plain.design.ship.lpp_m, depth = plain.design.ship.depth_m;
  j["ship"]["points"] = {point_json("bow", half, 0.0, depth), point_json("stern", -half, 6.0, depth + 20.0),
                         point_json("cog", plain.loading.lcg_m, 0.0, plain.loading.kg_m)};
  return j;
}

waves::WaveSystem jonswap(const std::string& label, double hs, double tp, double direction_deg, double s_cos2s) {
  waves::WaveSystem w;
  w.label = label;
  waves::JonswapParameters p;
  p.hs_m = hs;
  p.tp_s = tp;
  w.spectrum = std::make_shared<waves::JonswapSpectrum>(p);
  w.direction_rad = units::to_rad(direction_deg);
  if (s_cos2s > 0) w.spreading = waves::parse_spreading_text("cos2s:" + std::to_string(s_cos2s) + ":9");
  return w;
}

const response::QuantityResult& find(const response::ResponseResult& r, const std::string& name) {
  for (const auto& q : r.quantities)
    if (q.quantity.name == name) return q;
  FAIL("no quantity " << name);
  return r.quantities.front();
}

}  // namespace

TEST_CASE("ship.points are CoG-relative vectors that follow the loading condition", "[response][points]") {
  nlohmann::json j = withnell_bay_json();
  // json::array: a one-element braced list is an array under GCC but the element itself under
  // Clang (nlohmann's initializer-list rule; found by the sanitizer build).
  j["ship"]["points"] = nlohmann::json::array({point_json("bow", 120.0, -2.0, 25.0)});
  const Design d = design_from_json(j, "points.json");
  REQUIRE(d.ship.points.size() == 1);
  for (double loading : {0.0, 50.0, 100.0}) {
    const LoadingCondition c = d.ship.at_loading(loading);
    const auto pts = response::reported_points(d, c);
    REQUIRE(pts.size() == 2);
    CHECK(pts[0].name == "manifold");
    CHECK(pts[1].name == "bow");
    CHECK(pts[1].from_cog_m.x() == Approx(120.0 - c.lcg_m));
    CHECK(pts[1].from_cog_m.y() == Approx(-2.0));
    CHECK(pts[1].from_cog_m.z() == Approx(25.0 - c.kg_m));
  }
  // The two loadings of the example differ in KG, so the vector does too.
  CHECK(d.ship.ballast.kg_m != d.ship.laden.kg_m);
}

TEST_CASE("a point's RAO is x_G + theta x r: finite difference of the rotated hull", "[response][points]") {
  const response::BerthCase c = withnell_bay_case(design_with_points());
  const response::MooredRaos r = response::run_rao_case(c, {150.0, 90.0});
  const auto points = response::reported_points(c.design, c.loading);
  REQUIRE(points.size() == 4);
  // Quantities: 6 motions, then 3 per point in reported_points order.
  double worst = 0.0, scale = 0.0;
  for (std::size_t h = 0; h < r.value.size(); ++h)
    for (Eigen::Index f = 0; f < r.omega_rad_s.size(); f += 3)
      for (std::size_t p = 0; p < points.size(); ++p) {
        Vec6c xi;
        for (int k = 0; k < 6; ++k) xi[k] = r.value[h](k, f);
        // Rigid-body displacement of P for motions eps * Re(xi e^{i phase}): eps x_G + (R(eps theta) - I) r,
        // central difference in eps at two phases (real and imaginary parts of the RAO).
        const double eps = 1e-6;
        Eigen::Vector3cd fd = Eigen::Vector3cd::Zero();
        for (int part = 0; part < 2; ++part) {
          const Vec6 m = part == 0 ? Vec6(xi.real()) : Vec6(xi.imag());
          auto displaced = [&](double e) {
            return Vec3(e * m.head<3>() + (rotation_matrix(e * m[3], e * m[4], e * m[5]) - Mat3::Identity()) * points[p].from_cog_m);
          };
          const Vec3 d = (displaced(eps) - displaced(-eps)) / (2 * eps);
          for (int k = 0; k < 3; ++k) fd[k] += part == 0 ? Complex(d[k], 0) : Complex(0, d[k]);
        }
        for (int k = 0; k < 3; ++k) {
          const Complex h_point = r.value[h](static_cast<Eigen::Index>(6 + 3 * p + k), f);
          worst = std::max(worst, std::abs(h_point - fd[k]));
          scale = std::max(scale, std::abs(fd[k]));
        }
      }
  WARN("point RAOs: largest |H_point - finite difference| " << worst << " m/m of " << scale);
  CHECK(scale > 0.1);
  CHECK(worst < kPointFiniteDifferenceRel * scale);
}

TEST_CASE("points in the response: at the CoG = surge/sway/heave; criteria at and beyond the limit",
          "[response][points][criteria]") {
  const response::BerthCase c = withnell_bay_case(design_with_points());
  const waves::DirectionalSeaState sea = waves::make_sea_state({jonswap("swell", 1.0, 12.0, 150.0, 0.0)}, "swell");
  const response::ResponseResult r = response::run_response_case(c, sea);
  const char* dof[3] = {"surge", "sway", "heave"};
  const char* axis[3] = {"cog.x", "cog.y", "cog.z"};
  for (int k = 0; k < 3; ++k) {
    INFO(axis[k]);
    CHECK(find(r, axis[k]).combined.std == Approx(find(r, dof[k]).combined.std).epsilon(kCogPointRoundOffRel));
    CHECK(find(r, axis[k]).combined.max_duration == Approx(find(r, dof[k]).combined.max_duration).epsilon(kCogPointRoundOffRel));
  }
  // The bow, a lever arm of Lpp/2, sways more than the CoG in a bow-quartering sea (yaw).
  CHECK(find(r, "bow.y").combined.std != Approx(find(r, "sway").combined.std).epsilon(kBowDiffersRel));

  // JSON: every point by axis, units in the keys, deviations from the mean.
  const nlohmann::json j = response::to_json(c, sea, r);
  for (const char* p : {"manifold", "bow", "stern", "cog"}) {
    INFO(p);
    REQUIRE(j["point_translations"].contains(p));
    for (const char* a : {"x", "y", "z"})
      for (const char* key : {"std_m", "mean_max_10min_m", "max_3h_m"}) CHECK(j["point_translations"][p][a][key].is_number());
    const auto& hz = j["point_translations"][p]["horizontal"];
    CHECK(hz["max_3h_lower_bound_m"].get<double>() <= hz["max_3h_upper_bound_m"].get<double>());
  }
  CHECK(j["point_translations"]["bow"]["x"]["max_3h_m"].get<double>() == Approx(find(r, "bow.x").combined.max_duration));
  CHECK(j["point_translations_statistics"].get<std::string>().find("deviations from the mean") != std::string::npos);
  CHECK(response::full_report(c, r).find("bow.horizontal") != std::string::npos);

  // Criteria: a limit 1 % below the value fails, the value itself passes (as test_criteria).
  const criteria::CaseMeasures m = criteria::case_measures(c.design, r);
  REQUIRE(m.points.count("bow"));
  CHECK(m.points.at("bow").max_3h_m[0] == Approx(find(r, "bow.x").combined.max_duration));
  for (const char* component : {"x", "y", "z", "horizontal"})
    for (const char* statistic : {"peak_to_peak", "zero_to_peak"}) {
      if (std::string(component) == "horizontal" && std::string(statistic) == "peak_to_peak") continue;
      nlohmann::json file = {{"criteria", {{{"id", "bow"}, {"measure", "point_translation_m"}, {"point", "bow"},
                                            {"component", component}, {"statistic", statistic}, {"limit", 1.0},
                                            {"unit", "m"}, {"source", "test"}, {"clause", "none"}}}}};
      criteria::CriteriaSet set = criteria::read_criteria(JsonView(file, "crit.json"));
      criteria::check_points(set, c.design);
      const double v = criteria::value_of(set.criteria[0], m, set.file, 0);
      INFO(component << " " << statistic << " value " << v);
      REQUIRE(v > 0);
      const int axis_index = std::string(component) == "horizontal" ? -1 : component[0] - 'x';
      if (axis_index >= 0)
        CHECK(v == Approx((std::string(statistic) == "peak_to_peak" ? 2.0 : 1.0) * m.points.at("bow").max_3h_m[axis_index]));
      else
        CHECK(v == Approx(m.points.at("bow").horizontal_bound_m));
      set.criteria[0].limit = v;
      CHECK(criteria::evaluate(set, m)[0].pass);
      set.criteria[0].limit = v / 1.01;
      CHECK_FALSE(criteria::evaluate(set, m)[0].pass);
    }
  // An unknown point names the file, the JSON path and the design's points.
  nlohmann::json bad = {{"criteria", {{{"id", "p"}, {"measure", "point_translation_m"}, {"point", "bridge"},
                                       {"component", "z"}, {"statistic", "zero_to_peak"}, {"limit", 1.0},
                                       {"unit", "m"}, {"source", "test"}, {"clause", "none"}}}}};
  const criteria::CriteriaSet set = criteria::read_criteria(JsonView(bad, "crit.json"));
  try {
    criteria::check_points(set, c.design);
    FAIL("no error");
  } catch (const InputError& e) {
    const std::string w = e.what();
    CHECK(w.find("crit.json") != std::string::npos);
    CHECK(w.find("/criteria/0/point") != std::string::npos);
    CHECK(w.find("\"bow\", \"stern\"") != std::string::npos);
  }
  CHECK_THROWS_AS(criteria::evaluate(set, m), InputError);
}

TEST_CASE("horizontal resultant: the bounds bracket the mean 3-h maximum of random-phase records", "[response][points]") {
  // x narrow-band; y = 0.7 x + an independent part at a nearby frequency (correlated axes).
  // Frequencies jittered within bins of 0.0005 rad/s (a record does not repeat within 3 h).
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const int n = 480;
  const double w0 = 0.50, dw = 0.0005;
  std::vector<double> w(n), ax(n), ay(n), az(n);
  statistics::SpectralMoments mx, my;
  for (int i = 0; i < n; ++i) {
    w[i] = w0 + dw * (i + uniform(rng));
    const double s_common = std::exp(-0.5 * std::pow((w[i] - 0.62) / 0.03, 2));  // [m^2 s/rad]
    const double s_own = 0.6 * std::exp(-0.5 * std::pow((w[i] - 0.58) / 0.02, 2));
    ax[i] = std::sqrt(2 * s_common * dw);  // amplitude of a random-phase component: sqrt(2 S dw)
    ay[i] = 0.7 * ax[i];
    az[i] = std::sqrt(2 * s_own * dw);
    const double sy = 0.49 * s_common + s_own;
    mx.m0 += s_common * dw, mx.m2 += w[i] * w[i] * s_common * dw, mx.m4 += std::pow(w[i], 4) * s_common * dw;
    my.m0 += sy * dw, my.m2 += w[i] * w[i] * sy * dw, my.m4 += std::pow(w[i], 4) * sy * dw;
  }
  const double duration = 10800.0, dt = 0.5;
  const auto sx = response::quantity_statistics(mx, 0.0, {});
  const auto sy = response::quantity_statistics(my, 0.0, {});
  double lower = 0, upper = 0;
  response::horizontal_maximum_bounds(sx.std, sx.tz_s, sx.max_duration, sy.std, sy.tz_s, sy.max_duration, duration, &lower,
                                      &upper);
  const int records = 16;
  const int steps = static_cast<int>(duration / dt);
  std::vector<double> maxima;
  std::vector<Complex> px(n), py(n), step(n);
  for (int i = 0; i < n; ++i) step[i] = std::polar(1.0, w[i] * dt);
  for (int rec = 0; rec < records; ++rec) {
    for (int i = 0; i < n; ++i) {
      px[i] = std::polar(1.0, 2 * units::pi * uniform(rng));
      py[i] = std::polar(1.0, 2 * units::pi * uniform(rng));
    }
    double rmax = 0;
    for (int s = 0; s < steps; ++s) {
      double x = 0, y = 0;
      for (int i = 0; i < n; ++i) {
        x += ax[i] * px[i].real();
        y += ay[i] * px[i].real() + az[i] * py[i].real();
        px[i] *= step[i];
        py[i] *= step[i];
      }
      rmax = std::max(rmax, std::hypot(x, y));
    }
    maxima.push_back(rmax);
  }
  double mean = 0, var = 0;
  for (double m : maxima) mean += m / records;
  for (double m : maxima) var += (m - mean) * (m - mean) / (records - 1);
  const double standard_error = std::sqrt(var / records);
  INFO("lower " << lower << ", records " << mean << " +- " << standard_error << " (standard error), upper " << upper
                << "; std x " << sx.std << " m, y " << sy.std << " m, E max 3 h x " << sx.max_duration << ", y "
                << sy.max_duration);
  WARN("horizontal bounds: lower " << lower << " m, records " << mean << " +- " << standard_error << " m, upper " << upper
                                   << " m");
  CHECK(lower < mean - kBoundsBracketStandardErrors * standard_error);
  CHECK(mean + kBoundsBracketStandardErrors * standard_error < upper);
}

TEST_CASE("wave systems: variances sum to the total; one system is 100 %; order swaps rows", "[response][components]") {
  const response::BerthCase c = withnell_bay_case(withnell_bay_json());
  const waves::WaveSystem swell = jonswap("swell", 0.8, 13.0, 160.0, 20.0), sea = jonswap("wind sea", 1.0, 7.0, 90.0, 4.0);
  const response::ResponseResult two = response::run_response_case(c, waves::make_sea_state({swell, sea}, "two"));
  REQUIRE(two.systems.size() == 2);
  CHECK(two.systems[0].label == "swell");
  CHECK(two.systems[0].hs_m == Approx(0.8));
  CHECK(two.systems[1].tp_s == Approx(7.0).epsilon(kPeakPeriodRoundOffRel));
  CHECK(two.systems[1].direction_deg == Approx(90.0));
  double worst = 0;
  int shared = 0;
  for (std::size_t q = 0; q < two.quantities.size(); ++q) {
    const double total = two.quantities[q].wave_frequency.moments.m0;
    if (!(total > 0)) continue;
    const double a = two.systems[0].wave_frequency_variance[q], b = two.systems[1].wave_frequency_variance[q];
    worst = std::max(worst, std::abs(a + b - total) / total);
    if (a > 0.05 * total && b > 0.05 * total) ++shared;
  }
  WARN("wave systems: largest relative |sum of the systems' m0 - total m0| " << worst);
  CHECK(worst < kSystemSharesRoundOffRel);
  CHECK(shared > 3);  // both systems matter for several quantities (the test is not one-sided)

  // Slow drift of each system alone (no inter-system cross terms in the model): the remainder is
  // the difference of the integration grids only.
  REQUIRE(two.systems[0].slow_drift_variance.size() == two.quantities.size());
  for (const char* name : {"surge", "sway", "yaw"}) {
    std::size_t q = 0;
    while (two.quantities[q].quantity.name != name) ++q;
    const double alone = two.systems[0].slow_drift_variance[q] + two.systems[1].slow_drift_variance[q];
    const double total = alone + two.slow_drift_remainder_variance[q];
    WARN(name << ": slow drift m0 of the systems alone " << alone << ", whole sea " << total << ", remainder "
              << 100 * two.slow_drift_remainder_variance[q] / total << " %");
    CHECK(total == Approx(two.quantities[q].low_frequency.moments.m0).epsilon(kSlowDriftSumRoundOffRel));
    CHECK(std::abs(two.slow_drift_remainder_variance[q]) < kSlowDriftGridRemainderRel * total);
  }

  const response::ResponseResult swapped = response::run_response_case(c, waves::make_sea_state({sea, swell}, "swapped"));
  REQUIRE(swapped.systems.size() == 2);
  CHECK(swapped.systems[0].label == "wind sea");
  for (std::size_t q = 0; q < two.quantities.size(); ++q)
    for (int s = 0; s < 2; ++s) {
      const double a = two.systems[static_cast<std::size_t>(s)].wave_frequency_variance[q];
      const double b = swapped.systems[static_cast<std::size_t>(1 - s)].wave_frequency_variance[q];
      CHECK(b == Approx(a).epsilon(kSwappedOrderRoundOffRel).margin(kZeroVarianceFloor));
    }

  const response::ResponseResult one = response::run_response_case(c, waves::make_sea_state({swell}, "one"));
  REQUIRE(one.systems.size() == 1);
  CHECK(one.systems[0].slow_drift_variance.empty());
  for (std::size_t q = 0; q < one.quantities.size(); ++q)
    CHECK(one.systems[0].wave_frequency_variance[q] == Approx(one.quantities[q].wave_frequency.moments.m0).epsilon(kSingleSystemRoundOffRel));
  const nlohmann::json j = response::to_json(c, waves::make_sea_state({swell}, "one"), one);
  CHECK(j["components"][0]["quantities"]["surge"]["share_wave_frequency_variance_pct"].get<double>() == Approx(100.0));
}
