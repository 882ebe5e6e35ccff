// moorspec optimise DESIGN --spec OPT.json [--seas SEAS.json] [--hydro STEM|DIR] --out NEW.json:
// NLopt optimisation of the mooring (docs/optimisation.md); writes the optimised design file.
#include <chrono>
#include <fstream>
#include <iostream>

#include "case_args.hpp"
#include "case_request.hpp"
#include "common.hpp"
#include "moorspec/optimise/design_optimiser.hpp"
#include "moorspec/batch/progress.hpp"
#include "registry.hpp"

namespace moorspec::cli {
namespace {

using namespace moorspec::optimise;

struct OptimiseArgs {
  std::string design, spec, seas, hydro, out;
  std::string linearisation = "tangent";  ///< of the lines and fenders (case_args.hpp)
  std::string maxima = "element-law";  ///< of the objective and constraints (case_args.hpp)
  bool json = false, quiet = false, progress_forced = false;
};

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<OptimiseArgs>();
  CLI::App* sub = app.add_subcommand("optimise", "Optimise the mooring (NLopt) against design sea states; writes the new design");
  sub->add_option("design", a->design, "berth design file (JSON)")->required();
  sub->add_option("--spec", a->spec, "optimisation file (JSON, docs/optimisation.md)")->required();
  sub->add_option("--seas", a->seas, "design sea states (JSON: sea_states list or scatter table); replaces the spec's");
  sub->add_option("--hydro", a->hydro, kHydroHelp);
  sub->add_option("--out", a->out, "write the optimised design file here")->required();
  sub->add_option("--linearisation", a->linearisation, "tangent (default) | equivalent: stiffness of the lines and fenders, the tangent at the static mean or the equivalent (Gaussian) one iterated with each sea state's response, as `response` (docs/linearisation.md §7)");
  sub->add_option("--maxima", a->maxima, "element-law (default, as `response`) | gaussian-force: maxima of the line and fender forces through their laws or of the linearised force taken Gaussian (docs/linearisation.md §8)");
  sub->add_flag("--json", a->json, "print one JSON object (units in the keys)");
  add_tending_option(sub);
  sub->add_flag("--quiet", a->quiet, "no progress on stderr");
  sub->add_flag("--progress", a->progress_forced, "progress on stderr even when it is not a terminal");
  sub->callback([a, sub] {
    const auto t0 = std::chrono::steady_clock::now();
    const response::ElementMaxima maxima = element_maxima_option(a->maxima);  // checked first
    const response::MooringLinearisation linearisation = mooring_linearisation_option(a->linearisation);
    const nlohmann::json design_json = parse_json_file(a->design);
    OptimisationSpec spec = read_optimisation_spec(a->spec, design_json, a->design);
    if (!a->seas.empty()) spec.seas = read_design_sea_states_file(a->seas);
    if (spec.seas.empty())
      throw InputError(a->spec, "sea_states", "no design sea states: give \"sea_states\"/\"scatter\" in the file or --seas");
    response::CaseRequest request = case_request(*sub, a->design, spec.berth.water_level_m, spec.berth.loading_pct,
                                                 a->hydro, false, true);
    request.design_json = design_json;
    request.water_level_m = spec.berth.water_level_m;
    request.loading_pct = spec.berth.loading_pct;
    request.check_reach_at_converged_lengths_only = true;
    const response::BerthCase c = response::prepare_case(request);
    EvaluatorOptions eo;
    eo.omega_step_rad_s = spec.frequency_step_rad_s;
    eo.linearisation.maxima = maxima;
    eo.linearisation.method = linearisation;
    const SpectralEvaluator evaluator(c.design, c.condition, c.database->database, spec.seas, eo);
    const DesignAssessor assessor(c.design_json, a->design, spec, evaluator);
    auto last = std::chrono::steady_clock::now();
    const bool show_progress = batch::progress_enabled(a->quiet, a->progress_forced);
    auto progress = [&](const OptimisationProgress& p) {
      if (!show_progress) return;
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
      // The design's relative "hydro" field must still lead to the database from the new file's directory.
      nlohmann::json d = rebase_design_paths(r.best_design, a->design, a->out);
      d["notes"] = std::string(d.value("notes", "")) + (d.contains("notes") ? " " : "") +
                   "Optimised by moorspec optimise with " + a->spec + " (" + std::to_string(r.evaluations) + " evaluations).";
      f << d.dump(1) << "\n";
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!a->quiet) std::cerr << "optimise: " << r.evaluations << " evaluations in " << fixed(r.seconds, 2) << " s; wrote " << a->out << "\n";
    if (a->json) {
      print_json(to_json(r, spec, c, evaluator, {a->design, a->spec, a->out}, seconds));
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
