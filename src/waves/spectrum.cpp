#include "moorspec/waves/spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/quadrature.hpp"

namespace moorspec::waves {

namespace {

void require_in_range(double value, double min, double max, const char* name, const char* unit,
                      const char* where, bool min_exclusive = false) {
  const bool ok = std::isfinite(value) && (min_exclusive ? value > min : value >= min) && value <= max;
  if (!ok) {
    std::ostringstream o;
    o << where << ": " << name << " must be in " << (min_exclusive ? "(" : "[") << min << ", "
      << max << "] [" << unit << "], got " << value;
    throw ModelError(o.str());
  }
}

// JONSWAP shape without the normalisation alpha, evaluated in log form so that omega -> 0
// gives exp(-huge) = 0 rather than inf * 0.
double jonswap_shape(double omega, double hs, double wp, double gamma, double sa, double sb) {
  if (!(omega > 0.0)) return 0.0;
  const double x = omega / wp;                  // omega / omega_p
  const double x4 = x * x * x * x;
  const double sigma = omega <= wp ? sa : sb;
  const double r = std::exp(-(x - 1.0) * (x - 1.0) / (2.0 * sigma * sigma));
  const double log_value = -5.0 * std::log(x) - 1.25 / x4 + r * std::log(gamma);
  // (5/16) Hs^2 wp^4 omega^-5 = (5/16) Hs^2 / wp * x^-5
  return 5.0 / 16.0 * hs * hs / wp * std::exp(log_value);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
JonswapSpectrum::JonswapSpectrum(const JonswapParameters& p) : parameters_(p) {
  const char* where = "JONSWAP spectrum";
  require_in_range(p.hs_m, 0.0, 100.0, "hs_m", "m", where, true);
  require_in_range(p.tp_s, 0.0, 1000.0, "tp_s", "s", where, true);
  require_in_range(p.gamma, 1.0, 20.0, "gamma", "-", where);
  require_in_range(p.sigma_a, 0.0, 1.0, "sigma_a", "-", where, true);
  require_in_range(p.sigma_b, 0.0, 1.0, "sigma_b", "-", where, true);
  omega_p_ = 2.0 * units::pi / p.tp_s;
  // Numerical normalisation: alpha = (Hs^2/16) / m0(shape) on [0, inf) (the shape is
  // self-similar in omega/omega_p, so this depends on gamma and the sigmas only).
  alpha_ = 1.0;
  const double m0 = spectral_moment(*this, 0);
  alpha_ = p.hs_m * p.hs_m / 16.0 / m0;
}

double JonswapSpectrum::shape(double omega) const {
  return jonswap_shape(omega, parameters_.hs_m, omega_p_, parameters_.gamma, parameters_.sigma_a,
                       parameters_.sigma_b);
}

double JonswapSpectrum::density_m2s_rad(double omega) const { return alpha_ * shape(omega); }

FrequencyRange JonswapSpectrum::support_rad_s() const {
  // Below 0.3 omega_p the density is < exp(-1.25/0.0081) ~ 1e-67 of its scale; above, an
  // omega^-5 tail (m0 beyond 5 omega_p is ~ 1e-4 of the total).
  return {0.3 * omega_p_, std::numeric_limits<double>::infinity()};
}

std::string JonswapSpectrum::describe() const {
  std::ostringstream o;
  o << std::fixed << std::setprecision(3) << "JONSWAP Hs=" << parameters_.hs_m << " m Tp="
    << parameters_.tp_s << " s gamma=" << std::setprecision(2) << parameters_.gamma;
  return o.str();
}

SpectrumPtr make_jonswap(const JonswapParameters& parameters) {
  return std::make_shared<JonswapSpectrum>(parameters);
}

namespace {
// Pierson-Moskowitz is JONSWAP with gamma = 1 (alpha = 1 analytically: checked in the tests).
class PiersonMoskowitzSpectrum final : public WaveSpectrum {
 public:
  PiersonMoskowitzSpectrum(double hs_m, double tp_s) : hs_(hs_m), tp_(tp_s) {
    require_in_range(hs_m, 0.0, 100.0, "hs_m", "m", "Pierson-Moskowitz spectrum", true);
    require_in_range(tp_s, 0.0, 1000.0, "tp_s", "s", "Pierson-Moskowitz spectrum", true);
    wp_ = 2.0 * units::pi / tp_s;
  }
  double density_m2s_rad(double omega) const override {
    return jonswap_shape(omega, hs_, wp_, 1.0, 0.07, 0.09);
  }
  double peak_frequency_rad_s() const override { return wp_; }
  FrequencyRange support_rad_s() const override {
    return {0.3 * wp_, std::numeric_limits<double>::infinity()};
  }
  std::string describe() const override {
    std::ostringstream o;
    o << std::fixed << std::setprecision(3) << "Pierson-Moskowitz Hs=" << hs_ << " m Tp=" << tp_
      << " s";
    return o.str();
  }

 private:
  double hs_, tp_, wp_;
};
}  // namespace

SpectrumPtr make_pierson_moskowitz(double hs_m, double tp_s) {
  return std::make_shared<PiersonMoskowitzSpectrum>(hs_m, tp_s);
}

// ---------------------------------------------------------------------------------------------
TabulatedSpectrum::TabulatedSpectrum(std::vector<double> frequencies, std::vector<double> densities,
                                     FrequencyUnit unit, std::string label)
    : label_(std::move(label)) {
  const std::string where = "tabulated spectrum '" + label_ + "'";
  const char* f_unit = unit == FrequencyUnit::hertz ? "Hz" : "rad/s";
  if (frequencies.size() != densities.size())
    throw ModelError(where + ": " + std::to_string(frequencies.size()) + " frequencies but " +
                     std::to_string(densities.size()) + " densities");
  if (frequencies.size() < 2) throw ModelError(where + ": needs at least 2 points");
  const double to_rad = unit == FrequencyUnit::hertz ? 2.0 * units::pi : 1.0;
  omega_.reserve(frequencies.size());
  density_.reserve(frequencies.size());
  bool any_energy = false;
  for (std::size_t i = 0; i < frequencies.size(); ++i) {
    const double f = frequencies[i], s = densities[i];
    if (!std::isfinite(f) || f < 0.0 || (i > 0 && !(f > frequencies[i - 1]))) {
      std::ostringstream o;
      o << where << ": frequency " << i << " = " << f << " " << f_unit
        << " (frequencies must be finite, >= 0 and strictly increasing)";
      throw ModelError(o.str());
    }
    if (!std::isfinite(s) || s < 0.0) {
      std::ostringstream o;
      o << where << ": density " << i << " = " << s << " (must be finite and >= 0)";
      throw ModelError(o.str());
    }
    any_energy = any_energy || s > 0.0;
    omega_.push_back(f * to_rad);
    // Same energy per band: S_w dw = S_f df with dw = 2 pi df.
    density_.push_back(s / to_rad);
  }
  if (!any_energy) throw ModelError(where + ": all densities are zero (no wave energy)");
}

double TabulatedSpectrum::density_m2s_rad(double omega) const {
  if (!(omega >= omega_.front()) || omega > omega_.back()) return 0.0;
  const auto upper = std::upper_bound(omega_.begin(), omega_.end(), omega);
  if (upper == omega_.end()) return density_.back();
  const std::size_t j = static_cast<std::size_t>(upper - omega_.begin());
  const double w0 = omega_[j - 1], w1 = omega_[j];
  const double t = (omega - w0) / (w1 - w0);
  return density_[j - 1] + t * (density_[j] - density_[j - 1]);
}

double TabulatedSpectrum::peak_frequency_rad_s() const {
  const auto it = std::max_element(density_.begin(), density_.end());
  return omega_[static_cast<std::size_t>(it - density_.begin())];
}

FrequencyRange TabulatedSpectrum::support_rad_s() const { return {omega_.front(), omega_.back()}; }

std::string TabulatedSpectrum::describe() const {
  std::ostringstream o;
  o << "tabulated '" << label_ << "' (" << omega_.size() << " points, " << std::setprecision(4)
    << omega_.front() << ".." << omega_.back() << " rad/s)";
  return o.str();
}

// ---------------------------------------------------------------------------------------------
ScaledSpectrum::ScaledSpectrum(SpectrumPtr base, double factor)
    : base_(std::move(base)), factor_(factor) {
  if (!base_) throw ModelError("scaled spectrum: base spectrum is null");
  require_in_range(factor, 0.0, 1e6, "factor", "-", "scaled spectrum");
}

double ScaledSpectrum::density_m2s_rad(double omega) const {
  return factor_ * base_->density_m2s_rad(omega);
}

std::string ScaledSpectrum::describe() const {
  std::ostringstream o;
  o << std::setprecision(4) << factor_ << " x " << base_->describe();
  return o.str();
}

SpectrumSum::SpectrumSum(std::vector<SpectrumPtr> parts) : parts_(std::move(parts)) {
  if (parts_.empty()) throw ModelError("spectrum sum: needs at least one part");
  for (const auto& p : parts_)
    if (!p) throw ModelError("spectrum sum: a part is null");
}

double SpectrumSum::density_m2s_rad(double omega) const {
  double sum = 0.0;
  for (const auto& p : parts_) sum += p->density_m2s_rad(omega);
  return sum;
}

double SpectrumSum::peak_frequency_rad_s() const {
  double best_omega = parts_.front()->peak_frequency_rad_s(), best = -1.0;
  for (const auto& p : parts_) {
    const double w = p->peak_frequency_rad_s();
    const double s = density_m2s_rad(w);
    if (s > best) {
      best = s;
      best_omega = w;
    }
  }
  return best_omega;
}

FrequencyRange SpectrumSum::support_rad_s() const {
  FrequencyRange r = parts_.front()->support_rad_s();
  for (const auto& p : parts_) {
    const FrequencyRange q = p->support_rad_s();
    r.min_rad_s = std::min(r.min_rad_s, q.min_rad_s);
    r.max_rad_s = std::max(r.max_rad_s, q.max_rad_s);
  }
  return r;
}

std::string SpectrumSum::describe() const {
  std::string out;
  for (const auto& p : parts_) out += (out.empty() ? "" : " + ") + p->describe();
  return out;
}

// ---------------------------------------------------------------------------------------------
namespace {

// Collects break points where the integrand changes character: support ends and peaks of every
// part (sums and scaled spectra are unwrapped), so that adaptive quadrature sees smooth pieces.
void collect_breaks(const WaveSpectrum& s, std::vector<double>& breaks) {
  if (auto scaled = dynamic_cast<const ScaledSpectrum*>(&s)) {
    collect_breaks(*scaled->base(), breaks);
    return;
  }
  if (auto sum = dynamic_cast<const SpectrumSum*>(&s)) {
    for (const auto& p : sum->parts()) collect_breaks(*p, breaks);
    return;
  }
  if (auto table = dynamic_cast<const TabulatedSpectrum*>(&s)) {
    // Piecewise linear: integrate panel by panel (GK15 is then exact up to rounding).
    for (double w : table->omega_rad_s()) breaks.push_back(w);
    return;
  }
  const FrequencyRange r = s.support_rad_s();
  const double wp = s.peak_frequency_rad_s();
  breaks.push_back(r.min_rad_s);
  breaks.push_back(wp);
  // The peak enhancement has a width ~ 0.07-0.09 wp: split around it.
  breaks.push_back(0.8 * wp);
  breaks.push_back(1.25 * wp);
  breaks.push_back(2.0 * wp);
  breaks.push_back(5.0 * wp);
  if (std::isfinite(r.max_rad_s)) breaks.push_back(r.max_rad_s);
}

}  // namespace

double spectral_moment(const WaveSpectrum& spectrum, int order, double omega_min, double omega_max) {
  if (order < 0 || order > 8) throw ModelError("spectral_moment: order must be in [0, 8], got " +
                                               std::to_string(order));
  if (!(omega_min >= 0.0) || !(omega_max >= omega_min) || std::isinf(omega_min))
    throw ModelError("spectral_moment: need 0 <= omega_min_rad_s <= omega_max_rad_s");
  auto integrand = [&](double w) {
    return spectrum.density_m2s_rad(w) * (order == 0 ? 1.0 : std::pow(w, order));
  };
  std::vector<double> breaks;
  collect_breaks(spectrum, breaks);
  breaks.push_back(omega_min);
  if (std::isfinite(omega_max)) breaks.push_back(omega_max);
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  // Pieces between consecutive break points inside [omega_min, omega_max]; the last one may run
  // to infinity.
  std::vector<std::pair<double, double>> pieces;
  double previous = omega_min;
  for (double b : breaks) {
    if (b <= previous) continue;
    if (b > omega_max) break;
    pieces.emplace_back(previous, b);
    previous = b;
  }
  double tail_start = -1.0;
  if (std::isinf(omega_max)) {
    if (previous <= 0.0) {  // no break point above zero (cannot happen for valid spectra)
      pieces.emplace_back(previous, 1.0);
      previous = 1.0;
    }
    tail_start = previous;
  } else if (omega_max > previous) {
    pieces.emplace_back(previous, omega_max);
  }
  // An absolute tolerance from a rough non-adaptive pass: pieces where the density is ~1e-60 of
  // its scale must not be resolved to 1e-12 of their own (negligible) size.
  double rough = 0.0;
  for (const auto& [a, b] : pieces) {
    for (int i = 0; i < 8; ++i) {
      double e = 0;
      rough += detail::gauss_kronrod_panel(integrand, a + (b - a) * i / 8, a + (b - a) * (i + 1) / 8, e);
    }
  }
  if (tail_start > 0.0) rough += detail::integrate_to_infinity(integrand, tail_start, 1e-6);
  const double abs_tol = 1e-14 * std::abs(rough);
  double total = 0.0;
  for (const auto& [a, b] : pieces) total += detail::integrate(integrand, a, b, 1e-12, abs_tol);
  if (tail_start > 0.0) total += detail::integrate_to_infinity(integrand, tail_start, 1e-12, abs_tol);
  return total;
}

double significant_wave_height_m(const WaveSpectrum& spectrum, double omega_min, double omega_max) {
  return 4.0 * std::sqrt(spectral_moment(spectrum, 0, omega_min, omega_max));
}

SpectralPeriods spectral_periods(const WaveSpectrum& spectrum) {
  const double m0 = spectral_moment(spectrum, 0);
  const double m1 = spectral_moment(spectrum, 1);
  const double m2 = spectral_moment(spectrum, 2);
  if (!(m0 > 0.0)) throw ModelError("spectral_periods: spectrum has no energy");
  SpectralPeriods p;
  p.tp_s = 2.0 * units::pi / spectrum.peak_frequency_rad_s();
  p.tm01_s = 2.0 * units::pi * m0 / m1;
  p.tz_s = 2.0 * units::pi * std::sqrt(m0 / m2);
  return p;
}

JonswapPeriodRatios jonswap_period_ratios(double gamma, double sigma_a, double sigma_b) {
  // Self-similar in omega/omega_p: evaluate at Tp = 1 s, Hs = 1 m.
  const JonswapSpectrum s({1.0, 1.0, gamma, sigma_a, sigma_b});
  const SpectralPeriods p = spectral_periods(s);
  return {p.tm01_s / p.tp_s, p.tz_s / p.tp_s};
}

double jonswap_tp_from_tz(double tz_s, double gamma) {
  require_in_range(tz_s, 0.0, 1000.0, "tz_s", "s", "jonswap_tp_from_tz", true);
  return tz_s / jonswap_period_ratios(gamma).tz_over_tp;
}

double jonswap_tp_from_tm01(double tm01_s, double gamma) {
  require_in_range(tm01_s, 0.0, 1000.0, "tm01_s", "s", "jonswap_tp_from_tm01", true);
  return tm01_s / jonswap_period_ratios(gamma).tm01_over_tp;
}

}  // namespace moorspec::waves
