#include "drivers/nav/nav_sample_recorder.hpp"

namespace uvms::drivers {

NavSampleRecorder::NavSampleRecorder(const std::string& path, const NavSensorsConfig& sensors)
    : writer_(path), encoder_(sensors) {}

bool NavSampleRecorder::write(double receive_time, bool encoded) noexcept {
  if (!encoded ||
      !writer_.write(receive_time, encoded_.stream, encoded_.bytes.data(), encoded_.size)) {
    ++failures_;
    return false;
  }
  ++records_;
  return true;
}

bool NavSampleRecorder::recordImu(double receive_time, const navigation::ImuSample& imu,
                                  const navigation::AttitudeSample& attitude) noexcept {
  return write(receive_time, encoder_.encodeImu(imu, attitude, encoded_));
}

bool NavSampleRecorder::recordAiding(double receive_time,
                                     const navigation::AidingSample& sample) noexcept {
  return write(receive_time, encoder_.encodeAiding(receive_time, sample, encoded_));
}

}  // namespace uvms::drivers
