// TareForceSensor, SetFeedForward.

#include "mission/nodes/mission_nodes.hpp"
#include "mission/nodes/node_support.hpp"

namespace uvms::mission {
namespace {

using bt::inputPort;
using bt::Status;

class TareForceSensor final : public bt::ActionNode {
 public:
  TareForceSensor(const bt::NodeConfig& config, ForceInterface& force)
      : ActionNode(config), force_(force) {}

 private:
  Status onStart() override {
    force_.tareForceSensor();
    return Status::Success;
  }
  Status onRunning() override { return Status::Success; }

  ForceInterface& force_;
};

class SetFeedForward final : public bt::ActionNode {
 public:
  SetFeedForward(const bt::NodeConfig& config, ForceInterface& force)
      : ActionNode(config), force_(force) {}

 private:
  Status onStart() override {
    const auto* factor = getInput<double>("factor");
    if (factor == nullptr) {
      return Status::Failure;
    }
    if (!(*factor >= 0.0 && *factor <= 1.0)) {
      return fail("factor must be in [0, 1]");
    }
    if (const CommandOutcome set = force_.setFeedForwardFactor(*factor); !set) {
      return fail("feed-forward factor refused: " + set.reason);
    }
    return Status::Success;
  }
  Status onRunning() override { return Status::Success; }

  ForceInterface& force_;
};

}  // namespace

void registerForceNodes(bt::NodeFactory& factory) {
  markInstantaneous(factory.registerAction(
      "TareForceSensor", "zeroes the probe's force sensor at its next reading", {},
      [](const bt::NodeConfig& c) {
        return std::make_unique<TareForceSensor>(c, c.bound<ForceInterface>());
      }));
  auto& feed_forward = factory.registerAction(
      "SetFeedForward", "sets the share of the probe reaction the thrusters cancel",
      {inputPort<double>("factor", "share of the reaction compensated, [0, 1]")},
      [](const bt::NodeConfig& c) {
        return std::make_unique<SetFeedForward>(c, c.bound<ForceInterface>());
      });
  feed_forward.check = [](const bt::LiteralView& literals, std::size_t, bt::Outcomes& outcomes) {
    const double* factor = literals.get<double>("factor");
    if (factor != nullptr && !(*factor >= 0.0 && *factor <= 1.0)) {
      throw bt::PortValueError("factor", "must be in [0, 1]");
    }
    outcomes.running = false;
    outcomes.may_run_forever = false;
  };
}

}  // namespace uvms::mission
