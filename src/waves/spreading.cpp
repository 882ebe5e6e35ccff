#include "moorspec/waves/spreading.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/quadrature.hpp"

namespace moorspec::waves {

namespace {

constexpr double kPi = units::pi;

// Half-width of the support of D(offset) [rad].
double support_half_width(const SpreadingSpec& spec) {
  return spec.type == SpreadingType::cosn ? 0.5 * kPi : kPi;
}

void validate(const SpreadingSpec& spec) {
  std::ostringstream o;
  switch (spec.type) {
    case SpreadingType::none:
      return;
    case SpreadingType::two_direction:
      if (!(spec.delta_rad >= 0.0 && spec.delta_rad <= 0.5 * kPi))
        o << "two-direction spreading: delta must be in [0, 90] deg, got "
          << units::to_deg(spec.delta_rad) << " deg";
      break;
    case SpreadingType::cos2s:
      if (!(spec.s > 0.0 && spec.s <= 1000.0))
        o << "cos-2s spreading: s must be in (0, 1000] [-], got " << spec.s;
      break;
    case SpreadingType::cosn:
      if (!(spec.n > 0.0 && spec.n <= 1000.0))
        o << "cos-n spreading: n must be in (0, 1000] [-], got " << spec.n;
      break;
    case SpreadingType::wrapped_normal:
      if (!(spec.sigma_rad > 0.0 && spec.sigma_rad <= kPi))
        o << "wrapped-normal spreading: sigma must be in (0, 180] deg, got "
          << units::to_deg(spec.sigma_rad) << " deg";
      break;
  }
  if (o.str().empty() && (spec.headings < 1 || spec.headings > 361))
    o << describe(spec) << ": headings must be in [1, 361], got " << spec.headings;
  if (!o.str().empty()) throw ModelError(o.str());
}

}  // namespace

double spreading_density_per_rad(const SpreadingSpec& spec, double offset) {
  switch (spec.type) {
    case SpreadingType::none:
    case SpreadingType::two_direction:
      return 0.0;
    case SpreadingType::cos2s: {
      if (std::abs(offset) > kPi) return 0.0;
      // D = Gamma(s+1) / (2 sqrt(pi) Gamma(s+1/2)) cos^2s(theta/2) (Longuet-Higgins et al. 1963;
      // Mitsuyasu et al. 1975), normalised on [-pi, pi]; log-gamma for large s.
      const double log_c = std::lgamma(spec.s + 1.0) - std::lgamma(spec.s + 0.5) -
                           std::log(2.0 * std::sqrt(kPi));
      const double c = std::cos(0.5 * offset);
      if (c <= 0.0) return 0.0;
      return std::exp(log_c + 2.0 * spec.s * std::log(c));
    }
    case SpreadingType::cosn: {
      if (std::abs(offset) > 0.5 * kPi) return 0.0;
      // D = Gamma(n/2+1) / (sqrt(pi) Gamma(n/2+1/2)) cos^n(theta), normalised on [-pi/2, pi/2].
      const double log_c = std::lgamma(0.5 * spec.n + 1.0) - std::lgamma(0.5 * spec.n + 0.5) -
                           0.5 * std::log(kPi);
      const double c = std::cos(offset);
      if (c <= 0.0) return 0.0;
      return std::exp(log_c + spec.n * std::log(c));
    }
    case SpreadingType::wrapped_normal: {
      if (std::abs(offset) > kPi) return 0.0;
      // Sum of the images theta + 2 pi k; sigma <= pi makes |k| <= 4 enough (e^-(8pi/pi)^2/2).
      double sum = 0.0;
      for (int k = -4; k <= 4; ++k) {
        const double z = (offset + 2.0 * kPi * k) / spec.sigma_rad;
        sum += std::exp(-0.5 * z * z);
      }
      return sum / (spec.sigma_rad * std::sqrt(2.0 * kPi));
    }
  }
  return 0.0;
}

std::vector<HeadingWeight> discretise_spreading(const SpreadingSpec& spec, double mean_heading_rad) {
  if (!std::isfinite(mean_heading_rad))
    throw ModelError("discretise_spreading: mean heading must be finite [rad]");
  validate(spec);
  if (spec.type == SpreadingType::none) return {{mean_heading_rad, 1.0}};
  if (spec.type == SpreadingType::two_direction) {
    // Report §6.4.4: equal energy (Hs_i = Hs/sqrt 2), (theta_1 + theta_2)/2 = theta.
    if (spec.delta_rad == 0.0) return {{mean_heading_rad, 1.0}};
    return {{mean_heading_rad - spec.delta_rad, 0.5}, {mean_heading_rad + spec.delta_rad, 0.5}};
  }
  const int n = spec.headings;
  if (n == 1) return {{mean_heading_rad, 1.0}};
  auto density = [&](double x) { return spreading_density_per_rad(spec, x); };
  const double support = support_half_width(spec);
  // Window +-W holding all but 1e-3 of the energy (bisection on the symmetric central mass), so
  // that the headings sit where the energy is; the tails are folded into the outer bins.
  auto central_mass = [&](double w) { return 2.0 * detail::integrate(density, 0.0, w, 1e-10, 1e-14); };
  double lo = 0.0, hi = support;
  if (central_mass(hi) - 1.0 > -1e-3) {
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      if (central_mass(mid) < 1.0 - 1e-3) lo = mid;
      else hi = mid;
    }
  }
  const double window = hi;
  const double width = 2.0 * window / n;
  std::vector<HeadingWeight> out;
  out.reserve(static_cast<std::size_t>(n));
  double total = 0.0;
  for (int i = 0; i < n; ++i) {
    const double a = i == 0 ? -support : -window + i * width;
    const double b = i == n - 1 ? support : -window + (i + 1) * width;
    const double centre = -window + (i + 0.5) * width;
    const double w = detail::integrate(density, a, b, 1e-11, 1e-15);
    out.push_back({mean_heading_rad + centre, w});
    total += w;
  }
  // Renormalise (quadrature error ~1e-11) and symmetrise so the mean direction is kept exactly.
  for (int i = 0; i < n / 2; ++i) {
    const double w = 0.5 * (out[i].weight + out[n - 1 - i].weight);
    out[i].weight = out[n - 1 - i].weight = w;
  }
  for (auto& h : out) h.weight /= total;
  return out;
}

std::string describe(const SpreadingSpec& spec) {
  std::ostringstream o;
  o << std::setprecision(4);
  switch (spec.type) {
    case SpreadingType::none:
      o << "long-crested";
      break;
    case SpreadingType::two_direction:
      o << "two-direction +-" << units::to_deg(spec.delta_rad) << " deg";
      break;
    case SpreadingType::cos2s:
      o << "cos-2s s=" << spec.s << " (" << spec.headings << " headings)";
      break;
    case SpreadingType::cosn:
      o << "cos-n n=" << spec.n << " (" << spec.headings << " headings)";
      break;
    case SpreadingType::wrapped_normal:
      o << "wrapped-normal sigma=" << units::to_deg(spec.sigma_rad) << " deg (" << spec.headings
        << " headings)";
      break;
  }
  return o.str();
}

}  // namespace moorspec::waves
