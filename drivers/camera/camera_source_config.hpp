#pragma once

// Which driver delivers the forward camera's frames, and how it is opened:
// the `source:` section of CAMERA.yaml (apps/config/camera.yaml) or the
// `camera:` section of a hardware YAML, which replaces it for that set-up
// (girona1000_hw_emulated.yaml points the vehicle at the emulator's stream).
// The simulator ignores both. docs/camera.md has the format:
//
//   {type: aravis, camera_id: "", rate: 10, exposure: 0.008, gain: 0,
//    buffers: 4, timestamps: camera, latency: 0, frame_timeout: 1.0}
//   {type: opencv, api: v4l2 | gstreamer | ffmpeg | images | any,
//    uri: "/dev/video0", rate: 10, latency: 0.03}
//   {type: rtp_raw, address: 127.0.0.1, port: 5600, rate: 10, latency: 0.005}
//
// `rate` [Hz] is the camera's frame rate (the late-frame count's period and
// the rate a GigE camera is set to); `latency` [s] is the delay between the
// exposure and the moment the frame's time is taken (arrival, or the
// camera's own time stamp), subtracted from it; `frame_timeout` [s] is how
// long the camera's watchdog (mission::CameraHealth) waits for a frame
// before the camera is in fault and a localization fails.

#include <optional>
#include <string>
#include <variant>

#include "libuvms/config/config_node.hpp"

namespace uvms::drivers {

/// The cv::VideoCapture backend a source is opened with: chosen, never probed.
enum class CaptureApi { kV4l2, kGstreamer, kFfmpeg, kImages, kAny };

/// A camera read through cv::VideoCapture: a V4L2 device (path or index), a
/// stream URL or file (FFmpeg), a GStreamer pipeline ending in an appsink, or
/// an image sequence (printf pattern).
struct OpenCvSource {
  CaptureApi api = CaptureApi::kAny;
  std::string uri;
};

/// Where a GigE Vision timestamp comes from.
enum class FrameTimestamps {
  kCamera,   ///< the camera's buffer time stamp, mapped onto our clock
  kArrival,  ///< our clock when the buffer is handed to us
};

/// A GenICam camera through Aravis (GigE Vision or USB3 Vision).
struct AravisSource {
  std::string camera_id;           ///< Aravis id, serial or IP address; "" = the first found
  std::optional<double> exposure;  ///< [s] exposure time; unset: the camera's setting
  std::optional<double> gain;      ///< [dB]; unset: the camera's setting
  int buffers = 4;                 ///< buffers in the stream's pool, allocated at start
  FrameTimestamps timestamps = FrameTimestamps::kCamera;
};

/// Raw RTP video (RFC 4175, 8-bit BGR) on UDP: the emulator's stream, read
/// through the OpenCV driver with a GStreamer pipeline built from these.
struct RtpRawSource {
  std::string address = "127.0.0.1";  ///< IPv4 address the receiver binds
  int port = 5600;                    ///< UDP port
};

/// One `source:` section.
struct CameraSourceConfig {
  std::variant<OpenCvSource, AravisSource, RtpRawSource> driver;
  double rate = 10.0;    ///< [Hz] frames per second the camera delivers
  double latency = 0.0;  ///< [s] subtracted from the frame's arrival or camera time
  /// [s] at least two frame periods (below, one late frame faults the
  /// camera). Default ESTIMATE: ten frame periods, far above a frame's
  /// processing on the vision worker and the stream's jitter, and short
  /// against the localization's minimum collection (3 s): 1 s at 10 Hz.
  double frame_timeout = 1.0;
};

/// Frame periods in frame_timeout when the section does not set it.
constexpr double kDefaultFrameTimeoutPeriods = 10.0;

/// Reads a source section; an unknown key or type, a missing key, a
/// malformed number or one out of range is a ConfigError (file:line:col).
[[nodiscard]] CameraSourceConfig loadCameraSourceConfig(const ConfigNode& node);

/// The source a set-up uses: the hardware YAML's `camera:` section when it
/// has one, else CAMERA.yaml's `source:`; a ConfigError at the camera YAML
/// when neither has one.
[[nodiscard]] ConfigNode selectCameraSource(const ConfigNode& hardware, const ConfigNode& camera);

/// The API's YAML spelling ("v4l2", ...), for messages.
[[nodiscard]] const char* captureApiName(CaptureApi api) noexcept;

}  // namespace uvms::drivers
