#include "drivers/camera/camera_source_config.hpp"

#include <arpa/inet.h>
#include <array>
#include <utility>

#include "drivers/common/config_int.hpp"

namespace uvms::drivers {
namespace {

constexpr std::array<std::pair<const char*, CaptureApi>, 5> kApis{
    {{"v4l2", CaptureApi::kV4l2},
     {"gstreamer", CaptureApi::kGstreamer},
     {"ffmpeg", CaptureApi::kFfmpeg},
     {"images", CaptureApi::kImages},
     {"any", CaptureApi::kAny}}};

CaptureApi parseApi(const ConfigNode& node) {
  const std::string name = node.as<std::string>();
  for (const auto& [spelling, api] : kApis) {
    if (name == spelling) {
      return api;
    }
  }
  node.fail("unknown api '" + name + "' (expected v4l2, gstreamer, ffmpeg, images or any)");
}

OpenCvSource loadOpenCv(const ConfigNode& node) {
  OpenCvSource source;
  source.api = parseApi(node["api"]);
  source.uri = node.get<std::string>("uri");
  if (source.uri.empty()) {
    node["uri"].fail("empty uri");
  }
  return source;
}

AravisSource loadAravis(const ConfigNode& node) {
  AravisSource source;
  source.camera_id = node.get<std::string>("camera_id", "");
  // A GigE camera's exposure runs from microseconds to about a second; a
  // larger number is a unit mistake (microseconds written as seconds).
  if (node.has("exposure")) {
    source.exposure = node.getInRange("exposure", 1e-6, 1.0);
  }
  if (node.has("gain")) {
    source.gain = node.getInRange("gain", 0.0, 48.0);
  }
  source.buffers = intInRange(node, "buffers", 2, 64, 4);
  if (const auto timestamps = node.optional("timestamps")) {
    const std::string kind = timestamps->as<std::string>();
    if (kind == "camera") {
      source.timestamps = FrameTimestamps::kCamera;
    } else if (kind == "arrival") {
      source.timestamps = FrameTimestamps::kArrival;
    } else {
      timestamps->fail("expected 'camera' or 'arrival', got '" + kind + "'");
    }
  }
  return source;
}

RtpRawSource loadRtpRaw(const ConfigNode& node) {
  RtpRawSource source;
  source.address = node.get<std::string>("address");
  in_addr parsed{};
  if (inet_pton(AF_INET, source.address.c_str(), &parsed) != 1) {
    node["address"].fail("'" + source.address + "' is not an IPv4 address");
  }
  source.port = intInRange(node, "port", 1, 65535);
  return source;
}

}  // namespace

CameraSourceConfig loadCameraSourceConfig(const ConfigNode& node) {
  CameraSourceConfig config;
  const std::string type = node.get<std::string>("type");
  if (type == "opencv") {
    node.expectOnly({"type", "api", "uri", "rate", "latency", "frame_timeout"});
    config.driver = loadOpenCv(node);
  } else if (type == "aravis") {
    node.expectOnly({"type", "camera_id", "exposure", "gain", "buffers", "timestamps", "rate",
                     "latency", "frame_timeout"});
    config.driver = loadAravis(node);
  } else if (type == "rtp_raw") {
    node.expectOnly({"type", "address", "port", "rate", "latency", "frame_timeout"});
    config.driver = loadRtpRaw(node);
  } else {
    node["type"].fail("unknown camera source type '" + type +
                      "' (expected opencv, aravis or rtp_raw)");
  }
  config.rate = node.getInRange("rate", 0.1, 1000.0);
  // A second of delay is no longer a latency but a broken clock or pipeline.
  config.latency = node.getInRange("latency", 0.0, 1.0, 0.0);
  const double period = 1.0 / config.rate;
  config.frame_timeout =
      node.getInRange("frame_timeout", 2.0 * period, 60.0, kDefaultFrameTimeoutPeriods * period);
  return config;
}

ConfigNode selectCameraSource(const ConfigNode& hardware, const ConfigNode& camera) {
  if (const auto section = hardware.optional("camera")) {
    return *section;
  }
  if (const auto section = camera.optional("source")) {
    return *section;
  }
  camera.fail("no camera source: neither the hardware YAML's 'camera' nor this file's 'source'");
}

const char* captureApiName(CaptureApi api) noexcept {
  for (const auto& [spelling, value] : kApis) {
    if (value == api) {
      return spelling;
    }
  }
  return "?";
}

}  // namespace uvms::drivers
