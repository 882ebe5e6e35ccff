// moorspec yaw-estimate: the report's C_yaw expression (eq. 8.6) with eq. 8.7, 8.10 and 8.12.
#include <iostream>

#include "case_request.hpp"
#include "moorspec/response/yaw_case.hpp"
#include "common.hpp"
#include "moorspec/response/yaw.hpp"
#include "registry.hpp"

namespace moorspec::cli {
namespace {

struct YawArgs {
  double depth_m = 0, direction_deg = 0, tp_s = 0, hs_m = 0;
  std::optional<double> tz_s;
  std::string design;
  double loading_pct = 50.0;
  double c_yaw = yaw::kCyawReport;
  bool json = false;
};

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<YawArgs>();
  CLI::App* sub = app.add_subcommand("yaw-estimate", "Quick upper-limit yaw and breast-line estimate (report eq. 8.6-8.13)");
  sub->add_option("--depth", a->depth_m, "water depth [m]")->required();
  sub->add_option("--direction", a->direction_deg, "wave direction (travelling to; stern-on 0, head-on 180) [deg]")->required();
  sub->add_option("--tp", a->tp_s, "JONSWAP swell peak period [s]")->required();
  sub->add_option("--hs", a->hs_m, "JONSWAP swell significant wave height [m]")->required();
  sub->add_option("--tz", a->tz_s, "zero-crossing period of the yaw response [s] (default: Tp)");
  sub->add_option("--design", a->design, "berth design: adds breast-line estimates (eq. 8.10) and the mass-spring yaw period");
  sub->add_option("--loading", a->loading_pct, "loading condition with --design [%]");
  sub->add_option("--c-yaw", a->c_yaw, "empirical constant [m^-2 s^-2] (report: 7.5e-6)");
  sub->add_flag("--json", a->json, "print one JSON object");
  sub->callback([a, sub] {
    yaw::EstimateInputs in;
    in.depth_m = a->depth_m;
    in.direction_deg = a->direction_deg;
    in.tp_s = a->tp_s;
    in.hs_m = a->hs_m;
    in.tz_s = a->tz_s;
    in.c_yaw = a->c_yaw;
    std::optional<response::BerthCase> c;
    if (!a->design.empty()) {
      response::CaseRequest request = case_request(*sub, a->design, 0.0, a->loading_pct, "none", false, false);
      request.water_depth_m = a->depth_m;
      c = response::prepare_case(request);
    }
    const yaw::YawCaseResult r = yaw::run_yaw_case(in, c ? &*c : nullptr);
    const nlohmann::json out = yaw::to_json(r, c ? &*c : nullptr);
    if (a->json) {
      print_json(out);
      return;
    }
    std::cout << yaw::full_report(r, c ? &*c : nullptr);
  });
});

}  // namespace
}  // namespace moorspec::cli
