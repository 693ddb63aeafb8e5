#include "drivers/camera/camera_source_config.hpp"

#include <string>

#include <gtest/gtest.h>

namespace uvms::drivers {
namespace {

CameraSourceConfig parse(const std::string& text) {
  return loadCameraSourceConfig(ConfigNode::parse(text, "CAMERA.yaml"));
}

std::string configDir() {
  return std::string(UVMS_SOURCE_DIR) + "/apps/config/";
}

TEST(CameraSourceConfig, ReadsAnOpenCvSource) {
  const CameraSourceConfig c =
      parse("{type: opencv, api: v4l2, uri: /dev/video2, rate: 15, latency: 0.03}");
  const auto& source = std::get<OpenCvSource>(c.driver);
  EXPECT_EQ(source.api, CaptureApi::kV4l2);
  EXPECT_EQ(source.uri, "/dev/video2");
  EXPECT_DOUBLE_EQ(c.rate, 15.0);
  EXPECT_DOUBLE_EQ(c.latency, 0.03);
  EXPECT_DOUBLE_EQ(c.frame_timeout, 10.0 / 15.0) << "ten frame periods unless set";
  EXPECT_EQ(std::get<OpenCvSource>(
                parse("{type: opencv, api: gstreamer, uri: 'x ! appsink', rate: 5}").driver)
                .api,
            CaptureApi::kGstreamer);
  EXPECT_DOUBLE_EQ(parse("{type: opencv, api: any, uri: f.avi, rate: 5}").latency, 0.0);
}

TEST(CameraSourceConfig, ReadsAnAravisSourceWithItsOptionalSettings) {
  const CameraSourceConfig c = parse(
      "{type: aravis, camera_id: Prosilica-02-2110A-06145, rate: 10, exposure: 0.008, gain: 6,\n"
      " buffers: 8, timestamps: arrival, latency: 0.012}");
  const auto& source = std::get<AravisSource>(c.driver);
  EXPECT_EQ(source.camera_id, "Prosilica-02-2110A-06145");
  ASSERT_TRUE(source.exposure.has_value());
  EXPECT_DOUBLE_EQ(*source.exposure, 0.008);
  ASSERT_TRUE(source.gain.has_value());
  EXPECT_DOUBLE_EQ(*source.gain, 6.0);
  EXPECT_EQ(source.buffers, 8);
  EXPECT_EQ(source.timestamps, FrameTimestamps::kArrival);

  const auto& defaults = std::get<AravisSource>(parse("{type: aravis, rate: 10}").driver);
  EXPECT_EQ(defaults.camera_id, "");
  EXPECT_FALSE(defaults.exposure.has_value());
  EXPECT_FALSE(defaults.gain.has_value());
  EXPECT_EQ(defaults.buffers, 4);
  EXPECT_EQ(defaults.timestamps, FrameTimestamps::kCamera);
}

TEST(CameraSourceConfig, ReadsAnRtpRawSource) {
  const auto& source = std::get<RtpRawSource>(
      parse("{type: rtp_raw, address: 127.0.0.1, port: 5600, rate: 10}").driver);
  EXPECT_EQ(source.address, "127.0.0.1");
  EXPECT_EQ(source.port, 5600);
}

TEST(CameraSourceConfig, ReadsTheFrameTimeout) {
  EXPECT_DOUBLE_EQ(parse("{type: aravis, rate: 10, frame_timeout: 0.5}").frame_timeout, 0.5);
  EXPECT_DOUBLE_EQ(parse("{type: aravis, rate: 10}").frame_timeout, 1.0);
}

// The vehicle's camera is a GigE camera through Aravis; the emulated set-up
// replaces it with the emulator's stream.
TEST(CameraSourceConfig, RepositoryFilesChooseAravisOnTheVehicleAndTheStreamOnTheEmulator) {
  const ConfigNode camera = ConfigNode::loadFile(configDir() + "camera.yaml");
  const ConfigNode vehicle = ConfigNode::loadFile(configDir() + "girona1000_hw.yaml");
  const ConfigNode emulated = ConfigNode::loadFile(configDir() + "girona1000_hw_emulated.yaml");
  const CameraSourceConfig on_vehicle = loadCameraSourceConfig(selectCameraSource(vehicle, camera));
  EXPECT_TRUE(std::holds_alternative<AravisSource>(on_vehicle.driver));
  EXPECT_DOUBLE_EQ(on_vehicle.rate, 10.0);
  const CameraSourceConfig on_emulator =
      loadCameraSourceConfig(selectCameraSource(emulated, camera));
  ASSERT_TRUE(std::holds_alternative<RtpRawSource>(on_emulator.driver));
  EXPECT_EQ(std::get<RtpRawSource>(on_emulator.driver).address, "127.0.0.1");
}

TEST(CameraSourceConfig, NoSourceAnywhereIsAnErrorAtTheCameraFile) {
  try {
    (void)selectCameraSource(ConfigNode::parse("bravo: {}", "hw.yaml"),
                             ConfigNode::parse("image: {}", "CAMERA.yaml"));
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("CAMERA.yaml:1:1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no camera source"), std::string::npos) << e.what();
  }
}

void expectError(const std::string& text, const std::string& where, const std::string& what) {
  try {
    (void)parse(text);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(CameraSourceConfig, BadSectionsNameTheLineColumnAndKey) {
  expectError("{type: webcam, rate: 10}", "CAMERA.yaml:1:8", "unknown camera source type 'webcam'");
  expectError("{type: opencv, api: dshow, uri: 0, rate: 10}", "CAMERA.yaml:1:21",
              "unknown api 'dshow'");
  expectError("{type: opencv, api: v4l2, uri: '', rate: 10}", "CAMERA.yaml:1:", "empty uri");
  expectError("{type: opencv, api: v4l2, rate: 10}", "CAMERA.yaml:1:", "uri");
  expectError("{type: opencv, api: v4l2, uri: 0, rate: 10, camera_id: x}",
              "CAMERA.yaml:1:", "camera_id");
  expectError("{type: aravis, rate: 10, exposure: 8000}", "CAMERA.yaml:1:", "exposure");
  expectError("{type: aravis, rate: 10, buffers: 1}", "CAMERA.yaml:1:", "buffers");
  expectError("{type: aravis, rate: 10, buffers: 2.5}", "CAMERA.yaml:1:", "buffers");
  expectError("{type: aravis, rate: 10, timestamps: gps}",
              "CAMERA.yaml:1:", "expected 'camera' or 'arrival'");
  expectError("{type: aravis, rate: 0}", "CAMERA.yaml:1:", "rate");
  expectError("{type: aravis}", "CAMERA.yaml:1:", "rate");
  expectError("{type: aravis, rate: 10, frame_timeout: 0.15}", "CAMERA.yaml:1:", "frame_timeout");
  expectError("{type: aravis, rate: 10, frame_timeout: 120}", "CAMERA.yaml:1:", "frame_timeout");
  expectError("{type: aravis, rate: 10, latency: -0.01}", "CAMERA.yaml:1:", "latency");
  expectError("{type: rtp_raw, address: localhost, port: 5600, rate: 10}",
              "CAMERA.yaml:1:", "not an IPv4 address");
  expectError("{type: rtp_raw, address: 127.0.0.1, port: 70000, rate: 10}",
              "CAMERA.yaml:1:", "port");
  expectError("type: aravis\nrate: 10\nexposur: 0.01\n", "CAMERA.yaml:3:", "exposur");
}

}  // namespace
}  // namespace uvms::drivers
