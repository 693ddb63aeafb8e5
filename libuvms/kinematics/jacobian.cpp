#include "libuvms/kinematics/jacobian.hpp"

#include <Eigen/Geometry>

#include "libuvms/common/assert.hpp"

namespace uvms {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

}  // namespace

void frameJacobian(const Model& model, const Data& data, int frame,
                   Eigen::Ref<Jacobian> J) noexcept {
  UVMS_ASSERT(frame >= 0 && static_cast<std::size_t>(frame) < model.frames.size());
  UVMS_ASSERT(data.oMf.size() == model.frames.size());
  UVMS_ASSERT(J.cols() == model.nv);
  J.setZero();
  const Eigen::Isometry3d& body = data.oMf[0];
  const Eigen::Vector3d p = data.oMf[frame].translation();
  const Eigen::Matrix3d& R = body.linear();
  J.block<3, 3>(0, 0) = R;
  J.block<3, 3>(0, 3) = -skew(p - body.translation()) * R;
  J.block<3, 3>(3, 3) = R;
  for (int j : model.frames[frame].supporting_joints) {
    const Joint& joint = model.joints[j];
    if (joint.zeta_index < 0) {
      continue;
    }
    // The joint's axis is expressed in its child frame, which sits at the
    // joint's origin and moves with it.
    const Eigen::Isometry3d& joint_frame = data.oMf[joint.child_frame];
    const Eigen::Vector3d axis = joint_frame.linear() * joint.axis;
    if (joint.type == JointType::kRevolute) {
      J.block<3, 1>(0, joint.zeta_index) = axis.cross(p - joint_frame.translation());
      J.block<3, 1>(3, joint.zeta_index) = axis;
    } else {
      J.block<3, 1>(0, joint.zeta_index) = axis;
    }
  }
}

}  // namespace uvms
