uvms_benchmark(bench_navigation SOURCES navigation_benchmark.cpp DEPS uvms::core uvms::nav)
