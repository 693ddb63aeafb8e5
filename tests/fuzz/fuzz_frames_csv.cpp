// FRAMES.csv of a localization recording (drivers/vision/frame_recording.hpp),
// as uvms_localize reads it: the input as the CSV file through
// loadFrameRecording, whose documented rejection is a RecordingError naming
// file and line. Invariants: every frame accepted has an image path, a
// finite stamp, a finite pose with an orthonormal rotation (the quaternion
// was normalized), and line numbers that increase.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "drivers/vision/frame_recording.hpp"
#include "tests/fuzz/fuzz_check.hpp"
#include "tests/fuzz/scratch_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const uvms::fuzz::ScratchFile file("FRAMES.csv");
  const std::string& path = file.write(data, size);
  try {
    int last_line = 0;
    for (const uvms::drivers::RecordedFrame& frame : uvms::drivers::loadFrameRecording(path)) {
      UVMS_FUZZ_CHECK(!frame.image_path.empty() && std::isfinite(frame.stamp));
      UVMS_FUZZ_CHECK(frame.line > last_line);
      last_line = frame.line;
      UVMS_FUZZ_CHECK(frame.world_T_body.matrix().allFinite());
      const Eigen::Matrix3d r = frame.world_T_body.linear();
      UVMS_FUZZ_CHECK((r.transpose() * r - Eigen::Matrix3d::Identity()).norm() < 1e-9);
    }
  } catch (const uvms::drivers::RecordingError& error) {
    UVMS_FUZZ_CHECK(std::string(error.what()).rfind(path, 0) == 0);
  }
  return 0;
}
