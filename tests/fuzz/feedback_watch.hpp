#pragma once

// The joint-feedback invariant of the driver targets: a joint's position is
// NaN until its first feedback (the drivers' "not seen yet"), finite from
// then on, never infinite and never NaN again; velocities are always
// finite. Whatever bytes arrive, the controller never reads a garbage joint.

#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "drivers/interfaces/joint_device.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace uvms::fuzz {

class FeedbackWatch {
 public:
  void check(const drivers::JointFeedback& feedback) {
    const Eigen::VectorXd& q = feedback.position;
    seen_.resize(static_cast<std::size_t>(q.size()), false);
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      const auto k = static_cast<std::size_t>(i);
      UVMS_FUZZ_CHECK(!std::isinf(q[i]));
      UVMS_FUZZ_CHECK(!seen_[k] || std::isfinite(q[i]));
      seen_[k] = seen_[k] || std::isfinite(q[i]);
    }
    UVMS_FUZZ_CHECK(feedback.velocity.allFinite());
  }

 private:
  std::vector<bool> seen_;
};

}  // namespace uvms::fuzz
