uvms_benchmark(bench_localization SOURCES localization_benchmark.cpp DEPS uvms::vision uvms::sim)
