uvms_benchmark(bench_sim SOURCES sim_benchmark.cpp DEPS uvms::sim)
# The emulator camera worker's render and send (docs/benchmarks.md).
uvms_benchmark(bench_camera_stream SOURCES camera_stream_benchmark.cpp DEPS uvms::sim uvms::camera)
