// moorspec yaw-fit DESIGN [--depths ..] [--directions ..] [--tp ..]: C_yaw of eq. 8.6 re-derived
// for the design's own ship and mooring from spectral runs over the validity box.
#include <iostream>

#include "common.hpp"
#include "moorspec/optimise/yaw_fit.hpp"
#include "moorspec/response/yaw.hpp"
#include "case_request.hpp"
#include "moorspec/batch/progress.hpp"
#include "registry.hpp"

namespace moorspec::cli {
namespace {

using namespace moorspec::optimise;

struct YawFitArgs {
  std::string design, hydro, depths, directions, tp;
  YawFitOptions options;
  bool json = false, quiet = false, progress = false;
};

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<YawFitArgs>();
  CLI::App* sub = app.add_subcommand("yaw-fit", "Re-derive C_yaw of the quick yaw expression (eq. 8.6) for this ship and mooring");
  sub->add_option("design", a->design, "berth design file (JSON)")->required();
  sub->add_option("--hydro", a->hydro, kHydroHelp);
  sub->add_option("--depths", a->depths, "water depths [m], comma-separated (default 15,16.5,17.7,20)");
  sub->add_option("--directions", a->directions, "wave directions [deg], comma-separated (default 140..170, 190..220)");
  sub->add_option("--tp", a->tp, "JONSWAP peak periods [s], comma-separated (default 12..22)");
  sub->add_option("--hs", a->options.hs_m, "significant wave height [m] (response linear in Hs; default 0.5)");
  sub->add_option("--gamma", a->options.gamma, "JONSWAP gamma [-] (default 3.3)");
  sub->add_option("--loading", a->options.loading_pct, "loading condition [%] (default 100, the report's loaded carrier)");
  sub->add_option("--fail-threshold", a->options.failure_threshold, "flag axis values whose mean C departs more [fraction, default 0.25]");
  sub->add_flag("--json", a->json, "print one JSON object");
  sub->add_flag("--quiet", a->quiet, "no progress on stderr");
  sub->add_flag("--progress", a->progress, "progress on stderr even when it is not a terminal");
  sub->callback([a] {
    if (!a->depths.empty()) a->options.depths_m = parse_number_list(a->depths, "--depths");
    if (!a->directions.empty()) a->options.directions_deg = parse_number_list(a->directions, "--directions");
    if (!a->tp.empty()) a->options.tp_s = parse_number_list(a->tp, "--tp");
    if (!(a->options.failure_threshold > 0 && a->options.failure_threshold < 10))
      throw InputError("<command line>", "--fail-threshold", "expected a fraction in (0, 10)");
    if (batch::progress_enabled(a->quiet, a->progress))
      std::cerr << "yaw-fit: " << a->options.depths_m.size() * a->options.directions_deg.size() * a->options.tp_s.size()
                << " spectral runs over " << a->options.depths_m.size() << " depths\n";
    const YawFitResult r = fit_yaw_expression(a->design, a->hydro, a->options);
    if (a->json) {
      print_json(to_json(r, a->design));
      return;
    }
    std::cout << "C_yaw mean " << r.c_mean << " m^-2 s^-2 (std " << r.c_std << ", min " << r.c_min << ", max " << r.c_max
              << ", least squares " << r.c_least_squares << "; report " << yaw::kCyawReport << ") over " << r.runs.size() << " runs\n";
    std::cout << "log fit exponents (form: 1): depth " << fixed(r.exponent_depth, 3) << ", |theta-180| "
              << fixed(r.exponent_direction, 3) << ", Tp(Tp-8) " << fixed(r.exponent_tp, 3) << "; rms log residual "
              << fixed(r.log_fit_rms, 3) << "\n";
    for (const auto& m : r.axis_means)
      std::cout << "  " << m.axis << " " << fixed(m.value, 2) << ": C/C_mean " << fixed(m.ratio_to_overall, 3)
                << (m.fails ? "  <- the form fails here" : "") << "\n";
    std::cout << "use: moorspec yaw-estimate ... --c-yaw " << r.c_mean << "\n";
  });
});

}  // namespace
}  // namespace moorspec::cli
