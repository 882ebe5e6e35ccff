#include "sparse_cholesky.hpp"

#include <cholmod.h>

#include <string>

#include "moorspec/core/core.hpp"

namespace moorspec::detail {

struct SparseCholesky::Impl {
  cholmod_common common;
  cholmod_factor* factor = nullptr;
  int n = 0;
};

SparseCholesky::SparseCholesky(const Eigen::SparseMatrix<double>& A) : impl_(new Impl) {
  cholmod_start(&impl_->common);
  impl_->common.print = 0;
  impl_->n = static_cast<int>(A.rows());
  // Copy the lower triangle into a CHOLMOD compressed-column matrix (stype = -1).
  Eigen::SparseMatrix<double> lower = A.triangularView<Eigen::Lower>();
  lower.makeCompressed();
  cholmod_sparse* a = cholmod_allocate_sparse(lower.rows(), lower.cols(), lower.nonZeros(), 1, 1, -1,
                                              CHOLMOD_REAL, &impl_->common);
  auto* p = static_cast<int*>(a->p);
  auto* i = static_cast<int*>(a->i);
  auto* x = static_cast<double*>(a->x);
  for (int c = 0; c <= lower.cols(); ++c) p[c] = lower.outerIndexPtr()[c];
  for (int k = 0; k < lower.nonZeros(); ++k) {
    i[k] = lower.innerIndexPtr()[k];
    x[k] = lower.valuePtr()[k];
  }
  impl_->factor = cholmod_analyze(a, &impl_->common);
  cholmod_factorize(a, impl_->factor, &impl_->common);
  const bool ok = impl_->common.status == CHOLMOD_OK && impl_->factor->minor == impl_->factor->n;
  const int minor = static_cast<int>(impl_->factor->minor);
  cholmod_free_sparse(&a, &impl_->common);
  if (!ok) {
    cholmod_free_factor(&impl_->factor, &impl_->common);
    cholmod_finish(&impl_->common);
    delete impl_;
    impl_ = nullptr;
    throw ModelError("sparse stiffness matrix is not positive definite (CHOLMOD failed at column " +
                     std::to_string(minor) + ")");
  }
}

SparseCholesky::~SparseCholesky() {
  if (!impl_) return;
  cholmod_free_factor(&impl_->factor, &impl_->common);
  cholmod_finish(&impl_->common);
  delete impl_;
}

Eigen::MatrixXd SparseCholesky::solve(const Eigen::MatrixXd& B) const {
  cholmod_dense* b = cholmod_allocate_dense(B.rows(), B.cols(), B.rows(), CHOLMOD_REAL, &impl_->common);
  Eigen::Map<Eigen::MatrixXd>(static_cast<double*>(b->x), B.rows(), B.cols()) = B;
  cholmod_dense* x = cholmod_solve(CHOLMOD_A, impl_->factor, b, &impl_->common);
  Eigen::MatrixXd X = Eigen::Map<Eigen::MatrixXd>(static_cast<double*>(x->x), B.rows(), B.cols());
  cholmod_free_dense(&b, &impl_->common);
  cholmod_free_dense(&x, &impl_->common);
  return X;
}

}  // namespace moorspec::detail
