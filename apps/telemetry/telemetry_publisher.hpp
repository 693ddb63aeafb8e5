#pragma once

// The telemetry publisher of the vehicle binary: the control tick hands it
// fixed-size samples, a worker thread encodes them as LCM messages, publishes
// them on the configured URL and writes every one of them to the mission log
// (lcm::LogFile format), flushing the file at least every flush_period of real
// time so that a killed process loses at most that much, and syncing it to
// the disk (fdatasync) at least every sync_period so that a power loss loses
// at most that much. A failed write, flush or sync is counted (log_errors);
// the first one is kept as a message naming the file and the errno
// (logError()) and sent as a mission `error` event on the live channel.
//
// The producer side (publish*) is noexcept, allocation-free and never waits:
// a sample that is not due at its group's rate is skipped, a sample that
// finds the queue full is dropped and counted. Periodic channels must each be
// published from one thread (their rate state is not shared); event channels
// may be published from any thread.

#include <array>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "apps/telemetry/telemetry_config.hpp"
#include "apps/telemetry/telemetry_payload.hpp"
#include "libuvms/common/bounded_queue.hpp"

namespace lcm {
class LCM;
class LogFile;
}  // namespace lcm

namespace uvms {

/// What happened to one published sample.
enum class PublishStatus {
  kQueued,       // accepted; the worker will publish and log it
  kNotDue,       // skipped: its group's rate was not due (or the group is off)
  kDropped,      // refused: the queue was full
  kInvalidTime,  // refused: the time stamp was not finite
  kStopped,      // refused: the publisher was stopped
};

/// Who drains the queue: a worker thread (the vehicle binary), or the caller
/// through processPending() (single-threaded tools and deterministic tests).
enum class TelemetryWorker { kThread, kManual };

/// Queues samples from the control tick; publishes and logs them elsewhere.
class TelemetryPublisher {
 public:
  /// Opens the LCM URL and creates the log file (which must not exist), and
  /// starts the worker. Throws TelemetryError when either fails.
  explicit TelemetryPublisher(const TelemetryConfig& config,
                              TelemetryWorker worker = TelemetryWorker::kThread);
  /// Stops: everything queued is written and the log is closed.
  ~TelemetryPublisher();

  TelemetryPublisher(const TelemetryPublisher&) = delete;
  TelemetryPublisher& operator=(const TelemetryPublisher&) = delete;

  /// The mission log being written (print it at start and at the end).
  const std::string& logPath() const noexcept { return log_path_; }
  /// The full LCM channel name: prefix + suffix.
  std::string channelName(TelemetryChannel channel) const;

  /// Periodic samples at time `now` [s] of the injected clock.
  PublishStatus publish(double now, const VehicleStateSample& sample) noexcept;
  PublishStatus publish(double now, const JointStateSample& sample) noexcept;
  PublishStatus publish(double now, const ToolPosesSample& sample) noexcept;
  PublishStatus publish(double now, const TaskStatusSample& sample) noexcept;
  PublishStatus publish(double now, const FtWrenchSample& sample) noexcept;
  PublishStatus publish(double now, const AdmittanceSample& sample) noexcept;
  PublishStatus publish(double now, const VehicleControlSample& sample) noexcept;
  PublishStatus publish(double now, const ContactDetectorSample& sample) noexcept;
  PublishStatus publish(double now, const MissionPhaseSample& sample) noexcept;
  /// Event samples: always queued (never rate-limited).
  PublishStatus publish(double now, const BtEventSample& sample) noexcept;
  PublishStatus publish(double now, const MissionEventSample& sample) noexcept;
  PublishStatus publish(double now, const MarkerDetectionsSample& sample) noexcept;
  PublishStatus publish(double now, const CylinderFitSample& sample) noexcept;
  PublishStatus publish(double now, const CpReadingSample& sample) noexcept;
  PublishStatus publish(double now, const DeviceHealthSample& sample) noexcept;

  /// One behaviour-tree node status change at `time` [s] (BtTelemetryObserver
  /// calls it for a uvms::bt::Tree). Status names are IDLE, RUNNING, SUCCESS,
  /// FAILURE; `halted` marks RUNNING -> IDLE by a halt. Text is truncated to
  /// the sample's capacity.
  PublishStatus publishBtEvent(double time, std::string_view node_path,
                               std::string_view previous_status, std::string_view new_status,
                               bool halted = false) noexcept;
  /// A mission event (see tools/lcmtypes/mission_event_t.lcm for the kinds).
  PublishStatus publishMissionEvent(double now, MissionEventKind kind, std::string_view phase,
                                    int probe_point_index, std::string_view text) noexcept;
  /// The publisher's counters, at the `stats` group rate (call every tick).
  PublishStatus publishStats(double now) noexcept;

  /// Manual mode only: encodes, publishes and logs everything queued, on the
  /// calling thread; returns the number of samples handled. Throws
  /// std::logic_error with a worker thread.
  std::size_t processPending();
  /// Waits until everything queued before the call is written and the log
  /// flushed and synced. Never call it from the control tick.
  void flush();
  /// Waits, when the queue is more than half full, until the worker has
  /// drained it to half (manual mode: drains it here): a producer whose time
  /// is virtual (the simulator's lock-step loop, many times faster than real
  /// time) keeps every sample when the disk stalls the worker, instead of
  /// dropping it. Asks for no extra flush or sync: a stalled disk is not
  /// made to sync more often. Never call it from the vehicle's control tick.
  void awaitRoom();
  /// Writes everything queued, flushes and closes the log, ends the worker.
  /// Later publish calls return kStopped. Idempotent.
  void stop();

  /// A snapshot of the counters.
  TelemetryStats stats() const noexcept;
  /// The first failure of the log file ("telemetry: cannot write the log
  /// PATH: strerror (errno N)"); empty while there has been none.
  std::string logError() const;

 private:
  template <typename Sample>
  PublishStatus enqueue(double now, const Sample& sample) noexcept;
  bool due(TelemetryChannel channel, double now) noexcept;
  std::size_t drain();
  void writeEvent(const QueuedSample& sample);
  bool flushLog();
  void syncLog();
  void logFailed(const char* action, int error_number);
  void workerLoop();

  struct Counter {
    std::atomic<std::uint64_t> value{0};
    void add() noexcept { value.fetch_add(1, std::memory_order_relaxed); }
    std::uint64_t get() const noexcept { return value.load(std::memory_order_relaxed); }
  };

  const TelemetryConfig config_;
  const TelemetryWorker worker_mode_;
  std::string log_path_;
  std::array<std::string, kTelemetryChannelCount> channel_names_;
  std::array<double, kTelemetryChannelCount> next_due_{};
  std::array<double, kTelemetryChannelCount> period_{};

  BoundedQueue<QueuedSample> queue_;
  std::unique_ptr<lcm::LCM> lcm_;
  std::unique_ptr<lcm::LogFile> log_;

  // Worker-side state (only the worker, or processPending's caller, uses it).
  QueuedSample scratch_sample_;
  std::int64_t last_utime_ = 0;  ///< of the latest sample written [us]
  std::vector<std::uint8_t> buffer_;

  std::atomic<bool> accepting_{true};
  Counter enqueued_, dropped_, not_due_, invalid_, written_, published_, publish_errors_,
      log_errors_, flushes_, syncs_;
  std::atomic<std::uint64_t> durable_{0};
  std::atomic<std::uint64_t> synced_{0};

  mutable std::mutex error_mutex_;
  std::string log_error_;  ///< the first failure of the log file (error_mutex_)

  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable flushed_;
  std::uint64_t flush_requested_ = 0;
  std::uint64_t flush_completed_ = 0;
  bool stop_requested_ = false;
  bool stopped_ = false;
  std::thread worker_;
};

}  // namespace uvms
