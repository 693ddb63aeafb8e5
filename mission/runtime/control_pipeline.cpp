#include "mission/runtime/control_pipeline.hpp"

#include <stdexcept>

#include "libuvms/kinematics/forward_kinematics.hpp"
#include "libuvms/tp/heading_task.hpp"

namespace uvms::mission {

TickState::TickState(const Model& model, int thrusters)
    : zeta(Eigen::VectorXd::Zero(model.nv)), commands(model, thrusters) {
  sensed.q = Eigen::VectorXd::Zero(model.nq);
  sensed.qdot = Eigen::VectorXd::Zero(model.nq);
  sensed.effort = Eigen::VectorXd::Zero(model.nq);
}

ControlPipeline::ControlPipeline(const RuntimeConfig& config, const VehicleDevices& devices)
    : dt_(1.0 / config.control_rate),
      model_(buildModel(config.urdf, config.model)),
      data_(model_),
      bridge_(model_, devices),
      contact_(model_, ForceConfig::fromConfig(config.force), config.touch_depth),
      task_priority_(model_, config),
      joint_control_(model_, config),
      vehicle_(config.vehicle_controller, config.thrusters),
      surge_acceleration_(config.contact_filter_cutoff),
      state_(model_, vehicle_.thrusterCount()) {
  if (bridge_.thrusterCount() != vehicle_.thrusterCount()) {
    throw std::invalid_argument(
        "the thruster device drives " + std::to_string(bridge_.thrusterCount()) +
        " thrusters, the thruster layout has " + std::to_string(vehicle_.thrusterCount()));
  }
}

void ControlPipeline::startDevices(double now) {
  bridge_.start(now);
}

const drivers::Device* ControlPipeline::awaitDevices(double now) noexcept {
  read(now);
  hold(state_.status);
  return bridge_.firstNotReady();
}

void ControlPipeline::start(double now) {
  read(now);
  if (state_.status != TickStatus::kOk) {
    throw std::runtime_error(
        std::string("cannot start: ") + toString(state_.status) +
        (state_.faulted_device == nullptr
             ? std::string()
             : std::string(" (") + state_.faulted_device + ": " + state_.fault_reason + ")"));
  }
  joint_control_.start(state_.sensed, now);
  TaskPrioritySolver& solver = task_priority_.solver();
  const TaskRoles& roles = task_priority_.roles();
  // Hold station: the vehicle position and heading tasks start at the pose
  // the vehicle has.
  if (solver.setSetpoint(roles.vehicle_position, state_.sensed.vehicle_pose) !=
          CommandResult::kOk ||
      solver.setSetpoint(roles.vehicle_heading, heading(state_.sensed.vehicle_pose.linear())) !=
          CommandResult::kOk) {
    throw std::runtime_error("cannot hold the start pose: the station-keeping tasks refused it");
  }
  solver.completeTransitions();
}

void ControlPipeline::read(double now) noexcept {
  bridge_.read(now, state_.sensed);
  state_.time = now;
  state_.status = state_.sensed.status;
  state_.faulted_device = state_.sensed.faulted_device;
  state_.fault_reason = state_.sensed.fault_reason;
  if (state_.status != TickStatus::kOk) {
    return;
  }
  const double surge = state_.sensed.vehicle_velocity[kSurge];
  if (has_previous_surge_) {
    const Eigen::Matrix<double, 1, 1> derivative((surge - previous_surge_) / dt_);
    state_.surge_acceleration = surge_acceleration_.update(derivative, dt_)[0];
  }
  previous_surge_ = surge;
  has_previous_surge_ = true;
}

void ControlPipeline::tick(double now) noexcept {
  read(now);
  if (state_.status != TickStatus::kOk) {
    hold(state_.status);
    return;
  }
  if (!state_.anchored) {
    state_.kinematic_pose = state_.sensed.vehicle_pose;
  }
  forwardKinematics(model_, data_, state_.kinematic_pose, state_.sensed.q);

  contact_.update({&data_, state_.sensed.ft_raw, dt_}, state_.contact);

  TaskPriorityInput tp;
  tp.kinematics = &data_;
  tp.contact = &state_.contact;
  tp.vehicle_velocity = state_.sensed.vehicle_velocity;
  tp.now = now;
  if (task_priority_.update(tp) != SolveStatus::kOk) {
    hold(TickStatus::kSolverFault);
    return;
  }
  state_.zeta = task_priority_.solver().zeta();

  joint_control_.update({&state_.sensed, &state_.zeta, now, dt_}, state_.commands);

  VehicleActuationInput vehicle;
  vehicle.velocity_setpoint = state_.zeta.head<6>();
  vehicle.velocity = state_.sensed.vehicle_velocity;
  vehicle.feedforward = state_.contact.feedforward;
  vehicle.dt = dt_;
  VehicleActuationOutput actuation;
  vehicle_.update(vehicle, state_.commands.thruster_setpoints, actuation);
  if (!actuation.ok()) {
    hold(TickStatus::kActuationFault);
    return;
  }
  state_.body_wrench = actuation.achieved_wrench;

  if (const char* refused = bridge_.write(state_.commands); refused != nullptr) {
    state_.status = TickStatus::kDeviceFault;
    state_.faulted_device = refused;
    state_.fault_reason = "refused its position command";
  }
}

void ControlPipeline::hold(TickStatus why) noexcept {
  state_.status = why;
  state_.zeta.setZero();
  state_.commands.joint_velocity.setZero();
  state_.commands.thruster_setpoints.setZero();
  state_.body_wrench.setZero();
  bridge_.hold();
}

void ControlPipeline::setAnchored(bool anchored) noexcept {
  if (anchored && !state_.anchored) {
    state_.kinematic_pose = state_.sensed.vehicle_pose;
  }
  state_.anchored = anchored;
}

void ControlPipeline::stop() noexcept {
  hold(state_.status);
  bridge_.stop();
}

}  // namespace uvms::mission
