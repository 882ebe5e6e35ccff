// Eigen vectors and matrices as JSON arrays (for the library's to_json functions and the CLI).
#pragma once

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

namespace moorspec {

/// [[row 0], [row 1], ...]
template <typename Derived>
nlohmann::json matrix_json(const Eigen::MatrixBase<Derived>& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(row);
  }
  return rows;
}

/// [v0, v1, ...]
template <typename Derived>
nlohmann::json vector_json(const Eigen::MatrixBase<Derived>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

}  // namespace moorspec
