#include "libuvms/control/joint_trajectory.hpp"

#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "libuvms/config/config_node.hpp"
#include "libuvms/control/cubic_hermite.hpp"
#include "libuvms/kinematics/forward_kinematics.hpp"
#include "libuvms/model/data.hpp"
#include "tests/support/random_configuration.hpp"

namespace uvms {
namespace {

using ::testing::HasSubstr;

const std::string kFile = UVMS_SOURCE_DIR "/apps/config/girona1000_trajectories.yaml";

const std::map<std::string, JointTrajectory>& predefined() {
  static const auto trajectories = loadTrajectories(kFile, testing::girona1000());
  return trajectories;
}

Eigen::VectorXd vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) {
    v[i++] = x;
  }
  return v;
}

TEST(CubicHermite, BoundsMatchADenseSampling) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    const double p0 = u(rng), v0 = u(rng), p1 = u(rng), v1 = u(rng), T = 0.5 + 2.0 * (u(rng) + 1);
    double lo = 1e9, hi = -1e9, speed = 0.0;
    constexpr int kSamples = 20000;
    for (int i = 0; i <= kSamples; ++i) {
      const auto s = cubicHermite(p0, v0, p1, v1, T, T * i / kSamples);
      lo = std::min(lo, s.position);
      hi = std::max(hi, s.position);
      speed = std::max(speed, std::abs(s.velocity));
    }
    const HermiteBounds b = cubicHermiteBounds(p0, v0, p1, v1, T);
    EXPECT_LE(b.min_position, lo + 1e-12);
    EXPECT_GE(b.max_position, hi - 1e-12);
    EXPECT_GE(b.max_speed, speed - 1e-12);
    EXPECT_NEAR(b.min_position, lo, 1e-6);
    EXPECT_NEAR(b.max_position, hi, 1e-6);
    EXPECT_NEAR(b.max_speed, speed, 1e-3);
  }
  // End conditions of the basis.
  const auto start = cubicHermite(1.0, 2.0, 3.0, -1.0, 2.0, 0.0);
  const auto end = cubicHermite(1.0, 2.0, 3.0, -1.0, 2.0, 2.0);
  EXPECT_DOUBLE_EQ(start.position, 1.0);
  EXPECT_DOUBLE_EQ(start.velocity, 2.0);
  EXPECT_DOUBLE_EQ(end.position, 3.0);
  EXPECT_DOUBLE_EQ(end.velocity, -1.0);
}

TEST(PredefinedTrajectories, BravoFollowsTheReferenceWaypointsAtHalfSpeed) {
  // reference/girona1000/config/bravo/predefined_motions.yaml, "unfold" and
  // "fold" (typed from the file). Ours: times x2, velocities / 2, and the
  // folded joint1 moved from -3.11 to its limit -3.10.
  const Eigen::VectorXd folded = vec({-3.11, -0.05, -1.51, -1.57, -3.1, 1.9});
  const Eigen::VectorXd middle = vec({-2.12, 0.370, -0.97, -1.41, -2.61, 2.035});
  const Eigen::VectorXd unfolded = vec({-1.53, 0.824, -0.72, -1.70, -1.61, 0.358});
  Eigen::VectorXd folded_ours = folded;
  folded_ours[0] = -3.10;

  const JointTrajectory& unfold = predefined().at("bravo_unfold");
  ASSERT_EQ(unfold.points.size(), 3U);
  EXPECT_EQ(unfold.joint_names.front(), "bravo_joint1");
  EXPECT_EQ(unfold.points[0].positions, folded_ours);
  EXPECT_EQ(unfold.points[1].positions, middle);
  EXPECT_EQ(unfold.points[2].positions, unfolded);
  EXPECT_EQ(unfold.points[1].velocities, Eigen::VectorXd::Constant(6, 0.1 / 2));
  EXPECT_DOUBLE_EQ(unfold.points[0].time_from_start, 2 * 1.0);
  EXPECT_DOUBLE_EQ(unfold.points[1].time_from_start, 2 * 3.0);
  EXPECT_DOUBLE_EQ(unfold.points[2].time_from_start, 2 * 6.0);

  const JointTrajectory& fold = predefined().at("bravo_fold");
  ASSERT_EQ(fold.points.size(), 3U);
  EXPECT_EQ(fold.points[0].positions, unfolded);
  EXPECT_EQ(fold.points[1].positions, middle);
  EXPECT_EQ(fold.points[2].positions, folded_ours);
  EXPECT_EQ(fold.points[1].velocities, vec({-0.1, -0.1, -0.1, 0.1, -0.1, 0.1}) / 2);
  // Half speed, and 4 s more to reach the first waypoint from wherever the
  // task-priority solver left the arm.
  EXPECT_DOUBLE_EQ(fold.points[0].time_from_start, 2 * 4.0 + 4.0);
  EXPECT_DOUBLE_EQ(fold.points[1].time_from_start, 2 * 8.0 + 4.0);
  EXPECT_DOUBLE_EQ(fold.points[2].time_from_start, 2 * 13.0 + 4.0);
}

TEST(PredefinedTrajectories, EcaFoldAndUnfoldAreConsistentAndStayUnderTheHull) {
  const Model& model = testing::girona1000();
  const JointTrajectory& unfold = predefined().at("eca_unfold");
  const JointTrajectory& fold = predefined().at("eca_fold");
  EXPECT_EQ(unfold.points.front().positions, fold.points.back().positions);
  EXPECT_EQ(unfold.points.back().positions, fold.points.front().positions);
  for (const auto* t : {&unfold, &fold}) {
    for (const auto& point : t->points) {
      // Magnet facing forward: the three pitch joints cancel.
      EXPECT_NEAR(point.positions.tail(3).sum(), 0.0, 1e-12);
      EXPECT_NEAR(point.velocities.tail(3).sum(), 0.0, 1e-12);
      for (int j = 0; j < 4; ++j) {
        const Joint& joint =
            model.joints[static_cast<std::size_t>(model.findJoint(t->joint_names[j]))];
        EXPECT_GE(point.positions[j], joint.lower + 0.05) << joint.name;
        EXPECT_LE(point.positions[j], joint.upper - 0.05) << joint.name;
      }
    }
  }
  // Along the whole unfold spline every ECA link stays below the arm's mount
  // on the hull (z grows downwards in base_link).
  Data data(model);
  const int base = model.findFrame("eca_base");
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq);
  const auto& points = unfold.points;
  for (std::size_t k = 1; k < points.size(); ++k) {
    const double T = points[k].time_from_start - points[k - 1].time_from_start;
    for (int i = 0; i <= 100; ++i) {
      for (int j = 0; j < 4; ++j) {
        const int qi =
            model.joints[static_cast<std::size_t>(model.findJoint(unfold.joint_names[j]))].q_index;
        q[qi] = cubicHermite(points[k - 1].positions[j], points[k - 1].velocities[j],
                             points[k].positions[j], points[k].velocities[j], T, T * i / 100)
                    .position;
      }
      forwardKinematics(model, data, Eigen::Isometry3d::Identity(), q);
      for (std::size_t f = 0; f < model.frames.size(); ++f) {
        if (model.frames[f].name.rfind("eca_", 0) == 0) {
          EXPECT_GE(data.oMf[f].translation().z(), data.oMf[base].translation().z() - 1e-12)
              << model.frames[f].name << " segment " << k << " sample " << i;
        }
      }
    }
  }
}

std::string errorOf(const std::string& yaml) {
  try {
    loadTrajectories(ConfigNode::parse(yaml, "traj.yaml"), testing::girona1000());
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string onePoint(const std::string& joints, const std::string& positions,
                     const std::string& velocities, const std::string& time) {
  return "trajectories:\n"
         "  t:\n"
         "    joints: " +
         joints +
         "\n"
         "    points:\n"
         "      - positions: " +
         positions +
         "\n"
         "        velocities: " +
         velocities +
         "\n"
         "        time_from_start: " +
         time + "\n";
}

TEST(PredefinedTrajectories, ConfigErrorsNameFileLineAndKey) {
  EXPECT_EQ(errorOf(onePoint("[eca_joint1]", "[0.5]", "[0.0]", "2.0")), "");

  const auto limits = errorOf(onePoint("[eca_joint1]", "[1.6]", "[0.0]", "2.0"));
  EXPECT_THAT(limits, HasSubstr("traj.yaml:5:"));
  EXPECT_THAT(limits, HasSubstr("trajectories.t.points[0].positions"));
  EXPECT_THAT(limits, HasSubstr("eca_joint1 position 1.6 outside its limits [-1.57, 1.57]"));

  const auto speed = errorOf(onePoint("[eca_joint1]", "[0.5]", "[0.4]", "2.0"));
  EXPECT_THAT(speed, HasSubstr("traj.yaml:6:"));
  EXPECT_THAT(speed, HasSubstr("velocity 0.4 beyond its limit 0.3"));

  const auto joint = errorOf(onePoint("[eca_joint1, eca_elbow]", "[0, 0]", "[0, 0]", "2.0"));
  EXPECT_THAT(joint, HasSubstr("traj.yaml:3:"));
  EXPECT_THAT(joint, HasSubstr("trajectories.t.joints[1]"));

  const auto size = errorOf(onePoint("[eca_joint1, eca_joint2]", "[0]", "[0, 0]", "2.0"));
  EXPECT_THAT(size, HasSubstr("traj.yaml:5:"));
  EXPECT_THAT(size, HasSubstr("expected 2 numbers, got 1"));

  const auto time = errorOf(onePoint("[eca_joint1]", "[0.5]", "[0.0]", "0"));
  EXPECT_THAT(time, HasSubstr("traj.yaml:7:"));
  EXPECT_THAT(time, HasSubstr("time_from_start"));

  const std::string two = onePoint("[eca_joint2]", "[0.55]", "[0.29]", "2.0");
  // Back to 0.55 after leaving upwards at 0.29 rad/s: the cubic overshoots
  // the 0.6 rad limit in between although both waypoints are inside.
  const auto overshoot = errorOf(two +
                                 "      - positions: [0.55]\n"
                                 "        velocities: [-0.29]\n"
                                 "        time_from_start: 4.0\n");
  EXPECT_THAT(overshoot, HasSubstr("traj.yaml:8:"));
  EXPECT_THAT(overshoot, HasSubstr("the spline from points[0] to points[1] takes eca_joint2"));
  EXPECT_THAT(overshoot, HasSubstr("outside its limits"));

  // 1 rad in 2 s from rest to rest peaks at 0.75 rad/s (limit 0.3).
  const auto fast = errorOf(onePoint("[eca_joint1]", "[0.0]", "[0.0]", "2.0") +
                            "      - positions: [1.0]\n"
                            "        velocities: [0.0]\n"
                            "        time_from_start: 4.0\n");
  EXPECT_THAT(fast, HasSubstr("traj.yaml:8:"));
  EXPECT_THAT(fast, HasSubstr("moves eca_joint1 at up to 0.75"));

  const auto order = errorOf(onePoint("[eca_joint1]", "[0.0]", "[0.0]", "2.0") +
                             "      - positions: [0.1]\n"
                             "        velocities: [0.0]\n"
                             "        time_from_start: 2.0\n");
  EXPECT_THAT(order, HasSubstr("traj.yaml:10:"));
  EXPECT_THAT(order, HasSubstr("times must increase strictly"));
}

}  // namespace
}  // namespace uvms
