#pragma once

// The application objects a tree's nodes act on (the robot's interfaces,
// say), by type, handed to buildTree. Node types are registered without
// them, so a tool that only checks trees (bt_check) knows the same node
// types as the mission; a node's creator takes what it needs when the tree
// is built:
//
//   factory.registerAction("GoToPose", ports, [](const NodeConfig& c) {
//     return std::make_unique<GoToPose>(c, c.bound<TaskInterface>());
//   });
//   Bindings bindings;
//   bindings.bind<TaskInterface>(robot);
//   auto tree = buildTree(document, factory, clock, bindings);
//
// A creator asking for a type nobody bound fails the build with the node
// named (TreeError).

#include <map>
#include <typeindex>

namespace uvms::bt {

/// Objects by type, borrowed: they must outlive the trees built with them.
class Bindings {
 public:
  /// Makes `object` the T of the trees built with these bindings (replaces
  /// an earlier one).
  template <typename T>
  Bindings& bind(T& object) {
    objects_[std::type_index(typeid(T))] = &object;
    return *this;
  }
  /// The bound T, or nullptr.
  template <typename T>
  [[nodiscard]] T* find() const noexcept {
    const auto it = objects_.find(std::type_index(typeid(T)));
    return it == objects_.end() ? nullptr : static_cast<T*>(it->second);
  }
  /// The bound T; throws BtError naming the type when there is none.
  template <typename T>
  T& get() const {
    T* object = find<T>();
    if (object == nullptr) {
      missing(typeid(T));
    }
    return *object;
  }

 private:
  [[noreturn]] static void missing(const std::type_info& type);
  std::map<std::type_index, void*> objects_;
};

}  // namespace uvms::bt
