#include "libuvms/kinematics/forward_kinematics.hpp"

#include "libuvms/common/assert.hpp"

namespace uvms {

Eigen::Isometry3d jointTransform(const Joint& joint, double position) noexcept {
  switch (joint.type) {
    case JointType::kRevolute:
      return joint.placement * Eigen::AngleAxisd(position, joint.axis);
    case JointType::kPrismatic:
      return joint.placement * Eigen::Translation3d(position * joint.axis);
    case JointType::kFixed:
      break;
  }
  return joint.placement;
}

void forwardKinematics(const Model& model, Data& data, const Eigen::Isometry3d& vehicle_pose,
                       const Eigen::Ref<const Eigen::VectorXd>& q) noexcept {
  UVMS_ASSERT(q.size() == model.nq);
  UVMS_ASSERT(data.q.size() == model.nq);
  UVMS_ASSERT(data.oMf.size() == model.frames.size());
  data.q = q;
  data.oMf[0] = vehicle_pose;
  // Frames are stored parents first, so one pass suffices.
  for (std::size_t f = 1; f < model.frames.size(); ++f) {
    const Frame& frame = model.frames[f];
    const Joint& joint = model.joints[frame.joint];
    const double position = joint.q_index >= 0 ? q[joint.q_index] : 0.0;
    data.oMf[f] = data.oMf[frame.parent] * jointTransform(joint, position);
  }
}

Eigen::Isometry3d vehiclePose(const Eigen::Vector3d& position_ned,
                              const Eigen::Quaterniond& orientation) noexcept {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = orientation.normalized().toRotationMatrix();
  pose.translation() = position_ned;
  return pose;
}

}  // namespace uvms
