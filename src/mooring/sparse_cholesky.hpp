// Internal: a minimal RAII wrapper around CHOLMOD for symmetric positive-definite sparse systems.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Sparse>

namespace moorspec::detail {

class SparseCholesky {
 public:
  /// Factorises the symmetric matrix A (the lower triangle is used). Throws ModelError when A is
  /// not positive definite.
  explicit SparseCholesky(const Eigen::SparseMatrix<double>& A);
  ~SparseCholesky();
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;

  /// Solves A X = B for a dense right-hand side.
  Eigen::MatrixXd solve(const Eigen::MatrixXd& B) const;

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace moorspec::detail
