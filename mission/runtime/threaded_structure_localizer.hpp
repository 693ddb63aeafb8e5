#pragma once

// The vehicle's structure localizer: the camera localizer
// (CameraStructureLocalizer: AprilTag detection, the marker map, the Ceres
// cylinder fit) run on a vision worker thread, so that the control thread
// never grabs a frame, detects a tag or fits the structure. What crosses
// between the threads:
//  * poses, control thread -> worker: a lock-free BoundedQueue that the
//    control tick fills without waiting (a full queue drops and counts);
//  * start requests and results, tree tick <-> worker: a one-slot mailbox
//    under a mutex that the worker holds only to copy, and that poll() only
//    try-locks (a busy mailbox is read at the next tree tick).
// The worker grabs every frame the camera delivers, localizing or not: the
// arrival of each is the camera's health (CameraHealth, camera()), so a lost
// camera is seen in every phase. An idle worker drops its frames at once
// (no tag detection) and drains the poses after each grab, so the pose
// history holds the recent past when a localization starts. While a
// localization runs, the worker drains the poses up to each frame's
// exposure time (waiting up to `pose_wait` for the control tick to deliver
// them), so that the frame is placed with the pose of its exposure. The
// observations (frames, markers, fits) are the control thread's copies,
// updated in poll().

#include <array>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <Eigen/Geometry>

#include "drivers/interfaces/camera_device.hpp"
#include "libuvms/common/bounded_queue.hpp"
#include "libuvms/common/clock.hpp"
#include "mission/runtime/camera_structure_localizer.hpp"
#include "mission/runtime/localizer_observations.hpp"
#include "mission/runtime/structure_localizer.hpp"

namespace uvms::mission {

/// How the worker waits for its inputs.
struct VisionWorkerLimits {
  /// Poses in flight from the control tick to the worker (a power of two):
  /// 512 is 5 s at 100 Hz, far more than a frame's processing takes.
  std::size_t pose_queue = 512;
  /// [s] How long a grabbed frame waits for the pose of its exposure time.
  double pose_wait = 0.05;
  /// [s] How long the worker waits after a grab that returned no frame (a
  /// camera that has ended answers at once: the worker must not spin on it).
  double idle_period = 0.02;
  /// [s] How long past the collection's max_duration poll() waits for the
  /// worker's verdict before failing the localization itself (a silent
  /// camera blocks the worker in its grab, so it cannot decide).
  double answer_grace = 2.0;
};

/// StructureLocalizer and LocalizerObservations over a camera, on a worker thread.
class ThreadedStructureLocalizer final : public StructureLocalizer, public LocalizerObservations {
 public:
  /// Starts the worker. `camera` is grabbed on the worker only and its
  /// grab() must return within a bounded time (a frame period or its
  /// timeout); `frame_timeout` [s] is the camera's (CameraSourceConfig);
  /// `clock` is the mission's clock (read on both threads). Both must
  /// outlive the localizer. Throws std::invalid_argument on a bad
  /// configuration.
  ThreadedStructureLocalizer(const LocalizerConfig& config, drivers::CameraDevice& camera,
                             double frame_timeout, const Clock& clock,
                             const VisionWorkerLimits& limits = {});
  /// Stops the worker and waits for it: for at most one grab, so for ever
  /// if the camera's grab never returns (docs/camera.md: OpenCV's
  /// GStreamer capture has no timeout).
  ~ThreadedStructureLocalizer() override;
  ThreadedStructureLocalizer(const ThreadedStructureLocalizer&) = delete;
  ThreadedStructureLocalizer& operator=(const ThreadedStructureLocalizer&) = delete;

  /// Hands the pose to the worker; false (counted as dropped) when the
  /// queue is full. Allocation-free, never waits.
  [[nodiscard]] bool recordPose(double stamp,
                                const Eigen::Isometry3d& world_T_body) noexcept override;
  void start(double now) override;
  /// The worker's latest progress for the latest start(): kRunning until
  /// the worker has answered; kFailed at once when the camera has been
  /// silent for longer than its timeout (the worker may be blocked in its
  /// grab), and when the worker has not answered within the collection's
  /// max_duration plus answer_grace. Never waits for the worker.
  Progress poll(double now, StructureFix& fix) override;
  /// The frames' arrival at the worker's grabs; lock-free, any thread.
  const CameraHealth& camera() const noexcept override { return localizer_.camera(); }

  // LocalizerObservations (the copies taken by poll())
  std::uint64_t framesProcessed() const noexcept override { return latest_.frames_processed; }
  const std::vector<DetectedMarker>& latestMarkers() const noexcept override {
    return latest_.markers;
  }
  std::uint64_t fitsAttempted() const noexcept override { return latest_.fits_attempted; }
  const CylinderFit& latestFit() const noexcept override { return latest_.fit; }

  /// Poses the queue could not take, and poses the worker's history refused
  /// (not finite, not a rotation, not after the previous one).
  std::uint64_t droppedPoses() const noexcept { return dropped_poses_.load(); }
  std::uint64_t refusedPoses() const noexcept { return refused_poses_.load(); }
  /// Grabs that returned no frame (camera ended or failed).
  std::uint64_t failedGrabs() const noexcept { return failed_grabs_.load(); }
  /// Frames whose exposure time was past every pose received within pose_wait.
  std::uint64_t framesWithoutPose() const noexcept { return frames_without_pose_.load(); }

 private:
  // Plain numbers: the queue copies its values in noexcept code, which
  // Eigen's types do not promise.
  struct StampedPose {
    double stamp = 0.0;
    std::array<double, 12> rotation_translation{};  // column-major 3x4 [R | p]
  };
  /// The worker's answer to one start().
  struct Result {
    std::uint64_t generation = 0;
    Progress progress = Progress::kRunning;
    StructureFix fix;
    std::uint64_t frames_processed = 0;
    std::vector<DetectedMarker> markers;
    std::uint64_t fits_attempted = 0;
    CylinderFit fit;
  };

  void run() noexcept;
  void work();
  bool grabFrame(drivers::CameraFrame& frame);
  void awaitPose(double stamp);
  bool handOver(drivers::CameraFrame& frame);
  void drainPoses() noexcept;
  void publish(std::uint64_t generation, Progress progress, StructureFix& fix);

  drivers::CameraDevice& camera_;
  const Clock& clock_;
  VisionWorkerLimits limits_;
  double deadline_;  // [s] after start(): max_duration + answer_grace
  BoundedQueue<StampedPose> poses_;
  // [s] clock time of the newest frame's arrival (negative: none yet),
  // written by the worker, read by camera() on any thread.
  std::atomic<double> newest_frame_{-1.0};
  // Worker-only state, but for the localizer's camera().
  CameraStructureLocalizer localizer_;
  double newest_pose_ = -1.0;
  drivers::CameraFrame frame_;
  bool has_frame_ = false;

  std::mutex mutex_;
  bool stop_ = false;               // guarded by mutex_
  std::optional<double> start_at_;  // guarded by mutex_
  std::uint64_t started_ = 0;       // start() calls, guarded by mutex_
  std::optional<Result> mailbox_;   // guarded by mutex_
  std::string worker_failure_;      // guarded by mutex_: why the worker ended early

  // Control-thread state: the latest answer taken from the mailbox.
  std::uint64_t requested_ = 0;
  double start_time_ = 0.0;
  Result latest_;

  std::atomic<std::uint64_t> dropped_poses_{0};
  std::atomic<std::uint64_t> refused_poses_{0};
  std::atomic<std::uint64_t> failed_grabs_{0};
  std::atomic<std::uint64_t> frames_without_pose_{0};
  std::thread worker_;  // last: started once everything above exists
};

}  // namespace uvms::mission
