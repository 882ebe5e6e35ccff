// Tabulated JONSWAP scale and spreading weights for the batch (see fast_sea_state.hpp).
#include "moorspec/batch/fast_sea_state.hpp"

#include <cmath>

#include "moorspec/core/core.hpp"
#include "moorspec/waves/sea_state.hpp"
#include "moorspec/waves/spectrum.hpp"

namespace moorspec::batch {

double JonswapScaleTable::node(int i) const {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = nodes_.find(i);
    if (it != nodes_.end()) return it->second;
  }
  // Node i is gamma = 1 + 0.05 i; its alpha from the library's numerically normalised spectrum.
  const double gamma = 1.0 + node_step * i;
  const double a = gamma == 1.0 ? 1.0 : waves::JonswapSpectrum({1.0, 10.0, gamma, 0.07, 0.09}).normalisation();
  std::lock_guard<std::mutex> lock(mutex_);
  nodes_[i] = a;
  return a;
}

void JonswapScaleTable::prepare(double gamma) const { alpha(gamma); }

double JonswapScaleTable::alpha(double gamma) const {
  if (!(gamma >= 1.0 && gamma <= 20.0))
    throw ModelError("JONSWAP gamma " + std::to_string(gamma) + " is outside [1, 20]");
  if (gamma == 1.0) return 1.0;
  const int last = static_cast<int>(std::lround(19.0 / node_step));  // node of gamma = 20
  const double u = (gamma - 1.0) / node_step;
  // Cubic Lagrange through four nodes i0..i0+3 with the evaluation point in the middle interval
  // where possible (one-sided at the ends of [1, 20]).
  int i0 = static_cast<int>(std::floor(u)) - 1;
  i0 = std::max(0, std::min(i0, last - 3));
  double sum = 0.0;
  for (int a = 0; a < 4; ++a) {
    double l = 1.0;
    for (int b = 0; b < 4; ++b)
      if (b != a) l *= (u - (i0 + b)) / static_cast<double>(a - b);
    sum += l * node(i0 + a);
  }
  return sum;
}

JonswapDensity::JonswapDensity(double hs_m, double tp_s, double gamma, double alpha)
    : wp_(2.0 * units::pi / tp_s), log_gamma_(std::log(gamma)), scale_(alpha * 5.0 / 16.0 * hs_m * hs_m / wp_) {}

double jonswap_density(double w, double hs, double tp, double gamma, double alpha) {
  return JonswapDensity(hs, tp, gamma, alpha)(w);
}

const std::vector<waves::HeadingWeight>& SpreadingTable::offsets(const std::string& text) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = table_.find(text);
  if (it == table_.end())
    it = table_.emplace(text, waves::discretise_spreading(waves::parse_spreading_text(text, "spreading"), 0.0)).first;
  return it->second;
}

}  // namespace moorspec::batch
