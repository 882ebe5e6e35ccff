// Choosing the database of a berth condition from hydro/: a stored depth (and draft) is read
// exactly; between stored depths the databases are interpolated linearly in depth (issue 13 item
// 2), so coefficients and responses vary continuously as the water level moves.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "moorspec/response/response.hpp"
#include "moorspec/hydro/wamit.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::response;

namespace {

const std::string kHydro = test::source_path("hydro");
constexpr double kLaden = 10.95;

// Tolerances, each with where it comes from.
/// The interpolated database against the same linear (bilinear) combination computed here: one
/// weighted sum in another order, round-off only.
constexpr double kInterpolationRelTol = 1e-12;
/// A jump across +-1e-6 m of depth, as a fraction of the whole 15 -> 16.5 m change: continuity leaves
/// 2e-6 / 1.5 ~ 1.3e-6 of it; a step (the old nearest-depth rule) would be of order 1.
constexpr double kContinuityFraction = 1e-5;
/// Second difference of a response std over +-1 cm of water level, relative to the std: a smooth
/// curve leaves far less; the old nearest-depth step was 4-9 % (issue 13).
constexpr double kSmoothnessFraction = 1e-3;
/// The database's 150 deg heading against to_rad(150): one conversion of a printed integer heading,
/// round-off only (measured exactly 0, build/test_response_database -s, 2026-12-25).
constexpr double kHeadingMatch_rad = 1e-9;
/// A record's period parsed from the file against the period asked for: both from the same printed
/// text or an exact multiple of 0.5 s, so any round-off match will do; origin not recorded.
constexpr double kRecordPeriodMatch_s = 1e-9;
/// 2 pi / omega of a stored row against the grid period: omega comes from the file's period and back,
/// a few ulps of the period, while the nearest other row is 0.5 s away; 1e-6 s not derived (not
/// measured: the match is inside a loop, and every period 6..12 s is found).
constexpr double kStoredPeriodMatch_s = 1e-6;

double max_abs_difference(const HydroDatabase& a, const HydroDatabase& b) {
  double d = 0;
  REQUIRE(a.added_mass.size() == b.added_mass.size());
  for (std::size_t i = 0; i < a.added_mass.size(); ++i) {
    d = std::max(d, (a.added_mass[i] - b.added_mass[i]).cwiseAbs().maxCoeff());
    d = std::max(d, (a.radiation_damping[i] - b.radiation_damping[i]).cwiseAbs().maxCoeff());
  }
  REQUIRE(a.excitation.values.size() == b.excitation.values.size());
  for (std::size_t i = 0; i < a.excitation.values.size(); ++i)
    d = std::max(d, (a.excitation.values[i] - b.excitation.values[i]).cwiseAbs().maxCoeff());
  for (std::size_t i = 0; i < a.mean_drift_momentum.values.size(); ++i)
    d = std::max(d, (a.mean_drift_momentum.values[i] - b.mean_drift_momentum.values[i]).cwiseAbs().maxCoeff());
  return d;
}

/// a66 at 16 s, X6 (real, imaginary) at 16 s and 150 deg, sway drift at 10 s and 90 deg: three coefficients that
/// depend strongly on depth (docs/default-database.md §3.4-3.5).
Eigen::Vector4d sample(const HydroDatabase& db) {
  const double w = 2 * units::pi / 16.0, w10 = 2 * units::pi / 10.0;
  const FrequencyBracket b = db.bracket(w), b10 = db.bracket(w10);
  const std::size_t h150 = 15, h90 = 9;
  REQUIRE(std::abs(db.heading_rad[h150] - units::to_rad(150.0)) < kHeadingMatch_rad);
  const auto x = db.excitation.values[db.flat_index(b.lower, h150)][5];
  return {db.added_mass[b.lower](5, 5), x.real(), x.imag(), db.mean_drift_momentum.values[db.flat_index(b10.lower, h90)][1].real()};
}

}  // namespace

TEST_CASE("database choice: stored depths are exact, depths between them interpolated", "[response][database]") {
  SECTION("a stored depth and draft reproduce the stored database exactly") {
    for (double depth : {15.0, 16.5, 17.7, 20.0}) {
      const std::string stem = kHydro + "/nw-laden-t10.95-h" + (depth == 15.0 ? std::string("15.0") : depth == 16.5 ? "16.5" : depth == 17.7 ? "17.7" : "20.0");
      const DatabaseChoice c = choose_database(kHydro, kLaden, depth);
      INFO(c.description);
      CHECK(c.description.find("interpolated") == std::string::npos);
      CHECK(max_abs_difference(c.database, wamit::read_database(stem)) == 0.0);
    }
  }
  SECTION("between stored depths: linear in depth, said in the description") {
    const HydroDatabase a = wamit::read_database(kHydro + "/nw-laden-t10.95-h15.0");
    const HydroDatabase b = wamit::read_database(kHydro + "/nw-laden-t10.95-h16.5");
    const DatabaseChoice c = choose_database(kHydro, kLaden, 16.0);
    INFO(c.description);
    CHECK(c.description.find("interpolated in depth between 15 m") != std::string::npos);
    CHECK(c.database.water_depth_m == 16.0);
    const double t = (16.0 - 15.0) / 1.5;
    const Eigen::Vector4d expect = (1 - t) * sample(a) + t * sample(b), got = sample(c.database);
    for (int i = 0; i < 4; ++i) CHECK(got[i] == Approx(expect[i]).epsilon(kInterpolationRelTol));
    for (const auto& w : c.warnings) CHECK(w.message.find("differs from the berth") == std::string::npos);
  }
  SECTION("continuous across the stored depths and where the nearest-depth choice used to step") {
    // 15.73 m is the log-midpoint of 15 and 16.5 m, where the nearest-depth rule switched sets.
    for (double h : {15.0, 15.7321, 16.5, 17.7}) {
      const Eigen::Vector4d lo = sample(choose_database(kHydro, kLaden, h - 1e-6).database);
      const Eigen::Vector4d hi = sample(choose_database(kHydro, kLaden, h + 1e-6).database);
      const Eigen::Vector4d across = sample(choose_database(kHydro, kLaden, 15.0).database) -
                                     sample(choose_database(kHydro, kLaden, 16.5).database);
      INFO("depth " << h);
      // A step would be of the size of the 15 -> 16.5 m change; continuity leaves ~2e-6 / 1.5 of it.
      for (int i = 0; i < 4; ++i) CHECK(std::abs(hi[i] - lo[i]) < kContinuityFraction * std::abs(across[i]));
    }
  }
  SECTION("between drafts and depths: bilinear") {
    const DatabaseChoice c = choose_database(kHydro, 10.0, 16.0);
    INFO(c.description);
    CHECK(c.description.find("interpolated in depth") != std::string::npos);
    CHECK(c.description.find("interpolated in draft") != std::string::npos);
    auto at = [&](const char* stem) { return sample(wamit::read_database(kHydro + "/" + stem)); };
    const double u = (10.0 - 9.0) / 1.95, t = 1.0 / 1.5;
    const Eigen::Vector4d expect = (1 - t) * ((1 - u) * at("nw-ballast-t9.00-h15.0") + u * at("nw-laden-t10.95-h15.0")) +
                                   t * ((1 - u) * at("nw-ballast-t9.00-h16.5") + u * at("nw-laden-t10.95-h16.5"));
    const Eigen::Vector4d got = sample(c.database);
    for (int i = 0; i < 4; ++i) CHECK(got[i] == Approx(expect[i]).epsilon(kInterpolationRelTol));
  }
  SECTION("outside the stored depths: the nearest, with the mismatch warning") {
    const DatabaseChoice c = choose_database(kHydro, kLaden, 25.0);
    INFO(c.description);
    CHECK(c.description.find("nearest depth") != std::string::npos);
    CHECK(c.database.water_depth_m == 20.0);
    bool warned = false;
    for (const auto& w : c.warnings) warned |= w.message.find("differs from the berth") != std::string::npos;
    CHECK(warned);
  }
}

TEST_CASE("response varies continuously with the water level across stored depths", "[response][database]") {
  // Withnell design, laden, bed at -16.5 m: water level 0 is the stored 16.5 m; -0.7679 m is where
  // the nearest-depth rule used to switch from 16.5 to 15 m. Line std and yaw std either side.
  Design design = load_design(test::source_path("designs/withnell-bay/design.json"));
  set_lengths_from_pretension(design);
  const auto sea = waves::sea_state_from_parameters(0.5, 14.0, 3.3, 162.0, "none");
  ResponseOptions o;
  o.low_frequency = false;
  const double bed = design.jetty.bottom_level_m;
  auto run = [&](double level) {
    BerthCondition c;
    c.loading_pct = 100;
    c.water_level_m = level;
    const LoadingCondition loading = design.ship.at_loading(100);
    const DatabaseChoice db = choose_database(kHydro, loading.draft_m, level - bed);
    const ResponseResult r = analyse(design, c, db.database, sea, o);
    Eigen::VectorXd out(r.quantities.size());
    for (std::size_t i = 0; i < r.quantities.size(); ++i) out[static_cast<Eigen::Index>(i)] = r.quantities[i].combined.std;
    return out;
  };
  for (double level : {16.5 + bed, 15.7321 + bed}) {
    const double delta = 0.01;
    const Eigen::VectorXd a = run(level - delta), m = run(level), b = run(level + delta);
    // Smooth: the second difference is far below the change itself; a step as the nearest-depth
    // rule gave (4-9 % in yaw, sway and lines, issue 13) would put one side off the line.
    for (Eigen::Index q = 0; q < a.size(); ++q) {
      if (!(m[q] > 0)) continue;
      INFO("level " << level << " quantity " << q << ": " << a[q] << " " << m[q] << " " << b[q]);
      CHECK(std::abs(a[q] - 2 * m[q] + b[q]) < kSmoothnessFraction * m[q]);
    }
  }
}

namespace {

/// Copies the database STEM to OUT without the rows of period `period_s` (first column of the
/// .1/.2/.3/.8 records): a leave-one-out database.
void copy_without_period(const std::string& stem, const std::string& out, double period_s) {
  for (const char* ext : {".1", ".2", ".3", ".8", ".frc", ".hst", ".json"}) {
    std::ifstream in(stem + ext);
    if (!in) continue;
    std::ofstream o(out + ext);
    const bool records = ext[1] >= '0' && ext[1] <= '9';
    for (std::string line; std::getline(in, line);) {
      double per = 0;
      if (records && (std::istringstream(line) >> per) && std::abs(per - period_s) < kRecordPeriodMatch_s) continue;
      o << line << "\n";
    }
  }
}

}  // namespace

TEST_CASE("period spacing below 12 s: a stored row left out moves line std by less than 4 x the 1 % target",
          "[response][database][periods]") {
  // Issue 13 item 3: the interpolation error of the stored grid below 12 s must stay under 1 %.
  // Leaving one row out doubles the local step; linear interpolation errors grow with the square
  // of the step, so the doubled-step change bounds the stored grid's error at a quarter of it:
  // < 4 % doubled means < 1 % stored. Measured 1.25 % at 8 s, 162 deg (docs/default-database.md 5b).
  constexpr double kDoubledStepBound = 0.04;
  const std::string stem = kHydro + "/nw-laden-t10.95-h16.5";
  const HydroDatabase full = wamit::read_database(stem);
  // The stored grid is 0.5 s from 6 to 12 s.
  for (double t = 6.0; t <= 12.0 + 1e-9; t += 0.5) {
    bool stored = false;
    for (double w : full.omega_rad_s) stored |= std::abs(2 * units::pi / w - t) < kStoredPeriodMatch_s;
    INFO("period " << t << " s");
    CHECK(stored);
  }
  const std::string dir = (std::filesystem::temp_directory_path() / ("moorspec-loo-" + std::to_string(getpid()))).string();
  std::filesystem::create_directories(dir);
  Design design = load_design(test::source_path("designs/withnell-bay/design.json"));
  set_lengths_from_pretension(design);
  BerthCondition c;
  c.loading_pct = 100;
  c.water_level_m = 0.0;
  ResponseOptions o;
  o.low_frequency = false;
  for (double tp : {8.0, 10.0}) {
    copy_without_period(stem, dir + "/cut", tp);
    const HydroDatabase cut = wamit::read_database(dir + "/cut");
    REQUIRE(cut.frequency_count() + 1 == full.frequency_count());
    const auto sea = waves::sea_state_from_parameters(1.0, tp, 3.3, 162.0, "cos2s:10:15");
    const ResponseResult a = analyse(design, c, full, sea, o), b = analyse(design, c, cut, sea, o);
    double worst = 0;
    for (std::size_t q = 0; q < a.quantities.size(); ++q)
      if (a.quantities[q].quantity.kind == QuantityKind::line && a.quantities[q].combined.std > 0)
        worst = std::max(worst, std::abs(b.quantities[q].combined.std / a.quantities[q].combined.std - 1));
    INFO("Tp " << tp << " s: largest line std change " << 100 * worst << " %");
    CHECK(worst > 0);  // the row mattered: the comparison is not vacuous
    CHECK(worst < kDoubledStepBound);
  }
  std::filesystem::remove_all(dir);
}
