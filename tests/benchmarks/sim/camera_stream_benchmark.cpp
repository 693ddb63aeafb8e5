// The emulator's camera worker per frame: rendering the simulated camera's
// view (MarkerRenderer, as SimCamera::grab does) and handing it to the raw
// RTP sender (cv::VideoWriter on the GStreamer pipeline of
// drivers/camera/rtp_raw_pipeline.hpp, no receiver listening). Process CPU
// time: GStreamer converts and payloads on threads of its own.

#include <benchmark/benchmark.h>
#include <opencv2/videoio.hpp>

#include "drivers/camera/rtp_raw_pipeline.hpp"
#include "tests/drivers/sim/emulators/camera_scene.hpp"
#include "tests/support/live_io.hpp"

namespace {

using uvms::testing::CameraStreamScene;

// The scene of the stream's test with the default scenario's sensor noise
// and the default 4 x 4 supersampling: what uvms_emulator renders.
CameraStreamScene scene() {
  CameraStreamScene s;
  s.options.noise_sigma = 3.0;
  return s;
}

bool openSender(cv::VideoWriter& writer, const CameraStreamScene& s) {
  return writer.open(uvms::drivers::rtpRawSendPipeline("127.0.0.1", uvms::testing::freeUdpPort()),
                     cv::CAP_GSTREAMER, 0, 10.0, cv::Size(s.camera.width, s.camera.height), false);
}

void BM_RenderCameraFrame(benchmark::State& state) {
  const CameraStreamScene s = scene();
  uvms::drivers::MarkerRenderer renderer(s.camera, s.structure, s.options);
  cv::Mat image;
  for (auto _ : state) {
    renderer.render(CameraStreamScene::pose(0), image);
    benchmark::DoNotOptimize(image.data);
  }
}
BENCHMARK(BM_RenderCameraFrame)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);

// Argument: 1 = render, then send; 0 = send a frame rendered once.
void BM_SendCameraFrame(benchmark::State& state) {
  const CameraStreamScene s = scene();
  uvms::drivers::MarkerRenderer renderer(s.camera, s.structure, s.options);
  cv::Mat image;
  renderer.render(CameraStreamScene::pose(0), image);
  cv::VideoWriter writer;
  if (!openSender(writer, s)) {
    state.SkipWithError("GStreamer cannot open the sender");
    return;
  }
  for (auto _ : state) {
    if (state.range(0) == 1) {
      renderer.render(CameraStreamScene::pose(0), image);
    }
    writer.write(image);
  }
}
BENCHMARK(BM_SendCameraFrame)
    ->Arg(0)
    ->Arg(1)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
