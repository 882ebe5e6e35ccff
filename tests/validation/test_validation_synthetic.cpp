// Tests that hide an effect (issue 8): synthetic campaigns from the 1996 periods with each candidate
// cause planted in turn (random strength within the stated band and random seed, both drawn from a
// fixed generator so the test is reproducible), and null campaigns. validate() sees only the
// synthetic campaign; this test alone compares its answer with what was planted. The emulator
// nodes depend on the periods only and are built once (tools/study_validation_detection runs the
// full detection-rate study; its numbers are in docs/validation.md).
#include <catch2/catch.hpp>

#include <random>

#include "moorspec/validation/synthetic.hpp"
#include "test_paths.hpp"

using namespace moorspec;
using namespace moorspec::validation;

namespace {

/// The baseline's overall bias on a null synthetic campaign (sampling correction on), per seed:
/// origin not recorded; measured at most 2.6 % over seeds 11-20 (build/test_validation_synthetic
/// -s, 2026-12-25).
constexpr double kNullBaselineBiasPct = 5.0;

struct Fixture {
  Campaign base = read_campaign(test::source_path("designs/withnell-bay/campaign-1996.json"));
  CampaignModel model{base, test::source_path("hydro")};
  EmulatorNodes nodes;
  Fixture() {
    SynthesisOptions o;
    o.seed = 77;
    const Campaign c = synthesise_campaign(base, model, o);
    validate(c, model, {}, nullptr, &nodes);
  }
};
Fixture& fixture() {
  static Fixture f;
  return f;
}
}  // namespace

TEST_CASE("null synthetic campaigns: no significant cause in at least 90 % of seeds") {
  Fixture& f = fixture();
  int alarms = 0, seeds = 0;
  for (std::uint64_t seed = 11; seed <= 20; ++seed) {
    ++seeds;
    SynthesisOptions o;
    o.seed = seed;
    SynthesisRecord record;
    const Campaign c = synthesise_campaign(f.base, f.model, o, &record);
    CHECK(record.plants.empty());
    const ValidationResult r = validate(c, f.model, {}, &f.nodes);
    REQUIRE(r.periods_used == 7);
    INFO("seed " << seed << ": top " << candidate_spec(r.diagnosis.front().cause).name << " p "
                 << r.diagnosis.front().p_value);
    alarms += r.diagnosis.front().significant ? 1 : 0;
    CHECK(r.extension.causes.empty() == !r.diagnosis.front().significant);
    WARN("null seed " << seed << ": top " << candidate_spec(r.diagnosis.front().cause).name << " p "
                      << r.diagnosis.front().p_value << (r.diagnosis.front().significant ? " ALARM" : ""));
    // The sampling correction makes the baseline unbiased against its own simulated statistics.
    CHECK(std::abs(r.errors_baseline.max_10min.overall.bias_pct) < kNullBaselineBiasPct);
  }
  CHECK(alarms * 10 <= seeds);
}

namespace {

// Plants one cause (strength and seed from `rng`) and checks validate's answer against the plant.
void check_planted_cause(std::size_t ci, std::mt19937_64& rng) {
  Fixture& f = fixture();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const CandidateSpec& spec = candidate_specs()[ci];
  // Strength 60-100 % of the way from the baseline to a random end of the range validate fits
  // (trimmed where the model cannot be evaluated, e.g. a line that cannot reach its hook).
  const bool up = u(rng) < 0.5;
  REQUIRE_FALSE(f.nodes.grid[ci].empty());
  const double end = up ? f.nodes.grid[ci].back() : f.nodes.grid[ci].front();
  const double value = spec.baseline + (0.6 + 0.4 * u(rng)) * (end - spec.baseline);
  SynthesisOptions o;
  o.plants = {{spec.cause, value}};
  o.seed = 500 + static_cast<std::uint64_t>(spec.cause);
  SynthesisRecord record;
  Campaign c;
  REQUIRE_NOTHROW(c = synthesise_campaign(f.base, f.model, o, &record));
  const ValidationResult r = validate(c, f.model, {}, &f.nodes);
  INFO(spec.name << " planted " << value << ": top " << candidate_spec(r.diagnosis.front().cause).name << " p "
                 << r.diagnosis.front().p_value << " estimate " << r.diagnosis.front().estimate);
  const bool named = !r.extension.causes.empty() && r.extension.causes.front() == record.plants.front().first;
  const bool recovered = named && std::abs(r.extension.parameters.front() - record.plants.front().second) <= spec.tolerance;
  WARN(spec.name << " planted " << value << ": top " << candidate_spec(r.diagnosis.front().cause).name << " p "
                 << r.diagnosis.front().p_value << " estimate " << r.diagnosis.front().estimate << " +- "
                 << r.diagnosis.front().uncertainty << " CV gain " << r.gain.cross_validated_pct
                 << (named && recovered && r.gain.cross_validated_pct > 0 ? " OK" : " MISS"));
  CHECK(named);
  CHECK(recovered);
  CHECK(r.gain.cross_validated_pct > 0);
}

// Not testable on the 7 periods as measured (docs/validation.md, measured there): a loading offset
// moves only the periods it does not clamp at 0 or 100 % (4 of 7 for a positive offset), and the
// sign-flip test cannot go below about 2^-k for an effect on k periods (p = 0.0625 measured), so
// loading is tested below on a campaign with every period measured twice; the slow-drift factor's
// whole range moves the group maxima by less than the sampling noise (tested below as a limit).
bool tested_separately(Cause c) { return c == Cause::loading || c == Cause::slow_drift || c == Cause::wind; }

}  // namespace

TEST_CASE("each planted cause is named first, recovered within its tolerance, with a cross-validated gain") {
  std::mt19937_64 rng(2026);
  for (std::size_t ci = 0; ci < candidate_specs().size(); ++ci) {
    if (tested_separately(candidate_specs()[ci].cause)) {
      rng.discard(2);  // keep the other causes' draws as they were
      continue;
    }
    check_planted_cause(ci, rng);
  }
}

namespace {

// Plants `cause` in campaigns with each of the 7 periods measured twice (14 periods, independent
// noise), five seeds, strength and sign drawn as above; returns how many pass all three checks.
// `upper_only`: strengths towards the upper end of the range only (see the wind case below).
int found_with_repeats(Cause cause, std::uint64_t rng_seed, std::uint64_t seed_base, bool upper_only = false) {
  Fixture& f = fixture();
  const std::size_t ci = static_cast<std::size_t>(cause);
  const CandidateSpec& spec = candidate_specs()[ci];
  REQUIRE(spec.cause == cause);
  REQUIRE_FALSE(f.nodes.grid[ci].empty());
  std::mt19937_64 rng(rng_seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int found = 0;
  for (int s = 0; s < 5; ++s) {
    const bool upper = u(rng) < 0.5 || upper_only;
    const double end = upper ? f.nodes.grid[ci].back() : f.nodes.grid[ci].front();
    const double value = spec.baseline + (0.6 + 0.4 * u(rng)) * (end - spec.baseline);
    SynthesisOptions o;
    o.plants = {{spec.cause, value}};
    o.seed = seed_base + static_cast<std::uint64_t>(s);
    o.repeats = 2;
    SynthesisRecord record;
    const Campaign c = synthesise_campaign(f.base, f.model, o, &record);
    REQUIRE(record.periods.size() == 14);
    const ValidationResult r = validate(c, f.model);  // predictions are kept by the model: cheap
    REQUIRE(r.periods_used == 14);
    const bool named = !r.extension.causes.empty() && r.extension.causes.front() == cause;
    const bool recovered = named && std::abs(r.extension.parameters.front() - value) <= spec.tolerance;
    const bool ok = named && recovered && r.gain.cross_validated_pct > 0;
    WARN(spec.name << " x2 planted " << value << ": top " << candidate_spec(r.diagnosis.front().cause).name << " p "
                   << r.diagnosis.front().p_value << " estimate " << r.diagnosis.front().estimate << " +- "
                   << r.diagnosis.front().uncertainty << " CV gain " << r.gain.cross_validated_pct
                   << (ok ? " OK" : " MISS"));
    found += ok ? 1 : 0;
  }
  return found;
}

}  // namespace

// Loading, with every period measured twice: the effect now moves 8 or more periods. The
// requirement, fixed before the run, is all three checks in at least 4 of the 5 seeds.
TEST_CASE("a planted loading offset is found when every period is measured twice") {
  CHECK(found_with_repeats(Cause::loading, 8, 900) >= 4);
}

// Wind (issue 11 loads): the recorded wind of 5 of the 7 periods (2-7.4 m/s) enters the
// predictions; a wind-speed factor at the berth moves only those, so it is tested like loading.
// The first requirement (both directions, 4 of 5 seeds) found 3: the two misses were reductions
// (factor 0.13 and 0.05), and the limit case below shows why. Increases are tested here.
TEST_CASE("a planted wind-speed increase is found when every period is measured twice") {
  CHECK(found_with_repeats(Cause::wind, 11, 950, true) >= 4);
}

// A reduction of the recorded wind, measured as a limit: at 2-7.4 m/s the mean wind load and the
// gusts are small beside the swell, so even removing the wind (factor 0) moves the group maxima by
// about the pooled sampling standard error of these periods, while raising it 1.5 x or more is far
// above it (the load grows as the speed squared). When a model change makes the recorded wind
// matter more, the first check fails and reductions belong in the detection test above.
TEST_CASE("removing the recorded wind is at the sampling noise of these periods, raising it is not") {
  Fixture& f = fixture();
  const std::size_t ci = static_cast<std::size_t>(Cause::wind);
  REQUIRE(candidate_specs()[ci].cause == Cause::wind);
  SynthesisOptions o;
  o.seed = 77;
  const Campaign null_campaign = synthesise_campaign(f.base, f.model, o);
  REQUIRE(f.nodes.grid[ci].size() == 7);
  for (std::size_t k = 0; k < f.nodes.grid[ci].size(); ++k) {
    const double factor = f.nodes.grid[ci][k];
    if (factor == 1.0) continue;
    double change = 0;
    const double snr = signal_to_noise(null_campaign, f.nodes, ci, k, &change);
    INFO("wind_speed_factor " << factor << ": signal-to-noise " << snr << ", max change " << 100 * change << " %");
    if (factor < 1.0) CHECK(snr < 2.0);
    if (factor >= 1.5) CHECK(snr > 5.0);
  }
}

// Slow drift, measured as a limit: at the campaign's swell heights (0.24-0.31 m) the low-frequency
// line-force variance is a tiny fraction of the wave-frequency one, so even the factor's range ends
// (0 and 4) move the group maxima by less than one pooled sampling standard error. A planted
// slow-drift factor therefore cannot be found on these periods at any strength; when this starts to
// fail (e.g. a model change makes low-frequency motion matter), slow drift belongs in the detection
// test above.
TEST_CASE("slow drift is below the sampling noise of these periods over its whole range") {
  Fixture& f = fixture();
  const std::size_t ci = static_cast<std::size_t>(Cause::slow_drift);
  REQUIRE(candidate_specs()[ci].cause == Cause::slow_drift);
  SynthesisOptions o;
  o.seed = 77;
  const Campaign null_campaign = synthesise_campaign(f.base, f.model, o);
  REQUIRE_FALSE(f.nodes.grid[ci].empty());
  for (std::size_t k = 0; k < f.nodes.grid[ci].size(); ++k) {
    double change = 0;
    const double snr = signal_to_noise(null_campaign, f.nodes, ci, k, &change);
    INFO("slow_drift_factor " << f.nodes.grid[ci][k] << ": signal-to-noise " << snr << ", max change "
                              << 100 * change << " %");
    CHECK(snr < 1.0);
  }
  // The measure itself sees the causes that are found: every detected cause's range end is far
  // above the noise (shoaling 0.6 .. 1.4).
  const std::size_t si = static_cast<std::size_t>(Cause::shoaling);
  CHECK(signal_to_noise(null_campaign, f.nodes, si, 0) > 10.0);
  CHECK(signal_to_noise(null_campaign, f.nodes, si, f.nodes.grid[si].size() - 1) > 10.0);
}

