// Cost of the navigation filter's tick (issue 17 asks <= 5 us at 100 Hz)
// and of the PD0 and NMEA parsers. Figures: docs/benchmarks.md.

#include <array>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "drivers/nav/nmea_framer.hpp"
#include "drivers/nav/pd0.hpp"
#include "libuvms/navigation/navigation_filter.hpp"
#include "tests/drivers/nav/pd0_test_ensemble.hpp"
#include "tests/libuvms/navigation/simulated_dive.hpp"

namespace {

using namespace uvms::navigation;

constexpr double kDt = 0.01;

// The test configuration with gates wide open, so that every sample costs
// a full update whatever the (recycled) measurements say.
NavigationFilterConfig openGates() {
  NavigationFilterConfig c = testing::testConfig();
  c.attitude.gate = c.heading.gate = c.dvl.gate = c.depth.gate = c.position.gate = 1e12;
  return c;
}

struct Run {
  Run() : dive(openGates(), 1), filter(openGates()) {
    ErrorCovariance p = ErrorCovariance::Identity() * 1e-2;
    filter.initialize(0.0, dive.truth, p);
    for (int k = 0; k < 1000; ++k)
      imu.push_back(dive.step(kDt));
  }
  // The k-th tick's IMU sample: recorded values, stamps that keep going.
  ImuSample next() {
    ImuSample s = imu[tick % imu.size()];
    s.stamp = static_cast<double>(++tick) * kDt;
    return s;
  }
  std::size_t tick = 0;
  testing::SimulatedDive dive;
  NavigationFilter filter;
  std::vector<ImuSample> imu;
  NavigationEstimate out;
};

// One IMU prediction, no aiding: the tick between sensor samples.
void BM_TickPredictOnly(benchmark::State& state) {
  Run run;
  for (auto _ : state) {
    run.filter.update({run.next(), nullptr, 0}, run.out);
    benchmark::DoNotOptimize(run.out.state.position);
  }
}
BENCHMARK(BM_TickPredictOnly);

// Prediction plus an on-time DVL, depth and attitude update (the busiest
// regular tick).
void BM_TickWithDvlDepthAttitude(benchmark::State& state) {
  Run run;
  std::array<AidingSample, 3> aiding{run.dive.dvl(), run.dive.depth(), run.dive.attitude()};
  for (auto _ : state) {
    const ImuSample imu = run.next();
    for (auto& a : aiding)
      std::visit([&](auto& s) { s.stamp = imu.stamp; }, a);
    run.filter.update({imu, aiding.data(), aiding.size()}, run.out);
    benchmark::DoNotOptimize(run.out.state.position);
  }
}
BENCHMARK(BM_TickWithDvlDepthAttitude);

// A DVL sample 250 ms late: 25 ticks re-run (once per DVL period, 8 Hz).
void BM_TickWithLateDvl(benchmark::State& state) {
  Run run;
  AidingSample dvl = run.dive.dvl();
  for (auto _ : state) {
    const ImuSample imu = run.next();
    std::get<DvlSample>(dvl).stamp = imu.stamp - 0.25;
    run.filter.update({imu, &dvl, 1}, run.out);
    benchmark::DoNotOptimize(run.out.state.position);
  }
}
BENCHMARK(BM_TickWithLateDvl);

// One second of the mission's ticks at the Girona1000's rates and the
// stamps the mission gives its samples (docs/navigation.md): the INS's
// attitude every tick on the newest tick, the DVL at 8 Hz 50 ms late (five
// ticks re-run) and the depth at 5 Hz 20 ms late (two re-run). The time
// reported is the second's 100 ticks; per tick, divide by 100.
void BM_TickAtTheGirona1000Rates(benchmark::State& state) {
  Run run;
  AidingSample attitude = run.dive.attitude();
  AidingSample dvl = run.dive.dvl();
  AidingSample depth = run.dive.depth();
  std::array<AidingSample, 3> aiding;
  for (auto _ : state) {
    for (int k = 0; k < 100; ++k) {
      const ImuSample imu = run.next();
      std::size_t n = 0;
      std::get<AttitudeSample>(attitude).stamp = imu.stamp;
      aiding[n++] = attitude;
      if (k % 25 == 0 || k % 25 == 12) {  // 8 per second
        std::get<DvlSample>(dvl).stamp = imu.stamp - 0.05;
        aiding[n++] = dvl;
      }
      if (k % 20 == 0) {
        std::get<DepthSample>(depth).stamp = imu.stamp - 0.02;
        aiding[n++] = depth;
      }
      run.filter.update({imu, aiding.data(), n}, run.out);
      benchmark::DoNotOptimize(run.out.state.position);
    }
  }
  state.SetItemsProcessed(state.iterations() * 100);  // ticks: 1 / items_per_second each
}
BENCHMARK(BM_TickAtTheGirona1000Rates);

void BM_Pd0Ensemble(benchmark::State& state) {
  const std::vector<std::uint8_t> bytes =
      uvms::drivers::testing::encoded(uvms::drivers::testing::testEnsemble());
  uvms::drivers::Pd0Framer framer;
  uvms::drivers::Pd0Ensemble e;
  for (auto _ : state) {
    framer.feed(bytes.data(), bytes.size());
    benchmark::DoNotOptimize(framer.next(e));
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes.size()));
}
BENCHMARK(BM_Pd0Ensemble);

void BM_NmeaSentence(benchmark::State& state) {
  const std::string gga = "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47\r\n";
  uvms::drivers::NmeaFramer framer;
  for (auto _ : state) {
    uvms::drivers::NmeaSentence s;
    bool complete = false;
    framer.push(reinterpret_cast<const std::uint8_t*>(gga.data()), gga.size(), s, complete);
    benchmark::DoNotOptimize(s.field_count);
  }
}
BENCHMARK(BM_NmeaSentence);

}  // namespace

BENCHMARK_MAIN();
