uvms_benchmark(bench_sim SOURCES sim_benchmark.cpp DEPS uvms::sim)
