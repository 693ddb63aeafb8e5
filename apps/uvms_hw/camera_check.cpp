#include "apps/uvms_hw/camera_check.hpp"

#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "apps/common/json_writer.hpp"
#include "apps/common/steady_clock.hpp"
#include "drivers/camera/camera_source_config.hpp"
#include "drivers/camera/open_camera.hpp"
#include "drivers/vision/camera_model.hpp"
#include "drivers/vision/tag_detector.hpp"

namespace uvms::apps {

int checkCamera(const ConfigNode& hardware, const ConfigNode& camera, int frames,
                std::ostream& out) {
  const drivers::CameraConfig config = drivers::loadCameraConfig(camera);
  SteadyClock clock;
  const std::unique_ptr<drivers::CameraDriver> driver =
      drivers::openCamera(drivers::selectCameraSource(hardware, camera),
                          cv::Size(config.model.width, config.model.height), clock);
  drivers::TagDetector detector(config.model, config.tag_size);
  std::vector<drivers::TagDetection> detections;
  std::map<int, int> tags;  // id -> frames it was detected in
  drivers::CameraFrame frame;
  double first = 0.0;
  double last = 0.0;
  int grabbed = 0;
  while (grabbed < frames && driver->grab(frame)) {
    if (grabbed == 0) {
      first = frame.stamp;
    }
    last = frame.stamp;
    ++grabbed;
    detector.detect(frame.image, detections);
    for (const drivers::TagDetection& detection : detections) {
      ++tags[detection.id];
    }
  }
  const drivers::CameraStatistics& s = driver->statistics();
  JsonWriter json(out);
  json.beginObject();
  json.key("camera").beginObject();
  json.key("width").value(config.model.width);
  json.key("height").value(config.model.height);
  json.key("frames").value(static_cast<double>(s.frames));
  json.key("failed_grabs").value(static_cast<double>(s.failed_grabs));
  json.key("late_frames").value(static_cast<double>(s.late_frames));
  json.key("dropped_frames").value(static_cast<double>(s.dropped_frames));
  json.key("mean_period").value(grabbed > 1 ? (last - first) / (grabbed - 1) : 0.0);
  json.key("tags").beginArray();
  for (const auto& [id, count] : tags) {
    json.beginObject().key("id").value(id).key("frames").value(count).endObject();
  }
  json.endArray();
  json.key("failure").value(driver->failure());
  json.endObject();
  json.endObject();
  out << "\n";
  return grabbed == frames ? 0 : 1;
}

}  // namespace uvms::apps
