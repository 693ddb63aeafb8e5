#include "mission/runtime/vehicle_runtime.hpp"

#include <cmath>
#include <stdexcept>

#include "libuvms/tp/heading_task.hpp"
#include "libuvms/tp/vehicle_velocity_task.hpp"

namespace uvms::mission {
namespace {

CommandOutcome fromTaskResult(CommandResult result, const uvms::TaskHierarchy& hierarchy,
                              uvms::TaskId task) {
  if (result == CommandResult::kOk) {
    return CommandOutcome::accepted();
  }
  return CommandOutcome::refused("task '" + hierarchy.task(task.priority()).name() +
                                 "': " + toString(result));
}

CommandOutcome fromReason(std::string reason) {
  return reason.empty() ? CommandOutcome::accepted() : CommandOutcome::refused(std::move(reason));
}

}  // namespace

VehicleRuntime::VehicleRuntime(const RuntimeConfig& config, const VehicleDevices& devices,
                               StructureLocalizer& localizer)
    : pipeline_(config, devices, {&localizer.camera()}), localizer_(localizer), ft_(*devices.ft) {}

void VehicleRuntime::controlTick(double now) noexcept {
  pipeline_.tick(now);
  if (!localizer_.recordPose(now, state().sensed.vehicle_pose)) {
    ++refused_poses_;
  }
}

uvms::TaskId VehicleRuntime::solverTask(TaskId task) const noexcept {
  return uvms::TaskId(task.index);
}

std::optional<TaskId> VehicleRuntime::findTask(std::string_view name) const {
  const uvms::TaskId task = pipeline_.taskPriority().hierarchy().find(name);
  if (!task.valid()) {
    return std::nullopt;
  }
  return TaskId{task.priority()};
}

CommandOutcome VehicleRuntime::setTaskEnabled(TaskId task, bool enabled) {
  TaskPriorityStage& tp = pipeline_.taskPriority();
  return fromTaskResult(tp.solver().setEnabled(solverTask(task), enabled), tp.hierarchy(),
                        solverTask(task));
}

CommandOutcome VehicleRuntime::setTaskTarget(TaskId task, const Eigen::Isometry3d& target) {
  TaskPriorityStage& tp = pipeline_.taskPriority();
  if (tp.hierarchy().task(solverTask(task)).type() == TaskType::kHeading) {
    // A heading task takes the yaw of the target's orientation (NED, about z).
    return fromTaskResult(tp.solver().setSetpoint(solverTask(task), heading(target.linear())),
                          tp.hierarchy(), solverTask(task));
  }
  return fromTaskResult(tp.solver().setSetpoint(solverTask(task), target), tp.hierarchy(),
                        solverTask(task));
}

CommandOutcome VehicleRuntime::setVelocityFeedForward(TaskId task, const BodyTwist& body_twist) {
  TaskPriorityStage& tp = pipeline_.taskPriority();
  const Task& definition = tp.hierarchy().task(solverTask(task));
  if (definition.type() != TaskType::kVehicleVelocity) {
    return CommandOutcome::refused("task '" + definition.name() +
                                   "' is not a vehicle velocity task: it takes no body twist");
  }
  // The task's rows are its configured DOFs: the twist's components in them.
  const TaskVector rows = static_cast<const VehicleVelocityTask&>(definition).rowsOf(body_twist);
  return fromTaskResult(tp.solver().setFeedForward(solverTask(task), rows), tp.hierarchy(),
                        solverTask(task));
}

TaskTracking VehicleRuntime::taskTracking(TaskId task) const {
  const TaskPriorityStage& tp = pipeline_.taskPriority();
  const uvms::TaskReport& report = tp.solver().report(solverTask(task));
  const Task& definition = tp.hierarchy().task(solverTask(task));
  TaskTracking out;
  out.enabled = report.enabled;
  out.within_tolerance = report.within_tolerance;
  const auto& e = report.error;
  switch (definition.type()) {
    case TaskType::kPose:
      out.position_error = e.head(3).norm();
      out.orientation_error = definition.dimension() == 6 ? e.segment(3, 3).norm() : 0.0;
      break;
    case TaskType::kHeading:
      out.orientation_error = std::abs(e[0]);
      break;
    default:
      out.position_error = report.error_norm;
      break;
  }
  return out;
}

std::optional<ControllerId> VehicleRuntime::findController(std::string_view name) const {
  const int id = pipeline_.jointControl().findController(name);
  return id < 0 ? std::nullopt : std::optional<ControllerId>(ControllerId{id});
}

CommandOutcome VehicleRuntime::switchControllers(const std::vector<ControllerId>& start,
                                                 const std::vector<ControllerId>& stop) {
  const auto indices = [](const std::vector<ControllerId>& ids) {
    std::vector<int> out;
    for (const ControllerId id : ids) {
      out.push_back(id.index);
    }
    return out;
  };
  return fromReason(
      pipeline_.jointControl().switchControllers(indices(start), indices(stop), state().time));
}

std::optional<ArmId> VehicleRuntime::findArm(std::string_view name) const {
  const int id = pipeline_.jointControl().findArm(name);
  return id < 0 ? std::nullopt : std::optional<ArmId>(ArmId{id});
}

std::optional<TrajectoryId> VehicleRuntime::findTrajectory(ArmId arm, std::string_view name) const {
  const int id = pipeline_.jointControl().findTrajectory(arm.index, name);
  return id < 0 ? std::nullopt : std::optional<TrajectoryId>(TrajectoryId{id});
}

CommandOutcome VehicleRuntime::startTrajectory(ArmId arm, TrajectoryId trajectory,
                                               bool slow_to_limits) {
  // A latched device is not moved: the trajectory would wait on joints that
  // do not follow (the tree learns it now, not at the trajectory's timeout).
  const Model& model = pipeline_.model();
  const DeviceHealthMonitor& health = pipeline_.health();
  for (const int joint : model.arm(pipeline_.jointControl().arm(arm.index).arm).joints) {
    const int device =
        pipeline_.jointHealthIndex(model.joints[static_cast<std::size_t>(joint)].q_index);
    if (health.latched(device)) {
      return CommandOutcome::refused("device '" + std::string(health.name(device)) +
                                     "' has a latched fault (" + health.latchedReason(device) +
                                     ")");
    }
  }
  return fromReason(pipeline_.jointControl().startTrajectory(
      arm.index, trajectory.index, state().time,
      slow_to_limits ? FirstSegment::kSlowToLimits : FirstSegment::kAsGiven));
}

Progress VehicleRuntime::trajectoryProgress(ArmId arm) const {
  switch (pipeline_.jointControl().arm(arm.index).trajectory->status().state) {
    case TrajectoryState::kExecuting:
      return Progress::kRunning;
    case TrajectoryState::kSucceeded:
      return Progress::kSucceeded;
    default:
      return Progress::kFailed;
  }
}

CommandOutcome VehicleRuntime::cancelTrajectory(ArmId arm) {
  pipeline_.jointControl().cancelTrajectory(arm.index, state().time);
  return CommandOutcome::accepted();
}

void VehicleRuntime::setVelocityControlledDofs(const std::array<bool, 6>& dofs) {
  pipeline_.vehicleActuation().controller().setVelocityControl(dofs);
}

void VehicleRuntime::tareForceSensor() {
  pipeline_.contact().requestTare();
  ft_.requestTare();
}

CommandOutcome VehicleRuntime::beginContact(const Eigen::Isometry3d& target, double desired_force) {
  if (!target.matrix().allFinite() || !std::isfinite(desired_force) || desired_force <= 0.0) {
    return CommandOutcome::refused("a touch needs a finite target and a positive force");
  }
  TaskPriorityStage& tp = pipeline_.taskPriority();
  const TaskRoles& roles = tp.roles();
  pipeline_.contact().beginTouch(target, desired_force);
  for (const CommandResult result : {tp.solver().setSetpoint(roles.probe_compliant_pose, target),
                                     tp.solver().setEnabled(roles.probe_pose, false),
                                     tp.solver().setEnabled(roles.probe_compliant_pose, true)}) {
    if (result != CommandResult::kOk) {
      pipeline_.contact().endTouch();
      return CommandOutcome::refused(std::string("starting the touch: ") + toString(result));
    }
  }
  return CommandOutcome::accepted();
}

ContactReport VehicleRuntime::contactReport() const {
  const ContactOutput& contact = state().contact;
  ContactReport report;
  report.active = contact.touching;
  report.force = contact.force;
  report.desired_force = contact.desired_force;
  report.settled_time = contact.settled_time;
  report.position_error = pipeline_.contact().lateralError(pipeline_.data());
  return report;
}

CommandOutcome VehicleRuntime::endContact() {
  TaskPriorityStage& tp = pipeline_.taskPriority();
  const TaskRoles& roles = tp.roles();
  pipeline_.contact().endTouch();
  const Eigen::Isometry3d tip =
      pipeline_.data().oMf[static_cast<std::size_t>(pipeline_.model().roleFrame("probe_tip"))];
  for (const CommandResult result : {tp.solver().setSetpoint(roles.probe_pose, tip),
                                     tp.solver().setEnabled(roles.probe_compliant_pose, false),
                                     tp.solver().setEnabled(roles.probe_pose, true)}) {
    if (result != CommandResult::kOk) {
      return CommandOutcome::refused(std::string("ending the touch: ") + toString(result));
    }
  }
  return CommandOutcome::accepted();
}

CommandOutcome VehicleRuntime::setFeedForwardFactor(double factor) {
  if (!(factor >= 0.0 && factor <= 1.0)) {
    return CommandOutcome::refused("the feed-forward factor must be in [0, 1], got " +
                                   std::to_string(factor));
  }
  pipeline_.contact().setCompensationFactor(factor);
  return CommandOutcome::accepted();
}

CommandOutcome VehicleRuntime::commandPiston(double position) {
  if (!pipeline_.jointControl().commandPiston(position)) {
    return CommandOutcome::refused("piston position " + std::to_string(position) +
                                   " m is outside its range or not finite");
  }
  return CommandOutcome::accepted();
}

double VehicleRuntime::pistonPosition() const {
  return state().sensed.q[pipeline_.jointControl().pistonQ()];
}

double VehicleRuntime::pistonRetracted() const {
  return pipeline_.jointControl().pistonJoint().lower;
}

double VehicleRuntime::pistonExtended() const {
  return pipeline_.jointControl().pistonJoint().upper;
}

void VehicleRuntime::startLocalization() {
  fix_ = StructureFix{};
  localizer_.start(state().time);
}

Progress VehicleRuntime::localizationProgress() {
  return localizer_.poll(state().time, fix_);
}

std::optional<DeviceId> VehicleRuntime::findDevice(std::string_view name) const {
  // By the device's own name, or by a joint it drives: joint names are the
  // Model's and the same in every world (the simulator calls the piston's
  // device "piston", the vehicle's hardware YAML "eca_piston").
  int device = pipeline_.health().find(name);
  if (device < 0) {
    const Model& model = pipeline_.model();
    const int joint = model.findJoint(name);
    const int q = joint < 0 ? -1 : model.joints[static_cast<std::size_t>(joint)].q_index;
    device = q < 0 ? -1 : pipeline_.jointHealthIndex(q);
  }
  return device < 0 ? std::nullopt : std::optional<DeviceId>(DeviceId{device});
}

std::string VehicleRuntime::latchedFaults() const {
  const DeviceHealthMonitor& health = pipeline_.health();
  std::string faults;
  for (int device = 0; device < health.deviceCount(); ++device) {
    if (health.latched(device)) {
      faults += (faults.empty() ? "" : "; ") + std::string(health.name(device)) + ": " +
                health.latchedReason(device);
    }
  }
  return faults;
}

bool VehicleRuntime::faultLatched(DeviceId device) const {
  return pipeline_.health().latched(device.index);
}

CommandOutcome VehicleRuntime::clearFault(DeviceId device) {
  DeviceHealthMonitor& health = pipeline_.health();
  if (!health.clear(device.index, state().time)) {
    return CommandOutcome::refused("device '" + std::string(health.name(device.index)) + "' is " +
                                   drivers::toString(health.reported(device.index)));
  }
  return CommandOutcome::accepted();
}

}  // namespace uvms::mission
