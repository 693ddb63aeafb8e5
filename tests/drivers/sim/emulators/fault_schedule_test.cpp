// The fault schedule: loading (and its errors with file:line), the order
// and timing of the changes, durations, bus targets and clear.

#include "drivers/sim/emulators/fault_schedule.hpp"

#include <gtest/gtest.h>

#include "libuvms/config/config_node.hpp"

namespace uvms::drivers::emulators {
namespace {

class Dummy final : public EmulatedDevice {
 public:
  explicit Dummy(const char* name, bool reports_faults = true)
      : name_(name), reports_faults_(reports_faults) {}
  const char* name() const noexcept override { return name_; }
  void update(double) noexcept override {}
  bool reportsFaults() const noexcept override { return reports_faults_; }

 private:
  const char* name_;
  bool reports_faults_;
};

class FaultScheduleTest : public ::testing::Test {
 protected:
  FaultScheduleTest() {
    targets_["esc3"] = {&esc_};
    targets_["drive5"] = {&drive_};
    targets_["bus:arm"] = {&drive_, &other_};
    targets_["dvl"] = {&dvl_};
    targets_["all"] = {&esc_, &drive_, &other_, &dvl_};
  }
  FaultSchedule load(const std::string& yaml) {
    return FaultSchedule(ConfigNode::parse(yaml, "faults.yaml"), targets_);
  }
  void expectError(const std::string& yaml, const std::string& what) {
    try {
      load(yaml);
      FAIL() << "accepted: " << yaml;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("faults.yaml:"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  }

  Dummy esc_{"esc3"}, drive_{"drive5"}, other_{"drive6"}, dvl_{"dvl", false};
  FaultTargets targets_;
};

TEST_F(FaultScheduleTest, ChangesApplyAtTheirTimesAndDurationsEndThem) {
  FaultSchedule schedule = load(R"(
faults:
  - {at: 2.0, target: drive5, fault: late, delay: 0.3, duration: 1.0}
  - {at: 1.0, target: esc3, fault: silent, duration: 0.5}
  - {at: 1.2, target: esc3, fault: corrupt}
)");
  EXPECT_EQ(schedule.size(), 5U);
  schedule.update(0.99);
  EXPECT_FALSE(esc_.faults().silent);
  schedule.update(1.0);
  EXPECT_TRUE(esc_.faults().silent);
  schedule.update(1.3);
  EXPECT_TRUE(esc_.faults().corrupt);
  schedule.update(1.5);  // the silence ends, the corruption stays
  EXPECT_FALSE(esc_.faults().silent);
  EXPECT_TRUE(esc_.faults().corrupt);
  schedule.update(2.5);
  EXPECT_EQ(drive_.faults().delay, 0.3);
  schedule.update(3.0);
  EXPECT_EQ(drive_.faults().delay, 0.0);
  EXPECT_EQ(schedule.applied(), 5U);
}

TEST_F(FaultScheduleTest, ABusTargetIsEveryDeviceOnItAndClearEndsAll) {
  FaultSchedule schedule = load(R"(
faults:
  - {at: 0.5, target: "bus:arm", fault: silent}
  - {at: 0.5, target: drive5, fault: fault}
  - {at: 1.0, target: drive5, fault: clear}
)");
  schedule.update(0.5);
  EXPECT_TRUE(drive_.faults().silent);
  EXPECT_TRUE(other_.faults().silent);
  EXPECT_TRUE(drive_.faults().device_fault);
  EXPECT_FALSE(esc_.faults().silent);
  schedule.update(1.0);
  EXPECT_FALSE(drive_.faults().silent);
  EXPECT_FALSE(drive_.faults().device_fault);
  EXPECT_TRUE(other_.faults().silent);
}

TEST_F(FaultScheduleTest, BadEntriesAreErrorsNamingTheKey) {
  expectError("faults:\n  - {at: 1, target: esc9, fault: silent}\n",
              "no emulated device or bus 'esc9'");
  expectError("faults:\n  - {at: 1, target: esc3, fault: loud}\n", "expected silent, late");
  expectError("faults:\n  - {at: 1, target: esc3, fault: late}\n", "delay");
  expectError("faults:\n  - {at: 1, target: esc3, fault: silent, delay: 1}\n",
              "only for fault: late");
  expectError("faults:\n  - {at: -1, target: esc3, fault: silent}\n", "at");
  expectError("faults:\n  - {at: 1, target: esc3, fault: clear, duration: 1}\n", "no duration");
  expectError("faults:\n  - {at: 1, target: esc3, fault: silent, when: 2}\n", "when");
}

// A device that only streams data (a navigation sensor, the CP meter) has
// no fault report on its wire: `fault` on it is refused, the rest applies.
TEST_F(FaultScheduleTest, AFaultForADeviceWithoutAFaultReportIsRefused) {
  expectError("faults:\n  - {at: 1.0, target: dvl, fault: fault}\n", "'dvl' has no fault report");
  expectError("faults:\n  - {at: 1.0, target: all, fault: fault}\n", "'dvl' has no fault report");
  FaultSchedule schedule = load("faults:\n  - {at: 1.0, target: dvl, fault: silent}\n");
  schedule.update(1.0);
  EXPECT_TRUE(dvl_.faults().silent);
}

}  // namespace
}  // namespace uvms::drivers::emulators
