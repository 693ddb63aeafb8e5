#include "drivers/sim/sim_navigation_sensors.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "drivers/nav/filtered_navigation.hpp"
#include "drivers/sim/simulator.hpp"
#include "libuvms/config/config_node.hpp"
#include "libuvms/tp/heading_task.hpp"
#include "tests/drivers/sim/sim_test_support.hpp"
#include "tests/support/allocation_counter.hpp"

namespace uvms::drivers::sim {
namespace {

using testing::defaultPlant;
using testing::defaultScenario;
using testing::model;
using testing::quietScenario;

constexpr double kTick = 0.01;

ConfigNode navigationYaml() {
  return ConfigNode::loadFile(std::string(UVMS_SOURCE_DIR) + "/apps/config/navigation.yaml");
}

/// The plant's state at the end of each tick.
struct TruthSample {
  double time = 0.0;
  drivers::sim::PlantState state;
};

/// A simulator, the vehicle's filter over its sensors, and the truth of
/// every tick so that an estimate is compared at its own stamp.
struct Dive {
  Dive(const Scenario& scenario, const PlantParameters& plant, const DriverSettings& settings)
      : sim(model(), plant, scenario), navigation(sim.navigationSensors(), navigationYaml()) {
    sim.navigationSensors().setDriverSettings(settings);
    for (Device* d : sim.devices()) {
      d->start(0.0);
    }
    navigation.start(0.0);
    truth.push_back({0.0, sim.plant().state()});
  }
  void tick(const Eigen::VectorXd& thrust) {
    const double now = sim.clock().now();
    for (Device* d : sim.devices()) {
      d->update(now);
    }
    navigation.update(now);
    sim.thrusters().commandSetpoints(thrust);
    sim.step(kTick);
    truth.push_back({sim.clock().now(), sim.plant().state()});
  }
  /// The truth at the newest estimate's stamp (the tick nearest it).
  const drivers::sim::PlantState& truthAtEstimate() const {
    const long k = std::lround(navigation.sample().stamp / kTick);
    return truth[static_cast<std::size_t>(std::clamp(k, 0L, static_cast<long>(truth.size()) - 1))]
        .state;
  }
  Eigen::Vector3d positionError() const {
    return navigation.sample().position - truthAtEstimate().position;
  }
  double headingError() const {
    return wrapAngle(heading(navigation.sample().orientation.toRotationMatrix()) -
                     heading(truthAtEstimate().orientation.toRotationMatrix()));
  }
  double velocityError() const {
    return (navigation.sample().linear_velocity - truthAtEstimate().twist.head<3>()).norm();
  }
  Simulator sim;
  FilteredNavigation navigation;
  std::vector<TruthSample> truth;
};

/// Surge, sway, heave and yaw thrust that varies in time; with the
/// vehicle's positive buoyancy it surfaces after about 20 s.
Eigen::VectorXd thrustAt(double t) {
  Eigen::VectorXd thrust(6);
  thrust << 0.3 * std::sin(0.2 * t), 0.25, -0.1, 0.15 * std::cos(0.3 * t), 0.2, 0.2;
  return thrust;
}

// With error-free sensors the filter over the simulated sensors follows the
// plant, at the surface (GPS) and below (DVL, depth): the sensors' frames,
// lever arms and IMU integration agree with the filter's measurement models.
// Only the start differs: the filter begins at the origin of its frame, the
// vehicle 0.1 m from it, until the first GPS fix. Latencies are zero so that
// each sample's stamp is its measurement time (to the DVL's 5 ms between
// its 8 Hz and the 100 Hz ticks).
TEST(SimNavigationSensors, ErrorFreeSensorsGiveTheTruthBackThroughTheFilter) {
  PlantParameters plant = defaultPlant();
  for (SensorTiming* timing : {&plant.navigation_sensors.imu, &plant.navigation_sensors.dvl,
                               &plant.navigation_sensors.pressure, &plant.navigation_sensors.gps}) {
    timing->latency = 0.0;
  }
  Dive dive(quietScenario(), plant, DriverSettings{});
  double worst_heading = 0.0, worst_velocity = 0.0, worst_depth = 0.0;
  double worst_after_gps = 0.0;
  bool surfaced = false;
  for (int i = 0; i < 6000; ++i) {
    dive.tick(thrustAt(i * kTick));
    if (dive.navigation.health().state != DeviceState::kOk) {
      continue;
    }
    worst_heading = std::max(worst_heading, std::abs(dive.headingError()));
    worst_velocity = std::max(worst_velocity, dive.velocityError());
    worst_depth = std::max(worst_depth, std::abs(dive.positionError().z()));
    surfaced =
        surfaced ||
        dive.navigation.counters().accepted[static_cast<int>(navigation::Aiding::kPosition)] > 0;
    if (surfaced) {
      worst_after_gps = std::max(worst_after_gps, dive.positionError().head<2>().norm());
    }
  }
  EXPECT_EQ(dive.navigation.health().state, DeviceState::kOk) << dive.navigation.health().reason;
  // The vehicle moved and surfaced (else the comparison says little).
  EXPECT_GT((dive.sim.plant().state().position - quietScenario().initial_pose.translation()).norm(),
            2.0);
  EXPECT_TRUE(surfaced);
  EXPECT_LT(worst_heading, 1e-4);
  EXPECT_LT(worst_velocity, 1e-3);
  EXPECT_LT(worst_depth, 5e-3);
  // GPS noise 0 but reported at 0.25 m: the fixes pull the estimate onto the
  // antenna within a few of them.
  EXPECT_LT(dive.positionError().head<2>().norm(), 0.01);
  EXPECT_LT(worst_after_gps, 0.11);
}

// Each sensor delivers at its rate: INS 100 Hz (IMU and attitude), DVL 8 Hz,
// pressure 5 Hz, and the GPS 1 Hz, without a fix at depth.
TEST(SimNavigationSensors, DeliversEachSensorAtItsRate) {
  Simulator sim(model(), defaultPlant(), defaultScenario());
  ImuQueue imu;
  AidingQueue aiding;
  int imu_samples = 0, attitude = 0, dvl = 0, depth = 0, gps = 0, gps_fixes = 0;
  for (int i = 0; i < 1000; ++i) {
    imu.clear();
    aiding.clear();
    sim.navigationSensors().poll(sim.clock().now(), imu, aiding);
    imu_samples += static_cast<int>(imu.size());
    for (std::size_t k = 0; k < aiding.size(); ++k) {
      attitude += std::holds_alternative<navigation::AttitudeSample>(aiding[k]);
      dvl += std::holds_alternative<navigation::DvlSample>(aiding[k]);
      depth += std::holds_alternative<navigation::DepthSample>(aiding[k]);
      if (const auto* fix = std::get_if<navigation::PositionFixSample>(&aiding[k])) {
        ++gps;
        gps_fixes += fix->fix;
      }
    }
    sim.step(kTick);
  }
  // 10 s; the first IMU period has no previous sample to integrate from,
  // and what is still in flight (latency) arrives later.
  EXPECT_NEAR(imu_samples, 1000, 2);
  EXPECT_NEAR(attitude, 1000, 2);
  EXPECT_NEAR(dvl, 80, 1);
  EXPECT_NEAR(depth, 50, 1);
  EXPECT_NEAR(gps, 10, 1);
  EXPECT_EQ(gps_fixes, 0);
}

// Under water the GPS receiver keeps reporting at its 1 Hz, without a fix;
// a dropout cuts its wire: nothing at all while it lasts. The navigation
// hears it (its gps link ok) and fuses none of it.
TEST(SimNavigationSensors, TheGpsReportsNoFixUnderWaterAndNothingWhileItsLinkIsDown) {
  Scenario scenario = defaultScenario();
  scenario.initial_pose.translation().z() = 3.5;  // the antenna 2.7 m deep, rising slowly
  Fault dropout;
  dropout.type = FaultType::kDropout;
  dropout.device = SimDevice::kGps;
  dropout.start = 4.0;
  dropout.end = 8.0;
  scenario.faults = {dropout};
  Dive dive(scenario, defaultPlant(), DriverSettings{});
  const std::vector<const Device*> links = dive.navigation.sensors();
  ASSERT_EQ(links.size(), 4u);
  const Device& gps = *links[3];
  ASSERT_STREQ(gps.name(), "gps");
  const Eigen::VectorXd no_thrust = Eigen::VectorXd::Zero(6);
  const auto run_to = [&](double t) {
    while (dive.sim.clock().now() < t - 1e-9) {
      dive.tick(no_thrust);
    }
  };
  run_to(3.95);
  EXPECT_EQ(gps.health().state, DeviceState::kOk) << gps.health().reason;
  const std::uint64_t no_fix_before = dive.navigation.counters().no_fix;
  EXPECT_NEAR(static_cast<double>(no_fix_before), 4.0, 1.0);  // 1 Hz
  run_to(7.5);                                                // 3.5 s without a message
  EXPECT_EQ(gps.health().state, DeviceState::kFault);
  EXPECT_STREQ(gps.health().reason, "no gps message within its timeout");
  EXPECT_LE(dive.navigation.counters().no_fix, no_fix_before + 1);  // one still in flight
  run_to(10.0);
  EXPECT_EQ(gps.health().state, DeviceState::kOk) << gps.health().reason;
  EXPECT_GT(dive.navigation.counters().no_fix, no_fix_before + 1);
  const auto position = static_cast<int>(navigation::Aiding::kPosition);
  EXPECT_EQ(dive.navigation.counters().accepted[position], 0u);
  EXPECT_EQ(dive.navigation.counters().outliers[position], 0u);
  for (const Device* other : {links[0], links[1], links[2]}) {
    EXPECT_EQ(other->health().state, DeviceState::kOk) << other->name();
  }
  // Still under water (else fixes would be due).
  EXPECT_GT(dive.sim.plant().state().position.z(), 1.0);
}

// Samples arrive after the sensor's true latency and are stamped, as a
// driver stamps them, with the time they were read minus the latency the
// drivers are configured with.
TEST(SimNavigationSensors, StampsAreArrivalMinusTheConfiguredLatency) {
  Simulator sim(model(), defaultPlant(), defaultScenario());
  DriverSettings settings;
  settings.latency = {0.004, 0.03, 0.01, 0.1};
  sim.navigationSensors().setDriverSettings(settings);
  const NavigationSensorParameters& p = defaultPlant().navigation_sensors;
  ImuQueue imu;
  AidingQueue aiding;
  int checked = 0;
  for (int i = 0; i < 300; ++i) {
    const double now = sim.clock().now();
    imu.clear();
    aiding.clear();
    sim.navigationSensors().poll(now, imu, aiding);
    for (std::size_t k = 0; k < aiding.size(); ++k) {
      if (const auto* d = std::get_if<navigation::DvlSample>(&aiding[k])) {
        // Measured at a multiple of 1/8 s, arrived at the first tick after
        // its latency.
        const double measured = std::round((d->stamp + 0.03 - p.dvl.latency) * 8.0) / 8.0;
        const double arrival = std::ceil((measured + p.dvl.latency) / kTick - 1e-6) * kTick;
        EXPECT_NEAR(d->stamp, arrival - 0.03, 1e-9);
        EXPECT_NEAR(now, arrival, 1e-9);
        ++checked;
      }
    }
    sim.step(kTick);
  }
  EXPECT_GE(checked, 20);
}

// For the emulator: every sample reaches poll() in the tick it is measured
// in, stamped with its measurement time (a multiple of its sensor's period),
// whatever latencies the plant and the drivers have.
TEST(SimNavigationSensors, AtMeasurementSamplesArriveAtOnceWithTheirMeasurementTime) {
  Simulator sim(model(), defaultPlant(), defaultScenario());
  ImuQueue imu;
  AidingQueue aiding;
  DriverSettings settings;
  settings.latency = {0.004, 0.03, 0.01, 0.1};
  settings.at_measurement = true;
  sim.navigationSensors().setDriverSettings(settings);
  // What was measured before the setting (at construction) keeps the plant's
  // latency (at most 0.12 s): drained first.
  sim.step(0.2);
  sim.navigationSensors().poll(sim.clock().now(), imu, aiding);
  int dvl = 0, depth = 0;
  for (int i = 0; i < 300; ++i) {
    const double now = sim.clock().now();
    imu.clear();
    aiding.clear();
    sim.navigationSensors().poll(now, imu, aiding);
    for (std::size_t k = 0; k < imu.size(); ++k) {
      EXPECT_GE(imu[k].stamp, now - kTick - 1e-9);
      EXPECT_LE(imu[k].stamp, now + 1e-9);
    }
    for (std::size_t k = 0; k < aiding.size(); ++k) {
      if (const auto* d = std::get_if<navigation::DvlSample>(&aiding[k])) {
        EXPECT_NEAR(d->stamp, std::round(d->stamp * 8.0) / 8.0, 1e-9);  // [SCN] 8 Hz
        EXPECT_GE(d->stamp, now - kTick - 1e-9);
        ++dvl;
      }
      if (const auto* d = std::get_if<navigation::DepthSample>(&aiding[k])) {
        EXPECT_NEAR(d->stamp, std::round(d->stamp * 5.0) / 5.0, 1e-9);  // [SCN] 5 Hz
        EXPECT_GE(d->stamp, now - kTick - 1e-9);
        ++depth;
      }
    }
    sim.step(kTick);
  }
  // 3 s of ticks.
  EXPECT_NEAR(dvl, 24, 1);
  EXPECT_NEAR(depth, 15, 1);
}

// A dropout cuts the wire: nothing from that sensor while it lasts (a
// sample measured just before it began may still arrive), the others go on.
TEST(SimNavigationSensors, ADvlDropoutCutsOnlyTheDvl) {
  Scenario scenario = defaultScenario();
  Fault dropout;
  dropout.type = FaultType::kDropout;
  dropout.device = SimDevice::kDvl;
  dropout.start = 1.0;
  dropout.end = 3.0;
  scenario.faults = {dropout};
  Simulator sim(model(), defaultPlant(), scenario);
  ImuQueue imu;
  AidingQueue aiding;
  int dvl_during = 0, dvl_after = 0, depth_during = 0;
  for (int i = 0; i < 500; ++i) {
    const double now = sim.clock().now();
    imu.clear();
    aiding.clear();
    sim.navigationSensors().poll(now, imu, aiding);
    for (std::size_t k = 0; k < aiding.size(); ++k) {
      const double stamp = navigation::stampOf(aiding[k]);
      const bool during = stamp > 1.0 + 0.1 && stamp < 3.0;
      if (std::holds_alternative<navigation::DvlSample>(aiding[k])) {
        (during ? dvl_during : dvl_after) += 1;
      }
      depth_during += during && std::holds_alternative<navigation::DepthSample>(aiding[k]);
    }
    sim.step(kTick);
  }
  EXPECT_EQ(dvl_during, 0);
  EXPECT_GE(dvl_after, 20);
  EXPECT_GE(depth_during, 9);
}

// Over a seabed closer than the DVL's minimum altitude there is no bottom
// lock: samples come, flagged, without a velocity.
TEST(SimNavigationSensors, NoBottomLockBelowTheMinimumAltitude) {
  Scenario scenario = defaultScenario();
  scenario.seabed_depth = scenario.initial_pose.translation().z() + 0.6;  // DVL 0.44 m lower
  Simulator sim(model(), defaultPlant(), scenario);
  ImuQueue imu;
  AidingQueue aiding;
  int unlocked = 0, locked = 0;
  for (int i = 0; i < 100; ++i) {
    sim.navigationSensors().poll(sim.clock().now(), imu, aiding);
    for (std::size_t k = 0; k < aiding.size(); ++k) {
      if (const auto* d = std::get_if<navigation::DvlSample>(&aiding[k])) {
        (d->bottom_lock ? locked : unlocked) += 1;
      }
    }
    imu.clear();
    aiding.clear();
    sim.step(kTick);
  }
  EXPECT_EQ(locked, 0);
  EXPECT_GE(unlocked, 7);
}

// The run's constants (biases, scale factor, misalignment) come from the
// seed: the same seed gives the same samples, another seed other samples.
TEST(SimNavigationSensors, ErrorsAreSeeded) {
  const auto first_imu = [](std::uint64_t seed) {
    Scenario scenario = defaultScenario();
    scenario.seed = seed;
    Simulator sim(model(), defaultPlant(), scenario);
    ImuQueue imu;
    AidingQueue aiding;
    for (int i = 0; i < 5 && imu.size() == 0; ++i) {
      sim.step(kTick);
      sim.navigationSensors().poll(sim.clock().now(), imu, aiding);
    }
    return imu.size() > 0 ? imu[0].angular_velocity : Eigen::Vector3d::Constant(NAN);
  };
  EXPECT_EQ(first_imu(3), first_imu(3));
  EXPECT_NE(first_imu(3), first_imu(4));
}

// The pressure sensor's error has the configured spread about the true
// depth of the sensor, plus the run's bias.
TEST(SimNavigationSensors, DepthNoiseHasTheConfiguredSpread) {
  Scenario scenario = quietScenario();
  scenario.noise.navigation.depth_noise = 0.05;
  Simulator sim(model(), defaultPlant(), scenario);
  const Eigen::Vector3d& arm = defaultPlant().navigation_sensors.pressure_mount.lever_arm;
  ImuQueue imu;
  AidingQueue aiding;
  double sum = 0.0, squares = 0.0;
  int n = 0;
  for (int i = 0; i < 10000; ++i) {
    imu.clear();
    aiding.clear();
    sim.navigationSensors().poll(sim.clock().now(), imu, aiding);
    // Latency 15 ms: the sample was measured 2 ticks ago; the vehicle floats
    // up slowly, so the truth of this tick is within a millimetre of it.
    const drivers::sim::PlantState& state = sim.plant().state();
    for (std::size_t k = 0; k < aiding.size(); ++k) {
      if (const auto* d = std::get_if<navigation::DepthSample>(&aiding[k])) {
        const double e = d->depth - (state.position + state.orientation * arm).z();
        sum += e;
        squares += e * e;
        ++n;
      }
    }
    sim.step(kTick);
  }
  ASSERT_GT(n, 400);
  // Standard error of a standard deviation from n samples: sigma / sqrt(2n) ~ 3 %.
  EXPECT_NEAR(std::sqrt(squares / n - (sum / n) * (sum / n)), 0.05, 0.05 * 0.12);
  EXPECT_NEAR(sum / n, 0.0, 4.0 * 0.05 / std::sqrt(n) + 1e-3);
}

// Measuring and polling allocate nothing (they run inside the control tick
// and the physics step).
TEST(SimNavigationSensors, MeasureAndPollDoNotAllocate) {
  Simulator sim(model(), defaultPlant(), defaultScenario());
  ImuQueue imu;
  AidingQueue aiding;
  sim.step(kTick);
  const uvms::testing::AllocationCounter counter;
  for (int i = 0; i < 100; ++i) {
    imu.clear();
    aiding.clear();
    sim.navigationSensors().poll(sim.clock().now(), imu, aiding);
    sim.step(kTick);
  }
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace uvms::drivers::sim
