#include "mission/nodes/node_support.hpp"

#include <sstream>

namespace uvms::mission {

std::vector<std::string> splitNames(const std::string& list) {
  std::vector<std::string> names;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto first = item.find_first_not_of(" \t");
    if (first == std::string::npos) {
      continue;
    }
    const auto last = item.find_last_not_of(" \t");
    names.push_back(item.substr(first, last - first + 1));
  }
  return names;
}

TaskId resolveTask(const bt::NodeConfig& config, const TaskInterface& tasks,
                   const std::string& port) {
  return resolveName(config, port, "task",
                     [&](const std::string& name) { return tasks.findTask(name); });
}

void markInstantaneous(bt::NodeTypeInfo& info) {
  info.check = [](const bt::LiteralView&, std::size_t, bt::Outcomes& outcomes) {
    outcomes.running = false;
    outcomes.may_run_forever = false;
  };
}

void markBoundedByTimeout(bt::NodeTypeInfo& info, const std::string& port) {
  info.check = [port](const bt::LiteralView& literals, std::size_t, bt::Outcomes& outcomes) {
    requirePositive(literals, port);
    outcomes.may_run_forever = false;
  };
}

void requirePositive(const bt::LiteralView& literals, const std::string& port) {
  const double* value = literals.get<double>(port);
  if (value != nullptr && !(*value > 0.0)) {
    throw bt::PortValueError(port, "must be > 0");
  }
}

bool TimedAction::startClock(std::string_view port) {
  const double* timeout = getInput<double>(port);
  if (timeout == nullptr) {
    return false;
  }
  timeout_ = *timeout;
  started_at_ = now();
  return true;
}

}  // namespace uvms::mission
