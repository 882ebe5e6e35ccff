// moorspec response DESIGN --hydro STEM|DIR --sea SEA.json: spectral response of the moored ship
// (motions, manifold, line tensions, fender forces; WF + slow drift; report eq. 6.3-6.5 statistics).
#include <filesystem>
#include "source_dir.hpp"
#include <iostream>

#include "common.hpp"
#include "moorspec/response/response.hpp"
#include "registry.hpp"

namespace moorspec::cli {
namespace {

using namespace moorspec::response;

struct ResponseArgs {
  std::string design, hydro, sea;
  double water_level_m = 0.0, loading_pct = 50.0;
  double hs_m = 0, tp_s = 0, gamma = 3.3, direction_deg = 180.0;
  std::string spreading = "none";
  std::string hydrostatics = "design";
  std::string slow_drift = "auto";
  double lf_damping_pct = 0.0;
  bool no_drift = false, spectra = false, json = false;
};

double deg_if_rotation(const Quantity& q, double v) { return q.unit == "rad" ? units::to_deg(v) : v; }

nlohmann::json motion_json(const QuantityResult& r) {
  const Quantity& q = r.quantity;
  auto c = [&](double v) { return deg_if_rotation(q, v); };
  const std::string unit = q.unit == "rad" ? "deg" : q.unit;
  return {{"unit", unit},
          {"mean", c(q.mean)},
          {"std", c(r.combined.std)},
          {"std_wave_frequency", c(r.wave_frequency.std)},
          {"std_low_frequency", c(r.low_frequency.std)},
          {"significant", c(r.combined.significant)},
          {"significant_double_amplitude", c(2 * r.combined.significant)},
          {"tz_s", r.combined.tz_s},
          {"cycles_10min", r.combined.cycles_per_interval},
          {"most_probable_max_10min", c(r.combined.most_probable_max)},
          {"mean_max_10min", c(r.combined.mean_max_interval)},
          {"std_max_10min", c(r.combined.std_max_interval)},
          {"max_3h", c(r.combined.max_duration)},
          {"max_3h_form", r.combined.form == MaximumForm::eq_6_4_narrow_band ? "eq. 6.4" : "eq. 6.5"},
          {"mpm_3h_rss", c(r.rss_extreme)},
          {"mpm_3h_dnv", c(r.dnv_extreme)}};
}

nlohmann::json force_json(const QuantityResult& r, bool line) {
  const Quantity& q = r.quantity;
  auto kn = [](double v) { return v / units::kN; };
  auto t = [](double v) { return units::N_to_tonnef(v); };
  nlohmann::json j = {{"name", q.name},
                      {"mean_kN", kn(q.mean)},
                      {"mean_t", t(q.mean)},
                      {"std_kN", kn(r.combined.std)},
                      {"std_t", t(r.combined.std)},
                      {"std_wave_frequency_kN", kn(r.wave_frequency.std)},
                      {"std_low_frequency_kN", kn(r.low_frequency.std)},
                      {"significant_t", t(r.combined.significant)},
                      {"tz_s", r.combined.tz_s},
                      {"cycles_10min", r.combined.cycles_per_interval},
                      {"mean_max_10min_t", t(r.combined.mean_max_interval)},
                      {"std_max_10min_t", t(r.combined.std_max_interval)},
                      {"max_3h_t", t(r.combined.max_duration)},
                      {"max_3h_kN", kn(r.combined.max_duration)},
                      {"max_3h_form", r.combined.form == MaximumForm::eq_6_4_narrow_band ? "eq. 6.4" : "eq. 6.5"},
                      {"max_3h_total_t", t(q.mean + r.combined.max_duration)},
                      {"mpm_3h_rss_t", t(r.rss_extreme)},
                      {"mpm_3h_dnv_t", t(r.dnv_extreme)}};
  if (line) {
    j["id"] = q.index + 1;
    j["mbl_kN"] = kn(q.mbl_N);
    j["utilisation_pct_mbl"] = q.mbl_N > 0 ? 100.0 * (q.mean + r.combined.max_duration) / q.mbl_N : 0.0;
  }
  return j;
}

nlohmann::json result_json(const ResponseArgs& a, const DatabaseChoice& choice, const waves::DirectionalSeaState& sea,
                           const ResponseResult& r, const std::vector<std::string>& warnings) {
  nlohmann::json out;
  out["design"] = a.design;
  out["hydro"] = choice.description;
  out["hydrostatics"] = r.system.hydrostatics_source;
  out["sea"] = waves::sea_state_summary_json(sea);
  out["water_level_m"] = a.water_level_m;
  out["loading_pct"] = a.loading_pct;
  out["draft_m"] = r.equilibrium.loading.draft_m;
  out["statistics"] = {{"interval_s", 600}, {"duration_s", 10800},
                       {"maxima", "deviations from the mean (eq. 6.1); 10-min maxima from eq. 6.3 (exact moments)"},
                       {"max_3h", "eq. 6.4 (narrow band, bandwidth eps <= 0.6) or eq. 6.5 (Gumbel) as stated per quantity"},
                       {"combination", "WF and LF spectra summed (root-sum-square of sigma, combined Tz); "
                                       "mpm_3h_dnv = max(MPM_wf + 2 sigma_lf, 2 sigma_wf + MPM_lf) also given"}};
  nlohmann::json motions, points, lines = nlohmann::json::array(), fenders = nlohmann::json::array();
  for (const auto& q : r.quantities) {
    switch (q.quantity.kind) {
      case QuantityKind::motion: motions[q.quantity.name] = motion_json(q); break;
      case QuantityKind::point: points[q.quantity.name] = motion_json(q); break;
      case QuantityKind::line: lines.push_back(force_json(q, true)); break;
      case QuantityKind::fender: fenders.push_back(force_json(q, false)); break;
    }
  }
  out["motions"] = motions;
  out["points"] = points;
  out["lines"] = lines;
  out["fenders"] = fenders;
  nlohmann::json periods, zeta;
  for (int i = 0; i < 6; ++i) {
    periods[kModeNames[i]] = std::isfinite(r.modes.period_s[i]) ? nlohmann::json(r.modes.period_s[i]) : nlohmann::json(nullptr);
    zeta[kModeNames[i]] = r.modes.damping_ratio[i];
  }
  out["natural_periods_s"] = periods;
  out["natural_periods_added_mass"] = "hydro database A(2 pi/T) at the CoG";
  out["damping_ratio"] = zeta;
  out["mean_drift"] = {{"surge_kN", r.mean_drift[0] / units::kN}, {"sway_kN", r.mean_drift[1] / units::kN},
                       {"yaw_kNm", r.mean_drift[5] / units::kN}};
  out["energy_fraction_in_database_range"] = r.energy_fraction_in_range;
  out["frequencies"] = {{"wave_frequency_count", r.omega_rad_s.size()}, {"low_frequency_count", r.mu_rad_s.size()}};
  if (a.spectra) {
    nlohmann::json s;
    s["omega_rad_s"] = vector_json(r.omega_rad_s);
    s["mu_rad_s"] = vector_json(r.mu_rad_s);
    s["units"] = "SI: m^2 s/rad, rad^2 s/rad, N^2 s/rad";
    nlohmann::json wf, lf;
    for (std::size_t i = 0; i < r.quantities.size(); ++i) {
      wf[r.quantities[i].quantity.name] = vector_json(r.wave_spectra.row(static_cast<Eigen::Index>(i)).transpose());
      if (r.mu_rad_s.size() > 0)
        lf[r.quantities[i].quantity.name] = vector_json(r.low_frequency_spectra.row(static_cast<Eigen::Index>(i)).transpose());
    }
    s["wave_frequency"] = wf;
    s["low_frequency"] = lf;
    out["spectra"] = s;
  }
  out["warnings"] = warnings;
  return out;
}

void print_table(const ResponseResult& r, const std::vector<std::string>& warnings) {
  std::cout << "motions (CoG)      mean        std(WF)     std(LF)   signif.    mean max 10min   E max 3h\n";
  for (const auto& q : r.quantities) {
    if (q.quantity.kind != QuantityKind::motion && q.quantity.kind != QuantityKind::point) continue;
    auto c = [&](double v) { return fixed(deg_if_rotation(q.quantity, v), 3); };
    std::cout << "  " << std::left << std::setw(14) << q.quantity.name << std::right << std::setw(10) << c(q.quantity.mean)
              << std::setw(12) << c(q.wave_frequency.std) << std::setw(12) << c(q.low_frequency.std) << std::setw(10)
              << c(q.combined.significant) << std::setw(16) << c(q.combined.mean_max_interval) << std::setw(12)
              << c(q.combined.max_duration) << (q.quantity.unit == "rad" ? " deg" : " m") << "\n";
  }
  std::cout << "\n line/fender     mean_t   std_t  mean max 10min_t  max 3h_t  form      %MBL\n";
  for (const auto& q : r.quantities) {
    if (q.quantity.kind != QuantityKind::line && q.quantity.kind != QuantityKind::fender) continue;
    const double t = units::N_to_tonnef(1.0);
    std::cout << "  " << std::left << std::setw(12) << q.quantity.name << std::right << std::setw(9)
              << fixed(q.quantity.mean * t, 2) << std::setw(8) << fixed(q.combined.std * t, 2) << std::setw(18)
              << fixed(q.combined.mean_max_interval * t, 2) << std::setw(10) << fixed(q.combined.max_duration * t, 2)
              << (q.combined.form == MaximumForm::eq_6_4_narrow_band ? "  eq. 6.4" : "  eq. 6.5");
    if (q.quantity.mbl_N > 0) std::cout << std::setw(8) << fixed(100 * (q.quantity.mean + q.combined.max_duration) / q.quantity.mbl_N, 1);
    std::cout << "\n";
  }
  std::cout << "\n natural periods [s]:";
  for (int k = 0; k < 6; ++k) std::cout << " " << kModeNames[k] << " " << fixed(r.modes.period_s[k], 1);
  std::cout << "\n";
  for (const auto& w : warnings) std::cout << " warning: " << w << "\n";
}

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<ResponseArgs>();
  CLI::App* sub = app.add_subcommand("response", "Spectral response: motions, manifold, line and fender forces, statistics");
  sub->add_option("design", a->design, "berth design file (JSON)")->required();
  sub->add_option("--hydro", a->hydro, "hydro database stem or directory of databases with sidecars (default: hydro/ in the repository)");
  sub->add_option("--sea", a->sea, "sea-state JSON file (docs/waves-and-statistics.md)");
  sub->add_option("--hs", a->hs_m, "single system: significant wave height [m]");
  sub->add_option("--tp", a->tp_s, "single system: peak period [s]");
  sub->add_option("--gamma", a->gamma, "single system: JONSWAP gamma [-] (1 = Pierson-Moskowitz)");
  sub->add_option("--direction", a->direction_deg, "single system: direction waves travel to, relative to the ship [deg] (head-on 180)");
  sub->add_option("--spreading", a->spreading, "single system: none | two-direction:D | cos2s:S[:N] | cosn:N[:N] | wrapped-normal:SIG[:N]");
  sub->add_option("--water-level", a->water_level_m, "water level relative to chart datum [m]");
  sub->add_option("--loading", a->loading_pct, "loading condition [%]: 0 ballast .. 100 laden");
  sub->add_option("--hydrostatics", a->hydrostatics, "design | database (default design)");
  sub->add_option("--lf-damping-pct", a->lf_damping_pct, "extra low-frequency damping in surge, sway, yaw [% critical]");
  sub->add_flag("--no-drift", a->no_drift, "omit the second-order slow drift");
  sub->add_option("--slow-drift", a->slow_drift,
                  "auto | newman | qtf: slow-drift force spectrum (auto: full difference QTF when the database "
                  "has one for the wave headings, else Newman)");
  sub->add_flag("--spectra", a->spectra, "include the response spectra in the JSON");
  sub->add_flag("--json", a->json, "print one JSON object (units in the keys)");
  map_option_to_field(sub, "--lf-damping-pct", "DriftOptions::extra_damping_ratio");
  sub->callback([a, sub] {
    const bool parametric = sub->count("--hs") > 0 || sub->count("--tp") > 0;
    if (a->sea.empty() == !parametric)
      throw InputError("<command line>", "--sea", "give either --sea FILE or --hs, --tp (--gamma, --direction, --spreading)");
    if (parametric && (sub->count("--hs") == 0 || sub->count("--tp") == 0))
      throw InputError("<command line>", sub->count("--hs") ? "--tp" : "--hs", "both --hs [m] and --tp [s] are required");
    if (a->hydrostatics != "design" && a->hydrostatics != "database")
      throw InputError("<command line>", "--hydrostatics", "expected design or database, got \"" + a->hydrostatics + "\"");
    if (a->slow_drift != "auto" && a->slow_drift != "newman" && a->slow_drift != "qtf")
      throw InputError("<command line>", "--slow-drift", "expected auto, newman or qtf, got \"" + a->slow_drift + "\"");
    const waves::DirectionalSeaState sea =
        parametric ? waves::sea_state_from_parameters(a->hs_m, a->tp_s, a->gamma, a->direction_deg, a->spreading)
                   : waves::read_sea_state_file(a->sea);
    Design design = load_design(a->design);
    const PretensionResult pre = set_lengths_from_pretension(design);
    const LoadingCondition loading = design.ship.at_loading(a->loading_pct);
    const double depth = a->water_level_m - design.jetty.bottom_level_m;
    const std::string hydro = a->hydro.empty() ? std::string(moorspec::configured_source_dir()) + "/hydro" : a->hydro;
    const DatabaseChoice choice = choose_database(hydro, loading.draft_m, depth);
    ResponseOptions o;
    o.system.hydrostatics = a->hydrostatics == "database" ? HydrostaticsSource::database : HydrostaticsSource::design;
    o.low_frequency = !a->no_drift;
    o.drift.extra_damping_ratio = a->lf_damping_pct / 100.0;
    o.drift.slow_drift_method = a->slow_drift == "newman" ? SlowDriftMethod::newman
                                : a->slow_drift == "qtf"  ? SlowDriftMethod::full_qtf
                                                          : SlowDriftMethod::automatic;
    BerthCondition c;
    c.water_level_m = a->water_level_m;
    c.loading_pct = a->loading_pct;
    const ResponseResult r = analyse(design, c, choice.database, sea, o);
    std::vector<std::string> warnings;
    warnings.push_back("hydro database used: " + choice.description + "; berth depth " + fixed(depth, 2) +
                       " m, ship draft " + fixed(loading.draft_m, 2) + " m; hydrostatics from the " + r.system.hydrostatics_source);
    for (const auto& w : choice.warnings) warnings.push_back(w);
    for (const auto& w : pre.warnings) warnings.push_back("pretension: " + w);
    for (const auto& w : r.warnings) warnings.push_back(w);
    if (a->json)
      print_json(result_json(*a, choice, sea, r, warnings));
    else
      print_table(r, warnings);
  });
});

}  // namespace
}  // namespace moorspec::cli
