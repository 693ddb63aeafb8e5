#pragma once

// Writes typed navigation samples as a navigation recording
// (nav_recording.hpp) in the sensors' own formats, as the vehicle's sensors
// would have sent them (NavSampleEncoder: $VNYMR, PD0, $PASHR/$HEHDT,
// $GPGGA, $YXDPT), so that a simulated dive replays through the real
// drivers and filter (apps/uvms_nav). The caller gives each record its
// receive time, which is also the time of day in the sentences' UTC fields
// and the ensemble's clock.

#include <cstdint>
#include <string>

#include "drivers/nav/nav_recording.hpp"
#include "drivers/nav/nav_sample_encoder.hpp"
#include "drivers/nav/nav_sensor_config.hpp"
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
  /// The sample in its sensor's format. Allocation-free; false (counted) if
  /// not written, a position fix without a configured GPS included.
  bool recordAiding(double receive_time, const navigation::AidingSample& sample) noexcept;

  /// Hands the buffered records to the system; false on a write error.
  [[nodiscard]] bool flush() noexcept { return writer_.flush(); }
  std::uint64_t records() const noexcept { return records_; }
  /// Samples not recorded (no GPS configured for a fix, a write error).
  std::uint64_t failures() const noexcept { return failures_; }

 private:
  bool write(double receive_time, bool encoded) noexcept;

  NavRecordingWriter writer_;
  NavSampleEncoder encoder_;
  EncodedNavSample encoded_;
  std::uint64_t records_ = 0;
  std::uint64_t failures_ = 0;
};

}  // namespace uvms::drivers
