// GoToPose, GoToCompliantPose, SwitchTasks, SetVehicleVelocity.

#include <cmath>

#include "mission/nodes/mission_nodes.hpp"
#include "mission/nodes/node_support.hpp"

namespace uvms::mission {
namespace {

using bt::inputPort;
using bt::Status;

class GoToPose final : public TimedAction {
 public:
  GoToPose(const bt::NodeConfig& config, Robot& robot) : TimedAction(config), robot_(robot) {}

 private:
  Status onStart() override {
    const auto* task = getInput<std::string>("task");
    const auto* target = getInput<Eigen::Isometry3d>("target");
    const auto* offset = getInput<Eigen::Vector3d>("offset");
    if (task == nullptr || target == nullptr || offset == nullptr || !startClock()) {
      return Status::Failure;
    }
    if (!robot_.hasTask(*task)) {
      return fail("unknown task '" + *task + "'");
    }
    task_ = *task;
    robot_.setTaskTarget(task_, *target * Eigen::Translation3d(*offset));
    robot_.setTaskEnabled(task_, true);
    return Status::Running;
  }

  Status onRunning() override {
    const auto* position_tolerance = getInput<double>("position_tolerance");
    const auto* orientation_tolerance = getInput<double>("orientation_tolerance");
    if (position_tolerance == nullptr || orientation_tolerance == nullptr) {
      return Status::Failure;
    }
    const TaskReport report = robot_.taskReport(task_);
    if (report.position_error <= *position_tolerance &&
        report.orientation_error <= *orientation_tolerance) {
      return Status::Success;
    }
    return timedOut() ? Status::Failure : Status::Running;
  }

  Robot& robot_;
  std::string task_;
};

class GoToCompliantPose final : public TimedAction {
 public:
  GoToCompliantPose(const bt::NodeConfig& config, Robot& robot)
      : TimedAction(config), robot_(robot) {}

 private:
  Status onStart() override {
    const auto* target = getInput<Eigen::Isometry3d>("target");
    const auto* force = getInput<double>("force");
    if (target == nullptr || force == nullptr || !startClock()) {
      return Status::Failure;
    }
    robot_.beginContact(*target, *force);
    settled_since_ = -1.0;
    return Status::Running;
  }

  Status onRunning() override {
    const auto* force_tolerance = getInput<double>("force_tolerance");
    const auto* position_tolerance = getInput<double>("position_tolerance");
    const auto* settle_time = getInput<double>("settle_time");
    if (force_tolerance == nullptr || position_tolerance == nullptr || settle_time == nullptr) {
      return finish(Status::Failure);
    }
    const ContactReport contact = robot_.contactReport();
    const bool within = contact.active &&
                        std::abs(contact.force - contact.desired_force) <= *force_tolerance &&
                        contact.position_error <= *position_tolerance;
    if (!within) {
      settled_since_ = -1.0;
    } else if (settled_since_ < 0.0) {
      settled_since_ = now();
    }
    // Both at the tree's ticks and, for the force, at every control tick.
    if (within && now() - settled_since_ >= *settle_time && contact.settled_time >= *settle_time) {
      return finish(Status::Success);
    }
    return timedOut() ? finish(Status::Failure) : Status::Running;
  }

  void onHalted() override { robot_.endContact(); }

  Status finish(Status result) {
    robot_.endContact();
    return result;
  }

  Robot& robot_;
  double settled_since_ = -1.0;
};

class SwitchTasks final : public bt::ActionNode {
 public:
  SwitchTasks(const bt::NodeConfig& config, Robot& robot) : ActionNode(config), robot_(robot) {}

 private:
  Status onStart() override {
    const auto* enable = getInput<std::string>("enable");
    const auto* disable = getInput<std::string>("disable");
    if (enable == nullptr || disable == nullptr) {
      return Status::Failure;
    }
    const auto to_enable = splitNames(*enable);
    const auto to_disable = splitNames(*disable);
    // Check every name first so that a typo changes nothing.
    for (const auto* list : {&to_enable, &to_disable}) {
      for (const auto& task : *list) {
        if (!robot_.hasTask(task)) {
          return fail("unknown task '" + task + "'");
        }
      }
    }
    for (const auto& task : to_disable) {
      robot_.setTaskEnabled(task, false);
    }
    for (const auto& task : to_enable) {
      robot_.setTaskEnabled(task, true);
    }
    return Status::Success;
  }
  Status onRunning() override { return Status::Success; }

  Robot& robot_;
};

class SetVehicleVelocity final : public bt::ActionNode {
 public:
  SetVehicleVelocity(const bt::NodeConfig& config, Robot& robot)
      : ActionNode(config), robot_(robot) {}

 private:
  Status onStart() override {
    const auto* twist = getInput<Eigen::VectorXd>("twist");
    const auto* task = getInput<std::string>("task");
    if (twist == nullptr || task == nullptr) {
      return Status::Failure;
    }
    if (twist->size() != 6) {
      return fail("twist must have 6 components [vx vy vz wx wy wz]");
    }
    if (!robot_.hasTask(*task)) {
      return fail("unknown task '" + *task + "'");
    }
    robot_.setVehicleVelocityFeedForward(*twist);
    robot_.setTaskEnabled(*task, twist->cwiseAbs().maxCoeff() > 0.0);
    return Status::Success;
  }
  Status onRunning() override { return Status::Success; }

  Robot& robot_;
};

}  // namespace

void registerTaskNodes(bt::NodeFactory& factory, Robot& robot) {
  markBoundedByTimeout(factory.registerAction(
      "GoToPose",
      {inputPort<std::string>("task", "task-priority task to drive"),
       inputPort<Eigen::Isometry3d>("target", "pose in NED"),
       inputPort<Eigen::Vector3d>("offset", "goal offset in the target's frame [m]")
           .withDefault(Eigen::Vector3d(Eigen::Vector3d::Zero())),
       inputPort<double>("position_tolerance", "[m]").withDefault(0.05),
       inputPort<double>("orientation_tolerance", "[rad]").withDefault(0.1),
       inputPort<double>("timeout", "[s]").withDefault(60.0)},
      [&robot](const bt::NodeConfig& c) { return std::make_unique<GoToPose>(c, robot); }));
  markBoundedByTimeout(factory.registerAction(
      "GoToCompliantPose",
      {inputPort<Eigen::Isometry3d>("target", "probe-tip pose on the surface, NED"),
       inputPort<double>("force", "desired contact force [N]"),
       inputPort<double>("force_tolerance", "[N]").withDefault(2.0),
       inputPort<double>("position_tolerance", "[m]").withDefault(0.03),
       inputPort<double>("settle_time", "both within tolerance this long [s]").withDefault(1.0),
       inputPort<double>("timeout", "[s]").withDefault(40.0)},
      [&robot](const bt::NodeConfig& c) { return std::make_unique<GoToCompliantPose>(c, robot); }));
  markInstantaneous(factory.registerAction(
      "SwitchTasks",
      {inputPort<std::string>("enable", "comma-separated task names").withDefault(std::string()),
       inputPort<std::string>("disable", "comma-separated task names").withDefault(std::string())},
      [&robot](const bt::NodeConfig& c) { return std::make_unique<SwitchTasks>(c, robot); }));
  markInstantaneous(factory.registerAction(
      "SetVehicleVelocity",
      {inputPort<Eigen::VectorXd>("twist", "body twist feed-forward [m/s, rad/s]")
           .withDefault(Eigen::VectorXd(Eigen::VectorXd::Zero(6))),
       inputPort<std::string>("task", "the vehicle velocity task")
           .withDefault(std::string("auv_velocity"))},
      [&robot](const bt::NodeConfig& c) {
        return std::make_unique<SetVehicleVelocity>(c, robot);
      }));
}

}  // namespace uvms::mission
