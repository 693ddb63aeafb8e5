#pragma once

// Records what a vehicle's navigation sensors deliver as a navigation
// recording (nav_recording.hpp) in the sensors' own formats, while passing
// it on unchanged: `uvms_mission --sim --record-nav FILE` writes the
// simulated dive's sensor streams so that `uvms_nav replay` can run the real
// drivers and the filter over them. The receive time of a record is the
// poll that delivered it, as on the vehicle.

#include <cstdint>

#include "drivers/nav/nav_sample_recorder.hpp"
#include "drivers/nav/navigation_sensors.hpp"

namespace uvms::drivers {

/// NavigationSensors decorator writing every delivered sample to a recorder.
class RecordingNavigationSensors final : public NavigationSensors {
 public:
  /// Both must outlive the decorator.
  RecordingNavigationSensors(NavigationSensors& sensors, NavSampleRecorder& recorder) noexcept
      : sensors_(sensors), recorder_(recorder) {}

  void start(double now) override { sensors_.start(now); }
  /// Polls the sensors and records what they appended. Allocation-free.
  void poll(double now, ImuQueue& imu, AidingQueue& aiding) noexcept override;
  void stop() noexcept override { sensors_.stop(); }

  /// Samples the recorder did not write (counted by it too).
  std::uint64_t failures() const noexcept { return failures_; }

 private:
  NavigationSensors& sensors_;
  NavSampleRecorder& recorder_;
  // The IMU line carries the unit's attitude; the newest one seen goes with
  // it (it is used on replay only where navigation.yaml's imu.attitude says).
  navigation::AttitudeSample attitude_;
  std::uint64_t failures_ = 0;
};

}  // namespace uvms::drivers
