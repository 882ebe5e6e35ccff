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

#include "moorspec/json_input.hpp"
#include "moorspec/statics.hpp"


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
  // Mooring-dolphin hook plan positions (breasting dolphins are fixed by the fender line).
  for (auto& d : design.jetty.dolphins) {
    if (d.breasting) {
      params.push_back({"dolphin " + d.id + " hook X2", &d.hook_position_m.y(), -12.0, -1.0});
      continue;
    }
    const double x = d.hook_position_m.x();
    params.push_back({"dolphin " + d.id + " X1", &d.hook_position_m.x(), x - 25, x + 25});
    params.push_back({"dolphin " + d.id + " X2", &d.hook_position_m.y(), -70.0, -10.0});
  }
  // Fairlead positions along the ship and heights above keel.
  for (auto& l : design.lines) {
    Vec3& f = l.fairlead_from_keel_midship_m;
    params.push_back({"fairlead " + l.fairlead_name + " x", &f.x(), f.x() - 12, std::min(f.x() + 12, 133.0)});
    params.push_back({"fairlead " + l.fairlead_name + " z", &f.z(), 24.0, 32.0});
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
  for (auto& p : params) initial_step.push_back(std::min(2.0, 0.2 * (p.hi - p.lo)));
  opt.set_initial_step(initial_step);
  double fmin = 0;
  try {
    opt.optimize(x0, fmin);
  } catch (const std::exception& e) {
    std::cerr << "nlopt stopped: " << e.what() << "\n";
  }
  objective(x0, initial_step, nullptr);
  std::cerr << "evaluations " << evaluations << ", objective " << fmin << "\n";
  // Write the calibrated geometry back into the JSON.
  for (std::size_t i = 0; i < design.jetty.dolphins.size(); ++i) {
    auto& jd = j["jetty"]["dolphins"][i];
    jd["position_m"] = {std::round(design.jetty.dolphins[i].hook_position_m.x() * 100) / 100,
                        std::round(design.jetty.dolphins[i].hook_position_m.y() * 100) / 100};
  }
  for (const auto& l : design.lines) {
    auto& f = j["fairleads"][l.fairlead_name];
    f["x_from_midship_m"] = std::round(l.fairlead_from_keel_midship_m.x() * 100) / 100;
    f["z_above_keel_m"] = std::round(l.fairlead_from_keel_midship_m.z() * 100) / 100;
  }
  std::ofstream(argv[2]) << j.dump(1) << "\n";
  return 0;
}
