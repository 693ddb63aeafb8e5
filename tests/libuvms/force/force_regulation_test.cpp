// Closed-loop force regulation: FT processing + adaptive admittance driving
// a kinematic probe tip against a spring-damper surface, with the sensor
// noise, bias and tool load of the Girona1000's wrist sensor.
//
// The tip model stands in for task 7 of the TP and the Bravo's joint
// servos: it tracks the compliant pose with its velocity feed-forward plus
// a proportional correction, saturated at the approach speed,
//   p' = sat(v_c + lambda (p_c - p), v_max),   R = R_c,
// integrated ten times per control tick. The surface pushes the tip back
// along its normal with max(0, k delta + c delta') for a penetration delta.

#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>

#include "libuvms/force/adaptive_admittance.hpp"
#include "libuvms/force/force_config.hpp"
#include "libuvms/force/ft_processing.hpp"
#include "tests/libuvms/force/ft_test_support.hpp"
#include "tests/support/random_configuration.hpp"

namespace uvms {
namespace {

constexpr double kDt = 0.01;        // 100 Hz control and sensor rate
constexpr double kLambda = 1.0;     // [1/s] task 7 proportional gain
constexpr double kDepth = 0.10;     // [m] desired pose behind the surface
constexpr double kStart = 0.05;     // [m] tip starts this far in front of it
constexpr double kDuration = 30.0;  // [s]
constexpr int kSubsteps = 10;

struct Surface {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  ///< into the material
  double stiffness = 0.0;                             ///< [N/m]
  double damping = 0.0;                               ///< [N s/m]
};

struct Trace {
  std::vector<double> force;  ///< true contact force [N] at each tick
  int contact_tick = -1;
  bool approach_monotonic = true;
  double final_setpoint_penetration = 0.0;  ///< (p_d - p_tip) . n, mean of the last 5 s
  AdmittanceOutput last;
};

ForceConfig defaults() {
  return ForceConfig::loadFile(UVMS_SOURCE_DIR "/apps/config/force.yaml");
}

// `max_speed` [m/s] is the tip's speed limit, hence its contact speed.
Trace simulate(const ForceConfig& config, const Surface& surface, double desired_force,
               double max_speed, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  const testing::ProbeGeometry probe = testing::girona1000Probe(testing::girona1000());
  const Eigen::Isometry3d tip_T_sensor = probe.tip_in_sensor.inverse();
  Wrench bias = Wrench::Zero();
  for (int i = 0; i < 6; ++i) {
    bias[i] = unit(rng) * (i < 3 ? 5.0 : 0.2);
  }
  // [SCN] ft_sensor noise: 0.25 N, 0.005 N m.
  auto noise = [&]() -> Wrench {
    Wrench w = Wrench::Zero();
    for (int i = 0; i < 6; ++i) {
      w[i] = unit(rng) * (i < 3 ? 0.25 : 0.005);
    }
    return w;
  };

  Eigen::Isometry3d desired = Eigen::Isometry3d::Identity();
  desired.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), surface.normal)
                         .toRotationMatrix();
  desired.translation() = surface.point + kDepth * surface.normal;
  Eigen::Isometry3d tip = desired;
  // Start in front of the surface and 1.5 cm off to the side.
  tip.translation() = surface.point - kStart * surface.normal +
                      desired.linear() * Eigen::Vector3d(0.015, -0.01, 0.0);
  Eigen::Vector3d tip_velocity = Eigen::Vector3d::Zero();

  FtProcessor ft(config.ft_processing);
  AdaptiveAdmittance admittance(config.admittance);
  Wrench h_d = Wrench::Zero();
  h_d[2] = desired_force;
  admittance.setDesiredWrench(h_d);

  auto contactForce = [&] {
    const double penetration = (tip.translation() - surface.point).dot(surface.normal);
    if (penetration <= 0.0) {
      return 0.0;
    }
    return std::max(
        0.0, surface.stiffness * penetration + surface.damping * tip_velocity.dot(surface.normal));
  };
  auto read = [&](double force) -> Wrench {
    return testing::sensorReading(probe, tip * tip_T_sensor, -force * surface.normal,
                                  config.ft_processing.tool.volume, bias) +
           noise();
  };

  ft.requestTare();  // out of contact, before moving
  for (int i = 0; i < config.ft_processing.tare_samples; ++i) {
    EXPECT_EQ(ft.update(read(0.0), tip * tip_T_sensor, tip, kDt).status, FtStatus::kOk);
  }
  EXPECT_TRUE(ft.tared());

  Trace run;
  const int ticks = static_cast<int>(kDuration / kDt);
  const int window = static_cast<int>(5.0 / kDt);
  double previous_distance = (desired.translation() - tip.translation()).norm();
  for (int n = 0; n < ticks; ++n) {
    const double force = contactForce();
    run.force.push_back(force);
    if (force > 0.0 && run.contact_tick < 0) {
      run.contact_tick = n;
    }
    const ContactWrench& contact = ft.update(read(force), tip * tip_T_sensor, tip, kDt);
    const AdmittanceOutput& out = admittance.update(desired, tip, contact.world, kDt);
    for (int s = 0; s < kSubsteps; ++s) {
      Eigen::Vector3d v = out.compliant_velocity.head<3>() +
                          kLambda * (out.compliant_pose.translation() - tip.translation());
      if (v.norm() > max_speed) {
        v *= max_speed / v.norm();
      }
      tip_velocity = v;
      tip.translation() += v * (kDt / kSubsteps);
    }
    tip.linear() = out.compliant_pose.linear();
    if (run.contact_tick < 0) {
      const double distance = (desired.translation() - tip.translation()).norm();
      run.approach_monotonic = run.approach_monotonic && distance < previous_distance;
      previous_distance = distance;
    }
    if (n >= ticks - window) {
      run.final_setpoint_penetration +=
          (desired.translation() - tip.translation()).dot(surface.normal) / window;
    }
  }
  run.last = admittance.output();
  return run;
}

double mean(const std::vector<double>& v, std::size_t from) {
  double sum = 0.0;
  for (std::size_t i = from; i < v.size(); ++i) {
    sum += v[i];
  }
  return sum / static_cast<double>(v.size() - from);
}

// Surface normals: the structure is a vertical cylinder, so mostly
// horizontal, with one inclined face.
Eigen::Vector3d normalFor(int i) {
  const double heading = 0.7 * i;
  return Eigen::Vector3d(std::cos(heading), std::sin(heading), i % 3 == 2 ? 0.4 : 0.0).normalized();
}

TEST(ForceRegulation, ReachesAndHoldsTheDesiredForceWhateverTheSurfaceStiffness) {
  const ForceConfig config = defaults();
  // The bound documented in adaptive_admittance.hpp.
  const double kOvershoot = 0.25, kBand = 0.10, kSettle = 5.0;
  int index = 0;
  for (double stiffness : {500.0, 1000.0, 2000.0, 5000.0, 10000.0, 20000.0}) {
    for (double desired : {10.0, 20.0, 30.0}) {
      for (double speed : {0.02, 0.05}) {
        Surface surface;
        surface.point = Eigen::Vector3d(2.0, -1.0, 8.0);
        surface.normal = normalFor(index);
        surface.stiffness = stiffness;
        surface.damping = 0.002 * stiffness;  // 2 ms relaxation time
        const Trace run =
            simulate(config, surface, desired, speed, 100u + static_cast<unsigned>(index));
        ++index;
        std::ostringstream label;
        label << "k = " << stiffness << " N/m, h_d = " << desired << " N, contact at " << speed
              << " m/s";
        SCOPED_TRACE(label.str());

        // Free motion drives the tip towards the setpoint behind the surface.
        ASSERT_GE(run.contact_tick, 0) << "no contact";
        EXPECT_TRUE(run.approach_monotonic);

        double peak = 0.0, worst_after_settle = 0.0;
        const std::size_t settled =
            static_cast<std::size_t>(run.contact_tick) + static_cast<std::size_t>(kSettle / kDt);
        for (std::size_t i = static_cast<std::size_t>(run.contact_tick); i < run.force.size();
             ++i) {
          peak = std::max(peak, run.force[i]);
          if (i >= settled) {
            worst_after_settle = std::max(worst_after_settle, std::abs(run.force[i] - desired));
          }
        }
        EXPECT_LE(peak, (1.0 + kOvershoot) * desired) << "peak " << peak;
        EXPECT_LE(worst_after_settle, kBand * desired);
        // The admittance regulates the measured force: the true one is off
        // by the tare's error (0.25 N / sqrt(50) = 0.035 N, 1 sigma).
        const double final_force = mean(run.force, run.force.size() - 500);
        EXPECT_NEAR(final_force, desired, 0.15);
        EXPECT_TRUE(run.last.in_contact);
        EXPECT_TRUE(run.last.force_within_tolerance);
      }
    }
  }
}

TEST(ForceRegulation, ConstantStiffnessIsAPlainAdmittance) {
  // K_P = 0: the stiffness stays K_S(0) and the steady force is K_S times
  // the setpoint's penetration beyond the tip, i.e. the two springs in
  // series over the setpoint depth: K_S k_e depth / (K_S + k_e).
  ForceConfig config = defaults();
  config.admittance.adaptation_gain.setZero();
  const double K = config.admittance.initial_stiffness[2];
  int index = 0;
  for (double stiffness : {500.0, 2000.0, 20000.0}) {
    Surface surface;
    surface.point = Eigen::Vector3d(-3.0, 4.0, 12.0);
    surface.normal = normalFor(index);
    surface.stiffness = stiffness;
    surface.damping = 0.002 * stiffness;
    const Trace run = simulate(config, surface, 20.0, 0.03, 200u + static_cast<unsigned>(index++));
    SCOPED_TRACE("k = " + std::to_string(stiffness));
    const double final_force = mean(run.force, run.force.size() - 500);
    EXPECT_DOUBLE_EQ(run.last.stiffness[2], K);
    // Within the tare's error (0.035 N, 1 sigma): the admittance balances
    // the measured force.
    EXPECT_NEAR(final_force, K * run.final_setpoint_penetration, 0.15);
    EXPECT_NEAR(final_force, K * stiffness * kDepth / (K + stiffness), 0.15);
    // And the gap between the series springs and K_S alone is resolved: at
    // 500 N/m the surface takes 1/6 of the depth.
    if (stiffness == 500.0) {
      EXPECT_LT(final_force, 0.9 * K * kDepth);
    }
  }
}

}  // namespace
}  // namespace uvms
