#include "drivers/camera/opencv_capture_camera.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

namespace uvms::drivers {
namespace {

class OpenCvCaptureCameraTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::path(::testing::TempDir()) /
                 ("uvms_camera_" +
                  std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(directory_);
    std::filesystem::create_directories(directory_);
    timing_.rate = 10.0;
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }

  // Frame k is a flat gray of 40 + 50 k with a white square whose position
  // encodes k, so that order and content can be checked after a lossy codec.
  static cv::Mat frame(int k, int channels) {
    cv::Mat image(48, 64, channels == 1 ? CV_8UC1 : CV_8UC3, cv::Scalar::all(40 + 50 * k));
    image(cv::Rect(8 + 12 * k, 16, 8, 8)).setTo(cv::Scalar::all(250));
    return image;
  }

  OpenCvSource images(const std::string& pattern) const {
    return {CaptureApi::kImages, (directory_ / pattern).string()};
  }

  void writeSequence(int count, int channels) const {
    for (int k = 0; k < count; ++k) {
      char name[32];
      std::snprintf(name, sizeof(name), "img_%03d.png", k);
      ASSERT_TRUE(cv::imwrite((directory_ / name).string(), frame(k, channels)));
    }
  }

  std::filesystem::path directory_;
  const cv::Size size_{64, 48};
  CameraSourceConfig timing_;
  ManualClock clock_{100.0};
};

TEST_F(OpenCvCaptureCameraTest, ReplaysAnImageSequenceStampedAtArrivalMinusLatency) {
  writeSequence(3, 3);  // colour files
  timing_.latency = 0.02;
  OpenCvCaptureCamera camera(images("img_%03d.png"), timing_, size_, clock_);
  CameraFrame grabbed;
  for (int k = 0; k < 3; ++k) {
    clock_.advance(0.1);
    ASSERT_TRUE(camera.grab(grabbed)) << camera.failure();
    EXPECT_DOUBLE_EQ(grabbed.stamp, 100.0 + 0.1 * (k + 1) - 0.02);
    ASSERT_EQ(grabbed.image.type(), CV_8UC1);
    EXPECT_EQ(cv::norm(grabbed.image, frame(k, 1), cv::NORM_INF), 0.0);  // PNG is lossless
  }
  grabbed.stamp = -7.0;
  EXPECT_FALSE(camera.grab(grabbed));
  EXPECT_NE(camera.failure().find("end of stream"), std::string::npos) << camera.failure();
  EXPECT_EQ(grabbed.stamp, -7.0);  // untouched
  EXPECT_EQ(camera.statistics().frames, 3u);
  EXPECT_EQ(camera.statistics().failed_grabs, 1u);
  EXPECT_EQ(camera.statistics().late_frames, 0u);
}

TEST_F(OpenCvCaptureCameraTest, CountsLateAndDroppedFramesOnTheClock) {
  writeSequence(4, 1);
  OpenCvCaptureCamera camera(images("img_%03d.png"), timing_, size_, clock_);
  CameraFrame grabbed;
  // Arrivals at 0, 0.1, 0.4 (two slots missed), 0.52 (on time within half
  // a period).
  for (const double dt : {0.0, 0.1, 0.3, 0.12}) {
    clock_.advance(dt);
    ASSERT_TRUE(camera.grab(grabbed)) << camera.failure();
  }
  EXPECT_EQ(camera.statistics().frames, 4u);
  EXPECT_EQ(camera.statistics().late_frames, 1u);
  EXPECT_EQ(camera.statistics().dropped_frames, 2u);
}

TEST_F(OpenCvCaptureCameraTest, ReplaysAVideoFileThroughFfmpeg) {
  // FFV1 (FFmpeg's lossless codec) so that the frames can be compared exactly.
  const std::string path = (directory_ / "clip.mkv").string();
  {
    cv::VideoWriter writer(path, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('F', 'F', 'V', '1'), 10.0,
                           size_, true);
    ASSERT_TRUE(writer.isOpened());
    for (int k = 0; k < 4; ++k) {
      writer.write(frame(k, 3));
    }
  }
  OpenCvCaptureCamera camera({CaptureApi::kFfmpeg, path}, timing_, size_, clock_);
  CameraFrame grabbed;
  for (int k = 0; k < 4; ++k) {
    ASSERT_TRUE(camera.grab(grabbed)) << camera.failure();
    ASSERT_EQ(grabbed.image.type(), CV_8UC1);
    EXPECT_EQ(cv::norm(grabbed.image, frame(k, 1), cv::NORM_INF), 0.0) << k;
  }
  EXPECT_FALSE(camera.grab(grabbed));
}

TEST_F(OpenCvCaptureCameraTest, ReadsAGstreamerPipeline) {
  // videotestsrc's white in GRAY8 is video-range white (ITU-R BT.601: 235).
  const OpenCvSource source{CaptureApi::kGstreamer,
                            "videotestsrc pattern=white num-buffers=2 ! "
                            "video/x-raw,format=GRAY8,width=64,height=48 ! appsink"};
  OpenCvCaptureCamera camera(source, timing_, size_, clock_);
  CameraFrame grabbed;
  ASSERT_TRUE(camera.grab(grabbed)) << camera.failure();
  ASSERT_EQ(grabbed.image.type(), CV_8UC1);
  EXPECT_EQ(cv::countNonZero(grabbed.image != 235), 0);
}

TEST_F(OpenCvCaptureCameraTest, RefusesFramesOfAnotherSizeNamingBoth) {
  ASSERT_TRUE(cv::imwrite((directory_ / "big_000.png").string(), cv::Mat(60, 80, CV_8UC1)));
  OpenCvCaptureCamera camera(images("big_%03d.png"), timing_, size_, clock_);
  CameraFrame grabbed;
  EXPECT_FALSE(camera.grab(grabbed));
  EXPECT_NE(camera.failure().find("frame is 80x60, calibration is 64x48"), std::string::npos)
      << camera.failure();
  EXPECT_TRUE(grabbed.image.empty());
  EXPECT_EQ(camera.statistics().failed_grabs, 1u);
  EXPECT_EQ(camera.statistics().frames, 0u);
}

TEST_F(OpenCvCaptureCameraTest, NamesASourceItCannotOpenWithItsApi) {
  try {
    OpenCvCaptureCamera camera({CaptureApi::kFfmpeg, (directory_ / "missing.avi").string()},
                               timing_, size_, clock_);
    FAIL() << "opened a missing file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("ffmpeg '"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("missing.avi"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace uvms::drivers
