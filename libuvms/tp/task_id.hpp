#pragma once

// A handle to one task of a TaskHierarchy: its priority index, resolved from
// the task's name once (TaskHierarchy::find / require), so the runtime
// commands and reports of the control loop never look a name up.

namespace uvms {

/// Strong index of a task in its hierarchy (0 = highest priority); a
/// default-constructed TaskId names no task.
class TaskId {
 public:
  constexpr TaskId() noexcept = default;
  constexpr explicit TaskId(int priority) noexcept : priority_(priority) {}

  /// False for the handle find() returns for an unknown name.
  constexpr bool valid() const noexcept { return priority_ >= 0; }
  /// Index in TaskHierarchy order; -1 when not valid().
  constexpr int priority() const noexcept { return priority_; }

  friend constexpr bool operator==(TaskId a, TaskId b) noexcept {
    return a.priority_ == b.priority_;
  }
  friend constexpr bool operator!=(TaskId a, TaskId b) noexcept { return !(a == b); }

 private:
  int priority_ = -1;
};

}  // namespace uvms
