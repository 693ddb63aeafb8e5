// ThreadedStructureLocalizer: the camera localizer on the vision worker.
// What matters is that it gives the lock-step localizer's answer on the
// same frames and poses (frame for frame, fit for fit), and that the control thread's calls never
// wait for the worker, however long a grab takes.

#include "mission/runtime/threaded_structure_localizer.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include <gtest/gtest.h>

#include "drivers/sim/plant_parameters.hpp"
#include "drivers/sim/scenario.hpp"
#include "drivers/sim/simulator.hpp"
#include "libuvms/config/config_node.hpp"
#include "libuvms/model/model.hpp"
#include "mission/runtime/runtime_config.hpp"

namespace uvms::mission {
namespace {

using Clock = std::chrono::steady_clock;

/// A clock the test thread sets and the worker reads.
class SharedClock final : public uvms::Clock {
 public:
  double now() const noexcept override { return now_.load(); }
  void set(double t) noexcept { now_.store(t); }

 private:
  std::atomic<double> now_{0.0};
};

/// The default configuration and scenario's world and localizer settings.
struct World {
  World()
      : config(loadRuntimeConfig(
            ConfigNode::loadFile(UVMS_SOURCE_DIR "/apps/config/girona1000.yaml"))),
        model(buildModel(config.urdf, config.model)),
        plant(drivers::sim::loadPlantParameters(
            ConfigNode::loadFile(UVMS_SOURCE_DIR "/apps/config/sim/girona1000_plant.yaml"), model)),
        scenario(drivers::sim::loadScenario(
            ConfigNode::loadFile(UVMS_SOURCE_DIR "/apps/config/sim/default_scenario.yaml"), model,
            plant)),
        localizer(loadLocalizerConfig(config.localization, config.camera)) {}
  RuntimeConfig config;
  Model model;
  drivers::sim::PlantParameters plant;
  drivers::sim::Scenario scenario;
  LocalizerConfig localizer;
};

World& world() {
  static World w;
  return w;
}

/// The plant's true body pose (the localizer's input in this test).
Eigen::Isometry3d bodyPose(const drivers::sim::Simulator& sim) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = sim.plant().state().orientation.toRotationMatrix();
  pose.translation() = sim.plant().state().position;
  return pose;
}

/// Steps a simulator by one control period; true when the camera exposed.
bool stepAndExpose(drivers::sim::Simulator& sim, double dt) {
  const std::uint64_t before = sim.camera().exposures();
  sim.step(dt);
  return sim.camera().exposures() != before;
}

TEST(ThreadedStructureLocalizer, GivesTheLockStepLocalizersFixOnTheSameFrames) {
  World& w = world();
  const double dt = 1.0 / w.config.control_rate;

  // The reference: the lock-step localizer on its own, identical world,
  // polled as the worker polls it: once per frame, right after it.
  drivers::sim::Simulator reference_sim(w.model, w.plant, w.scenario);
  CameraStructureLocalizer reference(w.localizer, [&](drivers::CameraFrame& frame) {
    return reference_sim.camera().tryGrab(frame);
  });
  reference.start(reference_sim.clock().now());
  StructureFix reference_fix;
  Progress reference_progress = Progress::kRunning;
  long reference_ticks = 0;
  while (reference_progress == Progress::kRunning && reference_ticks < 60000) {
    const bool exposed = stepAndExpose(reference_sim, dt);
    ASSERT_TRUE(reference.recordPose(reference_sim.clock().now(), bodyPose(reference_sim)));
    if (exposed) {
      reference_progress = reference.poll(reference_sim.clock().now(), reference_fix);
    }
    ++reference_ticks;
  }
  ASSERT_EQ(reference_progress, Progress::kSucceeded) << reference_fix.failure;

  // The same world on the worker: every exposure is handed over and
  // processed before the next (the test waits for the worker's count, with
  // a deadline), so both see the same frames with the same poses.
  drivers::sim::Simulator sim(w.model, w.plant, w.scenario);
  SharedClock clock;
  clock.set(sim.clock().now());
  StructureFix fix;
  Progress progress = Progress::kRunning;
  {
    ThreadedStructureLocalizer localizer(w.localizer, sim.camera(), clock);
    localizer.start(clock.now());
    for (long tick = 0; progress == Progress::kRunning && tick < reference_ticks + 10; ++tick) {
      // The worker reads the clock when it polls, after the grab: it reads
      // the time at the end of the step, as the reference does.
      clock.set(sim.clock().now() + dt);
      const bool exposed = stepAndExpose(sim, dt);
      ASSERT_TRUE(localizer.recordPose(sim.clock().now(), bodyPose(sim)));
      const std::uint64_t frames = localizer.framesProcessed();
      const auto deadline = Clock::now() + std::chrono::seconds(20);
      do {
        progress = localizer.poll(clock.now(), fix);
      } while (exposed && progress == Progress::kRunning && localizer.framesProcessed() == frames &&
               Clock::now() < deadline);
      ASSERT_TRUE(!exposed || progress != Progress::kRunning ||
                  localizer.framesProcessed() > frames)
          << "the worker did not process a frame within 20 s";
    }
    EXPECT_EQ(localizer.droppedPoses(), 0u);
    EXPECT_EQ(localizer.refusedPoses(), 0u);
    EXPECT_EQ(localizer.framesProcessed(), reference.framesProcessed());
    EXPECT_EQ(localizer.framesWithoutPose(), 0u);
    EXPECT_EQ(localizer.fitsAttempted(), reference.fitsAttempted());
    EXPECT_EQ(localizer.latestFit().status, reference.latestFit().status);
    sim.camera().close();
  }
  ASSERT_EQ(progress, Progress::kSucceeded) << fix.failure;
  // The same frames, poses and fits, but not always the same bits: most
  // runs agree exactly, some differ by up to 1.5 mm (seen here; which step
  // is not bit-reproducible on another thread is not traced: the detector
  // runs its own thread pool). The bound is a tenth of the docking tree's
  // attach tolerance (5 cm).
  const auto close = [](const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    return (a.translation() - b.translation()).norm() < 5e-3 &&
           Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() < 1e-3;
  };
  EXPECT_TRUE(close(fix.attach, reference_fix.attach)) << fix.attach.matrix() << "\nreference\n"
                                                       << reference_fix.attach.matrix();
  ASSERT_EQ(fix.probes.size(), reference_fix.probes.size());
  for (std::size_t i = 0; i < fix.probes.size(); ++i) {
    EXPECT_TRUE(close(fix.probes[i], reference_fix.probes[i])) << "probe " << i;
  }
}

/// A camera whose grab blocks until the test lets it return (no frame).
class HeldCamera final : public drivers::CameraDevice {
 public:
  bool grab(drivers::CameraFrame&) override {
    std::unique_lock<std::mutex> lock(mutex_);
    ++grabs_;
    changed_.notify_all();
    changed_.wait(lock, [this] { return released_; });
    return false;
  }
  void awaitGrab() {
    std::unique_lock<std::mutex> lock(mutex_);
    ASSERT_TRUE(changed_.wait_for(lock, std::chrono::seconds(20), [this] { return grabs_ > 0; }));
  }
  void release() {
    const std::lock_guard<std::mutex> lock(mutex_);
    released_ = true;
    changed_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  int grabs_ = 0;
  bool released_ = false;
};

TEST(ThreadedStructureLocalizer, ControlThreadCallsNeverWaitForABlockedGrab) {
  World& w = world();
  HeldCamera camera;
  SharedClock clock;
  clock.set(1.0);
  ThreadedStructureLocalizer localizer(w.localizer, camera, clock, {8, 0.05, 0.02});
  StructureFix fix;
  EXPECT_EQ(localizer.poll(1.0, fix), Progress::kFailed) << "poll before start";
  localizer.start(1.0);
  camera.awaitGrab();
  // The worker is inside grab() now: everything the control thread calls
  // returns, and the poses beyond the queue's capacity are dropped, not waited for.
  EXPECT_EQ(localizer.poll(1.0, fix), Progress::kRunning);
  int accepted = 0;
  for (int i = 0; i < 20; ++i) {
    accepted += localizer.recordPose(1.0 + 0.01 * i, Eigen::Isometry3d::Identity()) ? 1 : 0;
  }
  EXPECT_EQ(accepted, 8);
  EXPECT_EQ(localizer.droppedPoses(), 12u);
  EXPECT_EQ(localizer.poll(1.1, fix), Progress::kRunning);
  camera.release();
}

TEST(ThreadedStructureLocalizer, RejectsBadLimits) {
  HeldCamera camera;
  SharedClock clock;
  EXPECT_THROW(ThreadedStructureLocalizer(world().localizer, camera, clock, {7, 0.05, 0.02}),
               std::invalid_argument);
  EXPECT_THROW(ThreadedStructureLocalizer(world().localizer, camera, clock, {8, -1.0, 0.02}),
               std::invalid_argument);
}

}  // namespace
}  // namespace uvms::mission
