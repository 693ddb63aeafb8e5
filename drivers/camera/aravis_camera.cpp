#include "drivers/camera/aravis_camera.hpp"

#include <arv.h>
#include <cmath>
#include <stdexcept>

namespace uvms::drivers {
namespace {

// Drift allowed between the camera's clock and ours: crystal oscillators
// are specified to tens of ppm; 100 ppm (ESTIMATE) leaves a margin.
constexpr double kMaxClockDrift = 1e-4;

// Throws naming `what` and the camera when Aravis reported an error.
void check(GError* error, const std::string& camera, const std::string& what) {
  if (error == nullptr) {
    return;
  }
  const std::string message = error->message;
  g_error_free(error);
  throw std::runtime_error("camera: aravis '" + camera + "': " + what + ": " + message);
}

std::string text(const char* value) {
  return value == nullptr ? std::string("?") : std::string(value);
}

const char* statusName(ArvBufferStatus status) {
  switch (status) {
    case ARV_BUFFER_STATUS_SUCCESS:
      return "success";
    case ARV_BUFFER_STATUS_CLEARED:
      return "cleared";
    case ARV_BUFFER_STATUS_TIMEOUT:
      return "timeout";
    case ARV_BUFFER_STATUS_MISSING_PACKETS:
      return "missing packets";
    case ARV_BUFFER_STATUS_WRONG_PACKET_ID:
      return "wrong packet id";
    case ARV_BUFFER_STATUS_SIZE_MISMATCH:
      return "size mismatch";
    case ARV_BUFFER_STATUS_FILLING:
      return "filling";
    case ARV_BUFFER_STATUS_ABORTED:
      return "aborted";
    default:
      return "failed";
  }
}

}  // namespace

AravisCamera::AravisCamera(const AravisSource& source, const CameraSourceConfig& timing,
                           cv::Size image_size, const Clock& clock)
    : image_size_(image_size),
      latency_(timing.latency),
      timestamps_(source.timestamps),
      timeout_us_(std::lround(2e6 / timing.rate)),
      clock_(clock),
      device_clock_(kMaxClockDrift),
      cadence_(timing.rate) {
  const std::string id = source.camera_id.empty() ? "(first)" : source.camera_id;
  GError* error = nullptr;
  camera_ = arv_camera_new(source.camera_id.empty() ? nullptr : source.camera_id.c_str(), &error);
  check(error, id, "cannot open");
  if (camera_ == nullptr) {
    throw std::runtime_error("camera: aravis '" + id + "': no such camera");
  }
  try {
    description_ = text(arv_camera_get_vendor_name(camera_, nullptr)) + " " +
                   text(arv_camera_get_model_name(camera_, nullptr)) + " " +
                   text(arv_camera_get_device_serial_number(camera_, nullptr));
    arv_camera_set_acquisition_mode(camera_, ARV_ACQUISITION_MODE_CONTINUOUS, &error);
    check(error, id, "continuous acquisition");
    arv_camera_set_pixel_format(camera_, ARV_PIXEL_FORMAT_MONO_8, &error);
    check(error, id, "pixel format Mono8");
    arv_camera_set_region(camera_, 0, 0, image_size.width, image_size.height, &error);
    check(error, id, "region");
    if (source.exposure) {
      arv_camera_set_exposure_time(camera_, *source.exposure * 1e6, &error);  // [us]
      check(error, id, "exposure");
    }
    if (source.gain) {
      arv_camera_set_gain(camera_, *source.gain, &error);
      check(error, id, "gain");
    }
    arv_camera_set_frame_rate(camera_, timing.rate, &error);
    check(error, id, "frame rate");
    // A camera may round the region to its increments: what it will send
    // must be the calibration's size, or the intrinsics would be wrong.
    gint x = 0;
    gint y = 0;
    gint width = 0;
    gint height = 0;
    arv_camera_get_region(camera_, &x, &y, &width, &height, &error);
    check(error, id, "region");
    if (width != image_size.width || height != image_size.height) {
      throw std::runtime_error("camera: aravis '" + id + "': streams " + std::to_string(width) +
                               "x" + std::to_string(height) + ", calibration is " +
                               std::to_string(image_size.width) + "x" +
                               std::to_string(image_size.height));
    }
    const guint payload = arv_camera_get_payload(camera_, &error);
    check(error, id, "payload size");
    stream_ = arv_camera_create_stream(camera_, nullptr, nullptr, &error);
    check(error, id, "stream");
    for (int i = 0; i < source.buffers; ++i) {
      arv_stream_push_buffer(stream_, arv_buffer_new(payload, nullptr));
    }
    arv_camera_start_acquisition(camera_, &error);
    check(error, id, "start acquisition");
  } catch (...) {
    if (stream_ != nullptr) {
      g_object_unref(stream_);
    }
    g_object_unref(camera_);
    throw;
  }
}

AravisCamera::~AravisCamera() {
  arv_camera_stop_acquisition(camera_, nullptr);
  g_object_unref(stream_);
  g_object_unref(camera_);
}

bool AravisCamera::fail(const std::string& why) {
  ++statistics_.failed_grabs;
  failure_ = why;
  return false;
}

bool AravisCamera::grab(CameraFrame& frame) {
  ArvBuffer* buffer = arv_stream_timeout_pop_buffer(stream_, static_cast<guint64>(timeout_us_));
  if (buffer == nullptr) {
    return fail("no frame within " + std::to_string(timeout_us_ / 1000) + " ms");
  }
  const double arrival = clock_.now();
  const ArvBufferStatus status = arv_buffer_get_status(buffer);
  const int width = arv_buffer_get_image_width(buffer);
  const int height = arv_buffer_get_image_height(buffer);
  bool ok = false;
  if (status != ARV_BUFFER_STATUS_SUCCESS) {
    ok = fail(std::string("buffer ") + statusName(status));
  } else if (arv_buffer_get_image_pixel_format(buffer) != ARV_PIXEL_FORMAT_MONO_8) {
    ok = fail("buffer is not Mono8");
  } else if (width != image_size_.width || height != image_size_.height) {
    ok = fail("frame is " + std::to_string(width) + "x" + std::to_string(height) +
              ", calibration is " + std::to_string(image_size_.width) + "x" +
              std::to_string(image_size_.height));
  } else {
    std::size_t size = 0;
    const void* data = arv_buffer_get_image_data(buffer, &size);
    if (data == nullptr ||
        size < static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
      ok = fail("short buffer");
    } else {
      // A header over the buffer (no copy, no allocation), copied into the
      // frame, whose storage is reused from one grab to the next.
      const cv::Mat view(height, width, CV_8UC1, const_cast<void*>(data));
      view.copyTo(frame.image);
      const guint64 device_ns = arv_buffer_get_timestamp(buffer);
      const double exposed = timestamps_ == FrameTimestamps::kCamera && device_ns != 0
                                 ? device_clock_.map(static_cast<double>(device_ns) * 1e-9, arrival)
                                 : arrival;
      frame.stamp = exposed - latency_;
      cadence_.onFrame(arrival, statistics_);
      failure_.clear();
      ok = true;
    }
  }
  arv_stream_push_buffer(stream_, buffer);
  return ok;
}

}  // namespace uvms::drivers
