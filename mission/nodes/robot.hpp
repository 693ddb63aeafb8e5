#pragma once

// The robot as the mission's behaviour-tree nodes see it, one small
// interface per node family: task priority, arms (controllers and
// trajectories), vehicle, contact force, magnet, localization and the CP
// probe's meter. A node
// holds only the interfaces it uses. The vehicle runtime (mission/runtime)
// implements them over the real control stack; the node tests implement
// them with a scripted fake. Every call is made from the tree's tick,
// between control ticks, on the control thread.
//
// Names written in a tree (tasks, controllers, arms, trajectories) are
// resolved into handles once, when the node is built: a name the robot lacks
// fails at load, and ticking looks nothing up by name. A command that can be
// refused returns a CommandOutcome the node must read.
//
// Mission bookkeeping (phases and probe-point records for the progress
// display and the summary) is not the robot's business: MissionBookkeeping
// is implemented by the mission loop.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "mission/nodes/command_outcome.hpp"

namespace uvms::mission {

/// A name resolved by the robot that issued it (an index into its own
/// tables); only meaningful to that robot.
template <typename Tag>
struct Handle {
  int index = -1;
  friend bool operator==(Handle a, Handle b) noexcept { return a.index == b.index; }
  friend bool operator!=(Handle a, Handle b) noexcept { return a.index != b.index; }
};
using TaskId = Handle<struct TaskTag>;              ///< a task-priority task
using ControllerId = Handle<struct ControllerTag>;  ///< a joint controller
using ArmId = Handle<struct ArmTag>;                ///< a manipulator (eca, bravo)
using TrajectoryId = Handle<struct TrajectoryTag>;  ///< a predefined trajectory of one arm
using DeviceId = Handle<struct DeviceTag>;          ///< a device of the vehicle

/// Body twist [m/s, rad/s]: surge, sway, heave, roll, pitch, yaw.
using BodyTwist = Eigen::Matrix<double, 6, 1>;

/// State of a robot activity an action waits on.
/// Functions returning it are [[nodiscard]].
enum class Progress { kRunning, kSucceeded, kFailed };

/// A task's tracking state, as the task-priority solver reports it.
struct TaskTracking {
  bool enabled = false;
  double position_error = 0.0;     ///< [m] (0 for tasks without a position)
  double orientation_error = 0.0;  ///< [rad] (0 for tasks without an orientation)
  bool within_tolerance = false;   ///< the task's own configured tolerance
};

/// The probe's contact state while a compliant touch is active.
struct ContactReport {
  bool active = false;         ///< a touch begun with beginContact is running
  double force = 0.0;          ///< [N] measured contact force along the probe axis (pushing > 0)
  double desired_force = 0.0;  ///< [N]
  /// [m] probe tip to its (undeformed) target, across the probe axis (along
  /// it, the force decides where the tip stops)
  double position_error = 0.0;
  /// [s] how long the force has stayed inside the admittance's tolerance
  /// band at every control tick (0 when the last tick was outside): the tree
  /// ticks ten times slower and would not see a short excursion.
  double settled_time = 0.0;
};

/// What localization produced: the magnet attach pose and the probe stack.
struct StructureFix {
  Eigen::Isometry3d attach = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Isometry3d> probes;  ///< back() is the first point to probe
  std::string failure;                    ///< why it failed (empty on success)
};

/// The CP meter's latest reading and health, as the CP reading node sees it.
struct CpMeterReport {
  bool ok = false;             ///< the meter is healthy (its device is kOk)
  const char* reason = "";     ///< why not (static storage)
  double stamp = -1.0;         ///< [s] of the latest reading (< 0: none yet)
  double potential = 0.0;      ///< [V] against the reference electrode
  std::uint64_t sequence = 0;  ///< readings so far: a new one increments it
};

/// Where the probe's tip is, in structure coordinates (as the setpoints
/// are: libuvms/localization/setpoints.hpp).
struct StructureLocation {
  double angle = 0.0;   ///< [rad] around the axis from the reference marker
  double height = 0.0;  ///< [m] above the reference marker
};

/// A settled cathodic-protection reading at a probe point: the survey's
/// deliverable. Potentials against `reference_electrode`; the window is the
/// span over which the reading settled, the force sampled at the tree's ticks.
struct CpPointReading {
  int point = 0;              ///< 1-based probe point (set by the bookkeeping)
  double time = 0.0;          ///< [s] end of the window
  double window_start = 0.0;  ///< [s]
  double potential = 0.0;     ///< [V] mean over the window
  double spread = 0.0;        ///< [V] standard deviation over the window
  double drift = 0.0;         ///< [V] least-squares change over the window
  int samples = 0;            ///< meter readings in the window
  double force_mean = 0.0, force_min = 0.0, force_max = 0.0;  ///< [N]
  StructureLocation location;                                 ///< of the tip at `time`
  std::string reference_electrode;
};

/// The CP probe's meter and where its tip is on the structure.
class CpProbeInterface {
 public:
  virtual ~CpProbeInterface() = default;
  virtual CpMeterReport cpMeter() const = 0;
  /// The reference electrode the potentials are against ("Ag/AgCl/seawater").
  virtual std::string referenceElectrode() const = 0;
  /// The probe tip on the localized structure; nullopt before a fit.
  [[nodiscard]] virtual std::optional<StructureLocation> probeTipLocation() const = 0;
};

/// The task-priority hierarchy's tasks (vehicle and arms alike).
class TaskInterface {
 public:
  virtual ~TaskInterface() = default;
  /// The task called `name`, or nullopt when the hierarchy has none.
  [[nodiscard]] virtual std::optional<TaskId> findTask(std::string_view name) const = 0;
  virtual CommandOutcome setTaskEnabled(TaskId task, bool enabled) = 0;
  /// Target pose of a pose / position / heading task, in NED.
  virtual CommandOutcome setTaskTarget(TaskId task, const Eigen::Isometry3d& target) = 0;
  /// Feed-forward body twist of a vehicle velocity task.
  virtual CommandOutcome setVelocityFeedForward(TaskId task, const BodyTwist& body_twist) = 0;
  virtual TaskTracking taskTracking(TaskId task) const = 0;
};

/// The manipulators' joint controllers and their predefined trajectories.
class ArmsInterface {
 public:
  virtual ~ArmsInterface() = default;
  [[nodiscard]] virtual std::optional<ControllerId> findController(std::string_view name) const = 0;
  /// Stops `stop` and starts `start` atomically; refused as a whole.
  virtual CommandOutcome switchControllers(const std::vector<ControllerId>& start,
                                           const std::vector<ControllerId>& stop) = 0;
  [[nodiscard]] virtual std::optional<ArmId> findArm(std::string_view name) const = 0;
  /// The trajectory called `name` of `arm`, or nullopt.
  [[nodiscard]] virtual std::optional<TrajectoryId> findTrajectory(ArmId arm,
                                                                   std::string_view name) const = 0;
  /// Starts `trajectory` on the arm's trajectory controller. With
  /// `slow_to_limits`, a first segment the joints cannot fly in its time
  /// is slowed to their limits instead of refused (FirstSegment of
  /// libuvms/control/joint_trajectory_controller.hpp).
  virtual CommandOutcome startTrajectory(ArmId arm, TrajectoryId trajectory,
                                         bool slow_to_limits) = 0;
  [[nodiscard]] virtual Progress trajectoryProgress(ArmId arm) const = 0;
  /// Stops the trajectory (the arm holds where it is).
  virtual CommandOutcome cancelTrajectory(ArmId arm) = 0;
};

/// The vehicle's control modes and navigation state.
class VehicleInterface {
 public:
  virtual ~VehicleInterface() = default;
  /// Which body DOFs are velocity-controlled; the others are in thrust mode
  /// (the trim plus the reaction feed-forward).
  virtual void setVelocityControlledDofs(const std::array<bool, 6>& dofs) = 0;
  /// Holds the trim estimate as it is (true) or lets the velocity loops
  /// update it again (false): libuvms/vehicle/trim_estimator.hpp.
  virtual void setTrimHeld(bool held) = 0;
  /// The navigation's pose of the vehicle (never the anchor).
  virtual Eigen::Isometry3d vehiclePose() const = 0;
  /// Docked, the arms work relative to the structure as the vehicle was when
  /// anchoring began (ControlPipeline::setAnchored); released, on the
  /// navigation again.
  virtual void setPoseAnchored(bool anchored) = 0;
  /// [m] One-sigma of the horizontal position error the navigation has
  /// gathered since anchoring began: sqrt(sigma_now^2 - sigma_anchor^2) of
  /// its position uncertainty, the drift a vehicle held still can show
  /// (large once the DVL is lost: the filter dead-reckons on the INS alone).
  /// 0 while not anchored.
  virtual double driftStddevSinceAnchored() const = 0;
  /// Filtered time derivative of the surge velocity [m/s^2], computed at the
  /// control rate (the docking contact detector of Fig. 16).
  virtual double surgeAcceleration() const = 0;
};

/// The probe's force sensor and the compliant touch (adaptive admittance).
class ForceInterface {
 public:
  virtual ~ForceInterface() = default;
  /// Zeroes the force sensor at the next reading.
  virtual void tareForceSensor() = 0;
  /// Resets the admittance, makes `target` the compliant pose task's
  /// desired pose and swaps the probe pose task for the compliant one.
  virtual CommandOutcome beginContact(const Eigen::Isometry3d& target, double desired_force) = 0;
  virtual ContactReport contactReport() const = 0;
  /// Ends the touch: the probe pose task holds the current tip pose.
  virtual CommandOutcome endContact() = 0;
  /// Share of the probe reaction the thrusters cancel, in [0, 1].
  virtual CommandOutcome setFeedForwardFactor(double factor) = 0;
};

/// The ECA's magnet piston.
class MagnetInterface {
 public:
  virtual ~MagnetInterface() = default;
  virtual CommandOutcome commandPiston(double position) = 0;  ///< [m]
  virtual double pistonPosition() const = 0;                  ///< [m]
  virtual double pistonRetracted() const = 0;                 ///< [m] lower limit
  virtual double pistonExtended() const = 0;                  ///< [m] upper limit
  /// The vehicle's own notion of being on the structure: from the Docking
  /// tree's AnchorPose until the piston reads retracted on a healthy device
  /// (a piston whose device is not ok counts as not released). What a
  /// release must undo, and all it needs to undo.
  virtual bool magnetAttached() const = 0;
};

/// The devices' latched faults (mission/runtime/device_health_monitor.hpp):
/// a fault stays latched, and the control tick keeps the vehicle in its safe
/// state, until the mission clears it.
class HealthInterface {
 public:
  virtual ~HealthInterface() = default;
  /// The device called `name` ("bravo", "thrusters", ...) or driving the
  /// joint called `name` ("eca_piston"), or nullopt.
  [[nodiscard]] virtual std::optional<DeviceId> findDevice(std::string_view name) const = 0;
  /// "device: reason" of every latched fault, "; "-separated; empty when none.
  [[nodiscard]] virtual std::string latchedFaults() const = 0;
  [[nodiscard]] virtual bool faultLatched(DeviceId device) const = 0;
  /// Clears the device's latch; refused while the device does not report ok.
  virtual CommandOutcome clearFault(DeviceId device) = 0;
};

/// The structure's localization from camera observations.
class LocalizationInterface {
 public:
  virtual ~LocalizationInterface() = default;
  /// Forgets previous observations and starts collecting new ones.
  virtual void startLocalization() = 0;
  [[nodiscard]] virtual Progress localizationProgress() = 0;
  /// Valid once localizationProgress() returned kSucceeded or kFailed.
  virtual const StructureFix& structureFix() const = 0;
};

/// The mission's records for the progress display, summary and telemetry;
/// implemented by the mission loop, not by the robot.
class MissionBookkeeping {
 public:
  virtual ~MissionBookkeeping() = default;
  virtual void reportPhase(std::string_view phase) = 0;
  /// `index`: 1 for the first probe point popped, 2 for the next, ...
  virtual void reportProbePoint(int index) = 0;
  /// A settled CP reading at the current probe point (its `point` is set here).
  virtual void reportCpReading(const CpPointReading& reading) = 0;
};

}  // namespace uvms::mission
