#include "mission/bt/node.hpp"

#include <exception>

namespace uvms::bt {

const char* toString(NodeKind kind) noexcept {
  switch (kind) {
    case NodeKind::Action:
      return "Action";
    case NodeKind::Condition:
      return "Condition";
    case NodeKind::Control:
      return "Control";
    case NodeKind::Decorator:
      return "Decorator";
    case NodeKind::SubTree:
      return "SubTree";
  }
  return "?";
}

Node::Node(const NodeConfig& config)
    : type_(config.type),
      name_(config.name),
      path_(config.path),
      kind_(config.kind),
      ports_(config.ports),
      budget_(config.budget),
      context_(config.context) {}

double Node::budget() const noexcept {
  return budget_ > 0.0 ? budget_ : context_->default_budget;
}

Status Node::tick() noexcept {
  ++ticks_;
  error_this_tick_ = false;
  const Clock* timer = context_->timing_clock;
  const double start = timer != nullptr ? timer->now() : 0.0;

  Status result = Status::Failure;
  try {
    result = onTick();
  } catch (const std::exception& e) {
    fail(e.what());
  } catch (...) {
    fail("unknown exception");
  }
  if (result == Status::Idle) {
    fail("tick returned IDLE");
  }
  const bool forced = error_this_tick_ && result == Status::Running;
  if (error_this_tick_) {
    result = Status::Failure;
  }
  // A finished node leaves nothing running below it: this is what makes
  // "no node is RUNNING after its parent finished" hold for every control
  // node, including custom ones.
  if (isFinished(result)) {
    for (Node* child : children_) {
      child->halt();
    }
  }
  if (forced) {
    // The node said RUNNING but failed: give it the chance to clean up.
    try {
      onHalt();
    } catch (...) {
      context_->recordError(*this, "exception in halt after a runtime error");
    }
  }

  last_result_ = result;
  setStatus(result, false);
  if (timer != nullptr) {
    const double duration = timer->now() - start;
    last_duration_ = duration;
    if (duration > max_duration_) {
      max_duration_ = duration;
    }
    const double limit = budget();
    if (duration > limit) {
      ++overruns_;
      context_->recordOverrun(*this, duration, limit);
    }
  }
  return result;
}

void Node::halt() noexcept {
  if (status_ != Status::Running) {
    return;
  }
  for (Node* child : children_) {
    child->halt();
  }
  try {
    onHalt();
  } catch (const std::exception& e) {
    context_->recordError(*this, e.what());
  } catch (...) {
    context_->recordError(*this, "unknown exception in halt");
  }
  setStatus(Status::Idle, true);
}

void Node::setStatus(Status status, bool halted) noexcept {
  if (status != status_) {
    context_->recordChange(*this, status_, status, halted);
    status_ = status;
  }
}

Status Node::fail(std::string_view message) noexcept {
  error_this_tick_ = true;
  reportError(message);
  return Status::Failure;
}

void Node::reportError(std::string_view message) noexcept {
  context_->recordError(*this, message);
}

bool Node::isBound(std::string_view port) const noexcept {
  for (const PortBinding& binding : ports_) {
    if (binding.declaration->name == port) {
      return binding.literal != nullptr || binding.entry != nullptr;
    }
  }
  return false;
}

const PortBinding* Node::findPort(std::string_view port) noexcept {
  for (const PortBinding& binding : ports_) {
    if (binding.declaration->name == port) {
      return &binding;
    }
  }
  return nullptr;
}

void Node::portError(std::string_view port, const char* what) noexcept {
  char message[256];
  std::snprintf(message, sizeof message, "port '%.*s' %s", static_cast<int>(port.size()),
                port.data(), what);
  fail(message);
}

void Node::typeError(const PortBinding& binding, const char* requested) noexcept {
  char message[256];
  std::snprintf(message, sizeof message, "port '%s' holds '%s', read or written as '%s'",
                binding.declaration->name.c_str(), binding.type->name.c_str(), requested);
  fail(message);
}

void Node::unsetError(const PortBinding& binding) noexcept {
  char message[256];
  std::snprintf(message, sizeof message, "port '%s' reads {%s}, which is unset",
                binding.declaration->name.c_str(), binding.entry->name.c_str());
  fail(message);
}

Status ConditionNode::onTick() {
  const Status result = check();
  if (result != Status::Success && result != Status::Failure) {
    char message[96];
    std::snprintf(message, sizeof message, "condition returned %s (only SUCCESS or FAILURE)",
                  toString(result));
    return fail(message);
  }
  return result;
}

}  // namespace uvms::bt
