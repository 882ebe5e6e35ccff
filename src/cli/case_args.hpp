// The options of a spectral case, one definition for `response`, `simulate`, `compare` (the whole
// set: sea state, berth condition, database, frequency-domain chain) and `sweep` (the sea state):
// the same names, help and checks everywhere. The case itself is the library's
// (response::prepare_case, via case_request.hpp).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "case_request.hpp"
#include "common.hpp"
#include "registry.hpp"
#include "moorspec/response/response.hpp"

namespace moorspec::cli {

/// A sea state from a file or one parametric JONSWAP system.
struct SeaArgs {
  std::string sea;
  double hs_m = 0, tp_s = 0, gamma = 3.3, direction_deg = 180.0;
  std::string spreading = "none";
};

inline void add_sea_options(CLI::App* sub, SeaArgs& a) {
  sub->add_option("--sea", a.sea, "sea-state JSON file (docs/waves-and-statistics.md)");
  sub->add_option("--hs", a.hs_m, "single system: significant wave height [m]");
  sub->add_option("--tp", a.tp_s, "single system: peak period [s]");
  sub->add_option("--gamma", a.gamma, "single system: JONSWAP gamma [-] (1 = Pierson-Moskowitz)");
  sub->add_option("--direction", a.direction_deg, "single system: direction waves travel to, relative to the ship [deg] (head-on 180)");
  sub->add_option("--spreading", a.spreading, "single system: none | two-direction:D | cos2s:S[:N] | cosn:N[:N] | wrapped-normal:SIG[:N]");
}

/// Either --sea FILE or --hs and --tp (InputError naming the option otherwise); true: parametric.
inline bool check_sea_options(const SeaArgs& a, const CLI::App& sub) {
  const bool parametric = sub.count("--hs") > 0 || sub.count("--tp") > 0;
  if (a.sea.empty() == !parametric)
    throw InputError("<command line>", "--sea", "give either --sea FILE or --hs, --tp (--gamma, --direction, --spreading)");
  if (parametric && (sub.count("--hs") == 0 || sub.count("--tp") == 0))
    throw InputError("<command line>", sub.count("--hs") ? "--tp" : "--hs", "both --hs [m] and --tp [s] are required");
  return parametric;
}

/// The sea state of checked options (check_sea_options).
inline waves::DirectionalSeaState sea_state(const SeaArgs& a, bool parametric) {
  return parametric ? waves::sea_state_from_parameters(a.hs_m, a.tp_s, a.gamma, a.direction_deg, a.spreading)
                    : waves::read_sea_state_file(a.sea);
}

struct CaseArgs {
  std::string design, hydro;
  SeaArgs sea;
  double water_level_m = 0.0, loading_pct = 50.0;
  std::string hydrostatics = "design";
  std::string slow_drift = "auto";
  double lf_damping_pct = 0.0;
  bool no_drift = false, json = false, force_hydro = false;
  std::string linearisation = "tangent";  ///< tangent | equivalent (LinearisationOptions::method)
  std::string maxima = "element-law";     ///< gaussian-force | element-law (LinearisationOptions::maxima)
};

/// --linearisation and --maxima (docs/linearisation.md §7, §8); kept apart from the other case options.
inline void add_linearisation_options(CLI::App* sub, CaseArgs& a, bool time_domain) {
  const std::string fd = time_domain ? " (frequency domain only)" : "";
  sub->add_option("--linearisation", a.linearisation,
                  "tangent | equivalent: stiffness of the lines and fenders, the tangent at the static mean or the "
                  "equivalent (Gaussian) one iterated with the response" + fd);
  sub->add_option("--maxima", a.maxima,
                  "gaussian-force | element-law: maxima of the line and fender forces from the Gaussian force, or "
                  "from the element coordinate mapped through its law (default)" + fd);
}

/// validate's and campaign synth's --maxima: the truth's records and the predictions alike.
inline const char* const kValidationMaximaHelp =
    "element-law (default, as `response`) | gaussian-force: line maxima through the line's tension law "
    "(records of the sampling correction and of synthetic campaigns too) or of the Gaussian tension";

/// The value of a --maxima option (InputError naming the option and the choices); also for the
/// commands without --linearisation (optimise, sweep, validate, campaign synth).
inline response::ElementMaxima element_maxima_option(const std::string& value) {
  if (value == "element-law") return response::ElementMaxima::element_law;
  if (value == "gaussian-force") return response::ElementMaxima::gaussian_force;
  throw InputError("<command line>", "--maxima", "expected gaussian-force or element-law, got \"" + value + "\"");
}

/// The value of a --linearisation option (InputError naming the option and the choices); also for
/// optimise and sweep, which do not take the other case options.
inline response::MooringLinearisation mooring_linearisation_option(const std::string& value) {
  if (value == "tangent") return response::MooringLinearisation::tangent;
  if (value == "equivalent") return response::MooringLinearisation::equivalent;
  throw InputError("<command line>", "--linearisation", "expected tangent or equivalent, got \"" + value + "\"");
}

/// Checks --linearisation and --maxima (InputError naming the option and the choices).
inline void check_linearisation_options(const CaseArgs& a) {
  mooring_linearisation_option(a.linearisation);
  element_maxima_option(a.maxima);
}

/// The linearisation options of checked arguments.
inline void set_linearisation_options(const CaseArgs& a, response::LinearisationOptions& o) {
  o.method = a.linearisation == "equivalent" ? response::MooringLinearisation::equivalent
                                             : response::MooringLinearisation::tangent;
  o.maxima = element_maxima_option(a.maxima);
}

/// Which command: the time domain's help says where an option acts on the frequency domain only.
enum class CaseCommand { response, time_domain };

/// Adds the case options of `moorspec response` but the design and --json to `sub` (for commands
/// that name the design differently: `report --design`).
inline void add_case_condition_options(CLI::App* sub, CaseArgs& a, CaseCommand command) {
  const bool td = command == CaseCommand::time_domain;
  sub->add_option("--hydro", a.hydro, kHydroHelp);
  sub->add_flag("--force-hydro", a.force_hydro, kForceHydroHelp);
  add_sea_options(sub, a.sea);
  sub->add_option("--water-level", a.water_level_m, "water level relative to chart datum [m]");
  sub->add_option("--loading", a.loading_pct, "loading condition [%]: 0 ballast .. 100 laden");
  add_tending_option(sub);
  sub->add_option("--hydrostatics", a.hydrostatics, "design | database (default design)");
  sub->add_option("--lf-damping-pct", a.lf_damping_pct,
                  td ? "extra low-frequency damping in surge, sway, yaw [% critical] (frequency domain only)"
                     : "extra low-frequency damping in surge, sway, yaw [% critical]");
  map_option_to_field(sub, "--lf-damping-pct", "DriftOptions::extra_damping_ratio");
  sub->add_flag("--no-drift", a.no_drift, "omit the second-order slow drift");
  add_linearisation_options(sub, a, td);
  sub->add_option("--slow-drift", a.slow_drift,
                  td ? "auto | newman | qtf: slow-drift force spectrum of the frequency domain (the time domain uses Newman)"
                     : "auto | newman | qtf: slow-drift force spectrum (auto: full difference QTF when the database "
                       "has one for the wave headings, else Newman)");
}

/// Adds the case options of `moorspec response` to `sub`.
inline void add_case_options(CLI::App* sub, CaseArgs& a, CaseCommand command) {
  sub->add_option("design", a.design, "berth design file (JSON)")->required();
  add_case_condition_options(sub, a, command);
  sub->add_flag("--json", a.json, "print one JSON object (units in the keys)");
}

/// Checks the choice options and builds the sea state (the ranges of numbers are the library's
/// is_valid checks, mapped to the option names).
inline waves::DirectionalSeaState case_sea_state(const CaseArgs& a, const CLI::App& sub) {
  const bool parametric = check_sea_options(a.sea, sub);
  if (a.hydrostatics != "design" && a.hydrostatics != "database")
    throw InputError("<command line>", "--hydrostatics", "expected design or database, got \"" + a.hydrostatics + "\"");
  if (a.slow_drift != "auto" && a.slow_drift != "newman" && a.slow_drift != "qtf")
    throw InputError("<command line>", "--slow-drift", "expected auto, newman or qtf, got \"" + a.slow_drift + "\"");
  check_linearisation_options(a);
  return sea_state(a.sea, parametric);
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
  set_linearisation_options(a, o.linearisation);
  return o;
}

/// The case of `response`: the condition defaults to the design's pretension reference.
inline response::BerthCase prepare_response_case(const CaseArgs& a, const CLI::App& sub) {
  return response::prepare_case(
      case_request(sub, a.design, a.water_level_m, a.loading_pct, a.hydro, a.force_hydro, true));
}

/// The case of `simulate` and `compare`: the condition is always the options' (defaults water level
/// 0 m, loading 50 %), not the design's pretension reference.
inline response::BerthCase prepare_time_domain_case(const CaseArgs& a, const CLI::App& sub) {
  response::CaseRequest r = case_request(sub, a.design, a.water_level_m, a.loading_pct, a.hydro, a.force_hydro, true);
  r.water_level_m = a.water_level_m;
  r.loading_pct = a.loading_pct;
  return response::prepare_case(r);
}

}  // namespace moorspec::cli
