#include "libuvms/common/assert.hpp"

#include <gtest/gtest.h>

#include "libuvms/tp/task_hierarchy.hpp"
#include "libuvms/tp/task_priority_solver.hpp"
#include "tests/libuvms/tp/tp_test_support.hpp"

namespace uvms {
namespace {

int checkedIndex(int index, int size) {
  UVMS_ASSERT(index >= 0 && index < size);
  return index;
}

TEST(UvmsAssert, IsActiveInThisTest) {
  EXPECT_EQ(UVMS_ASSERTS_ENABLED, 1);
  EXPECT_EQ(checkedIndex(2, 3), 2);
}

TEST(UvmsAssertDeathTest, PrintsFileLineFunctionAndConditionThenAborts) {
  EXPECT_DEATH(checkedIndex(3, 3),
               "assert_test\\.cpp:13: checkedIndex: UVMS_ASSERT\\(index >= 0 && index < size\\) "
               "failed");
}

// The handles and indices of the task-priority solver, as the control loop
// uses them: an index past the hierarchy aborts instead of reading past it.
TEST(UvmsAssertDeathTest, GuardsTheTaskIndicesOfTheSolver) {
  const Model& model = testing::girona1000();
  const TaskHierarchy hierarchy = loadTaskHierarchy(model, testing::defaultHierarchyPath());
  const TaskPrioritySolver solver(model, hierarchy);
  EXPECT_EQ(hierarchy.task(TaskId(6)).name(), "bravo_ee_compliant_pose");
  EXPECT_DEATH(hierarchy.task(7), "task_hierarchy\\.hpp:[0-9]+: task: UVMS_ASSERT\\(priority >= 0");
  EXPECT_DEATH(solver.report(TaskId()), "task_priority_solver\\.hpp:[0-9]+: report: UVMS_ASSERT");
}

}  // namespace
}  // namespace uvms
