#include "mission/bt/factory.hpp"

#include <cstdint>
#include <limits>

#include "mission/bt/composites.hpp"
#include "mission/bt/decorators.hpp"

namespace uvms::bt {
namespace {

constexpr std::size_t kAny = std::numeric_limits<std::size_t>::max();

template <typename T>
NodeCreator creator() {
  return [](const NodeConfig& config) { return std::make_unique<T>(config); };
}

NodeTypeInfo manifest(const std::string& type, NodeKind kind, std::size_t min_children,
                      std::size_t max_children, NodeCreator create, std::string description,
                      std::vector<PortDeclaration> ports = {}) {
  NodeTypeInfo info;
  info.type = type;
  info.kind = kind;
  info.ports = std::move(ports);
  info.min_children = min_children;
  info.max_children = max_children;
  info.create = std::move(create);
  info.description = std::move(description);
  return info;
}

void requireAtLeast(const LiteralView& literals, const std::string& port, int minimum) {
  const int* value = literals.get<int>(port);
  if (value != nullptr && *value < minimum) {
    throw PortValueError(
        port, port + " must be >= " + std::to_string(minimum) + ", got " + std::to_string(*value));
  }
}

}  // namespace

const PortDeclaration* NodeTypeInfo::port(const std::string& name) const {
  for (const PortDeclaration& declaration : ports) {
    if (declaration.name == name) {
      return &declaration;
    }
  }
  return nullptr;
}

NodeFactory::NodeFactory() : types_(std::make_shared<TypeRegistry>()) {
  registerNode(manifest("Sequence", NodeKind::Control, 1, kAny, creator<Sequence>(),
                        "ticks children in order, resuming at the RUNNING one"));
  registerNode(manifest("ReactiveSequence", NodeKind::Control, 1, kAny, creator<ReactiveSequence>(),
                        "ticks children in order from the first one at every tick"));
  registerNode(manifest("Fallback", NodeKind::Control, 1, kAny, creator<Fallback>(),
                        "tries children in order until one succeeds, resuming at the RUNNING one"));
  registerNode(manifest("ReactiveFallback", NodeKind::Control, 1, kAny, creator<ReactiveFallback>(),
                        "tries children in order from the first one at every tick"));

  NodeTypeInfo& parallel = registerNode(
      manifest("Parallel", NodeKind::Control, 1, kAny, creator<Parallel>(),
               "ticks all unfinished children; success/failure when a threshold is reached",
               {inputPort<int>("success_threshold", "successes needed; t < 0 means n + 1 + t")
                    .withDefault(-1),
                inputPort<int>("failure_threshold", "failures that fail it; t < 0 means n + 1 + t")
                    .withDefault(1)}));
  parallel.check = [](const LiteralView& literals, std::size_t children, Outcomes&) {
    for (const char* port : {"success_threshold", "failure_threshold"}) {
      const int* value = literals.get<int>(port);
      if (value != nullptr && Parallel::resolveThreshold(*value, children) == 0) {
        throw PortValueError(port, std::string(port) + " " + std::to_string(*value) +
                                       " is outside [1, " + std::to_string(children) + "] for " +
                                       std::to_string(children) + " children");
      }
    }
  };

  registerNode(manifest("Inverter", NodeKind::Decorator, 1, 1, creator<Inverter>(),
                        "swaps SUCCESS and FAILURE"));
  registerNode(manifest("ForceSuccess", NodeKind::Decorator, 1, 1, creator<ForceSuccess>(),
                        "a finished child gives SUCCESS"));
  registerNode(manifest("ForceFailure", NodeKind::Decorator, 1, 1, creator<ForceFailure>(),
                        "a finished child gives FAILURE"));
  NodeTypeInfo& timeout =
      registerNode(manifest("Timeout", NodeKind::Decorator, 1, 1, creator<Timeout>(),
                            "halts the child and fails when a run lasts `seconds`",
                            {inputPort<double>("seconds", "mission time allowed per run [s]")}));
  timeout.check = [](const LiteralView& literals, std::size_t, Outcomes&) {
    const double* seconds = literals.get<double>("seconds");
    if (seconds != nullptr && !(*seconds > 0.0)) {
      throw PortValueError("seconds", "seconds must be > 0");
    }
  };
  NodeTypeInfo& delay =
      registerNode(manifest("Delay", NodeKind::Decorator, 1, 1, creator<Delay>(),
                            "waits `seconds` before ticking the child",
                            {inputPort<double>("seconds", "mission time to wait [s]")}));
  delay.check = [](const LiteralView& literals, std::size_t, Outcomes&) {
    const double* seconds = literals.get<double>("seconds");
    if (seconds != nullptr && !(*seconds >= 0.0)) {
      throw PortValueError("seconds", "seconds must be >= 0");
    }
  };
  NodeTypeInfo& repeat =
      registerNode(manifest("Repeat", NodeKind::Decorator, 1, 1, creator<Repeat>(),
                            "runs the child to success num_cycles times, one run per tick at most",
                            {inputPort<int>("num_cycles", "successful runs required")}));
  repeat.check = [](const LiteralView& literals, std::size_t, Outcomes&) {
    requireAtLeast(literals, "num_cycles", 1);
  };
  NodeTypeInfo& retry = registerNode(
      manifest("RetryUntilSuccessful", NodeKind::Decorator, 1, 1, creator<RetryUntilSuccessful>(),
               "retries a failing child, one attempt per tick, up to num_attempts",
               {inputPort<int>("num_attempts", "attempts before giving up")}));
  retry.check = [](const LiteralView& literals, std::size_t, Outcomes&) {
    requireAtLeast(literals, "num_attempts", 1);
  };
  registerNode(manifest("RepeatUntilFailure", NodeKind::Decorator, 1, 1,
                        creator<RepeatUntilFailure>(),
                        "re-runs the child while it succeeds; SUCCESS when it fails"));
  registerNode(manifest("SubTree", NodeKind::SubTree, 0, 0, creator<SubTreeNode>(),
                        "runs the tree named by `tree` with its ports remapped"));
}

NodeTypeInfo& NodeFactory::registerNode(NodeTypeInfo info) {
  if (info.type.empty() || nodes_.count(info.type) != 0) {
    throw std::logic_error("bt node type '" + info.type + "' is empty or registered twice");
  }
  if (!info.create) {
    throw std::logic_error("bt node type '" + info.type + "' has no creator");
  }
  for (const PortDeclaration& port : info.ports) {
    if (types_->find(port.type) == nullptr) {
      throw std::logic_error("bt node type '" + info.type + "': port '" + port.name +
                             "' uses an unregistered value type (" + port.type.name() + ")");
    }
  }
  auto stored = std::make_shared<NodeTypeInfo>(std::move(info));
  NodeTypeInfo& ref = *stored;
  nodes_.emplace(ref.type, std::move(stored));
  return ref;
}

NodeTypeInfo& NodeFactory::registerAction(const std::string& type, std::string description,
                                          std::vector<PortDeclaration> ports, NodeCreator create) {
  return registerNode(manifest(type, NodeKind::Action, 0, 0, std::move(create),
                               std::move(description), std::move(ports)));
}

NodeTypeInfo& NodeFactory::registerCondition(const std::string& type, std::string description,
                                             std::vector<PortDeclaration> ports,
                                             NodeCreator create) {
  return registerNode(manifest(type, NodeKind::Condition, 0, 0, std::move(create),
                               std::move(description), std::move(ports)));
}

std::shared_ptr<const NodeTypeInfo> NodeFactory::find(const std::string& type) const {
  const auto it = nodes_.find(type);
  return it == nodes_.end() ? nullptr : it->second;
}

std::vector<std::string> NodeFactory::typeNames() const {
  std::vector<std::string> names;
  for (const auto& entry : nodes_) {
    names.push_back(entry.first);
  }
  return names;
}

NodeFactory NodeFactory::withLeavesCreatedBy(const NodeCreator& create) const {
  NodeFactory copy(*this);
  for (auto& entry : copy.nodes_) {
    const NodeKind kind = entry.second->kind;
    if (kind == NodeKind::Action || kind == NodeKind::Condition) {
      auto replaced = std::make_shared<NodeTypeInfo>(*entry.second);
      replaced->create = create;
      entry.second = std::move(replaced);
    }
  }
  return copy;
}

}  // namespace uvms::bt
