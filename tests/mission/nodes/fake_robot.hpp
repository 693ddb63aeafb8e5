#pragma once

// A scripted robot for the mission-node tests: implements every robot
// interface and the mission bookkeeping, records what the nodes asked for
// and answers with whatever the test sets.

#include <algorithm>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "libuvms/common/clock.hpp"
#include "mission/bt/tree.hpp"
#include "mission/nodes/mission_nodes.hpp"
#include "mission/nodes/robot.hpp"

namespace uvms::mission::testing {

class FakeRobot final : public TaskInterface,
                        public ArmsInterface,
                        public VehicleInterface,
                        public ForceInterface,
                        public MagnetInterface,
                        public LocalizationInterface,
                        public CpProbeInterface,
                        public HealthInterface,
                        public MissionBookkeeping {
 public:
  /// Non-empty: every command that can be refused is, with this reason.
  std::string refuse;

  std::vector<std::string> tasks = {"auv_position", "auv_heading",   "auv_velocity",
                                    "eca_ee_pose",  "bravo_ee_pose", "bravo_ee_compliant_pose"};
  std::map<std::string, bool, std::less<>> enabled;
  std::map<std::string, Eigen::Isometry3d, std::less<>> targets;
  std::map<std::string, TaskTracking, std::less<>> reports;
  std::map<std::string, BodyTwist, std::less<>> velocity_feed_forward;

  std::vector<std::string> controllers = {"eca_velocity", "bravo_velocity", "eca_trajectory",
                                          "bravo_trajectory", "eca_piston_position"};
  std::vector<std::string> started, stopped;
  std::vector<std::string> arms = {"eca", "bravo"};
  std::vector<std::string> trajectory_names = {"unfold",   "fold",         "eca_unfold",
                                               "eca_fold", "bravo_unfold", "bravo_fold"};
  /// Per arm: the last trajectory started, and its progress.
  std::map<std::string, std::string, std::less<>> following;
  std::map<std::string, Progress, std::less<>> trajectories;
  std::map<std::string, bool, std::less<>> slowed_to_limits;
  /// What a trajectory reports right after startTrajectory().
  Progress trajectory_on_start = Progress::kRunning;
  std::vector<std::string> cancelled;

  double piston = 0.0, piston_command = -1.0;
  bool attached = false;
  std::array<bool, 6> velocity_dofs{true, true, true, false, false, true};
  bool anchored = false;
  double drift_stddev = 0.0;
  bool trim_held = false;
  Eigen::Isometry3d vehicle = Eigen::Isometry3d::Identity();
  double surge_acceleration = 0.0;

  int tares = 0;
  ContactReport contact;
  Eigen::Isometry3d contact_target = Eigen::Isometry3d::Identity();
  int contacts_begun = 0, contacts_ended = 0;
  double feed_forward_factor = -1.0;

  int localizations = 0;
  Progress localization = Progress::kRunning;
  /// What localization reports right after startLocalization().
  Progress localization_on_start = Progress::kRunning;
  StructureFix fix;

  CpMeterReport cp_meter{true, "ok", -1.0, 0.0, 0};
  std::string reference_electrode = "Ag/AgCl/seawater";
  std::optional<StructureLocation> tip_location = StructureLocation{0.045, -0.45};

  /// Device names, and the joint names the trees use for devices (the
  /// runtime resolves a joint to the device driving it; here each is its own).
  std::vector<std::string> devices = {"eca",       "bravo",      "piston",     "thrusters",
                                      "ft_sensor", "navigation", "eca_piston", "eca_joint1"};
  /// Per device: its latched fault's reason (absent: not latched) and
  /// whether it reports ok now.
  std::map<std::string, std::string, std::less<>> latched;
  std::map<std::string, bool, std::less<>> reports_ok;
  std::vector<std::string> cleared;

  std::vector<std::string> phases;
  std::vector<int> probe_points;
  std::vector<CpPointReading> cp_readings;

  /// A new meter reading of `potential` [V] at `stamp` [s].
  void meterReads(double stamp, double potential) {
    cp_meter.stamp = stamp;
    cp_meter.potential = potential;
    ++cp_meter.sequence;
  }

  // TaskInterface
  std::optional<TaskId> findTask(std::string_view name) const override {
    return find<TaskId>(tasks, name);
  }
  CommandOutcome setTaskEnabled(TaskId task, bool on) override {
    return command([&] { enabled[tasks.at(index(task))] = on; });
  }
  CommandOutcome setTaskTarget(TaskId task, const Eigen::Isometry3d& target) override {
    return command([&] { targets[tasks.at(index(task))] = target; });
  }
  CommandOutcome setVelocityFeedForward(TaskId task, const BodyTwist& twist) override {
    return command([&] { velocity_feed_forward[tasks.at(index(task))] = twist; });
  }
  TaskTracking taskTracking(TaskId task) const override {
    const auto it = reports.find(tasks.at(index(task)));
    return it == reports.end() ? TaskTracking{} : it->second;
  }

  // ArmsInterface
  std::optional<ControllerId> findController(std::string_view name) const override {
    return find<ControllerId>(controllers, name);
  }
  CommandOutcome switchControllers(const std::vector<ControllerId>& start,
                                   const std::vector<ControllerId>& stop) override {
    return command([&] {
      for (const ControllerId id : start) {
        started.push_back(controllers.at(index(id)));
      }
      for (const ControllerId id : stop) {
        stopped.push_back(controllers.at(index(id)));
      }
    });
  }
  std::optional<ArmId> findArm(std::string_view name) const override {
    return find<ArmId>(arms, name);
  }
  std::optional<TrajectoryId> findTrajectory(ArmId, std::string_view name) const override {
    return find<TrajectoryId>(trajectory_names, name);
  }
  CommandOutcome startTrajectory(ArmId arm, TrajectoryId trajectory, bool slow_to_limits) override {
    return command([&] {
      slowed_to_limits[arms.at(index(arm))] = slow_to_limits;
      following[arms.at(index(arm))] = trajectory_names.at(index(trajectory));
      trajectories[arms.at(index(arm))] = trajectory_on_start;
    });
  }
  Progress trajectoryProgress(ArmId arm) const override {
    return trajectories.at(arms.at(index(arm)));
  }
  CommandOutcome cancelTrajectory(ArmId arm) override {
    return command([&] { cancelled.push_back(arms.at(index(arm))); });
  }

  // MagnetInterface
  CommandOutcome commandPiston(double position) override {
    return command([&] { piston_command = position; });
  }
  double pistonPosition() const override { return piston; }
  double pistonRetracted() const override { return 0.0; }
  double pistonExtended() const override { return 0.08; }
  bool magnetAttached() const override { return attached; }

  // VehicleInterface
  void setVelocityControlledDofs(const std::array<bool, 6>& dofs) override { velocity_dofs = dofs; }
  void setTrimHeld(bool held) override { trim_held = held; }
  Eigen::Isometry3d vehiclePose() const override { return vehicle; }
  void setPoseAnchored(bool value) override { anchored = value; }
  double driftStddevSinceAnchored() const override { return drift_stddev; }
  double surgeAcceleration() const override { return surge_acceleration; }

  // ForceInterface
  void tareForceSensor() override { ++tares; }
  CommandOutcome beginContact(const Eigen::Isometry3d& target, double desired_force) override {
    return command([&] {
      ++contacts_begun;
      contact_target = target;
      contact.active = true;
      contact.desired_force = desired_force;
    });
  }
  ContactReport contactReport() const override { return contact; }
  CommandOutcome endContact() override {
    return command([&] {
      ++contacts_ended;
      contact.active = false;
    });
  }
  CommandOutcome setFeedForwardFactor(double factor) override {
    return command([&] { feed_forward_factor = factor; });
  }

  // LocalizationInterface
  void startLocalization() override {
    ++localizations;
    localization = localization_on_start;
  }
  Progress localizationProgress() override { return localization; }
  const StructureFix& structureFix() const override { return fix; }

  // CpProbeInterface
  CpMeterReport cpMeter() const override { return cp_meter; }
  std::string referenceElectrode() const override { return reference_electrode; }
  std::optional<StructureLocation> probeTipLocation() const override { return tip_location; }

  // HealthInterface
  std::optional<DeviceId> findDevice(std::string_view name) const override {
    return find<DeviceId>(devices, name);
  }
  std::string latchedFaults() const override {
    std::string faults;
    for (const auto& [device, reason] : latched) {
      faults += (faults.empty() ? "" : "; ") + device + ": " + reason;
    }
    return faults;
  }
  bool faultLatched(DeviceId device) const override {
    return latched.count(devices.at(index(device))) != 0;
  }
  CommandOutcome clearFault(DeviceId device) override {
    const std::string& name = devices.at(index(device));
    const auto ok = reports_ok.find(name);
    if (ok == reports_ok.end() || !ok->second) {
      return CommandOutcome::refused("device '" + name + "' is fault");
    }
    latched.erase(name);
    cleared.push_back(name);
    return CommandOutcome::accepted();
  }

  // MissionBookkeeping
  void reportPhase(std::string_view phase) override { phases.emplace_back(phase); }
  void reportProbePoint(int index) override { probe_points.push_back(index); }
  void reportCpReading(const CpPointReading& reading) override {
    cp_readings.push_back(reading);
    cp_readings.back().point = probe_points.empty() ? 0 : probe_points.back();
  }

  /// Bindings that give every mission node this robot.
  bt::Bindings bindings() {
    return missionBindings({*this, *this, *this, *this, *this, *this, *this, *this, *this});
  }

 private:
  template <typename Id>
  static std::optional<Id> find(const std::vector<std::string>& names, std::string_view name) {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) {
      return std::nullopt;
    }
    return Id{static_cast<int>(it - names.begin())};
  }
  template <typename Id>
  static std::size_t index(Id id) {
    return static_cast<std::size_t>(id.index);
  }
  /// Runs `apply` unless the test refuses commands.
  template <typename Apply>
  CommandOutcome command(const Apply& apply) {
    if (!refuse.empty()) {
      return CommandOutcome::refused(refuse);
    }
    apply();
    return CommandOutcome::accepted();
  }
};

/// A tree built from YAML text with the mission nodes bound to a FakeRobot,
/// ticked on a manual clock at 10 Hz.
struct Harness {
  FakeRobot robot;
  ManualClock clock;
  bt::NodeFactory factory;
  std::unique_ptr<bt::Tree> tree;

  explicit Harness(const std::string& yaml) {
    registerMissionNodes(factory);
    tree = bt::buildTree(bt::parseDocument(yaml, "test.yaml"), factory, clock, robot.bindings());
  }
  bt::Status tick() {
    clock.advance(0.1);
    return tree->tick();
  }
};

/// "trees: {T: {root: <node>}}" around a one-line node.
inline std::string singleNodeTree(const std::string& node, const std::string& ports = "") {
  return "trees:\n  T:\n" + (ports.empty() ? std::string() : "    ports: " + ports + "\n") +
         "    root: " + node + "\n";
}

/// The TreeError message of building `yaml` with the mission nodes on a
/// FakeRobot; empty when it builds.
inline std::string loadError(const std::string& yaml) {
  try {
    Harness harness(yaml);
  } catch (const bt::TreeError& e) {
    return e.what();
  }
  return {};
}

}  // namespace uvms::mission::testing
