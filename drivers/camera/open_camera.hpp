#pragma once

// The one place a camera driver is chosen: from a source section
// (camera_source_config.hpp) to the driver that reads it. uvms_mission
// --hardware calls it with selectCameraSource(hardware YAML, CAMERA.yaml).

#include <memory>

#include <opencv2/core.hpp>

#include "drivers/camera/camera_driver.hpp"
#include "libuvms/common/clock.hpp"
#include "libuvms/config/config_node.hpp"

namespace uvms::drivers {

/// Loads `source` and opens its driver: `opencv` an OpenCvCaptureCamera,
/// `aravis` an AravisCamera, `rtp_raw` an OpenCvCaptureCamera on the
/// receiving pipeline (rtp_raw_pipeline.hpp). Frames must have
/// `image_size` (CAMERA.yaml's `image`). A bad section throws ConfigError
/// (file:line:col); a camera that cannot be opened std::runtime_error.
/// `clock` must outlive the driver.
[[nodiscard]] std::unique_ptr<CameraDriver> openCamera(const ConfigNode& source,
                                                       cv::Size image_size, const Clock& clock);

}  // namespace uvms::drivers
