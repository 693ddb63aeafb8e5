#include "libuvms/vehicle/thrust_allocator.hpp"

#include <cmath>
#include <random>

#include <Eigen/LU>
#include <Eigen/QR>
#include <gtest/gtest.h>

#include "tests/support/allocation_counter.hpp"

namespace uvms {
namespace {

using Tcm = Eigen::Matrix<double, 6, Eigen::Dynamic>;
constexpr std::array<bool, kVehicleDofs> kAllDofs = {true, true, true, true, true, true};

const ThrusterLayout& girona() {
  static const ThrusterLayout layout =
      loadThrusterLayout(UVMS_SOURCE_DIR "/apps/config/girona1000_thrusters.yaml");
  return layout;
}

// reference/girona1000/config/girona1000/controller_vectorial.yaml: its roll
// row is exactly zero, so with all six rows allocated the matrix is rank 5.
Tcm referenceTcm() {
  Eigen::Matrix<double, 6, 6> tcm;
  tcm << -0.707, -0.707, 0.707, 0.707, 0.000, 0.000,  //
      0.707, -0.707, 0.707, -0.707, 0.000, 0.000,     //
      0.000, 0.000, 0.000, 0.000, -1.000, -1.000,     //
      0.000, 0.000, 0.000, 0.000, 0.000, 0.000,       //
      0.000, 0.000, 0.000, 0.000, 0.5586, -0.5586,    //
      -0.5578, 0.5578, 0.5578, -0.5578, 0.000, 0.000;
  return tcm;
}

Eigen::MatrixXd selectedRows(const Tcm& tcm, const std::array<bool, kVehicleDofs>& dofs) {
  Eigen::MatrixXd rows(0, tcm.cols());
  for (int dof = 0; dof < kVehicleDofs; ++dof) {
    if (dofs[dof]) {
      rows.conservativeResize(rows.rows() + 1, Eigen::NoChange);
      rows.row(rows.rows() - 1) = tcm.row(dof);
    }
  }
  return rows;
}

// Random thrusts with no component in the null space of the allocated rows
// (computed here with an LU kernel, independently of the allocator), scaled so
// that the largest uses `fraction` of its limit. The wrench they make is what
// the weighted minimum-norm allocation can reproduce exactly.
Eigen::VectorXd rowSpaceThrusts(const Tcm& tcm, const std::array<bool, kVehicleDofs>& dofs,
                                const Eigen::VectorXd& limits, double fraction, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd u(tcm.cols());
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    u[i] = unit(rng);
  }
  Eigen::FullPivLU<Eigen::MatrixXd> lu(selectedRows(tcm, dofs));
  lu.setThreshold(1e-10);
  const Eigen::MatrixXd kernel = lu.kernel();
  if (lu.dimensionOfKernel() > 0) {
    const Eigen::MatrixXd q = Eigen::HouseholderQR<Eigen::MatrixXd>(kernel).householderQ() *
                              Eigen::MatrixXd::Identity(kernel.rows(), kernel.cols());
    u -= q * (q.transpose() * u);
  }
  return u * (fraction / (u.cwiseAbs().cwiseQuotient(limits)).maxCoeff());
}

void expectWithinLimits(const ThrustAllocator& allocator, const Eigen::VectorXd& thrust) {
  for (Eigen::Index i = 0; i < thrust.size(); ++i) {
    EXPECT_LE(thrust[i], allocator.maxPositive()[i]) << i;
    EXPECT_GE(thrust[i], -allocator.maxNegative()[i]) << i;
  }
}

Vector6d masked(const Vector6d& w, const std::array<bool, kVehicleDofs>& dofs) {
  Vector6d out = w;
  for (int dof = 0; dof < kVehicleDofs; ++dof) {
    if (!dofs[dof]) {
      out[dof] = 0.0;
    }
  }
  return out;
}

TEST(ThrustAllocator, PureSurgeMatchesTheHandSolution) {
  const ThrustAllocator allocator(girona());
  Allocation result(allocator.thrusterCount());
  Vector6d w = Vector6d::Zero();
  w[kSurge] = 100.0;
  EXPECT_EQ(allocator.allocate(w, result), AllocationStatus::kOk);
  // Horizontal thrusters share the surge force equally at 45 degrees; the
  // vertical pair cancels the pitch moment -0.054 m * 100 N those make below
  // their line of action (lever 0.5586 m each).
  const double a = 100.0 / (4.0 * std::sqrt(0.5));
  const double v = 0.054 * 100.0 / (2.0 * 0.5586);
  Eigen::VectorXd expected(6);
  expected << -a, -a, a, a, v, -v;
  EXPECT_LT((result.thrust - expected).cwiseAbs().maxCoeff(), 1e-9) << result.thrust.transpose();
  EXPECT_LT((result.achieved - w).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_DOUBLE_EQ(result.scale, 1.0);
}

TEST(ThrustAllocator, ReproducesAchievableWrenches) {
  struct Case {
    const char* name;
    Tcm tcm;
    std::array<bool, kVehicleDofs> dofs;
  };
  const Tcm ours = thrusterConfigurationMatrix(girona());
  const std::vector<Case> cases = {
      {"girona layout, roll not allocated", ours, girona().allocated_dofs},
      {"girona layout, all six rows (rank 5)", ours, kAllDofs},
      {"reference TCM, zero roll row (rank 5)", referenceTcm(), kAllDofs},
  };
  const Eigen::VectorXd limits = Eigen::VectorXd::Constant(6, 90.0);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> fraction(0.01, 1.0);
  for (const auto& c : cases) {
    const ThrustAllocator allocator(c.tcm, limits, limits, Eigen::VectorXd::Ones(6), c.dofs);
    EXPECT_EQ(allocator.rank(), 5) << c.name;
    Allocation result(6);
    for (int trial = 0; trial < 500; ++trial) {
      const Eigen::VectorXd u = rowSpaceThrusts(c.tcm, c.dofs, limits, fraction(rng), rng);
      const Vector6d w = c.tcm * u;
      ASSERT_EQ(allocator.allocate(w, result), AllocationStatus::kOk) << c.name;
      EXPECT_LT((result.achieved - w).cwiseAbs().maxCoeff(), 1e-9) << c.name << " trial " << trial;
      EXPECT_LT((result.thrust - u).cwiseAbs().maxCoeff(), 1e-9) << c.name;
      EXPECT_DOUBLE_EQ(result.scale, 1.0);
      expectWithinLimits(allocator, result.thrust);
    }
  }
}

TEST(ThrustAllocator, ScalesUnachievableWrenchesKeepingTheirDirection) {
  const ThrustAllocator allocator(girona());
  const Tcm tcm = allocator.tcm();
  const auto dofs = girona().allocated_dofs;
  Allocation result(6);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> overload(1.5, 30.0);
  const Eigen::VectorXd limits = Eigen::VectorXd::Constant(6, 90.0);
  for (int trial = 0; trial < 500; ++trial) {
    // A reproducible direction, asking for 1.5 to 30 times what fits.
    const Vector6d w = tcm * rowSpaceThrusts(tcm, dofs, limits, overload(rng), rng);
    ASSERT_EQ(allocator.allocate(w, result), AllocationStatus::kSaturated);
    expectWithinLimits(allocator, result.thrust);
    // The largest possible scale: some thruster sits exactly at its limit.
    EXPECT_NEAR(result.thrust.cwiseAbs().maxCoeff(), 90.0, 1e-9);
    EXPECT_GT(result.scale, 0.0);
    EXPECT_LT(result.scale, 1.0);
    const Vector6d requested = masked(w, dofs);
    const Vector6d achieved = masked(result.achieved, dofs);
    EXPECT_NEAR(achieved.normalized().dot(requested.normalized()), 1.0, 1e-12);
    EXPECT_LT((achieved - result.scale * requested).cwiseAbs().maxCoeff(), 1e-9 * w.norm());
  }
}

TEST(ThrustAllocator, LeastSquaresWhenTheRequestLeavesTheReachableSpace) {
  // Reference TCM, roll allocated but its row is zero: the roll moment is
  // dropped, the rest is produced exactly.
  const Eigen::VectorXd limits = Eigen::VectorXd::Constant(6, 90.0);
  const ThrustAllocator reference(referenceTcm(), limits, limits, Eigen::VectorXd::Ones(6),
                                  kAllDofs);
  Allocation result(6);
  Vector6d w = Vector6d::Zero();
  w[kSurge] = 10.0;
  w[kRoll] = 5.0;
  EXPECT_EQ(reference.allocate(w, result), AllocationStatus::kOk);
  Vector6d expected = Vector6d::Zero();
  expected[kSurge] = 10.0;
  EXPECT_LT((result.achieved - expected).cwiseAbs().maxCoeff(), 1e-9);

  // Our TCM with roll allocated: every reachable wrench has roll = 0.054 Fy
  // (the horizontal thrusters' height), so a pure roll request gives its
  // orthogonal projection on that hyperplane, normal n = (0, -0.054, 0, 1, 0, 0).
  const ThrustAllocator ours(thrusterConfigurationMatrix(girona()), limits, limits,
                             Eigen::VectorXd::Ones(6), kAllDofs);
  Vector6d roll = Vector6d::Zero();
  roll[kRoll] = 1.0;
  EXPECT_EQ(ours.allocate(roll, result), AllocationStatus::kOk);
  const double n2 = 1.0 + 0.054 * 0.054;
  Vector6d projection = Vector6d::Zero();
  projection[kSway] = 0.054 / n2;
  projection[kRoll] = 1.0 - 1.0 / n2;
  EXPECT_LT((result.achieved - projection).cwiseAbs().maxCoeff(), 1e-9)
      << result.achieved.transpose();
  EXPECT_LT((ours.reproducible(roll) - projection).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(ThrustAllocator, WeightsShareTheLoadInverselyToTheirCost) {
  // Two thrusters pushing the same way; cost u1^2 + 4 u2^2 subject to
  // u1 + u2 = F gives u1 = 4F/5, u2 = F/5.
  Tcm tcm = Tcm::Zero(6, 2);
  tcm(0, 0) = 1.0;
  tcm(0, 1) = 1.0;
  const std::array<bool, kVehicleDofs> surge = {true, false, false, false, false, false};
  const ThrustAllocator allocator(tcm, Eigen::Vector2d(100, 100), Eigen::Vector2d(100, 100),
                                  Eigen::Vector2d(1.0, 4.0), surge);
  Allocation result(2);
  Vector6d w = Vector6d::Zero();
  w[kSurge] = 10.0;
  EXPECT_EQ(allocator.allocate(w, result), AllocationStatus::kOk);
  EXPECT_NEAR(result.thrust[0], 8.0, 1e-12);
  EXPECT_NEAR(result.thrust[1], 2.0, 1e-12);
}

TEST(ThrustAllocator, HonoursAsymmetricLimits) {
  Tcm tcm = Tcm::Zero(6, 1);
  tcm(0, 0) = 1.0;
  const std::array<bool, kVehicleDofs> surge = {true, false, false, false, false, false};
  const ThrustAllocator allocator(tcm, Eigen::VectorXd::Constant(1, 50.0),
                                  Eigen::VectorXd::Constant(1, 10.0), Eigen::VectorXd::Ones(1),
                                  surge);
  Allocation result(1);
  Vector6d w = Vector6d::Zero();
  w[kSurge] = 30.0;
  EXPECT_EQ(allocator.allocate(w, result), AllocationStatus::kOk);
  EXPECT_DOUBLE_EQ(result.thrust[0], 30.0);
  w[kSurge] = -30.0;
  EXPECT_EQ(allocator.allocate(w, result), AllocationStatus::kSaturated);
  EXPECT_DOUBLE_EQ(result.thrust[0], -10.0);
  EXPECT_NEAR(result.scale, 1.0 / 3.0, 1e-15);
}

TEST(ThrustAllocator, RejectsNonFiniteRequestsAndWrongSizes) {
  const ThrustAllocator allocator(girona());
  Allocation result(6);
  Vector6d w = Vector6d::Zero();
  w[kHeave] = std::nan("");
  EXPECT_EQ(allocator.allocate(w, result), AllocationStatus::kInvalidRequest);
  EXPECT_EQ(result.thrust.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(result.achieved.cwiseAbs().maxCoeff(), 0.0);
  Allocation wrong(4);
  EXPECT_EQ(allocator.allocate(Vector6d::Zero(), wrong), AllocationStatus::kSizeMismatch);
  EXPECT_THROW(ThrustAllocator(Tcm::Zero(6, 2), Eigen::Vector2d(1, 1), Eigen::Vector2d(1, 1),
                               Eigen::Vector2d(1, 0), kAllDofs),
               std::invalid_argument);
}

TEST(ThrustAllocator, AllocatesAndMapsToSetpointsWithoutAllocating) {
  const ThrustAllocator allocator(girona());
  Allocation result(6);
  Eigen::VectorXd setpoints(6);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> unit(-300.0, 300.0);
  std::vector<Vector6d> requests(64);
  for (auto& w : requests) {
    for (int k = 0; k < 6; ++k) {
      w[k] = unit(rng);
    }
  }
  testing::AllocationCounter counter;
  for (const auto& w : requests) {
    EXPECT_NE(allocator.allocate(w, result), AllocationStatus::kInvalidRequest);
    thrustToSetpoints(girona(), result.thrust, setpoints);
  }
  EXPECT_EQ(counter.count(), 0U);
  EXPECT_LE(setpoints.cwiseAbs().maxCoeff(), 1.0);
}

}  // namespace
}  // namespace uvms
