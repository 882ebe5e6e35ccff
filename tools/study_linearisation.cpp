// Linearisation study (docs/linearisation.md): the Withnell Bay berth in the report's swell
// (Table 6.2), frequency-domain vs time-domain 10-minute mean maxima per line group as the wave
// height grows. Per (case, Hs, seed) one JSON line on stdout with, per line group, the mean
// 10-minute maximum tension (mean + mean of the interval maxima, eq. 6.1) of the frequency domain
// and of three time-domain models: the full non-linear model (lines, fenders, dolphins, friction
// 0.4), the same without fender friction, and the linearised restoring (C + K); the slack-cycle
// percentage of the worst line and the frequency-domain estimate of the slack probability per
// cycle exp(-T0^2 / (2 sigma^2)) (Rayleigh amplitudes).
//
//   cmake --build build --target study_linearisation
//   nice -n 10 build/study_linearisation [laden|ballast] [DURATION_S] [SEEDS] [HS,HS,...] > out.jsonl
//
// 3-hour runs take about a minute each on the shared 2-core machine (see the doc for the numbers).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "moorspec/response/berth_case.hpp"
#include "moorspec/timedomain/simulation.hpp"
#include "withnell_swell.hpp"

using namespace moorspec;
using namespace moorspec::timedomain;

namespace {

std::map<std::string, double> group_mean_max(const std::vector<QuantityComparison>& q, const Design& d, bool time_domain) {
  std::map<std::string, double> sum;
  std::map<std::string, int> count;
  for (const auto& c : q) {
    if (c.quantity.kind != response::QuantityKind::line) continue;
    const std::string g = d.lines[static_cast<std::size_t>(c.quantity.index)].group;
    const double v = time_domain ? c.time_domain.mean + c.time_domain.mean_max_interval
                                 : c.quantity.mean + c.frequency_domain.combined.mean_max_interval;
    sum[g] += units::N_to_tonnef(v);
    count[g] += 1;
  }
  for (auto& [g, v] : sum) v /= count[g];
  return sum;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string which = argc > 1 ? argv[1] : "laden";
  const double duration = argc > 2 ? std::stod(argv[2]) : 10800.0;
  const int seeds = argc > 3 ? std::stoi(argv[3]) : 2;
  std::vector<double> heights = {0.1, 0.25, 0.5, 1.0, 1.5, 2.0};
  if (argc > 4) {
    heights.clear();
    std::stringstream ss(argv[4]);
    std::string item;
    while (std::getline(ss, item, ',')) heights.push_back(std::stod(item));
  }
  const tools::SwellCase* sc = tools::find_swell_case(which);
  if (!sc) {
    std::cerr << "case must be laden or ballast\n";
    return 2;
  }
  const response::BerthCase bc = tools::withnell_bay_case(*sc);
  // cos-2s with s from the spreading's std sigma: s = 2/sigma^2 - 1 (sigma in rad), 9 headings
  const double sigma = units::to_rad(sc->spreading_deg);
  const double s_param = 2.0 / (sigma * sigma) - 1.0;
  for (double hs : heights)
    for (int seed = 1; seed <= seeds; ++seed) {
      std::ostringstream spreading;
      spreading << "cos2s:" << s_param << ":9";
      const auto sea = waves::sea_state_from_parameters(hs, sc->tp_s, 3.3, sc->direction_deg, spreading.str());
      nlohmann::json out = {{"case", sc->name}, {"hs_m", hs}, {"tp_s", sc->tp_s}, {"seed", seed}, {"duration_s", duration},
                            {"spreading", spreading.str()}};
      struct Model {
        const char* key;
        bool linear, friction;
      };
      for (const Model m : {Model{"nonlinear", false, true}, Model{"nonlinear_no_friction", false, false},
                            Model{"linearised", true, false}}) {
        SimulationOptions o;
        o.integration.duration_s = duration;
        o.integration.transient_s = 600;
        o.waves.seed = static_cast<std::uint64_t>(seed);
        o.linear = m.linear;
        o.mooring.fender_friction = m.friction;
        const SimulationResult r = simulate_case(bc.design, bc.condition, bc.database->database, sea, o);
        if (std::string(m.key) == "nonlinear") {
          out["frequency_domain_t"] = group_mean_max(r.quantities, bc.design, false);
          out["frequency_domain_wall_s"] = r.frequency_domain_wall_s;
          double worst_p = 0;
          for (const auto& c : r.quantities)
            if (c.quantity.kind == response::QuantityKind::line && c.frequency_domain.combined.std > 0)
              worst_p = std::max(worst_p, std::exp(-c.quantity.mean * c.quantity.mean /
                                                   (2 * c.frequency_domain.combined.std * c.frequency_domain.combined.std)));
          out["fd_slack_probability_per_cycle_pct"] = 100 * worst_p;
        }
        double slack = 0, contact = 0;
        for (const auto& c : r.quantities) {
          if (c.quantity.kind == response::QuantityKind::line) slack = std::max(slack, c.time_domain.cycle_fraction_at_threshold);
          if (c.quantity.kind == response::QuantityKind::fender)
            contact = std::max(contact, c.time_domain.cycle_fraction_at_threshold);
        }
        out[m.key] = {{"mean_max_10min_t", group_mean_max(r.quantities, bc.design, true)},
                      {"worst_line_slack_cycles_pct", 100 * slack},
                      {"worst_fender_contact_loss_cycles_pct", 100 * contact},
                      {"wall_s", r.time_domain_wall_s}};
      }
      std::cout << out.dump() << std::endl;
    }
  return 0;
}
