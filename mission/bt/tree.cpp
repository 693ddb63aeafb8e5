#include "mission/bt/tree.hpp"

#include <algorithm>

#include "mission/bt/check.hpp"
#include "mission/bt/expansion.hpp"

namespace uvms::bt {
namespace {

std::string joinDiagnostics(const std::vector<Diagnostic>& diagnostics) {
  std::string text;
  for (const Diagnostic& d : diagnostics) {
    text += (text.empty() ? "" : "\n") + d.str();
  }
  return text;
}

}  // namespace

/// Turns a checked Expansion into a Tree (friend of Tree and Node).
class TreeBuilder {
 public:
  static std::unique_ptr<Tree> build(Expansion& expansion, const NodeFactory& factory,
                                     const Clock& clock, const Bindings& bindings,
                                     std::uint64_t hash) {
    std::unique_ptr<Tree> tree(new Tree(clock, factory.sharedTypes()));
    tree->id_ = expansion.tree_id;
    tree->document_hash_ = hash;
    tree->literals_ = std::move(expansion.literals);
    for (const Variable& var : expansion.variables) {
      BlackboardEntry entry;
      entry.name = var.name;
      entry.type = var.type;
      entry.value = var.initial != nullptr ? *var.initial : var.type->make();
      entry.set = var.initial != nullptr;
      tree->entries_.push_back(std::move(entry));
    }
    for (const Scope& scope : expansion.scopes) {
      auto blackboard = std::make_unique<Blackboard>(scope.path);
      for (const auto& [name, index] : scope.variables) {
        blackboard->bind(name, tree->entries_[static_cast<std::size_t>(index)]);
      }
      tree->scopes_.push_back(std::move(blackboard));
    }
    DiagnosticSink sink;
    tree->root_ = create(*tree, *expansion.root, nullptr, bindings, sink);
    if (sink.errors() > 0) {
      throw TreeError(sink.sorted());
    }
    tree->context_->reserve(tree->order_.size());
    return tree;
  }

 private:
  // A node whose constructor refuses (a name the robot lacks, nothing bound)
  // becomes a diagnostic at its port or its node; its subtree is skipped and
  // the rest still built, so one load reports every such problem.
  static Node* create(Tree& tree, const ExpandedNode& x, Node* parent, const Bindings& bindings,
                      DiagnosticSink& sink) {
    NodeConfig config;
    config.type = x.info->type;
    config.name = x.name;
    config.path = x.path;
    config.kind = x.info->kind;
    config.budget = x.def->budget;
    config.context = tree.context_.get();
    config.bindings = &bindings;
    for (const ExpandedPort& port : x.ports) {
      PortBinding binding;
      binding.declaration = port.declaration;
      binding.type = port.type;
      binding.literal = port.literal;
      if (port.variable >= 0) {
        binding.entry = &tree.entries_[static_cast<std::size_t>(port.variable)];
      }
      config.ports.push_back(binding);
    }
    std::unique_ptr<Node> node;
    try {
      node = x.info->create(config);
    } catch (const PortValueError& e) {
      const auto port = std::find_if(x.ports.begin(), x.ports.end(),
                                     [&](const ExpandedPort& p) { return p.name == e.port; });
      sink.error(port != x.ports.end() ? port->where : x.def->where,
                 x.path + " (" + x.info->type + "): port '" + e.port + "': " + e.what());
      return nullptr;
    } catch (const std::exception& e) {
      sink.error(x.def->where, x.path + " (" + x.info->type + "): " + e.what());
      return nullptr;
    }
    if (!node) {
      throw BtError("node type '" + x.info->type + "' created no node for " + x.path);
    }
    Node* raw = node.get();
    raw->parent_ = parent;
    raw->index_ = tree.order_.size();
    tree.order_.push_back(raw);
    tree.owned_.push_back(std::move(node));
    tree.infos_.push_back(x.info);
    for (const ExpandedNode& child : x.children) {
      raw->children_.push_back(create(tree, child, raw, bindings, sink));
    }
    if (sink.errors() > 0) {
      return raw;
    }
    raw->onBuilt();
    return raw;
  }
};

TreeError::TreeError(std::vector<Diagnostic> diagnostics)
    : BtError(joinDiagnostics(diagnostics)), diagnostics_(std::move(diagnostics)) {}

Tree::Tree(const Clock& clock, std::shared_ptr<const TypeRegistry> types)
    : context_(std::make_unique<TreeContext>(clock, std::move(types))) {}

Tree::~Tree() = default;

Status Tree::tick() noexcept {
  context_->clear();
  ++context_->tick;
  context_->time = context_->clock->now();
  const Status result = root_->tick();
  dispatch(false);
  return result;
}

void Tree::halt() noexcept {
  context_->clear();
  root_->halt();
  dispatch(true);
}

void Tree::dispatch(bool stop) noexcept {
  TickInfo info;
  info.tick = context_->tick;
  info.time = context_->time;
  info.root = root_->status();
  info.stop = stop;
  for (const TreeContext::Record& record : context_->records) {
    runtime_errors_ += record.kind == TreeContext::Record::Kind::Error ? 1 : 0;
  }
  for (Observer* observer : observers_) {
    observer->tickStarted(info);
    for (const TreeContext::Record& record : context_->records) {
      switch (record.kind) {
        case TreeContext::Record::Kind::Change: {
          StatusChange event;
          event.tick = info.tick;
          event.time = info.time;
          event.node = record.node;
          event.previous = record.previous;
          event.current = record.current;
          event.halted = record.halted;
          observer->statusChanged(event);
          break;
        }
        case TreeContext::Record::Kind::Error: {
          RuntimeErrorEvent event;
          event.tick = info.tick;
          event.time = info.time;
          event.node = record.node;
          event.message =
              std::string_view(context_->text.data() + record.text_begin, record.text_size);
          observer->runtimeError(event);
          break;
        }
        case TreeContext::Record::Kind::Overrun: {
          BudgetOverrun event;
          event.tick = info.tick;
          event.time = info.time;
          event.node = record.node;
          event.duration = record.duration;
          event.budget = record.budget;
          observer->budgetOverrun(event);
          break;
        }
      }
    }
    observer->tickFinished(*this, info);
  }
}

Node* Tree::find(std::string_view path) const noexcept {
  for (Node* node : order_) {
    if (node->path() == path) {
      return node;
    }
  }
  return nullptr;
}

void Tree::addObserver(Observer& observer) {
  observers_.push_back(&observer);
}

void Tree::removeObserver(Observer& observer) {
  observers_.erase(std::remove(observers_.begin(), observers_.end(), &observer), observers_.end());
}

void Tree::enableTiming(const Clock& timing_clock, double default_budget) {
  if (!(default_budget > 0.0)) {
    throw BtError("tick budget must be > 0 (infinity for none)");
  }
  context_->timing_clock = &timing_clock;
  context_->default_budget = default_budget;
}

void Tree::disableTiming() noexcept {
  context_->timing_clock = nullptr;
}

std::unique_ptr<Tree> buildTree(const TreeDocument& document, const NodeFactory& factory,
                                const Clock& clock, const std::string& tree_id) {
  return buildTree(document, factory, clock, Bindings(), tree_id);
}

std::unique_ptr<Tree> buildTree(const TreeDocument& document, const NodeFactory& factory,
                                const Clock& clock, const Bindings& bindings,
                                const std::string& tree_id) {
  const std::string id = tree_id.empty() ? document.defaultTree() : tree_id;
  if (id.empty()) {
    std::string ids;
    for (const TreeDef& tree : document.trees) {
      ids += (ids.empty() ? "" : ", ") + tree.id;
    }
    throw BtError("several trees (" + ids + ") and no main_tree: name the tree to run");
  }
  DiagnosticSink sink;
  for (const Diagnostic& d : document.diagnostics) {
    sink.add(d);
  }
  Expansion expansion = expand(document, factory, id, sink);
  analyze(expansion, sink);
  if (sink.errors() > 0 || !expansion.root) {
    throw TreeError(sink.sorted());
  }
  return TreeBuilder::build(expansion, factory, clock, bindings, document.hash());
}

std::unique_ptr<Tree> loadTree(const std::string& path, const NodeFactory& factory,
                               const Clock& clock, const std::string& tree_id) {
  return buildTree(loadDocument(path), factory, clock, tree_id);
}

std::unique_ptr<Tree> loadTree(const std::string& path, const NodeFactory& factory,
                               const Clock& clock, const Bindings& bindings,
                               const std::string& tree_id) {
  return buildTree(loadDocument(path), factory, clock, bindings, tree_id);
}

}  // namespace uvms::bt
