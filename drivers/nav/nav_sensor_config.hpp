#pragma once

// How each navigation sensor is connected, from the `sensors:` map of
// apps/config/navigation.yaml:
//   imu:   {transport: {...}, format: vnymr, latency: s, attitude: bool}
//   dvl:   {transport: {...}, format: pd0|pd6, latency: s, beam_angle: deg}
//   ahrs:  {transport: {...}, format: nmea, latency: s}
//   gps:   {transport: {...}, format: nmea, latency: s,
//           origin: {latitude: deg, longitude: deg}, fix_stddev: m}
//   depth: {transport: {...}, format: nmea, latency: s,
//           water_density: kg/m^3, atmospheric_pressure: Pa}
//   ins:   {transport: {...}, format: nmea, latency: s,
//           origin: {latitude: deg, longitude: deg}, timeout: s}   (INS mode)
// Where each sensor is mounted is the filter's business (filter.<source>.mount).

#include <optional>
#include <string>

#include "drivers/nav/nav_stream.hpp"
#include "drivers/serial/transport_config.hpp"
#include "libuvms/config/config_node.hpp"

namespace uvms::drivers {

/// The wire format a sensor speaks.
enum class NavFormat { kPd0, kPd6, kNmea, kVnymr };

/// One sensor's link and timing.
struct NavSensorConfig {
  ByteTransportConfig transport;
  NavFormat format = NavFormat::kNmea;
  /// [s] from the measurement to its arrival at the host; samples are
  /// stamped with the receive time minus this.
  double latency = 0.0;
};

struct ImuDriverConfig {
  NavSensorConfig link;
  /// Whether the unit's own yaw, pitch and roll are queued as attitude
  /// aiding (false when another sensor provides attitude, or when a
  /// magnetic yaw cannot be trusted).
  bool attitude = true;
};

struct DvlDriverConfig {
  NavSensorConfig link;
  /// [deg] Janus beam angle; ensembles reporting another are counted.
  double beam_angle_deg = 25.0;
};

struct NmeaDriverConfig {
  NavSensorConfig link;
  /// GPS: the local NED frame's origin [deg] and each fix's one-sigma [m]
  /// (scaled by the sentence's HDOP when it has one).
  double origin_latitude = 0.0;
  double origin_longitude = 0.0;
  double fix_stddev = 0.25;
  /// Depth from pressure: depth = (p - atmospheric) / (density * g).
  double water_density = 1025.0;
  double atmospheric_pressure = 101325.0;
  double gravity = 9.81;
  /// INS mode: [s] a part of the solution older than this invalidates it.
  double timeout = 1.0;
};

/// All sensors; absent ones are not connected.
struct NavSensorsConfig {
  std::optional<ImuDriverConfig> imu;
  std::optional<DvlDriverConfig> dvl;
  std::optional<NmeaDriverConfig> ahrs;
  std::optional<NmeaDriverConfig> gps;
  std::optional<NmeaDriverConfig> depth;
  /// INS mode: an external INS's solution replaces the filter.
  std::optional<NmeaDriverConfig> ins;

  /// The link of `stream`'s sensor (imu, dvl, ahrs, gps, depth), null when
  /// it is not configured.
  const NavSensorConfig* link(NavStream stream) const noexcept;
  NavSensorConfig* link(NavStream stream) noexcept;

  /// Reads the `sensors:` map; unknown, missing or out-of-range keys are
  /// ConfigErrors naming file, line and key.
  static NavSensorsConfig fromConfig(const ConfigNode& node);
};

}  // namespace uvms::drivers
