// SetPhase.

#include "mission/nodes/mission_nodes.hpp"
#include "mission/nodes/node_support.hpp"

namespace uvms::mission {
namespace {

using bt::inputPort;
using bt::Status;

class SetPhase final : public bt::ActionNode {
 public:
  SetPhase(const bt::NodeConfig& config, MissionBookkeeping& bookkeeping)
      : ActionNode(config), bookkeeping_(bookkeeping) {}

 private:
  Status onStart() override {
    const auto* phase = getInput<std::string>("phase");
    if (phase == nullptr) {
      return Status::Failure;
    }
    bookkeeping_.reportPhase(*phase);
    return Status::Success;
  }
  Status onRunning() override { return Status::Success; }

  MissionBookkeeping& bookkeeping_;
};

}  // namespace

void registerBookkeepingNodes(bt::NodeFactory& factory) {
  markInstantaneous(factory.registerAction(
      "SetPhase", "reports the mission phase (progress display, summary, telemetry)",
      {inputPort<std::string>("phase", "mission phase name")}, [](const bt::NodeConfig& c) {
        return std::make_unique<SetPhase>(c, c.bound<MissionBookkeeping>());
      }));
}

}  // namespace uvms::mission
