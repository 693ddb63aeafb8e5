#include "mission/bt/node_reference.hpp"

#include <cctype>
#include <cstddef>
#include <limits>
#include <sstream>
#include <string>

namespace uvms::bt {
namespace {

std::string number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

template <typename Vector>
std::string numbers(const Vector& v) {
  std::string text = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    text += (i == 0 ? "" : ", ") + number(v[i]);
  }
  return text + "]";
}

/// A default value as it would be written in YAML.
std::string literal(const std::any& value) {
  if (const auto* d = std::any_cast<double>(&value)) {
    return number(*d);
  }
  if (const auto* i = std::any_cast<int>(&value)) {
    return std::to_string(*i);
  }
  if (const auto* b = std::any_cast<bool>(&value)) {
    return *b ? "true" : "false";
  }
  if (const auto* s = std::any_cast<std::string>(&value)) {
    return "\"" + *s + "\"";
  }
  if (const auto* v = std::any_cast<Eigen::VectorXd>(&value)) {
    return numbers(*v);
  }
  if (const auto* v3 = std::any_cast<Eigen::Vector3d>(&value)) {
    return numbers(*v3);
  }
  if (const auto* pose = std::any_cast<Eigen::Isometry3d>(&value)) {
    const Eigen::Quaterniond q(pose->linear());
    return "{position: " + numbers(pose->translation()) +
           ", orientation: " + numbers(Eigen::Vector4d(q.w(), q.x(), q.y(), q.z())) + "}";
  }
  return "(set)";
}

std::string children(const NodeTypeInfo& info) {
  if (info.max_children == std::numeric_limits<std::size_t>::max()) {
    return std::to_string(info.min_children) + " or more";
  }
  if (info.min_children == info.max_children) {
    return std::to_string(info.min_children);
  }
  return std::to_string(info.min_children) + " to " + std::to_string(info.max_children);
}

/// Table cells may not hold a bare '|'.
std::string cell(const std::string& text) {
  std::string out;
  for (const char c : text) {
    out += c == '|' ? std::string("\\|") : std::string(1, c);
  }
  return out;
}

void writeType(const NodeTypeInfo& info, const TypeRegistry& types, std::ostream& out) {
  out << "### " << info.type << "\n\n";
  if (!info.description.empty()) {
    std::string sentence = info.description;
    sentence[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(sentence[0])));
    out << sentence << ".\n\n";
  }
  if (info.kind == NodeKind::Control || info.kind == NodeKind::Decorator) {
    out << "Children: " << children(info) << ".\n\n";
  }
  if (info.ports.empty()) {
    out << "No ports.\n\n";
    return;
  }
  out << "| port | direction | type | default | description |\n|---|---|---|---|---|\n";
  for (const PortDeclaration& port : info.ports) {
    std::string fallback = "—";
    if (port.default_value.has_value()) {
      fallback = "`" + literal(port.default_value) + "`";
    } else if (port.direction == PortDirection::Input) {
      fallback = "required";
    }
    const TypeInfo* type = types.find(port.type);
    out << "| `" << port.name << "` | " << toString(port.direction)
        << (port.literal_only ? ", literal only" : "") << " | "
        << (type != nullptr ? type->name : std::string("?")) << " | " << cell(fallback) << " | "
        << cell(port.description) << " |\n";
  }
  out << "\n";
}

}  // namespace

void writeNodeReference(const NodeFactory& factory, std::ostream& out) {
  const std::pair<NodeKind, const char*> sections[] = {{NodeKind::Control, "Control nodes"},
                                                       {NodeKind::Decorator, "Decorators"},
                                                       {NodeKind::SubTree, "Subtrees"},
                                                       {NodeKind::Action, "Actions"},
                                                       {NodeKind::Condition, "Conditions"}};
  const std::vector<std::string> names = factory.typeNames();
  for (const auto& [kind, title] : sections) {
    out << "## " << title << "\n\n";
    for (const std::string& name : names) {
      const auto info = factory.find(name);
      if (info->kind == kind) {
        writeType(*info, factory.types(), out);
      }
    }
  }
}

}  // namespace uvms::bt
