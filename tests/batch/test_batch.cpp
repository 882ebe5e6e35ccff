// The batch fast path against the response solver (same case), its own algebra against the
// library's spectra on the same grid, thread independence, bad rows, shards and merging.
#include <catch2/catch.hpp>

#include <memory>

#include "moorspec/batch/results.hpp"
#include "moorspec/batch/session.hpp"
#include "moorspec/waves/sea_state.hpp"
#include "test_paths.hpp"

using namespace moorspec;

namespace {

std::vector<batch::SeaCase> test_cases() {
  const std::string csv =
      "id,hs_m,tp_s,gamma,direction_deg,spreading,water_level_m,loading_pct\n"
      "swell,0.24,16.8,3.3,198,none,-1.1,100\n"
      "spread,1.2,13,2,170,cos2s:15:9,0,50\n"
      "bad,1.0,x,3.3,180,none,0,50\n"
      "two,0.8,15,5,205,two-direction:10,0,50\n"
      "short,1.0,4,3.3,180,none,0,50\n"
      "badspread,1.0,12,3.3,180,cos2s:-3,0,50\n";
  return batch::read_cases_csv(csv, "cases.csv");
}

batch::BatchJob job(int threads = 1) {
  batch::BatchJob j;
  j.design_file = test::source_path("designs/withnell-bay/design.json");
  j.criteria_file = test::source_path("designs/withnell-bay/criteria.json");
  j.cases_file = "cases.csv";
  j.options.hydro = test::source_path("hydro");
  j.options.threads = threads;
  j.options.slow_drift = false;  // these tests are of the wave-frequency path; drift: below
  j.options.element_interval_maxima = true;  // the 10-minute maxima are compared too
  return j;
}

const batch::BatchSession& session() {
  static const auto s = std::make_unique<batch::BatchSession>(job(), test_cases());
  return *s;
}

double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

// Measured values below: build/test_batch -s on 2026-12-18.
// Means: the same static equilibrium on both paths, round-off only (measured 0). No derivation.
constexpr double kSameStaticsMeanRelTol = 1e-9;
// Batch vs response grids, both converged to ~1e-3 (docs/batch.md): measured 6.7e-4 (std and
// 3-h max); the bound is the docs' level x2.
constexpr double kGridConvergenceRelTol = 2e-3;
// Element-law maxima follow sigma through the laws with an elasticity of at most 2 (measured 1.6
// in tests/optimise/test_spectral_evaluator for the same berth): the grid bound x 2.
constexpr double kGridElementMaximaRelTol = 2 * kGridConvergenceRelTol;
// Same grid: the summation order differs (double tables of the 21 motion pairs since
// 2026-12-25; measured 1.8e-15 for the case used, gamma 2 on a node of the alpha table; with
// the former single-precision row tables it was 3e-9). 1e-12: round-off of sums of ~1e4 terms.
constexpr double kSameGridAlgebraRelTol = 1e-12;
// Fast drift vs Newman full path: "the measured worst rounded up" (docs/batch.md); measured again
// 2.1e-3 (means), 7.2e-3 (std, 3-h max), 6.5e-3 (LF sigma).
constexpr double kDriftMeanRelTol = 3e-3;
constexpr double kDriftStdRelTol = 1e-2;
constexpr double kDriftMaxRelTol = 1e-2;
// Element-law maxima of the lines and fenders: the std bound x the elasticity bound 2 (above).
constexpr double kDriftElementMaxRelTol = 2 * kDriftStdRelTol;
constexpr double kDriftLowFrequencyRelTol = 1e-2;
// The LF sigma is compared only where it is at least 5 % of the combined sigma (below, the
// difference of two variances is noise): a selection threshold, no derivation.
constexpr double kLowFrequencyComparedAbove = 0.05;

// response::analyse of one batch case at its berth condition and on its condition's database: the
// reference the fast path is compared with.
response::ResponseResult analyse_case(const batch::BatchSession& s, const batch::ConditionModel& m,
                                      const batch::SeaCase& c, const response::ResponseOptions& o) {
  return response::analyse(*m.design, s.runner().condition_of(c), *m.database,
                           waves::sea_state_from_parameters(c.hs_m, c.tp_s, c.gamma, c.direction_deg, c.spreading), o);
}

// The statistics of each case on two sessions of the same cases (differing by one option),
// handed to `compare(case, statistics_a, statistics_b)`.
template <class Compare>
void compare_sessions(const batch::BatchSession& a, const batch::BatchSession& b, Compare compare) {
  batch::CaseWorkspace ws_a, ws_b;
  for (const auto& c : a.cases()) {
    const std::vector<response::QuantityStatistics> sa = a.runner().statistics(c, ws_a);
    const std::vector<response::QuantityStatistics>& sb = b.runner().statistics(c, ws_b);
    REQUIRE(sa.size() == sb.size());
    compare(c, sa, sb);
  }
}

}  // namespace

TEST_CASE("bad rows are kept as failed cases with their row number; the batch does not stop") {
  const auto out = session().run();
  REQUIRE(out.size() == 6);
  CHECK(out[0].ok);
  CHECK(out[1].ok);
  CHECK(!out[2].ok);
  CHECK(out[2].reason.find("line 4") != std::string::npos);
  CHECK(out[2].reason.find("tp_s") != std::string::npos);
  CHECK(out[3].ok);
  CHECK(!out[4].ok);  // Tp 4 s: its energy lies above the database's 5 s shortest period
  CHECK(out[4].reason.find("row 6") != std::string::npos);
  CHECK(out[4].reason.find("energy") != std::string::npos);
  CHECK(!out[5].ok);
  CHECK(out[5].reason.find("spreading") != std::string::npos);
}

TEST_CASE("fast path equals response::analyse without drift for the same case") {
  // Tolerance: the two grids differ (the response's 80 energetic + 41 peak + resonance points per
  // sea state against the batch's fixed 0.01 rad/s + resonance grid); both are converged to
  // ~1e-3 (docs/batch.md). Measured worst here: printed below.
  // Maxima: the fast path's default is response's (element-law maxima for lines and fenders), so
  // the 3-h and 10-min mean maxima are compared with the combined statistics (= wave frequency
  // here, low_frequency off) where the element law is applied.
  const auto& s = session();
  REQUIRE(s.runner().element_law_maxima());
  batch::CaseWorkspace ws;
  double worst_std = 0, worst_max = 0, worst_element_max = 0;
  for (int i : {0, 1, 3}) {
    const batch::SeaCase& c = s.cases()[static_cast<std::size_t>(i)];
    const auto fast = s.runner().statistics(c, ws);
    const batch::ConditionModel& m = s.runner().condition(c);
    response::ResponseOptions o;
    o.low_frequency = false;
    const auto r = analyse_case(s, m, c, o);
    REQUIRE(r.quantities.size() == fast.size());
    for (std::size_t q = 0; q < fast.size(); ++q) {
      CHECK(r.quantities[q].quantity.name == m.quantities[q].name);
      CHECK(fast[q].mean == Approx(r.quantities[q].quantity.mean).epsilon(kSameStaticsMeanRelTol));
      const auto& ref = r.quantities[q].combined;
      if (ref.std == 0) continue;
      worst_std = std::max(worst_std, rel(fast[q].std, ref.std));
      CHECK(fast[q].form == ref.form);
      const double d = std::max(rel(fast[q].max_duration, ref.max_duration), rel(fast[q].mean_max_interval, ref.mean_max_interval));
      const response::QuantityKind kind = r.quantities[q].quantity.kind;
      double& worst = kind == response::QuantityKind::line || kind == response::QuantityKind::fender ? worst_element_max : worst_max;
      worst = std::max(worst, d);
    }
  }
  INFO("worst relative difference: std " << worst_std << ", 3-h / 10-min mean max " << worst_max << ", lines and fenders (element law) "
       << worst_element_max);
  CHECK(worst_std < kGridConvergenceRelTol);
  CHECK(worst_max < kGridConvergenceRelTol);
  CHECK(worst_element_max > 0);
  CHECK(worst_element_max < kGridElementMaximaRelTol);
  WARN("batch vs response (no drift): worst relative std " << worst_std << ", 3-h / 10-min mean max " << worst_max
       << ", line and fender element-law maxima " << worst_element_max);
}

TEST_CASE("fast path algebra equals the library's spectra on the batch's own grid") {
  // Same grid, same transfer functions: only the P/C heading algebra (of the 21 motion pairs,
  // each row's moments their quadratic form), the tabulated alpha and the summation order differ
  // from response_spectra + row_moments.
  const auto& s = session();
  batch::CaseWorkspace ws;
  const batch::SeaCase& c = s.cases()[1];
  const auto fast = s.runner().statistics(c, ws);
  const batch::ConditionModel& m = s.runner().condition(c);
  const auto table = response::compute_transfer(*m.database, m.system, m.headings.omega_rad_s, response::quantity_rows(m.quantities));
  response::SpectrumWorkspace sw;
  response::response_spectra(table, waves::sea_state_from_parameters(c.hs_m, c.tp_s, c.gamma, c.direction_deg, c.spreading), sw);
  double worst = 0;
  for (std::size_t q = 0; q < fast.size(); ++q) {
    const auto mo = response::row_moments(table.omega_rad_s, sw.spectra, static_cast<Eigen::Index>(q));
    if (mo.m0 == 0) continue;
    worst = std::max({worst, rel(fast[q].moments.m0, mo.m0), rel(fast[q].moments.m2, mo.m2), rel(fast[q].moments.m4, mo.m4)});
  }
  WARN("fast path algebra against response_spectra on the same grid: worst relative moment " << worst);
  CHECK(worst < kSameGridAlgebraRelTol);
}

TEST_CASE("results do not depend on the thread count; shards merge to the serial file byte for byte") {
  std::vector<batch::SeaCase> many;
  for (int i = 0; i < 300; ++i) {
    batch::SeaCase c;
    c.row = i + 2;
    c.id = "c" + std::to_string(i);
    c.hs_m = 0.3 + 0.005 * i;
    c.tp_s = 11 + (i % 9);
    c.gamma = 1 + (i % 4);
    c.direction_deg = 150 + (i % 13) * 5;
    c.spreading = i % 2 ? "cos2s:15:9" : "none";
    c.water_level_m = i % 3 == 0 ? 1.0 : 0.0;
    c.month = 1 + i % 12;
    if (i == 7) c.error = "cases.csv line 9: test bad row";
    many.push_back(c);
  }
  batch::BatchJob j1 = job(1), j2 = job(2);
  const batch::BatchSession serial(j1, many), threaded(j2, many);
  const auto a = serial.run(), b = threaded.run();
  REQUIRE(a.size() == b.size());
  const std::string csv1 = batch::results_csv(serial.runner(), a), csv2 = batch::results_csv(threaded.runner(), b);
  CHECK(csv1 == csv2);
  const std::string json1 = batch::json_text(batch::results_json(serial.runner(), serial.context(), a));
  // Three shards, merged.
  std::vector<std::string> csv_files, json_files;
  for (int k = 1; k <= 3; ++k) {
    batch::BatchJob js = job(1);
    js.shard = {k, 3};
    const batch::BatchSession shard(js, many);
    const auto out = shard.run();
    CHECK(out.size() == (k == 1 ? 100u : 100u));
    const std::string stem = "/tmp/moorspec_test_shard" + std::to_string(k);
    batch::write_results(stem + ".csv", shard.runner(), shard.context(), out);
    batch::write_results(stem + ".json", shard.runner(), shard.context(), out);
    csv_files.push_back(stem + ".csv");
    json_files.push_back(stem + ".json");
  }
  CHECK(batch::merge_result_files(csv_files) == csv1);
  CHECK(batch::merge_result_files(json_files) == json1);
  // A missing shard, or one given twice, is bad input.
  CHECK_THROWS_AS(batch::merge_result_files({json_files[0], json_files[1]}), InputError);
  CHECK_THROWS_AS(batch::merge_result_files({json_files[0], json_files[0], json_files[1]}), InputError);
}

TEST_CASE("shard specs: k/N with 1 <= k <= N") {
  CHECK(batch::parse_shard("2/5").index == 2);
  CHECK(batch::parse_shard("2/5").count == 5);
  CHECK_THROWS_AS(batch::parse_shard("0/5"), InputError);
  CHECK_THROWS_AS(batch::parse_shard("6/5"), InputError);
  CHECK_THROWS_AS(batch::parse_shard("2"), InputError);
  CHECK_THROWS_AS(batch::parse_shard("a/b"), InputError);
  try {
    batch::parse_shard("6/5");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("out of range") != std::string::npos);
  }
  const batch::Shard s{2, 3};
  CHECK(!s.contains(0));
  CHECK(s.contains(1));
  CHECK(s.contains(4));
}

TEST_CASE("fast path with slow drift equals response::analyse (Newman) for the same case") {
  // The fast path's drift (fast_drift.hpp) against the full path with Newman's approximation:
  // the mean drift enters the means linearly and the WF transfer functions stay those without
  // drift; the grids are the batch's. The LF part alone is the fast path's variance with drift
  // minus without. Bounds: the measured worst rounded up (docs/batch.md). "edge" is a condition
  // where the mooring stiffness changes within the drift offset (water level -1.1 m, laden):
  // there the linearised mean drift misses the full path's new equilibrium; measured, reported.
  for (const auto maxima : {response::ElementMaxima::element_law, response::ElementMaxima::gaussian_force}) {
    const bool element_law = maxima == response::ElementMaxima::element_law;
    batch::BatchJob j = job();
    j.options.slow_drift = true;
    j.options.response.linearisation.maxima = maxima;
    const std::string csv =
        "id,hs_m,tp_s,gamma,direction_deg,spreading,water_level_m,loading_pct\n"
        "swell,1.0,14,3.3,190,none,0,50\n"
        "spread,1.2,13,2,170,cos2s:15:9,0,50\n"
        "two,0.8,16,5,205,two-direction:10,0,50\n"
        "small,0.3,16,5,205,none,-1.1,100\n"
        "edge,0.8,16,5,205,none,-1.1,100\n";
    const batch::BatchSession s(j, batch::read_cases_csv(csv, "drift.csv"));
    j.options.slow_drift = false;
    const batch::BatchSession wave_only(j, batch::read_cases_csv(csv, "drift.csv"));
    batch::CaseWorkspace ws, ws_wave;
    struct Worst {
      double mean = 0, std = 0, max = 0, lf = 0;
    } regular, edge;
    for (const auto& c : s.cases()) {
      Worst& w = c.id == "edge" ? edge : regular;
      const auto fast = s.runner().statistics(c, ws);
      const auto fast_wave = wave_only.runner().statistics(c, ws_wave);
      const batch::ConditionModel& m = s.runner().condition(c);
      REQUIRE(m.drift.enabled);
      response::ResponseOptions o;
      o.drift.slow_drift_method = response::SlowDriftMethod::newman;
      o.linearisation.maxima = maxima;  // the fast path's
      const auto r = analyse_case(s, m, c, o);
      REQUIRE(r.quantities.size() == fast.size());
      for (std::size_t q = 0; q < fast.size(); ++q) {
        const auto& ref = r.quantities[q];
        if (ref.combined.std == 0) continue;
        const bool force = ref.quantity.kind == response::QuantityKind::line || ref.quantity.kind == response::QuantityKind::fender;
        // Means: relative for forces (tensions are far from 0); motions against their combined std.
        w.mean = std::max(w.mean, force ? rel(fast[q].mean, ref.quantity.mean) : std::abs(fast[q].mean - ref.quantity.mean) / ref.combined.std);
        w.std = std::max(w.std, rel(fast[q].std, ref.combined.std));
        w.max = std::max({w.max, rel(fast[q].max_duration, ref.combined.max_duration),
                          rel(fast[q].mean_max_interval, ref.combined.mean_max_interval)});
        if (ref.low_frequency.std > kLowFrequencyComparedAbove * ref.combined.std) {
          const double lf_fast = std::sqrt(std::max(0.0, fast[q].std * fast[q].std - fast_wave[q].std * fast_wave[q].std));
          w.lf = std::max(w.lf, rel(lf_fast, ref.low_frequency.std));
        }
      }
    }
    WARN("batch vs response (Newman drift, " << (element_law ? "element-law" : "Gaussian-force") << " maxima), worst over quantities: mean " << regular.mean << " (forces relative, motions / sigma), std "
         << regular.std << ", 3-h max " << regular.max << ", LF sigma " << regular.lf << "; edge condition: mean " << edge.mean << ", std "
         << edge.std << ", 3-h max " << edge.max << ", LF sigma " << edge.lf);
    CHECK(regular.lf > 0);  // the LF part was compared at all
    CHECK(regular.mean < kDriftMeanRelTol);
    CHECK(regular.std < kDriftStdRelTol);
    CHECK(regular.max < (element_law ? kDriftElementMaxRelTol : kDriftMaxRelTol));
    CHECK(regular.lf < kDriftLowFrequencyRelTol);
  }
}

TEST_CASE("the slow-drift grid step is converged: a step four times finer changes every statistic by < 5e-4") {
  // The fast path's drift sums (fast_drift.hpp: the Newman force samples S_F(mu) and the
  // wave-frequency integral of the mean drift) on their uniform grid, against the same sums at a
  // quarter of the step. tools/study_batch_grid 400 measured 2.5e-4 worst over 400 cases and
  // every measure (step 0.01 against 0.000625 rad/s; 0.02 gives 1.0e-3), on "steep" (its worst
  // case): the bound is that x 2. Measured here 2.6e-4 (2026-12-25); a 0.03 rad/s step gives
  // 2.1e-3 and fails.
  constexpr double kDriftGridRelTol = 5e-4;
  batch::BatchJob j = job();
  j.options.slow_drift = true;
  const std::string csv =
      "id,hs_m,tp_s,gamma,direction_deg,spreading,water_level_m,loading_pct\n"
      "swell,1.0,14,3.3,190,none,0,50\n"
      "narrow,0.6,19,7,200,none,0,50\n"
      "steep,2.44,13,4,207,none,0,50\n"
      "spread,1.2,12,2,170,cos2s:15:9,1,50\n"
      "two,0.8,16,5,205,two-direction:10,0,50\n";
  const batch::BatchSession coarse(j, batch::read_cases_csv(csv, "drift.csv"));
  j.options.drift_step_rad_s = 0.25 * batch::BatchOptions{}.drift_step_rad_s;
  const batch::BatchSession fine(j, batch::read_cases_csv(csv, "drift.csv"));
  double worst = 0;
  compare_sessions(coarse, fine, [&](const batch::SeaCase&, const auto& a, const auto& b) {
    for (std::size_t q = 0; q < a.size(); ++q) {
      if (b[q].std == 0) continue;
      // Means (the linearised mean drift) against the quantity's sigma: motions have a mean near 0.
      worst = std::max({worst, rel(a[q].std, b[q].std), rel(a[q].max_duration, b[q].max_duration),
                        std::abs(a[q].mean - b[q].mean) / b[q].std});
    }
  });
  WARN("slow-drift grid " << batch::BatchOptions{}.drift_step_rad_s << " against a quarter of it: worst relative std / 3-h max / mean (over sigma) "
       << worst);
  CHECK(worst > 0);  // the step matters at all
  CHECK(worst < kDriftGridRelTol);
}

TEST_CASE("without interval maxima the lines' and fenders' 3-hour maxima are the same to the bit") {
  // BatchOptions::element_interval_maxima false (the default: the batch writes 3-hour maxima
  // only) integrates the duration maxima alone; they are the same sums as with both counts.
  batch::BatchJob j = job();
  j.options.slow_drift = true;
  const std::string csv =
      "id,hs_m,tp_s,gamma,direction_deg,spreading,water_level_m,loading_pct\n"
      "swell,1.0,14,3.3,190,none,0,50\n"
      "spread,1.2,12,2,170,cos2s:15:9,1,50\n";
  const batch::BatchSession both(j, batch::read_cases_csv(csv, "cases.csv"));
  j.options.element_interval_maxima = batch::BatchOptions{}.element_interval_maxima;
  REQUIRE_FALSE(j.options.element_interval_maxima);
  const batch::BatchSession duration_only(j, batch::read_cases_csv(csv, "cases.csv"));
  int elements = 0;
  compare_sessions(both, duration_only, [&](const batch::SeaCase& c, const auto& a, const auto& b) {
    const auto& quantities = both.runner().condition(c).quantities;
    for (std::size_t q = 0; q < a.size(); ++q) {
      const bool element = quantities[q].kind == response::QuantityKind::line || quantities[q].kind == response::QuantityKind::fender;
      CHECK(b[q].max_duration == a[q].max_duration);
      CHECK(b[q].max_duration_exact == a[q].max_duration_exact);
      CHECK(b[q].std == a[q].std);
      if (element && a[q].std > 0) {
        ++elements;
        CHECK(std::isfinite(a[q].mean_max_interval));
        CHECK(std::isnan(b[q].mean_max_interval));
        CHECK(std::isnan(b[q].std_max_interval));
      } else {
        CHECK(b[q].mean_max_interval == a[q].mean_max_interval);
      }
    }
  });
  CHECK(elements > 0);
}

TEST_CASE("re-tensioned lines: the condition's own lengths, as `response --tending retensioned`") {
  // BatchOptions::tending retensioned: per condition the free lengths from the pretension targets
  // at that water level and loading (the inverse problem of prepare_case), its own statics and
  // line laws. Reference: the same case set up by response::prepare_case with the same tending and
  // run by response::analyse (no drift on both sides). Same lengths, so the same statics (means to
  // round-off); std and maxima within the two grids' difference, as the held test above.
  batch::BatchJob j = job();
  j.options.tending = response::LineTending::retensioned;
  const std::string csv =
      "id,hs_m,tp_s,gamma,direction_deg,spreading,water_level_m,loading_pct\n"
      "high,1.0,14,3.3,190,none,1.2,100\n"
      "low,0.8,16,3.3,200,none,-1.0,20\n";
  const batch::BatchSession retensioned(j, batch::read_cases_csv(csv, "cases.csv"));
  j.options.tending = response::LineTending::held;
  const batch::BatchSession held(j, batch::read_cases_csv(csv, "cases.csv"));
  batch::CaseWorkspace ws, ws_held;
  double worst_std = 0, worst_held_mean_change = 0;
  for (const auto& c : retensioned.cases()) {
    const auto fast = retensioned.runner().statistics(c, ws);
    const auto& fast_held = held.runner().statistics(c, ws_held);
    response::CaseRequest request;
    request.design_path = j.design_file;
    request.water_level_m = *c.water_level_m;
    request.loading_pct = *c.loading_pct;
    request.hydro = j.options.hydro;
    request.tending = response::LineTending::retensioned;
    const response::BerthCase bc = response::prepare_case(request);
    REQUIRE(bc.database);
    response::ResponseOptions o;
    o.low_frequency = false;
    const auto r = response::analyse(bc.design, bc.condition, bc.database->database,
                                     waves::sea_state_from_parameters(c.hs_m, c.tp_s, c.gamma, c.direction_deg, c.spreading), o);
    REQUIRE(r.quantities.size() == fast.size());
    for (std::size_t q = 0; q < fast.size(); ++q) {
      CHECK(fast[q].mean == Approx(r.quantities[q].quantity.mean).epsilon(kSameStaticsMeanRelTol));
      if (r.quantities[q].combined.std > 0) worst_std = std::max(worst_std, rel(fast[q].std, r.quantities[q].combined.std));
      if (r.quantities[q].quantity.kind == response::QuantityKind::line)
        worst_held_mean_change = std::max(worst_held_mean_change, rel(fast_held[q].mean, fast[q].mean));
    }
  }
  WARN("re-tensioned batch vs response: worst relative std " << worst_std << "; held vs re-tensioned line means differ by up to "
       << worst_held_mean_change);
  CHECK(worst_std < kGridConvergenceRelTol);
  // The test can tell the two apart: held lines at 1.2 m / -1.0 m are off their targets by far
  // more than the grid tolerance (measured 0.21 on 2026-12-25).
  CHECK(worst_held_mean_change > 100 * kGridConvergenceRelTol);
  const std::string model = retensioned.runner().model_description();
  CHECK(model.find("re-tensioned") != std::string::npos);
}

TEST_CASE("a case without water level or loading runs at the design's pretension reference") {
  // The product tanker's pretension reference is laden (100 %), not the former fixed 50 %.
  batch::BatchJob j;
  j.design_file = test::source_path("designs/product-tanker/design.json");
  j.options.hydro = test::source_path("designs/product-tanker/hydro");
  j.options.slow_drift = false;
  const batch::BatchSession s(j, batch::read_cases_csv("id,hs_m,tp_s,direction_deg\nswell,0.8,13,200\n", "cases.csv"));
  const batch::SeaCase& c = s.cases().front();
  CHECK_FALSE(c.water_level_m.has_value());
  CHECK_FALSE(c.loading_pct.has_value());
  const BerthCondition bc = s.runner().condition_of(c);
  CHECK(bc.loading_pct == s.design().pretension_reference.loading_pct);
  CHECK(bc.water_level_m == s.design().pretension_reference.water_level_m);
  CHECK(bc.loading_pct == 100.0);
  batch::CaseWorkspace ws;
  const batch::CaseOutcome o = s.runner().run_case(c, ws);
  CHECK(o.ok);
  REQUIRE(o.input.loading_pct.has_value());
  CHECK(*o.input.loading_pct == 100.0);
}

TEST_CASE("a database of another ship fails its condition's cases with the reason, unless forced") {
  // The product tanker (52 280 t laden) on the Withnell Bay LNG carrier's databases: refused as
  // every command refuses it (response/berth_case.hpp), kept as failed cases; forced: analysed.
  batch::BatchJob j;
  j.design_file = test::source_path("designs/product-tanker/design.json");
  j.options.hydro = test::source_path("hydro");
  j.options.slow_drift = false;
  const std::string csv = "id,hs_m,tp_s,direction_deg\nswell,0.8,13,200\n";
  const batch::BatchSession refused(j, batch::read_cases_csv(csv, "cases.csv"));
  batch::CaseWorkspace ws;
  const batch::CaseOutcome o = refused.runner().run_case(refused.cases().front(), ws);
  CHECK_FALSE(o.ok);
  CHECK(o.reason.find("differs from the design") != std::string::npos);
  CHECK(o.reason.find("--force-hydro") != std::string::npos);
  j.options.match.force = true;
  const batch::BatchSession forced(j, batch::read_cases_csv(csv, "cases.csv"));
  CHECK(forced.runner().run_case(forced.cases().front(), ws).ok);
}
