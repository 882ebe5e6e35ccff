// Calibrates the lost geometry of the Withnell Bay reconstruction (mooring-dolphin hook positions,
// fairlead positions and heights) to the report's Table B.1, with soft constraints on the stiffness
// figures the text gives (k66 ~ 100 GN m/rad, 8.2.2). Writes the calibrated design JSON.
//
//   build/calibrate_withnell designs/withnell-bay/design.json designs/withnell-bay/design.json
//
// This is a one-off engineering tool (documented in docs/withnell-bay.md); the tests check the
// resulting design against Table B.1, they do not run this.
#include <nlopt.hpp>

#include <cmath>
#include <functional>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "moorspec/core/json_input.hpp"
#include "moorspec/mooring/statics.hpp"


using namespace moorspec;

namespace {

struct Parameter {
  std::string what;
  double* target;  // pointer into the design
  double lo, hi;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: calibrate_withnell DESIGN.json OUT.json [max_evaluations]\n";
    return 2;
  }
  const int max_eval = argc > 3 ? std::atoi(argv[3]) : 3000;
  nlohmann::json j = parse_json_file(argv[1]);
  Design design = design_from_json(j, argv[1]);
  std::vector<Parameter> params;
  // Bounds keep the reconstruction physical (docs/withnell-bay.md): head lines lead forward from the
  // forecastle, stern lines aft from the poop, breast lines from the shoulders, springs from the
  // ends of the parallel body to the outer breasting dolphins; hooks on the dolphin decks.
  auto group_of_dolphin = [&](const Dolphin& d) {
    for (const auto& l : design.lines)
      if (design.jetty.dolphins[l.dolphin_index].id == d.id) return l.group;
    return std::string();
  };
  for (auto& d : design.jetty.dolphins) {
    const double x = d.hook_position_m.x();
    if (d.breasting) {
      params.push_back({"dolphin " + d.id + " hook X1", &d.hook_position_m.x(), x - 8, x + 8});
      params.push_back({"dolphin " + d.id + " hook X2", &d.hook_position_m.y(), -14.0, -2.0});
      continue;
    }
    const std::string g = group_of_dolphin(d);
    double lo = x - 30, hi = x + 30;
    if (g == "head") { lo = 160; hi = 200; }
    if (g == "stern") { lo = -200; hi = -160; }
    if (g.find("breast fwd") != std::string::npos) { lo = 95; hi = 130; }
    if (g.find("breast aft") != std::string::npos) { lo = -130; hi = -95; }
    params.push_back({"dolphin " + d.id + " X1", &d.hook_position_m.x(), lo, hi});
    params.push_back({"dolphin " + d.id + " X2", &d.hook_position_m.y(), -70.0, -15.0});
    // Horizontal stiffness of the mooring dolphin (pile group, in series with its lines) [N/m].
    params.push_back({"dolphin " + d.id + " stiffness", &d.horizontal_stiffness_N_m, 300 * 9806.65, 5000 * 9806.65});
  }
  for (auto& l : design.lines) {
    Vec3& f = l.fairlead_from_keel_midship_m;
    double lo = f.x() - 12, hi = f.x() + 12;
    if (l.group == "head") { lo = 118; hi = 133; }
    if (l.group == "stern") { lo = -133; hi = -118; }
    if (l.group == "breast fwd") { lo = 100; hi = 118; }
    if (l.group == "breast aft") { lo = -118; hi = -100; }
    if (l.group == "spring fwd") { lo = 85; hi = 112; }
    if (l.group == "spring aft") { lo = -112; hi = -85; }
    params.push_back({"fairlead " + l.fairlead_name + " x", &f.x(), lo, hi});
    params.push_back({"fairlead " + l.fairlead_name + " z", &f.z(), 24.0, 31.5});
  }
  const auto b1 = load_tide_reference("designs/withnell-bay/report-table-b1.json");
  int evaluations = 0;
  double best = 1e300;
  auto objective = [&](const std::vector<double>& x, std::vector<double>&, void*) -> double {
    for (std::size_t k = 0; k < x.size(); ++k) *params[k].target = x[k];
    ++evaluations;
    try {
      Design trial = design.clone();
      set_lengths_from_pretension(trial);
      const auto cmp = compare_tide_table(trial, b1);
      double f = cmp.sum_squared_error_t2;
      // Soft constraint: the report's yaw stiffness (8.2.2).
      const double k66 = cmp.reference_k66_N_m_rad;
      f += 20.0 * std::pow((k66 - 1e11) / 1e10, 2);
      if (f < best) {
        best = f;
        if (evaluations % 50 == 0 || evaluations < 5)
          std::cerr << "eval " << evaluations << "  SSE " << cmp.sum_squared_error_t2 << " t^2  rms "
                    << cmp.rms_error_t << " t  k66 " << k66 / 1e9 << " GN m/rad\n";
      }
      return f;
    } catch (const std::exception& e) {
      return 1e6;
    }
  };
  std::vector<double> x0, lo, hi;
  for (auto& p : params) {
    x0.push_back(std::clamp(*p.target, p.lo, p.hi));
    lo.push_back(p.lo);
    hi.push_back(p.hi);
  }
  nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(params.size()));
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  std::function<double(const std::vector<double>&, std::vector<double>&, void*)> fn = objective;
  opt.set_min_objective(
      [](const std::vector<double>& x, std::vector<double>& g, void* data) {
        return (*static_cast<decltype(fn)*>(data))(x, g, nullptr);
      },
      &fn);
  opt.set_maxeval(max_eval);
  opt.set_xtol_abs(1e-3);
  std::vector<double> initial_step;
  for (auto& p : params) initial_step.push_back(p.hi > 1e5 ? 0.1 * (p.hi - p.lo) : std::min(2.0, 0.2 * (p.hi - p.lo)));
  opt.set_initial_step(initial_step);
  double fmin = 0;
  // BOBYQA restarts: the piecewise-smooth objective (slack lines, contact) stalls a single run.
  for (int restart = 0; restart < 4 && evaluations < max_eval; ++restart) {
    opt.set_maxeval(max_eval - evaluations);
    try {
      opt.optimize(x0, fmin);
    } catch (const std::exception& e) {
      std::cerr << "nlopt stopped: " << e.what() << "\n";
    }
    std::cerr << "restart " << restart << ": objective " << fmin << " after " << evaluations << " evaluations\n";
  }
  objective(x0, initial_step, nullptr);
  std::cerr << "evaluations " << evaluations << ", objective " << fmin << "\n";
  // Write the calibrated geometry back into the JSON.
  for (std::size_t i = 0; i < design.jetty.dolphins.size(); ++i) {
    auto& jd = j["jetty"]["dolphins"][i];
    jd["position_m"] = {std::round(design.jetty.dolphins[i].hook_position_m.x() * 100) / 100,
                        std::round(design.jetty.dolphins[i].hook_position_m.y() * 100) / 100};
    jd["stiffness_kN_per_m"] = std::round(design.jetty.dolphins[i].horizontal_stiffness_N_m / 1000.0);
  }
  for (const auto& l : design.lines) {
    auto& f = j["fairleads"][l.fairlead_name];
    f["x_from_midship_m"] = std::round(l.fairlead_from_keel_midship_m.x() * 100) / 100;
    f["z_above_keel_m"] = std::round(l.fairlead_from_keel_midship_m.z() * 100) / 100;
  }
  std::ofstream(argv[2]) << j.dump(1) << "\n";
  return 0;
}
