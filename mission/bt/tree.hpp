#pragma once

// A built, runnable behaviour tree.
//
//   uvms::ManualClock clock;
//   uvms::bt::NodeFactory factory;            // + the mission's node types
//   auto tree = uvms::bt::loadTree("mission.yaml", factory, clock);
//   tree->blackboard().set("setpoints", stack);   // mission inputs
//   tree->addObserver(trace);
//   while (tree->tick() == uvms::bt::Status::Running) { ... clock.advance(0.1); }
//
// tick() is noexcept and, after the first tick, allocates nothing: nodes,
// blackboard entries and event buffers are created when the tree is built.

#include <cstdint>
#include <deque>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "libuvms/common/clock.hpp"
#include "mission/bt/bindings.hpp"
#include "mission/bt/blackboard.hpp"
#include "mission/bt/document.hpp"
#include "mission/bt/factory.hpp"
#include "mission/bt/node.hpp"
#include "mission/bt/observer.hpp"
#include "mission/bt/tree_context.hpp"

namespace uvms::bt {

/// Trees that did not pass validation: every diagnostic, one per line.
class TreeError : public BtError {
 public:
  explicit TreeError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const noexcept { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

/// The nodes, blackboards and event machinery of one tree instance.
class Tree {
 public:
  ~Tree();
  Tree(const Tree&) = delete;
  Tree& operator=(const Tree&) = delete;

  /// One tick of the root at the clock's current time; the root's result.
  /// After SUCCESS or FAILURE the next tick starts a new run.
  Status tick() noexcept;
  /// Halts every RUNNING node (deepest first), e.g. when the mission stops.
  void halt() noexcept;

  Status status() const noexcept { return root_->status(); }
  Node& root() noexcept { return *root_; }
  const Node& root() const noexcept { return *root_; }
  /// All nodes in pre-order (node.index() is the position).
  const std::vector<Node*>& nodes() const noexcept { return order_; }
  /// The node with this path, or nullptr.
  Node* find(std::string_view path) const noexcept;
  /// The main tree's variables (its ports are the mission inputs/outputs).
  Blackboard& blackboard() noexcept { return *scopes_.front(); }
  const std::string& id() const noexcept { return id_; }
  /// TreeDocument::hash() of the files the tree was built from.
  std::uint64_t documentHash() const noexcept { return document_hash_; }
  /// Ticks so far (the number of the last tick).
  std::uint64_t tickCount() const noexcept { return context_->tick; }
  /// Mission time of the last tick [s].
  double time() const noexcept { return context_->time; }

  /// Observers get every event; they must outlive the tree or be removed.
  void addObserver(Observer& observer);
  void removeObserver(Observer& observer);

  /// Measures every node's tick duration with `timing_clock` (a steady clock
  /// on the vehicle, a scripted one in tests) and reports ticks longer than
  /// the node's `budget` (YAML) or `default_budget` [s].
  void enableTiming(const Clock& timing_clock,
                    double default_budget = std::numeric_limits<double>::infinity());
  void disableTiming() noexcept;

  /// Runtime errors reported so far.
  std::uint64_t runtimeErrors() const noexcept { return runtime_errors_; }
  /// Events lost because a tick produced more than the buffers hold.
  std::uint64_t droppedEvents() const noexcept { return context_->dropped; }

 private:
  friend class TreeBuilder;
  Tree(const Clock& clock, std::shared_ptr<const TypeRegistry> types);
  void dispatch(bool stop) noexcept;

  std::string id_;
  std::uint64_t document_hash_ = 0;
  std::unique_ptr<TreeContext> context_;
  std::vector<std::shared_ptr<const NodeTypeInfo>> infos_;
  std::vector<std::unique_ptr<std::any>> literals_;
  std::deque<BlackboardEntry> entries_;
  std::vector<std::unique_ptr<Blackboard>> scopes_;
  std::vector<std::unique_ptr<Node>> owned_;
  std::vector<Node*> order_;
  Node* root_ = nullptr;
  std::vector<Observer*> observers_;
  std::uint64_t runtime_errors_ = 0;
};

/// Builds tree `tree_id` (empty: document.defaultTree()) after checkTree();
/// throws TreeError with every problem when there is any error (warnings do
/// not stop it), including nodes whose constructor refused their ports (a
/// name the robot lacks) or found nothing bound. `clock` gives the mission
/// time and must outlive the tree, and so must the objects in `bindings`.
std::unique_ptr<Tree> buildTree(const TreeDocument& document, const NodeFactory& factory,
                                const Clock& clock, const Bindings& bindings,
                                const std::string& tree_id = "");
/// A tree whose nodes need no bound objects.
std::unique_ptr<Tree> buildTree(const TreeDocument& document, const NodeFactory& factory,
                                const Clock& clock, const std::string& tree_id = "");

/// loadDocument(path) + buildTree.
std::unique_ptr<Tree> loadTree(const std::string& path, const NodeFactory& factory,
                               const Clock& clock, const Bindings& bindings,
                               const std::string& tree_id = "");
std::unique_ptr<Tree> loadTree(const std::string& path, const NodeFactory& factory,
                               const Clock& clock, const std::string& tree_id = "");

}  // namespace uvms::bt
