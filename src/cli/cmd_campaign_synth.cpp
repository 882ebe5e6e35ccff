// moorspec campaign synth BASE --plant CAUSE:VALUE --seed N --out FILE [--record FILE]: a synthetic
// campaign with a planted effect and simulated sampling noise (issue 8; docs/validation.md).
#include <fstream>
#include <iostream>

#include "case_args.hpp"
#include "common.hpp"
#include "moorspec/validation/synthetic.hpp"
#include "registry.hpp"

namespace moorspec::cli {
namespace {

using namespace moorspec::validation;

struct SynthArgs {
  std::string base, out, record, hydro, maxima = "element-law";
  std::vector<std::string> plants;
  std::uint64_t seed = 1;
  int repeats = 1;
  bool include_wind = false;
};

std::pair<Cause, double> parse_plant(const std::string& text) {
  const auto colon = text.find(':');
  std::string names;
  for (const auto& s : candidate_specs()) names += (names.empty() ? "" : ", ") + s.name;
  if (colon == std::string::npos)
    throw InputError("<command line>", "--plant", "expected CAUSE:VALUE (causes: " + names + "), got \"" + text + "\"");
  const auto cause = parse_cause(text.substr(0, colon));
  if (!cause) throw InputError("<command line>", "--plant", "unknown cause \"" + text.substr(0, colon) + "\" (causes: " + names + ")");
  const CandidateSpec& s = candidate_spec(*cause);
  double v = 0;
  try {
    std::size_t used = 0;
    v = std::stod(text.substr(colon + 1), &used);
    if (used != text.size() - colon - 1 || !std::isfinite(v)) throw std::invalid_argument(text);
  } catch (const std::exception&) {
    throw InputError("<command line>", "--plant", "expected a number after \"" + s.name + ":\" (" + s.parameter + ")");
  }
  if (v < s.grid.front() || v > s.grid.back())
    throw InputError("<command line>", "--plant", s.parameter + " must lie in [" + fixed(s.grid.front(), 3) + ", " +
                                                      fixed(s.grid.back(), 3) + "] (the range validate can fit)");
  return {*cause, v};
}

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<SynthArgs>();
  CLI::App* campaign = subcommand(app, "campaign", "Measured and synthetic campaigns");
  CLI::App* sub = campaign->add_subcommand("synth", "Synthetic campaign: truth model with planted effects, simulated 10-min statistics");
  sub->add_option("base", a->base, "campaign whose periods (conditions, intervals) are copied")->required();
  sub->add_option("--plant", a->plants, "CAUSE:VALUE, the truth's parameter (repeatable; none = null campaign)");
  sub->add_option("--seed", a->seed, "random seed of the sampling noise");
  sub->add_option("--repeats", a->repeats, "measure every period this many times, each with its own noise (default 1)");
  sub->add_option("--out", a->out, "write the synthetic campaign here (default: stdout)");
  sub->add_option("--record", a->record, "write what was planted here (validate never reads it)");
  sub->add_option("--hydro", a->hydro, "hydro database directory when the campaign names none");
  sub->add_flag("--include-wind-periods", a->include_wind, "also synthesise periods marked dominant_load wind");
  sub->add_option("--maxima", a->maxima, kValidationMaximaHelp);
  sub->callback([a] {
    if (a->repeats < 1 || a->repeats > 100)
      throw InputError("<command line>", "--repeats", "expected 1..100 measurements per period");
    SynthesisOptions o;
    for (const auto& p : a->plants) o.plants.push_back(parse_plant(p));
    o.seed = a->seed;
    o.repeats = a->repeats;
    o.include_wind_periods = a->include_wind;
    const Campaign base = read_campaign(a->base);
    const std::string hydro = a->hydro;  // empty: the campaign's, else the search path (CampaignModel)
    PredictionOptions po;
    po.response.linearisation.maxima = element_maxima_option(a->maxima);
    const CampaignModel model(base, hydro, po);
    SynthesisRecord record;
    const Campaign synthetic = synthesise_campaign(base, model, o, &record);
    nlohmann::json j = campaign_json(synthetic);
    if (a->out.empty()) {
      print_json(j);
    } else {
      std::ofstream f(a->out);
      if (!f) throw InputError(a->out, "", "cannot write the synthetic campaign");
      f << j.dump(1) << "\n";
    }
    if (!a->record.empty()) {
      std::ofstream f(a->record);
      if (!f) throw InputError(a->record, "", "cannot write the record");
      f << record.json().dump(1) << "\n";
    }
  });
});

}  // namespace
}  // namespace moorspec::cli
