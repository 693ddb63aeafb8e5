#pragma once

// The robot as the mission's behaviour tree steers it: a thin facade that
// implements the node families' interfaces (mission/nodes/robot.hpp) over the
// control pipeline and the structure localizer. Names from the trees are
// resolved here once, when a node is built; the commands then index the
// pipeline's stages. Robot calls come from the tree's tick and may allocate
// (a refusal's reason); controlTick() is the real-time part.

#include <string>
#include <vector>

#include "mission/nodes/robot.hpp"
#include "mission/runtime/control_pipeline.hpp"
#include "mission/runtime/structure_localizer.hpp"

namespace uvms::mission {

/// The control pipeline plus the robot interfaces for the mission nodes.
class VehicleRuntime final : public TaskInterface,
                             public ArmsInterface,
                             public VehicleInterface,
                             public ForceInterface,
                             public MagnetInterface,
                             public LocalizationInterface,
                             public HealthInterface {
 public:
  /// Loads every configuration file named by `config` (ConfigError /
  /// ModelError naming the file). `devices` and `localizer` must outlive it;
  /// the localizer's camera is watched by the health monitor (never latched).
  VehicleRuntime(const RuntimeConfig& config, const VehicleDevices& devices,
                 StructureLocalizer& localizer);

  /// The pre-start sequence (ControlPipeline): start the devices, await
  /// them every period until none is left, then start control holding the
  /// vehicle where it is.
  void startDevices(double now) { pipeline_.startDevices(now); }
  [[nodiscard]] const drivers::Device* awaitDevices(double now) noexcept {
    return pipeline_.awaitDevices(now);
  }
  void start(double now) { pipeline_.start(now); }
  /// One control tick at `now`; the localizer records the pose. Allocation-free.
  void controlTick(double now) noexcept;
  /// Ticks whose pose the localizer refused (time not increasing, or a pose
  /// that is no rigid motion): a sign of a broken clock or navigation.
  long refusedPoses() const noexcept { return refused_poses_; }
  /// Zero velocities and thrust, then the devices stop.
  void stop() noexcept { pipeline_.stop(); }

  const ControlPipeline& pipeline() const noexcept { return pipeline_; }
  const TickState& state() const noexcept { return pipeline_.state(); }
  double controlPeriod() const noexcept { return pipeline_.controlPeriod(); }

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
  CommandOutcome startTrajectory(ArmId arm, TrajectoryId trajectory, bool slow_to_limits) override;
  Progress trajectoryProgress(ArmId arm) const override;
  CommandOutcome cancelTrajectory(ArmId arm) override;
  // VehicleInterface
  void setVelocityControlledDofs(const std::array<bool, 6>& dofs) override;
  void setTrimHeld(bool held) override { pipeline_.vehicleActuation().trim().setHeld(held); }
  Eigen::Isometry3d vehiclePose() const override { return state().sensed.vehicle_pose; }
  void setPoseAnchored(bool anchored) override { pipeline_.setAnchored(anchored); }
  double driftStddevSinceAnchored() const override { return pipeline_.driftStddevSinceAnchored(); }
  double surgeAcceleration() const override { return state().surge_acceleration; }
  // ForceInterface
  void tareForceSensor() override;
  CommandOutcome beginContact(const Eigen::Isometry3d& target, double desired_force) override;
  ContactReport contactReport() const override;
  CommandOutcome endContact() override;
  CommandOutcome setFeedForwardFactor(double factor) override;
  // MagnetInterface
  CommandOutcome commandPiston(double position) override;
  double pistonPosition() const override;
  double pistonRetracted() const override;
  double pistonExtended() const override;
  bool magnetAttached() const override { return state().attached; }
  // LocalizationInterface
  void startLocalization() override;
  Progress localizationProgress() override;
  const StructureFix& structureFix() const override { return fix_; }
  // HealthInterface
  std::optional<DeviceId> findDevice(std::string_view name) const override;
  std::string latchedFaults() const override;
  bool faultLatched(DeviceId device) const override;
  CommandOutcome clearFault(DeviceId device) override;

 private:
  [[nodiscard]] uvms::TaskId solverTask(TaskId task) const noexcept;

  ControlPipeline pipeline_;
  StructureLocalizer& localizer_;
  drivers::ForceTorqueDevice& ft_;
  std::vector<std::string> controller_names_;  ///< ControllerId -> name
  /// TrajectoryId -> trajectory (every predefined one; findTrajectory checks the arm).
  std::vector<const JointTrajectory*> trajectories_;
  std::vector<std::string> trajectory_names_;
  StructureFix fix_;
  long refused_poses_ = 0;
};

}  // namespace uvms::mission
