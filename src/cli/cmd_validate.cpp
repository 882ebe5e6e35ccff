// moorspec validate CAMPAIGN [--predict OTHER] [--json]: what the model gets wrong against a
// measured campaign, the cause, the fitted extension and its gain (issue 8; docs/validation.md).
#include <iostream>

#include "case_args.hpp"
#include "common.hpp"
#include "moorspec/validation/diagnosis.hpp"
#include "moorspec/batch/progress.hpp"
#include "registry.hpp"

namespace moorspec::cli {
namespace {

using namespace moorspec::validation;

struct ValidateArgs {
  std::string campaign, predict, hydro, maxima = "element-law";
  bool json = false, include_wind = false, quiet = false, progress = false;
  double alpha = 0.05;
};

std::string t_or_dash(double v) { return present(v) ? fixed(units::N_to_tonnef(v), 2) : std::string("-"); }

void print_errors(const std::string& title, const ErrorTable& t) {
  std::cout << title << "\n  overall: n " << t.overall.count << ", mean |err| " << fixed(t.overall.mean_abs_pct, 1)
            << " %, bias " << fixed(t.overall.bias_pct, 1) << " %, rms ln " << fixed(t.overall.rms_log, 3) << "\n";
  for (const auto& [g, m] : t.per_group)
    std::cout << "  " << std::left << std::setw(12) << g << std::right << " n " << std::setw(2) << m.count
              << "  mean |err| " << std::setw(6) << fixed(m.mean_abs_pct, 1) << " %  bias " << std::setw(6)
              << fixed(m.bias_pct, 1) << " %  rms ln " << fixed(m.rms_log, 3) << "\n";
  for (const auto& [g, m] : t.per_loading)
    std::cout << "  loading " << std::left << std::setw(6) << g << std::right << " n " << std::setw(2) << m.count
              << "  mean |err| " << std::setw(6) << fixed(m.mean_abs_pct, 1) << " %  bias " << std::setw(6)
              << fixed(m.bias_pct, 1) << " %\n";
}

void print_periods(const ValidationResult& r) {
  for (const auto& p : r.periods) {
    std::cout << "\nperiod " << p.id << " (" << p.category << ", loading " << fixed(p.loading_pct, 0) << " %, water level "
              << fixed(p.water_level_m, 2) << " m): " << p.status << (p.reason.empty() ? "" : " - " + p.reason) << "\n";
    if (p.status == "skipped") continue;
    std::cout << "  10-min mean maxima [t]   measured  predicted   diff %  extended   TERMSIM  moorspec@TERMSIM inputs\n";
    for (const auto& g : p.groups) {
      const double d = present(g.measured_10min_N) && present(g.predicted_10min_N)
                           ? 100 * (g.predicted_10min_N / g.measured_10min_N - 1)
                           : kMissing;
      std::cout << "  " << std::left << std::setw(22) << g.group << std::right << std::setw(10)
                << t_or_dash(g.measured_10min_N) << std::setw(11) << t_or_dash(g.predicted_10min_N) << std::setw(9)
                << (present(d) ? fixed(d, 1) : "-") << std::setw(10) << t_or_dash(g.extended_10min_N) << std::setw(10)
                << t_or_dash(g.reference_10min_N) << std::setw(12) << t_or_dash(g.moorspec_on_reference_10min_N) << "\n";
    }
  }
}

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<ValidateArgs>();
  CLI::App* sub = app.add_subcommand("validate", "Compare with a measured campaign, diagnose the cause, fit and score a model extension");
  sub->add_option("campaign", a->campaign, "campaign file (JSON, docs/validation.md)")->required();
  sub->add_option("--predict", a->predict, "apply the fitted extension to the periods of another campaign file");
  sub->add_option("--hydro", a->hydro, "hydro database directory when the campaign names none (default: MOORSPEC_HYDRO, else the design file's \"hydro\" field, else <prefix>/share/moorspec/hydro)");
  sub->add_option("--alpha", a->alpha, "family-wise significance level (default 0.05)");
  sub->add_flag("--include-wind-periods", a->include_wind, "diagnose periods marked dominant_load wind too");
  sub->add_option("--maxima", a->maxima, kValidationMaximaHelp);
  sub->add_flag("--json", a->json, "print one JSON object (units in the keys)");
  sub->add_flag("--quiet", a->quiet, "no progress on stderr");
  sub->add_flag("--progress", a->progress, "progress on stderr even when it is not a terminal");
  sub->callback([a] {
    if (!(a->alpha > 0 && a->alpha < 1)) throw InputError("<command line>", "--alpha", "expected a level in (0, 1)");
    const response::ElementMaxima maxima = element_maxima_option(a->maxima);
    const Campaign c = read_campaign(a->campaign);
    std::optional<Campaign> other;
    if (!a->predict.empty()) other = read_campaign(a->predict);
    const std::string hydro = a->hydro;  // empty: the campaign's, else the search path (CampaignModel)
    ValidationOptions o;
    o.alpha = a->alpha;
    o.include_wind_periods = a->include_wind;
    o.prediction.response.linearisation.maxima = maxima;
    if (batch::progress_enabled(a->quiet, a->progress)) o.progress = [](const std::string& s) { std::cerr << s << std::endl; };
    const ValidationResult r = validate(c, hydro, o);
    std::optional<ValidationResult> pr;
    if (other) pr = predict_campaign(*other, r.extension, hydro, o);
    if (a->json) {
      nlohmann::json j = validation_json(r);
      j["kind"] = "validate";  // for `moorspec report`
      j["line_maxima"] = a->maxima;
      if (pr) j["predictions"] = predictions_json(*pr);
      print_json(j);
      return;
    }
    std::cout << "campaign: " << r.campaign << "\n" << r.periods_used << " periods diagnosed\n";
    print_periods(r);
    std::cout << "\n";
    print_errors("errors of the baseline (10-min mean maxima)", r.errors_baseline.max_10min);
    print_errors("errors of TERMSIM's reference runs (10-min mean maxima)", r.errors_reference.max_10min);
    std::cout << "\ndiagnosis (" << r.sign_flips << (r.exact_test ? " exact" : " random")
              << " sign flips, family-wise p):\n";
    for (const auto& d : r.diagnosis) {
      const CandidateSpec& s = candidate_spec(d.cause);
      std::cout << "  " << std::left << std::setw(17) << s.name << std::right << " explained " << std::setw(6)
                << fixed(100 * d.explained_variance, 1) << " %  p " << fixed(d.p_value, 3) << "  CV gain " << std::setw(7)
                << fixed(d.cross_validated_gain_pct, 1) << " %  " << s.parameter << " = " << fixed(d.estimate, 3)
                << " +- " << fixed(d.uncertainty, 3) << (d.at_bound ? " (at range bound)" : "")
                << (d.significant ? "  SIGNIFICANT" : "") << "\n";
    }
    for (const auto& [pair, corr] : r.confounded)
      std::cout << "  cannot be told apart: " << candidate_spec(pair.first).name << " and "
                << candidate_spec(pair.second).name << " (sensitivity correlation " << fixed(corr, 2) << ")\n";
    std::cout << "\nextension: " << r.extension.decision << "\n";
    for (std::size_t k = 0; k < r.extension.causes.size(); ++k)
      std::cout << "  " << candidate_spec(r.extension.causes[k]).parameter << " = " << fixed(r.extension.parameters[k], 3)
                << " +- " << fixed(r.extension.uncertainty[k], 3) << "\n";
    std::cout << "gain: in-sample " << fixed(r.gain.in_sample_pct, 1) << " %, cross-validated "
              << fixed(r.gain.cross_validated_pct, 1) << " %\n";
    print_errors("errors of the extended model (10-min mean maxima)", r.errors_extended.max_10min);
    if (pr) {
      std::cout << "\npredictions for " << pr->campaign << " with the extension:\n";
      print_periods(*pr);
      print_errors("errors on " + pr->campaign, pr->errors_extended.max_10min);
    }
    for (const auto& w : messages(r.warnings)) std::cout << "warning: " << w << "\n";
    std::cout << "wall time " << fixed(r.wall_time_s, 1) << " s, " << r.predictions << " response analyses\n";
  });
});

}  // namespace
}  // namespace moorspec::cli
