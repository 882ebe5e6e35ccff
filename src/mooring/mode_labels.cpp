// Mode labels by kinetic energy, clearest mode first (include/moorspec/mooring/mode_labels.hpp).
#include "moorspec/mooring/mode_labels.hpp"

#include <algorithm>
#include <cmath>

namespace moorspec {

Vec6 mode_energy_fractions(const Mat6& inertia, const Vec6& shape) {
  Vec6 e;
  for (int j = 0; j < 6; ++j) e[j] = std::abs(inertia(j, j)) * shape[j] * shape[j];
  const double sum = e.sum();
  return sum > 0 ? Vec6(e / sum) : e;
}

std::array<int, 6> label_modes(const Mat6& fractions) {
  std::array<int, 6> order = {0, 1, 2, 3, 4, 5}, label{};
  // stable: equally clear modes keep their column order, so equal inputs give equal labels.
  std::stable_sort(order.begin(), order.end(),
                   [&](int x, int y) { return fractions.col(x).maxCoeff() > fractions.col(y).maxCoeff(); });
  std::array<bool, 6> taken{};
  for (int m : order) {
    int best = -1;
    for (int d = 0; d < 6; ++d)
      if (!taken[d] && (best < 0 || fractions(d, m) > fractions(best, m))) best = d;
    taken[best] = true;
    label[best] = m;
  }
  return label;
}

}  // namespace moorspec
