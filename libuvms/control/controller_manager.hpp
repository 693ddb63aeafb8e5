#pragma once

// Loads joint controllers from YAML and switches them at runtime, after
// ros_control's controller_manager, without ROS.
//
// A switch names controllers to stop and controllers to start. It is checked
// as a whole before anything changes: every name must be known, a controller
// to stop must be running, one to start must not be (unless it is also
// stopped: a restart), and no two controllers of the resulting running set
// may command the same joint (whatever the interface: a device follows one
// command). A refused switch leaves the running set exactly as it was and
// says why. An accepted one stops the controllers in the order given, then
// starts the others in the order given; update() runs the running
// controllers in the order they were started.
//
// Everything runs on the control thread: switchControllers() between two
// update() calls. update() is noexcept and allocation-free, and so is an
// accepted switch (only a refusal builds its message).

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "libuvms/control/controller.hpp"
#include "libuvms/control/hardware_interface.hpp"
#include "libuvms/model/model.hpp"

namespace uvms {

class ConfigNode;

/// Outcome of a switch request.
struct [[nodiscard]] SwitchResult {
  bool ok = true;
  std::string error;  ///< why it was refused (empty when ok)
  explicit operator bool() const noexcept { return ok; }
};

/// Owns the controllers, starts and stops them, runs the running ones.
class ControllerManager {
 public:
  ControllerManager(const Model& model, HardwareInterface& hardware);

  /// Loads `{controllers: {name: {type: ..., ...}}}` (types:
  /// JointGroupVelocityController, JointTrajectoryController,
  /// JointPositionController). All or nothing: on a ConfigError (file:line,
  /// key) no controller of the file is added. None is started.
  void loadControllers(const std::string& path);
  void loadControllers(const ConfigNode& root);
  /// Adds a controller built elsewhere; throws std::invalid_argument when its
  /// name is taken.
  Controller& addController(std::unique_ptr<Controller> controller);

  /// Stops `stop`, then starts `start`, atomically (see above). `now` [s] is
  /// passed to the controllers' stopping()/starting().
  [[nodiscard]] SwitchResult switchControllers(const std::vector<std::string>& start,
                                               const std::vector<std::string>& stop, double now);

  /// Runs every running controller once. Allocation-free.
  void update(double now, double dt) noexcept;

  /// Names of the running controllers, in update order.
  std::vector<std::string> runningControllers() const;
  /// Names of all loaded controllers, in load order.
  std::vector<std::string> controllerNames() const;
  bool isRunning(std::string_view name) const noexcept;
  /// The controller called `name`, or nullptr.
  Controller* find(std::string_view name) const noexcept;
  /// The controller called `name` as type T; throws std::out_of_range when
  /// there is none and std::invalid_argument when it has another type.
  template <typename T>
  T& get(std::string_view name) const {
    Controller* c = find(name);
    if (c == nullptr) {
      throw std::out_of_range("no controller '" + std::string(name) + "'");
    }
    T* typed = dynamic_cast<T*>(c);
    if (typed == nullptr) {
      throw std::invalid_argument("controller '" + std::string(name) + "' is a " + c->type() +
                                  ", not a " + T::kType);
    }
    return *typed;
  }

 private:
  int indexOf(std::string_view name) const noexcept;
  void reserveScratch();

  const Model& model_;
  HardwareInterface& hardware_;
  std::vector<std::unique_ptr<Controller>> controllers_;
  std::vector<int> running_;  // indices into controllers_, in update order
  // Scratch of switchControllers, sized when controllers are added.
  std::vector<int> start_;
  std::vector<int> stop_;
  std::vector<int> owner_;  // per hardware joint: controller claiming it, or -1
};

}  // namespace uvms
