#include "apps/telemetry/telemetry_publisher.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <unistd.h>

#include <lcm/lcm-cpp.hpp>

#include "apps/telemetry/lcm_messages.hpp"
#include "apps/telemetry/telemetry_error.hpp"
#include "libuvms/common/thread_name.hpp"

namespace uvms {
namespace {

// A sample is due when `now` is within this of its due time, so that a tick
// clock accumulating 0.01 s steps (0.01 + 0.01 != 0.02 in binary) does not
// skip every other sample of a group running at the tick rate.
constexpr double kRateSlack = 1e-6;  // [s]
// Beyond this the microsecond stamp would not fit an int64.
constexpr double kLargestTime = 9.0e12;  // [s]
// Longest real time the worker sleeps without looking at the queue.
constexpr double kLongestWorkerWait = 0.01;  // [s]

void validate(const TelemetryConfig& config) {
  if (config.log_path.empty()) {
    throw TelemetryError("telemetry: no log path given (see nextLogPath)");
  }
  if (!(config.flush_period > 0.0) || !std::isfinite(config.flush_period)) {
    throw TelemetryError("telemetry: flush_period must be a positive number of seconds");
  }
  if (!(config.sync_period > 0.0) || !std::isfinite(config.sync_period)) {
    throw TelemetryError("telemetry: sync_period must be a positive number of seconds");
  }
  for (std::size_t g = 0; g < config.rates.size(); ++g) {
    const double rate = config.rates[g];
    if (!(rate >= 0.0) || !std::isfinite(rate)) {
      throw TelemetryError("telemetry: rate of group " +
                           std::string(telemetryGroupName(static_cast<TelemetryGroup>(g))) +
                           " must be a finite number >= 0 Hz");
    }
  }
  const std::size_t capacity = config.queue_capacity;
  if (capacity < 2 || (capacity & (capacity - 1)) != 0) {
    throw TelemetryError("telemetry: queue_capacity must be a power of two >= 2");
  }
}

}  // namespace

TelemetryPublisher::TelemetryPublisher(const TelemetryConfig& config, TelemetryWorker worker)
    : config_((validate(config), config)),
      worker_mode_(worker),
      log_path_(config.log_path),
      queue_(config.queue_capacity) {
  for (std::size_t c = 0; c < kTelemetryChannelCount; ++c) {
    const auto channel = static_cast<TelemetryChannel>(c);
    channel_names_[c] = config_.channel_prefix + std::string(telemetryChannelSuffix(channel));
    const auto group = telemetryChannelGroup(channel);
    if (!group) {
      period_[c] = 0.0;
    } else {
      const double rate = config_.rate(*group);
      period_[c] = rate > 0.0 ? 1.0 / rate : std::numeric_limits<double>::infinity();
    }
    next_due_[c] = -std::numeric_limits<double>::infinity();
  }

  lcm_ = std::make_unique<lcm::LCM>(config_.url);
  if (!lcm_->good()) {
    throw TelemetryError("telemetry: cannot open LCM URL '" + config_.url + "'");
  }
  if (std::filesystem::exists(log_path_)) {
    throw TelemetryError("telemetry: log file " + log_path_ +
                         " already exists (a mission log is never overwritten)");
  }
  log_ = std::make_unique<lcm::LogFile>(log_path_, "w");
  if (!log_->good()) {
    throw TelemetryError("telemetry: cannot create log file " + log_path_);
  }
  buffer_.reserve(1 << 16);
  if (worker_mode_ == TelemetryWorker::kThread) {
    worker_ = std::thread([this] { workerLoop(); });
  }
}

TelemetryPublisher::~TelemetryPublisher() {
  stop();
}

std::string TelemetryPublisher::channelName(TelemetryChannel channel) const {
  return channel_names_[static_cast<std::size_t>(channel)];
}

bool TelemetryPublisher::due(TelemetryChannel channel, double now) noexcept {
  const auto c = static_cast<std::size_t>(channel);
  const double period = period_[c];
  if (period == 0.0) {
    return true;
  }
  if (std::isinf(period) || now < next_due_[c] - kRateSlack) {
    return false;
  }
  // Phase-locked to the first sample, so the mean rate is exact whatever the
  // tick rate; after a gap longer than one period the schedule restarts.
  next_due_[c] += period;
  if (next_due_[c] <= now) {
    next_due_[c] = now + period;
  }
  return true;
}

template <typename Sample>
PublishStatus TelemetryPublisher::enqueue(double now, const Sample& sample) noexcept {
  constexpr TelemetryChannel channel = channelOf<Sample>();
  if (!accepting_.load(std::memory_order_relaxed)) {
    return PublishStatus::kStopped;
  }
  if (!std::isfinite(now) || std::abs(now) > kLargestTime) {
    invalid_.add();
    return PublishStatus::kInvalidTime;
  }
  if (!due(channel, now)) {
    not_due_.add();
    return PublishStatus::kNotDue;
  }
  const QueuedSample queued{std::llround(now * 1e6),
                            TelemetryPayload(std::in_place_type<Sample>, sample)};
  if (!queue_.tryPush(queued)) {
    dropped_.add();
    return PublishStatus::kDropped;
  }
  enqueued_.add();
  return PublishStatus::kQueued;
}

PublishStatus TelemetryPublisher::publish(double now, const VehicleStateSample& s) noexcept {
  return enqueue(now, s);
}
PublishStatus TelemetryPublisher::publish(double now, const JointStateSample& s) noexcept {
  return enqueue(now, s);
}
PublishStatus TelemetryPublisher::publish(double now, const ToolPosesSample& s) noexcept {
  return enqueue(now, s);
}
PublishStatus TelemetryPublisher::publish(double now, const TaskStatusSample& s) noexcept {
  return enqueue(now, s);
}
PublishStatus TelemetryPublisher::publish(double now, const FtWrenchSample& s) noexcept {
  return enqueue(now, s);
}
PublishStatus TelemetryPublisher::publish(double now, const AdmittanceSample& s) noexcept {
  return enqueue(now, s);
}
PublishStatus TelemetryPublisher::publish(double now, const VehicleControlSample& s) noexcept {
  return enqueue(now, s);
}
PublishStatus TelemetryPublisher::publish(double now, const ContactDetectorSample& s) noexcept {
  return enqueue(now, s);
}
PublishStatus TelemetryPublisher::publish(double now, const MissionPhaseSample& s) noexcept {
  return enqueue(now, s);
}
PublishStatus TelemetryPublisher::publish(double now, const BtEventSample& s) noexcept {
  return enqueue(now, s);
}
PublishStatus TelemetryPublisher::publish(double now, const MissionEventSample& s) noexcept {
  return enqueue(now, s);
}
PublishStatus TelemetryPublisher::publish(double now, const MarkerDetectionsSample& s) noexcept {
  return enqueue(now, s);
}
PublishStatus TelemetryPublisher::publish(double now, const CylinderFitSample& s) noexcept {
  return enqueue(now, s);
}
PublishStatus TelemetryPublisher::publish(double now, const CpReadingSample& s) noexcept {
  return enqueue(now, s);
}
PublishStatus TelemetryPublisher::publish(double now, const DeviceHealthSample& s) noexcept {
  return enqueue(now, s);
}

PublishStatus TelemetryPublisher::publishBtEvent(double time, std::string_view node_path,
                                                 std::string_view previous_status,
                                                 std::string_view new_status,
                                                 bool halted) noexcept {
  BtEventSample sample;
  sample.node_path.assign(node_path);
  sample.previous_status.assign(previous_status);
  sample.new_status.assign(new_status);
  sample.halted = halted;
  return enqueue(time, sample);
}

PublishStatus TelemetryPublisher::publishMissionEvent(double now, MissionEventKind kind,
                                                      std::string_view phase, int probe_point_index,
                                                      std::string_view text) noexcept {
  MissionEventSample sample;
  sample.kind = kind;
  sample.phase.assign(phase);
  sample.probe_point_index = probe_point_index;
  sample.text.assign(text);
  return enqueue(now, sample);
}

PublishStatus TelemetryPublisher::publishStats(double now) noexcept {
  return enqueue(now, TelemetryStatsRequest{});
}

TelemetryStats TelemetryPublisher::stats() const noexcept {
  TelemetryStats s;
  s.enqueued = enqueued_.get();
  s.dropped = dropped_.get();
  s.not_due = not_due_.get();
  s.invalid = invalid_.get();
  s.written = written_.get();
  s.published = published_.get();
  s.publish_errors = publish_errors_.get();
  s.log_errors = log_errors_.get();
  s.flushes = flushes_.get();
  s.durable = durable_.load(std::memory_order_relaxed);
  s.syncs = syncs_.get();
  s.synced = synced_.load(std::memory_order_relaxed);
  return s;
}

std::string TelemetryPublisher::logError() const {
  std::lock_guard<std::mutex> lock(error_mutex_);
  return log_error_;
}

void TelemetryPublisher::logFailed(const char* action, int error_number) {
  log_errors_.add();
  std::string message;
  {
    std::lock_guard<std::mutex> lock(error_mutex_);
    if (!log_error_.empty()) {
      return;
    }
    log_error_ = "telemetry: cannot " + std::string(action) + " the log " + log_path_ + ": " +
                 std::strerror(error_number) + " (errno " + std::to_string(error_number) + ")";
    message = log_error_;
  }
  // Live, at least: the log itself may be what is failing. Only the first
  // failure, so a full disk does not turn every sample into an event.
  static_cast<void>(publishMissionEvent(static_cast<double>(last_utime_) * 1e-6,
                                        MissionEventKind::kError, "", 0, message));
}

void TelemetryPublisher::writeEvent(const QueuedSample& sample) {
  const std::string& channel = channel_names_[static_cast<std::size_t>(sample.channel())];
  last_utime_ = sample.utime;
  try {
    encodeSample(sample, stats(), buffer_);
  } catch (const std::exception&) {
    logFailed("encode an event for", EINVAL);
    return;
  }
  const auto size = static_cast<unsigned int>(buffer_.size());
  if (lcm_->publish(channel, buffer_.data(), size) == 0) {
    published_.add();
  } else {
    publish_errors_.add();
  }
  lcm::LogEvent event{};
  event.timestamp = sample.utime;
  event.channel = channel;
  event.datalen = static_cast<std::int32_t>(size);
  event.data = buffer_.data();
  errno = 0;
  if (log_->writeEvent(&event) == 0) {
    written_.add();
  } else {
    logFailed("write", errno != 0 ? errno : EIO);
  }
}

std::size_t TelemetryPublisher::drain() {
  std::size_t handled = 0;
  while (queue_.tryPop(scratch_sample_)) {
    writeEvent(scratch_sample_);
    ++handled;
  }
  return handled;
}

bool TelemetryPublisher::flushLog() {
  if (std::fflush(log_->getFilePtr()) != 0) {
    logFailed("flush", errno);
    return false;
  }
  flushes_.add();
  durable_.store(written_.get(), std::memory_order_relaxed);
  return true;
}

void TelemetryPublisher::syncLog() {
  const std::uint64_t written = written_.get();
  if (!flushLog()) {
    return;
  }
  // fdatasync: the data and the size, not the times (a log is appended).
  if (::fdatasync(::fileno(log_->getFilePtr())) != 0) {
    logFailed("sync", errno);
    return;
  }
  syncs_.add();
  synced_.store(written, std::memory_order_relaxed);
}

std::size_t TelemetryPublisher::processPending() {
  if (worker_mode_ != TelemetryWorker::kManual) {
    throw std::logic_error("TelemetryPublisher::processPending needs TelemetryWorker::kManual");
  }
  std::lock_guard<std::mutex> lock(mutex_);
  return stopped_ ? 0 : drain();
}

void TelemetryPublisher::workerLoop() {
  nameThisThread("uvms-telemetry");
  using SteadyClock = std::chrono::steady_clock;
  // The flush cadence is real time, not the injected mission clock: a kill
  // happens in real time, and a simulation may run many times faster.
  const auto flush_period = std::chrono::duration_cast<SteadyClock::duration>(
      std::chrono::duration<double>(config_.flush_period));
  const auto sync_period = std::chrono::duration_cast<SteadyClock::duration>(
      std::chrono::duration<double>(config_.sync_period));
  const auto wait = std::chrono::duration_cast<SteadyClock::duration>(
      std::chrono::duration<double>(std::min(config_.flush_period / 2.0, kLongestWorkerWait)));
  auto last_flush = SteadyClock::now();
  auto last_sync = last_flush;
  bool unflushed = false;
  bool unsynced = false;

  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait_for(lock, wait,
                   [this] { return stop_requested_ || flush_requested_ > flush_completed_; });
    const bool stopping = stop_requested_;
    const std::uint64_t ticket = flush_requested_;
    lock.unlock();

    const bool wrote = drain() > 0;
    unflushed = wrote || unflushed;
    unsynced = wrote || unsynced;
    const auto now = SteadyClock::now();
    const bool asked = ticket > flush_completed_;
    // A sync (on this thread, never the control tick's) flushes first.
    if (unsynced && (asked || stopping || now - last_sync >= sync_period)) {
      syncLog();
      unflushed = false;
      unsynced = false;
      last_flush = now;
      last_sync = now;
    } else if (unflushed && now - last_flush >= flush_period) {
      flushLog();
      unflushed = false;
      last_flush = now;
    }

    lock.lock();
    flush_completed_ = ticket;
    flushed_.notify_all();
    if (stopping) {
      return;
    }
  }
}

void TelemetryPublisher::flush() {
  if (worker_mode_ == TelemetryWorker::kManual) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!stopped_) {
      drain();
      syncLog();
    }
    return;
  }
  std::unique_lock<std::mutex> lock(mutex_);
  if (stop_requested_) {
    // stop() writes and flushes everything before it returns.
    return;
  }
  const std::uint64_t ticket = ++flush_requested_;
  wake_.notify_one();
  flushed_.wait(lock, [&] { return flush_completed_ >= ticket; });
}

void TelemetryPublisher::awaitRoom() {
  const auto roomy = [this] { return 2 * queue_.sizeApprox() <= queue_.capacity(); };
  if (roomy()) {
    return;
  }
  if (worker_mode_ == TelemetryWorker::kManual) {
    processPending();
    return;
  }
  // The worker notifies flushed_ after every pass (at least every
  // kLongestWorkerWait), whether or not a flush was asked for.
  std::unique_lock<std::mutex> lock(mutex_);
  flushed_.wait(lock, [&] { return stop_requested_ || roomy(); });
}

void TelemetryPublisher::stop() {
  accepting_.store(false, std::memory_order_relaxed);
  if (worker_mode_ == TelemetryWorker::kThread) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (stop_requested_) {
        return;
      }
      stop_requested_ = true;
    }
    wake_.notify_one();
    if (worker_.joinable()) {
      worker_.join();
    }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (stopped_) {
    return;
  }
  if (worker_mode_ == TelemetryWorker::kManual) {
    drain();
    syncLog();
  }
  stopped_ = true;
  log_.reset();
}

}  // namespace uvms
