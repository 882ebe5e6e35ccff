// moorspec optimise DESIGN --spec OPT.json [--seas SEAS.json] [--hydro STEM|DIR] --out NEW.json:
// NLopt optimisation of the mooring (docs/optimisation.md); writes the optimised design file.
#include <chrono>
#include <fstream>
#include <iostream>

#include "common.hpp"
#include "moorspec/optimise/berth_case.hpp"
#include "moorspec/optimise/design_optimiser.hpp"
#include "registry.hpp"
#include "source_dir.hpp"

namespace moorspec::cli {
namespace {

using namespace moorspec::optimise;

struct OptimiseArgs {
  std::string design, spec, seas, hydro, out;
  bool json = false, quiet = false;
};

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<OptimiseArgs>();
  CLI::App* sub = app.add_subcommand("optimise", "Optimise the mooring (NLopt) against design sea states; writes the new design");
  sub->add_option("design", a->design, "berth design file (JSON)")->required();
  sub->add_option("--spec", a->spec, "optimisation file (JSON, docs/optimisation.md)")->required();
  sub->add_option("--seas", a->seas, "design sea states (JSON: sea_states list or scatter table); replaces the spec's");
  sub->add_option("--hydro", a->hydro, "hydro database stem or directory (default: hydro/ in the repository)");
  sub->add_option("--out", a->out, "write the optimised design file here")->required();
  sub->add_flag("--json", a->json, "print one JSON object (units in the keys)");
  sub->add_flag("--quiet", a->quiet, "no progress on stderr");
  sub->callback([a] {
    const auto t0 = std::chrono::steady_clock::now();
    const nlohmann::json design_json = parse_json_file(a->design);
    OptimisationSpec spec = read_optimisation_spec(a->spec, design_json, a->design);
    if (!a->seas.empty()) spec.seas = read_design_sea_states_file(a->seas);
    if (spec.seas.empty())
      throw InputError(a->spec, "sea_states", "no design sea states: give \"sea_states\"/\"scatter\" in the file or --seas");
    const std::string hydro = a->hydro.empty() ? std::string(moorspec::configured_source_dir()) + "/hydro" : a->hydro;
    BerthCase c = load_berth_case(a->design, hydro, spec.berth);
    EvaluatorOptions eo;
    eo.omega_step_rad_s = spec.frequency_step_rad_s;
    const SpectralEvaluator evaluator(c.design, c.condition, c.database.database, spec.seas, eo);
    const DesignAssessor assessor(c.design_json, a->design, spec, evaluator);
    auto last = std::chrono::steady_clock::now();
    auto progress = [&](const OptimisationProgress& p) {
      if (a->quiet) return;
      const auto now = std::chrono::steady_clock::now();
      if (std::chrono::duration<double>(now - last).count() < 1.0) return;
      last = now;
      std::cerr << "optimise: evaluation " << p.evaluation << "/" << p.budget << " (" << p.stage << ", combination "
                << p.combination << "/" << p.combinations << "), best objective " << fixed(p.best_objective, 4) << ", "
                << fixed(p.seconds, 1) << " s\n";
    };
    const OptimisationResult r = optimise_design(assessor, progress);
    {
      std::ofstream f(a->out);
      if (!f) throw InputError(a->out, "", "cannot write the optimised design file");
      nlohmann::json d = r.best_design;
      d["notes"] = std::string(d.value("notes", "")) + (d.contains("notes") ? " " : "") +
                   "Optimised by moorspec optimise with " + a->spec + " (" + std::to_string(r.evaluations) + " evaluations).";
      f << d.dump(1) << "\n";
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!a->quiet) std::cerr << "optimise: " << r.evaluations << " evaluations in " << fixed(r.seconds, 2) << " s; wrote " << a->out << "\n";
    if (a->json) {
      nlohmann::json out;
      out["kind"] = "optimise";  // for `moorspec report`
      out["design"] = a->design;
      out["spec"] = a->spec;
      out["optimised_design"] = a->out;
      out["hydro"] = c.database.description;
      out["berth"] = {{"water_level_m", spec.berth.water_level_m}, {"loading_pct", spec.berth.loading_pct},
                      {"water_depth_m", c.water_depth_m}};
      nlohmann::json seas = nlohmann::json::array();
      for (const auto& s : evaluator.sea_states()) seas.push_back({{"name", s.name}, {"probability", s.probability}});
      out["sea_states"] = seas;
      out["frequency_grid"] = {{"count", evaluator.omega_rad_s().size()}, {"step_rad_s", spec.frequency_step_rad_s},
                               {"from_rad_s", evaluator.omega_rad_s()[0]},
                               {"to_rad_s", evaluator.omega_rad_s()[evaluator.omega_rad_s().size() - 1]}};
      out["algorithm"] = {{"global", to_string(spec.algorithm.global)}, {"local", to_string(spec.algorithm.local)},
                          {"max_evaluations", spec.algorithm.max_evaluations}, {"max_time_s", spec.algorithm.max_time_s},
                          {"seed", spec.algorithm.seed}, {"penalty", spec.algorithm.penalty},
                          {"discrete", "enumerated: every combination of choices optimised separately"},
                          {"discrete_combinations", r.combinations}};
      nlohmann::json vars = nlohmann::json::array();
      for (std::size_t i = 0; i < spec.variables.size(); ++i) {
        const auto& v = spec.variables[i];
        nlohmann::json e = {{"name", v.name}, {"unit", v.unit},
                            {"baseline", variable_value_json(v, r.baseline_point[i])},
                            {"optimised", variable_value_json(v, r.best_point[i])}};
        if (v.discrete) e["choices"] = v.choices;
        else e["bounds"] = {v.lower, v.upper};
        vars.push_back(e);
      }
      out["variables"] = vars;
      out["baseline"] = assessment_json(r.baseline, spec);
      out["optimised"] = assessment_json(r.best, spec);
      out["evaluations"] = r.evaluations;
      out["seconds"] = seconds;
      out["seconds_per_evaluation"] = r.seconds / std::max(1, r.evaluations);
      out["stages"] = r.stages;
      nlohmann::json hist = nlohmann::json::array();
      for (const auto& h : r.history)
        hist.push_back({{"evaluation", h.evaluation}, {"stage", h.stage}, {"objective", h.objective},
                        {"max_violation", h.max_violation},
                        {"best_feasible", std::isfinite(h.best_feasible) ? nlohmann::json(h.best_feasible) : nlohmann::json(nullptr)},
                        {"failed", h.failed}});
      out["history"] = hist;
      out["notes"] = r.notes;
      out["warnings"] = c.warnings;
      out["first_order_only"] = "objective and constraints from the wave-frequency response; slow drift and mean drift "
                                "are not in the optimisation (rerun `response` on the written design for them)";
      print_json(out);
    } else {
      std::cout << "variables:\n";
      for (std::size_t i = 0; i < spec.variables.size(); ++i)
        std::cout << "  " << spec.variables[i].name << ": " << variable_value_json(spec.variables[i], r.baseline_point[i]).dump()
                  << " -> " << variable_value_json(spec.variables[i], r.best_point[i]).dump() << "\n";
      std::cout << "objective (normalised): " << fixed(r.baseline.objective, 4) << " -> " << fixed(r.best.objective, 4) << "\n";
      for (std::size_t k = 0; k < r.best.constraints.size(); ++k) {
        const auto& b = r.baseline.constraints[k];
        const auto& o = r.best.constraints[k];
        std::cout << "  " << o.name << ": " << fixed(b.value, 3) << " -> " << fixed(o.value, 3) << " " << o.unit << " (limit "
                  << fixed(o.limit, 3) << ")\n";
      }
      std::cout << "natural periods [s]:";
      for (int i : {0, 1, 5})
        std::cout << " " << kModeNames[i] << " " << fixed(r.baseline.natural_periods_s[i], 2) << " -> "
                  << fixed(r.best.natural_periods_s[i], 2);
      std::cout << "\nevaluations " << r.evaluations << ", " << fixed(r.seconds, 2) << " s; optimised design: " << a->out << "\n";
    }
  });
});

}  // namespace
}  // namespace moorspec::cli
