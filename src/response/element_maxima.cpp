#include "moorspec/response/element_maxima.hpp"

#include <algorithm>
#include <cmath>

#include "moorspec/core/option_check.hpp"
#include "moorspec/mooring/gaussian_linearisation.hpp"

namespace moorspec::response {

namespace {

/// Moments of the remainder D(A) = G(A) - F(x0) - k A over the eq. 6.3 distribution of A
/// (largest of N Rayleigh amplitudes of std sigma): F(a) = exp(-N exp(-a^2 / (2 sigma^2))),
/// density f(a) = F(a) N exp(-a^2 / (2 sigma^2)) a / sigma^2 on a > 0, an atom exp(-N) at a = 0
/// (where D = 0, so it adds nothing).
struct RemainderMoments {
  double mean_d = 0, mean_d2 = 0, mean_a = 0, mean_ad = 0;
};

RemainderMoments remainder_moments(const std::function<double(double)>& law, double x0, double slope, double sigma,
                                   double n_cycles) {
  RemainderMoments m;
  const double f0 = law(x0);
  const double a_hi = sigma * std::sqrt(2.0 * (std::log(n_cycles) + 40.0));  // 1 - F(a_hi) ~ e^-40
  const int panels = static_cast<int>(std::ceil(a_hi / (0.05 * sigma)));
  const double h = a_hi / panels;
  // The 8 Gauss-Legendre nodes of a panel in ascending order (offsets from the centre in h/2).
  double offsets[8], weights[8];
  for (int i = 0; i < 4; ++i) {
    offsets[3 - i] = -detail::kGl8Nodes[i];
    weights[3 - i] = detail::kGl8Weights[i];
    offsets[4 + i] = detail::kGl8Nodes[i];
    weights[4 + i] = detail::kGl8Weights[i];
  }
  double running_max = f0;  // G(a) = max over [0, a] of F(x0 + s), nodes ascending
  for (int p = 0; p < panels; ++p) {
    const double c = (p + 0.5) * h;
    for (int i = 0; i < 8; ++i) {
      const double a = c + 0.5 * h * offsets[i];
      const double e = std::exp(-0.5 * a * a / (sigma * sigma));
      const double density = std::exp(-n_cycles * e) * n_cycles * e * a / (sigma * sigma);
      const double w = 0.5 * h * weights[i] * density;
      running_max = std::max(running_max, law(x0 + a));
      const double d = running_max - f0 - slope * a;
      m.mean_d += w * d;
      m.mean_d2 += w * d * d;
      m.mean_a += w * a;
      m.mean_ad += w * a * d;
    }
  }
  return m;
}

}  // namespace

ElementLawMaxima element_law_maxima(const std::function<double(double)>& law, double x0, double slope,
                                    const QuantityStatistics& x, const StatisticsOptions& o) {
  require_valid(o, "response::element_law_maxima options");
  if (!std::isfinite(x0) || !std::isfinite(slope))
    throw ModelError("element_law_maxima: coordinate mean " + std::to_string(x0) + " m and slope " +
                     std::to_string(slope) + " N/m must be finite");
  ElementLawMaxima r;
  const double f0 = law(x0);
  r.mean_max_interval_N = r.max_duration_N = r.max_duration_exact_N = f0;
  if (!(x.std > 0.0)) return r;
  const double n = std::max(2.0, x.cycles_per_interval);  // as quantity_statistics (eq. 6.3 below 2 cycles)
  const double intervals = o.duration_s / o.interval_s;
  // Control variate: the linear part k A carries the Gaussian statistics of x exactly as
  // quantity_statistics gives them; the quadrature carries only the law's departure from it.
  const RemainderMoments one = remainder_moments(law, x0, slope, x.std, n);
  r.mean_max_interval_N = f0 + slope * x.mean_max_interval + one.mean_d;
  const double variance = slope * slope * x.std_max_interval * x.std_max_interval +
                          (one.mean_d2 - one.mean_d * one.mean_d) + 2.0 * slope * (one.mean_ad - one.mean_a * one.mean_d);
  r.std_max_interval_N = std::sqrt(std::max(0.0, variance));
  // Duration: the maximum of x over duration/interval x N cycles follows eq. 6.3 with that N.
  const RemainderMoments all = remainder_moments(law, x0, slope, x.std, n * intervals);
  r.max_duration_N = f0 + slope * x.max_duration + all.mean_d;
  r.max_duration_exact_N = f0 + slope * x.max_duration_exact + all.mean_d;
  return r;
}

}  // namespace moorspec::response
