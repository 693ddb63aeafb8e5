#include "drivers/sim/plant.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "drivers/sim/arm_reaction.hpp"
#include "drivers/sim/penalty_contact.hpp"
#include "drivers/sim/thruster_model.hpp"
#include "libuvms/kinematics/forward_kinematics.hpp"

namespace uvms::drivers::sim {
namespace {

constexpr int kPosition = 0;
constexpr int kQuaternion = 3;  // w, x, y, z
constexpr int kTwist = 7;
constexpr int kRotors = 13;

int requireRole(const Model& model, const char* role) {
  try {
    return model.roleFrame(role);
  } catch (const std::out_of_range&) {
    throw std::invalid_argument(std::string("simulator: the model has no '") + role +
                                "' frame role");
  }
}

}  // namespace

Plant::Plant(const Model& model, const PlantParameters& parameters, const MarkedCylinder& structure,
             const MagnetStrength& magnet)
    : model_(model),
      parameters_(parameters),
      structure_(structure),
      hydrostatics_(computeHydrostatics(model, parameters.buoyancy)),
      dynamics_(vehicleDynamicsParameters(model, parameters)),
      magnet_(parameters.magnet, magnet),
      body_contacts_(model, parameters.collision, requireRole(model, "ft_sensor")),
      body_loads_(body_contacts_.makeLoads()),
      jacobian_(6, model.nv),
      data_(model),
      work_data_(model) {
  probe_frame_ = requireRole(model, "probe_tip");
  magnet_frame_ = requireRole(model, "magnet");
  ft_frame_ = requireRole(model, "ft_sensor");
  piston_joint_ = model.findJoint("eca_piston");
  if (piston_joint_ < 0 || model.joints[static_cast<std::size_t>(piston_joint_)].zeta_index >= 0) {
    throw std::invalid_argument("simulator: the model needs the auxiliary joint 'eca_piston'");
  }
  piston_q_ = model.joints[static_cast<std::size_t>(piston_joint_)].q_index;
  (void)model.arm("eca");
  (void)model.arm("bravo");

  n_thrusters_ = static_cast<int>(parameters.thrusters.thrusters.size());
  if (parameters.thruster_mismatch.forward_gain.size() != n_thrusters_ ||
      parameters.thruster_mismatch.reverse_gain.size() != n_thrusters_) {
    throw std::invalid_argument("simulator: the thruster gains need one entry per thruster");
  }
  n_arm_ = model.nv - kVehicleDofs;
  rotor_index_ = kRotors;
  q_index_ = rotor_index_ + n_thrusters_;
  v_index_ = q_index_ + model.nq;
  // Every q entry before the piston is an arm joint in zeta order.
  for (int i = 0; i < model.nq; ++i) {
    const Joint& joint = model.joints[static_cast<std::size_t>(model.q_joints[i])];
    if (i != piston_q_ && joint.zeta_index != kVehicleDofs + i) {
      throw std::invalid_argument("simulator: joint '" + joint.name +
                                  "' is not an arm joint in zeta order");
    }
    JointServoParameters servo;
    servo.lower = joint.lower;
    servo.upper = joint.upper;
    servo.velocity_limit = joint.velocity_limit;
    if (i == piston_q_) {
      servo.time_constant = parameters.piston.time_constant;
    } else {
      const bool eca = std::find(model.arm("eca").joints.begin(), model.arm("eca").joints.end(),
                                 model.q_joints[i]) != model.arm("eca").joints.end();
      servo.time_constant = eca ? parameters.eca.time_constant : parameters.bravo.time_constant;
    }
    servos_.push_back(servo);
  }
  for (int f = 0; f < static_cast<int>(model.frames.size()); ++f) {
    if (f != ft_frame_ && isAncestor(model, ft_frame_, f)) {
      tool_frames_.push_back(f);
    }
  }
  magnet_contact_.stiffness = parameters.magnet.normal_stiffness;
  magnet_contact_.damping = parameters.magnet.linear_damping;
  magnet_contact_.friction = parameters.magnet.friction;
  magnet_contact_.slip_velocity = parameters.probe_contact.slip_velocity;

  const int size = v_index_ + n_arm_;
  for (Eigen::VectorXd* v : {&x_, &k1_, &k2_, &k3_, &k4_, &stage_}) {
    v->setZero(size);
  }
  thrust_work_.setZero(n_thrusters_);
  zeta_.setZero(model.nv);
  inputs_.thruster_setpoints.setZero(n_thrusters_);
  inputs_.thruster_health.setOnes(n_thrusters_);
  inputs_.joint_velocity.setZero(n_arm_);
  state_.rotor.setZero(n_thrusters_);
  state_.q.setZero(model.nq);
  state_.joint_velocity.setZero(model.nq);
  outputs_.thrust.setZero(n_thrusters_);
  outputs_.body_contact = body_contacts_.makeLoads();
  reset(Eigen::Isometry3d::Identity(), Vector6d::Zero(), parameters.buoyancy.trim_configuration);
}

void Plant::reset(const Eigen::Isometry3d& pose, const Vector6d& twist, const Eigen::VectorXd& q) {
  if (q.size() != model_.nq) {
    throw std::invalid_argument("simulator: reset needs " + std::to_string(model_.nq) +
                                " joint positions");
  }
  x_.setZero();
  x_.segment<3>(kPosition) = pose.translation();
  const Eigen::Quaterniond orientation(pose.linear());
  x_.segment<4>(kQuaternion) << orientation.w(), orientation.x(), orientation.y(), orientation.z();
  x_.segment<6>(kTwist) = twist;
  for (int i = 0; i < model_.nq; ++i) {
    const auto& servo = servos_[static_cast<std::size_t>(i)];
    x_[q_index_ + i] = std::clamp(q[i], servo.lower, servo.upper);
  }
  inputs_.piston_position_mode = true;
  inputs_.piston_target = x_[q_index_ + piston_q_];
  inputs_.piston_velocity = 0.0;
  magnet_.reset();
  refresh();
}

void Plant::setCurrent(const Eigen::Vector3d& current) noexcept {
  current_ = current;
  k1_valid_ = false;
}

PlantInputs& Plant::inputs() noexcept {
  k1_valid_ = false;
  return inputs_;
}

void Plant::evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& dx, bool record) noexcept {
  const Eigen::Quaterniond orientation =
      Eigen::Quaterniond(x[kQuaternion], x[kQuaternion + 1], x[kQuaternion + 2], x[kQuaternion + 3])
          .normalized();
  const Eigen::Vector3d position = x.segment<3>(kPosition);
  const Vector6d nu = x.segment<6>(kTwist);
  const Eigen::Matrix3d R = orientation.toRotationMatrix();
  Data& data = record ? data_ : work_data_;
  forwardKinematics(model_, data, vehiclePose(position, orientation),
                    x.segment(q_index_, model_.nq));
  zeta_.head<6>() = nu;
  zeta_.tail(n_arm_) = x.segment(v_index_, n_arm_);

  const Joint& piston = model_.joints[static_cast<std::size_t>(piston_joint_)];
  const auto& piston_servo = servos_[static_cast<std::size_t>(piston_q_)];
  const double piston_position = x[q_index_ + piston_q_];
  const double piston_rate =
      inputs_.piston_position_mode
          ? positionServoVelocity(piston_servo, piston_position, inputs_.piston_target)
          : admissibleVelocity(piston_servo, piston_position, inputs_.piston_velocity);

  const Vector6d restoring = restoringWrench(model_, hydrostatics_, data);
  const Vector6d thrust =
      thrusterWrench(parameters_.thrusters, parameters_.thruster_mismatch,
                     x.segment(rotor_index_, n_thrusters_), inputs_.thruster_health, thrust_work_);

  // Contacts act on the vehicle through the arm: the vehicle columns of the
  // tool frame's Jacobian map the tool twist to the body twist, so their
  // transpose maps the tool wrench to the body wrench about base_link.
  Vector6d contact = Vector6d::Zero();
  const Eigen::Vector3d tip = data.oMf[static_cast<std::size_t>(probe_frame_)].translation();
  const SurfaceQuery probe_surface = querySurface(structure_, tip);
  Eigen::Vector3d probe_force = Eigen::Vector3d::Zero();
  if (probe_surface.penetration > 0.0) {
    frameJacobian(model_, data, probe_frame_, jacobian_);
    const Eigen::Vector3d velocity = jacobian_.topRows<3>() * zeta_;
    probe_force = penaltyContactForce(parameters_.probe_contact, probe_surface.penetration,
                                      probe_surface.normal, velocity);
    contact += jacobian_.topLeftCorner<3, 6>().transpose() * probe_force;
  }
  const Eigen::Isometry3d& face = data.oMf[static_cast<std::size_t>(magnet_frame_)];
  const SurfaceQuery magnet_surface = querySurface(structure_, face.translation());
  Vector6d magnet_wrench = Vector6d::Zero();
  Vector6d magnet_twist = Vector6d::Zero();
  if (magnet_.attached() || magnet_surface.penetration > 0.0) {
    frameJacobian(model_, data, magnet_frame_, jacobian_);
    magnet_twist = jacobian_ * zeta_;
    const Eigen::Isometry3d& rod = data.oMf[static_cast<std::size_t>(piston.child_frame)];
    magnet_twist.head<3>() += rod.linear() * piston.axis * piston_rate;
    if (magnet_.attached()) {
      magnet_wrench = magnet_.holdingWrench(face, magnet_twist);
    } else {
      magnet_wrench.head<3>() = penaltyContactForce(magnet_contact_, magnet_surface.penetration,
                                                    magnet_surface.normal, magnet_twist.head<3>());
    }
    contact += jacobian_.leftCols<6>().transpose() * magnet_wrench;
  }

  body_contacts_.evaluate(structure_, data, zeta_, jacobian_, body_loads_);

  for (int i = 0; i < model_.nq; ++i) {
    const auto& servo = servos_[static_cast<std::size_t>(i)];
    const double qi = x[q_index_ + i];
    if (i == piston_q_) {
      dx[q_index_ + i] = piston_rate;
      continue;
    }
    const double vi = x[v_index_ + i];
    dx[q_index_ + i] = positionRate(servo, qi, vi);
    dx[v_index_ + i] = velocityServoAcceleration(servo, qi, vi, inputs_.joint_velocity[i]);
  }
  // The servos prescribe the arms' accelerations; the links push back.
  const Vector6d arm_reaction = armReactionWrench(model_, data, parameters_.buoyancy.mass_scale,
                                                  dx.segment(v_index_, n_arm_), jacobian_);

  const Vector6d tau = restoring + thrust + contact + body_loads_.vehicle_wrench + arm_reaction;
  dx.segment<3>(kPosition) = R * nu.head<3>();
  const Eigen::Quaterniond rate = orientation * Eigen::Quaterniond(0.0, nu[3], nu[4], nu[5]);
  dx.segment<4>(kQuaternion) << 0.5 * rate.w(), 0.5 * rate.x(), 0.5 * rate.y(), 0.5 * rate.z();
  dx.segment<6>(kTwist) = dynamics_.acceleration(nu, R.transpose() * current_, tau);
  for (int i = 0; i < n_thrusters_; ++i) {
    dx[rotor_index_ + i] = rotorRate(parameters_.thruster_time_constant, x[rotor_index_ + i],
                                     inputs_.thruster_setpoints[i]);
  }

  if (!record) {
    return;
  }
  outputs_.thrust = thrust_work_;
  outputs_.contact_wrench = contact;
  outputs_.probe_penetration = probe_surface.penetration;
  outputs_.probe_force = probe_force;
  outputs_.magnet_penetration = magnet_surface.penetration;
  outputs_.magnet_wrench = magnet_wrench;
  outputs_.magnet_twist = magnet_twist;
  outputs_.body_contact = body_loads_;
  state_.joint_velocity[piston_q_] = piston_rate;

  // The sensor carries the tool: the probe's contact force at the tip, the
  // contacts of the collision bodies beyond it and each tool frame's weight
  // minus buoyancy at its centre of mass.
  const Eigen::Isometry3d& sensor = data.oMf[static_cast<std::size_t>(ft_frame_)];
  Eigen::Vector3d force = probe_force + body_loads_.ft_force;
  Eigen::Vector3d moment = (tip - sensor.translation()).cross(probe_force) + body_loads_.ft_moment;
  for (int f : tool_frames_) {
    const auto k = static_cast<std::size_t>(f);
    const Eigen::Vector3d weight =
        (hydrostatics_.weight[k] - hydrostatics_.buoyancy[k]) * Eigen::Vector3d::UnitZ();
    force += weight;
    moment += (data.oMf[k] * model_.frames[k].center_of_mass - sensor.translation()).cross(weight);
  }
  outputs_.ft_wrench.head<3>() = sensor.linear().transpose() * force;
  outputs_.ft_wrench.tail<3>() = sensor.linear().transpose() * moment;
}

void Plant::unpack() noexcept {
  state_.position = x_.segment<3>(kPosition);
  state_.orientation = Eigen::Quaterniond(x_[kQuaternion], x_[kQuaternion + 1], x_[kQuaternion + 2],
                                          x_[kQuaternion + 3]);
  state_.twist = x_.segment<6>(kTwist);
  state_.rotor = x_.segment(rotor_index_, n_thrusters_);
  state_.q = x_.segment(q_index_, model_.nq);
  for (int i = 0; i < model_.nq; ++i) {
    if (i != piston_q_) {
      state_.joint_velocity[i] = x_[v_index_ + i];
    }
  }
}

void Plant::refresh() noexcept {
  unpack();
  evaluate(x_, k1_, true);
  k1_valid_ = true;
}

bool Plant::step(double h, double time_after, MagnetEvent& event) noexcept {
  if (!k1_valid_) {
    evaluate(x_, k1_, true);
  }
  stage_ = x_ + 0.5 * h * k1_;
  evaluate(stage_, k2_, false);
  stage_ = x_ + 0.5 * h * k2_;
  evaluate(stage_, k3_, false);
  stage_ = x_ + h * k3_;
  evaluate(stage_, k4_, false);
  x_ += (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);

  x_.segment<4>(kQuaternion).normalize();
  // A joint stops at its limit: position clamped, velocity cut if it points out.
  for (int i = 0; i < model_.nq; ++i) {
    const auto& servo = servos_[static_cast<std::size_t>(i)];
    double& qi = x_[q_index_ + i];
    if (qi > servo.upper || qi < servo.lower) {
      qi = std::clamp(qi, servo.lower, servo.upper);
      if (i != piston_q_) {
        x_[v_index_ + i] = 0.0;
      }
    }
  }
  refresh();

  const Eigen::Isometry3d& face = data_.oMf[static_cast<std::size_t>(magnet_frame_)];
  const SurfaceQuery surface = querySurface(structure_, face.translation());
  const Eigen::Vector3d anchor = magnet_.anchor().translation();
  const bool changed = magnet_.update(time_after, face, outputs_.magnet_twist,
                                      x_[q_index_ + piston_q_], surface, event);
  if (changed || magnet_.anchor().translation() != anchor) {
    refresh();
  }
  return changed;
}

double Plant::armFoldError() const noexcept {
  double error = 0.0;
  for (const int j : model_.q_joints) {
    const Joint& joint = model_.joints[static_cast<std::size_t>(j)];
    if (joint.zeta_index >= 0) {
      error = std::max(error, std::abs(state_.q[joint.q_index] -
                                       parameters_.buoyancy.trim_configuration[joint.q_index]));
    }
  }
  return error;
}

double Plant::mechanicalEnergy() const noexcept {
  return dynamics_.kineticEnergy(state_.twist) + potentialEnergy(model_, hydrostatics_, data_);
}

}  // namespace uvms::drivers::sim
