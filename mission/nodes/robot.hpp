#pragma once

// The robot as the mission's behaviour-tree nodes see it. The vehicle
// runtime (mission/runtime) implements it over the real control stack; the
// node tests implement it with a scripted fake. Every call is made from the
// tree's tick, between control ticks, on the control thread.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

namespace uvms::mission {

/// State of a robot activity an action waits on.
enum class Progress { kRunning, kSucceeded, kFailed };

/// A task's tracking state, as the task-priority solver reports it.
struct TaskReport {
  bool known = false;  ///< false: no task of that name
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

/// The mission's interface to the vehicle, the arms and their controllers.
class Robot {
 public:
  virtual ~Robot() = default;

  // --- task priority ---
  virtual bool hasTask(std::string_view task) const = 0;
  virtual void setTaskEnabled(std::string_view task, bool enabled) = 0;
  /// Target pose of a pose / position / heading task, in NED.
  virtual void setTaskTarget(std::string_view task, const Eigen::Isometry3d& target) = 0;
  /// Feed-forward body twist of the vehicle velocity task [m/s, rad/s].
  virtual void setVehicleVelocityFeedForward(const Eigen::Matrix<double, 6, 1>& body_twist) = 0;
  virtual TaskReport taskReport(std::string_view task) const = 0;

  // --- controllers ---
  /// Starts and stops controllers atomically; false (and `why`) if refused.
  virtual bool switchControllers(const std::vector<std::string>& start,
                                 const std::vector<std::string>& stop, std::string& why) = 0;
  /// Starts a named predefined trajectory on an arm's trajectory controller.
  virtual bool startTrajectory(std::string_view arm, std::string_view trajectory,
                               std::string& why) = 0;
  virtual Progress trajectoryProgress(std::string_view arm) const = 0;
  /// Stops the trajectory (the arm holds where it is).
  virtual void cancelTrajectory(std::string_view arm) = 0;

  // --- magnet piston ---
  virtual void commandPiston(double position) = 0;  ///< [m]
  virtual double pistonPosition() const = 0;        ///< [m]
  virtual double pistonRetracted() const = 0;       ///< [m] lower limit
  virtual double pistonExtended() const = 0;        ///< [m] upper limit

  // --- vehicle ---
  /// Which body DOFs are velocity-controlled; the others are in thrust mode
  /// (zero wrench plus the reaction feed-forward).
  virtual void setVelocityControlledDofs(const std::array<bool, 6>& dofs) = 0;
  virtual Eigen::Isometry3d vehiclePose() const = 0;
  /// Filtered time derivative of the surge velocity [m/s^2], computed at the
  /// control rate (the docking contact detector of Fig. 16).
  virtual double surgeAcceleration() const = 0;

  // --- contact force ---
  virtual void tareForceSensor() = 0;
  /// Resets the admittance, makes `target` the compliant pose task's
  /// desired pose and swaps the probe pose task for the compliant one.
  virtual void beginContact(const Eigen::Isometry3d& target, double desired_force) = 0;
  virtual ContactReport contactReport() const = 0;
  /// Ends the touch: the probe pose task holds the current tip pose.
  virtual void endContact() = 0;
  /// Share of the probe reaction the thrusters cancel, in [0, 1].
  virtual void setFeedForwardFactor(double factor) = 0;

  // --- localization ---
  virtual void startLocalization() = 0;
  virtual Progress localizationProgress() = 0;
  /// Valid once localizationProgress() returned kSucceeded or kFailed.
  virtual const StructureFix& structureFix() const = 0;

  // --- mission bookkeeping (progress display, summary, telemetry) ---
  virtual void reportPhase(std::string_view phase) = 0;
  virtual void reportProbePoint(int index) = 0;
};

}  // namespace uvms::mission
