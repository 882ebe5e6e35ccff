// Interval statistics of a record (report eq. 6.1-6.5) and Welch's spectrum.
#include "moorspec/timedomain/series_statistics.hpp"

#include <unsupported/Eigen/FFT>
#include <algorithm>
#include <cmath>
#include <vector>

namespace moorspec::timedomain {
namespace {

void mean_std(const std::vector<double>& v, double& mean, double& std) {
  mean = 0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double s = 0;
  for (double x : v) s += (x - mean) * (x - mean);
  std = v.size() > 1 ? std::sqrt(s / static_cast<double>(v.size() - 1)) : 0.0;
}

}  // namespace

SeriesStatistics series_statistics(const Eigen::VectorXd& y, double dt, const SeriesStatisticsOptions& o) {
  if (!(dt > 0) || !std::isfinite(dt)) throw ModelError("series statistics: time step must be positive");
  for (Eigen::Index i = 0; i < y.size(); ++i)
    if (!std::isfinite(y[i])) throw ModelError("series statistics: sample " + std::to_string(i) + " is not finite");
  const auto per = static_cast<Eigen::Index>(std::llround(o.interval_s / dt));
  SeriesStatistics s;
  s.intervals = per > 0 ? static_cast<std::size_t>(y.size() / per) : 0;
  if (s.intervals < 2)
    throw ModelError("series statistics: the record (" + std::to_string(static_cast<double>(y.size()) * dt) +
                     " s) holds fewer than two " + std::to_string(o.interval_s) + " s intervals");
  s.mean = y.mean();
  s.std = std::sqrt((y.array() - s.mean).square().sum() / static_cast<double>(y.size() - 1));
  s.observed_max = y.maxCoeff();
  s.observed_min = y.minCoeff();
  // eq. 6.1: per interval average, max and min as deviations from the average
  std::vector<double> maxima, minima;
  for (std::size_t i = 0; i < s.intervals; ++i) {
    const auto seg = y.segment(static_cast<Eigen::Index>(i) * per, per);
    const double avg = seg.mean();
    maxima.push_back(seg.maxCoeff() - avg);
    minima.push_back(avg - seg.minCoeff());
  }
  mean_std(maxima, s.mean_max_interval, s.std_max_interval);
  mean_std(minima, s.mean_min_interval, s.std_min_interval);
  // zero up-crossings about the mean, local maxima, cycles reaching the threshold
  long up = 0, peaks = 0, cycles_at = 0, samples_at = 0;
  bool reached = false;
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    if (y[i] <= o.threshold) {
      ++samples_at;
      reached = true;
    }
    if (i > 0 && y[i - 1] < s.mean && y[i] >= s.mean) {
      ++up;
      if (reached) ++cycles_at;
      reached = false;
    }
    if (i > 0 && i + 1 < y.size() && y[i] > y[i - 1] && y[i] >= y[i + 1]) ++peaks;
  }
  const double record = static_cast<double>(y.size()) * dt;
  s.tz_s = up > 0 ? record / static_cast<double>(up) : 0.0;
  s.cycles_per_interval = s.tz_s > 0 ? o.interval_s / s.tz_s : 0.0;
  const double ratio = peaks > 0 ? std::min(1.0, static_cast<double>(up) / static_cast<double>(peaks)) : 1.0;
  s.bandwidth_epsilon = std::sqrt(std::max(0.0, 1.0 - ratio * ratio));
  s.time_fraction_at_threshold = static_cast<double>(samples_at) / static_cast<double>(y.size());
  s.cycle_fraction_at_threshold = up > 0 ? static_cast<double>(cycles_at) / static_cast<double>(up) : 0.0;
  // eq. 6.4 / 6.5 from the interval maxima (consistent forms of statistics/)
  const double n_target = o.target_duration_s / o.interval_s;
  const statistics::MaximaSampleSummary mx = statistics::summarise_maxima(maxima, n_target);
  const statistics::MaximaSampleSummary mn = statistics::summarise_maxima(minima, n_target);
  s.max_duration_eq_6_4 = mx.expected_max_eq_6_4;
  s.max_duration_eq_6_5 = mx.expected_max_eq_6_5;
  s.narrow_band = s.bandwidth_epsilon <= o.narrow_band_epsilon;
  s.max_duration = s.narrow_band ? mx.expected_max_eq_6_4 : mx.expected_max_eq_6_5;
  s.min_duration = s.narrow_band ? mn.expected_max_eq_6_4 : mn.expected_max_eq_6_5;
  return s;
}

WelchSpectrum welch_spectrum(const Eigen::VectorXd& y, double dt, double segment_s) {
  const auto m = static_cast<Eigen::Index>(std::llround(segment_s / dt));
  if (m < 8 || y.size() < m)
    throw ModelError("Welch spectrum: the record (" + std::to_string(static_cast<double>(y.size()) * dt) +
                     " s) is shorter than one " + std::to_string(segment_s) + " s segment");
  std::vector<double> window(static_cast<std::size_t>(m));
  double wsum = 0;
  for (Eigen::Index i = 0; i < m; ++i) {
    window[static_cast<std::size_t>(i)] = 0.5 * (1.0 - std::cos(2.0 * units::pi * static_cast<double>(i) / static_cast<double>(m)));
    wsum += window[static_cast<std::size_t>(i)] * window[static_cast<std::size_t>(i)];
  }
  Eigen::FFT<double> fft;
  std::vector<double> seg(static_cast<std::size_t>(m));
  std::vector<std::complex<double>> spec;
  WelchSpectrum out;
  const Eigen::Index nf = m / 2 + 1;
  out.density = Eigen::VectorXd::Zero(nf);
  out.omega_rad_s.resize(nf);
  for (Eigen::Index k = 0; k < nf; ++k) out.omega_rad_s[k] = 2.0 * units::pi * static_cast<double>(k) / (static_cast<double>(m) * dt);
  for (Eigen::Index start = 0; start + m <= y.size(); start += m / 2) {
    const double mean = y.segment(start, m).mean();
    for (Eigen::Index i = 0; i < m; ++i)
      seg[static_cast<std::size_t>(i)] = (y[start + i] - mean) * window[static_cast<std::size_t>(i)];
    fft.fwd(spec, seg);
    for (Eigen::Index k = 0; k < nf; ++k) {
      // one-sided density in rad/s: 2 |Y|^2 dt / (2 pi sum w^2) (DC and Nyquist not doubled)
      const double factor = (k == 0 || (m % 2 == 0 && k == m / 2)) ? 1.0 : 2.0;
      out.density[k] += factor * std::norm(spec[static_cast<std::size_t>(k)]) * dt / (2.0 * units::pi * wsum);
    }
    ++out.segments;
  }
  out.density /= static_cast<double>(out.segments);
  return out;
}

}  // namespace moorspec::timedomain
