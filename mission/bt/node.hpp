#pragma once

// The node base class and the two leaf bases mission code derives from.
//
// Writing a robot action (docs/behavior-trees.md, "Custom nodes"):
//
//   class GoToPose final : public uvms::bt::ActionNode {
//    public:
//     GoToPose(const uvms::bt::NodeConfig& config, Robot& robot)
//         : ActionNode(config), robot_(robot) {}
//    protected:
//     Status onStart() override {            // first tick of a run
//       const auto* target = getInput<Eigen::Isometry3d>("target");
//       if (target == nullptr) return Status::Failure;  // error already reported
//       robot_.goTo(*target);
//       return Status::Running;
//     }
//     Status onRunning() override {          // every later tick while RUNNING
//       return robot_.arrived() ? Status::Success : Status::Running;
//     }
//     void onHalted() override { robot_.stop(); }  // halted while RUNNING
//    private:
//     Robot& robot_;
//   };
//
// and registering it with its ports: see NodeFactory::registerAction.
// Conditions derive from ConditionNode and implement check(), which must
// answer SUCCESS or FAILURE in the tick (anything else is a runtime error).
//
// Ticks are noexcept from the tree's point of view: an exception escaping a
// node's hook, an IDLE result or a runtime error reported through a port
// accessor makes that node FAILURE for the tick, and the error goes to the
// observers with the node's path.

#include <any>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "mission/bt/bindings.hpp"
#include "mission/bt/blackboard.hpp"
#include "mission/bt/port.hpp"
#include "mission/bt/status.hpp"
#include "mission/bt/tree_context.hpp"

namespace uvms::bt {

/// What a node type is, which decides how the static checks treat it.
enum class NodeKind { Action, Condition, Control, Decorator, SubTree };

/// "Action", "Condition", "Control", "Decorator" or "SubTree".
const char* toString(NodeKind kind) noexcept;

/// One port of one node instance: a literal value or a blackboard entry.
struct PortBinding {
  const PortDeclaration* declaration = nullptr;
  const TypeInfo* type = nullptr;
  const std::any* literal = nullptr;  // set for literal (and defaulted) inputs
  BlackboardEntry* entry = nullptr;   // set for {variable} bindings
};

/// Everything a node's constructor receives from the tree builder.
struct NodeConfig {
  std::string type;
  std::string name;
  std::string path;
  NodeKind kind = NodeKind::Action;
  std::vector<PortBinding> ports;
  /// Tick-duration budget [s]; <= 0 means the tree's default budget.
  double budget = 0.0;
  TreeContext* context = nullptr;
  /// The objects given to buildTree (valid during construction only).
  const Bindings* bindings = nullptr;

  /// The bound T (see Bindings); throws BtError when there is none.
  template <typename T>
  T& bound() const {
    if (bindings == nullptr) {
      throw BtError("node type '" + type + "' needs objects bound to the tree (bt::Bindings)");
    }
    return bindings->get<T>();
  }
  /// The literal (or default) of input `port`, read while the node is built
  /// (a name to resolve, say); throws PortValueError when the port is bound
  /// to a variable or holds another type. Declare such ports literalOnly().
  template <typename T>
  const T& literal(const std::string& port) const {
    for (const PortBinding& binding : ports) {
      if (binding.declaration->name == port) {
        const T* value = binding.literal != nullptr ? std::any_cast<T>(binding.literal) : nullptr;
        if (value == nullptr) {
          throw PortValueError(port, "needs a literal value when the tree is built");
        }
        return *value;
      }
    }
    throw PortValueError(port, "is not a port of " + type);
  }
};

/// A node of a behaviour tree. Parents call tick() and halt(); derived
/// classes implement onTick() (and onHalt() for cleanup).
class Node {
 public:
  virtual ~Node() = default;
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  /// Runs one tick of this node and returns its result (never IDLE). When the
  /// result is SUCCESS or FAILURE, every child still RUNNING is halted.
  Status tick() noexcept;
  /// If RUNNING: halts the RUNNING children (in child order, each one's own
  /// descendants first), calls onHalt(), and becomes IDLE. Otherwise nothing.
  void halt() noexcept;

  Status status() const noexcept { return status_; }
  /// What the last tick returned (IDLE before the first tick).
  Status lastResult() const noexcept { return last_result_; }
  const std::string& type() const noexcept { return type_; }
  const std::string& name() const noexcept { return name_; }
  /// "Tree/name/.../name", unique in the tree.
  const std::string& path() const noexcept { return path_; }
  NodeKind kind() const noexcept { return kind_; }
  /// Position in the tree's pre-order (the root is 0).
  std::size_t index() const noexcept { return index_; }
  const Node* parent() const noexcept { return parent_; }
  std::size_t childCount() const noexcept { return children_.size(); }
  Node& child(std::size_t i) noexcept { return *children_[i]; }
  const Node& child(std::size_t i) const noexcept { return *children_[i]; }
  const std::vector<PortBinding>& ports() const noexcept { return ports_; }

  /// Number of times tick() ran (a node is ticked at most once per tree tick).
  std::uint64_t tickCount() const noexcept { return ticks_; }
  /// Duration of the last tick and the longest one [s] (0 without timing).
  double lastDuration() const noexcept { return last_duration_; }
  double maxDuration() const noexcept { return max_duration_; }
  /// Number of ticks that exceeded the budget.
  std::uint64_t overruns() const noexcept { return overruns_; }
  /// The budget in force [s] (infinite: none).
  double budget() const noexcept;

 protected:
  explicit Node(const NodeConfig& config);

  /// One tick: return RUNNING, SUCCESS or FAILURE.
  virtual Status onTick() = 0;
  /// Called by halt() after the children were halted, while still RUNNING.
  virtual void onHalt() {}
  /// Called once when the tree is built, after the children are attached:
  /// allocate per-child state here (a tick must not allocate).
  virtual void onBuilt() {}

  /// Mission time of the current tick [s] (the injected clock, read once per tick).
  double now() const noexcept { return context_->time; }
  /// Number of the current tree tick (1 for the first).
  std::uint64_t treeTick() const noexcept { return context_->tick; }

  /// The value of input (or inout) port `port`, or nullptr after reporting a
  /// runtime error (unknown port, unset variable, wrong type). A caller that
  /// gets nullptr should return FAILURE (the node fails this tick anyway).
  template <typename T>
  const T* getInput(std::string_view port);
  /// The blackboard value behind output/inout `port`, to write in place; it
  /// counts as written. nullptr for an unbound output (no error) or after
  /// reporting a runtime error.
  template <typename T>
  T* getOutput(std::string_view port);
  /// Writes output `port`; false when unbound or on a runtime error.
  template <typename T>
  bool setOutput(std::string_view port, const T& value) {
    T* slot = getOutput<T>(port);
    if (slot == nullptr) {
      return false;
    }
    *slot = value;
    return true;
  }
  /// True when `port` is bound to a variable or a literal.
  bool isBound(std::string_view port) const noexcept;

  /// Reports a runtime error for this node (it fails this tick) and returns FAILURE.
  Status fail(std::string_view message) noexcept;
  /// Reports a runtime error without failing the tick (from onHalt, say).
  void reportError(std::string_view message) noexcept;

 private:
  friend class TreeBuilder;

  const PortBinding* findPort(std::string_view port) noexcept;
  void setStatus(Status status, bool halted) noexcept;
  void portError(std::string_view port, const char* what) noexcept;
  void typeError(const PortBinding& binding, const char* requested) noexcept;
  void unsetError(const PortBinding& binding) noexcept;
  template <typename T>
  const char* typeName() const noexcept {
    return context_->types->nameOf<T>();
  }

  std::string type_;
  std::string name_;
  std::string path_;
  NodeKind kind_;
  std::vector<PortBinding> ports_;
  double budget_;
  TreeContext* context_;

  std::vector<Node*> children_;
  Node* parent_ = nullptr;
  std::size_t index_ = 0;
  Status status_ = Status::Idle;
  Status last_result_ = Status::Idle;
  bool error_this_tick_ = false;
  std::uint64_t ticks_ = 0;
  double last_duration_ = 0.0;
  double max_duration_ = 0.0;
  std::uint64_t overruns_ = 0;
};

/// Base of stateful actions that may span ticks.
class ActionNode : public Node {
 protected:
  explicit ActionNode(const NodeConfig& config) : Node(config) {}
  /// First tick of a run (the node was IDLE, or finished its previous run).
  virtual Status onStart() = 0;
  /// Every following tick while the node is RUNNING.
  virtual Status onRunning() = 0;
  /// The node was halted while RUNNING (stop what onStart started).
  virtual void onHalted() {}

 private:
  Status onTick() final { return status() == Status::Running ? onRunning() : onStart(); }
  void onHalt() final { onHalted(); }
};

/// Base of conditions: check() answers SUCCESS or FAILURE within the tick.
class ConditionNode : public Node {
 protected:
  explicit ConditionNode(const NodeConfig& config) : Node(config) {}
  virtual Status check() = 0;

 private:
  Status onTick() final;
};

template <typename T>
const T* Node::getInput(std::string_view port) {
  const PortBinding* binding = findPort(port);
  if (binding == nullptr) {
    portError(port, "is not a port of this node type");
    return nullptr;
  }
  const std::any* value = binding->literal;
  if (value == nullptr && binding->entry != nullptr) {
    value = &binding->entry->value;
  }
  if (value == nullptr) {
    portError(port, "is not bound");
    return nullptr;
  }
  const T* typed = std::any_cast<T>(value);
  if (typed == nullptr) {
    typeError(*binding, typeName<T>());
    return nullptr;
  }
  if (binding->entry != nullptr && !binding->entry->set) {
    unsetError(*binding);
    return nullptr;
  }
  return typed;
}

template <typename T>
T* Node::getOutput(std::string_view port) {
  const PortBinding* binding = findPort(port);
  if (binding == nullptr) {
    portError(port, "is not a port of this node type");
    return nullptr;
  }
  if (binding->declaration->direction == PortDirection::Input) {
    portError(port, "is an input port");
    return nullptr;
  }
  if (binding->entry == nullptr) {
    return nullptr;
  }
  T* typed = std::any_cast<T>(&binding->entry->value);
  if (typed == nullptr) {
    typeError(*binding, typeName<T>());
    return nullptr;
  }
  binding->entry->set = true;
  return typed;
}

}  // namespace uvms::bt
