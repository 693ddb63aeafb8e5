#pragma once

// Small pieces shared by the mission node families.

#include <string>
#include <type_traits>
#include <vector>

#include "mission/bt/factory.hpp"
#include "mission/nodes/robot.hpp"

namespace uvms::mission {

/// "a, b,c" -> {"a", "b", "c"}; empty items are dropped.
std::vector<std::string> splitNames(const std::string& list);

/// `name`, written in port `port`, resolved by `find` (name -> optional
/// handle); throws PortValueError ("no <what> '<name>'") when `find` knows
/// no such name.
template <typename Find>
auto resolve(const std::string& name, const std::string& port, const char* what, const Find& find) {
  const auto handle = find(name);
  if (!handle) {
    throw bt::PortValueError(port, std::string("no ") + what + " '" + name + "'");
  }
  return *handle;
}

/// The name in literal port `port`, resolved when the node is built.
template <typename Find>
auto resolveName(const bt::NodeConfig& config, const std::string& port, const char* what,
                 const Find& find) {
  return resolve(config.literal<std::string>(port), port, what, find);
}

/// The comma-separated names in literal port `port`, each resolved.
template <typename Find>
auto resolveNames(const bt::NodeConfig& config, const std::string& port, const char* what,
                  const Find& find) {
  std::vector<std::decay_t<decltype(*find(std::string()))>> handles;
  for (const std::string& name : splitNames(config.literal<std::string>(port))) {
    handles.push_back(resolve(name, port, what, find));
  }
  return handles;
}

/// The task named in literal port `port`, resolved when the node is built.
TaskId resolveTask(const bt::NodeConfig& config, const TaskInterface& tasks,
                   const std::string& port = "task");

/// Outcomes of an action that finishes in the tick it starts.
void markInstantaneous(bt::NodeTypeInfo& info);
/// Outcomes of an action that ends by itself after the time in its `port`.
void markBoundedByTimeout(bt::NodeTypeInfo& info, const std::string& port = "timeout");

/// Rejects a literal `port` that is not > 0 (validation hook helper).
void requirePositive(const bt::LiteralView& literals, const std::string& port);

/// An action with a time limit in an input port: remembers when its run started.
class TimedAction : public bt::ActionNode {
 protected:
  using bt::ActionNode::ActionNode;
  /// Call from onStart(); false (after reporting the error) if the time-limit
  /// port cannot be read.
  bool startClock(std::string_view port = "timeout");
  /// Seconds since startClock().
  double elapsed() const noexcept { return now() - started_at_; }
  bool timedOut() const noexcept { return elapsed() > timeout_; }

 private:
  double started_at_ = 0.0;
  double timeout_ = 0.0;
};

}  // namespace uvms::mission
