// Synthetic campaigns with a planted effect (issue 8): "measured" statistics from a truth model
// (the baseline with one or more ModelAdjustment parameters moved), with the sampling noise of real
// 10-minute statistics SIMULATED from the truth's response: random-phase records of every line's
// tension (wave-frequency part from the complex transfer functions, so the lines of one period
// are coherent as in the ship; low-frequency part per line from its slow-drift spectrum, with
// independent phases: the LF coherence between lines is not modelled), sampled at 0.5 s as
// TERMSIM's records (eq. 6.1), cut into the period's n intervals and reduced exactly as report 5.3.2.
// The record of what was planted is returned separately: validate() never sees it.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "moorspec/validation/campaign.hpp"
#include "moorspec/validation/diagnosis.hpp"
#include "moorspec/validation/prediction.hpp"

namespace moorspec::validation {

struct SynthesisOptions {
  std::vector<std::pair<Cause, double>> plants;  ///< (cause, parameter value); empty = null campaign
  std::uint64_t seed = 1;
  double time_step_s = 0.5;        ///< record sampling (TERMSIM's 0.5 s)
  double interval_s = 600.0;       ///< 10-minute intervals
  bool include_wind_periods = false;  ///< also periods marked dominant_load wind
  /// Each chosen period is measured this many times (ids "jul21", "jul21-2", ...), each with its
  /// own sampling noise: a longer campaign at the same conditions. The sign-flip test's smallest
  /// p is about 2^-k for an effect that moves k periods, so more periods is what buys power.
  int repeats = 1;
};

/// What was planted (for the tests and the study only).
struct SynthesisRecord {
  std::vector<std::pair<Cause, double>> plants;
  std::uint64_t seed = 1;
  std::vector<std::string> periods;
  nlohmann::json json() const;
};

/// The campaign's predictable periods (with waves; not wind-dominated unless asked) with their
/// measured statistics replaced by simulated ones from the truth; reference runs are dropped.
Campaign synthesise_campaign(const Campaign& base, const CampaignModel& model, const SynthesisOptions& options,
                             SynthesisRecord* record = nullptr);

}  // namespace moorspec::validation
