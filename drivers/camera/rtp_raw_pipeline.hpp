#pragma once

// The GStreamer pipelines of the emulator's camera stream: uncompressed
// video as RTP (RFC 4175, 8-bit BGR, the gray level in all three channels)
// on UDP. Uncompressed, so the AprilTag corners the vehicle detects are
// those of the rendered frame; BGR, because rtpvrawpay carries no
// grayscale format in GStreamer 1.22. An 800 x 600 frame is 1.44 MB: the
// payloader's MTU is raised to 60000 bytes (loopback carries 64 KiB
// datagrams), 24 datagrams a frame, and the receiver's socket buffer to
// 8 MB (four frames) so a late reader does not lose packets of a frame.

#include <string>

#include <opencv2/core.hpp>

#include "drivers/camera/camera_source_config.hpp"

namespace uvms::drivers {

/// Receiver for cv::VideoCapture (CAP_GSTREAMER): udpsrc bound to the
/// source's address and port, depayloaded, into an appsink that keeps only
/// the newest frame.
[[nodiscard]] std::string rtpRawReceivePipeline(const RtpRawSource& source, cv::Size image_size);

/// Sender for cv::VideoWriter (CAP_GSTREAMER, 8-bit gray frames): appsrc,
/// gray to BGR, payloader, udpsink to `host`:`port`.
[[nodiscard]] std::string rtpRawSendPipeline(const std::string& host, int port);

}  // namespace uvms::drivers
