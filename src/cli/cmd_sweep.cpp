// moorspec sweep DESIGN --vary k66|group:NAME.stiffness_scale|group:NAME.pretension --from A --to B
// --steps N: the curve of the report's figure 8.5 (yaw, sway, line-force maxima, natural periods).
#include <iostream>

#include "case_args.hpp"
#include "moorspec/optimise/sweep.hpp"
#include "moorspec/batch/progress.hpp"
#include "case_request.hpp"
#include "registry.hpp"

namespace moorspec::cli {
namespace {

using namespace moorspec::optimise;

struct SweepArgs {
  std::string design, hydro, vary;
  SeaArgs sea;
  double from = 0, to = 0;
  int steps = 0;
  double water_level_m = 0.0, loading_pct = 50.0;
  std::string linearisation = "tangent";  ///< of the lines and fenders (case_args.hpp)
  std::string maxima = "element-law";  ///< of the line maxima (case_args.hpp)
  bool json = false, quiet = false, progress = false;
};

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* sub = app.add_subcommand("sweep", "Response maxima and natural periods against k66, a group's stiffness or pretension (fig. 8.5)");
  sub->add_option("design", a->design, "berth design file (JSON)")->required();
  sub->add_option("--vary", a->vary, "k66 [GN m/rad] | group:NAME.stiffness_scale | lines.stiffness_scale (every line) | group:NAME.pretension [t] | group:NAME.pretension_scale | group:NAME.tail_length_m")->required();
  sub->add_option("--from", a->from, "first value")->required();
  sub->add_option("--to", a->to, "last value")->required();
  sub->add_option("--steps", a->steps, "number of values (>= 2)")->required();
  sub->add_option("--hydro", a->hydro, kHydroHelp);
  add_sea_options(sub, a->sea);
  sub->add_option("--water-level", a->water_level_m, "water level relative to chart datum [m]");
  sub->add_option("--loading", a->loading_pct, "loading condition [%]: 0 ballast .. 100 laden");
  sub->add_option("--linearisation", a->linearisation, "tangent (default) | equivalent: stiffness of the lines and fenders, the tangent at the static mean or the equivalent (Gaussian) one iterated with each sea state's response, as `response` (docs/linearisation.md §7)");
  sub->add_option("--maxima", a->maxima, "element-law (default, as `response`) | gaussian-force: maxima of the line and fender forces through their laws or of the linearised force taken Gaussian (docs/linearisation.md §8)");
  sub->add_flag("--json", a->json, "print one JSON object (units in the keys)");
  add_tending_option(sub);
  sub->add_flag("--quiet", a->quiet, "no progress on stderr");
  sub->add_flag("--progress", a->progress, "progress on stderr even when it is not a terminal");
  sub->callback([a, sub] {
    const response::ElementMaxima maxima = element_maxima_option(a->maxima);  // checked first
    const response::MooringLinearisation linearisation = mooring_linearisation_option(a->linearisation);
    const bool parametric = check_sea_options(a->sea, *sub);
    std::vector<DesignSeaState> seas;
    seas.push_back({"sea state", 1.0, sea_state(a->sea, parametric)});
    BerthCondition c;
    c.water_level_m = a->water_level_m;
    c.loading_pct = a->loading_pct;
    response::CaseRequest request = case_request(*sub, a->design, c.water_level_m, c.loading_pct, a->hydro, false, true);
    request.water_level_m = c.water_level_m;
    request.loading_pct = c.loading_pct;
    request.check_reach_at_converged_lengths_only = true;
    const response::BerthCase berth = response::prepare_case(request);
    EvaluatorOptions eo;
    eo.linearisation.maxima = maxima;
    eo.linearisation.method = linearisation;
    const SpectralEvaluator ev(berth.design, c, berth.database->database, seas, eo);
    if (batch::progress_enabled(a->quiet, a->progress) && a->steps > 50) std::cerr << "sweep: " << a->steps << " evaluations of " << a->vary << "\n";
    const SweepResult r = run_sweep(berth, ev, a->vary, a->from, a->to, a->steps);
    if (a->json) {
      print_json(to_json(r, berth, seas.front().sea));
      return;
    }
    std::cout << "  " << r.vary << " [" << r.unit << "]   k66 [GN m/rad]  T_sway  T_yaw [s]  yaw 2s  yaw max3h [deg]  sway max3h [m]  breast max3h [t]\n";
    for (const auto& p : r.points)
      if (!p.failure.empty())
        std::cout << "  " << std::setw(10) << fixed(p.value, 3) << "  no solution: " << p.failure << "\n";
      else
      std::cout << "  " << std::setw(10) << fixed(p.value, 3) << std::setw(14) << fixed(p.k66_GN_m_rad, 1) << std::setw(9)
                << fixed(p.natural_periods_s[1], 2) << std::setw(9) << fixed(p.natural_periods_s[5], 2) << std::setw(9)
                << fixed(p.yaw_significant_deg, 4) << std::setw(12) << fixed(p.yaw_max_3h_deg, 4) << std::setw(14)
                << fixed(p.sway_max_3h_m, 3) << std::setw(16) << fixed(p.breast_max_3h_t, 2) << "\n";
    const auto& yp = r.points[static_cast<std::size_t>(r.yaw_peak)];
    std::cout << " yaw maximum at " << fixed(yp.value, 3) << " " << r.unit << ": yaw natural period " << fixed(yp.natural_periods_s[5], 2)
              << " s, sea peak period " << fixed(r.sea_peak_period_s, 2) << " s\n";
    for (const auto& n : r.notes) std::cout << " note: " << n << "\n";
    for (const auto& w : response::case_warnings(berth)) std::cout << " warning: " << w.message << "\n";
  });
});

}  // namespace
}  // namespace moorspec::cli
