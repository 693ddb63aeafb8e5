#pragma once

// The navigation sensors' samples onto their wires. Every tick it polls the
// sensor models (the simulator's SimNavigationSensors, set to deliver each
// sample at its measurement with its measurement time as stamp), encodes
// each sample in its sensor's format (NavSampleEncoder: $VNYMR, PD0,
// $PASHR/$HEHDT, $GPGGA, $YXDPT; the UTC fields carry the time it leaves)
// and queues it on its sensor's NavSensorEmulator, which sends it at its
// measurement time plus the sensor's latency. An IMU line carries the
// newest attitude polled with it (the INS measures both at once). Samples
// of a stream without a wire are counted here, those that cannot be encoded
// as dropped on their wire.

#include <array>
#include <cstdint>

#include "drivers/nav/aiding_queue.hpp"
#include "drivers/nav/imu_queue.hpp"
#include "drivers/nav/nav_sample_encoder.hpp"
#include "drivers/nav/navigation_sensors.hpp"
#include "drivers/sim/emulators/nav_sensor_emulator.hpp"

namespace uvms::drivers::emulators {

/// From typed navigation samples to the sensors' emulated wires.
class NavigationEmulator {
 public:
  /// `sensors` must outlive it and stamp samples with their measurement
  /// time; `config` gives the encoder's GPS origin and DVL beam angle.
  NavigationEmulator(NavigationSensors& sensors, const NavSensorsConfig& config);

  /// The wire of `port.stream()`'s samples (it must outlive this).
  void connect(NavSensorEmulator& port) noexcept;
  /// Polls the sensors at `now` [s] and queues what arrived on the wires.
  /// Never blocks, throws or allocates.
  void poll(double now) noexcept;

  /// Samples of a stream with no wire connected.
  std::uint64_t unrouted() const noexcept { return unrouted_; }

 private:
  void route(NavSensorEmulator& port, double measurement_time, bool encoded) noexcept;

  NavigationSensors& sensors_;
  NavSampleEncoder encoder_;
  std::array<NavSensorEmulator*, kNavStreamCount> ports_{};
  ImuQueue imu_;
  AidingQueue aiding_;
  navigation::AttitudeSample attitude_;
  EncodedNavSample encoded_;
  std::uint64_t unrouted_ = 0;
};

}  // namespace uvms::drivers::emulators
