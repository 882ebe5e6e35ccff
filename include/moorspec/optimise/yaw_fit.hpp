// Re-deriving the report's quick yaw expression (eq. 8.6, section 8.2.2) for a design's own ship
// and mooring: spectral runs over the validity box (depth, direction, Tp), the coefficient
//
//     C_yaw = X6,s / (d |theta - 180 deg| Tp (Tp - 8 s) Hs)     (eq. 8.9; X6,s = 2 sigma, eq. 8.7, in deg)
//
// per run, its mean and scatter, and where the form fails: the exponents of a log-linear fit
// X6,s ~ d^a |theta - 180|^b (Tp (Tp - 8))^c (the form needs a = b = c = 1) and the per-axis mean
// of C_yaw relative to the overall mean. The line lengths are set from the pretensions at each
// depth's water level (the same mooring re-tensioned, as the report's runs kept k66 fixed).
// First-order (wave-frequency) yaw, as the expression describes (8.2.1).
#pragma once

#include <string>
#include <vector>

#include "moorspec/response/berth_case.hpp"

namespace moorspec::optimise {

struct YawFitOptions {
  std::vector<double> depths_m = {15.0, 16.5, 17.7, 20.0};     ///< the default hydro/ depths
  std::vector<double> directions_deg = {140, 150, 160, 170, 190, 200, 210, 220};
  std::vector<double> tp_s = {12, 14, 16, 18, 20, 22};
  double hs_m = 0.5;
  double gamma = 3.3;
  double loading_pct = 100.0;       ///< the report's C_yaw: loaded 125,000 m3 carrier
  double frequency_step_rad_s = 0.004;
  double failure_threshold = 0.25;  ///< an axis value whose mean C departs more than this [-] is flagged
};

struct YawFitRun {
  double depth_m = 0, direction_deg = 0, tp_s = 0;
  double yaw_significant_deg = 0;   ///< X6,s = 2 sigma (eq. 8.7)
  double c_yaw = 0;                 ///< eq. 8.9 [m^-2 s^-2]
  double yaw_natural_period_s = 0;
};

struct AxisMean {
  std::string axis;                 ///< "depth_m", "direction_deg", "tp_s"
  double value = 0;
  double c_mean = 0;
  double ratio_to_overall = 0;      ///< c_mean / overall mean
  bool fails = false;               ///< |ratio - 1| > failure_threshold
};

struct YawFitResult {
  std::vector<YawFitRun> runs;
  double c_mean = 0, c_std = 0, c_min = 0, c_max = 0;
  double c_least_squares = 0;       ///< min sum (X - C P)^2: sum X P / sum P^2
  double exponent_depth = 0, exponent_direction = 0, exponent_tp = 0;  ///< log-linear fit
  double log_fit_rms = 0;           ///< rms residual of the log fit [-] (natural log)
  std::vector<AxisMean> axis_means;
  Diagnostics warnings;             ///< each depth's case warnings, "depth D m: " before each
};

/// The runs and the fit. InputError for empty or non-positive axes, Tp <= 8 s (eq. 8.6 is zero or
/// negative there), a direction at 180 deg (|theta - 180| = 0).
YawFitResult fit_yaw_expression(const std::string& design_file, const std::string& hydro_stem_or_directory,
                                const YawFitOptions& options);

/// The `yaw-fit --json` object: C_yaw statistics beside the report's, the log-linear fit, the
/// per-axis means, every run, and the warnings.
nlohmann::json to_json(const YawFitResult& r, const std::string& design_file);

}  // namespace moorspec::optimise
