// LocalizeStructure, PopSetpoint, PushSetpoint, IsSetpointsStackEmpty.

#include "mission/nodes/mission_nodes.hpp"
#include "mission/nodes/node_support.hpp"

namespace uvms::mission {
namespace {

using bt::inoutPort;
using bt::inputPort;
using bt::outputPort;
using bt::PoseStack;
using bt::Status;

class LocalizeStructure final : public TimedAction {
 public:
  LocalizeStructure(const bt::NodeConfig& config, LocalizationInterface& localization)
      : TimedAction(config), localization_(localization) {}

 private:
  Status onStart() override {
    if (!startClock()) {
      return Status::Failure;
    }
    localization_.startLocalization();
    return Status::Running;
  }

  Status onRunning() override {
    switch (localization_.localizationProgress()) {
      case Progress::kSucceeded: {
        const StructureFix& fix = localization_.structureFix();
        setOutput("attach", fix.attach);
        setOutput("probes", PoseStack(fix.probes));
        return Status::Success;
      }
      case Progress::kFailed:
        return fail("localization failed: " + localization_.structureFix().failure);
      case Progress::kRunning:
        break;
    }
    return timedOut() ? Status::Failure : Status::Running;
  }

  LocalizationInterface& localization_;
};

class PopSetpoint final : public bt::ActionNode {
 public:
  PopSetpoint(const bt::NodeConfig& config, MissionBookkeeping& bookkeeping)
      : ActionNode(config), bookkeeping_(bookkeeping) {}

 private:
  Status onStart() override {
    PoseStack* stack = getOutput<PoseStack>("stack");
    if (stack == nullptr) {
      return Status::Failure;
    }
    if (stack->empty()) {
      return Status::Failure;
    }
    const Eigen::Isometry3d top = stack->back();
    stack->pop_back();
    if (!setOutput("setpoint", top)) {
      return fail("output 'setpoint' is not bound");
    }
    bookkeeping_.reportProbePoint(++popped_);
    return Status::Success;
  }
  Status onRunning() override { return Status::Success; }

  MissionBookkeeping& bookkeeping_;
  int popped_ = 0;
};

/// Puts a setpoint back on top of the stack: a point whose touches failed
/// stays to be probed, so that the stack is not empty when probing ends.
class PushSetpoint final : public bt::ActionNode {
 public:
  explicit PushSetpoint(const bt::NodeConfig& config) : ActionNode(config) {}

 private:
  Status onStart() override {
    PoseStack* stack = getOutput<PoseStack>("stack");
    const auto* setpoint = getInput<Eigen::Isometry3d>("setpoint");
    if (stack == nullptr || setpoint == nullptr) {
      return Status::Failure;
    }
    stack->push_back(*setpoint);
    return Status::Success;
  }
  Status onRunning() override { return Status::Success; }
};

class IsSetpointsStackEmpty final : public bt::ConditionNode {
 public:
  explicit IsSetpointsStackEmpty(const bt::NodeConfig& config) : ConditionNode(config) {}

 private:
  Status check() override {
    const auto* stack = getInput<PoseStack>("stack");
    if (stack == nullptr) {
      return Status::Failure;
    }
    return stack->empty() ? Status::Success : Status::Failure;
  }
};

}  // namespace

void registerLocalizationNodes(bt::NodeFactory& factory) {
  markBoundedByTimeout(factory.registerAction(
      "LocalizeStructure",
      "localizes the structure from the camera: the magnet attach pose and the probe "
      "setpoints",
      {outputPort<Eigen::Isometry3d>("attach", "magnet attach pose, NED"),
       outputPort<PoseStack>("probes", "probe setpoints, back() first"),
       inputPort<double>("timeout", "[s]").withDefault(60.0)},
      [](const bt::NodeConfig& c) {
        return std::make_unique<LocalizeStructure>(c, c.bound<LocalizationInterface>());
      }));
  markInstantaneous(factory.registerAction(
      "PopSetpoint",
      "pops the top of `stack` into `setpoint` and reports the probe point; fails when the "
      "stack is empty",
      {inoutPort<PoseStack>("stack", "setpoint stack"),
       outputPort<Eigen::Isometry3d>("setpoint", "the popped top")},
      [](const bt::NodeConfig& c) {
        return std::make_unique<PopSetpoint>(c, c.bound<MissionBookkeeping>());
      }));
  markInstantaneous(factory.registerAction(
      "PushSetpoint", "pushes `setpoint` back on top of `stack` (a point left to probe)",
      {inoutPort<PoseStack>("stack", "setpoint stack"),
       inputPort<Eigen::Isometry3d>("setpoint", "the setpoint to put back")},
      [](const bt::NodeConfig& c) { return std::make_unique<PushSetpoint>(c); }));
  factory.registerCondition<IsSetpointsStackEmpty>(
      "IsSetpointsStackEmpty", {inputPort<PoseStack>("stack", "setpoint stack")},
      "`stack` is empty");
}

}  // namespace uvms::mission
