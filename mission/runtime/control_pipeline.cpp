#include "mission/runtime/control_pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "libuvms/kinematics/forward_kinematics.hpp"
#include "libuvms/tp/heading_task.hpp"

namespace uvms::mission {
namespace {

/// Health events kept between two takes by the loop (one per control tick):
/// a tick sees at most a state change and a latch per device.
constexpr std::size_t kHealthEventCapacity = 64;

/// [m] How far above its retracted end the piston may be and still count as
/// having released the magnet. ESTIMATE: RetractMagnet's own tolerance
/// (2 mm, mission/nodes/magnet_nodes.cpp) plus the same again for the
/// position feedback's noise.
constexpr double kPistonReleasedMargin = 0.004;
/// [m] How far behind its position at anchoring the piston must have been
/// read (on a healthy device) for the magnet to be off the steel. The
/// housing's rim rests on the steel, so the face's gap is at least the
/// retraction; a neodymium magnet's pull about halves per 0.5 mm of gap
/// ([SM] in apps/config/sim/default_scenario.yaml, magnet), so at 5 mm it is
/// about 2^-10 of its contact pull: nothing holds. ESTIMATE. It lets a
/// recovery tell that an undocking whose piston was lost half-way had
/// released already.
constexpr double kMagnetReleaseGap = 0.005;

std::vector<const drivers::Device*> watchedOnly(
    const VehicleDevices& devices, const std::vector<const drivers::Device*>& also_watched) {
  std::vector<const drivers::Device*> watched = devices.watchedOnly();
  watched.insert(watched.end(), also_watched.begin(), also_watched.end());
  return watched;
}

/// The monitor's index of a latching device: the monitor numbers
/// VehicleDevices::latching() first.
int indexOf(const VehicleDevices& devices, const drivers::Device* device) {
  const std::vector<const drivers::Device*> monitored = devices.latching();
  for (std::size_t i = 0; i < monitored.size(); ++i) {
    if (monitored[i] == device) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

}  // namespace

TickState::TickState(const Model& model, int thrusters)
    : zeta(Eigen::VectorXd::Zero(model.nv)), commands(model, thrusters) {
  sensed.q = Eigen::VectorXd::Zero(model.nq);
  sensed.qdot = Eigen::VectorXd::Zero(model.nq);
  sensed.effort = Eigen::VectorXd::Zero(model.nq);
}

ControlPipeline::ControlPipeline(const RuntimeConfig& config, const VehicleDevices& devices,
                                 const std::vector<const drivers::Device*>& also_watched)
    : dt_(1.0 / config.control_rate),
      model_(buildModel(config.urdf, config.model)),
      data_(model_),
      bridge_(model_, devices),
      contact_(model_, ForceConfig::fromConfig(config.force), config.touch_depth),
      task_priority_(model_, config),
      joint_control_(model_, config),
      vehicle_(config.vehicle_controller, config.thrusters),
      surge_acceleration_(config.contact_filter_cutoff),
      health_(devices.latching(), watchedOnly(devices, also_watched), kHealthEventCapacity),
      state_(model_, vehicle_.thrusterCount()) {
  if (bridge_.thrusterCount() != vehicle_.thrusterCount()) {
    throw std::invalid_argument(
        "the thruster device drives " + std::to_string(bridge_.thrusterCount()) +
        " thrusters, the thruster layout has " + std::to_string(vehicle_.thrusterCount()));
  }
  thrusters_ = indexOf(devices, devices.thrusters);
  ft_ = indexOf(devices, devices.ft);
  navigation_ = indexOf(devices, devices.navigation);
  for (int q = 0; q < model_.nq; ++q) {
    q_health_.push_back(bridge_.jointDeviceOf(q));
  }
  // The probe's arm: the device of the last movable joint carrying the tip.
  const Frame& tip = model_.frames[static_cast<std::size_t>(model_.roleFrame("probe_tip"))];
  if (tip.supporting_joints.empty()) {
    throw std::invalid_argument("the probe tip is carried by no movable joint");
  }
  probe_arm_ = q_health_[static_cast<std::size_t>(
      model_.joints[static_cast<std::size_t>(tip.supporting_joints.back())].q_index)];
  piston_released_ = joint_control_.pistonJoint().lower + kPistonReleasedMargin;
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
  health_.arm();
}

void ControlPipeline::read(double now) noexcept {
  bridge_.read(now, state_.sensed);
  health_.update(now);
  state_.time = now;
  state_.status = state_.sensed.status;
  state_.faulted_device = state_.sensed.faulted_device;
  state_.fault_reason = state_.sensed.fault_reason;
  if (const int latched = health_.firstLatched(); latched >= 0) {
    state_.status = TickStatus::kDeviceFault;
    state_.faulted_device = health_.name(latched);
    state_.fault_reason = health_.latchedReason(latched);
  }
  const int piston_device = q_health_[static_cast<std::size_t>(joint_control_.pistonQ())];
  if (state_.attached && !health_.latched(piston_device) &&
      health_.reported(piston_device) == drivers::DeviceState::kOk &&
      state_.sensed.q[joint_control_.pistonQ()] <= piston_released_) {
    state_.attached = false;
  }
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
  state_.faulted = health_.firstLatched() >= 0;
  SafeStateInput safety;
  safety.attached = state_.attached;
  safety.anchored = state_.anchored;
  // At a fault the touch may be halted while the probe still presses: the
  // phase stays what it was when the fault latched.
  safety.touching = state_.faulted ? touching_at_fault_ : state_.contact.touching;
  safety.thrusters_ok = !health_.latched(thrusters_);
  safety.probe_ok = !health_.latched(probe_arm_) && !health_.latched(ft_);
  safety.navigation_ok =
      !health_.latched(navigation_) && state_.sensed.vehicle_velocity.allFinite();
  policy_.update(safety, state_.safe_state);
  if (state_.faulted) {
    faultedTick(now);
    return;
  }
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
  last_feedforward_ = state_.contact.feedforward;
  touching_at_fault_ = state_.contact.touching;

  if (const char* refused = bridge_.write(state_.commands); refused != nullptr) {
    state_.status = TickStatus::kDeviceFault;
    state_.faulted_device = refused;
    state_.fault_reason = "refused its position command";
  }
}

void ControlPipeline::faultedTick(double now) noexcept {
  const SafeStateOutput& policy = state_.safe_state;
  const bool probe_ok = !health_.latched(probe_arm_) && !health_.latched(ft_);

  // The kinematics and the measured contact while the probe's devices (and
  // so its joints and force) are healthy and the pose is usable.
  const bool kinematics =
      probe_ok && state_.sensed.q.allFinite() && state_.sensed.vehicle_pose.matrix().allFinite();
  if (kinematics) {
    if (!state_.anchored) {
      state_.kinematic_pose = state_.sensed.vehicle_pose;
    }
    forwardKinematics(model_, data_, state_.kinematic_pose, state_.sensed.q);
    contact_.update({&data_, state_.sensed.ft_raw, dt_}, state_.contact);
  }

  // No solve: the arms' velocity controllers get zero, the trajectory and
  // piston controllers run on; the latched devices are commanded to zero.
  state_.zeta.setZero();
  joint_control_.update({&state_.sensed, &state_.zeta, now, dt_}, state_.commands);
  for (int q = 0; q < model_.nq; ++q) {
    if (health_.latched(q_health_[static_cast<std::size_t>(q)])) {
      state_.commands.joint_velocity[q] = 0.0;
      state_.commands.position_mode[static_cast<std::size_t>(q)] = 0;
    }
  }

  state_.body_wrench.setZero();
  if (policy.thrust) {
    VehicleActuationInput vehicle;
    vehicle.velocity_setpoint.setZero();
    vehicle.velocity = policy.velocity_feedback ? state_.sensed.vehicle_velocity : Vector6d::Zero();
    switch (policy.feedforward) {
      case FeedForwardSource::kNone:
        vehicle.feedforward.setZero();
        break;
      case FeedForwardSource::kMeasured:
        vehicle.feedforward = kinematics ? state_.contact.measured_feedforward : last_feedforward_;
        break;
      case FeedForwardSource::kLastValid:
        vehicle.feedforward = last_feedforward_;
        break;
    }
    vehicle.dt = dt_;
    VehicleActuationOutput actuation;
    vehicle_.update(vehicle, state_.commands.thruster_setpoints, actuation);
    if (actuation.ok()) {
      state_.body_wrench = actuation.achieved_wrench;
    } else {
      state_.commands.thruster_setpoints.setZero();
    }
  } else {
    state_.commands.thruster_setpoints.setZero();
  }
  // A refused piston position is already a fault being handled: the device
  // shows it in its own health at the next read.
  static_cast<void>(bridge_.write(state_.commands));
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
    state_.attached = true;
    anchored_position_variance_ =
        state_.sensed.navigation.position_stddev * state_.sensed.navigation.position_stddev;
    piston_released_ = std::max(joint_control_.pistonJoint().lower + kPistonReleasedMargin,
                                state_.sensed.q[joint_control_.pistonQ()] - kMagnetReleaseGap);
  }
  state_.anchored = anchored;
}

double ControlPipeline::driftStddevSinceAnchored() const noexcept {
  if (!state_.anchored) {
    return 0.0;
  }
  const double sigma = state_.sensed.navigation.position_stddev;
  const double gathered = sigma * sigma - anchored_position_variance_;
  return std::isfinite(gathered) && gathered > 0.0 ? std::sqrt(gathered) : 0.0;
}

void ControlPipeline::stop() noexcept {
  hold(state_.status);
  bridge_.stop();
}

}  // namespace uvms::mission
