#include "apps/telemetry/telemetry_publisher.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include "apps/telemetry/lcm_messages.hpp"
#include "apps/telemetry/telemetry_error.hpp"
#include "libuvms/common/clock.hpp"
#include "tests/support/allocation_counter.hpp"
#include "tests/support/file_size_limit.hpp"
#include "uvms_lcm/bt_event_t.hpp"
#include "uvms_lcm/device_health_t.hpp"
#include "uvms_lcm/joint_state_t.hpp"
#include "uvms_lcm/mission_event_t.hpp"
#include "uvms_lcm/telemetry_stats_t.hpp"
#include "uvms_lcm/vehicle_state_t.hpp"

namespace uvms {
namespace {

namespace fs = std::filesystem;

struct LoggedEvent {
  std::string channel;
  std::int64_t timestamp;
  std::vector<std::uint8_t> data;
};

std::vector<LoggedEvent> readLog(const std::string& path) {
  lcm::LogFile log(path, "r");
  EXPECT_TRUE(log.good()) << path;
  std::vector<LoggedEvent> events;
  while (const lcm::LogEvent* event = log.readNextEvent()) {
    const auto* bytes = static_cast<const std::uint8_t*>(event->data);
    events.push_back({event->channel, event->timestamp,
                      std::vector<std::uint8_t>(bytes, bytes + event->datalen)});
  }
  return events;
}

template <typename Message>
Message decode(const LoggedEvent& event) {
  Message message;
  EXPECT_GT(message.decode(event.data.data(), 0, static_cast<int>(event.data.size())), 0)
      << event.channel;
  return message;
}

class TelemetryPublisherTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("uvms_telemetry_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    config_.url = "memq://";
    config_.channel_prefix = "T_";
    config_.log_path = (dir_ / "test.lcmlog").string();
    config_.queue_capacity = 4096;
    config_.rates = {20.0, 10.0, 100.0, 30.0, 0.0, 1.0};
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::map<std::string, int> countByChannel(const std::string& path) {
    std::map<std::string, int> counts;
    for (const auto& event : readLog(path)) {
      ++counts[event.channel];
    }
    return counts;
  }

  fs::path dir_;
  TelemetryConfig config_;
};

// 100 Hz ticks for one second (t = 0, 0.01, ..., 0.99 accumulated the way a
// tick clock does): a group at R Hz must give R samples, phase-locked to the
// first one; a group at 0 Hz gives none; events give one per call.
TEST_F(TelemetryPublisherTest, EachGroupIsPublishedAtItsRate) {
  TelemetryPublisher publisher(config_, TelemetryWorker::kManual);
  ManualClock clock;
  for (int tick = 0; tick < 100; ++tick) {
    publisher.publish(clock.now(), VehicleStateSample{});     // state 20 Hz
    publisher.publish(clock.now(), TaskStatusSample{});       // tasks 10 Hz
    publisher.publish(clock.now(), FtWrenchSample{});         // force 100 Hz
    publisher.publish(clock.now(), ContactDetectorSample{});  // control 30 Hz
    publisher.publish(clock.now(), MissionPhaseSample{});     // mission off
    if (tick % 25 == 0) {
      publisher.publishBtEvent(clock.now(), "root/a", "IDLE", "RUNNING");
    }
    clock.advance(0.01);
  }
  publisher.stop();
  const auto counts = countByChannel(config_.log_path);
  EXPECT_EQ(counts.at("T_VEHICLE_STATE"), 20);
  EXPECT_EQ(counts.at("T_TASK_STATUS"), 10);
  EXPECT_EQ(counts.at("T_FT_WRENCH"), 100);
  EXPECT_EQ(counts.at("T_CONTACT_DETECTOR"), 30);
  EXPECT_EQ(counts.count("T_MISSION_PHASE"), 0u);
  EXPECT_EQ(counts.at("T_BT_EVENT"), 4);
  const TelemetryStats stats = publisher.stats();
  EXPECT_EQ(stats.enqueued, 164u);
  EXPECT_EQ(stats.not_due, 500u - 160u);
  EXPECT_EQ(stats.written, 164u);
  EXPECT_EQ(stats.published, 164u);
  EXPECT_EQ(stats.dropped, 0u);
}

TEST_F(TelemetryPublisherTest, LogHoldsTheValuesWithPrefixedChannelsAndClockTimestamps) {
  TelemetryPublisher publisher(config_, TelemetryWorker::kManual);
  VehicleStateSample state;
  state.position = {1.5, -2.25, 10.125};
  state.orientation = {0.5, 0.5, -0.5, 0.5};
  state.velocity = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  ASSERT_EQ(publisher.publish(12.345678, state), PublishStatus::kQueued);
  JointStateSample joints;
  ASSERT_TRUE(joints.add("eca_joint_1", 0.25, -0.5, 1.0));
  ASSERT_TRUE(joints.add("piston", 0.02, 0.0, 3.5));
  ASSERT_EQ(publisher.publish(12.5, joints), PublishStatus::kQueued);
  ASSERT_EQ(publisher.publishMissionEvent(13.0, MissionEventKind::kDetached, "probe", 2, "lost it"),
            PublishStatus::kQueued);
  ASSERT_EQ(publisher.publishStats(13.0), PublishStatus::kQueued);
  EXPECT_EQ(publisher.processPending(), 4u);
  publisher.stop();

  const auto events = readLog(config_.log_path);
  ASSERT_EQ(events.size(), 4u);
  EXPECT_EQ(events[0].channel, "T_VEHICLE_STATE");
  EXPECT_EQ(events[0].timestamp, 12345678);
  const auto vs = decode<uvms_lcm::vehicle_state_t>(events[0]);
  EXPECT_EQ(vs.utime, 12345678);
  EXPECT_EQ(vs.position[1], -2.25);
  EXPECT_EQ(vs.orientation[2], -0.5);
  EXPECT_EQ(vs.velocity[5], 0.6);

  EXPECT_EQ(events[1].channel, "T_JOINT_STATE");
  const auto js = decode<uvms_lcm::joint_state_t>(events[1]);
  ASSERT_EQ(js.num_joints, 2);
  EXPECT_EQ(js.name[1], "piston");
  EXPECT_EQ(js.position[0], 0.25);
  EXPECT_EQ(js.effort[1], 3.5);

  const auto me = decode<uvms_lcm::mission_event_t>(events[2]);
  EXPECT_EQ(me.kind, "detached");
  EXPECT_EQ(me.phase, "probe");
  EXPECT_EQ(me.probe_point_index, 2);
  EXPECT_EQ(me.text, "lost it");

  // The counters as the worker saw them when it wrote the stats message:
  // three events written before it.
  const auto st = decode<uvms_lcm::telemetry_stats_t>(events[3]);
  EXPECT_EQ(st.enqueued, 4);
  EXPECT_EQ(st.written, 3);
  EXPECT_EQ(st.dropped, 0);
}

TEST_F(TelemetryPublisherTest, AHealthTransitionGoesOutOnTheHealthChannel) {
  TelemetryPublisher publisher(config_, TelemetryWorker::kManual);
  DeviceHealthSample health;
  health.device.assign("bravo");
  health.change.assign("latched");
  health.state.assign("fault");
  health.reason.assign("feedback timeout");
  health.latched = true;
  health.phase.assign("probe");
  health.safe_phase.assign("probing");
  ASSERT_EQ(publisher.publish(70.52, health), PublishStatus::kQueued);
  EXPECT_EQ(publisher.processPending(), 1u);
  publisher.stop();
  const auto events = readLog(config_.log_path);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].channel, "T_HEALTH");
  const auto m = decode<uvms_lcm::device_health_t>(events[0]);
  EXPECT_EQ(m.utime, 70520000);
  EXPECT_EQ(m.device, "bravo");
  EXPECT_EQ(m.change, "latched");
  EXPECT_EQ(m.state, "fault");
  EXPECT_EQ(m.reason, "feedback timeout");
  EXPECT_TRUE(m.latched);
  EXPECT_EQ(m.phase, "probe");
  EXPECT_EQ(m.safe_phase, "probing");
}

TEST_F(TelemetryPublisherTest, AFullQueueDropsAndCountsWithoutWaiting) {
  config_.queue_capacity = 8;
  TelemetryPublisher publisher(config_, TelemetryWorker::kManual);
  int queued = 0;
  int dropped = 0;
  for (int i = 0; i < 11; ++i) {
    const PublishStatus status = publisher.publishBtEvent(i, "root", "IDLE", "RUNNING");
    queued += status == PublishStatus::kQueued;
    dropped += status == PublishStatus::kDropped;
  }
  EXPECT_EQ(queued, 8);
  EXPECT_EQ(dropped, 3);
  EXPECT_EQ(publisher.stats().dropped, 3u);
  EXPECT_EQ(publisher.processPending(), 8u);
  EXPECT_EQ(publisher.publishBtEvent(20.0, "root", "RUNNING", "SUCCESS"), PublishStatus::kQueued);
  publisher.stop();
  const auto events = readLog(config_.log_path);
  ASSERT_EQ(events.size(), 9u);
  // The first eight were kept (times 0..7), then the one after the drain.
  EXPECT_EQ(events[7].timestamp, 7000000);
  EXPECT_EQ(events[8].timestamp, 20000000);
}

// A producer whose time is virtual waits for the worker instead of dropping:
// publishing three times the queue's capacity with awaitRoom() between the
// samples keeps every one, whatever the worker's pace.
TEST_F(TelemetryPublisherTest, AwaitingRoomKeepsEverySampleThatWouldHaveBeenDropped) {
  config_.queue_capacity = 8;
  TelemetryPublisher publisher(config_);
  int queued = 0;
  for (int i = 0; i < 24; ++i) {
    queued += publisher.publishBtEvent(i, "root", "IDLE", "RUNNING") == PublishStatus::kQueued;
    publisher.awaitRoom();
  }
  EXPECT_EQ(queued, 24);
  EXPECT_EQ(publisher.stats().dropped, 0u);
  publisher.stop();
  EXPECT_EQ(readLog(config_.log_path).size(), 24u);
}

// The producer side of every channel, on the accepted, not-due and dropped
// paths, touches no heap.
TEST_F(TelemetryPublisherTest, PublishingAllocatesNothing) {
  config_.queue_capacity = 64;
  TelemetryPublisher publisher(config_, TelemetryWorker::kManual);
  VehicleStateSample state;
  JointStateSample joints;
  for (int j = 0; j < JointStateSample::kMaxJoints; ++j) {
    joints.add("a_rather_long_joint_name_that_gets_truncated_somewhere", j, j, j);
  }
  ToolPosesSample tools;
  TaskStatusSample tasks;
  tasks.add("bravo_ee_compliant_pose", true, true, 0.01, true);
  FtWrenchSample wrench;
  AdmittanceSample admittance;
  VehicleControlSample control;
  const Eigen::VectorXd thrusters = Eigen::VectorXd::Constant(8, 0.25);
  ContactDetectorSample detector;
  MissionPhaseSample phase;
  MarkerDetectionsSample markers;
  CylinderFitSample fit;

  ManualClock clock;
  testing::AllocationCounter allocations;
  for (int tick = 0; tick < 200; ++tick) {  // the queue fills up: the drop path too
    const double now = clock.now();
    control.setThrusterSetpoints(thrusters);
    markers.add(tick, Eigen::Vector3d(1.0, 2.0, 3.0));
    publisher.publish(now, state);
    publisher.publish(now, joints);
    publisher.publish(now, tools);
    publisher.publish(now, tasks);
    publisher.publish(now, wrench);
    publisher.publish(now, admittance);
    publisher.publish(now, control);
    publisher.publish(now, detector);
    publisher.publish(now, phase);
    publisher.publish(now, markers);
    publisher.publish(now, fit);
    publisher.publishBtEvent(now, "mission/probe/touch", "RUNNING", "SUCCESS");
    publisher.publishMissionEvent(now, MissionEventKind::kPointProbed, "probe", tick, "ok");
    publisher.publishStats(now);
    clock.advance(0.01);
  }
  EXPECT_EQ(allocations.count(), 0u);
  const TelemetryStats stats = publisher.stats();
  EXPECT_EQ(stats.enqueued, 64u);
  EXPECT_GT(stats.dropped, 0u);
  EXPECT_GT(stats.not_due, 0u);
}

TEST_F(TelemetryPublisherTest, NonFiniteTimesAreRefused) {
  TelemetryPublisher publisher(config_, TelemetryWorker::kManual);
  EXPECT_EQ(publisher.publish(std::nan(""), VehicleStateSample{}), PublishStatus::kInvalidTime);
  EXPECT_EQ(publisher.publishBtEvent(INFINITY, "a", "IDLE", "RUNNING"),
            PublishStatus::kInvalidTime);
  EXPECT_EQ(publisher.stats().invalid, 2u);
  EXPECT_EQ(publisher.processPending(), 0u);
}

TEST_F(TelemetryPublisherTest, StoppedPublisherRefusesAndClosesTheLog) {
  TelemetryPublisher publisher(config_, TelemetryWorker::kManual);
  publisher.publishBtEvent(1.0, "root", "IDLE", "RUNNING");
  publisher.stop();
  publisher.stop();
  EXPECT_EQ(publisher.publishBtEvent(2.0, "root", "RUNNING", "SUCCESS"), PublishStatus::kStopped);
  EXPECT_EQ(readLog(config_.log_path).size(), 1u);
}

TEST_F(TelemetryPublisherTest, LongTextIsTruncatedNotOverrun) {
  TelemetryPublisher publisher(config_, TelemetryWorker::kManual);
  const std::string path(500, 'n');
  publisher.publishBtEvent(1.0, path, "RUNNING", "SUCCESS");
  publisher.stop();
  const auto events = readLog(config_.log_path);
  ASSERT_EQ(events.size(), 1u);
  const auto bt = decode<uvms_lcm::bt_event_t>(events[0]);
  EXPECT_EQ(bt.node_path, std::string(191, 'n'));
  EXPECT_EQ(bt.new_status, "SUCCESS");
}

TEST_F(TelemetryPublisherTest, RefusesToOverwriteALogOrOpenABadUrl) {
  std::ofstream(config_.log_path).put('x');
  EXPECT_THROW(TelemetryPublisher(config_, TelemetryWorker::kManual), TelemetryError);
  config_.log_path = (dir_ / "other.lcmlog").string();
  config_.url = "nosuchprovider://";
  EXPECT_THROW(TelemetryPublisher(config_, TelemetryWorker::kManual), TelemetryError);
  EXPECT_FALSE(fs::exists(config_.log_path));
  config_.url = "memq://";
  config_.log_path.clear();
  EXPECT_THROW(TelemetryPublisher(config_, TelemetryWorker::kManual), TelemetryError);
}

TEST_F(TelemetryPublisherTest, ManualDrainIsRefusedWithAWorkerThread) {
  TelemetryPublisher publisher(config_);
  EXPECT_THROW(publisher.processPending(), std::logic_error);
}

// With the worker thread: flush() returns only once everything queued before
// it is in the file, so the log can be read while the publisher still runs.
TEST_F(TelemetryPublisherTest, FlushWithTheWorkerMakesEverythingQueuedReadable) {
  TelemetryPublisher publisher(config_);
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(publisher.publishBtEvent(i * 0.001, "root", "IDLE", "RUNNING"),
              PublishStatus::kQueued);
  }
  publisher.flush();
  const auto events = readLog(config_.log_path);
  ASSERT_EQ(events.size(), 1000u);
  for (std::size_t i = 0; i < events.size(); ++i) {
    ASSERT_EQ(events[i].timestamp, static_cast<std::int64_t>(i) * 1000);
  }
  EXPECT_GE(publisher.stats().flushes, 1u);
  publisher.publishBtEvent(2.0, "root", "RUNNING", "SUCCESS");
  publisher.stop();
  EXPECT_EQ(readLog(config_.log_path).size(), 1001u);
}

TEST_F(TelemetryPublisherTest, FlushAndStopSyncTheLogToTheDisk) {
  TelemetryPublisher publisher(config_, TelemetryWorker::kManual);
  ASSERT_EQ(publisher.publishBtEvent(0.5, "root", "IDLE", "RUNNING"), PublishStatus::kQueued);
  publisher.flush();
  EXPECT_EQ(publisher.stats().syncs, 1u);
  EXPECT_EQ(publisher.stats().synced, 1u);
  ASSERT_EQ(publisher.publishBtEvent(0.6, "root", "RUNNING", "SUCCESS"), PublishStatus::kQueued);
  publisher.stop();
  EXPECT_EQ(publisher.stats().syncs, 2u);
  EXPECT_EQ(publisher.stats().synced, 2u);
  EXPECT_EQ(publisher.stats().log_errors, 0u);
  EXPECT_EQ(publisher.logError(), "");
}

// The worker syncs on its own every sync_period of real time, without a
// flush() from anyone: polled with a deadline far beyond the period.
TEST_F(TelemetryPublisherTest, TheWorkerSyncsEverySyncPeriod) {
  config_.sync_period = 0.05;
  TelemetryPublisher publisher(config_);
  for (int i = 0; i < 10; ++i) {
    ASSERT_EQ(publisher.publishBtEvent(i * 0.1, "root", "IDLE", "RUNNING"), PublishStatus::kQueued);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (publisher.stats().synced < 10u && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(publisher.stats().synced, 10u);
  EXPECT_GE(publisher.stats().syncs, 1u);
}

TEST_F(TelemetryPublisherTest, AWriteErrorIsCountedAndReportedNamingTheFileAndErrno) {
  TelemetryPublisher publisher(config_, TelemetryWorker::kManual);
  {
    const testing::FileSizeLimit limit(2000);
    for (int i = 0; i < 100; ++i) {  // about 60 bytes each
      ASSERT_EQ(publisher.publishBtEvent(i * 0.01, "root/sequence/probe", "IDLE", "RUNNING"),
                PublishStatus::kQueued);
    }
    // The first failure queues a mission error event, drained in the same
    // pass: the report goes out live even when the log cannot take it.
    EXPECT_EQ(publisher.processPending(), 101u);
    publisher.flush();
  }
  const TelemetryStats stats = publisher.stats();
  EXPECT_GE(stats.log_errors, 1u);
  EXPECT_LT(stats.synced, 100u);
  EXPECT_EQ(publisher.logError(),
            "telemetry: cannot " + std::string(stats.written < 100u ? "write" : "flush") +
                " the log " + config_.log_path + ": File too large (errno 27)");
  EXPECT_EQ(stats.enqueued, 101u);  // one event, for the first failure only
  EXPECT_EQ(stats.published, 101u);
}

TEST_F(TelemetryPublisherTest, TheStatsMessageCarriesTheLogErrorsAndTheSyncedCount) {
  TelemetryStats stats;
  stats.log_errors = 3;
  stats.synced = 41;
  std::vector<std::uint8_t> buffer;
  encodeSample(QueuedSample{7, TelemetryPayload(std::in_place_type<TelemetryStatsRequest>)}, stats,
               buffer);
  uvms_lcm::telemetry_stats_t message;
  ASSERT_GT(message.decode(buffer.data(), 0, static_cast<int>(buffer.size())), 0);
  EXPECT_EQ(message.log_errors, 3);
  EXPECT_EQ(message.synced, 41);
}

// LCM's own file:// provider records what was published live: the same
// channels and payloads as our log.
TEST_F(TelemetryPublisherTest, LiveTrafficMatchesTheLog) {
  const std::string live = (dir_ / "live.lcmlog").string();
  config_.url = "file://" + live + "?mode=w";
  {
    TelemetryPublisher publisher(config_);
    VehicleStateSample state;
    state.position = {3.0, 4.0, 5.0};
    publisher.publish(1.0, state);
    publisher.publishBtEvent(1.5, "root/x", "IDLE", "FAILURE");
  }
  const auto ours = readLog(config_.log_path);
  const auto theirs = readLog(live);
  ASSERT_EQ(ours.size(), 2u);
  ASSERT_EQ(theirs.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(ours[i].channel, theirs[i].channel);
    EXPECT_EQ(ours[i].data, theirs[i].data);
  }
}

}  // namespace
}  // namespace uvms
