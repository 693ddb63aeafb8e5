// SetVehicleControlMode, HoldTrim, RecordVehiclePose, AnchorPose, IsAttached, TestAttachment,
// Surface.

#include <map>

#include "mission/nodes/mission_nodes.hpp"
#include "mission/nodes/node_support.hpp"

namespace uvms::mission {
namespace {

using bt::inputPort;
using bt::outputPort;
using bt::Status;

class SetVehicleControlMode final : public bt::ActionNode {
 public:
  SetVehicleControlMode(const bt::NodeConfig& config, VehicleInterface& vehicle)
      : ActionNode(config), vehicle_(vehicle) {}

 private:
  Status onStart() override {
    static const std::map<std::string, int> kDofs = {{"surge", 0}, {"sway", 1},  {"heave", 2},
                                                     {"roll", 3},  {"pitch", 4}, {"yaw", 5}};
    const auto* list = getInput<std::string>("velocity_dofs");
    if (list == nullptr) {
      return Status::Failure;
    }
    std::array<bool, 6> dofs{};
    for (const auto& name : splitNames(*list)) {
      const auto it = kDofs.find(name);
      if (it == kDofs.end()) {
        return fail("unknown vehicle DOF '" + name + "'");
      }
      dofs[it->second] = true;
    }
    vehicle_.setVelocityControlledDofs(dofs);
    return Status::Success;
  }
  Status onRunning() override { return Status::Success; }

  VehicleInterface& vehicle_;
};

class RecordVehiclePose final : public bt::ActionNode {
 public:
  RecordVehiclePose(const bt::NodeConfig& config, VehicleInterface& vehicle)
      : ActionNode(config), vehicle_(vehicle) {}

 private:
  Status onStart() override {
    return setOutput("pose", vehicle_.vehiclePose()) ? Status::Success
                                                     : fail("output 'pose' is not bound");
  }
  Status onRunning() override { return Status::Success; }

  VehicleInterface& vehicle_;
};

/// Passes one boolean port to a VehicleInterface switch (AnchorPose: the
/// pose anchor, HoldTrim: the trim estimate).
template <void (VehicleInterface::*kSwitch)(bool)>
class VehicleSwitch final : public bt::ActionNode {
 public:
  VehicleSwitch(const bt::NodeConfig& config, VehicleInterface& vehicle, const char* port)
      : ActionNode(config), vehicle_(vehicle), port_(port) {}

 private:
  Status onStart() override {
    const bool* value = getInput<bool>(port_);
    if (value == nullptr) {
      return Status::Failure;
    }
    (vehicle_.*kSwitch)(*value);
    return Status::Success;
  }
  Status onRunning() override { return Status::Success; }

  VehicleInterface& vehicle_;
  const char* port_;
};

/// How many of the navigation's own one-sigma drift since anchoring the
/// drift may exceed max_drift by before it counts as detachment. ESTIMATE:
/// three sigma, so that a held vehicle whose navigation dead-reckons (the
/// DVL lost) is not called detached by its own estimate's wander once in a
/// few hundred checks.
constexpr double kDriftSigmas = 3.0;

/// Attached means the vehicle has not drifted from where it docked: the
/// magnet is the only thing holding it while surge, sway and yaw are free.
/// The navigation's drift since anchoring widens the limit: a drift its own
/// uncertainty explains is not evidence that the magnet let go (the
/// navigation's validity is the health monitor's to judge).
class IsAttached final : public bt::ConditionNode {
 public:
  IsAttached(const bt::NodeConfig& config, VehicleInterface& vehicle)
      : ConditionNode(config), vehicle_(vehicle) {}

 private:
  Status check() override {
    const auto* docked = getInput<Eigen::Isometry3d>("docked_pose");
    const auto* max_drift = getInput<double>("max_drift");
    if (docked == nullptr || max_drift == nullptr) {
      return Status::Failure;
    }
    const double drift = (vehicle_.vehiclePose().translation() - docked->translation()).norm();
    const double limit = *max_drift + kDriftSigmas * vehicle_.driftStddevSinceAnchored();
    return drift <= limit ? Status::Success : Status::Failure;
  }

  VehicleInterface& vehicle_;
};

/// Pushes backwards with the vehicle velocity task; a held magnet keeps the
/// vehicle in place (section VIII: the attachment test).
class TestAttachment final : public TimedAction {
 public:
  TestAttachment(const bt::NodeConfig& config, VehicleInterface& vehicle, TaskInterface& tasks)
      : TimedAction(config), vehicle_(vehicle), tasks_(tasks), task_(resolveTask(config, tasks)) {}

 private:
  Status onStart() override {
    const auto* surge = getInput<double>("surge_velocity");
    if (surge == nullptr || !startClock("duration")) {
      return Status::Failure;
    }
    start_ = vehicle_.vehiclePose().translation();
    BodyTwist twist = BodyTwist::Zero();
    twist[0] = *surge;
    if (const CommandOutcome set = tasks_.setVelocityFeedForward(task_, twist); !set) {
      return fail("push refused: " + set.reason);
    }
    if (const CommandOutcome enabled = tasks_.setTaskEnabled(task_, true); !enabled) {
      return fail("enabling the velocity task refused: " + enabled.reason);
    }
    return Status::Running;
  }

  Status onRunning() override {
    const auto* max_drift = getInput<double>("max_drift");
    if (max_drift == nullptr) {
      return finish(Status::Failure);
    }
    if ((vehicle_.vehiclePose().translation() - start_).norm() > *max_drift) {
      return finish(Status::Failure);
    }
    return timedOut() ? finish(Status::Success) : Status::Running;
  }

  void onHalted() override {
    if (const std::string why = stopPushing(); !why.empty()) {
      reportError(why);
    }
  }

  Status finish(Status result) {
    const std::string why = stopPushing();
    return why.empty() ? result : fail(why);
  }

  /// Ends the push; empty, or why the robot refused.
  std::string stopPushing() {
    if (const CommandOutcome set = tasks_.setVelocityFeedForward(task_, BodyTwist::Zero()); !set) {
      return "ending the push refused: " + set.reason;
    }
    if (const CommandOutcome disabled = tasks_.setTaskEnabled(task_, false); !disabled) {
      return "disabling the velocity task refused: " + disabled.reason;
    }
    return {};
  }

  VehicleInterface& vehicle_;
  TaskInterface& tasks_;
  const TaskId task_;
  Eigen::Vector3d start_ = Eigen::Vector3d::Zero();
};

/// Rises to `depth` below the surface holding the current horizontal position and heading.
class Surface final : public TimedAction {
 public:
  Surface(const bt::NodeConfig& config, VehicleInterface& vehicle, TaskInterface& tasks)
      : TimedAction(config),
        vehicle_(vehicle),
        tasks_(tasks),
        task_(resolveTask(config, tasks)),
        heading_task_(resolveTask(config, tasks, "heading_task")) {}

 private:
  Status onStart() override {
    const auto* depth = getInput<double>("depth");
    if (depth == nullptr || !startClock()) {
      return Status::Failure;
    }
    depth_ = *depth;
    Eigen::Isometry3d target = vehicle_.vehiclePose();
    target.translation().z() = depth_;
    if (const CommandOutcome set = tasks_.setTaskTarget(task_, target); !set) {
      return fail("surface target refused: " + set.reason);
    }
    if (const CommandOutcome enabled = tasks_.setTaskEnabled(task_, true); !enabled) {
      return fail("enabling the position task refused: " + enabled.reason);
    }
    // The heading too: after docking the heading task is off (the vehicle
    // velocity task held the vehicle), and a position task alone lets the
    // vehicle turn as it rises.
    if (const CommandOutcome set = tasks_.setTaskTarget(heading_task_, target); !set) {
      return fail("heading target refused: " + set.reason);
    }
    if (const CommandOutcome enabled = tasks_.setTaskEnabled(heading_task_, true); !enabled) {
      return fail("enabling the heading task refused: " + enabled.reason);
    }
    return Status::Running;
  }

  Status onRunning() override {
    const auto* tolerance = getInput<double>("tolerance");
    if (tolerance == nullptr) {
      return Status::Failure;
    }
    if (vehicle_.vehiclePose().translation().z() <= depth_ + *tolerance) {
      return Status::Success;
    }
    return timedOut() ? Status::Failure : Status::Running;
  }

  VehicleInterface& vehicle_;
  TaskInterface& tasks_;
  const TaskId task_;
  const TaskId heading_task_;
  double depth_ = 0.0;
};

}  // namespace

void registerVehicleNodes(bt::NodeFactory& factory) {
  markInstantaneous(factory.registerAction(
      "SetVehicleControlMode",
      "puts the listed DOFs in velocity control, the others in thrust mode",
      {inputPort<std::string>("velocity_dofs", "velocity-controlled DOFs, e.g. \"heave\"")},
      [](const bt::NodeConfig& c) {
        return std::make_unique<SetVehicleControlMode>(c, c.bound<VehicleInterface>());
      }));
  markInstantaneous(factory.registerAction(
      "HoldTrim",
      "holds the trim (the thrust the velocity loops spend against the current) as it is, for "
      "the DOFs in thrust mode to apply once docked (held: false lets the loops update it again)",
      {inputPort<bool>("held", "true to hold, false to estimate again").withDefault(true)},
      [](const bt::NodeConfig& c) {
        return std::make_unique<VehicleSwitch<&VehicleInterface::setTrimHeld>>(
            c, c.bound<VehicleInterface>(), "held");
      }));
  markInstantaneous(factory.registerAction(
      "RecordVehiclePose", "writes the vehicle pose to `pose`",
      {outputPort<Eigen::Isometry3d>("pose", "the vehicle pose now")}, [](const bt::NodeConfig& c) {
        return std::make_unique<RecordVehiclePose>(c, c.bound<VehicleInterface>());
      }));
  markInstantaneous(factory.registerAction(
      "AnchorPose",
      "docked: the arms work relative to the structure as the vehicle was now, so that the "
      "navigation's drift does not move them (anchored: false returns them to the navigation)",
      {inputPort<bool>("anchored", "true to anchor, false to release").withDefault(true)},
      [](const bt::NodeConfig& c) {
        return std::make_unique<VehicleSwitch<&VehicleInterface::setPoseAnchored>>(
            c, c.bound<VehicleInterface>(), "anchored");
      }));
  factory.registerCondition(
      "IsAttached",
      "the vehicle is within max_drift of where it docked, widened by three times the "
      "navigation's own one-sigma drift since anchoring",
      {inputPort<Eigen::Isometry3d>("docked_pose", "vehicle pose recorded at docking"),
       inputPort<double>("max_drift", "[m]").withDefault(0.1)},
      [](const bt::NodeConfig& c) {
        return std::make_unique<IsAttached>(c, c.bound<VehicleInterface>());
      });
  markBoundedByTimeout(
      factory.registerAction(
          "TestAttachment",
          "pushes with the vehicle velocity task for `duration`; succeeds if the vehicle moved "
          "less than max_drift (a held magnet keeps it in place)",
          {inputPort<double>("surge_velocity", "backwards push [m/s]").withDefault(-0.1),
           inputPort<double>("duration", "push duration [s]").withDefault(3.0),
           inputPort<double>("max_drift", "[m]").withDefault(0.05),
           inputPort<std::string>("task", "the vehicle velocity task")
               .withDefault(std::string("auv_velocity"))
               .literalOnly()},
          [](const bt::NodeConfig& c) {
            return std::make_unique<TestAttachment>(c, c.bound<VehicleInterface>(),
                                                    c.bound<TaskInterface>());
          }),
      "duration");
  markBoundedByTimeout(factory.registerAction(
      "Surface", "rises to `depth`, holding the horizontal position and heading",
      {inputPort<double>("depth", "target depth [m]").withDefault(0.5),
       inputPort<double>("tolerance", "[m]").withDefault(0.3),
       inputPort<double>("timeout", "[s]").withDefault(120.0),
       inputPort<std::string>("task", "the vehicle position task")
           .withDefault(std::string("auv_position"))
           .literalOnly(),
       inputPort<std::string>("heading_task", "the vehicle heading task")
           .withDefault(std::string("auv_heading"))
           .literalOnly()},
      [](const bt::NodeConfig& c) {
        return std::make_unique<Surface>(c, c.bound<VehicleInterface>(), c.bound<TaskInterface>());
      }));
}

}  // namespace uvms::mission
