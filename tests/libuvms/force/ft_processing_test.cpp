#include "libuvms/force/ft_processing.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "libuvms/force/force_config.hpp"
#include "libuvms/kinematics/forward_kinematics.hpp"
#include "tests/libuvms/force/ft_test_support.hpp"
#include "tests/support/allocation_counter.hpp"
#include "tests/support/random_configuration.hpp"

namespace uvms {
namespace {

constexpr double kDt = 0.01;

FtProcessingParams defaults() {
  return ForceConfig::loadFile(UVMS_SOURCE_DIR "/apps/config/force.yaml").ft_processing;
}

// The sensor noise of the reference scenario: 0.25 N, 0.005 N m (1 sigma).
Wrench noise(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Wrench w;
  for (int i = 0; i < 6; ++i) {
    w[i] = n(rng) * (i < 3 ? 0.25 : 0.005);
  }
  return w;
}

class FtProcessingTest : public ::testing::Test {
 protected:
  FtProcessingTest() : model_(testing::girona1000()), data_(model_) {
    bias_ << 3.0, -2.0, 5.0, 0.1, -0.05, 0.2;
  }

  void place(const testing::Configuration& c) {
    forwardKinematics(model_, data_, c.vehicle_pose, c.q);
  }
  const Eigen::Isometry3d& sensor() const { return data_.oMf[model_.roleFrame("ft_sensor")]; }
  const Eigen::Isometry3d& tip() const { return data_.oMf[model_.roleFrame("probe_tip")]; }
  Wrench reading(const Eigen::Vector3d& tip_force) const {
    return testing::sensorReading(probe_, sensor(), tip_force, params_.tool.volume, bias_);
  }
  // Tares at the current configuration with sensor noise.
  void tare(FtProcessor& ft, std::mt19937& rng) {
    ft.requestTare();
    for (int i = 0; i < params_.tare_samples; ++i) {
      EXPECT_EQ(
          ft.update(reading(Eigen::Vector3d::Zero()) + noise(rng), sensor(), tip(), kDt).status,
          FtStatus::kOk);
    }
    ASSERT_TRUE(ft.tared());
    ASSERT_FALSE(ft.taring());
  }

  const Model& model_;
  Data data_;
  FtProcessingParams params_ = defaults();
  testing::ProbeGeometry probe_ = testing::girona1000Probe(model_);
  Wrench bias_;
};

TEST_F(FtProcessingTest, StaticToolReadsZeroAtAnyOrientationAfterCompensation) {
  std::mt19937 rng(11);
  FtProcessor ft(params_);
  place(testing::randomConfiguration(model_, rng));
  tare(ft, rng);
  // The tare found the sensor offset, not the tool's weight at that pose.
  EXPECT_LT((ft.bias() - bias_).head<3>().norm(), 0.15);
  EXPECT_LT((ft.bias() - bias_).tail<3>().norm(), 0.01);
  for (int trial = 0; trial < 200; ++trial) {
    place(testing::randomConfiguration(model_, rng));
    const Wrench raw = reading(Eigen::Vector3d::Zero());
    // Uncompensated, the tool alone would read its 2.45 N wet weight.
    ASSERT_GT((raw - bias_).head<3>().norm(), 2.0);
    const ContactWrench& out = ft.update(raw, sensor(), tip(), kDt);
    EXPECT_EQ(out.status, FtStatus::kOk);
    EXPECT_LT(out.sensor.head<3>().norm(), 0.15) << "trial " << trial;
    EXPECT_LT(out.sensor.tail<3>().norm(), 0.01) << "trial " << trial;
    EXPECT_LT(out.world.head<3>().norm(), 0.15) << "trial " << trial;
  }
}

TEST_F(FtProcessingTest, RecoversTheContactForceAtTheTip) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    FtProcessor ft(params_);
    place(testing::randomConfiguration(model_, rng));
    tare(ft, rng);
    // The environment pushes the tip; h is the opposite: what the probe applies.
    std::normal_distribution<double> n(0.0, 15.0);
    const Eigen::Vector3d on_tip(n(rng), n(rng), n(rng));
    ContactWrench out;
    for (int i = 0; i < 100; ++i) {  // 1 s: 125 filter time constants
      out = ft.update(reading(on_tip), sensor(), tip(), kDt);
    }
    EXPECT_TRUE(out.world.head<3>().isApprox(-on_tip, 0.15 / on_tip.norm()))
        << out.world.head<3>().transpose() << " vs " << -on_tip.transpose();
    // A point contact has no moment about the tip.
    EXPECT_LT(out.world.tail<3>().norm(), 0.02);
    const Eigen::Matrix3d R = tip().linear();
    EXPECT_TRUE(out.tip.head<3>().isApprox(R.transpose() * out.world.head<3>(), 1e-12));
  }
}

TEST_F(FtProcessingTest, PressingAlongTheProbeAxisReadsPositiveZ) {
  std::mt19937 rng(8);
  FtProcessor ft(params_);
  place(testing::randomConfiguration(model_, rng));
  tare(ft, rng);
  // The probe presses 20 N along its own +z: the surface pushes back along -z.
  const Eigen::Vector3d on_tip = -20.0 * tip().linear().col(2);
  ContactWrench out;
  for (int i = 0; i < 100; ++i) {
    out = ft.update(reading(on_tip), sensor(), tip(), kDt);
  }
  EXPECT_NEAR(out.tip[2], 20.0, 0.15);
  EXPECT_NEAR(out.tip.head<2>().norm(), 0.0, 0.15);
}

TEST_F(FtProcessingTest, FiltersTheSensorNoise) {
  // First-order filter at fc, white noise sampled at dt: output variance is
  // sigma^2 a / (2 - a) with a = 1 - exp(-2 pi fc dt).
  std::mt19937 rng(21);
  FtProcessor ft(params_);
  place(testing::randomConfiguration(model_, rng));
  tare(ft, rng);
  const double a = 1.0 - std::exp(-2.0 * M_PI * params_.cutoff_frequency * kDt);
  const double expected = 0.25 * std::sqrt(a / (2.0 - a));
  // Standard deviation about the mean: the tare's own error is a constant.
  double sum = 0.0, sum2 = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double y =
        ft.update(reading(Eigen::Vector3d::Zero()) + noise(rng), sensor(), tip(), kDt).sensor[0];
    sum += y;
    sum2 += y * y;
  }
  const double mean = sum / n;
  EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), expected, 0.05 * expected);
  EXPECT_LT(expected, 0.25);
}

TEST_F(FtProcessingTest, NonFiniteInputIsAFaultAndHoldsTheOutput) {
  std::mt19937 rng(2);
  FtProcessor ft(params_);
  place(testing::randomConfiguration(model_, rng));
  tare(ft, rng);
  const ContactWrench before = ft.update(reading({0, 0, 10}), sensor(), tip(), kDt);
  Wrench bad = reading({0, 0, 10});
  bad[4] = std::numeric_limits<double>::quiet_NaN();
  ContactWrench out = ft.update(bad, sensor(), tip(), kDt);
  EXPECT_EQ(out.status, FtStatus::kNonFinite);
  EXPECT_EQ(out.world, before.world);
  EXPECT_TRUE(out.world.allFinite());

  bad = reading({0, 0, 10});
  bad[0] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(ft.update(bad, sensor(), tip(), kDt).status, FtStatus::kNonFinite);

  Eigen::Isometry3d broken = tip();
  broken.translation()[1] = std::numeric_limits<double>::quiet_NaN();
  out = ft.update(reading({0, 0, 10}), sensor(), broken, kDt);
  EXPECT_EQ(out.status, FtStatus::kNonFinite);
  EXPECT_EQ(out.world, before.world);

  // The next good sample is processed again.
  EXPECT_EQ(ft.update(reading({0, 0, 10}), sensor(), tip(), kDt).status, FtStatus::kOk);
  EXPECT_STREQ(toString(FtStatus::kNonFinite), "non_finite");
}

TEST_F(FtProcessingTest, SaturationIsAFaultButStillProcessed) {
  std::mt19937 rng(4);
  FtProcessor ft(params_);
  place(testing::randomConfiguration(model_, rng));
  tare(ft, rng);
  Wrench raw = Wrench::Zero();
  raw[2] = 0.96 * 2000.0;  // beyond 95 % of the 2000 N range
  EXPECT_EQ(ft.update(raw, sensor(), tip(), kDt).status, FtStatus::kSaturated);
  EXPECT_GT(ft.output().sensor.head<3>().norm(), 100.0);
  raw.setZero();
  raw[5] = -0.96 * 30.0;  // the z moment has the smaller 30 N m range
  EXPECT_EQ(ft.update(raw, sensor(), tip(), kDt).status, FtStatus::kSaturated);
  raw.setZero();
  raw[2] = 0.9 * 2000.0;
  raw[5] = 0.9 * 30.0;
  EXPECT_EQ(ft.update(raw, sensor(), tip(), kDt).status, FtStatus::kOk);
  EXPECT_STREQ(toString(FtStatus::kSaturated), "saturated");
}

TEST_F(FtProcessingTest, TareCountsOnlyValidSamplesAndKeepsTheOldBiasMeanwhile) {
  std::mt19937 rng(9);
  FtProcessor ft(params_);
  place(testing::randomConfiguration(model_, rng));
  EXPECT_FALSE(ft.tared());
  ft.requestTare();
  Wrench nan = Wrench::Constant(std::numeric_limits<double>::quiet_NaN());
  Wrench saturated = reading(Eigen::Vector3d::Zero());
  saturated[1] = 1990.0;
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(ft.update(nan, sensor(), tip(), kDt).status, FtStatus::kNonFinite);
    EXPECT_EQ(ft.update(saturated, sensor(), tip(), kDt).status, FtStatus::kSaturated);
  }
  for (int i = 0; i < params_.tare_samples - 1; ++i) {
    EXPECT_EQ(ft.update(reading(Eigen::Vector3d::Zero()), sensor(), tip(), kDt).status,
              FtStatus::kOk);
    EXPECT_TRUE(ft.taring());
    EXPECT_EQ(ft.bias(), Wrench::Zero());
  }
  EXPECT_EQ(ft.update(reading(Eigen::Vector3d::Zero()), sensor(), tip(), kDt).status,
            FtStatus::kOk);
  EXPECT_TRUE(ft.tared());
  // Noise-free samples: exact up to the 1e-6 m rounding of the tool's
  // centre of mass in force.yaml.
  EXPECT_LT((ft.bias() - bias_).norm(), 1e-5);
}

TEST_F(FtProcessingTest, CompletingATareCausesNoTransient) {
  std::mt19937 rng(6);
  FtProcessor ft(params_);
  place(testing::randomConfiguration(model_, rng));
  for (int i = 0; i < 100; ++i) {  // untared: the offset shows through the filter
    EXPECT_EQ(ft.update(reading(Eigen::Vector3d::Zero()), sensor(), tip(), kDt).status,
              FtStatus::kOk);
  }
  EXPECT_TRUE(ft.output().sensor.isApprox(bias_, 1e-6));
  ft.requestTare();
  for (int i = 0; i < params_.tare_samples; ++i) {
    EXPECT_EQ(ft.update(reading(Eigen::Vector3d::Zero()), sensor(), tip(), kDt).status,
              FtStatus::kOk);
  }
  // Right at the completing sample the output is already re-based: a filter
  // merely fed the new difference would still show 1 - a of the offset.
  EXPECT_LT(ft.output().sensor.norm(), 1e-9);
}

TEST_F(FtProcessingTest, UpdateAllocatesNothing) {
  std::mt19937 rng(1);
  FtProcessor ft(params_);
  place(testing::randomConfiguration(model_, rng));
  const Wrench raw = reading({1, 2, 3});
  Wrench nan = raw;
  nan[0] = std::numeric_limits<double>::quiet_NaN();
  ft.requestTare();
  testing::AllocationCounter counter;
  for (int i = 0; i < 200; ++i) {
    EXPECT_EQ(ft.update(i % 7 == 0 ? nan : raw, sensor(), tip(), kDt).status,
              i % 7 == 0 ? FtStatus::kNonFinite : FtStatus::kOk);
  }
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace uvms
