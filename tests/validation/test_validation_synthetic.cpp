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
    CHECK(std::abs(r.errors_baseline.max_10min.overall.bias_pct) < 5.0);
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

// Known misses (issue 8 stays open on them, docs/validation.md): a loading offset cannot move the
// laden periods and its residual pattern is nearly uniform in sign, so with 7 periods the sign-flip
// test bottoms out at p = 0.0625; a slow-drift factor is invisible at these swell heights.
bool known_miss(Cause c) { return c == Cause::loading || c == Cause::slow_drift; }

}  // namespace

TEST_CASE("each planted cause is named first, recovered within its tolerance, with a cross-validated gain") {
  std::mt19937_64 rng(2026);
  for (std::size_t ci = 0; ci < candidate_specs().size(); ++ci) {
    if (known_miss(candidate_specs()[ci].cause)) {
      rng.discard(2);  // keep the other causes' draws as they were
      continue;
    }
    check_planted_cause(ci, rng);
  }
}

// Runs and reports the known misses without failing the suite ([!mayfail]); when one of them
// starts passing, move it into the test above.
TEST_CASE("planted loading offset and slow-drift factor (known misses)", "[!mayfail]") {
  std::mt19937_64 rng(2026);
  for (std::size_t ci = 0; ci < candidate_specs().size(); ++ci) {
    if (!known_miss(candidate_specs()[ci].cause)) {
      rng.discard(2);
      continue;
    }
    check_planted_cause(ci, rng);
  }
}
