// ThreadedStructureLocalizer: the camera localizer on the vision worker.
// What matters is that it gives the lock-step localizer's answer on the
// same frames and poses (frame for frame, fit for fit), that the control
// thread's calls never wait for the worker, however long a grab takes, and
// that the camera's health follows the frames in every phase, failing a
// localization whose camera goes silent. Time is the test's (SharedClock);
// the test waits for the worker only with real-time deadlines.

#include "mission/runtime/threaded_structure_localizer.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include <gtest/gtest.h>

#include "drivers/sim/sim_camera.hpp"
#include "tests/mission/runtime/localizer_world.hpp"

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

using testing::bodyPose;
using testing::stepAndExpose;
using testing::world;
using World = testing::LocalizerWorld;

TEST(ThreadedStructureLocalizer, GivesTheLockStepLocalizersFixOnTheSameFrames) {
  World& w = world();
  const double dt = 1.0 / w.config.control_rate;

  // The reference: the lock-step localizer on its own, identical world,
  // polled as the worker polls it: once per frame, right after it.
  drivers::sim::Simulator reference_sim(w.model, w.plant, w.scenario);
  CameraStructureLocalizer reference(
      w.localizer,
      [&](drivers::CameraFrame& frame) { return reference_sim.camera().tryGrab(frame); },
      [&] { return reference_sim.camera().newestExposure(); }, w.plant.camera_frame_timeout,
      reference_sim.clock());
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
    ThreadedStructureLocalizer localizer(w.localizer, sim.camera(), w.plant.camera_frame_timeout,
                                         clock);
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
  // A camera timeout beyond the test: only the worker's silence is seen.
  ThreadedStructureLocalizer localizer(w.localizer, camera, 1e3, clock, {8, 0.05, 0.02});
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
  // A camera that stays silent: past the collection's limit and the grace,
  // the localization fails on the control thread, naming the worker.
  const double limit = 1.0 + w.localizer.collection.max_duration + 2.0;
  EXPECT_EQ(localizer.poll(limit - 0.01, fix), Progress::kRunning);
  EXPECT_EQ(localizer.poll(limit + 0.01, fix), Progress::kFailed);
  EXPECT_NE(fix.failure.find("no answer from the vision worker"), std::string::npos) << fix.failure;
  camera.release();
}

TEST(ThreadedStructureLocalizer, ABlockedGrabOnASilentCameraFailsTheLocalizationNamingTheCamera) {
  World& w = world();
  HeldCamera camera;
  SharedClock clock;
  clock.set(1.0);
  ThreadedStructureLocalizer localizer(w.localizer, camera, 0.5, clock, {8, 0.05, 0.02});
  localizer.start(1.0);
  camera.awaitGrab();
  StructureFix fix;
  EXPECT_EQ(localizer.poll(1.5, fix), Progress::kRunning);
  // The worker is still inside grab(): the control thread decides.
  EXPECT_EQ(localizer.poll(1.51, fix), Progress::kFailed);
  EXPECT_EQ(fix.failure.rfind("camera: no frame within its timeout", 0), 0u) << fix.failure;
  EXPECT_EQ(localizer.camera().health().state, drivers::DeviceState::kStarting)
      << "never a frame: starting, though the localization gave up on it";
  camera.release();
}

/// Waits (real time, bounded) until the worker has taken the frame that
/// arrived at `time` on the test's clock.
void awaitArrival(const ThreadedStructureLocalizer& localizer, double time) {
  const auto deadline = Clock::now() + std::chrono::seconds(20);
  while (localizer.camera().health().last_feedback < time && Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_EQ(localizer.camera().health().last_feedback, time)
      << "the worker did not take the frame within 20 s";
}

TEST(ThreadedStructureLocalizer, IdleWorkerKeepsTheCameraOkWhileFramesArriveAndFaultsAfter) {
  World& w = world();
  drivers::sim::SimCamera camera(w.plant.camera, w.scenario.structure, w.scenario.camera);
  SharedClock clock;
  clock.set(1.0);
  ThreadedStructureLocalizer localizer(w.localizer, camera, 0.5, clock, {8, 0.05, 0.02});
  EXPECT_STREQ(localizer.camera().name(), "camera");
  EXPECT_EQ(localizer.camera().health().state, drivers::DeviceState::kStarting);
  for (int i = 1; i <= 10; ++i) {
    const double t = 1.0 + 0.1 * i;
    // Four poses a frame into a queue of eight: it never fills only if the
    // idle worker drains it after every grab.
    for (int k = 3; k >= 0; --k) {
      ASSERT_TRUE(localizer.recordPose(t - 0.01 * k, Eigen::Isometry3d::Identity()));
    }
    clock.set(t);
    camera.expose(t, Eigen::Isometry3d::Identity());
    awaitArrival(localizer, t);
    EXPECT_EQ(localizer.camera().health().state, drivers::DeviceState::kOk);
  }
  EXPECT_EQ(localizer.droppedPoses(), 0u);
  EXPECT_EQ(localizer.refusedPoses(), 0u);
  clock.set(2.5);
  EXPECT_EQ(localizer.camera().health().state, drivers::DeviceState::kOk);
  clock.set(2.51);
  const drivers::DeviceHealth health = localizer.camera().health();
  EXPECT_EQ(health.state, drivers::DeviceState::kFault);
  EXPECT_STREQ(health.reason, "no camera frame within its timeout");
  camera.close();
}

TEST(ThreadedStructureLocalizer, ALocalizationWhoseCameraGoesSilentFailsNamingTheCamera) {
  World& w = world();
  const double dt = 1.0 / w.config.control_rate;
  drivers::sim::Scenario scenario = w.scenario;
  drivers::sim::Fault dropout;
  dropout.device = drivers::sim::SimDevice::kCamera;
  dropout.start = 0.95;  // the last frame is the one at 0.9 s
  scenario.faults.push_back(dropout);
  drivers::sim::Simulator sim(w.model, w.plant, scenario);
  SharedClock clock;
  clock.set(sim.clock().now());
  StructureFix fix;
  Progress progress = Progress::kRunning;
  {
    ThreadedStructureLocalizer localizer(w.localizer, sim.camera(), w.plant.camera_frame_timeout,
                                         clock);
    localizer.start(clock.now());
    while (progress == Progress::kRunning && sim.clock().now() < 10.0) {
      clock.set(sim.clock().now() + dt);
      const bool exposed = stepAndExpose(sim, dt);
      ASSERT_TRUE(localizer.recordPose(sim.clock().now(), bodyPose(sim)));
      if (exposed) {
        awaitArrival(localizer, clock.now());
      }
      progress = localizer.poll(clock.now(), fix);
    }
    EXPECT_EQ(localizer.camera().health().state, drivers::DeviceState::kFault);
    sim.camera().close();
  }
  ASSERT_EQ(progress, Progress::kFailed);
  EXPECT_NE(fix.failure.find("camera: no frame within its timeout"), std::string::npos)
      << fix.failure;
  // At the first poll a timeout after the last frame: long before the
  // collection's minimum, so no fit on the frames from before the loss.
  EXPECT_GE(clock.now(), 0.9 + w.plant.camera_frame_timeout - 1e-6);
  EXPECT_LT(clock.now(), 0.9 + w.plant.camera_frame_timeout + 2.0 * dt);
  EXPECT_LT(clock.now(), w.localizer.collection.min_duration);
}

TEST(ThreadedStructureLocalizer, RejectsBadLimits) {
  HeldCamera camera;
  SharedClock clock;
  EXPECT_THROW(ThreadedStructureLocalizer(world().localizer, camera, 1.0, clock, {7, 0.05, 0.02}),
               std::invalid_argument);
  EXPECT_THROW(ThreadedStructureLocalizer(world().localizer, camera, 1.0, clock, {8, -1.0, 0.02}),
               std::invalid_argument);
  EXPECT_THROW(
      ThreadedStructureLocalizer(world().localizer, camera, 1.0, clock, {8, 0.05, 0.02, 0.0}),
      std::invalid_argument);
  EXPECT_THROW(ThreadedStructureLocalizer(world().localizer, camera, 0.0, clock),
               std::invalid_argument);
}

}  // namespace
}  // namespace uvms::mission
