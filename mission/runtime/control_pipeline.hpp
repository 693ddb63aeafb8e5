#pragma once

// The vehicle's control tick, wired in one place in the order of DESIGN.md
// section 4:
//
//   device bridge (read) -> kinematics -> contact force -> task priority ->
//   joint controllers -> vehicle control + allocation -> device bridge (write)
//
// Each stage is a const configuration plus a workspace with an update of
// its inputs into its outputs (mission/runtime/*_stage.hpp); the pipeline
// owns them and the data that flows between them, so the tick itself is a
// list of calls. tick() is noexcept and allocation-free once start() ran
// (tests/mission/runtime proves it). A device fault latches
// (DeviceHealthMonitor) and, until the mission clears it, every tick is a
// faulted tick run by the SafeStatePolicy (docs/reliability.md, "Safe state
// per phase"): no task-priority solve, the joint controllers still running
// (a healthy arm folds, the piston acts), the faulted devices commanded to
// zero, the thrusters as the phase demands. A non-finite measurement or a
// failed solve holds the vehicle (zero joint velocities and thrust) for that
// tick and says why in the TickState.

#include "libuvms/force/low_pass_filter.hpp"
#include "libuvms/model/data.hpp"
#include "libuvms/model/model.hpp"
#include "mission/runtime/contact_stage.hpp"
#include "mission/runtime/device_bridge.hpp"
#include "mission/runtime/device_health_monitor.hpp"
#include "mission/runtime/joint_control_stage.hpp"
#include "mission/runtime/runtime_config.hpp"
#include "mission/runtime/safe_state_policy.hpp"
#include "mission/runtime/task_priority_stage.hpp"
#include "mission/runtime/vehicle_actuation_stage.hpp"
#include "mission/runtime/vehicle_devices.hpp"

namespace uvms::mission {

/// What one control tick measured and commanded (telemetry, logs, monitor).
struct TickState {
  double time = 0.0;  ///< [s]
  TickStatus status = TickStatus::kOk;
  /// With kDeviceFault: the faulted device and its reason (static strings).
  const char* faulted_device = nullptr;
  const char* fault_reason = nullptr;
  SensedState sensed;
  ContactOutput contact;
  Eigen::VectorXd zeta;  ///< the TP output (nv); zero while held
  ActuatorCommands commands;
  Vector6d body_wrench = Vector6d::Zero();  ///< achieved by the thrusters [N, N m]
  /// Filtered d(surge)/dt [m/s^2]: the docking contact detector of Fig. 16.
  double surge_acceleration = 0.0;
  /// The vehicle pose the kinematics used: the navigation's, or while
  /// anchored the navigation's at the time of anchoring (setAnchored).
  Eigen::Isometry3d kinematic_pose = Eigen::Isometry3d::Identity();
  bool anchored = false;
  /// Docked (anchoring began) and the magnet not released since: the piston
  /// has not been read, on a healthy device, 5 mm behind where it was at
  /// anchoring or at its retracted end (an unknown piston counts as not
  /// released).
  bool attached = false;
  /// A device fault is latched: this tick was a faulted tick.
  bool faulted = false;
  /// What the SafeStatePolicy decided in a faulted tick.
  SafeStateOutput safe_state;

  TickState(const Model& model, int thrusters);
};

/// The control stack of the vehicle.
class ControlPipeline {
 public:
  /// Builds the model and every stage from `config` (ConfigError / ModelError
  /// naming the file and key) and wires the devices by joint name
  /// (std::invalid_argument naming the device). `also_watched` are devices
  /// the health monitor watches without latching beside the vehicle's own
  /// (VehicleDevices::watchedOnly): the camera. They and `devices` must
  /// outlive it.
  ControlPipeline(const RuntimeConfig& config, const VehicleDevices& devices,
                  const std::vector<const drivers::Device*>& also_watched = {});

  /// Starts the devices (their start-up errors propagate). The pre-start
  /// gate then calls awaitDevices() every period until it returns null.
  void startDevices(double now);
  /// Updates the devices at `now` with zero commands; returns the first
  /// device that is not ok yet (its health says why), or null when every
  /// device is ok with fresh feedback and control may begin.
  [[nodiscard]] const drivers::Device* awaitDevices(double now) noexcept;
  /// Starts the startup controllers on the state read at `now` and holds the
  /// vehicle where it is (position and heading tasks at the measured pose).
  /// Throws when the state is not usable or a controller cannot start.
  void start(double now);
  /// One control tick at `now` [s].
  void tick(double now) noexcept;
  /// Zero velocities and thrust, then the devices stop.
  void stop() noexcept;
  /// While anchored, the kinematics take the vehicle to be where the
  /// navigation put it when anchoring began: docked, the vehicle is fixed to
  /// the structure, so what the estimate drifts meanwhile (centimetres per
  /// minute without position aiding) must not move the arms' targets
  /// relative to the steel. The navigation itself, and vehiclePose(), keep
  /// running: an attachment check still sees the vehicle move.
  /// [m] VehicleInterface::driftStddevSinceAnchored: from the navigation's
  /// horizontal position uncertainty now and at anchoring.
  [[nodiscard]] double driftStddevSinceAnchored() const noexcept;
  void setAnchored(bool anchored) noexcept;

  /// The devices' health, with their latched faults.
  const DeviceHealthMonitor& health() const noexcept { return health_; }
  DeviceHealthMonitor& health() noexcept { return health_; }
  /// The health index (health()) of the joint device driving q entry `q`.
  [[nodiscard]] int jointHealthIndex(int q) const noexcept {
    return q_health_[static_cast<std::size_t>(q)];
  }

  const TickState& state() const noexcept { return state_; }
  const Model& model() const noexcept { return model_; }
  /// Kinematics at the last measured configuration.
  const Data& data() const noexcept { return data_; }
  double controlPeriod() const noexcept { return dt_; }

  ContactStage& contact() noexcept { return contact_; }
  const ContactStage& contact() const noexcept { return contact_; }
  TaskPriorityStage& taskPriority() noexcept { return task_priority_; }
  const TaskPriorityStage& taskPriority() const noexcept { return task_priority_; }
  JointControlStage& jointControl() noexcept { return joint_control_; }
  const JointControlStage& jointControl() const noexcept { return joint_control_; }
  VehicleActuationStage& vehicleActuation() noexcept { return vehicle_; }
  const VehicleActuationStage& vehicleActuation() const noexcept { return vehicle_; }

 private:
  void read(double now) noexcept;
  void hold(TickStatus why) noexcept;
  void faultedTick(double now) noexcept;

  double dt_;
  Model model_;
  Data data_;
  DeviceBridge bridge_;
  ContactStage contact_;
  TaskPriorityStage task_priority_;
  JointControlStage joint_control_;
  VehicleActuationStage vehicle_;
  LowPassFilter<1> surge_acceleration_;
  double previous_surge_ = 0.0;
  bool has_previous_surge_ = false;
  DeviceHealthMonitor health_;
  SafeStatePolicy policy_;
  /// Health indices of the devices the policy asks about, and per q entry
  /// the health index of the joint device driving it.
  int thrusters_ = -1, ft_ = -1, navigation_ = -1, probe_arm_ = -1;
  std::vector<int> q_health_;
  /// [m] the piston at or below this has released the magnet (set at
  /// anchoring).
  double piston_released_ = 0.0;
  /// [m^2] the navigation's horizontal position variance at anchoring.
  double anchored_position_variance_ = 0.0;
  Wrench last_feedforward_ = Wrench::Zero();  ///< of the last tick before a fault
  bool touching_at_fault_ = false;
  TickState state_;
};

}  // namespace uvms::mission
