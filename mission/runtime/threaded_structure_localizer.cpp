#include "mission/runtime/threaded_structure_localizer.hpp"

#include <chrono>
#include <exception>
#include <stdexcept>
#include <string>
#include <utility>

#include "libuvms/common/thread_name.hpp"

namespace uvms::mission {
namespace {

std::chrono::duration<double> seconds(double s) {
  return std::chrono::duration<double>(s);
}

}  // namespace

ThreadedStructureLocalizer::ThreadedStructureLocalizer(const LocalizerConfig& config,
                                                       drivers::CameraDevice& camera,
                                                       double frame_timeout, const Clock& clock,
                                                       const VisionWorkerLimits& limits)
    : camera_(camera),
      clock_(clock),
      limits_(limits),
      deadline_(config.collection.max_duration + limits.answer_grace),
      poses_(limits.pose_queue),
      localizer_(
          config, [this](drivers::CameraFrame& frame) { return handOver(frame); },
          [this] { return newest_frame_.load(std::memory_order_acquire); }, frame_timeout, clock) {
  if (!(limits.pose_wait >= 0.0) || !(limits.idle_period > 0.0) || !(limits.answer_grace > 0.0)) {
    throw std::invalid_argument(
        "ThreadedStructureLocalizer: pose_wait must be >= 0, idle_period and answer_grace > 0");
  }
  worker_ = std::thread([this] { run(); });
}

ThreadedStructureLocalizer::~ThreadedStructureLocalizer() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  worker_.join();
}

bool ThreadedStructureLocalizer::recordPose(double stamp,
                                            const Eigen::Isometry3d& world_T_body) noexcept {
  StampedPose pose;
  pose.stamp = stamp;
  Eigen::Map<Eigen::Matrix<double, 3, 4>>(pose.rotation_translation.data()) =
      world_T_body.matrix().topRows<3>();
  if (poses_.tryPush(pose)) {
    return true;
  }
  dropped_poses_.fetch_add(1, std::memory_order_relaxed);
  return false;
}

void ThreadedStructureLocalizer::start(double now) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    start_at_ = now;
    requested_ = ++started_;
    mailbox_.reset();
  }
  start_time_ = now;
  // In place: CpProbe holds a reference to the fit.
  latest_ = Result{};
  latest_.generation = requested_;
}

Progress ThreadedStructureLocalizer::poll(double now, StructureFix& fix) {
  if (requested_ == 0) {
    fix = StructureFix{};
    fix.failure = "localization was not started";
    return Progress::kFailed;
  }
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (lock.owns_lock() && !worker_failure_.empty()) {
    latest_.progress = Progress::kFailed;
    latest_.fix = StructureFix{};
    latest_.fix.failure = worker_failure_;
  } else if (lock.owns_lock() && mailbox_ && mailbox_->generation == requested_) {
    latest_ = std::move(*mailbox_);
    mailbox_.reset();
  }
  if (lock.owns_lock()) {
    lock.unlock();
  }
  // The worker decides at its frames; with no frame (a camera that went
  // silent blocks the worker in its grab) it cannot, and the tree must not
  // wait for it: a camera silent beyond its timeout fails the localization
  // here, and so does a worker without an answer past the collection's
  // limit and the grace.
  if (latest_.progress == Progress::kRunning && camera().silent(start_time_, now)) {
    latest_.progress = Progress::kFailed;
    latest_.fix = StructureFix{};
    latest_.fix.failure = camera().silenceReason(start_time_, now) + " (" +
                          std::to_string(latest_.frames_processed) + " frames processed, " +
                          std::to_string(failed_grabs_.load()) + " failed grabs)";
  }
  if (latest_.progress == Progress::kRunning && now - start_time_ > deadline_) {
    latest_.progress = Progress::kFailed;
    latest_.fix = StructureFix{};
    latest_.fix.failure = "no answer from the vision worker " + std::to_string(now - start_time_) +
                          " s after the start (" + std::to_string(latest_.frames_processed) +
                          " frames processed, " + std::to_string(failed_grabs_.load()) +
                          " failed grabs): the camera is silent or too slow";
  }
  if (latest_.progress != Progress::kRunning) {
    fix = latest_.fix;
  }
  return latest_.progress;
}

void ThreadedStructureLocalizer::run() noexcept {
  nameThisThread("uvms-vision");
  try {
    work();
  } catch (const std::exception& e) {
    const std::lock_guard<std::mutex> lock(mutex_);
    worker_failure_ = std::string("the vision worker stopped: ") + e.what();
  }
}

void ThreadedStructureLocalizer::work() {
  std::uint64_t generation = 0;
  bool running = false;
  for (;;) {
    // Every frame is grabbed, idle or not (its arrival is the camera's
    // health), and first, so that the localizer's time (its collection
    // windows) is the time the frame was ready, and a frame that arrives
    // with a start request belongs to that localization.
    has_frame_ = grabFrame(frame_);
    std::optional<double> start_at;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (stop_) {
        return;
      }
      if (start_at_) {
        start_at = start_at_;
        start_at_.reset();
        generation = started_;
      }
    }
    drainPoses();
    if (start_at) {
      localizer_.start(*start_at);
      running = true;
    }
    if (!running) {
      continue;  // idle: the frame is dropped undetected
    }
    if (has_frame_) {
      awaitPose(frame_.stamp);
    }
    StructureFix fix;
    const Progress progress = localizer_.poll(clock_.now(), fix);
    publish(generation, progress, fix);
    running = progress == Progress::kRunning;
  }
}

bool ThreadedStructureLocalizer::handOver(drivers::CameraFrame& frame) {
  if (!has_frame_) {
    return false;
  }
  std::swap(frame, frame_);
  has_frame_ = false;
  return true;
}

bool ThreadedStructureLocalizer::grabFrame(drivers::CameraFrame& frame) {
  if (!camera_.grab(frame)) {
    failed_grabs_.fetch_add(1, std::memory_order_relaxed);
    // A camera that has ended answers at once: do not spin on it.
    std::this_thread::sleep_for(seconds(limits_.idle_period));
    return false;
  }
  newest_frame_.store(clock_.now(), std::memory_order_release);
  return true;
}

void ThreadedStructureLocalizer::awaitPose(double stamp) {
  const double give_up = clock_.now() + limits_.pose_wait;
  drainPoses();
  while (newest_pose_ < stamp && clock_.now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    drainPoses();
  }
  if (newest_pose_ < stamp) {
    frames_without_pose_.fetch_add(1, std::memory_order_relaxed);
  }
}

void ThreadedStructureLocalizer::drainPoses() noexcept {
  StampedPose pose;
  while (poses_.tryPop(pose)) {
    Eigen::Isometry3d world_T_body = Eigen::Isometry3d::Identity();
    world_T_body.matrix().topRows<3>() =
        Eigen::Map<const Eigen::Matrix<double, 3, 4>>(pose.rotation_translation.data());
    if (localizer_.recordPose(pose.stamp, world_T_body)) {
      newest_pose_ = pose.stamp;
    } else {
      refused_poses_.fetch_add(1, std::memory_order_relaxed);
    }
  }
}

void ThreadedStructureLocalizer::publish(std::uint64_t generation, Progress progress,
                                         StructureFix& fix) {
  Result result{generation,
                progress,
                std::move(fix),
                localizer_.framesProcessed(),
                localizer_.latestMarkers(),
                localizer_.fitsAttempted(),
                localizer_.latestFit()};
  const std::lock_guard<std::mutex> lock(mutex_);
  // A newer start() than this result's: the result is stale, drop it.
  if (generation == started_) {
    mailbox_ = std::move(result);
  }
}

}  // namespace uvms::mission
