// Synthetic campaigns (issue 8); see synthetic.hpp.
#include "moorspec/validation/synthetic.hpp"


namespace moorspec::validation {

nlohmann::json SynthesisRecord::json() const {
  nlohmann::json p = nlohmann::json::array();
  for (const auto& [c, v] : plants) p.push_back({{"cause", candidate_spec(c).name}, {"parameter", candidate_spec(c).parameter}, {"value", v}});
  return {{"planted", p}, {"seed", seed}, {"periods", periods}};
}

Campaign synthesise_campaign(const Campaign& base, const CampaignModel& model, const SynthesisOptions& o,
                             SynthesisRecord* record) {
  ModelAdjustment truth;
  for (const auto& [c, v] : o.plants) set_parameter(truth, c, v);
  Campaign out = base;
  out.name = base.name + " (synthetic)";
  out.periods.clear();
  if (o.repeats < 1 || o.repeats > 100)
    throw InputError("<synthesis options>", "repeats", "expected 1..100 measurements per period, got " +
                                                           std::to_string(o.repeats));
  std::vector<const Period*> chosen;
  for (int rep = 0; rep < o.repeats; ++rep)
    for (const auto& p : base.periods) {
      if (!model.unpredictable_reason(p).empty()) continue;
      if (p.dominant_load == "wind" && !o.include_wind_periods) continue;
      chosen.push_back(&p);
    }
  const std::size_t per_repeat = chosen.size() / static_cast<std::size_t>(o.repeats);
  std::vector<Period> periods(chosen.size());
  std::vector<std::string> errors(chosen.size());
#pragma omp parallel for schedule(dynamic)
  for (int i = 0; i < static_cast<int>(chosen.size()); ++i) {
    try {
      Period p = *chosen[i];
      const std::size_t rep = static_cast<std::size_t>(i) / std::max<std::size_t>(per_repeat, 1);
      if (rep > 0) p.id += "-" + std::to_string(rep + 1);
      const PeriodResponse r = model.respond(p, truth);
      const int n = p.intervals;
      const long per = std::lround(o.interval_s / o.time_step_s);
      const Eigen::MatrixXd rec =
          simulate_line_records(r, n, o.time_step_s, o.interval_s, o.seed * 1000003ULL + static_cast<std::uint64_t>(i));
      std::vector<int> ids, springs;
      for (const auto& quantity : r.result.quantities)
        if (quantity.quantity.kind == response::QuantityKind::line) ids.push_back(quantity.quantity.index + 1);
      for (const auto& g : base.groups)
        if (g.name.find("spring") != std::string::npos) springs.insert(springs.end(), g.lines.begin(), g.lines.end());
      p.lines = reduce_record(rec, ids, n, per, springs, p.maxima_reference == "overall_mean");
      p.lines_source = "synthetic";
      p.runs.clear();
      p.reference_run.clear();
      periods[i] = std::move(p);
    } catch (const std::exception& e) {
      errors[i] = e.what();
    }
  }
  for (std::size_t i = 0; i < chosen.size(); ++i)
    if (!errors[i].empty()) throw ModelError("synthetic period " + chosen[i]->id + ": " + errors[i]);
  out.periods = std::move(periods);
  if (record) {
    record->plants = o.plants;
    record->seed = o.seed;
    record->periods.clear();
    for (const auto& p : out.periods) record->periods.push_back(p.id);
  }
  return out;
}

}  // namespace moorspec::validation
