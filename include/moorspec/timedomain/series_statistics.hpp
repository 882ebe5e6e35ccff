// Statistics of a sampled record as the report processes measured and simulated series (ch. 5.3.2,
// 6.3): per 10-minute interval the average, maximum and minimum as deviations from the average
// (eq. 6.1); the mean and std of those maxima and minima; the expected 3-hour maximum from them by
// eq. 6.4 (narrow band, Gumbel in a^2) or eq. 6.5 (Gumbel in a), statistics::summarise_maxima; the
// same bandwidth rule as `response` picks the form. Also the record's spectrum by Welch's method.
#pragma once

#include <Eigen/Dense>
#include <string>

#include "moorspec/core/core.hpp"
#include "moorspec/statistics/statistics.hpp"

namespace moorspec::timedomain {

struct SeriesStatisticsOptions {
  double interval_s = 600.0;          ///< eq. 6.1 interval
  double target_duration_s = 10800.0; ///< 3 h = 18 intervals (eq. 6.4/6.5)
  double narrow_band_epsilon = 0.6;   ///< eq. 6.4 when eps <= this (as response::StatisticsOptions)
  /// Slack/contact-loss level [unit of the series]: fractions of time and of cycles at or below it.
  double threshold = -std::numeric_limits<double>::infinity();
};

struct SeriesStatistics {
  std::size_t intervals = 0;
  double mean = 0;                    ///< record mean [u]
  double std = 0;                     ///< record standard deviation about the mean [u]
  double tz_s = 0;                    ///< mean zero-upcrossing period about the mean [s]
  double bandwidth_epsilon = 0;       ///< sqrt(1 - (N_zero-up / N_maxima)^2) from the counts [-]
  double cycles_per_interval = 0;     ///< interval / Tz
  double mean_max_interval = 0;       ///< mean of max(p)_i (eq. 6.1, deviation from the interval average)
  double std_max_interval = 0;
  double mean_min_interval = 0;       ///< mean of |min(p)_i| (magnitudes)
  double std_min_interval = 0;
  double max_duration = 0;            ///< 3-h maximum (deviation) by the chosen form
  double max_duration_eq_6_4 = 0, max_duration_eq_6_5 = 0;
  double min_duration = 0;            ///< 3-h minimum magnitude by the same form
  bool narrow_band = true;            ///< eq. 6.4 chosen
  double observed_max = 0, observed_min = 0;  ///< absolute extremes of the record [u]
  double time_fraction_at_threshold = 0;      ///< fraction of samples <= threshold [-]
  double cycle_fraction_at_threshold = 0;     ///< fraction of zero-upcrossing cycles reaching it [-]
};

/// ModelError for fewer than 2 whole intervals (eq. 6.4/6.5 need a std), non-finite samples
/// (naming the index), non-positive step.
SeriesStatistics series_statistics(const Eigen::VectorXd& samples, double time_step_s,
                                   const SeriesStatisticsOptions& options = {});

/// One-sided spectrum by Welch's method (Hann window, 50 % overlap, segment_s long segments,
/// mean removed per segment), in [u^2 s/rad] on omega_k = 2 pi k / segment [rad/s]; its integral
/// over omega is the variance. ModelError when the record is shorter than one segment.
struct WelchSpectrum {
  Eigen::VectorXd omega_rad_s;
  Eigen::VectorXd density;
  int segments = 0;
};
WelchSpectrum welch_spectrum(const Eigen::VectorXd& samples, double time_step_s, double segment_s = 1200.0);

}  // namespace moorspec::timedomain
