#include "mission/runtime/vehicle_runtime.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "libuvms/control/joint_position_controller.hpp"
#include "libuvms/force/force_config.hpp"
#include "libuvms/kinematics/forward_kinematics.hpp"
#include "libuvms/tp/heading_task.hpp"
#include "libuvms/tp/vehicle_velocity_task.hpp"

namespace uvms::mission {
namespace {

constexpr const char* kWhere = "vehicle runtime";
// ArmId indexes this; "<arm>_trajectory" and "<arm>_velocity" are its controllers.
constexpr std::array<const char*, 2> kArms = {"eca", "bravo"};

CommandOutcome outcome(CommandResult result) {
  return result == CommandResult::kOk ? CommandOutcome::accepted()
                                      : CommandOutcome::refused(toString(result));
}

// A command the runtime itself sends at start-up must be taken.
void expectOk(CommandResult result, const TaskHierarchy& hierarchy, uvms::TaskId task) {
  if (result != CommandResult::kOk) {
    throw std::invalid_argument(std::string(kWhere) + ": task '" + hierarchy.task(task).name() +
                                "' refused the command: " + toString(result));
  }
}

bool allFinite(const drivers::NavigationSample& nav) {
  return nav.position.allFinite() && nav.orientation.coeffs().allFinite() &&
         nav.linear_velocity.allFinite() && nav.angular_velocity.allFinite();
}

}  // namespace

const char* toString(TickStatus status) noexcept {
  switch (status) {
    case TickStatus::kOk:
      return "ok";
    case TickStatus::kDeviceFault:
      return "device_fault";
    case TickStatus::kNonFiniteState:
      return "non_finite_state";
    case TickStatus::kSolverFault:
      return "solver_fault";
  }
  return "unknown";
}

VehicleRuntime::VehicleRuntime(const RuntimeConfig& config, const VehicleDevices& devices,
                               StructureLocalizer& localizer)
    : config_(config),
      devices_(devices),
      localizer_(localizer),
      dt_(1.0 / config.control_rate),
      model_(buildModel(config.urdf, config.model)),
      data_(model_),
      hierarchy_(parseTaskHierarchy(model_, config.task_priority)),
      solver_(model_, hierarchy_),
      position_task_(hierarchy_.require("auv_position", kWhere)),
      heading_task_(hierarchy_.require("auv_heading", kWhere)),
      probe_task_(hierarchy_.require("bravo_ee_pose", kWhere)),
      compliant_task_(hierarchy_.require("bravo_ee_compliant_pose", kWhere)),
      controllers_(model_, hardware_),
      contact_(model_, ForceConfig::fromConfig(config.force)),
      vehicle_controller_(loadVehicleControllerConfig(config.vehicle_controller)),
      layout_(loadThrusterLayout(config.thrusters)),
      allocator_(layout_),
      allocation_(allocator_.thrusterCount()) {
  hardware_joint_of_q_.resize(static_cast<std::size_t>(model_.nq));
  for (int i = 0; i < model_.nq; ++i) {
    const Joint& joint = model_.joints[model_.q_joints[i]];
    hardware_joint_of_q_[static_cast<std::size_t>(i)] = hardware_.registerJoint(
        joint.name, {CommandInterface::kVelocity, CommandInterface::kPosition});
  }
  piston_q_ = model_.joints[model_.findJoint("eca_piston")].q_index;
  controllers_.loadControllers(config.controllers);
  for (auto& [name, trajectory] : loadTrajectories(config.trajectories, model_)) {
    trajectories_.emplace(name, std::move(trajectory));
  }
  controller_names_ = controllers_.controllerNames();
  for (const auto& entry : trajectories_) {
    trajectory_table_.push_back(&entry.second);
  }
  velocity_controllers_[0] = &controllers_.get<JointGroupVelocityController>("eca_velocity");
  velocity_controllers_[1] = &controllers_.get<JointGroupVelocityController>("bravo_velocity");
  eca_command_ = Eigen::VectorXd::Zero(4);
  bravo_command_ = Eigen::VectorXd::Zero(6);
  piston_command_ = Eigen::VectorXd::Zero(1);
  // Exponential smoothing of the finite-difference derivative: alpha from the
  // first-order low-pass with cut-off fc sampled at dt.
  const double tau = 1.0 / (2.0 * M_PI * config.contact_filter_cutoff);
  filter_alpha_ = dt_ / (tau + dt_);
  state_.q = Eigen::VectorXd::Zero(model_.nq);
  state_.qdot = Eigen::VectorXd::Zero(model_.nq);
  state_.effort = Eigen::VectorXd::Zero(model_.nq);
  state_.zeta = Eigen::VectorXd::Zero(model_.nv);
  state_.thruster_setpoints = Eigen::VectorXd::Zero(allocator_.thrusterCount());
}

void VehicleRuntime::start(double now) {
  for (drivers::Device* device : devices_.all()) {
    device->start(now);
  }
  readDevices(now);
  const auto result = controllers_.switchControllers(
      {"eca_velocity", "bravo_velocity", "eca_piston_position"}, {}, now);
  if (!result) {
    throw std::runtime_error("starting the velocity controllers: " + result.error);
  }
  piston_command_[0] = state_.q[piston_q_];
  // Hold station: the vehicle position and heading tasks start at the pose
  // the vehicle has, the arms at their current joints.
  expectOk(solver_.setSetpoint(position_task_, state_.vehicle_pose), hierarchy_, position_task_);
  expectOk(solver_.setSetpoint(heading_task_, heading(state_.vehicle_pose.linear())), hierarchy_,
           heading_task_);
  solver_.completeTransitions();
}

void VehicleRuntime::readDevices(double now) noexcept {
  for (drivers::Device* device : devices_.all()) {
    device->update(now);
  }
  state_.time = now;
  const drivers::NavigationSample& nav = devices_.navigation.sample();
  const drivers::JointFeedback& eca = devices_.eca.feedback();
  const drivers::JointFeedback& bravo = devices_.bravo.feedback();
  const drivers::JointFeedback& piston = devices_.piston.feedback();
  state_.status = TickStatus::kOk;
  state_.faulted_device = nullptr;
  state_.fault_reason = nullptr;
  for (drivers::Device* device : devices_.all()) {
    const drivers::DeviceHealth health = device->health();
    if (health.state == drivers::DeviceState::kFault && state_.faulted_device == nullptr) {
      state_.status = TickStatus::kDeviceFault;
      state_.faulted_device = device->name();
      state_.fault_reason = health.reason;
    }
  }
  if (!allFinite(nav) || !eca.position.allFinite() || !bravo.position.allFinite() ||
      !piston.position.allFinite()) {
    state_.status = TickStatus::kNonFiniteState;
    return;
  }
  state_.vehicle_pose = uvms::vehiclePose(nav.position, nav.orientation);
  state_.vehicle_velocity << nav.linear_velocity, nav.angular_velocity;
  state_.q.head(4) = eca.position;
  state_.q.segment(4, 6) = bravo.position;
  state_.q[piston_q_] = piston.position[0];
  for (int i = 0; i < model_.nq; ++i) {
    const Eigen::Index k = i < 4 ? i : i - 4;
    const drivers::JointFeedback& source = i < 4 ? eca : (i < 10 ? bravo : piston);
    const Eigen::Index index = i < 10 ? k : 0;
    state_.qdot[i] = source.velocity[index];
    state_.effort[i] = source.effort[index];
    hardware_.setState(hardware_joint_of_q_[static_cast<std::size_t>(i)], source.position[index],
                       source.velocity[index], source.effort[index]);
  }
  const double surge = state_.vehicle_velocity[kSurge];
  if (has_previous_surge_) {
    const double derivative = (surge - previous_surge_) / dt_;
    state_.surge_acceleration += filter_alpha_ * (derivative - state_.surge_acceleration);
  }
  previous_surge_ = surge;
  has_previous_surge_ = true;
}

void VehicleRuntime::controlTick(double now) noexcept {
  readDevices(now);
  if (state_.status != TickStatus::kOk) {
    holdCommands();
    return;
  }
  forwardKinematics(model_, data_, state_.vehicle_pose, state_.q);

  state_.ft_raw = devices_.ft.sample().wrench;
  const ContactForceOutput& contact = contact_.update(data_, state_.ft_raw, touch_target_, dt_);
  state_.contact_force = contact.contact.tip[2];
  state_.desired_force = desired_force_;
  settled_time_ =
      touching_ && contact.admittance.force_within_tolerance ? settled_time_ + dt_ : 0.0;
  if (touching_) {
    // The compliant frame's own velocity as feed-forward: without it the
    // force loop is stable only while TP gain * k_env / K_S * dt < 2
    // (libuvms/force/adaptive_admittance.hpp), which stiff steel violates.
    if (solver_.setSetpoint(compliant_task_, contact.admittance.compliant_pose) !=
            CommandResult::kOk ||
        solver_.setFeedForward(compliant_task_, contact.admittance.compliant_velocity) !=
            CommandResult::kOk) {
      state_.status = TickStatus::kSolverFault;
      holdCommands();
      return;
    }
  }

  if (solver_.solve(data_, state_.vehicle_velocity, now) != SolveStatus::kOk) {
    state_.status = TickStatus::kSolverFault;
    holdCommands();
    return;
  }
  state_.zeta = solver_.zeta();
  for (JointGroupVelocityController* controller : velocity_controllers_) {
    if (!controller->setCommandFromZeta(state_.zeta)) {
      state_.status = TickStatus::kSolverFault;
      holdCommands();
      return;
    }
  }
  controllers_.update(now, dt_);

  VehicleControlInput input;
  input.velocity_setpoint = state_.zeta.head<6>();
  input.velocity = state_.vehicle_velocity;
  state_.feedforward_wrench = touching_ ? Eigen::Matrix<double, 6, 1>(contact.feedforward)
                                        : Eigen::Matrix<double, 6, 1>::Zero();
  input.feedforward_wrench = state_.feedforward_wrench;
  const AllocationStatus allocated =
      vehicle_controller_.update(input, dt_) == VehicleControlStatus::kOk
          ? allocator_.allocate(vehicle_controller_.wrench(), allocation_)
          : AllocationStatus::kInvalidRequest;
  if (allocated != AllocationStatus::kOk && allocated != AllocationStatus::kSaturated) {
    state_.status = TickStatus::kSolverFault;
    holdCommands();
    return;
  }
  state_.body_wrench = allocation_.achieved;
  thrustToSetpoints(layout_, allocation_.thrust, state_.thruster_setpoints);
  state_.touching = touching_;
  writeCommands();
}

void VehicleRuntime::writeCommands() noexcept {
  for (int i = 0; i < model_.nq; ++i) {
    const int joint = hardware_joint_of_q_[static_cast<std::size_t>(i)];
    const auto claim = hardware_.claimedInterface(joint);
    const double velocity = claim == CommandInterface::kVelocity
                                ? hardware_.command(joint, CommandInterface::kVelocity)
                                : 0.0;
    if (i < 4) {
      eca_command_[i] = velocity;
    } else if (i < 10) {
      bravo_command_[i - 4] = velocity;
    } else if (claim == CommandInterface::kPosition) {
      piston_command_[0] = hardware_.command(joint, CommandInterface::kPosition);
    }
  }
  devices_.eca.commandVelocity(eca_command_);
  devices_.bravo.commandVelocity(bravo_command_);
  devices_.piston.commandPosition(piston_command_);
  devices_.thrusters.commandSetpoints(state_.thruster_setpoints);
}

void VehicleRuntime::holdCommands() noexcept {
  eca_command_.setZero();
  bravo_command_.setZero();
  state_.thruster_setpoints.setZero();
  state_.zeta.setZero();
  devices_.eca.commandVelocity(eca_command_);
  devices_.bravo.commandVelocity(bravo_command_);
  devices_.thrusters.commandSetpoints(state_.thruster_setpoints);
}

void VehicleRuntime::stop() noexcept {
  holdCommands();
  for (drivers::Device* device : devices_.all()) {
    device->stop();
  }
}

std::optional<TaskId> VehicleRuntime::findTask(std::string_view name) const {
  const uvms::TaskId task = hierarchy_.find(name);
  return task.valid() ? std::optional<TaskId>(TaskId{task.priority()}) : std::nullopt;
}

CommandOutcome VehicleRuntime::setTaskEnabled(TaskId task, bool enabled) {
  return outcome(solver_.setEnabled(uvms::TaskId(task.index), enabled));
}

CommandOutcome VehicleRuntime::setTaskTarget(TaskId task, const Eigen::Isometry3d& target) {
  return outcome(solver_.setSetpoint(uvms::TaskId(task.index), target));
}

CommandOutcome VehicleRuntime::setVelocityFeedForward(TaskId task, const BodyTwist& twist) {
  const uvms::TaskId id(task.index);
  if (hierarchy_.task(id).type() != TaskType::kVehicleVelocity) {
    return CommandOutcome::refused("task '" + hierarchy_.task(id).name() +
                                   "' is not a vehicle_velocity task");
  }
  // The task's rows are its configured DOFs (surge, sway, heave, yaw by default).
  const auto& velocity = static_cast<const VehicleVelocityTask&>(hierarchy_.task(id));
  return outcome(solver_.setFeedForward(id, velocity.rowsOf(twist)));
}

TaskTracking VehicleRuntime::taskTracking(TaskId task) const {
  TaskTracking out;
  const uvms::TaskReport& report = solver_.report(uvms::TaskId(task.index));
  out.enabled = report.enabled;
  out.within_tolerance = report.within_tolerance;
  const Task& definition = hierarchy_.task(task.index);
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
  const auto it = std::find(controller_names_.begin(), controller_names_.end(), name);
  if (it == controller_names_.end()) {
    return std::nullopt;
  }
  return ControllerId{static_cast<int>(it - controller_names_.begin())};
}

CommandOutcome VehicleRuntime::switchControllers(const std::vector<ControllerId>& start,
                                                 const std::vector<ControllerId>& stop) {
  const auto names = [this](const std::vector<ControllerId>& ids) {
    std::vector<std::string> out;
    for (const ControllerId id : ids) {
      out.push_back(controller_names_[static_cast<std::size_t>(id.index)]);
    }
    return out;
  };
  const auto result = controllers_.switchControllers(names(start), names(stop), state_.time);
  return result ? CommandOutcome::accepted() : CommandOutcome::refused(result.error);
}

std::optional<ArmId> VehicleRuntime::findArm(std::string_view name) const {
  for (std::size_t i = 0; i < kArms.size(); ++i) {
    if (name == kArms[i]) {
      return ArmId{static_cast<int>(i)};
    }
  }
  return std::nullopt;
}

std::optional<TrajectoryId> VehicleRuntime::findTrajectory(ArmId, std::string_view name) const {
  const auto it = trajectories_.find(name);
  if (it == trajectories_.end()) {
    return std::nullopt;
  }
  return TrajectoryId{static_cast<int>(std::distance(trajectories_.begin(), it))};
}

const JointTrajectoryController* VehicleRuntime::trajectoryController(ArmId arm) const {
  return dynamic_cast<const JointTrajectoryController*>(
      controllers_.find(std::string(kArms[static_cast<std::size_t>(arm.index)]) + "_trajectory"));
}

CommandOutcome VehicleRuntime::startTrajectory(ArmId arm, TrajectoryId trajectory) {
  const std::string name = kArms[static_cast<std::size_t>(arm.index)];
  const std::string controller = name + "_trajectory";
  const std::string velocity = name + "_velocity";
  if (controllers_.find(controller) == nullptr) {
    return CommandOutcome::refused("no controller '" + controller + "'");
  }
  if (!controllers_.isRunning(controller)) {
    const auto result = controllers_.switchControllers({controller}, {velocity}, state_.time);
    if (!result) {
      return CommandOutcome::refused(result.error);
    }
  }
  auto& follower = controllers_.get<JointTrajectoryController>(controller);
  const FollowResult result =
      follower.follow(*trajectory_table_[static_cast<std::size_t>(trajectory.index)], state_.time);
  if (result != FollowResult::kAccepted) {
    return CommandOutcome::refused(toString(result));
  }
  return CommandOutcome::accepted();
}

Progress VehicleRuntime::trajectoryProgress(ArmId arm) const {
  const JointTrajectoryController* follower = trajectoryController(arm);
  if (follower == nullptr) {
    return Progress::kFailed;
  }
  switch (follower->status().state) {
    case TrajectoryState::kExecuting:
      return Progress::kRunning;
    case TrajectoryState::kSucceeded:
      return Progress::kSucceeded;
    default:
      return Progress::kFailed;
  }
}

CommandOutcome VehicleRuntime::cancelTrajectory(ArmId arm) {
  const std::string controller =
      std::string(kArms[static_cast<std::size_t>(arm.index)]) + "_trajectory";
  if (controllers_.find(controller) == nullptr) {
    return CommandOutcome::refused("no controller '" + controller + "'");
  }
  controllers_.get<JointTrajectoryController>(controller).cancel(state_.time);
  return CommandOutcome::accepted();
}

CommandOutcome VehicleRuntime::commandPiston(double position) {
  if (!controllers_.get<JointPositionController>("eca_piston_position").setSetpoint(position)) {
    return CommandOutcome::refused("piston setpoint not finite or outside the joint's limits");
  }
  return CommandOutcome::accepted();
}

double VehicleRuntime::pistonPosition() const {
  return state_.q[piston_q_];
}

double VehicleRuntime::pistonRetracted() const {
  return model_.joints[model_.q_joints[piston_q_]].lower;
}

double VehicleRuntime::pistonExtended() const {
  return model_.joints[model_.q_joints[piston_q_]].upper;
}

void VehicleRuntime::setVelocityControlledDofs(const std::array<bool, 6>& dofs) {
  vehicle_controller_.setVelocityControl(dofs);
}

void VehicleRuntime::tareForceSensor() {
  contact_.requestTare();
  devices_.ft.requestTare();
}

CommandOutcome VehicleRuntime::beginContact(const Eigen::Isometry3d& target, double desired_force) {
  // The admittance's desired frame sits behind the surface along the probe
  // axis (tool z), so that free motion always ends in contact.
  touch_target_ = target * Eigen::Translation3d(0.0, 0.0, config_.touch_depth);
  desired_force_ = desired_force;
  Wrench desired = Wrench::Zero();
  desired[2] = desired_force;
  contact_.startTouch(desired);
  touching_ = true;
  for (const CommandResult result :
       {solver_.setSetpoint(compliant_task_, target), solver_.setEnabled(probe_task_, false),
        solver_.setEnabled(compliant_task_, true)}) {
    if (result != CommandResult::kOk) {
      return outcome(result);
    }
  }
  return CommandOutcome::accepted();
}

ContactReport VehicleRuntime::contactReport() const {
  ContactReport report;
  report.active = touching_;
  report.force = state_.contact_force;
  report.desired_force = desired_force_;
  report.settled_time = settled_time_;
  // Across the probe axis only: along it the force control decides where
  // the tip stops (the target is a fitted surface, centimetres off the real
  // one), so the pose tolerance judges where on the surface the tip is.
  const Eigen::Vector3d error =
      data_.oMf[model_.roleFrame("probe_tip")].translation() -
      (touch_target_ * Eigen::Translation3d(0.0, 0.0, -config_.touch_depth)).translation();
  const Eigen::Vector3d axis = touch_target_.linear().col(2);
  report.position_error = (error - error.dot(axis) * axis).norm();
  return report;
}

CommandOutcome VehicleRuntime::endContact() {
  touching_ = false;
  for (const CommandResult result :
       {solver_.setSetpoint(probe_task_, data_.oMf[model_.roleFrame("probe_tip")]),
        solver_.setEnabled(compliant_task_, false), solver_.setEnabled(probe_task_, true)}) {
    if (result != CommandResult::kOk) {
      return outcome(result);
    }
  }
  return CommandOutcome::accepted();
}

CommandOutcome VehicleRuntime::setFeedForwardFactor(double factor) {
  if (!(factor >= 0.0 && factor <= 1.0)) {
    return CommandOutcome::refused("feed-forward factor outside [0, 1]");
  }
  contact_.setCompensationFactor(factor);
  return CommandOutcome::accepted();
}

void VehicleRuntime::startLocalization() {
  fix_ = StructureFix{};
  localizer_.start(state_.time);
}

Progress VehicleRuntime::localizationProgress() {
  return localizer_.poll(state_.time, fix_);
}

void VehicleRuntime::reportPhase(std::string_view phase) {
  phase_ = phase;
}

void VehicleRuntime::reportProbePoint(int index) {
  probe_point_ = index;
}

}  // namespace uvms::mission
