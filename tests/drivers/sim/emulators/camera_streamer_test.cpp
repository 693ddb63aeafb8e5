// The emulator's camera end to end on a live transport: the streamer sends
// frames the simulator's marker renderer drew as raw RTP video on UDP over
// 127.0.0.1, the vehicle's camera driver (openCamera on an rtp_raw section)
// receives them, and the project's AprilTag detector finds the same tags
// with the same corners as on the rendered frames. The frames are rendered
// before the stream starts and cued at the camera's rate in real time (the
// transport is real: its rate is part of what is checked), so that the
// render's cost (docs/benchmarks.md) does not compete with the transport on
// this shared machine; the driver's clock is the steady clock.

#include "drivers/sim/emulators/camera_streamer.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "drivers/camera/open_camera.hpp"
#include "drivers/vision/tag_detector.hpp"
#include "tests/drivers/sim/emulators/camera_scene.hpp"
#include "tests/support/live_io.hpp"

namespace uvms::drivers::emulators {
namespace {

constexpr double kRate = 10.0;  // [Hz] the Girona1000's camera (camera.yaml)
constexpr int kExposures = 30;

// A camera delivering pre-rendered frames on cue, as SimCamera delivers
// its exposures: grab() waits for the next cue and copies that frame.
class CuedCamera final : public CameraDevice {
 public:
  explicit CuedCamera(const std::vector<cv::Mat>& frames) : frames_(frames) {}
  bool grab(CameraFrame& frame) override {
    std::unique_lock<std::mutex> lock(mutex_);
    cued_.wait(lock, [this] { return closed_ || cues_ > delivered_; });
    if (closed_) {
      return false;
    }
    delivered_ = cues_;
    frames_[index_].copyTo(frame.image);
    frame.stamp = static_cast<double>(index_) / kRate;
    return true;
  }
  void cue(int index) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      index_ = static_cast<std::size_t>(index);
      ++cues_;
    }
    cued_.notify_all();
  }
  void close() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      closed_ = true;
    }
    cued_.notify_all();
  }

 private:
  const std::vector<cv::Mat>& frames_;
  std::mutex mutex_;
  std::condition_variable cued_;
  std::size_t index_ = 0;
  int cues_ = 0;
  int delivered_ = 0;
  bool closed_ = false;
};

class CameraStreamerTest : public ::testing::Test {
 protected:
  CameraStreamerTest() {
    references_.resize(kExposures);
    corrupted_.resize(kExposures);
    for (int k = 0; k < kExposures; ++k) {
      renderer_.render(testing::CameraStreamScene::pose(k), references_[k]);
      references_[k].copyTo(corrupted_[k]);
      corruptFrame(corrupted_[k]);
    }
  }

  void TearDown() override {
    done_ = true;
    if (exposer_.joinable()) {
      exposer_.join();
    }
    if (streamer_) {
      streamer_->stop();
    }
  }

  // Starts the streamer and the cues: frame k at t0 + k / rate on the
  // steady clock, `tick(k)` first (the emulator's device update); after the
  // last frame that one again, so that a receiver waiting for it is never
  // left blocked, until TearDown. Then opens the receiver, which waits for
  // the first frame (OpenCV negotiates its size from it).
  template <typename Tick>
  void start(Tick tick) {
    const int port = testing::freeUdpPort();
    streamer_ = std::make_unique<CameraStreamer>(
        camera_, [this] { camera_.close(); }, "127.0.0.1", port, size(), kRate);
    exposer_ = std::thread([this, tick] {
      const auto t0 = std::chrono::steady_clock::now() + std::chrono::milliseconds(200);
      for (int k = 0; !done_; ++k) {
        std::this_thread::sleep_until(t0 + std::chrono::duration<double>(k / kRate));
        tick(k);
        if (k < kExposures) {
          cued_at_[static_cast<std::size_t>(k)] = clock_.now();
        }
        camera_.cue(std::min(k, kExposures - 1));
      }
    });
    driver_ = openCamera(ConfigNode::parse("{type: rtp_raw, address: 127.0.0.1, port: " +
                                               std::to_string(port) + ", rate: 10}",
                                           "hw.yaml"),
                         size(), clock_);
  }

  cv::Size size() const { return {scene_.camera.width, scene_.camera.height}; }

  // Index of the frame in `frames` that `image` equals exactly, or -1.
  static int matching(const cv::Mat& image, const std::vector<cv::Mat>& frames) {
    for (std::size_t k = 0; k < frames.size(); ++k) {
      if (cv::norm(image, frames[k], cv::NORM_INF) == 0.0) {
        return static_cast<int>(k);
      }
    }
    return -1;
  }

  testing::CameraStreamScene scene_;
  MarkerRenderer renderer_{scene_.camera, scene_.structure, scene_.options};
  std::vector<cv::Mat> references_;
  std::vector<cv::Mat> corrupted_;
  CuedCamera camera_{references_};
  testing::SteadyTestClock clock_;
  std::atomic<bool> done_{false};
  std::vector<double> cued_at_ = std::vector<double>(kExposures, 0.0);  // [s] steady clock
  std::unique_ptr<CameraStreamer> streamer_;
  std::thread exposer_;
  std::unique_ptr<CameraDriver> driver_;
};

TEST_F(CameraStreamerTest, TheDriverReceivesTheRenderedFramesLosslessAtTheCameraRate) {
  start([](int) {});
  TagDetector detector(scene_.camera, 0.15);
  std::vector<double> arrivals;
  std::vector<std::size_t> indices;
  int last = -1;
  double worst_corner_shift = 0.0;  // [px] received vs rendered frame's detection
  double worst_corner_error = 0.0;  // [px] received frame's detection vs the true corners
  double corner_error_sum = 0.0;
  int corners = 0;
  int detected_frames = 0;
  CameraFrame frame;
  while (last < kExposures - 1) {
    ASSERT_TRUE(driver_->grab(frame)) << driver_->failure();
    arrivals.push_back(frame.stamp);  // latency 0: the arrival time
    const int k = matching(frame.image, references_);
    ASSERT_GE(k, 0) << "frame " << arrivals.size() << " is no rendered frame";
    indices.push_back(static_cast<std::size_t>(k));
    // In order and none lost once the receiver is open.
    ASSERT_TRUE(last < 0 || k == last + 1) << "frame " << k << " after " << last;
    last = k;
    if (k % 4 != 0) {
      continue;  // detection on every fourth frame keeps the receiver light
    }
    // The project's detector on what arrived and on what was rendered.
    std::map<int, TagDetection> sent;
    for (const TagDetection& d : detector.detect(references_[k])) {
      sent[d.id] = d;
    }
    EXPECT_EQ(sent.size(), 4u) << "frame " << k;
    const std::vector<TagDetection> received = detector.detect(frame.image);
    EXPECT_EQ(received.size(), sent.size());
    std::map<int, MarkerProjection> truth;
    for (const MarkerProjection& m :
         renderer_.visibleMarkers(testing::CameraStreamScene::pose(k))) {
      truth[m.id] = m;
    }
    for (const TagDetection& d : received) {
      ASSERT_EQ(sent.count(d.id), 1u) << "tag " << d.id;
      ASSERT_EQ(truth.count(d.id), 1u) << "tag " << d.id;
      for (std::size_t c = 0; c < 4; ++c) {
        worst_corner_shift =
            std::max(worst_corner_shift, (d.corners[c] - sent[d.id].corners[c]).norm());
        const double error = (d.corners[c] - truth[d.id].corners[c]).norm();
        worst_corner_error = std::max(worst_corner_error, error);
        corner_error_sum += error;
        ++corners;
      }
    }
    ++detected_frames;
  }
  done_ = true;
  exposer_.join();
  streamer_->update(0.0);

  // Lossless: the corners are where the rendered frame has them.
  EXPECT_GE(detected_frames, 5);
  EXPECT_EQ(worst_corner_shift, 0.0);
  // And so where the camera model projects them, within the detector's
  // accuracy on rendered tags (tag_detector_test: each corner < 1 px).
  EXPECT_LT(worst_corner_error, 1.0);
  // The rate: every frame from the first the receiver got (its pipeline
  // takes up to a second to start), at a mean period within 5 % of 0.1 s.
  ASSERT_GE(arrivals.size(), 15u);
  const double mean_period =
      (arrivals.back() - arrivals.front()) / static_cast<double>(arrivals.size() - 1);
  EXPECT_NEAR(mean_period, 1.0 / kRate, 0.05 / kRate);
  EXPECT_EQ(driver_->statistics().dropped_frames, 0u);
  EXPECT_EQ(driver_->statistics().failed_grabs, 0u);
  EXPECT_GE(streamer_->stats().sent, arrivals.size());
  // The transport's delay, cue to arrival (the render comes on top in the
  // emulator): each frame is in before the next is due.
  double latency_sum = 0.0;
  double latency_max = 0.0;
  for (std::size_t i = 0; i < arrivals.size(); ++i) {
    const double latency = arrivals[i] - cued_at_[indices[i]];
    EXPECT_GT(latency, 0.0);
    latency_sum += latency;
    latency_max = std::max(latency_max, latency);
  }
  EXPECT_LT(latency_max, 1.0 / kRate);
  std::cout << "frames " << arrivals.size() << " from frame " << indices.front() << ", mean period "
            << mean_period << " s, late " << driver_->statistics().late_frames
            << ", corner error vs truth mean " << corner_error_sum / corners << " px, max "
            << worst_corner_error << " px, transport latency mean "
            << latency_sum / static_cast<double>(arrivals.size()) << " s, max " << latency_max
            << " s\n";
}

TEST_F(CameraStreamerTest, CorruptSilentAndLateFaultsReachTheDriver) {
  // Exposures 10-12 corrupt, 16-21 silent, 24-25 late by 0.3 s: the
  // schedule's changes, applied by the device update before the exposure.
  start([this](int k) {
    setFault(streamer_->faults(), FaultKind::kCorrupt, k >= 10 && k < 13);
    setFault(streamer_->faults(), FaultKind::kSilent, k >= 16 && k < 22);
    setFault(streamer_->faults(), FaultKind::kLate, k >= 24 && k < 26, 0.3);
    streamer_->update(k / kRate);
  });
  std::vector<int> plain;
  std::vector<int> damaged;
  std::vector<double> arrivals;
  CameraFrame frame;
  while (plain.empty() || plain.back() != kExposures - 1) {
    ASSERT_TRUE(driver_->grab(frame)) << driver_->failure();
    const int k = matching(frame.image, references_);
    const int c = k >= 0 ? -1 : matching(frame.image, corrupted_);
    ASSERT_TRUE(k >= 0 || c >= 0) << "a frame that was neither sent nor corrupted";
    (k >= 0 ? plain : damaged).push_back(k >= 0 ? k : c);
    if (k >= 0) {
      arrivals.push_back(frame.stamp);
    }
  }
  done_ = true;
  exposer_.join();
  streamer_->update(0.0);

  // Late: a frame cued while the fault held arrived 0.3 s after its cue.
  double latest = 0.0;
  for (std::size_t i = 0; i < plain.size(); ++i) {
    if (plain[i] >= 24 && plain[i] < 26) {
      latest = std::max(latest, arrivals[i] - cued_at_[static_cast<std::size_t>(plain[i])]);
    }
  }
  EXPECT_GE(latest, 0.3);

  // The worker samples the faults when it sends a frame, up to a frame
  // period after its exposure's tick: the first and last frame of each
  // fault may fall either way.
  ASSERT_FALSE(damaged.empty());
  for (const int k : damaged) {
    EXPECT_TRUE(k >= 9 && k <= 12) << "frame " << k << " corrupted outside the fault";
  }
  for (const int k : plain) {
    EXPECT_NE(k, 11) << "frame 11 sent clean while corrupt";
    EXPECT_FALSE(k >= 16 && k < 21) << "frame " << k << " sent while silent";
  }
  // The silence (six frame slots without a frame) and the delay, seen by
  // the driver.
  EXPECT_GE(driver_->statistics().late_frames, 2u);
  EXPECT_GE(driver_->statistics().dropped_frames, 5u);
  EXPECT_GE(streamer_->stats().suppressed, 5u);
  EXPECT_GE(streamer_->stats().corrupted, damaged.size());
  // The detector loses or misreads tags under the inverted bands.
  TagDetector detector(scene_.camera, 0.15);
  EXPECT_LT(detector.detect(corrupted_[11]).size(), detector.detect(references_[11]).size());
}

}  // namespace
}  // namespace uvms::drivers::emulators
