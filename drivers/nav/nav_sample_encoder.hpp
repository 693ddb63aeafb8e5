#pragma once

// Typed navigation samples as the bytes their sensors send: one sample, one
// sentence or ensemble, in the format of the vehicle's sensors, so that
// what the simulator measures can go through the real drivers. The
// navigation recordings (NavSampleRecorder) and the emulator serving the
// sensors on their wires (drivers/sim/emulators/nav_sensor_emulator) write
// exactly these bytes:
//   ImuSample + AttitudeSample  -> $VNYMR on `imu` (magnetic field written 0)
//   DvlSample                   -> a PD0 ensemble on `dvl`: instrument
//                                  coordinates, 4 beams at the configured
//                                  beam angle, bottom track with every
//                                  beam's range = the altitude, and a
//                                  one-cell profile marked bad (dolfyn's
//                                  reader needs a profile)
//   DepthSample                 -> $YXDPT on `depth`
//   PositionFixSample           -> $GPGGA on `gps`, through the configured
//                                  origin's tangent plane; north and east
//                                  only, one-sigma as HDOP x fix_stddev;
//                                  one without a fix as quality 0 with
//                                  empty position fields
//   HeadingSample               -> $HEHDT on `ahrs`
//   AttitudeSample              -> $PASHR on `ahrs`
// Samples carry their sensor's frame already (mounting is the filter's).
// The wire's resolution is the sensors': 0.001 deg and m/s^2 and 1e-6
// rad/s ($VNYMR), mm/s and cm (PD0), mm (DPT), 1e-6 arc minute and 0.1 HDOP
// (GGA), 0.01 deg (HDT), 0.001 deg (PASHR). Sentences' UTC fields and the
// ensemble's clock carry the time of day of `wire_time`, when the bytes
// leave the sensor (the host clock has no date). A DVL sample with bottom
// lock and no altitude is written with a 1 cm range (the driver reads a
// range of 0 as no bottom).

#include <array>
#include <cstddef>
#include <cstdint>

#include "drivers/nav/nav_sensor_config.hpp"
#include "drivers/nav/nav_stream.hpp"
#include "libuvms/navigation/local_tangent_plane.hpp"
#include "libuvms/navigation/navigation_samples.hpp"

namespace uvms::drivers {

/// One sample's bytes on its sensor's stream.
struct EncodedNavSample {
  /// Longer than any sentence we write and than our PD0 ensemble.
  static constexpr std::size_t kCapacity = 256;
  NavStream stream = NavStream::kImu;
  std::array<std::uint8_t, kCapacity> bytes{};
  std::size_t size = 0;
};

/// The stream of the sensor that sends `sample` (the table above).
[[nodiscard]] NavStream navStreamOf(const navigation::AidingSample& sample) noexcept;

/// Typed samples in, their sensors' bytes out (the table above).
class NavSampleEncoder {
 public:
  /// `sensors` gives the GPS origin and fix noise and the DVL's beam angle.
  explicit NavSampleEncoder(const NavSensorsConfig& sensors);

  /// One $VNYMR line: the IMU sample's rate and specific force and the
  /// unit's attitude. Allocation-free; false if not encoded.
  [[nodiscard]] bool encodeImu(const navigation::ImuSample& imu,
                               const navigation::AttitudeSample& attitude,
                               EncodedNavSample& out) noexcept;
  /// The sample in its sensor's format. Allocation-free; false if not
  /// encoded, a position fix without a configured GPS included.
  [[nodiscard]] bool encodeAiding(double wire_time, const navigation::AidingSample& sample,
                                  EncodedNavSample& out) noexcept;

 private:
  const NavSensorsConfig sensors_;
  const navigation::LocalTangentPlane plane_;
  std::uint32_t ensemble_ = 0;
};

}  // namespace uvms::drivers
