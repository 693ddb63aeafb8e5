#include "libuvms/tp/priority_recursion.hpp"

#include "libuvms/common/assert.hpp"

namespace uvms {

PriorityRecursion::PriorityRecursion(int nv) : nv_(nv) {
  reset();
}

void PriorityRecursion::reset() noexcept {
  zeta_.setZero(nv_);
  null_space_.setIdentity(nv_, nv_);
}

Conditioning PriorityRecursion::addTask(const TaskMatrix& J, const TaskVector& sigma_dot_ref,
                                        Recursion recursion, const DampingRule& damping,
                                        Projector projector) noexcept {
  UVMS_ASSERT(J.cols() == nv_);
  UVMS_ASSERT(sigma_dot_ref.size() == J.rows());
  projected_.noalias() = J * null_space_;
  projected_inverse_.compute(projected_, damping);
  Conditioning conditioning = projected_inverse_.conditioning();
  if (recursion == Recursion::kProjectedResidual) {
    residual_ = sigma_dot_ref;
    residual_.noalias() -= J * zeta_;
    step_.noalias() = projected_inverse_.inverse() * residual_;
    zeta_ += step_;
  } else {
    task_inverse_.compute(J, damping);
    unprojected_.noalias() = task_inverse_.inverse() * sigma_dot_ref;
    step_.noalias() = null_space_ * unprojected_;
    zeta_ += step_;
    conditioning.damped = conditioning.damped || task_inverse_.conditioning().damped;
  }
  if (projector == Projector::kUpdate) {
    projected_inverse_.projector(projected_, projector_);
    null_space_ -= projector_;
  }
  return conditioning;
}

}  // namespace uvms
