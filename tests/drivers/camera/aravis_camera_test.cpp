// The Aravis driver against Aravis's GigE Vision fake camera
// (ArvGvFakeCamera, what arv-fake-gv-camera-0.8 runs), an implementation of
// the camera side of GVCP/GVSP we did not write, served on 127.0.0.1 in this
// process: control and stream packets go through the kernel's UDP stack as
// they would from the vehicle's camera. Its fill-pattern hook lets the test
// choose every pixel of every frame.

#include "drivers/camera/aravis_camera.hpp"

#include <arv.h>
#include <atomic>
#include <stdexcept>

#include <gtest/gtest.h>

#include "tests/support/live_io.hpp"

namespace uvms::drivers {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 240;

// Frame k: pixel (x, y) = (x + 2 y + k) mod 256, k counted by the camera.
std::atomic<int> g_filled{0};

void fillPattern(ArvBuffer* buffer, void* /*data*/, guint32 /*exposure_us*/, guint32 /*gain*/,
                 ArvPixelFormat /*format*/) {
  // Aravis 0.8.26 calls the hook with the buffer's received size still 0
  // (arv_buffer_get_data reports 0 bytes) but has checked that the buffer
  // holds width x height bytes; the fake camera sends that many.
  auto* pixels =
      static_cast<unsigned char*>(const_cast<void*>(arv_buffer_get_data(buffer, nullptr)));
  const int k = g_filled.fetch_add(1);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      pixels[y * kWidth + x] = static_cast<unsigned char>((x + 2 * y + k) & 0xff);
    }
  }
}

TEST(AravisCamera, StreamsMono8FramesFromTheGigEVisionFakeCamera) {
  ArvGvFakeCamera* fake = arv_gv_fake_camera_new(ARV_GV_FAKE_CAMERA_DEFAULT_INTERFACE, "UVMS01");
  if (fake == nullptr || !arv_gv_fake_camera_is_running(fake)) {
    if (fake != nullptr) {
      g_object_unref(fake);
    }
    GTEST_SKIP() << "Aravis's fake GigE camera could not bind its GVCP port (UDP 3956) on "
                    "127.0.0.1: another fake camera or a GigE Vision service holds it";
  }
  arv_fake_camera_set_fill_pattern(arv_gv_fake_camera_get_fake_camera(fake), fillPattern, nullptr);

  testing::SteadyTestClock clock;
  AravisSource source;
  source.camera_id = "127.0.0.1";
  CameraSourceConfig timing;
  timing.rate = 20.0;
  timing.latency = 0.004;
  CameraFrame frame;
  {
    AravisCamera camera(source, timing, cv::Size(kWidth, kHeight), clock);
    EXPECT_NE(camera.description().find("UVMS01"), std::string::npos) << camera.description();
    double previous = -1.0;
    for (int n = 0; n < 6; ++n) {
      ASSERT_TRUE(camera.grab(frame)) << camera.failure();
      ASSERT_EQ(frame.image.type(), CV_8UC1);
      ASSERT_EQ(frame.image.cols, kWidth);
      ASSERT_EQ(frame.image.rows, kHeight);
      // Every pixel is the pattern of one frame k (whichever the camera sent).
      const int k = (frame.image.at<unsigned char>(0, 0) + 256) % 256;
      int wrong = 0;
      for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
          wrong += frame.image.at<unsigned char>(y, x) != ((x + 2 * y + k) & 0xff);
        }
      }
      EXPECT_EQ(wrong, 0) << "frame " << n;
      // Camera time stamps on our clock: increasing, never after the arrival.
      EXPECT_GT(frame.stamp, previous);
      EXPECT_LE(frame.stamp, clock.now() - timing.latency);
      previous = frame.stamp;
    }
    EXPECT_EQ(camera.statistics().frames, 6u);
    EXPECT_EQ(camera.statistics().failed_grabs, 0u);
  }
  g_object_unref(fake);
}

TEST(AravisCamera, NamesACameraItCannotFind) {
  testing::SteadyTestClock clock;
  AravisSource source;
  source.camera_id = "uvms-no-such-camera";
  try {
    AravisCamera camera(source, CameraSourceConfig{}, cv::Size(kWidth, kHeight), clock);
    FAIL() << "opened a camera that does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("uvms-no-such-camera"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace uvms::drivers
