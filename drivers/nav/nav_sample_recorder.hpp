#pragma once

// Writes typed navigation samples as a navigation recording
// (nav_recording.hpp) in the sensors' own formats, as the vehicle's sensors
// would have sent them, so that a simulated dive replays through the real
// drivers and filter (apps/uvms_nav):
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
//                                  only, one-sigma as HDOP x fix_stddev
//   HeadingSample               -> $HEHDT on `ahrs`
//   AttitudeSample              -> $PASHR on `ahrs`
// Samples carry their sensor's frame already (mounting is the filter's);
// the caller gives each record its receive time. The wire's resolution is
// the sensors': 0.001 deg and m/s^2 and 1e-6 rad/s ($VNYMR), mm/s and cm
// (PD0), mm (DPT), 1e-6 arc minute and 0.1 HDOP (GGA), 0.01 deg (HDT),
// 0.001 deg (PASHR). Sentences' UTC fields and the ensemble's clock carry the
// receive time's time of day (the host clock has no date). A DVL sample with
// bottom lock and no altitude is written with a 1 cm range (the driver
// reads a range of 0 as no bottom).

#include <cstdint>
#include <string>

#include "drivers/nav/nav_recording.hpp"
#include "drivers/nav/nav_sensor_config.hpp"
#include "libuvms/navigation/local_tangent_plane.hpp"
#include "libuvms/navigation/navigation_samples.hpp"

namespace uvms::drivers {

/// Typed samples in, a recording of the sensors' bytes out.
class NavSampleRecorder {
 public:
  /// Creates the recording at `path`; throws std::runtime_error
  /// (NavRecordingError) naming the path when it cannot. `sensors` gives the
  /// GPS origin and fix noise and the DVL's beam angle.
  NavSampleRecorder(const std::string& path, const NavSensorsConfig& sensors);

  /// One $VNYMR line: the IMU sample's rate and specific force and the
  /// unit's attitude. Allocation-free; false (counted) if not written.
  bool recordImu(double receive_time, const navigation::ImuSample& imu,
                 const navigation::AttitudeSample& attitude) noexcept;
  /// The sample in its sensor's format (table above). Allocation-free;
  /// false (counted) if not written, a position fix without a configured
  /// GPS included.
  bool recordAiding(double receive_time, const navigation::AidingSample& sample) noexcept;

  /// Hands the buffered records to the system; false on a write error.
  [[nodiscard]] bool flush() noexcept { return writer_.flush(); }
  std::uint64_t records() const noexcept { return records_; }
  /// Samples not recorded (no GPS configured for a fix, a write error).
  std::uint64_t failures() const noexcept { return failures_; }

 private:
  bool write(double receive_time, NavStream stream, const void* data, std::size_t size) noexcept;
  bool dvl(double receive_time, const navigation::DvlSample& s) noexcept;
  bool fix(double receive_time, const navigation::PositionFixSample& s) noexcept;

  NavRecordingWriter writer_;
  const NavSensorsConfig sensors_;
  const navigation::LocalTangentPlane plane_;
  std::uint32_t ensemble_ = 0;
  std::uint64_t records_ = 0;
  std::uint64_t failures_ = 0;
};

}  // namespace uvms::drivers
