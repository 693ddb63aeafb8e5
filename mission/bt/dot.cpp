#include "mission/bt/dot.hpp"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace uvms::bt {
namespace {

std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
    }
    out += c == '\n' ? ' ' : c;
  }
  return out;
}

std::string literalText(const PortValueDef& port) {
  if (!port.variable.empty()) {
    return "{" + port.variable + "}";
  }
  const YAML::Node& yaml = port.literal->yaml();
  if (yaml.IsScalar()) {
    return yaml.Scalar();
  }
  YAML::Emitter emitter;
  emitter << YAML::Flow << yaml;
  return emitter.c_str();
}

const char* shape(const NodeFactory& factory, const std::string& type) {
  const auto info = factory.find(type);
  if (!info) {
    return "shape=octagon, color=red";
  }
  switch (info->kind) {
    case NodeKind::Action:
      return "shape=box";
    case NodeKind::Condition:
      return "shape=ellipse";
    case NodeKind::Control:
      return "shape=box, style=rounded";
    case NodeKind::Decorator:
      return "shape=hexagon";
    case NodeKind::SubTree:
      return "shape=folder";
  }
  return "shape=box";
}

// Node statements carry the attributes; edge statements only join two
// declared ids (written after the tree's nodes). Attributes on an edge
// statement would label the edge and leave its nodes bare ellipses.
class DotWriter {
 public:
  DotWriter(const NodeFactory& factory, std::ostream& out) : factory_(factory), out_(out) {}

  void tree(const TreeDef& tree) {
    out_ << "  subgraph cluster_" << clusters_++ << " {\n    label=\"" << escaped(tree.id)
         << "\";\n";
    if (tree.root) {
      std::vector<std::pair<std::string, std::string>> edges;
      roots_[tree.id] = node(*tree.root, edges);
      for (const auto& [parent, child] : edges) {
        out_ << "    " << parent << " -> " << child << ";\n";
      }
    }
    out_ << "  }\n";
  }

  void subtreeEdges() {
    for (const auto& [from, id] : calls_) {
      const auto root = roots_.find(id);
      if (root != roots_.end()) {
        out_ << "  " << from << " -> " << root->second << " [style=dashed];\n";
      }
    }
  }

 private:
  // Declares `def` and its descendants (pre-order) and appends the
  // parent -> child edges to `edges`, each parent's in child order.
  std::string node(const NodeDef& def, std::vector<std::pair<std::string, std::string>>& edges) {
    const std::string id = "n" + std::to_string(count_++);
    std::string label = escaped(def.type);
    if (!def.name.empty()) {
      label = escaped(def.name) + "\\n" + label;
    }
    if (!def.subtree.empty()) {
      label += " " + escaped(def.subtree);
      calls_.emplace_back(id, def.subtree);
    }
    for (const PortValueDef& port : def.ports) {
      label += "\\n" + escaped(port.name + ": " + literalText(port));
    }
    out_ << "    " << id << " [label=\"" << label << "\", " << shape(factory_, def.type) << "];\n";
    for (const NodeDef& child : def.children) {
      const std::string child_id = node(child, edges);
      edges.emplace_back(id, child_id);
    }
    return id;
  }

  const NodeFactory& factory_;
  std::ostream& out_;
  int count_ = 0;
  int clusters_ = 0;
  std::map<std::string, std::string> roots_;
  std::vector<std::pair<std::string, std::string>> calls_;
};

}  // namespace

void writeDot(const TreeDocument& document, const NodeFactory& factory, std::ostream& out) {
  // ordering=out: children are drawn left to right in tick order.
  out << "digraph behavior_trees {\n  ordering=out;\n  node [fontname=\"Helvetica\"];\n";
  DotWriter writer(factory, out);
  for (const TreeDef& tree : document.trees) {
    writer.tree(tree);
  }
  writer.subtreeEdges();
  out << "}\n";
}

}  // namespace uvms::bt
