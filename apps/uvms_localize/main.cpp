// uvms_localize: structure localization on a recording, as JSON.
//
// Runs what the mission's LocalizeStructure runs — AprilTag detection, the
// marker map, the cylinder fit and the setpoint generation — on recorded
// frames (FRAMES.csv with the navigation pose of every image), so a dive or
// a simulation can be re-localized and inspected offline. Formats: README.md.

#include <iostream>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "apps/common/app_main.hpp"
#include "apps/common/cli.hpp"
#include "apps/common/config_paths.hpp"
#include "apps/common/json_writer.hpp"
#include "drivers/vision/camera_model.hpp"
#include "drivers/vision/frame_recording.hpp"
#include "libuvms/config/config_node.hpp"
#include "libuvms/localization/cylinder_fit.hpp"
#include "libuvms/localization/marker_map.hpp"
#include "libuvms/localization/setpoints.hpp"
#include "mission/runtime/localizer_config.hpp"
#include "mission/runtime/marker_collector.hpp"

namespace {

constexpr int kLocalizationFailed = 3;

constexpr const char* kUsage =
    "usage: uvms_localize --camera CAMERA.yaml --frames FRAMES.csv [--config FILE]\n"
    "\n"
    "Detects the AprilTags of every frame, puts them in NED with the frame's navigation\n"
    "pose, fits the structure's cylinder to the trusted markers and generates the attach\n"
    "and probe setpoints. Prints JSON: status, trusted markers, cylinder (centre, radius,\n"
    "top depth, residual RMS, covariance), attach pose and probe poses — or the failure\n"
    "and its reason. --config defaults to localization.yaml in the config directory.\n"
    "Exit status: 0 localized, 3 localization failed (JSON says why), 1 bad input,\n"
    "2 usage error.\n";

void writePose(uvms::apps::JsonWriter& json, const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  json.beginObject();
  json.key("position").value(Eigen::VectorXd(pose.translation()));
  json.key("quaternion").value(Eigen::VectorXd(Eigen::Vector4d(q.w(), q.x(), q.y(), q.z())));
  json.endObject();
}

void writeIds(uvms::apps::JsonWriter& json, const std::vector<int>& ids) {
  json.beginArray();
  for (const int id : ids) {
    json.value(id);
  }
  json.endArray();
}

int run(int argc, char** argv) {
  using uvms::apps::UsageError;
  const uvms::apps::CommandLine cli(
      argc, argv, {{"--camera", 1}, {"--frames", 1}, {"--config", 1}, {"--help", 0}});
  if (cli.has("--help")) {
    std::cout << kUsage;
    return 0;
  }
  if (!cli.positional().empty()) {
    throw UsageError("unexpected argument '" + cli.positional().front() + "'");
  }
  if (!cli.has("--camera") || !cli.has("--frames")) {
    throw UsageError("--camera CAMERA.yaml and --frames FRAMES.csv are required");
  }

  // Every file is read and checked before the first image is processed.
  const uvms::mission::LocalizerConfig config = uvms::mission::loadLocalizerConfig(
      uvms::ConfigNode::loadFile(
          cli.value("--config", uvms::apps::defaultConfigFile("localization.yaml"))),
      uvms::ConfigNode::loadFile(cli.value("--camera", "")));
  const uvms::drivers::CameraConfig& camera = config.camera;
  const std::string frames_path = cli.value("--frames", "");
  const std::vector<uvms::drivers::RecordedFrame> frames =
      uvms::drivers::loadFrameRecording(frames_path);

  uvms::mission::MarkerCollector collector(config);
  for (const uvms::drivers::RecordedFrame& frame : frames) {
    const std::string where = frames_path + ":" + std::to_string(frame.line) + ": ";
    const cv::Mat image = cv::imread(frame.image_path, cv::IMREAD_GRAYSCALE);
    if (image.empty()) {
      throw uvms::drivers::RecordingError(where + "cannot read image '" + frame.image_path + "'");
    }
    if (image.cols != camera.model.width || image.rows != camera.model.height) {
      throw uvms::drivers::RecordingError(where + "image is " + std::to_string(image.cols) + "x" +
                                          std::to_string(image.rows) + ", the camera is " +
                                          std::to_string(camera.model.width) + "x" +
                                          std::to_string(camera.model.height));
    }
    if (!collector.add(image, frame.world_T_body).pose_valid) {
      throw uvms::drivers::RecordingError(where + "the recorded body pose is not a valid pose");
    }
  }

  const uvms::MarkerMap& map = collector.map();
  const std::vector<uvms::MarkerEstimate> markers = map.estimates();
  const uvms::CylinderFit fit = uvms::fitCylinder(markers, config.cylinder);

  uvms::apps::JsonWriter json(std::cout);
  json.beginObject();
  json.key("status").value(fit.ok() ? "ok" : "failed");
  json.key("frames").value(static_cast<int>(frames.size()));
  json.key("detections").value(collector.detectionsTotal());
  json.key("accepted_detections").value(collector.acceptedTotal());
  json.key("trusted_markers").value(map.trustedCount());
  for (const bool trusted : {true, false}) {
    json.key(trusted ? "markers" : "untrusted_markers").beginArray();
    for (const uvms::MarkerEstimate& marker : markers) {
      if (marker.trusted != trusted) {
        continue;
      }
      json.beginObject();
      json.key("id").value(marker.id);
      json.key("position").value(Eigen::VectorXd(marker.position));
      json.key("observations").value(marker.observations);
      json.key("outliers").value(marker.outliers);
      json.key("spread").value(marker.spread);
      json.endObject();
    }
    json.endArray();
  }
  if (fit.ok()) {
    json.key("cylinder").beginObject();
    json.key("centre").value(Eigen::VectorXd(fit.centre));
    json.key("radius").value(fit.radius);
    json.key("top_depth").value(fit.top_depth);
    json.key("reference_id").value(fit.reference_id);
    json.key("reference_angle").value(fit.reference_angle);
    json.key("residual_rms").value(fit.residual_rms);
    json.key("covariance").rows(fit.covariance);
    json.key("inliers");
    writeIds(json, fit.inlier_ids);
    json.key("outliers");
    writeIds(json, fit.outlier_ids);
    json.endObject();
    const uvms::StructureSetpoints setpoints = uvms::generateSetpoints(fit, config.setpoints);
    json.key("attach");
    writePose(json, setpoints.attach);
    // In probing order (the stack's top, back(), first).
    json.key("probes").beginArray();
    for (auto it = setpoints.probes.rbegin(); it != setpoints.probes.rend(); ++it) {
      writePose(json, *it);
    }
    json.endArray();
  } else {
    json.key("failure").beginObject();
    json.key("reason").value(uvms::toString(fit.status));
    json.key("message").value(fit.message);
    json.endObject();
  }
  json.endObject();
  std::cout << '\n';
  return fit.ok() ? 0 : kLocalizationFailed;
}

}  // namespace

int main(int argc, char** argv) {
  return uvms::apps::runApp({"uvms_localize", kUsage, 1}, run, argc, argv);
}
