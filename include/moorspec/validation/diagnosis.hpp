// What the model gets wrong, and why (issue 8): predict every period of a measured campaign,
// compare per line group (Appendix I style), test the residuals against every candidate cause,
// fit the winning model extension and measure its gain, in-sample and cross-validated.
//
// Residuals are log ratios r = ln(predicted / measured) of the group's 10-minute mean maxima (eq.
// 6.1: the mean over the intervals of max - avg), one unit per period x line group, weighted by
// the inverse of its sampling variance (std of the maxima / sqrt(n) relative to their mean, report
// Appendix F). Method and its verification: docs/validation.md.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "moorspec/validation/campaign.hpp"
#include "moorspec/validation/prediction.hpp"

namespace moorspec::validation {

/// The candidate causes (each one parameter of ModelAdjustment).
enum class Cause {
  loading,           ///< loading condition: mass, draft, inertia, fairlead heights, database
  water_level,       ///< water level: line angles
  direction,         ///< mean wave direction at the berth (offset from the buoy's)
  spreading,         ///< directional spreading width at the berth (factor on the buoy's)
  shoaling,          ///< wave height at the berth (factor on the buoy's Hs)
  period,            ///< peak period / spectral shape (factor on Tp)
  line_stiffness,    ///< tail characteristic (factor on the tail strain)
  pretension,        ///< pretension (factor on every target)
  roll_damping,      ///< viscous roll damping (factor)
  sway_yaw_damping,  ///< extra sway/yaw viscous damping (fraction of critical)
  slow_drift,        ///< low-frequency (slow-drift) effects (factor on the LF response std)
  wind,              ///< wind load at the berth (factor on the recorded wind speed)
};

struct CandidateSpec {
  Cause cause;
  std::string name;        ///< "direction" (the --plant and JSON name)
  std::string parameter;   ///< "direction_offset_deg"
  std::string extension;   ///< what the extension changes, one line
  double baseline = 0;     ///< the parameter's value in the baseline model
  std::vector<double> grid;  ///< emulator nodes (contains the baseline), also the fit's bounds
  double tolerance = 0;    ///< stated recovery tolerance of the synthetic tests [parameter unit]
};

const std::vector<CandidateSpec>& candidate_specs();
const CandidateSpec& candidate_spec(Cause cause);
/// "direction" -> Cause; nullopt for an unknown name.
std::optional<Cause> parse_cause(const std::string& name);
void set_parameter(ModelAdjustment& adjustment, Cause cause, double value);
double get_parameter(const ModelAdjustment& adjustment, Cause cause);

struct ValidationOptions {
  PredictionOptions prediction;
  double alpha = 0.05;              ///< family-wise significance level
  int max_sign_flips = 4096;        ///< exact enumeration of the 2^P flips when 2^P <= this, else random
  std::uint64_t seed = 1;           ///< for random sign flips
  bool include_wind_periods = false;  ///< use periods marked dominant_load "wind" in the diagnosis
  int grid_refinement = 400;        ///< fine points of the emulator scan over each candidate's range
  std::function<void(const std::string&)> progress;  ///< progress lines (CLI: stderr)
};

struct ErrorMetrics {
  int count = 0;                       ///< units (period x group) compared
  double mean_abs_pct = kMissing;      ///< mean |pred/meas - 1| [%]
  double bias_pct = kMissing;          ///< exp(mean ln(pred/meas)) - 1 [%]
  double rms_log = kMissing;           ///< sqrt(mean ln(pred/meas)^2) [-]
};

struct ErrorTable {
  ErrorMetrics overall;
  std::vector<std::pair<std::string, ErrorMetrics>> per_group;    ///< line group name
  std::vector<std::pair<std::string, ErrorMetrics>> per_loading;  ///< "0 %", "100 %", ...
};

struct Errors {
  ErrorTable max_10min;  ///< 10-minute mean maxima (the diagnosed statistic)
  ErrorTable max_3h;     ///< 3-hour expected maxima
};

/// Appendix-I style row [N]; NaN where absent.
struct GroupComparison {
  std::string group;
  int lines_measured = 0, lines_missing = 0;
  double measured_10min_N = kMissing, predicted_10min_N = kMissing, extended_10min_N = kMissing;
  double reference_10min_N = kMissing;        ///< TERMSIM reference run (Appendix G), group mean
  double moorspec_on_reference_10min_N = kMissing;  ///< moorspec on the reference run's inputs
  double measured_3h_N = kMissing, predicted_3h_N = kMissing, extended_3h_N = kMissing;
  double reference_3h_N = kMissing, moorspec_on_reference_3h_N = kMissing;
};

struct LineComparison {
  int id = 0;
  std::string group;
  double measured_10min_N = kMissing, predicted_10min_N = kMissing, reference_10min_N = kMissing;
  double measured_3h_N = kMissing, predicted_3h_N = kMissing, reference_3h_N = kMissing;
};

struct PeriodReport {
  std::string id, category;
  std::string status;  ///< "used" (diagnosed), "compared" (predicted, not diagnosed), "skipped"
  std::string reason;  ///< why not used
  double loading_pct = 0, water_level_m = 0;
  std::string reference_run;
  std::vector<GroupComparison> groups;
  std::vector<LineComparison> lines;
  int missing_values = 0;  ///< measured line values absent (skipped, counted)
  Diagnostics warnings;    ///< the period's predictions' (response chain) and reference_inputs_failed
};

struct CandidateResult {
  Cause cause;
  double explained_variance = 0;   ///< 1 - RSS(fit)/RSS(baseline), weighted, in-sample [-]
  double p_value = 1;              ///< family-wise adjusted (max-statistic sign-flip test) [-]
  bool significant = false;        ///< p < alpha and a positive cross-validated gain
  double estimate = 0;             ///< fitted parameter
  double uncertainty = 0;          ///< jackknife (leave-one-period-out) standard error
  double cross_validated_gain_pct = 0;  ///< 100 (1 - RSS_loo / RSS_baseline)
  bool at_bound = false;           ///< the estimate sits on the emulator range's edge
  std::vector<double> leave_one_out_estimates;
};

struct Extension {
  std::vector<Cause> causes;            ///< empty: nothing significant, the baseline stands
  std::vector<double> parameters, uncertainty;
  double parameter_correlation = 0;     ///< two causes: jackknife correlation of the estimates
  std::string decision;                 ///< how the number of causes was decided
  double emulator_error_log = 0;        ///< max |ln direct - ln emulated| at the estimate [-]
  ModelAdjustment adjustment;
};

struct Gain {
  double in_sample_pct = 0;         ///< 100 (1 - RSS_extended / RSS_baseline), weighted log ratios
  double cross_validated_pct = 0;   ///< same with leave-one-period-out predictions
  std::vector<std::pair<std::string, std::pair<double, double>>> per_group;  ///< (in-sample, CV) [%]
};

struct ValidationResult {
  std::string campaign;
  std::vector<PeriodReport> periods;
  int periods_used = 0;
  int sign_flips = 0;                 ///< randomisation count (exact when 2^P)
  bool exact_test = false;
  Errors errors_baseline, errors_extended, errors_cross_validated, errors_reference;
  std::vector<CandidateResult> diagnosis;  ///< ranked by explained variance
  std::vector<std::pair<std::pair<Cause, Cause>, double>> confounded;  ///< sensitivity correlation > 0.9
  Extension extension;
  Gain gain;
  Diagnostics warnings;  ///< the emulator's (candidate_range_trimmed, candidate_left_out), extension_failed
  double wall_time_s = 0;
  int predictions = 0;                ///< response analyses run
};

/// Predictions at every candidate's emulator nodes for the used periods of a campaign: depends on
/// the periods' conditions only, not on the measured values, so campaigns with the same periods
/// (synthetic ones made from a base campaign) can share it. `fingerprint` guards the reuse.
struct EmulatorNodes {
  std::string fingerprint;
  std::vector<std::string> period_ids;          ///< the used periods, in campaign order
  std::vector<std::vector<double>> grid;        ///< per candidate (candidate_specs order), after trimming
  /// predictions[candidate][node][used period]
  std::vector<std::vector<std::vector<PeriodPrediction>>> predictions;
  Diagnostics warnings;  ///< candidate_range_trimmed, candidate_left_out
  int analyses = 0;
};

/// How far a candidate's emulator node moves the predictions, in units of the campaign's sampling
/// noise: sqrt(sum over period x group units of (ln pred(node) - ln pred(baseline))^2 / se^2), se
/// the relative standard error of the unit's measured group-mean maximum (std / mean of the maxima
/// / sqrt(n), lines of a group fully correlated, as validate weighs them) [-]. Below about 1 no
/// test on this campaign can see the cause at that strength. `max_change_log`: the largest
/// |ln pred(node) - ln pred(baseline)| of a unit [-]. Periods of `nodes` missing from `measured`
/// (or without max_std) are left out.
double signal_to_noise(const Campaign& measured, const EmulatorNodes& nodes, std::size_t candidate, std::size_t node,
                       double* max_change_log = nullptr);

/// The whole workflow. InputError when the campaign has fewer than 3 usable periods (a 1-parameter
/// fit with leave-one-out needs 3), or its design/database is missing.
/// `reuse`: emulator nodes of a campaign with the same periods (ModelError if the fingerprint
/// differs); `keep`: receives this run's nodes.
ValidationResult validate(const Campaign& campaign, const std::string& default_hydro,
                          const ValidationOptions& options = {}, const EmulatorNodes* reuse = nullptr,
                          EmulatorNodes* keep = nullptr);
/// The same with an existing model (its design, database and sampling-correction caches are
/// shared: campaigns with the same design and periods, e.g. synthetic ones from one base).
ValidationResult validate(const Campaign& campaign, const CampaignModel& model, const ValidationOptions& options = {},
                          const EmulatorNodes* reuse = nullptr, EmulatorNodes* keep = nullptr);

/// Predictions of another campaign's periods with a fitted extension (errors where it has
/// measurements). Same report type; its diagnosis and extension are left empty.
ValidationResult predict_campaign(const Campaign& other, const Extension& extension, const std::string& default_hydro,
                                  const ValidationOptions& options = {});

nlohmann::json validation_json(const ValidationResult& result, const std::string& force_unit = "t");
/// Errors and per-group rows only (for --predict).
nlohmann::json predictions_json(const ValidationResult& result, const std::string& force_unit = "t");

}  // namespace moorspec::validation
