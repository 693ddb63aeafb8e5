#include "drivers/sim/emulators/camera_streamer.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <utility>

#include "drivers/camera/rtp_raw_pipeline.hpp"

namespace uvms::drivers::emulators {
namespace {

constexpr int kCorruptBand = 16;  // [rows]

}  // namespace

void corruptFrame(cv::Mat& image) {
  for (int row = kCorruptBand; row < image.rows; row += 2 * kCorruptBand) {
    cv::Mat band = image.rowRange(row, std::min(row + kCorruptBand, image.rows));
    cv::bitwise_not(band, band);
  }
}

CameraStreamer::CameraStreamer(CameraDevice& camera, std::function<void()> wake,
                               const std::string& host, int port, cv::Size image_size, double rate)
    : camera_(camera), wake_(std::move(wake)) {
  const std::string pipeline = rtpRawSendPipeline(host, port);
  if (!writer_.open(pipeline, cv::CAP_GSTREAMER, 0, rate, image_size, false)) {
    throw std::runtime_error("camera streamer: GStreamer cannot open '" + pipeline + "'");
  }
  worker_ = std::thread([this] { run(); });
}

CameraStreamer::~CameraStreamer() {
  stop();
}

void CameraStreamer::stop() noexcept {
  if (!worker_.joinable()) {
    return;
  }
  stopping_ = true;
  wake_();
  worker_.join();
  writer_.release();
}

void CameraStreamer::update(double /*now*/) noexcept {
  silent_.store(faults_.silent, std::memory_order_relaxed);
  corrupt_.store(faults_.corrupt, std::memory_order_relaxed);
  delay_.store(faults_.delay, std::memory_order_relaxed);
  stats_.sent = sent_.load(std::memory_order_relaxed);
  stats_.suppressed = suppressed_.load(std::memory_order_relaxed);
  stats_.corrupted = corrupted_.load(std::memory_order_relaxed);
}

void CameraStreamer::run() noexcept {
  CameraFrame frame;
  // The worker owns its frame; OpenCV may throw on a broken pipeline, which
  // ends the stream (the receiver sees a silent camera) rather than the
  // emulator.
  try {
    while (!stopping_ && camera_.grab(frame)) {
      if (silent_.load(std::memory_order_relaxed)) {
        suppressed_.fetch_add(1, std::memory_order_relaxed);
        continue;
      }
      const double delay = delay_.load(std::memory_order_relaxed);
      if (delay > 0.0) {
        std::this_thread::sleep_for(std::chrono::duration<double>(delay));
      }
      if (corrupt_.load(std::memory_order_relaxed)) {
        corruptFrame(frame.image);
        corrupted_.fetch_add(1, std::memory_order_relaxed);
      }
      writer_.write(frame.image);
      sent_.fetch_add(1, std::memory_order_relaxed);
    }
  } catch (const std::exception&) {
    stopping_ = true;
  }
}

}  // namespace uvms::drivers::emulators
