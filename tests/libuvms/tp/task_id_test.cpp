#include "libuvms/tp/task_id.hpp"

#include <gtest/gtest.h>

namespace uvms {
namespace {

// What find() returns for an unknown name names no task; a handle compares
// by the task it names.
TEST(TaskId, DefaultNamesNoTaskAndHandlesCompareByPriority) {
  constexpr TaskId none;
  static_assert(!none.valid() && none.priority() == -1);
  constexpr TaskId first(0), second(1);
  static_assert(first.valid() && second.priority() == 1);
  EXPECT_EQ(first, TaskId(0));
  EXPECT_NE(first, second);
  EXPECT_NE(none, first);
}

}  // namespace
}  // namespace uvms
