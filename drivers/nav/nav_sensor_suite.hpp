#pragma once

// The vehicle's navigation sensors on their wires: the IMU ($VNYMR), DVL
// (PD0/PD6), AHRS, GPS and depth sensor (NMEA) that NavSensorsConfig
// configures, behind the NavigationSensors seam the control tick polls.
// Each sensor's driver stamps its samples with the receive time minus that
// sensor's latency. consume() feeds recorded bytes to a sensor's driver as
// if they had arrived at their receive time: the replay of a recording
// (nav_recording.hpp) runs the very code the vehicle runs. The INS mode's
// `ins` sensor is not part of the suite (it replaces the filter).

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>

#include "drivers/nav/dvl_driver.hpp"
#include "drivers/nav/nav_sensor_config.hpp"
#include "drivers/nav/nav_stream.hpp"
#include "drivers/nav/navigation_sensors.hpp"
#include "drivers/nav/nmea_nav_driver.hpp"
#include "drivers/nav/vnymr_imu_driver.hpp"
#include "drivers/serial/transport_config.hpp"
#include "libuvms/common/clock.hpp"

namespace uvms::drivers {

/// One named counter of a sensor's driver.
struct NavCounter {
  const char* name = "";
  std::uint64_t value = 0;
};

/// The counters of one stream's driver and parser, for printing.
struct NavCounters {
  static constexpr std::size_t kCapacity = 16;
  std::array<NavCounter, kCapacity> items{};
  std::size_t size = 0;
  void add(const char* name, std::uint64_t value) noexcept {
    if (size < kCapacity)
      items[size++] = {name, value};
  }
};

/// The configured navigation sensors' drivers and links.
class NavSensorSuite final : public NavigationSensors {
 public:
  /// Opens a sensor's link (openByteTransport on the vehicle; tests hand
  /// in memory transports).
  using TransportOpener = std::function<std::unique_ptr<ByteTransport>(const ByteTransportConfig&)>;

  /// Builds the drivers of the configured sensors; opens nothing yet.
  NavSensorSuite(const NavSensorsConfig& config, const Clock& clock,
                 TransportOpener open = openByteTransport);

  /// Opens the configured sensors' links; throws TransportError (and leaves
  /// none open) when one cannot be opened.
  void start(double now) override;
  /// Reads every open link; receive times come from the clock at each
  /// read, as every driver does. Never throws or allocates.
  void poll(double now, ImuQueue& imu, AidingQueue& aiding) noexcept override;
  /// Closes the links (drivers and counters stay).
  void stop() noexcept override;

  /// Feeds `size` bytes of `stream` to its sensor's driver as if they had
  /// arrived at `receive_time`; bytes of a sensor not configured are
  /// counted (`unrouted`). Never throws or allocates.
  void consume(NavStream stream, const std::uint8_t* data, std::size_t size, double receive_time,
               ImuQueue& imu, AidingQueue& aiding) noexcept;

  [[nodiscard]] bool configured(NavStream stream) const noexcept;
  /// The stream's counters by name: its driver's and its parser's, or
  /// `unrouted` alone when the sensor is not configured.
  [[nodiscard]] NavCounters counters(NavStream stream) const noexcept;

  const VnymrImuDriver* imu() const noexcept { return imu_ ? &*imu_ : nullptr; }
  const DvlDriver* dvl() const noexcept { return dvl_ ? &*dvl_ : nullptr; }
  const NmeaNavDriver* ahrs() const noexcept { return nmea(NavStream::kAhrs); }
  const NmeaNavDriver* gps() const noexcept { return nmea(NavStream::kGps); }
  const NmeaNavDriver* depth() const noexcept { return nmea(NavStream::kDepth); }

 private:
  static constexpr int kFirstNmea = static_cast<int>(NavStream::kAhrs);
  const NmeaNavDriver* nmea(NavStream stream) const noexcept {
    const auto& d = nmea_[static_cast<int>(stream) - kFirstNmea];
    return d ? &*d : nullptr;
  }

  // The drivers' transport: forwards to the opened link, reads nothing
  // before start() and after stop(), so drivers (and their counters) live
  // from construction and replay needs no link at all.
  class Link final : public ByteTransport {
   public:
    std::unique_ptr<ByteTransport> opened;
    std::size_t read(std::uint8_t* buffer, std::size_t capacity) noexcept override {
      return opened ? opened->read(buffer, capacity) : 0;
    }
    bool write(const std::uint8_t* data, std::size_t size) noexcept override {
      return opened && opened->write(data, size);
    }
    const ByteTransportStats& stats() const noexcept override {
      return opened ? opened->stats() : closed_stats_;
    }
    const char* describe() const noexcept override {
      return opened ? opened->describe() : "closed";
    }

   private:
    ByteTransportStats closed_stats_;
  };

  const NavSensorsConfig config_;
  TransportOpener open_;
  std::array<Link, kNavStreamCount> links_;
  std::optional<VnymrImuDriver> imu_;
  std::optional<DvlDriver> dvl_;
  // ahrs, gps and depth, in NavStream order from kAhrs.
  std::array<std::optional<NmeaNavDriver>, kNavStreamCount - kFirstNmea> nmea_;
  std::array<std::uint64_t, kNavStreamCount> unrouted_{};
};

}  // namespace uvms::drivers
