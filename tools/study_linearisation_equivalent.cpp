// Equivalent linearisation against the time domain (docs/linearisation.md §7, issues 10 and 15):
// the Withnell Bay berth in the report's swell (Table 6.2, as tools/study_linearisation.cpp), per
// (case, Hs) the frequency domain with the tangent and with the equivalent (Gaussian) linearisation
// of the lines and fenders, and the non-linear time domain without and with fender friction 0.4.
// One JSON line per (case, Hs) on stdout with, per line and per fender, the mean, the std and the
// mean 10-minute maximum (mean + mean of the interval maxima, eq. 6.1) of each model [t], the
// equivalent linearisation's iteration count and wall times.
//
//   cmake --build build --target study_linearisation_equivalent
//   nice -n 10 build/study_linearisation_equivalent [laden|ballast] [DURATION_S] [HS,HS,...] [MODELS] > out.jsonl
//
// MODELS: comma-separated of fd (tangent and equivalent linearisation, each with Gaussian-force
// and element-law maxima: fd_tangent, fd_equivalent, fd_tangent_law, fd_equivalent_law; seconds), td_no_friction,
// td_full (the time domain, minutes per 3-hour record); default all.
//   scripts/summarise-linearisation-equivalent out.jsonl
#include <chrono>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "moorspec/response/berth_case.hpp"
#include "moorspec/timedomain/simulation.hpp"
#include "withnell_swell.hpp"

using namespace moorspec;
using namespace moorspec::timedomain;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

nlohmann::json fd_entry(const response::QuantityResult& q) {
  return {{"mean_t", units::N_to_tonnef(q.quantity.mean)},
          {"std_t", units::N_to_tonnef(q.combined.std)},
          {"mean_max_10min_t", units::N_to_tonnef(q.quantity.mean + q.combined.mean_max_interval)}};
}

nlohmann::json td_entry(const SeriesStatistics& s) {
  return {{"mean_t", units::N_to_tonnef(s.mean)},
          {"std_t", units::N_to_tonnef(s.std)},
          {"mean_max_10min_t", units::N_to_tonnef(s.mean + s.mean_max_interval)}};
}

}  // namespace

int main(int argc, char** argv) {
  const std::string which = argc > 1 ? argv[1] : "laden";
  const double duration = argc > 2 ? std::stod(argv[2]) : 10800.0;
  std::vector<double> heights = {0.25, 1.0, 2.0};
  if (argc > 3) {
    heights.clear();
    std::stringstream ss(argv[3]);
    std::string item;
    while (std::getline(ss, item, ',')) heights.push_back(std::stod(item));
  }
  const std::string models = argc > 4 ? argv[4] : "fd,td_no_friction,td_full";
  auto wanted = [&](const std::string& m) { return ("," + models + ",").find("," + m + ",") != std::string::npos; };
  const tools::SwellCase* sc = tools::find_swell_case(which);
  if (!sc) {
    std::cerr << "case must be laden or ballast\n";
    return 2;
  }
  const response::BerthCase bc = tools::withnell_bay_case(*sc);
  const double sigma = units::to_rad(sc->spreading_deg);
  std::ostringstream spreading;
  spreading << "cos2s:" << 2.0 / (sigma * sigma) - 1.0 << ":9";
  for (double hs : heights) {
    const auto sea = waves::sea_state_from_parameters(hs, sc->tp_s, 3.3, sc->direction_deg, spreading.str());
    nlohmann::json out = {{"case", sc->name}, {"hs_m", hs}, {"tp_s", sc->tp_s}, {"seed", 1}, {"duration_s", duration},
                          {"spreading", spreading.str()}};
    nlohmann::json elements = nlohmann::json::object();
    auto key = [&](const response::Quantity& q) {
      return q.kind == response::QuantityKind::line
                 ? q.name + " (" + bc.design.lines[static_cast<std::size_t>(q.index)].group + ")"
                 : q.name;
    };
    auto is_element = [](const response::Quantity& q) {
      return q.kind == response::QuantityKind::line || q.kind == response::QuantityKind::fender;
    };
    // Frequency domain: tangent and equivalent linearisation, each with the Gaussian-force and the
    // element-law maxima (docs/linearisation.md §8).
    struct FdVariant {
      const char* key;
      response::MooringLinearisation method;
      response::ElementMaxima maxima;
    };
    for (const FdVariant v : {FdVariant{"fd_tangent", response::MooringLinearisation::tangent, response::ElementMaxima::gaussian_force},
                              FdVariant{"fd_equivalent", response::MooringLinearisation::equivalent, response::ElementMaxima::gaussian_force},
                              FdVariant{"fd_tangent_law", response::MooringLinearisation::tangent, response::ElementMaxima::element_law},
                              FdVariant{"fd_equivalent_law", response::MooringLinearisation::equivalent, response::ElementMaxima::element_law}}) {
      if (!wanted("fd")) break;
      response::ResponseOptions ro;
      ro.linearisation.method = v.method;
      ro.linearisation.maxima = v.maxima;
      const auto t0 = std::chrono::steady_clock::now();
      const response::ResponseResult r = response::analyse(bc.design, bc.condition, bc.database->database, sea, ro);
      const std::string m = v.key;
      out[m + "_wall_s"] = seconds_since(t0);
      if (v.method == response::MooringLinearisation::equivalent)
        out["equivalent"] = {{"iterations", r.linearisation.iterations},
                             {"converged", r.linearisation.converged},
                             {"last_change", r.linearisation.last_change}};
      for (const auto& q : r.quantities)
        if (is_element(q.quantity)) elements[key(q.quantity)][m] = fd_entry(q);
    }
    // Time domain, non-linear, without and with friction.
    for (const bool friction : {false, true}) {
      if (!wanted(friction ? "td_full" : "td_no_friction")) continue;
      SimulationOptions o;
      o.integration.duration_s = duration;
      o.integration.transient_s = 600;
      o.waves.seed = 1;
      o.mooring.fender_friction = friction;
      const SimulationResult r = simulate_case(bc.design, bc.condition, bc.database->database, sea, o);
      const std::string m = friction ? "td_full" : "td_no_friction";
      out[m + "_wall_s"] = r.time_domain_wall_s;
      for (const auto& c : r.quantities)
        if (is_element(c.quantity)) elements[key(c.quantity)][m] = td_entry(c.time_domain);
    }
    out["elements"] = elements;
    std::cout << out.dump() << std::endl;
  }
  return 0;
}
