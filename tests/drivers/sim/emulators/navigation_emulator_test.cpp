// NavigationEmulator: each polled sample goes, encoded, on its own sensor's
// wire at its measurement time plus that wire's latency, and comes back
// through our drivers with its measurement time; the IMU line carries the
// attitude measured with it; samples of a sensor without a wire are counted.

#include "drivers/sim/emulators/navigation_emulator.hpp"

#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "drivers/nav/nav_sensor_suite.hpp"
#include "drivers/nav/nmea_framer.hpp"
#include "drivers/nav/nmea_messages.hpp"
#include "libuvms/common/clock.hpp"
#include "tests/drivers/serial/memory_transport.hpp"
#include "tests/support/allocation_counter.hpp"

namespace uvms::drivers::emulators {
namespace {

using navigation::AidingSample;

/// Delivers the samples it is given at the next poll (every poll with
/// `repeat`), as the simulator does with at_measurement set.
class ScriptedSensors final : public NavigationSensors {
 public:
  void start(double) override {}
  void poll(double, ImuQueue& imu, AidingQueue& aiding) noexcept override {
    for (const auto& s : imu_) {
      (void)imu.push(s);
    }
    for (const auto& s : aiding_) {
      (void)aiding.push(s);
    }
    if (!repeat) {
      imu_.clear();
      aiding_.clear();
    }
  }
  void stop() noexcept override {}
  std::vector<navigation::ImuSample> imu_;
  std::vector<AidingSample> aiding_;
  bool repeat = false;
};

// Latencies and ticks in powers of two, so that times add up exactly.
constexpr double kTick = 1.0 / 128.0;

NavSensorsConfig config() {
  NavSensorsConfig c;
  ImuDriverConfig imu;
  imu.link.format = NavFormat::kVnymr;
  imu.link.latency = 1.0 / 256.0;  // half a tick: released at the next
  imu.attitude = true;
  c.imu = imu;
  DvlDriverConfig dvl;
  dvl.link.format = NavFormat::kPd0;
  dvl.link.latency = 8 * kTick;
  c.dvl = dvl;
  NmeaDriverConfig nmea;
  nmea.link.latency = kTick;
  c.ahrs = nmea;
  nmea.link.latency = 2 * kTick;
  c.depth = nmea;
  return c;
}

struct Wire {
  drivers::testing::MemoryPipe pipe;
  std::unique_ptr<NavSensorEmulator> sensor;
};

struct Fixture {
  explicit Fixture(const std::vector<NavStream>& streams) {
    for (NavStream stream : streams) {
      Wire& w = wires[static_cast<std::size_t>(stream)];
      w.sensor = std::make_unique<NavSensorEmulator>(
          stream, config().link(stream)->latency,
          std::make_unique<drivers::testing::MemoryTransport>(w.pipe));
      emulator.connect(*w.sensor);
    }
  }
  // One emulator tick at `now`, then our drivers read every wire at `now`.
  void tick(double now) {
    emulator.poll(now);
    for (Wire& w : wires) {
      if (w.sensor) {
        w.sensor->update(now);
        suite.consume(w.sensor->stream(), w.pipe.outbound.data(), w.pipe.outbound.size(), now, imu,
                      aiding);
        w.pipe.outbound.clear();
      }
    }
  }
  ScriptedSensors sensors;
  NavigationEmulator emulator{sensors, config()};
  std::array<Wire, kNavStreamCount> wires;
  ManualClock clock;
  NavSensorSuite suite{config(), clock};
  ImuQueue imu;
  AidingQueue aiding;
};

TEST(NavigationEmulator, SamplesComeBackThroughTheDriversWithTheirMeasurementTimes) {
  Fixture f({NavStream::kImu, NavStream::kDvl, NavStream::kAhrs, NavStream::kDepth});
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  navigation::ImuSample imu;
  imu.stamp = 1.0;
  imu.angular_velocity = {0.01, 0.02, 0.03};
  imu.specific_force = {0.0, 0.0, -9.81};
  navigation::DvlSample dvl;
  dvl.stamp = 1.0;
  dvl.bottom_lock = true;
  dvl.velocity = {0.25, -0.1, 0.0};
  dvl.altitude = 5.0;
  f.sensors.imu_ = {imu};
  f.sensors.aiding_ = {AidingSample{navigation::AttitudeSample{1.0, q}}, AidingSample{dvl},
                       AidingSample{navigation::DepthSample{1.0, 8.25}}};
  for (int i = 0; i <= 10; ++i) {
    f.tick(1.0 + kTick * i);
  }
  ASSERT_EQ(f.imu.size(), 1U);
  EXPECT_EQ(f.imu[0].stamp, 1.0 + kTick / 2);  // released at the first tick after its latency
  EXPECT_NEAR(f.imu[0].angular_velocity.z(), 0.03, 1e-6);
  // The IMU's own attitude (imu.attitude: true), the AHRS's, the DVL, the depth.
  ASSERT_EQ(f.aiding.size(), 4U);
  int seen = 0;
  for (std::size_t i = 0; i < f.aiding.size(); ++i) {
    if (const auto* a = std::get_if<navigation::AttitudeSample>(&f.aiding[i])) {
      EXPECT_LT(a->orientation.angularDistance(q), 1e-4);
      ++seen;
    } else if (const auto* d = std::get_if<navigation::DvlSample>(&f.aiding[i])) {
      EXPECT_EQ(d->stamp, 1.0);  // its latency ends on a tick
      EXPECT_NEAR(d->velocity.x(), 0.25, 1e-3);
      ++seen;
    } else if (const auto* p = std::get_if<navigation::DepthSample>(&f.aiding[i])) {
      EXPECT_EQ(p->stamp, 1.0);
      EXPECT_NEAR(p->depth, 8.25, 1e-3);
      ++seen;
    }
  }
  EXPECT_EQ(seen, 4);
  EXPECT_EQ(f.emulator.unrouted(), 0U);
}

TEST(NavigationEmulator, TheSentencesTimeOfDayIsWhenTheyLeave) {
  Fixture f({NavStream::kAhrs});
  f.sensors.aiding_ = {
      AidingSample{navigation::AttitudeSample{3600.0, Eigen::Quaterniond::Identity()}}};
  f.emulator.poll(3600.0);
  f.wires[static_cast<std::size_t>(NavStream::kAhrs)].sensor->update(3600.0 + kTick);
  const auto& out = f.wires[static_cast<std::size_t>(NavStream::kAhrs)].pipe.outbound;
  EXPECT_EQ(std::string(out.begin(), out.end()).substr(0, 18), "$PASHR,010000.008,");
}

TEST(NavigationEmulator, SamplesOfASensorWithoutAWireAreCounted) {
  Fixture f({NavStream::kDepth});
  f.sensors.imu_ = {navigation::ImuSample{}};
  f.sensors.aiding_ = {AidingSample{navigation::DvlSample{}},
                       AidingSample{navigation::DepthSample{}}};
  f.emulator.poll(0.0);
  EXPECT_EQ(f.emulator.unrouted(), 2U);
}

TEST(NavigationEmulator, PollAllocatesNothing) {
  Fixture f({NavStream::kImu, NavStream::kDvl, NavStream::kAhrs, NavStream::kDepth});
  f.sensors.imu_ = {navigation::ImuSample{}};
  f.sensors.aiding_ = {AidingSample{navigation::AttitudeSample{}},
                       AidingSample{navigation::DvlSample{}},
                       AidingSample{navigation::DepthSample{}}};
  f.sensors.repeat = true;
  f.emulator.poll(0.0);
  const ::uvms::testing::AllocationCounter counter;
  for (int i = 0; i < 100; ++i) {
    f.emulator.poll(kTick * i);
  }
  EXPECT_EQ(counter.count(), 0U);
  EXPECT_EQ(f.wires[static_cast<std::size_t>(NavStream::kDvl)].sensor->streamStats().dropped, 0U);
}

}  // namespace
}  // namespace uvms::drivers::emulators
