#pragma once

// The registry of node types: what the YAML loader may instantiate.
//
// A node type is registered with its kind, its ports (name, type, direction,
// default), how many children it takes and a creator. The loader validates a
// tree file against these declarations before building anything. The
// built-in composites and decorators are registered by the constructor; a
// mission adds its actions and conditions:
//
//   factory.registerAction("GoToPose",
//       {inputPort<Eigen::Isometry3d>("target", "pose to reach in NED"),
//        inputPort<double>("tolerance").withDefault(0.05)},
//       [&robot](const NodeConfig& c) { return std::make_unique<GoToPose>(c, robot); });

#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "mission/bt/node.hpp"
#include "mission/bt/port.hpp"
#include "mission/bt/types.hpp"

namespace uvms::bt {

/// Which results a node can produce, used by the static analysis.
struct Outcomes {
  bool success = true;
  bool failure = true;
  bool running = true;
  /// It may stay RUNNING forever (an action waiting on the world, say): the
  /// analysis warns when no Timeout is above it.
  bool may_run_forever = false;
};

/// Read access to the literal values of a node's ports during validation.
class LiteralView {
 public:
  explicit LiteralView(std::map<std::string, const std::any*> literals)
      : literals_(std::move(literals)) {}
  /// The literal (or default) bound to `port`, or nullptr when it is bound to
  /// a variable or absent.
  template <typename T>
  const T* get(const std::string& port) const {
    const auto it = literals_.find(port);
    return it == literals_.end() || it->second == nullptr ? nullptr : std::any_cast<T>(it->second);
  }

 private:
  std::map<std::string, const std::any*> literals_;
};

using NodeCreator = std::function<std::unique_ptr<Node>(const NodeConfig&)>;

/// Everything the loader and the analysis know about a node type.
struct NodeTypeInfo {
  std::string type;
  NodeKind kind = NodeKind::Action;
  std::vector<PortDeclaration> ports;
  std::size_t min_children = 0;
  /// SIZE_MAX: any number.
  std::size_t max_children = 0;
  NodeCreator create;
  /// Optional: validates literal port values (throw PortValueError) given the
  /// number of children, and may narrow `outcomes` (leaves start from
  /// "anything" for actions, SUCCESS/FAILURE for conditions).
  std::function<void(const LiteralView&, std::size_t children, Outcomes& outcomes)> check;
  std::string description;

  const PortDeclaration* port(const std::string& name) const;
};

/// Node types by name, plus the value types their ports use.
class NodeFactory {
 public:
  /// Registers the built-in composites and decorators (docs/behavior-trees.md).
  NodeFactory();

  TypeRegistry& types() { return *types_; }
  const TypeRegistry& types() const { return *types_; }
  std::shared_ptr<const TypeRegistry> sharedTypes() const { return types_; }

  /// Registers any node type; throws std::logic_error on a duplicate name or
  /// a port whose type is not registered. Returns the stored entry, which may
  /// still be adjusted before trees are built.
  NodeTypeInfo& registerNode(NodeTypeInfo info);
  /// A stateful action (ActionNode) with `ports`; by default it may run forever.
  NodeTypeInfo& registerAction(const std::string& type, std::vector<PortDeclaration> ports,
                               NodeCreator create);
  /// A condition (ConditionNode) with `ports`.
  NodeTypeInfo& registerCondition(const std::string& type, std::vector<PortDeclaration> ports,
                                  NodeCreator create);
  /// Shorthands for node classes constructible from a NodeConfig alone.
  template <typename T>
  NodeTypeInfo& registerAction(const std::string& type, std::vector<PortDeclaration> ports) {
    return registerAction(type, std::move(ports),
                          [](const NodeConfig& c) { return std::make_unique<T>(c); });
  }
  template <typename T>
  NodeTypeInfo& registerCondition(const std::string& type, std::vector<PortDeclaration> ports) {
    return registerCondition(type, std::move(ports),
                             [](const NodeConfig& c) { return std::make_unique<T>(c); });
  }

  /// The type called `type`, or nullptr.
  std::shared_ptr<const NodeTypeInfo> find(const std::string& type) const;
  /// Registered type names, sorted.
  std::vector<std::string> typeNames() const;

  /// A copy of this factory in which every action and condition is created by
  /// `create` instead (same ports, same analysis): used to stub the leaves
  /// for replay.
  NodeFactory withLeavesCreatedBy(const NodeCreator& create) const;

 private:
  std::shared_ptr<TypeRegistry> types_;
  std::map<std::string, std::shared_ptr<NodeTypeInfo>> nodes_;
};

/// Registers ScriptedAction and ScriptedCondition (see scripted_leaves.hpp).
void registerScriptedLeaves(NodeFactory& factory);

}  // namespace uvms::bt
