#pragma once

// The recursive null-space task-priority resolution (DESIGN.md §5), one task
// at a time in priority order, over preallocated storage.
//
// Projected residual (Siciliano & Slotine 1991), the default:
//   zeta_k = zeta_{k-1} + (J_k N_{k-1})^# (sigma_dot_ref_k - J_k zeta_{k-1})
// Post-projection, singularity-robust (Chiaverini 1997):
//   zeta_k = zeta_{k-1} + N_{k-1} J_k^# sigma_dot_ref_k
// Both share the projector update
//   N_k = N_{k-1} - (J_k N_{k-1})^# (J_k N_{k-1}),   N_0 = I,
// which, with undamped higher tasks, makes J_i N_k = 0 for every i <= k:
// nothing a lower task adds can change a higher task's J_i zeta.
//
// Which to choose (exact lower tasks against boundedness at algorithmic
// singularities) and why the damped projector stays continuous are derived
// in docs/architecture.md (libuvms/tp, "The two recursions").

#include "libuvms/tp/damped_pseudo_inverse.hpp"
#include "libuvms/tp/tp_matrices.hpp"

namespace uvms {

/// Which of the two classical recursions the solver uses.
enum class Recursion { kProjectedResidual, kPostProjection };

/// Whether addTask updates N: the lowest task of a pass may skip it, since
/// no task below reads it (nullSpace() is then left as it was).
enum class Projector { kUpdate, kSkip };

/// Workspace of one pass of the recursion: zeta and the null-space projector.
class PriorityRecursion {
 public:
  /// Sized for `nv` zeta columns (nv <= kMaxVelocities).
  explicit PriorityRecursion(int nv);

  /// Starts a pass: zeta = 0, N = I.
  void reset() noexcept;
  /// Adds a task (J: m x nv, sigma_dot_ref: m) below the ones already added.
  /// Returns the conditioning of J N (post-projection: `damped` also when J
  /// itself needed damping).
  Conditioning addTask(const TaskMatrix& J, const TaskVector& sigma_dot_ref, Recursion recursion,
                       const DampingRule& damping,
                       Projector projector = Projector::kUpdate) noexcept;

  const VelocityVector& zeta() const noexcept { return zeta_; }
  const VelocityMatrix& nullSpace() const noexcept { return null_space_; }

 private:
  int nv_;
  VelocityVector zeta_;
  VelocityMatrix null_space_;
  VelocityMatrix projector_;
  TaskMatrix projected_;
  TaskVector residual_;
  VelocityVector step_;
  VelocityVector unprojected_;
  DampedPseudoInverse projected_inverse_;
  DampedPseudoInverse task_inverse_;
};

}  // namespace uvms
