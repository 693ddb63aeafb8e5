#pragma once

// Port declarations: what a node type reads and writes.
//
// A node type declares each port with a name, a value type, a direction and
// optionally a default. In YAML a port is bound either to a literal (parsed
// with the port's type when the tree is loaded) or to a `{variable}` of the
// blackboard scope the node lives in.

#include <any>
#include <stdexcept>
#include <string>
#include <typeindex>
#include <utility>

namespace uvms::bt {

/// Input: read by the node. Output: written by it. InOut: both (a stack).
enum class PortDirection { Input, Output, InOut };

/// "input", "output" or "inout".
const char* toString(PortDirection direction) noexcept;

/// The literal of `port` is invalid: thrown by a NodeTypeInfo::check hook
/// (when the tree is checked) or by a node's constructor (when it is built).
class PortValueError : public std::runtime_error {
 public:
  PortValueError(std::string port_name, const std::string& message)
      : std::runtime_error(message), port(std::move(port_name)) {}
  std::string port;
};

/// One port of a node type.
struct PortDeclaration {
  std::string name;
  std::type_index type;
  PortDirection direction = PortDirection::Input;
  /// Used when the YAML leaves the port out (inputs only). Empty: required.
  std::any default_value;
  std::string description;
  /// Takes a literal only, never a {variable}: the node reads it when the
  /// tree is built (a task or controller name resolved into a handle).
  bool literal_only = false;

  /// This declaration, taking literals only (inputs only).
  PortDeclaration literalOnly() const {
    if (direction != PortDirection::Input) {
      throw std::logic_error("port '" + name + "': only input ports can be literal-only");
    }
    PortDeclaration copy = *this;
    copy.literal_only = true;
    return copy;
  }

  /// This declaration with a default value (its type must be the port's).
  template <typename T>
  PortDeclaration withDefault(T value) const {
    if (std::type_index(typeid(T)) != type) {
      throw std::logic_error("port '" + name + "': default value of another type");
    }
    if (direction != PortDirection::Input) {
      throw std::logic_error("port '" + name + "': only input ports take a default");
    }
    PortDeclaration copy = *this;
    copy.default_value = std::move(value);
    return copy;
  }
};

/// An input port of type T (required unless `.withDefault(v)` is added).
template <typename T>
PortDeclaration inputPort(std::string name, std::string description = {}) {
  return PortDeclaration{std::move(name),        std::type_index(typeid(T)),
                         PortDirection::Input,   {},
                         std::move(description), false};
}

/// An output port of type T; it may be left unbound (writes are then dropped).
template <typename T>
PortDeclaration outputPort(std::string name, std::string description = {}) {
  return PortDeclaration{std::move(name),        std::type_index(typeid(T)),
                         PortDirection::Output,  {},
                         std::move(description), false};
}

/// A port read and written in place (always bound to a `{variable}`).
template <typename T>
PortDeclaration inoutPort(std::string name, std::string description = {}) {
  return PortDeclaration{std::move(name),        std::type_index(typeid(T)),
                         PortDirection::InOut,   {},
                         std::move(description), false};
}

}  // namespace uvms::bt
