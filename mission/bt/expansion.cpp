#include "mission/bt/expansion.hpp"

#include <algorithm>
#include <tuple>

namespace uvms::bt {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& name : names) {
    out += (out.empty() ? "" : ", ") + name;
  }
  return out.empty() ? "none" : out;
}

std::string childCountText(std::size_t min, std::size_t max) {
  if (min == max) {
    return std::to_string(min);
  }
  if (max == SIZE_MAX) {
    return "at least " + std::to_string(min);
  }
  return std::to_string(min) + " to " + std::to_string(max);
}

// Node names in the path: the given name, else the type (a SubTree: the tree
// id); siblings that would collide get their child index appended.
std::string baseName(const NodeDef& def) {
  if (!def.name.empty()) {
    return def.name;
  }
  return def.type == "SubTree" && !def.subtree.empty() ? def.subtree : def.type;
}

std::vector<std::string> childNames(const std::vector<NodeDef>& children) {
  std::vector<std::string> names;
  for (const NodeDef& child : children) {
    names.push_back(baseName(child));
  }
  std::vector<std::string> unique = names;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (std::count(names.begin(), names.end(), names[i]) > 1) {
      unique[i] = names[i] + "[" + std::to_string(i) + "]";
    }
  }
  return unique;
}

std::string rootName(const NodeDef& root) {
  return baseName(root);
}

class Expander {
 public:
  Expander(const TreeDocument& document, const NodeFactory& factory, DiagnosticSink& sink,
           Expansion& out)
      : doc_(document), factory_(factory), sink_(sink), out_(out) {}

  void run(const std::string& tree_id) {
    const TreeDef* tree = doc_.find(tree_id);
    out_.tree_id = tree_id;
    if (tree == nullptr) {
      sink_.error({doc_.files.empty() ? std::string("?") : doc_.files.front().path, 0, 0},
                  "no tree '" + tree_id + "' in the loaded files");
      return;
    }
    const int scope = newScope(tree_id, tree_id);
    // The main tree's ports are the mission's interface: its inputs count as
    // written before the first tick (the application sets them, or their
    // default does).
    for (const TreePortDef& port : tree->ports) {
      const TypeInfo* type = portType(port);
      const int var = newVariable(scope, port.name, type, port.where);
      if (port.direction != "output") {
        out_.variables[static_cast<std::size_t>(var)].initially_set = true;
      }
      if (port.default_value && type != nullptr) {
        out_.variables[static_cast<std::size_t>(var)].initial = parse(*type, *port.default_value);
      }
    }
    if (!tree->root) {
      return;
    }
    std::vector<std::string> stack{tree_id};
    out_.root = expandNode(*tree->root, scope, tree_id + "/" + rootName(*tree->root), stack, false);
  }

 private:
  int newScope(const std::string& tree_id, const std::string& path) {
    out_.scopes.push_back(Scope{tree_id, path, {}});
    return static_cast<int>(out_.scopes.size()) - 1;
  }

  int newVariable(int scope, const std::string& name, const TypeInfo* type,
                  const SourceLocation& where) {
    Variable var;
    var.name = name;
    var.scope = out_.scopes[static_cast<std::size_t>(scope)].path;
    var.type = type;
    var.typed_at = where;
    out_.variables.push_back(var);
    const int index = static_cast<int>(out_.variables.size()) - 1;
    out_.scopes[static_cast<std::size_t>(scope)].variables[name] = index;
    return index;
  }

  // The variable `name` of `scope` used with `type` at `where`: created on
  // first use; a use with another type is an error.
  int use(int scope, const std::string& name, const TypeInfo* type, const SourceLocation& where) {
    auto& vars = out_.scopes[static_cast<std::size_t>(scope)].variables;
    const auto it = vars.find(name);
    if (it == vars.end()) {
      return newVariable(scope, name, type, where);
    }
    Variable& var = out_.variables[static_cast<std::size_t>(it->second)];
    if (var.type == nullptr) {
      var.type = type;
      var.typed_at = where;
    } else if (type != nullptr && var.type != type) {
      sink_.error(where, "variable {" + name + "} is used as '" + type->name + "' here but is '" +
                             var.type->name + "' (" + var.typed_at.str() + ")");
    }
    return it->second;
  }

  const std::any* parse(const TypeInfo& type, const ConfigNode& literal) {
    try {
      out_.literals.push_back(std::make_unique<std::any>(type.parse(literal)));
      return out_.literals.back().get();
    } catch (const ConfigError& e) {
      const Diagnostic d = toDiagnostic(e, literal.sourceName());
      sink_.error(d.where, "not a valid '" + type.name + "' literal: " + d.message);
      return nullptr;
    }
  }

  const TypeInfo* portType(const TreePortDef& port) {
    const TypeInfo* type = factory_.types().find(port.type);
    if (type == nullptr) {
      sink_.error(port.type_where, "unknown value type '" + port.type +
                                       "' (known: " + joined(factory_.types().names()) + ")");
    }
    return type;
  }

  ExpandedNode expandNode(const NodeDef& def, int scope, const std::string& path,
                          std::vector<std::string>& stack, bool under_timeout) {
    ExpandedNode node;
    node.def = &def;
    node.path = path;
    node.name = path.substr(path.rfind('/') + 1);
    node.scope = scope;
    node.under_timeout = under_timeout;
    node.info = factory_.find(def.type);
    if (!node.info) {
      sink_.error(def.where, "unknown node type '" + def.type +
                                 "' (known: " + joined(factory_.typeNames()) + ")");
    } else {
      const NodeTypeInfo& info = *node.info;
      const std::size_t n = def.children.size();
      if (n < info.min_children || n > info.max_children) {
        sink_.error(def.where, def.type + " takes " +
                                   childCountText(info.min_children, info.max_children) + " child" +
                                   (info.max_children == 1 ? "" : "ren") + ", got " +
                                   std::to_string(n));
      }
      if (info.kind != NodeKind::SubTree && !def.subtree.empty()) {
        sink_.error(def.subtree_where, "only a SubTree takes 'tree'");
      }
      if (info.kind == NodeKind::SubTree) {
        expandSubTree(node, def, scope, stack);
      } else {
        bindPorts(node, info, def, scope);
      }
    }

    const bool timeout_here = under_timeout || def.type == "Timeout";
    const auto names = childNames(def.children);
    for (std::size_t i = 0; i < def.children.size(); ++i) {
      node.children.push_back(
          expandNode(def.children[i], scope, path + "/" + names[i], stack, timeout_here));
    }
    return node;
  }

  void bindPorts(ExpandedNode& node, const NodeTypeInfo& info, const NodeDef& def, int scope) {
    std::vector<std::string> declared;
    for (const auto& port : info.ports) {
      declared.push_back(port.name);
    }
    for (const PortValueDef& value : def.ports) {
      if (info.port(value.name) == nullptr) {
        sink_.error(value.where, "unknown port '" + value.name + "' of " + info.type +
                                     " (ports: " + joined(declared) + ")");
      }
    }
    std::map<std::string, const std::any*> literals;
    std::map<std::string, SourceLocation> literal_where;
    for (const PortDeclaration& declaration : info.ports) {
      const TypeInfo* type = factory_.types().find(declaration.type);
      ExpandedPort port;
      port.name = declaration.name;
      port.declaration = &declaration;
      port.type = type;
      port.direction = declaration.direction;
      port.where = def.where;
      const auto given = std::find_if(def.ports.begin(), def.ports.end(),
                                      [&](const PortValueDef& v) { return v.name == port.name; });
      if (given == def.ports.end()) {
        if (declaration.default_value.has_value()) {
          port.literal = &declaration.default_value;
          literals[port.name] = port.literal;
        } else if (declaration.direction != PortDirection::Output) {
          sink_.error(def.where, info.type + ": missing required port '" + port.name + "'");
        }
      } else {
        port.where = given->where;
        if (!given->variable.empty() && declaration.literal_only) {
          sink_.error(given->where, info.type + ": port '" + port.name +
                                        "' takes a literal (it is resolved when the tree is "
                                        "built), not a {variable}");
        } else if (!given->variable.empty()) {
          port.variable = use(scope, given->variable, type, given->where);
          port.variable_name = given->variable;
          literals[port.name] = nullptr;
        } else if (declaration.direction != PortDirection::Input) {
          sink_.error(given->where, std::string(toString(declaration.direction)) + " port '" +
                                        port.name + "' must be bound to a {variable}");
        } else if (type != nullptr) {
          port.literal = parse(*type, *given->literal);
          literals[port.name] = port.literal;
          literal_where[port.name] = given->where;
        }
      }
      node.ports.push_back(port);
    }

    Outcomes outcomes;
    if (info.kind == NodeKind::Action) {
      outcomes.may_run_forever = true;
    } else if (info.kind == NodeKind::Condition) {
      outcomes.running = false;
    }
    if (info.check) {
      try {
        info.check(LiteralView(literals), def.children.size(), outcomes);
      } catch (const PortValueError& e) {
        const auto where = literal_where.find(e.port);
        sink_.error(where != literal_where.end() ? where->second : def.where,
                    info.type + ": port '" + e.port + "': " + e.what());
      }
    }
    node.outcomes = outcomes;
  }

  void expandSubTree(ExpandedNode& node, const NodeDef& def, int scope,
                     std::vector<std::string>& stack) {
    if (def.subtree.empty()) {
      sink_.error(def.where, "SubTree needs 'tree: <tree id>'");
      return;
    }
    const TreeDef* tree = doc_.find(def.subtree);
    if (tree == nullptr) {
      std::vector<std::string> ids;
      for (const TreeDef& t : doc_.trees) {
        ids.push_back(t.id);
      }
      sink_.error(def.subtree_where,
                  "unknown tree '" + def.subtree + "' (trees: " + joined(ids) + ")");
      return;
    }
    if (std::find(stack.begin(), stack.end(), def.subtree) != stack.end()) {
      std::string cycle;
      const auto first = std::find(stack.begin(), stack.end(), def.subtree);
      for (auto it = first; it != stack.end(); ++it) {
        cycle += *it + " -> ";
      }
      sink_.error(def.subtree_where, "recursive SubTree: " + cycle + def.subtree);
      return;
    }
    std::vector<std::string> declared;
    for (const auto& port : tree->ports) {
      declared.push_back(port.name);
    }
    for (const PortValueDef& value : def.ports) {
      if (std::none_of(tree->ports.begin(), tree->ports.end(),
                       [&](const TreePortDef& p) { return p.name == value.name; })) {
        sink_.error(value.where, "unknown port '" + value.name + "' of tree '" + tree->id +
                                     "' (ports: " + joined(declared) + ")");
      }
    }

    const int child_scope = newScope(tree->id, node.path);
    for (const TreePortDef& port : tree->ports) {
      const TypeInfo* type = portType(port);
      const auto given = std::find_if(def.ports.begin(), def.ports.end(),
                                      [&](const PortValueDef& v) { return v.name == port.name; });
      auto& child_vars = out_.scopes[static_cast<std::size_t>(child_scope)].variables;
      if (given != def.ports.end() && !given->variable.empty()) {
        // Remapping: the subtree's port *is* the caller's variable. After a
        // type conflict (reported by use()) the subtree gets its own variable
        // of the declared type, so its body is not checked against the wrong one.
        const int var = use(scope, given->variable, type, given->where);
        const TypeInfo* var_type = out_.variables[static_cast<std::size_t>(var)].type;
        if (type == nullptr || var_type == nullptr || var_type == type) {
          child_vars[port.name] = var;
        } else {
          const int own = newVariable(child_scope, port.name, type, port.where);
          out_.variables[static_cast<std::size_t>(own)].initially_set = true;
        }
        continue;
      }
      const int var = newVariable(child_scope, port.name, type, port.where);
      Variable& variable = out_.variables[static_cast<std::size_t>(var)];
      if (given != def.ports.end()) {
        if (port.direction != "input") {
          sink_.error(given->where, port.direction + " port '" + port.name + "' of tree '" +
                                        tree->id + "' must be bound to a {variable}");
        } else if (type != nullptr) {
          variable.initial = parse(*type, *given->literal);
          variable.initially_set = variable.initial != nullptr;
        }
      } else if (port.default_value) {
        if (type != nullptr) {
          variable.initial = parse(*type, *port.default_value);
          variable.initially_set = variable.initial != nullptr;
        }
      } else if (port.direction != "output") {
        sink_.error(def.where,
                    "SubTree '" + tree->id + "': missing required port '" + port.name + "'");
      }
    }
    if (!tree->root) {
      return;
    }
    stack.push_back(tree->id);
    node.children.push_back(expandNode(*tree->root, child_scope,
                                       node.path + "/" + rootName(*tree->root), stack,
                                       node.under_timeout));
    stack.pop_back();
  }

  const TreeDocument& doc_;
  const NodeFactory& factory_;
  DiagnosticSink& sink_;
  Expansion& out_;
};

}  // namespace

void DiagnosticSink::error(const SourceLocation& where, const std::string& message) {
  add({Diagnostic::Severity::Error, where, message});
}

void DiagnosticSink::warning(const SourceLocation& where, const std::string& message) {
  add({Diagnostic::Severity::Warning, where, message});
}

void DiagnosticSink::add(const Diagnostic& diagnostic) {
  if (seen_.insert(diagnostic.str()).second) {
    items_.push_back(diagnostic);
  }
}

std::vector<Diagnostic> DiagnosticSink::sorted() const {
  std::vector<Diagnostic> out = items_;
  std::stable_sort(out.begin(), out.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::tie(a.where.file, a.where.line, a.where.column) <
           std::tie(b.where.file, b.where.line, b.where.column);
  });
  return out;
}

std::size_t DiagnosticSink::errors() const {
  return errorCount(items_);
}

Expansion expand(const TreeDocument& document, const NodeFactory& factory,
                 const std::string& tree_id, DiagnosticSink& sink) {
  Expansion expansion;
  Expander(document, factory, sink, expansion).run(tree_id);
  return expansion;
}

}  // namespace uvms::bt
