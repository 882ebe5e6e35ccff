// Comparing two time-domain records of the same quantities (a step-convergence check).
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace moorspec::test {

/// The largest change between two records (rows: samples, columns: quantities) of any quantity
/// over the record, relative to that quantity's std in `now` [-].
inline double worst_change_over_std(const Eigen::MatrixXd& now, const Eigen::MatrixXd& before) {
  double worst = 0;
  for (Eigen::Index c = 0; c < now.cols(); ++c) {
    const double sd = std::sqrt((now.col(c).array() - now.col(c).mean()).square().mean());
    worst = std::max(worst, (now.col(c) - before.col(c)).cwiseAbs().maxCoeff() / sd);
  }
  return worst;
}

}  // namespace moorspec::test
