#include "libuvms/tp/damped_pseudo_inverse.hpp"

#include <algorithm>
#include <cmath>

#include "libuvms/common/assert.hpp"

namespace uvms {

DampedPseudoInverse::DampedPseudoInverse() : cholesky_(kMaxTaskRows), eigen_(kMaxTaskRows) {}

void DampedPseudoInverse::compute(const TaskMatrix& A, const DampingRule& rule) noexcept {
  UVMS_ASSERT(rule.threshold > 0.0 && rule.max_damping > 0.0);
  const Eigen::Index m = A.rows();
  const Eigen::Index n = A.cols();
  conditioning_ = Conditioning{};
  if (m == 0 || A.squaredNorm() <= 1e-24) {
    inverse_.setZero(n, m);
    return;
  }
  const double eps2 = rule.threshold * rule.threshold;
  gram_.noalias() = A * A.transpose();
  weights_ = gram_;
  weights_.diagonal().array() -= eps2;
  cholesky_.compute(weights_);
  if (cholesky_.info() == Eigen::Success) {
    // Every singular value is above eps: the plain pseudo-inverse.
    conditioning_.rank = static_cast<int>(m);
    cholesky_.compute(gram_);
    inverse_ = cholesky_.solve(A).transpose();
    return;
  }
  eigen_.compute(gram_);
  const auto& values = eigen_.eigenvalues();
  const auto& vectors = eigen_.eigenvectors();
  const double lambda2 = rule.max_damping * rule.max_damping;
  gains_.resize(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    // Rounding can leave a null direction's eigenvalue slightly negative.
    const double e = std::max(values[i], 0.0);
    const double sigma = std::sqrt(e);
    if (sigma >= rule.threshold) {
      gains_[i] = 1.0 / e;
    } else {
      gains_[i] = 1.0 / (e + lambda2 * (1.0 - e / eps2));
    }
    if (sigma > kNullSingularValue) {
      ++conditioning_.rank;
      conditioning_.damped = conditioning_.damped || sigma < rule.threshold;
    }
  }
  // A^# = A^T (A A^T + Lambda)^-1 = A^T U diag(gains) U^T.
  weights_.noalias() = vectors * gains_.asDiagonal() * vectors.transpose();
  inverse_.noalias() = A.transpose() * weights_;
}

void DampedPseudoInverse::projector(const TaskMatrix& A, VelocityMatrix& out) const noexcept {
  UVMS_ASSERT(A.rows() == inverse_.cols() && A.cols() == inverse_.rows());
  out.noalias() = inverse_ * A;
}

}  // namespace uvms
