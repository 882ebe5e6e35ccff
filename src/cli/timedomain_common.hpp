// Shared by `simulate` and `compare`: the sea-state, berth-condition and database options of
// `response` (the same names and meanings), and the JSON of time-domain statistics in the keys of
// `response` where the quantity is the same.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "case_request.hpp"
#include "common.hpp"
#include "moorspec/timedomain/simulation.hpp"

namespace moorspec::cli {

struct CaseArgs {
  std::string design, hydro, sea;
  double water_level_m = 0.0, loading_pct = 50.0;
  double hs_m = 0, tp_s = 0, gamma = 3.3, direction_deg = 180.0;
  std::string spreading = "none";
  std::string hydrostatics = "design";
  std::string slow_drift = "auto";
  double lf_damping_pct = 0.0;
  bool no_drift = false, json = false, force_hydro = false;
};

/// Adds the options of `moorspec response` (same names, same help) to `sub`.
inline void add_case_options(CLI::App* sub, CaseArgs& a) {
  sub->add_option("design", a.design, "berth design file (JSON)")->required();
  sub->add_option("--hydro", a.hydro, kHydroHelp);
  sub->add_flag("--force-hydro", a.force_hydro, kForceHydroHelp);
  sub->add_option("--sea", a.sea, "sea-state JSON file (docs/waves-and-statistics.md)");
  sub->add_option("--hs", a.hs_m, "single system: significant wave height [m]");
  sub->add_option("--tp", a.tp_s, "single system: peak period [s]");
  sub->add_option("--gamma", a.gamma, "single system: JONSWAP gamma [-] (1 = Pierson-Moskowitz)");
  sub->add_option("--direction", a.direction_deg, "single system: direction waves travel to, relative to the ship [deg] (head-on 180)");
  sub->add_option("--spreading", a.spreading, "single system: none | two-direction:D | cos2s:S[:N] | cosn:N[:N] | wrapped-normal:SIG[:N]");
  sub->add_option("--water-level", a.water_level_m, "water level relative to chart datum [m]");
  sub->add_option("--loading", a.loading_pct, "loading condition [%]: 0 ballast .. 100 laden");
  sub->add_option("--hydrostatics", a.hydrostatics, "design | database (default design)");
  sub->add_option("--lf-damping-pct", a.lf_damping_pct, "extra low-frequency damping in surge, sway, yaw [% critical] (frequency domain only)");
  sub->add_flag("--no-drift", a.no_drift, "omit the second-order slow drift");
  sub->add_option("--slow-drift", a.slow_drift, "auto | newman | qtf: slow-drift force spectrum of the frequency domain "
                                                "(the time domain uses Newman)");
  sub->add_flag("--json", a.json, "print one JSON object (units in the keys)");
}

/// Validates the options as `response` does and builds the sea state.
inline waves::DirectionalSeaState case_sea_state(const CaseArgs& a, CLI::App* sub) {
  const bool parametric = sub->count("--hs") > 0 || sub->count("--tp") > 0;
  if (a.sea.empty() == !parametric)
    throw InputError("<command line>", "--sea", "give either --sea FILE or --hs, --tp (--gamma, --direction, --spreading)");
  if (parametric && (sub->count("--hs") == 0 || sub->count("--tp") == 0))
    throw InputError("<command line>", sub->count("--hs") ? "--tp" : "--hs", "both --hs [m] and --tp [s] are required");
  if (a.hydrostatics != "design" && a.hydrostatics != "database")
    throw InputError("<command line>", "--hydrostatics", "expected design or database, got \"" + a.hydrostatics + "\"");
  if (a.slow_drift != "auto" && a.slow_drift != "newman" && a.slow_drift != "qtf")
    throw InputError("<command line>", "--slow-drift", "expected auto, newman or qtf, got \"" + a.slow_drift + "\"");
  if (!(a.lf_damping_pct >= 0 && a.lf_damping_pct <= 100))
    throw InputError("<command line>", "--lf-damping-pct", "expected a percentage in [0, 100]");
  return parametric ? waves::sea_state_from_parameters(a.hs_m, a.tp_s, a.gamma, a.direction_deg, a.spreading)
                    : waves::read_sea_state_file(a.sea);
}

inline response::ResponseOptions case_response_options(const CaseArgs& a) {
  response::ResponseOptions o;
  o.system.hydrostatics = a.hydrostatics == "database" ? response::HydrostaticsSource::database
                                                       : response::HydrostaticsSource::design;
  o.low_frequency = !a.no_drift;
  o.drift.extra_damping_ratio = a.lf_damping_pct / 100.0;
  o.drift.slow_drift_method = a.slow_drift == "newman" ? response::SlowDriftMethod::newman
                              : a.slow_drift == "qtf"  ? response::SlowDriftMethod::full_qtf
                                                       : response::SlowDriftMethod::automatic;
  return o;
}

/// The case (response::prepare_case, the hydro search path of `response`). The berth condition is
/// always the options' (defaults: water level 0 m, loading 50 %), not the design's pretension
/// reference; a database is required.
inline response::BerthCase prepare_berth_case(const CaseArgs& a, const CLI::App& sub) {
  response::CaseRequest r = case_request(sub, a.design, a.water_level_m, a.loading_pct, a.hydro, a.force_hydro, true);
  r.water_level_m = a.water_level_m;
  r.loading_pct = a.loading_pct;
  return response::prepare_case(r);
}

/// Time-domain statistics in the keys of `response` (motions: unit deg for rotations; forces: kN/t).
inline nlohmann::json series_json(const response::Quantity& q, const timedomain::SeriesStatistics& s) {
  const bool force = q.kind == response::QuantityKind::line || q.kind == response::QuantityKind::fender;
  const char* form = s.narrow_band ? "eq. 6.4" : "eq. 6.5";
  if (!force) {
    const double c = q.unit == "rad" ? 180.0 / units::pi : 1.0;
    return {{"unit", q.unit == "rad" ? "deg" : q.unit},
            {"mean", c * s.mean},
            {"std", c * s.std},
            {"tz_s", s.tz_s},
            {"bandwidth_epsilon", s.bandwidth_epsilon},
            {"cycles_10min", s.cycles_per_interval},
            {"mean_max_10min", c * s.mean_max_interval},
            {"std_max_10min", c * s.std_max_interval},
            {"mean_min_10min", c * s.mean_min_interval},
            {"std_min_10min", c * s.std_min_interval},
            {"max_3h", c * s.max_duration},
            {"min_3h", c * s.min_duration},
            {"max_3h_form", form},
            {"observed_max", c * s.observed_max},
            {"observed_min", c * s.observed_min},
            {"intervals", s.intervals}};
  }
  auto kn = [](double v) { return v / units::kN; };
  auto t = [](double v) { return units::N_to_tonnef(v); };
  nlohmann::json j = {{"name", q.name},
                      {"mean_kN", kn(s.mean)},
                      {"mean_t", t(s.mean)},
                      {"std_kN", kn(s.std)},
                      {"std_t", t(s.std)},
                      {"tz_s", s.tz_s},
                      {"bandwidth_epsilon", s.bandwidth_epsilon},
                      {"cycles_10min", s.cycles_per_interval},
                      {"mean_max_10min_t", t(s.mean_max_interval)},
                      {"std_max_10min_t", t(s.std_max_interval)},
                      {"mean_min_10min_t", t(s.mean_min_interval)},
                      {"std_min_10min_t", t(s.std_min_interval)},
                      {"max_3h_t", t(s.max_duration)},
                      {"max_3h_kN", kn(s.max_duration)},
                      {"max_3h_form", form},
                      {"max_3h_total_t", t(s.mean + s.max_duration)},
                      {"observed_max_t", t(s.observed_max)},
                      {"observed_min_t", t(s.observed_min)},
                      {"intervals", s.intervals}};
  const std::string what = q.kind == response::QuantityKind::line ? "slack" : "contact_loss";
  j[what + "_time_pct"] = 100.0 * s.time_fraction_at_threshold;
  j[what + "_cycles_pct"] = 100.0 * s.cycle_fraction_at_threshold;
  if (q.kind == response::QuantityKind::line) {
    j["id"] = q.index + 1;
    j["mbl_kN"] = kn(q.mbl_N);
    j["utilisation_pct_mbl"] = q.mbl_N > 0 ? 100.0 * (s.mean + s.max_duration) / q.mbl_N : 0.0;
  }
  return j;
}

/// Groups per-quantity JSON like `response`: motions{}, points{}, lines[], fenders[].
template <typename Item, typename ToJson>
void grouped_json(nlohmann::json& out, const std::vector<Item>& items, ToJson to_json) {
  nlohmann::json motions = nlohmann::json::object(), points = nlohmann::json::object();
  nlohmann::json lines = nlohmann::json::array(), fenders = nlohmann::json::array();
  for (const auto& it : items) {
    const response::Quantity& q = it.quantity;
    switch (q.kind) {
      case response::QuantityKind::motion: motions[q.name] = to_json(it); break;
      case response::QuantityKind::point: points[q.name] = to_json(it); break;
      case response::QuantityKind::line: lines.push_back(to_json(it)); break;
      case response::QuantityKind::fender: fenders.push_back(to_json(it)); break;
    }
  }
  out["motions"] = motions;
  out["points"] = points;
  out["lines"] = lines;
  out["fenders"] = fenders;
}

}  // namespace moorspec::cli
