#include "libuvms/navigation/navigation_filter.hpp"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "tests/libuvms/navigation/simulated_dive.hpp"
#include "tests/support/allocation_counter.hpp"

namespace uvms::navigation {
namespace {

using testing::SimulatedDive;
using testing::testConfig;

constexpr double kDt = 0.01;  // 100 Hz INS/AHRS (girona1000_vectorial.scn, sensor "ins")

ErrorCovariance initialCovariance(const NavigationFilterConfig& c) {
  ErrorCovariance p = ErrorCovariance::Zero();
  const auto sq = [](double x) { return x * x; };
  p.block<3, 3>(0, 0).diagonal().setConstant(sq(c.initial_position_stddev));
  p.block<3, 3>(3, 3).diagonal().setConstant(sq(c.initial_velocity_stddev));
  p.block<3, 3>(6, 6).diagonal().setConstant(sq(c.initial_attitude_stddev));
  p.block<3, 3>(9, 9).diagonal().setConstant(sq(c.initial_gyro_bias_stddev));
  p.block<3, 3>(12, 12).diagonal().setConstant(sq(c.initial_accel_bias_stddev));
  return p;
}

double velocityVariance(const NavigationEstimate& e) {
  return e.covariance.block<3, 3>(3, 3).trace();
}

// Which sensors a run feeds, at the Girona1000's rates (the .scn): DVL 8 Hz,
// pressure 5 Hz, GPS 1 Hz, AHRS attitude with the INS at 100 Hz (here 10 Hz).
struct Feeds {
  bool attitude = true;
  bool dvl = true;
  bool depth = true;
  bool fix = false;
  double fix_stddev = 0.25;  // [m] the .scn's GPS ned_position noise
};

// Runs one tick: the IMU step plus the sensors due at tick k.
void tick(NavigationFilter& filter, SimulatedDive& dive, int k, const Feeds& feeds,
          NavigationEstimate& out) {
  std::vector<AidingSample> aiding;
  const ImuSample imu = dive.step(kDt);
  if (feeds.attitude && k % 10 == 0)
    aiding.emplace_back(dive.attitude());
  if (feeds.dvl && k % 12 == 0)
    aiding.emplace_back(dive.dvl());  // 8.3 Hz
  if (feeds.depth && k % 20 == 0)
    aiding.emplace_back(dive.depth());
  if (feeds.fix && k % 100 == 0)
    aiding.emplace_back(dive.fix(feeds.fix_stddev));
  filter.update({imu, aiding.data(), aiding.size()}, out);
}

// Chi-square quantile (Wilson-Hilferty), accurate to < 1% for k > 30.
double chiSquareQuantile(double k, double z) {
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - a + z * std::sqrt(a), 3.0);
}

TEST(NavigationFilter, NeesStaysWithinChiSquareBoundsOverSeeds) {
  const NavigationFilterConfig config = testConfig();
  constexpr int kSeeds = 30;
  constexpr int kTicks = 6000;  // 60 s
  constexpr int kEvery = 100;
  std::vector<double> nees_sum(kTicks / kEvery, 0.0);
  Feeds feeds;
  feeds.fix = true;
  for (int seed = 0; seed < kSeeds; ++seed) {
    SimulatedDive dive(config, 100 + static_cast<unsigned>(seed));
    NavigationFilter filter(config);
    const ErrorCovariance p0 = initialCovariance(config);
    filter.initialize(0.0, dive.perturbedStart(p0), p0);
    NavigationEstimate out;
    for (int k = 1; k <= kTicks; ++k) {
      tick(filter, dive, k, feeds, out);
      if (k % kEvery == 0) {
        const auto e = dive.error(out.state);
        nees_sum[static_cast<std::size_t>(k / kEvery - 1)] += e.dot(out.covariance.ldlt().solve(e));
      }
    }
  }
  // Average NEES over the seeds is chi-square with 15 * kSeeds degrees of
  // freedom, divided by kSeeds; 99% two-sided bounds.
  const double dof = static_cast<double>(kErrorStateDim) * kSeeds;
  const double lo = chiSquareQuantile(dof, -2.576) / kSeeds;
  const double hi = chiSquareQuantile(dof, 2.576) / kSeeds;
  int inside = 0;
  double mean = 0.0;
  for (double s : nees_sum) {
    const double anees = s / kSeeds;
    mean += anees / static_cast<double>(nees_sum.size());
    if (anees >= lo && anees <= hi)
      ++inside;
  }
  RecordProperty("anees_mean", std::to_string(mean));
  RecordProperty("anees_inside", std::to_string(inside) + "/" + std::to_string(nees_sum.size()));
  EXPECT_GE(inside, static_cast<int>(0.9 * static_cast<double>(nees_sum.size())))
      << "ANEES mean " << mean << " bounds [" << lo << ", " << hi << "]";
  EXPECT_GT(mean, lo);
  EXPECT_LT(mean, hi);
}

TEST(NavigationFilter, InitializesFromTheFirstAttitudeSampleAndConverges) {
  NavigationFilterConfig config = testConfig();
  config.initial_position_stddev = 20.0;
  SimulatedDive dive(config, 7);
  dive.truth.gyro_bias = Eigen::Vector3d(0.002, -0.0015, 0.001);
  NavigationFilter filter(config);
  NavigationEstimate out;
  // No attitude yet: nothing is estimated.
  filter.update({dive.step(kDt), nullptr, 0}, out);
  EXPECT_FALSE(out.status.initialized);
  EXPECT_FALSE(out.status.valid);
  EXPECT_EQ(filter.counters().uninitialized_ticks, 1u);

  Feeds feeds;
  feeds.fix = true;
  for (int k = 0; k < 9000; ++k)
    tick(filter, dive, k, feeds, out);
  ASSERT_TRUE(out.status.initialized);
  EXPECT_TRUE(out.status.valid);
  const auto e = dive.error(out.state);
  EXPECT_LT(e.segment<3>(0).norm(), 0.3);   // m, against 0.25 m fixes
  EXPECT_LT(e.segment<3>(3).norm(), 0.02);  // m/s
  EXPECT_LT(e.segment<3>(6).norm(), 0.01);  // rad
  EXPECT_LT(e.segment<3>(9).norm(), 3e-4);  // rad/s, from 2.7e-3
}

// Started at the origin of its frame, the filter learns the depth from the
// first pressure sample however deep the vehicle is: its initial down
// one-sigma lets the sample through the gate.
TEST(NavigationFilter, TakesItsDepthFromTheFirstPressureSampleAtAnyDepth) {
  NavigationFilterConfig config = testConfig();
  config.initial_depth_stddev = 100.0;
  SimulatedDive dive(config, 11);
  dive.truth.position.z() = 60.0;
  NavigationFilter filter(config);
  NavigationEstimate out;
  for (int k = 0; k < 200; ++k)
    tick(filter, dive, k, Feeds{}, out);
  EXPECT_EQ(filter.counters().outliers[static_cast<int>(Aiding::kDepth)], 0u);
  EXPECT_LT(std::abs(dive.error(out.state)[2]), 0.05);
}

// The accelerometer bias is a state: the DVL and the depth reveal it, and
// the velocity no longer carries it between DVL samples.
TEST(NavigationFilter, EstimatesTheAccelerometerBias) {
  const NavigationFilterConfig config = testConfig();
  SimulatedDive dive(config, 5);
  dive.truth.accel_bias = Eigen::Vector3d(0.01, -0.008, 0.012);
  NavigationFilter filter(config);
  NavigationState start = dive.truth;
  start.accel_bias.setZero();
  ErrorCovariance p0 = initialCovariance(config);
  p0.block<3, 3>(12, 12).diagonal().setConstant(0.02 * 0.02);
  filter.initialize(0.0, start, p0);
  NavigationEstimate out;
  for (int k = 1; k <= 12000; ++k)
    tick(filter, dive, k, Feeds{}, out);
  // Down is observed through the depth, the horizontal axes through the DVL
  // as the vehicle turns (the trajectory's yaw rate).
  EXPECT_LT((out.state.accel_bias - dive.truth.accel_bias).norm(), 3e-3);
  EXPECT_LT(dive.error(out.state).segment<3>(3).norm(), 0.01);
}

TEST(NavigationFilter, DvlLeverArmExplainsTheVelocityOfARotatingVehicle) {
  // Yawing at 0.3 rad/s in place, the DVL 0.655 m behind the centre sees
  // 0.2 m/s sideways that the vehicle does not have.
  NavigationFilterConfig config = testConfig();
  NavigationFilterConfig no_arm = config;
  no_arm.dvl.mount.lever_arm.setZero();
  no_arm.dvl.gate = 1e6;
  double error_with_arm = 0.0;
  double error_without_arm = 0.0;
  for (const auto* c : {&config, &no_arm}) {
    SimulatedDive dive(config, 3);  // the truth always has the lever arm
    dive.truth.velocity.setZero();
    dive.yaw_rate = 0.3;
    dive.accel_scale = 0.0;
    NavigationFilter filter(*c);
    const ErrorCovariance p0 = initialCovariance(config);
    filter.initialize(0.0, dive.truth, p0);
    NavigationEstimate out;
    double worst = 0.0;
    for (int k = 1; k <= 2000; ++k) {
      tick(filter, dive, k, Feeds{}, out);
      if (k > 500)
        worst = std::max(worst, (out.state.velocity - dive.truth.velocity).norm());
    }
    (c == &config ? error_with_arm : error_without_arm) = worst;
  }
  EXPECT_LT(error_with_arm, 0.02);
  EXPECT_GT(error_without_arm, 0.1);
}

TEST(NavigationFilter, GatesAndCountsOutliersWithoutMovingTheEstimate) {
  const NavigationFilterConfig config = testConfig();
  SimulatedDive a(config, 11), b(config, 11);
  NavigationFilter clean(config), dirty(config);
  const ErrorCovariance p0 = initialCovariance(config);
  clean.initialize(0.0, a.truth, p0);
  dirty.initialize(0.0, b.truth, p0);
  NavigationEstimate out_clean, out_dirty;
  for (int k = 1; k <= 1000; ++k) {
    tick(clean, a, k, Feeds{}, out_clean);
    tick(dirty, b, k, Feeds{}, out_dirty);
  }
  DvlSample bad = b.dvl();
  bad.velocity.x() += 2.0;  // a false bottom lock on a fish
  DepthSample jump = b.depth();
  jump.depth += 3.0;
  a.dvl();  // the same draws in both dives
  a.depth();
  const std::vector<AidingSample> outliers{bad, jump};
  NavigationInput in{b.step(kDt), outliers.data(), outliers.size()};
  dirty.update(in, out_dirty);
  clean.update({a.step(kDt), nullptr, 0}, out_clean);
  EXPECT_EQ(dirty.counters().outliers[static_cast<int>(Aiding::kDvl)], 1u);
  EXPECT_EQ(dirty.counters().outliers[static_cast<int>(Aiding::kDepth)], 1u);
  EXPECT_EQ(clean.counters().outliers[static_cast<int>(Aiding::kDvl)], 0u);
  EXPECT_NEAR((out_dirty.state.position - out_clean.state.position).norm(), 0.0, 1e-12);
  EXPECT_NEAR((out_dirty.state.velocity - out_clean.state.velocity).norm(), 0.0, 1e-12);
}

TEST(NavigationFilter, DvlDropoutGrowsTheCovarianceAndIsReported) {
  const NavigationFilterConfig config = testConfig();
  SimulatedDive dive(config, 5);
  NavigationFilter filter(config);
  const ErrorCovariance p0 = initialCovariance(config);
  filter.initialize(0.0, dive.truth, p0);
  NavigationEstimate out;
  for (int k = 1; k <= 1000; ++k)
    tick(filter, dive, k, Feeds{}, out);
  EXPECT_FALSE(out.status.missing[static_cast<int>(Aiding::kDvl)]);
  const double velocity_var_before = velocityVariance(out);

  // 20 s without bottom lock (the acceptance case of issue 17).
  Feeds no_dvl;
  no_dvl.dvl = false;
  // Aiding of attitude and depth may trim it tick by tick through the
  // correlations; second by second the horizontal variance must grow.
  double previous = out.covariance(0, 0) + out.covariance(1, 1);
  bool growing = true;
  for (int k = 1001; k <= 3000; ++k) {
    std::vector<AidingSample> aiding;
    const ImuSample imu = dive.step(kDt);
    if (k % 12 == 0) {
      DvlSample lost = dive.dvl();
      lost.bottom_lock = false;
      aiding.emplace_back(lost);
    }
    if (k % 10 == 0)
      aiding.emplace_back(dive.attitude());
    if (k % 20 == 0)
      aiding.emplace_back(dive.depth());
    filter.update({imu, aiding.data(), aiding.size()}, out);
    if (k % 100 == 0) {
      const double horizontal = out.covariance(0, 0) + out.covariance(1, 1);
      growing = growing && horizontal > previous;
      previous = horizontal;
    }
  }
  EXPECT_TRUE(growing);
  EXPECT_TRUE(out.status.missing[static_cast<int>(Aiding::kDvl)]);
  EXPECT_FALSE(out.status.missing[static_cast<int>(Aiding::kDepth)]);
  EXPECT_GT(velocityVariance(out), 10.0 * velocity_var_before);
  EXPECT_GT(filter.counters().no_bottom_lock, 150u);

  // Bottom lock regained: velocity is observed again.
  for (int k = 3001; k <= 3300; ++k)
    tick(filter, dive, k, Feeds{}, out);
  EXPECT_FALSE(out.status.missing[static_cast<int>(Aiding::kDvl)]);
  EXPECT_LT(velocityVariance(out), 3.0 * velocity_var_before);
}

TEST(NavigationFilter, EstimateTurnsInvalidWhenPositionUncertaintyExceedsItsLimit) {
  NavigationFilterConfig config = testConfig();
  config.max_position_stddev = 0.8;
  config.velocity_walk = 0.05;
  SimulatedDive dive(config, 9);
  NavigationFilter filter(config);
  filter.initialize(0.0, dive.truth, initialCovariance(config));
  NavigationEstimate out;
  Feeds attitude_only;
  attitude_only.dvl = false;
  tick(filter, dive, 0, attitude_only, out);
  EXPECT_TRUE(out.status.valid);
  for (int k = 1; k <= 3000 && out.status.valid; ++k)
    tick(filter, dive, k, attitude_only, out);
  EXPECT_FALSE(out.status.valid);
  EXPECT_GT(std::sqrt(out.covariance(0, 0) + out.covariance(1, 1)), 0.8);
}

TEST(NavigationFilter, DelayedMeasurementsEqualTheUndelayedOnesWhenRepropagated) {
  // Filter b gets every DVL sample 250 ms late (stamped at its measurement
  // time, inside the 500 ms history); after the last one arrives both
  // filters must agree to rounding.
  const NavigationFilterConfig config = testConfig();
  SimulatedDive a(config, 21), b(config, 21);
  NavigationFilter on_time(config), late(config);
  const ErrorCovariance p0 = initialCovariance(config);
  on_time.initialize(0.0, a.truth, p0);
  late.initialize(0.0, b.truth, p0);
  NavigationEstimate out_a, out_b;
  constexpr int kDelay = 25;
  std::vector<std::pair<int, AidingSample>> in_flight;  // (arrival tick, sample)
  for (int k = 1; k <= 800; ++k) {
    std::vector<AidingSample> now_a, now_b;
    const ImuSample imu_a = a.step(kDt);
    const ImuSample imu_b = b.step(kDt);
    if (k % 10 == 0) {
      now_a.emplace_back(a.attitude());
      now_b.emplace_back(b.attitude());
    }
    if (k % 12 == 0 && k < 700) {
      now_a.emplace_back(a.dvl());
      in_flight.emplace_back(k + kDelay, b.dvl());  // same draw: same seed and call order
    }
    while (!in_flight.empty() && in_flight.front().first == k) {
      now_b.push_back(in_flight.front().second);
      in_flight.erase(in_flight.begin());
    }
    on_time.update({imu_a, now_a.data(), now_a.size()}, out_a);
    late.update({imu_b, now_b.data(), now_b.size()}, out_b);
  }
  ASSERT_TRUE(in_flight.empty());
  EXPECT_LT((out_a.state.position - out_b.state.position).norm(), 1e-9);
  EXPECT_LT((out_a.state.velocity - out_b.state.velocity).norm(), 1e-9);
  EXPECT_LT((out_a.covariance - out_b.covariance).norm(), 1e-9);
  EXPECT_EQ(late.counters().accepted[static_cast<int>(Aiding::kDvl)],
            on_time.counters().accepted[static_cast<int>(Aiding::kDvl)]);
  EXPECT_EQ(late.counters().too_old[static_cast<int>(Aiding::kDvl)], 0u);
  // Fusing late mattered: ignoring the samples gives another estimate.
  NavigationFilter ignoring(config);
  SimulatedDive c(config, 21);
  ignoring.initialize(0.0, c.truth, p0);
  NavigationEstimate out_c;
  for (int k = 1; k <= 800; ++k) {
    std::vector<AidingSample> now;
    const ImuSample imu = c.step(kDt);
    if (k % 10 == 0)
      now.emplace_back(c.attitude());
    if (k % 12 == 0 && k < 700)
      c.dvl();  // keep the draws aligned
    ignoring.update({imu, now.data(), now.size()}, out_c);
  }
  EXPECT_GT(velocityVariance(out_c), 10.0 * velocityVariance(out_a));
}

TEST(NavigationFilter, SamplesOlderThanTheHistoryAreCountedNotFused) {
  const NavigationFilterConfig config = testConfig();
  SimulatedDive dive(config, 1);
  NavigationFilter filter(config);
  filter.initialize(0.0, dive.truth, initialCovariance(config));
  NavigationEstimate out;
  for (int k = 1; k <= 100; ++k)
    tick(filter, dive, k, Feeds{}, out);
  DepthSample old = dive.depth();
  old.stamp -= 0.6;
  const AidingSample s = old;
  filter.update({dive.step(kDt), &s, 1}, out);
  EXPECT_EQ(filter.counters().too_old[static_cast<int>(Aiding::kDepth)], 1u);
}

// A receiver without a fix (GGA quality 0) still sends: its sample is
// counted as such, neither accepted nor rejected, and moves nothing, however
// far off its meaningless position is.
TEST(NavigationFilter, PositionSamplesWithoutAFixAreCountedNotFused) {
  const NavigationFilterConfig config = testConfig();
  SimulatedDive a(config, 3), b(config, 3);
  NavigationFilter clean(config), fixless(config);
  const ErrorCovariance p0 = initialCovariance(config);
  clean.initialize(0.0, a.truth, p0);
  fixless.initialize(0.0, b.truth, p0);
  NavigationEstimate out_clean, out_fixless;
  for (int k = 1; k <= 100; ++k) {
    tick(clean, a, k, Feeds{}, out_clean);
    tick(fixless, b, k, Feeds{}, out_fixless);
  }
  PositionFixSample none = b.fix(0.25);
  a.fix(0.25);  // the same draws in both dives
  none.position.x() += 50.0;
  none.fix = false;
  const AidingSample s = none;
  fixless.update({b.step(kDt), &s, 1}, out_fixless);
  clean.update({a.step(kDt), nullptr, 0}, out_clean);
  const auto position = static_cast<int>(Aiding::kPosition);
  EXPECT_EQ(fixless.counters().no_fix, 1u);
  EXPECT_EQ(fixless.counters().accepted[position], 0u);
  EXPECT_EQ(fixless.counters().outliers[position], 0u);
  EXPECT_EQ(fixless.counters().too_old[position], 0u);
  EXPECT_EQ(fixless.counters().slot_full[position], 0u);
  EXPECT_TRUE(out_fixless.status.missing[position]);
  EXPECT_NEAR((out_fixless.state.position - out_clean.state.position).norm(), 0.0, 1e-12);
  EXPECT_NEAR((out_fixless.covariance - out_clean.covariance).norm(), 0.0, 1e-12);
}

TEST(NavigationFilter, GyrocompassHeadingReplacesTheAhrsAttitude) {
  // Without AHRS attitude, true heading ($--HDT) fixes yaw and the DVL the
  // tilt (through the velocity that gravity would otherwise build up).
  const NavigationFilterConfig config = testConfig();
  SimulatedDive dive(config, 2);
  NavigationFilter filter(config);
  filter.initialize(0.0, dive.truth, initialCovariance(config));
  NavigationEstimate out;
  Feeds no_ahrs;
  no_ahrs.attitude = false;
  for (int k = 1; k <= 3000; ++k) {
    std::vector<AidingSample> aiding;
    const ImuSample imu = dive.step(kDt);
    if (k % 10 == 0) {
      const Eigen::Vector3d x = dive.truth.orientation * Eigen::Vector3d::UnitX();
      aiding.emplace_back(HeadingSample{dive.t, std::atan2(x.y(), x.x()) + 0.01 * dive.gauss()});
    }
    if (k % 12 == 0)
      aiding.emplace_back(dive.dvl());
    if (k % 20 == 0)
      aiding.emplace_back(dive.depth());
    filter.update({imu, aiding.data(), aiding.size()}, out);
  }
  EXPECT_TRUE(out.status.valid);
  EXPECT_TRUE(out.status.missing[static_cast<int>(Aiding::kAttitude)]);
  EXPECT_FALSE(out.status.missing[static_cast<int>(Aiding::kHeading)]);
  EXPECT_EQ(filter.counters().accepted[static_cast<int>(Aiding::kHeading)], 300u);
  const auto e = dive.error(out.state);
  EXPECT_LT(e.segment<3>(6).norm(), 0.01);
  EXPECT_LT(e.segment<3>(3).norm(), 0.02);
}

TEST(NavigationFilter, TickAllocatesNothingEvenWhenReRunning) {
  const NavigationFilterConfig config = testConfig();
  SimulatedDive dive(config, 4);
  NavigationFilter filter(config);
  filter.initialize(0.0, dive.truth, initialCovariance(config));
  NavigationEstimate out;
  std::vector<ImuSample> imu;
  std::vector<AidingSample> aiding;
  for (int k = 0; k < 200; ++k)
    imu.push_back(dive.step(kDt));
  aiding.emplace_back(dive.attitude());
  aiding.emplace_back(dive.dvl());
  aiding.emplace_back(dive.depth());
  aiding.emplace_back(dive.fix(0.25));
  DvlSample late = dive.dvl();
  late.stamp -= 0.3;
  aiding.emplace_back(late);
  const ::uvms::testing::AllocationCounter counter;
  for (std::size_t k = 0; k + 1 < imu.size(); ++k) {
    filter.update({imu[k], nullptr, 0}, out);
  }
  filter.update({imu.back(), aiding.data(), aiding.size()}, out);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace uvms::navigation
