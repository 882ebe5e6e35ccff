// Detection-rate study of `moorspec validate` (issue 8): synthetic campaigns from the 1996 periods
// with each candidate cause planted in turn (random strength and sign within the stated band, random
// seed), and null campaigns; counts how often validate names the planted cause first, recovers its
// parameter within the stated tolerance and shows a positive cross-validated gain, and how often a
// null campaign shows a significant cause. The emulator nodes depend on the periods only and are
// built once. Numbers go in docs/validation.md.
//
// build/study_validation_detection SEEDS_PER_CAUSE NULL_SEEDS [FIRST_SEED]   (target built on request)
#include <chrono>
#include <cstdio>
#include <iostream>
#include <random>

#include "moorspec/validation/synthetic.hpp"
#include "source_dir.hpp"

using namespace moorspec;
using namespace moorspec::validation;

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 3;
  const int nulls = argc > 2 ? std::atoi(argv[2]) : 10;
  const std::uint64_t first = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 1000;
  const std::string root = moorspec::configured_source_dir();
  const Campaign base = read_campaign(root + "/designs/withnell-bay/campaign-1996.json");
  const std::string hydro = root + "/hydro";
  const CampaignModel model(base, hydro);
  ValidationOptions vo;
  const auto t0 = std::chrono::steady_clock::now();
  // Emulator nodes from a null campaign (the nodes do not depend on the measured values).
  SynthesisOptions so;
  so.seed = first;
  const Campaign null0 = synthesise_campaign(base, model, so);
  EmulatorNodes nodes;
  validate(null0, model, vo, nullptr, &nodes);
  std::printf("emulator nodes: %d analyses, %.1f s wall\n", nodes.analyses,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  std::mt19937_64 rng(first);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int false_alarms = 0;
  double bias_sum = 0;
  for (int s = 0; s < nulls; ++s) {
    so.plants.clear();
    so.seed = first + 1 + static_cast<std::uint64_t>(s);
    const Campaign c = synthesise_campaign(base, model, so);
    const ValidationResult r = validate(c, model, vo, &nodes);
    const bool alarm = !r.diagnosis.empty() && r.diagnosis.front().significant;
    false_alarms += alarm ? 1 : 0;
    bias_sum += r.errors_baseline.max_10min.overall.bias_pct;
    std::printf("null seed %llu: top %s EV %.3f p %.3f %s; baseline bias %.2f %%\n",
                static_cast<unsigned long long>(so.seed), candidate_spec(r.diagnosis.front().cause).name.c_str(),
                r.diagnosis.front().explained_variance, r.diagnosis.front().p_value, alarm ? "ALARM" : "",
                r.errors_baseline.max_10min.overall.bias_pct);
  }
  std::printf("null: %d of %d seeds with a significant cause (false-alarm rate %.1f %%), mean bias %.2f %%\n",
              false_alarms, nulls, 100.0 * false_alarms / std::max(1, nulls), bias_sum / std::max(1, nulls));
  for (const auto& spec : candidate_specs()) {
    int named = 0, recovered = 0, gained = 0, all3 = 0;
    for (int s = 0; s < seeds; ++s) {
      // Strength: 40-100 % of the way from the baseline to a randomly chosen end of the range.
      const bool up = u(rng) < 0.5;
      const double end = up ? spec.grid.back() : spec.grid.front();
      double value = spec.baseline + (0.4 + 0.6 * u(rng)) * (end - spec.baseline);
      so.plants = {{spec.cause, value}};
      so.seed = first + 100 + static_cast<std::uint64_t>(s) + 1000 * static_cast<std::uint64_t>(spec.cause);
      Campaign c;
      try {
        c = synthesise_campaign(base, model, so);
      } catch (const std::exception& e) {
        std::printf("%s = %.3f: synthesis failed: %s\n", spec.parameter.c_str(), value, e.what());
        continue;
      }
      const ValidationResult r = validate(c, model, vo, &nodes);
      const bool n1 = !r.extension.causes.empty() && r.extension.causes.front() == spec.cause;
      const bool rec = n1 && std::abs(r.extension.parameters.front() - value) <= spec.tolerance;
      const bool g = r.gain.cross_validated_pct > 0;
      named += n1;
      recovered += rec;
      gained += g;
      all3 += n1 && rec && g;
      std::printf("%s planted %.3f seed %llu: top %s (p %.3f, est %.3f +- %.3f) CV gain %.1f %% %s\n",
                  spec.name.c_str(), value, static_cast<unsigned long long>(so.seed),
                  candidate_spec(r.diagnosis.front().cause).name.c_str(), r.diagnosis.front().p_value,
                  r.diagnosis.front().estimate, r.diagnosis.front().uncertainty, r.gain.cross_validated_pct,
                  n1 && rec && g ? "OK" : "MISS");
    }
    std::printf("SUMMARY %s: named first %d/%d, recovered within %.3f %d/%d, CV gain > 0 %d/%d, all three %d/%d\n",
                spec.name.c_str(), named, seeds, spec.tolerance, recovered, seeds, gained, seeds, all3, seeds);
    std::fflush(stdout);
  }
  std::printf("total wall %.1f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}
