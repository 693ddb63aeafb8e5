#include "apps/uvms_mission/mission_monitor.hpp"

#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/support/allocation_counter.hpp"

namespace uvms::apps {
namespace {

constexpr double kTolerance = 2.0;  // [N]
constexpr double kWindow = 1.0;     // [s]
constexpr double kDt = 0.01;        // [s]

MonitorTick tick(double time, const char* phase, int point, bool touching, double force) {
  MonitorTick t;
  t.time = time;
  t.phase = phase;
  t.probe_point = point;
  t.touching = touching;
  t.force = force;
  t.desired_force = 20.0;
  return t;
}

TEST(MissionMonitorTest, PhasesGetTheirDurationsAndTheFirstIsThePhaseSet) {
  MissionMonitor monitor(kTolerance, kWindow, kDt, nullptr);
  monitor.recordTick(tick(0.0, "", 0, false, 0.0));  // before the tree's first SetPhase
  monitor.recordTick(tick(0.1, "localize", 0, false, 0.0));
  monitor.recordTick(tick(4.0, "approach", 0, false, 0.0));
  const MissionSummary& summary = monitor.finish(10.0);
  ASSERT_EQ(summary.phases.size(), 2u);
  EXPECT_EQ(summary.phases[0].name, "localize");
  EXPECT_DOUBLE_EQ(summary.phases[0].start, 0.1);
  EXPECT_DOUBLE_EQ(summary.phases[0].duration, 3.9);
  EXPECT_EQ(summary.phases[1].name, "approach");
  EXPECT_DOUBLE_EQ(summary.phases[1].duration, 6.0);
  EXPECT_FALSE(summary.recovered);
}

// A touch of 3 s: the force ramps 0 -> 20 N over the first second, then
// alternates 19 / 21 N. The band (18..22 N) is first entered at 18 N on the
// ramp; the settled window is the last second (19 / 21 only).
TEST(MissionMonitorTest, TouchStatisticsFollowTheirDefinitions) {
  MissionMonitor monitor(kTolerance, kWindow, kDt, nullptr);
  monitor.recordTick(tick(0.0, "probe", 1, false, 0.0));
  double squared = 0.0;
  int tracked = 0;
  bool in_band = false;
  for (int i = 0; i < 300; ++i) {
    const double t = 1.0 + i * kDt;
    const double force = i < 100 ? 0.2 * i : (i % 2 == 0 ? 19.0 : 21.0);
    monitor.recordTick(tick(t, "probe", 1, true, force));
    in_band = in_band || std::abs(force - 20.0) <= kTolerance;
    if (in_band) {
      squared += (force - 20.0) * (force - 20.0);
      ++tracked;
    }
  }
  monitor.recordTick(tick(4.0, "probe", 1, false, 0.0));
  const ProbePointRecord& point = monitor.finish(4.0).probe_points.at(0);
  EXPECT_EQ(point.index, 1);
  EXPECT_EQ(point.attempts, 1);
  EXPECT_EQ(point.samples, tracked);
  EXPECT_NEAR(point.rms_error, std::sqrt(squared / tracked), 1e-12);
  EXPECT_DOUBLE_EQ(point.peak_force, 21.0);
  EXPECT_DOUBLE_EQ(point.settled_min, 19.0);
  EXPECT_DOUBLE_EQ(point.settled_max, 21.0);
  EXPECT_NEAR(point.settled_mean, 20.0, 1e-12);
  EXPECT_TRUE(point.within_band);
  EXPECT_FALSE(point.probed);  // only the tree's GoToCompliantPose says so
}

// The contact metrics judge the whole contact, not the touch's own end
// condition: a touch that arrives (0.5 s under 2 N: not yet contact),
// overshoots to 26 N for 0.5 s, then holds 20 N for 1 s (what ends a touch).
// Contact from the first tick at 2 N (10 % of the desired force).
TEST(MissionMonitorTest, ContactMetricsCoverTheWholeContactFromFirstContact) {
  MissionMonitor monitor(kTolerance, kWindow, kDt, nullptr);
  monitor.recordTick(tick(0.0, "probe", 1, false, 0.0));
  double time = 1.0;
  const auto run = [&](int ticks, double force) {
    for (int i = 0; i < ticks; ++i, time += kDt) {
      monitor.recordTick(tick(time, "probe", 1, true, force));
    }
  };
  run(50, 1.0);  // approaching: not contact
  const double contact = time;
  run(50, 26.0);  // overshoot, out of the band
  const double band = time;
  run(100, 20.0);
  monitor.recordTick(tick(time, "probe", 1, false, 0.0));
  const ProbePointRecord& point = monitor.finish(time).probe_points.at(0);
  EXPECT_EQ(point.contact_samples, 150);
  EXPECT_NEAR(point.contact_rms_error, std::sqrt(50.0 * 36.0 / 150.0), 1e-9);
  EXPECT_DOUBLE_EQ(point.overshoot, 6.0);
  EXPECT_NEAR(point.time_to_band, band - contact, 1e-9);
  EXPECT_NEAR(point.in_band_fraction, 100.0 / 150.0, 1e-12);
  // The end condition's own figures say nothing of the overshoot.
  EXPECT_TRUE(point.within_band);
  EXPECT_DOUBLE_EQ(point.settled_mean, 20.0);
}

TEST(MissionMonitorTest, ASpikeInTheSettledWindowPutsThePointOutOfBand) {
  MissionMonitor monitor(kTolerance, kWindow, kDt, nullptr);
  for (int i = 0; i < 200; ++i) {
    monitor.recordTick(tick(i * kDt, "probe", 1, true, i == 150 ? 22.5 : 20.0));
  }
  monitor.recordTick(tick(2.0, "probe", 1, false, 0.0));
  const ProbePointRecord& point = monitor.finish(2.0).probe_points.at(0);
  EXPECT_DOUBLE_EQ(point.settled_max, 22.5);
  EXPECT_FALSE(point.within_band);
}

TEST(MissionMonitorTest, SecondTouchOfAPointReplacesTheSettledFiguresAndKeepsTheRms) {
  MissionMonitor monitor(kTolerance, kWindow, kDt, nullptr);
  double t = 0.0;
  for (int i = 0; i < 150; ++i, t += kDt) {
    monitor.recordTick(tick(t, "probe", 1, true, 21.0));  // error 1 N
  }
  monitor.recordTick(tick(t, "probe", 1, false, 0.0));
  t += kDt;
  for (int i = 0; i < 150; ++i, t += kDt) {
    monitor.recordTick(tick(t, "probe", 1, true, 19.5));  // error 0.5 N
  }
  monitor.recordTick(tick(t, "probe", 1, false, 0.0));
  const ProbePointRecord& point = monitor.finish(t).probe_points.at(0);
  EXPECT_EQ(point.attempts, 2);
  EXPECT_EQ(point.samples, 300);
  EXPECT_NEAR(point.rms_error, std::sqrt((150 * 1.0 + 150 * 0.25) / 300.0), 1e-12);
  EXPECT_DOUBLE_EQ(point.settled_mean, 19.5);
}

// It runs in the control loop: a touch of 10 s (ten times the window, so
// the ring wraps) records without touching the heap.
// A CP reading keeps its figures and the simulated truth, and its window is
// judged at the control rate: the largest force error inside [window_start,
// time], none of the 25 N before it.
TEST(MissionMonitorTest, ACpReadingIsRecordedWithItsWindowsForceError) {
  MissionMonitor monitor(kTolerance, kWindow, kDt, nullptr);
  monitor.recordTick(tick(0.0, "probe", 2, false, 0.0));
  for (int i = 0; i < 300; ++i) {
    const double t = 1.0 + i * kDt;  // 1.00 .. 3.99 s
    monitor.recordTick(tick(t, "probe", 2, true, t < 2.5 ? 25.0 : (i % 2 ? 20.8 : 19.4)));
  }
  mission::CpPointReading reading;
  reading.point = 2;
  reading.time = 3.99;
  reading.window_start = 2.99;
  reading.potential = -0.95;
  reading.spread = 0.001;
  reading.location = {0.045, -0.6};
  reading.reference_electrode = "Ag/AgCl/seawater";
  monitor.recordCpReading(reading, -0.9504);
  const MissionSummary& summary = monitor.finish(4.0);
  ASSERT_EQ(summary.cp_readings.size(), 1u);
  const CpReadingRecord& record = summary.cp_readings[0];
  EXPECT_EQ(record.reading.point, 2);
  EXPECT_DOUBLE_EQ(record.reading.potential, -0.95);
  EXPECT_DOUBLE_EQ(record.reading.location.height, -0.6);
  EXPECT_DOUBLE_EQ(record.true_potential, -0.9504);
  EXPECT_NEAR(summary.probe_points.at(1).cp_window_force_error, 0.8, 1e-12);
  EXPECT_DOUBLE_EQ(summary.probe_points.at(0).cp_window_force_error, -1.0);  // no reading
  bool announced = false;
  for (const MissionMonitor::Event& event : monitor.events()) {
    announced = announced || event.text ==
                                 "CP reading at probe point 2: -0.9500 V vs Ag/AgCl/seawater "
                                 "(spread 1.0 mV)";
  }
  EXPECT_TRUE(announced);
}

TEST(MissionMonitorTest, RecordingATouchAllocatesNothing) {
  MissionMonitor monitor(kTolerance, kWindow, kDt, nullptr);
  monitor.recordTick(tick(0.0, "probe", 1, false, 0.0));
  monitor.recordTick(tick(kDt, "probe", 1, true, 0.0));
  testing::AllocationCounter counter;
  for (int i = 2; i < 1000; ++i) {
    monitor.recordTick(tick(i * kDt, "probe", 1, true, 20.0 + 0.5 * std::sin(i)));
  }
  EXPECT_EQ(counter.count(), 0u);
  monitor.recordTick(tick(10.0, "probe", 1, false, 0.0));
  const ProbePointRecord& point = monitor.finish(10.0).probe_points.at(0);
  EXPECT_GE(point.settled_min, 19.5);
  EXPECT_LE(point.settled_max, 20.5);
  EXPECT_EQ(point.samples, 998);  // ticks 2..999: the first touching tick (0 N) is before the band
}

TEST(MissionMonitorTest, DetachmentsAreCountedWithTheirPhaseAndPoint) {
  MissionMonitor monitor(kTolerance, kWindow, kDt, nullptr);
  monitor.recordTick(tick(0.0, "dock", 0, false, 0.0));
  monitor.recordMagnetEvent(1.0, "attached", -2.0, 0.0);
  monitor.recordTick(tick(2.0, "probe", 3, false, 0.0));
  monitor.recordMagnetEvent(2.5, "detached (moment)", 5.0, 10.0);
  monitor.recordMagnetEvent(3.0, "released", 0.0, 0.0);
  const MissionSummary& summary = monitor.finish(4.0);
  EXPECT_EQ(summary.detachments, 1);
  ASSERT_EQ(summary.magnet_events.size(), 3u);
  EXPECT_EQ(summary.magnet_events[1].phase, "probe");
  EXPECT_EQ(summary.magnet_events[1].probe_point, 3);
  EXPECT_EQ(summary.magnet_events[0].phase, "dock");
}

TEST(MissionMonitorTest, EnteringAbortRecordsTheRecoveryAndItsCause) {
  std::ostringstream progress;
  MissionMonitor monitor(kTolerance, kWindow, kDt, &progress);
  monitor.recordTick(tick(0.0, "probe", 1, false, 0.0));
  monitor.recordTick(tick(5.0, "abort", 1, false, 0.0));
  const MissionSummary& summary = monitor.finish(6.0);
  EXPECT_TRUE(summary.recovered);
  EXPECT_EQ(summary.abort_cause, "phase probe failed");
  EXPECT_NE(progress.str().find("phase abort"), std::string::npos) << progress.str();
  bool abort_event = false;
  for (const auto& event : monitor.events()) {
    abort_event = abort_event || event.kind == MissionEventKind::kAbort;
  }
  EXPECT_TRUE(abort_event);
}

// Every latched fault is recorded with its phase, not only the first; the
// device reporting ok again (still latched) and the mission's clear are noted
// on its record; a "reported" change without a latch records nothing.
TEST(MissionMonitorTest, EveryLatchedFaultIsRecordedWithItsRecoveryAndClear) {
  MissionMonitor monitor(kTolerance, kWindow, kDt, nullptr);
  using drivers::DeviceState;
  using mission::HealthChange;
  monitor.recordTick(tick(1.0, "probe", 2, false, 0.0));
  monitor.recordHealthEvent(1.0, "ft_sensor", true, HealthChange::kReported, DeviceState::kFault,
                            "feedback timeout");
  monitor.recordHealthEvent(1.2, "bravo", true, HealthChange::kReported, DeviceState::kFault,
                            "feedback timeout");
  monitor.recordHealthEvent(1.2, "bravo", true, HealthChange::kLatched, DeviceState::kFault,
                            "feedback timeout");
  monitor.recordTick(tick(1.3, "abort", 2, false, 0.0));
  monitor.recordHealthEvent(2.0, "piston", true, HealthChange::kLatched, DeviceState::kFault,
                            "heartbeat lost");
  monitor.recordHealthEvent(3.0, "bravo", true, HealthChange::kReported, DeviceState::kOk, "ok");
  monitor.recordHealthEvent(4.0, "bravo", true, HealthChange::kCleared, DeviceState::kOk,
                            "cleared by the mission");
  const MissionSummary& summary = monitor.finish(5.0);
  ASSERT_EQ(summary.faults.size(), 2u);
  EXPECT_EQ(summary.faults[0].device, "bravo");
  EXPECT_EQ(summary.faults[0].reason, "feedback timeout");
  EXPECT_DOUBLE_EQ(summary.faults[0].time, 1.2);
  EXPECT_EQ(summary.faults[0].phase, "probe");
  EXPECT_DOUBLE_EQ(summary.faults[0].recovered, 3.0);
  EXPECT_DOUBLE_EQ(summary.faults[0].cleared, 4.0);
  EXPECT_EQ(summary.faults[1].device, "piston");
  EXPECT_EQ(summary.faults[1].phase, "abort");
  EXPECT_DOUBLE_EQ(summary.faults[1].recovered, -1.0);
  EXPECT_DOUBLE_EQ(summary.faults[1].cleared, -1.0);
  int errors = 0;
  for (const auto& event : monitor.events()) {
    errors += event.kind == MissionEventKind::kError ? 1 : 0;
  }
  EXPECT_EQ(errors, 2);
}

// A watched-only device (a navigation sensor, the camera, the CP meter) is
// named in the summary and the log when it reports a fault, though it never
// latches, and its record closes when it reports ok again; a second loss is
// a second record.
TEST(MissionMonitorTest, AWatchedOnlyDevicesFaultIsRecordedUntilItReportsOkAgain) {
  MissionMonitor monitor(kTolerance, kWindow, kDt, nullptr);
  using drivers::DeviceState;
  using mission::HealthChange;
  monitor.recordTick(tick(1.0, "dock", 0, false, 0.0));
  monitor.recordHealthEvent(1.0, "dvl", false, HealthChange::kReported, DeviceState::kOk, "ok");
  monitor.recordHealthEvent(2.0, "dvl", false, HealthChange::kReported, DeviceState::kFault,
                            "no dvl message within its timeout", 1.5);
  monitor.recordHealthEvent(3.0, "dvl", false, HealthChange::kReported, DeviceState::kOk, "ok");
  monitor.recordHealthEvent(4.0, "dvl", false, HealthChange::kReported, DeviceState::kFault,
                            "no dvl message within its timeout");
  const MissionSummary& summary = monitor.finish(5.0);
  ASSERT_EQ(summary.faults.size(), 2u);
  EXPECT_EQ(summary.faults[0].device, "dvl");
  EXPECT_FALSE(summary.faults[0].latched);
  EXPECT_EQ(summary.faults[0].phase, "dock");
  EXPECT_DOUBLE_EQ(summary.faults[0].time, 2.0);
  EXPECT_DOUBLE_EQ(summary.faults[0].start, 1.5);  // last heard
  EXPECT_DOUBLE_EQ(summary.faults[0].recovered, 3.0);
  EXPECT_DOUBLE_EQ(summary.faults[1].time, 4.0);
  EXPECT_DOUBLE_EQ(summary.faults[1].recovered, -1.0);
  EXPECT_EQ(summary.tick_faults, 0);
  int naming = 0;
  for (const auto& event : monitor.events()) {
    naming +=
        event.kind == MissionEventKind::kWarning && event.text.find("dvl") != std::string::npos ? 1
                                                                                                : 0;
  }
  EXPECT_EQ(naming, 3);  // two faults, one return
}

TEST(MissionMonitorTest, HeldTicksAreCountedAndTheFirstNamed) {
  MissionMonitor monitor(kTolerance, kWindow, kDt, nullptr);
  MonitorTick held = tick(1.0, "probe", 0, false, 0.0);
  held.fault = "non_finite_state";
  monitor.recordTick(held);
  held.time = 1.01;
  held.fault = "device_fault";
  monitor.recordTick(held);
  const MissionSummary& summary = monitor.finish(2.0);
  EXPECT_EQ(summary.tick_faults, 2);
  EXPECT_EQ(summary.first_fault.rfind("non_finite_state at 1", 0), 0u) << summary.first_fault;
}

}  // namespace
}  // namespace uvms::apps
