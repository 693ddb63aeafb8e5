#pragma once

// Thrust allocation: which force each thruster must produce for a requested
// body wrench.
//
// With B the 6 x n thruster configuration matrix, S the selection of the
// allocated wrench components and W = diag(weights) the thrusters' costs,
// the allocator returns the least-cost thrusts that reproduce the allocated
// components,
//
//   u = W^-1/2 (S B W^-1/2)^+ S w,
//
// where ^+ is the pseudo-inverse from a complete orthogonal decomposition, so
// a rank-deficient B (the Girona1000's cannot make a pure roll moment) gives
// the least-squares, minimum-cost solution instead of failing. The matrix is
// built once; a tick is one matrix-vector product.
//
// Saturation scales the whole thrust vector by the largest factor s <= 1
// that keeps every thruster within its limit. Since u is linear in w, the
// produced wrench is s times the reproducible part of the request: its
// direction is kept and only its magnitude shrinks. Clipping thrusters one by
// one instead would turn the vehicle in a direction nobody asked for.

#include <array>

#include <Eigen/Core>

#include "libuvms/common/nodiscard.hpp"
#include "libuvms/model/model.hpp"
#include "libuvms/vehicle/thruster_layout.hpp"
#include "libuvms/vehicle/vehicle_dofs.hpp"

namespace uvms {

/// How an allocation went.
enum class UVMS_NODISCARD AllocationStatus {
  kOk,              ///< the request is produced as reproducible, within every limit
  kSaturated,       ///< scaled down (same direction) to respect the thruster limits
  kInvalidRequest,  ///< non-finite request: all thrusts zero
  kSizeMismatch,    ///< the result was sized for another number of thrusters; untouched
};

/// Human-readable name of a status, for logs.
const char* toString(AllocationStatus status) noexcept;

/// The result of one allocation, preallocated for a number of thrusters.
struct Allocation {
  explicit Allocation(int thrusters) : thrust(Eigen::VectorXd::Zero(thrusters)) {}
  Eigen::VectorXd thrust;                ///< [N] per thruster, within its limits
  Vector6d achieved = Vector6d::Zero();  ///< [N, N m] wrench the thrusts produce, B u
  double scale = 1.0;                    ///< saturation factor in (0, 1]; 0 for an invalid request
  AllocationStatus status = AllocationStatus::kOk;
};

/// Weighted pseudo-inverse allocation with direction-keeping saturation.
class ThrustAllocator {
 public:
  /// From a layout: its TCM, weights, allocated DOFs and the max thrusts of
  /// each thruster's polynomial as limits.
  explicit ThrustAllocator(const ThrusterLayout& layout);

  /// From an explicit TCM and per-thruster limits (magnitudes > 0 [N]) and
  /// weights (> 0). Throws std::invalid_argument on inconsistent sizes or values.
  ThrustAllocator(const Eigen::Matrix<double, 6, Eigen::Dynamic>& tcm,
                  const Eigen::VectorXd& max_positive, const Eigen::VectorXd& max_negative,
                  const Eigen::VectorXd& weights,
                  const std::array<bool, kVehicleDofs>& allocated_dofs);

  /// Allocates `wrench` ([F; tau] about base_link) into `result`.
  /// Allocation-free; returns result.status.
  [[nodiscard]] AllocationStatus allocate(const Vector6d& wrench,
                                          Allocation& result) const noexcept;

  /// The part of `wrench` the thrusters can reproduce when no limit binds:
  /// B A w (equal to w on the allocated DOFs when the rows have full rank).
  Vector6d reproducible(const Vector6d& wrench) const noexcept { return projection_ * wrench; }

  int thrusterCount() const noexcept { return static_cast<int>(tcm_.cols()); }
  /// Rank of the allocated rows of the TCM.
  int rank() const noexcept { return rank_; }
  const Eigen::Matrix<double, 6, Eigen::Dynamic>& tcm() const noexcept { return tcm_; }
  /// A in u = A w, before saturation (n x 6).
  const Eigen::Matrix<double, Eigen::Dynamic, 6>& allocationMatrix() const noexcept {
    return allocation_;
  }
  const Eigen::VectorXd& maxPositive() const noexcept { return max_positive_; }
  const Eigen::VectorXd& maxNegative() const noexcept { return max_negative_; }

 private:
  Eigen::Matrix<double, 6, Eigen::Dynamic> tcm_;
  Eigen::Matrix<double, Eigen::Dynamic, 6> allocation_;
  Eigen::Matrix<double, 6, 6> projection_;  ///< B A
  Eigen::VectorXd max_positive_;
  Eigen::VectorXd max_negative_;
  int rank_ = 0;
};

}  // namespace uvms
