// Fitting eq. 8.6 to spectral runs over the validity box (yaw_fit.hpp).
#include "moorspec/optimise/yaw_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <set>

#include "moorspec/core/json_input.hpp"
#include "moorspec/optimise/spectral_evaluator.hpp"
#include "moorspec/response/yaw.hpp"

namespace moorspec::optimise {

namespace {

void check_axis(const std::vector<double>& v, const char* option, double lo, double hi, const char* unit) {
  if (v.empty()) throw InputError("<command line>", option, "expected at least one value");
  for (double x : v)
    if (!(x > lo && x < hi)) throw InputError("<command line>", option, "expected values in (" + std::to_string(lo) + ", " + std::to_string(hi) + ") " + unit);
}

}  // namespace

YawFitResult fit_yaw_expression(const std::string& design_file, const std::string& hydro, const YawFitOptions& o) {
  check_axis(o.depths_m, "--depths", 1.0, 200.0, "m");
  check_axis(o.directions_deg, "--directions", 0.0, 360.0, "deg");
  check_axis(o.tp_s, "--tp", 8.0, 40.0, "s (eq. 8.6 needs Tp > 8 s)");
  for (double d : o.directions_deg)
    if (std::abs(d - 180.0) < 1e-9) throw InputError("<command line>", "--directions", "180 deg gives |theta - 180| = 0 (eq. 8.6 is zero)");
  if (!(o.hs_m > 0)) throw InputError("<command line>", "--hs", "expected Hs > 0 m");
  YawFitResult r;
  const nlohmann::json base = parse_json_file(design_file);
  const double bottom = base.at("jetty").at("bottom_level_m").get<double>();
  for (double depth : o.depths_m) {
    nlohmann::json dj = base;
    BerthCondition c;
    c.water_level_m = bottom + depth;
    c.loading_pct = o.loading_pct;
    dj["pretension_reference"] = {{"water_level_m", c.water_level_m}, {"loading_pct", o.loading_pct}};
    response::CaseRequest request;
    request.design_path = design_file + " (depth " + std::to_string(depth) + " m)";
    request.design_json = std::move(dj);
    request.water_level_m = c.water_level_m;
    request.loading_pct = c.loading_pct;
    request.hydro = hydro;
    request.require_database = true;
    request.check_reach_at_converged_lengths_only = true;
    const response::BerthCase bc = response::prepare_case(request);
    append(r.warnings, response::case_warnings(bc), "depth " + std::to_string(depth) + " m: ");
    std::vector<DesignSeaState> seas;
    for (double dir : o.directions_deg)
      for (double tp : o.tp_s)
        seas.push_back({"", 1.0, waves::sea_state_from_parameters(o.hs_m, tp, o.gamma, dir, "none")});
    EvaluatorOptions eo;
    eo.omega_step_rad_s = o.frequency_step_rad_s;
    const SpectralEvaluator ev(bc.design, c, bc.database->database, seas, eo);
    const MooringEvaluation e = ev.evaluate(bc.design);
    std::size_t s = 0;
    for (double dir : o.directions_deg)
      for (double tp : o.tp_s) {
        YawFitRun run{depth, dir, tp, units::to_deg(e.stats[s][5].significant), 0.0, e.modes.period_s[5]};
        run.c_yaw = run.yaw_significant_deg / (depth * std::abs(dir - 180.0) * tp * (tp - 8.0) * o.hs_m);  // eq. 8.9
        r.runs.push_back(run);
        ++s;
      }
  }
  // Scatter of C_yaw.
  const double n = static_cast<double>(r.runs.size());
  double sxp = 0, spp = 0;
  r.c_min = r.c_max = r.runs.front().c_yaw;
  for (const auto& run : r.runs) {
    r.c_mean += run.c_yaw / n;
    r.c_min = std::min(r.c_min, run.c_yaw);
    r.c_max = std::max(r.c_max, run.c_yaw);
    const double p = run.depth_m * std::abs(run.direction_deg - 180.0) * run.tp_s * (run.tp_s - 8.0) * o.hs_m;
    sxp += run.yaw_significant_deg * p;
    spp += p * p;
  }
  for (const auto& run : r.runs) r.c_std += (run.c_yaw - r.c_mean) * (run.c_yaw - r.c_mean) / std::max(1.0, n - 1);
  r.c_std = std::sqrt(r.c_std);
  r.c_least_squares = sxp / spp;
  // Log-linear fit over the axes that vary.
  const bool vd = o.depths_m.size() > 1, vb = o.directions_deg.size() > 1, vt = o.tp_s.size() > 1;
  const int cols = 1 + vd + vb + vt;
  Eigen::MatrixXd A(static_cast<Eigen::Index>(r.runs.size()), cols);
  Eigen::VectorXd y(static_cast<Eigen::Index>(r.runs.size()));
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    const auto& run = r.runs[i];
    int k = 0;
    A(static_cast<Eigen::Index>(i), k++) = 1.0;
    if (vd) A(static_cast<Eigen::Index>(i), k++) = std::log(run.depth_m);
    if (vb) A(static_cast<Eigen::Index>(i), k++) = std::log(std::abs(run.direction_deg - 180.0));
    if (vt) A(static_cast<Eigen::Index>(i), k++) = std::log(run.tp_s * (run.tp_s - 8.0));
    y[static_cast<Eigen::Index>(i)] = std::log(std::max(run.yaw_significant_deg, 1e-300) / o.hs_m);
  }
  const Eigen::VectorXd coef = A.colPivHouseholderQr().solve(y);
  int k = 1;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.exponent_depth = vd ? coef[k++] : nan;
  r.exponent_direction = vb ? coef[k++] : nan;
  r.exponent_tp = vt ? coef[k++] : nan;
  r.log_fit_rms = std::sqrt((A * coef - y).squaredNorm() / n);
  // Per-axis means of C relative to the overall mean.
  auto axis = [&](const char* name, auto get, const std::vector<double>& values) {
    for (double v : values) {
      double sum = 0;
      int count = 0;
      for (const auto& run : r.runs)
        if (get(run) == v) { sum += run.c_yaw; ++count; }
      AxisMean m{name, v, sum / count, sum / count / r.c_mean, false};
      m.fails = std::abs(m.ratio_to_overall - 1.0) > o.failure_threshold;
      r.axis_means.push_back(m);
    }
  };
  axis("depth_m", [](const YawFitRun& x) { return x.depth_m; }, o.depths_m);
  axis("direction_deg", [](const YawFitRun& x) { return x.direction_deg; }, o.directions_deg);
  axis("tp_s", [](const YawFitRun& x) { return x.tp_s; }, o.tp_s);
  return r;
}

namespace {
nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
}  // namespace

nlohmann::json to_json(const YawFitResult& r, const std::string& design_file) {
  nlohmann::json out;
  out["design"] = design_file;
  out["expression"] = "X6,s = C_yaw d |theta - 180| Tp (Tp - 8 s) Hs (eq. 8.6), X6,s = 2 sigma_yaw in deg (eq. 8.7)";
  out["c_yaw"] = {{"mean", r.c_mean}, {"std", r.c_std}, {"min", r.c_min}, {"max", r.c_max},
                  {"least_squares", r.c_least_squares}, {"report", yaw::kCyawReport},
                  {"coefficient_of_variation", r.c_std / r.c_mean}};
  out["log_fit"] = {{"exponent_depth", number_or_null(r.exponent_depth)},
                    {"exponent_direction", number_or_null(r.exponent_direction)},
                    {"exponent_tp_tp_minus_8", number_or_null(r.exponent_tp)},
                    {"rms_log_residual", r.log_fit_rms},
                    {"form_requires", "all three exponents 1"}};
  nlohmann::json axes = nlohmann::json::array();
  for (const auto& m : r.axis_means)
    axes.push_back({{"axis", m.axis}, {"value", m.value}, {"c_mean", m.c_mean}, {"ratio_to_overall", m.ratio_to_overall},
                    {"form_fails", m.fails}});
  out["axis_means"] = axes;
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& x : r.runs)
    runs.push_back({{"depth_m", x.depth_m}, {"direction_deg", x.direction_deg}, {"tp_s", x.tp_s},
                    {"yaw_significant_deg", x.yaw_significant_deg}, {"c_yaw", x.c_yaw},
                    {"yaw_natural_period_s", x.yaw_natural_period_s}});
  out["runs"] = runs;
  out["use"] = "moorspec yaw-estimate ... --c-yaw " + std::to_string(r.c_mean);
  response::add_diagnostics(out, r.warnings);
  return out;
}

}  // namespace moorspec::optimise
