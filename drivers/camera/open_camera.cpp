#include "drivers/camera/open_camera.hpp"

#include "drivers/camera/aravis_camera.hpp"
#include "drivers/camera/camera_source_config.hpp"
#include "drivers/camera/opencv_capture_camera.hpp"
#include "drivers/camera/rtp_raw_pipeline.hpp"

namespace uvms::drivers {

std::unique_ptr<CameraDriver> openCamera(const ConfigNode& source, cv::Size image_size,
                                         const Clock& clock) {
  const CameraSourceConfig config = loadCameraSourceConfig(source);
  if (const auto* opencv = std::get_if<OpenCvSource>(&config.driver)) {
    return std::make_unique<OpenCvCaptureCamera>(*opencv, config, image_size, clock);
  }
  if (const auto* aravis = std::get_if<AravisSource>(&config.driver)) {
    return std::make_unique<AravisCamera>(*aravis, config, image_size, clock);
  }
  const OpenCvSource stream{
      CaptureApi::kGstreamer,
      rtpRawReceivePipeline(std::get<RtpRawSource>(config.driver), image_size)};
  return std::make_unique<OpenCvCaptureCamera>(stream, config, image_size, clock);
}

}  // namespace uvms::drivers
