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

TEST_CASE("null synthetic campaigns: no significant cause") {
  Fixture& f = fixture();
  for (std::uint64_t seed : {11u, 12u}) {
    SynthesisOptions o;
    o.seed = seed;
    SynthesisRecord record;
    const Campaign c = synthesise_campaign(f.base, f.model, o, &record);
    CHECK(record.plants.empty());
    const ValidationResult r = validate(c, f.model, {}, &f.nodes);
    REQUIRE(r.periods_used == 7);
    INFO("seed " << seed << ": top " << candidate_spec(r.diagnosis.front().cause).name << " p "
                 << r.diagnosis.front().p_value);
    CHECK_FALSE(r.diagnosis.front().significant);
    CHECK(r.extension.causes.empty());
    // The sampling correction makes the baseline unbiased against its own simulated statistics.
    CHECK(std::abs(r.errors_baseline.max_10min.overall.bias_pct) < 5.0);
  }
}

TEST_CASE("each planted cause is named first, recovered within its tolerance, with a cross-validated gain") {
  Fixture& f = fixture();
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const auto& spec : candidate_specs()) {
    // Strength 60-100 % of the way from the baseline to a random end of the fitted range.
    const bool up = u(rng) < 0.5;
    const double end = up ? spec.grid.back() : spec.grid.front();
    const double value = spec.baseline + (0.6 + 0.4 * u(rng)) * (end - spec.baseline);
    SynthesisOptions o;
    o.plants = {{spec.cause, value}};
    o.seed = 500 + static_cast<std::uint64_t>(spec.cause);
    SynthesisRecord record;
    const Campaign c = synthesise_campaign(f.base, f.model, o, &record);
    const ValidationResult r = validate(c, f.model, {}, &f.nodes);
    INFO(spec.name << " planted " << value << ": top " << candidate_spec(r.diagnosis.front().cause).name << " p "
                   << r.diagnosis.front().p_value << " estimate " << r.diagnosis.front().estimate);
    REQUIRE_FALSE(r.extension.causes.empty());
    CHECK(r.extension.causes.front() == record.plants.front().first);
    CHECK(std::abs(r.extension.parameters.front() - record.plants.front().second) <= spec.tolerance);
    CHECK(r.gain.cross_validated_pct > 0);
  }
}
