uvms_benchmark(bench_mission SOURCES mission_benchmark.cpp DEPS uvms::mission uvms::sim uvms_app_common)
