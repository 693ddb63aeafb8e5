#pragma once

// The vehicle's control stack wired together, as DESIGN.md section 4 draws
// it: devices -> kinematics -> admittance -> task priority -> controllers ->
// vehicle control -> allocation -> devices, once per control tick; and the
// robot interfaces (mission/nodes/robot.hpp) through which the mission's
// behaviour tree steers it between ticks.
//
// controlTick() is the real-time part: noexcept and allocation-free once the
// runtime is started (tests/mission/runtime proves it). Interface calls come
// from the tree's tick and may allocate (controller switches, names).

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "libuvms/control/controller_manager.hpp"
#include "libuvms/control/hardware_interface.hpp"
#include "libuvms/control/joint_group_velocity_controller.hpp"
#include "libuvms/control/joint_trajectory.hpp"
#include "libuvms/control/joint_trajectory_controller.hpp"
#include "libuvms/force/contact_force_controller.hpp"
#include "libuvms/model/data.hpp"
#include "libuvms/model/model.hpp"
#include "libuvms/tp/task_hierarchy.hpp"
#include "libuvms/tp/task_priority_solver.hpp"
#include "libuvms/vehicle/thrust_allocator.hpp"
#include "libuvms/vehicle/thruster_layout.hpp"
#include "libuvms/vehicle/vehicle_controller.hpp"
#include "mission/nodes/robot.hpp"
#include "mission/runtime/runtime_config.hpp"
#include "mission/runtime/structure_localizer.hpp"
#include "mission/runtime/vehicle_devices.hpp"

namespace uvms::mission {

/// Why the last control tick did not command motion (kOk: it did).
enum class TickStatus { kOk, kDeviceFault, kNonFiniteState, kSolverFault };

const char* toString(TickStatus status) noexcept;

/// What one control tick measured and commanded (for telemetry and logs).
struct TickState {
  double time = 0.0;
  TickStatus status = TickStatus::kOk;
  /// With kDeviceFault: the first faulted device's name and its reason
  /// (static strings from the driver), else null.
  const char* faulted_device = nullptr;
  const char* fault_reason = nullptr;
  Eigen::Isometry3d vehicle_pose = Eigen::Isometry3d::Identity();
  Eigen::Matrix<double, 6, 1> vehicle_velocity = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::VectorXd q;       ///< joint positions (Model q order) [rad, m]
  Eigen::VectorXd qdot;    ///< measured joint velocities (same order)
  Eigen::VectorXd effort;  ///< measured joint efforts [N m, N] (same order)
  Eigen::VectorXd zeta;    ///< TP output
  Eigen::Matrix<double, 6, 1> ft_raw = Eigen::Matrix<double, 6, 1>::Zero();  ///< FT reading
  Eigen::Matrix<double, 6, 1> body_wrench = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> feedforward_wrench = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::VectorXd thruster_setpoints;
  double surge_acceleration = 0.0;  ///< filtered d(surge)/dt [m/s^2]
  double contact_force = 0.0;       ///< [N] along the probe axis
  double desired_force = 0.0;       ///< [N] of the current (or last) touch
  bool touching = false;            ///< a compliant touch is active
};

/// The control stack plus the robot interfaces for the mission. It also
/// keeps the mission's bookkeeping (phase, probe point) until the mission
/// loop takes it over.
class VehicleRuntime final : public TaskInterface,
                             public ArmsInterface,
                             public VehicleInterface,
                             public ForceInterface,
                             public MagnetInterface,
                             public LocalizationInterface,
                             public MissionBookkeeping {
 public:
  /// Loads every configuration file named by `config` (throws ConfigError /
  /// ModelError naming the file). `devices` and `localizer` must outlive it.
  VehicleRuntime(const RuntimeConfig& config, const VehicleDevices& devices,
                 StructureLocalizer& localizer);

  /// Starts every device, reads the initial state and holds the vehicle where
  /// it is (position and heading tasks at the current pose).
  void start(double now);
  /// One control tick at time `now` (dt = 1 / control rate).
  void controlTick(double now) noexcept;
  /// Zero velocities and thrust, then stops the devices.
  void stop() noexcept;

  const TickState& state() const noexcept { return state_; }
  const Model& model() const noexcept { return model_; }
  /// Kinematics at the last tick's measured configuration (tool poses).
  const Data& data() const noexcept { return data_; }
  const VehicleController& vehicleController() const noexcept { return vehicle_controller_; }
  /// The target of the active compliant touch (valid while state().touching).
  const Eigen::Isometry3d& touchTarget() const noexcept { return touch_target_; }
  const TaskPrioritySolver& solver() const noexcept { return solver_; }
  const ContactForceController& contactForce() const noexcept { return contact_; }
  double controlPeriod() const noexcept { return dt_; }

  // TaskInterface
  std::optional<TaskId> findTask(std::string_view name) const override;
  CommandOutcome setTaskEnabled(TaskId task, bool enabled) override;
  CommandOutcome setTaskTarget(TaskId task, const Eigen::Isometry3d& target) override;
  CommandOutcome setVelocityFeedForward(TaskId task, const BodyTwist& body_twist) override;
  TaskTracking taskTracking(TaskId task) const override;
  // ArmsInterface
  std::optional<ControllerId> findController(std::string_view name) const override;
  CommandOutcome switchControllers(const std::vector<ControllerId>& start,
                                   const std::vector<ControllerId>& stop) override;
  std::optional<ArmId> findArm(std::string_view name) const override;
  std::optional<TrajectoryId> findTrajectory(ArmId arm, std::string_view name) const override;
  CommandOutcome startTrajectory(ArmId arm, TrajectoryId trajectory) override;
  Progress trajectoryProgress(ArmId arm) const override;
  CommandOutcome cancelTrajectory(ArmId arm) override;
  // MagnetInterface
  CommandOutcome commandPiston(double position) override;
  double pistonPosition() const override;
  double pistonRetracted() const override;
  double pistonExtended() const override;
  // VehicleInterface
  void setVelocityControlledDofs(const std::array<bool, 6>& dofs) override;
  Eigen::Isometry3d vehiclePose() const override { return state_.vehicle_pose; }
  double surgeAcceleration() const override { return state_.surge_acceleration; }
  // ForceInterface
  void tareForceSensor() override;
  CommandOutcome beginContact(const Eigen::Isometry3d& target, double desired_force) override;
  ContactReport contactReport() const override;
  CommandOutcome endContact() override;
  CommandOutcome setFeedForwardFactor(double factor) override;
  // LocalizationInterface
  void startLocalization() override;
  Progress localizationProgress() override;
  const StructureFix& structureFix() const override { return fix_; }
  // MissionBookkeeping
  void reportPhase(std::string_view phase) override;
  void reportProbePoint(int index) override;

  const std::string& phase() const noexcept { return phase_; }
  int probePoint() const noexcept { return probe_point_; }

 private:
  void readDevices(double now) noexcept;
  void writeCommands() noexcept;
  void holdCommands() noexcept;
  const JointTrajectoryController* trajectoryController(ArmId arm) const;

  RuntimeConfig config_;
  VehicleDevices devices_;
  StructureLocalizer& localizer_;
  double dt_;

  Model model_;
  Data data_;
  TaskHierarchy hierarchy_;
  TaskPrioritySolver solver_;
  // The tasks the runtime itself commands, resolved at construction.
  uvms::TaskId position_task_, heading_task_, probe_task_, compliant_task_;
  HardwareInterface hardware_;
  ControllerManager controllers_;
  std::map<std::string, JointTrajectory, std::less<>> trajectories_;
  // Handle tables: ControllerId, ArmId and TrajectoryId index these.
  std::vector<std::string> controller_names_;
  std::vector<const JointTrajectory*> trajectory_table_;
  std::array<JointGroupVelocityController*, 2> velocity_controllers_{};  // eca, bravo
  ContactForceController contact_;
  VehicleController vehicle_controller_;
  ThrusterLayout layout_;
  ThrustAllocator allocator_;
  Allocation allocation_;

  // Joint indices of the hardware interface per q entry, and of the piston.
  std::vector<int> hardware_joint_of_q_;
  int piston_q_ = -1;
  Eigen::VectorXd eca_command_, bravo_command_, piston_command_;

  Eigen::Isometry3d touch_target_ = Eigen::Isometry3d::Identity();
  double desired_force_ = 0.0;
  bool touching_ = false;
  double settled_time_ = 0.0;  // [s] force within tolerance at every tick of the touch

  double previous_surge_ = 0.0;
  bool has_previous_surge_ = false;
  double filter_alpha_ = 1.0;

  StructureFix fix_;
  std::string phase_;  // empty until the tree sets the first phase
  int probe_point_ = 0;
  TickState state_;
};

}  // namespace uvms::mission
