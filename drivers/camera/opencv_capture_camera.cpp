#include "drivers/camera/opencv_capture_camera.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace uvms::drivers {
namespace {

bool isDeviceIndex(const std::string& uri) {
  return !uri.empty() &&
         std::all_of(uri.begin(), uri.end(), [](unsigned char c) { return std::isdigit(c); });
}

int backendOf(CaptureApi api) {
  switch (api) {
    case CaptureApi::kV4l2:
      return cv::CAP_V4L2;
    case CaptureApi::kGstreamer:
      return cv::CAP_GSTREAMER;
    case CaptureApi::kFfmpeg:
      return cv::CAP_FFMPEG;
    case CaptureApi::kImages:
      return cv::CAP_IMAGES;
    case CaptureApi::kAny:
      break;
  }
  return cv::CAP_ANY;
}

std::string sizeText(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

}  // namespace

OpenCvCaptureCamera::OpenCvCaptureCamera(const OpenCvSource& source,
                                         const CameraSourceConfig& timing, cv::Size image_size,
                                         const Clock& clock)
    : name_(std::string(captureApiName(source.api)) + " '" + source.uri + "'"),
      image_size_(image_size),
      latency_(timing.latency),
      clock_(clock),
      cadence_(timing.rate) {
  const int backend = backendOf(source.api);
  const bool opened = source.api == CaptureApi::kV4l2 && isDeviceIndex(source.uri)
                          ? video_.open(std::stoi(source.uri), backend)
                          : video_.open(source.uri, backend);
  if (!opened) {
    throw std::runtime_error("camera: cannot open " + name_);
  }
  if (source.api == CaptureApi::kV4l2) {
    // A driver may ignore the request; grab() then reports the size mismatch.
    video_.set(cv::CAP_PROP_FRAME_WIDTH, image_size.width);
    video_.set(cv::CAP_PROP_FRAME_HEIGHT, image_size.height);
  }
}

bool OpenCvCaptureCamera::fail(const std::string& why) {
  ++statistics_.failed_grabs;
  failure_ = why;
  return false;
}

bool OpenCvCaptureCamera::grab(CameraFrame& frame) {
  if (!video_.read(raw_) || raw_.empty()) {
    return fail("end of stream (" + name_ + ")");
  }
  const double arrival = clock_.now();
  if (raw_.cols != image_size_.width || raw_.rows != image_size_.height) {
    return fail("frame is " + sizeText(raw_.cols, raw_.rows) + ", calibration is " +
                sizeText(image_size_.width, image_size_.height) + " (" + name_ + ")");
  }
  if (raw_.depth() != CV_8U ||
      (raw_.channels() != 1 && raw_.channels() != 3 && raw_.channels() != 4)) {
    return fail("unsupported pixel format (OpenCV type " + std::to_string(raw_.type()) + ", " +
                name_ + ")");
  }
  if (raw_.channels() == 1) {
    raw_.copyTo(frame.image);
  } else {
    cv::cvtColor(raw_, frame.image,
                 raw_.channels() == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
  }
  frame.stamp = arrival - latency_;
  cadence_.onFrame(arrival, statistics_);
  failure_.clear();
  return true;
}

}  // namespace uvms::drivers
