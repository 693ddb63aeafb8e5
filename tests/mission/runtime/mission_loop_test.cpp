// The mission loop over scripted devices and a scripted tree: the tree
// ticks once every control_rate / tree_rate control ticks, the observers see
// every tick, the time limit halts a tree that never ends, the runtime is
// stopped at the end either way, and each control tick's CPU time comes
// from the injected clock.

#include "mission/runtime/mission_loop.hpp"

#include <gtest/gtest.h>

#include "mission/bt/document.hpp"
#include "mission/bt/factory.hpp"
#include "mission/runtime/camera_health.hpp"
#include "tests/mission/runtime/scripted_devices.hpp"

namespace uvms::mission {
namespace {

/// Time steps with the loop; nothing to wait for.
class ManualDriver final : public LoopDriver {
 public:
  double now() const noexcept override { return clock.now(); }
  void waitForTick() noexcept override { ++waits; }
  void afterTick(double period) noexcept override { clock.advance(period); }
  /// A stop request from the `stop_at`-th wait on (0: never).
  bool stopRequested() const noexcept override { return stop_at > 0 && waits >= stop_at; }
  ManualClock clock;
  int waits = 0;
  int stop_at = 0;
};

/// Each reading 10 microseconds after the previous one.
class SteppingCpuClock final : public Clock {
 public:
  double now() const noexcept override { return 1e-5 * static_cast<double>(readings_++); }

 private:
  mutable long readings_ = 0;
};

class CountingObserver final : public LoopObserver {
 public:
  void afterControlTick(double) override { ++control_ticks; }
  void afterTreeTick(double now) override { tree_ticks.push_back(now); }
  int control_ticks = 0;
  std::vector<double> tree_ticks;
};

class NoLocalizer final : public StructureLocalizer {
 public:
  bool recordPose(double, const Eigen::Isometry3d&) noexcept override { return true; }
  void start(double) override {}
  Progress poll(double, StructureFix&) override { return Progress::kRunning; }
  const drivers::Device& camera() const noexcept override { return camera_; }

 private:
  ManualClock clock_;
  CameraHealth camera_{1.0, clock_, [] { return -1.0; }};
};

struct Loop : ::testing::Test {
  testing::ScriptedVehicle vehicle;
  NoLocalizer localizer;
  VehicleRuntime runtime{
      loadRuntimeConfig(ConfigNode::loadFile(UVMS_SOURCE_DIR "/apps/config/girona1000.yaml")),
      vehicle.devices(), localizer};
  ManualDriver driver;
  SteppingCpuClock cpu;
  CountingObserver observer;

  std::unique_ptr<bt::Tree> tree(const std::string& statuses) {
    bt::NodeFactory factory;
    bt::registerScriptedLeaves(factory);
    const bt::TreeDocument document = bt::parseDocument(
        "main_tree: T\ntrees:\n  T:\n    root: {type: ScriptedAction, name: work, ports: "
        "{statuses: \"" +
            statuses + "\"}}\n",
        "loop_test.yaml");
    return bt::buildTree(document, factory, driver.clock);
  }
};

TEST_F(Loop, TheTreeTicksAtItsRateAndTheObserversEveryTick) {
  const auto work = tree("RUNNING,RUNNING,SUCCESS");
  MissionLoop loop(runtime, *work, driver, cpu, /*tree_rate=*/10.0, /*max_time=*/60.0,
                   /*startup_timeout=*/1.0);
  loop.addObserver(observer);
  const LoopResult result = loop.run();
  EXPECT_EQ(result.status, bt::Status::Success);
  EXPECT_FALSE(result.timed_out);
  // Tree ticks at control ticks 0, 10 and 20 (100 Hz control, 10 Hz tree);
  // one more wait for the pre-start gate, whose devices are ready at once.
  EXPECT_EQ(result.control_ticks, 21);
  EXPECT_EQ(observer.control_ticks, 21);
  EXPECT_EQ(driver.waits, 22);
  ASSERT_EQ(observer.tree_ticks.size(), 3U);
  EXPECT_NEAR(observer.tree_ticks[1] - observer.tree_ticks[0], 0.1, 1e-12);
  EXPECT_NEAR(observer.tree_ticks[2], 0.2, 1e-12);
  // The runtime was stopped: its devices are offline.
  EXPECT_EQ(vehicle.bravo.health().state, drivers::DeviceState::kOffline);
  EXPECT_EQ(runtime.state().status, TickStatus::kOk);
}

// Nothing moves before every device is ready: the gate updates them with
// zero commands, one period at a time, and control starts at the first
// period they all are ok.
TEST_F(Loop, ControlStartsOnlyOnceEveryDeviceIsReady) {
  vehicle.navigation.updates_until_ok = 30;
  const auto work = tree("RUNNING,SUCCESS");
  MissionLoop loop(runtime, *work, driver, cpu, 10.0, 60.0, /*startup_timeout=*/1.0);
  loop.addObserver(observer);
  const LoopResult result = loop.run();
  EXPECT_EQ(result.status, bt::Status::Success);
  // 30 updates of the gate, 29 periods stepped between them.
  ASSERT_FALSE(observer.tree_ticks.empty());
  EXPECT_NEAR(observer.tree_ticks.front(), 0.29, 1e-9);
  // Control ticks only from then on: 0.29 to 0.39 s.
  EXPECT_EQ(result.control_ticks, 11);
  EXPECT_EQ(observer.control_ticks, 11);
  EXPECT_EQ(driver.waits, 30 + 11);
}

// A device still not ready at the start-up timeout: every device is
// stopped and the start is refused, naming the device and its reason.
TEST_F(Loop, ADeviceNotReadyInTimeRefusesTheStartNamingIt) {
  vehicle.navigation.updates_until_ok = 1000;
  const auto work = tree("SUCCESS");
  MissionLoop loop(runtime, *work, driver, cpu, 10.0, 60.0, /*startup_timeout=*/0.5);
  try {
    (void)loop.run();
    FAIL() << "the start was not refused";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("device 'navigation' is starting"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("scripted start-up"), std::string::npos) << e.what();
  }
  EXPECT_EQ(vehicle.bravo.health().state, drivers::DeviceState::kOffline);
  EXPECT_EQ(observer.control_ticks, 0);
}

TEST_F(Loop, TheTimeLimitHaltsATreeThatNeverEnds) {
  const auto forever = tree("RUNNING");
  MissionLoop loop(runtime, *forever, driver, cpu, 10.0, /*max_time=*/1.0, 1.0);
  const LoopResult result = loop.run();
  EXPECT_EQ(result.status, bt::Status::Failure);
  EXPECT_TRUE(result.timed_out);
  EXPECT_EQ(forever->status(), bt::Status::Idle);  // halted
  EXPECT_NEAR(driver.clock.now(), 1.01, 1e-9);
  EXPECT_EQ(vehicle.thrusters.health().state, drivers::DeviceState::kOffline);
}

// A signal on the vehicle: the loop halts the tree within the tick and
// ends the run as failed through its normal stop.
TEST_F(Loop, AStopRequestHaltsTheTreeAndStopsTheDevices) {
  const auto forever = tree("RUNNING");
  driver.stop_at = 51;  // the gate's wait, then 50 control ticks
  MissionLoop loop(runtime, *forever, driver, cpu, 10.0, /*max_time=*/60.0, 1.0);
  loop.addObserver(observer);
  const LoopResult result = loop.run();
  EXPECT_EQ(result.status, bt::Status::Failure);
  EXPECT_TRUE(result.stop_requested);
  EXPECT_FALSE(result.timed_out);
  EXPECT_EQ(result.control_ticks, 50);
  EXPECT_EQ(forever->status(), bt::Status::Idle);  // halted
  EXPECT_EQ(vehicle.thrusters.health().state, drivers::DeviceState::kOffline);
  EXPECT_EQ(vehicle.bravo.health().state, drivers::DeviceState::kOffline);
}

TEST_F(Loop, AStopRequestBeforeTheStartRefusesIt) {
  vehicle.navigation.updates_until_ok = 1000;
  driver.stop_at = 3;
  const auto work = tree("SUCCESS");
  MissionLoop loop(runtime, *work, driver, cpu, 10.0, 60.0, /*startup_timeout=*/5.0);
  try {
    (void)loop.run();
    FAIL() << "the start was not refused";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("stop requested"), std::string::npos) << e.what();
  }
  EXPECT_EQ(driver.waits, 3);
  EXPECT_EQ(vehicle.bravo.health().state, drivers::DeviceState::kOffline);
  EXPECT_EQ(observer.control_ticks, 0);
}

TEST_F(Loop, EachControlTicksCpuTimeIsMeasuredWithTheInjectedClock) {
  const auto work = tree("RUNNING,SUCCESS");
  MissionLoop loop(runtime, *work, driver, cpu, 10.0, 60.0, 1.0);
  const LoopResult result = loop.run();
  EXPECT_EQ(result.tick_cpu.ticks, 11U);
  EXPECT_DOUBLE_EQ(result.tick_cpu.median, 1e-5);
  EXPECT_DOUBLE_EQ(result.tick_cpu.max, 1e-5);
}

TEST_F(Loop, ABadTreeRateOrTimeLimitIsRefused) {
  const auto work = tree("SUCCESS");
  EXPECT_THROW(MissionLoop(runtime, *work, driver, cpu, 0.0, 60.0, 1.0), std::invalid_argument);
  EXPECT_THROW(MissionLoop(runtime, *work, driver, cpu, 30.0, 60.0, 1.0), std::invalid_argument);
  EXPECT_THROW(MissionLoop(runtime, *work, driver, cpu, 10.0, -1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(MissionLoop(runtime, *work, driver, cpu, 10.0, 60.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace uvms::mission
