#pragma once

// Joint limits as a set (inequality) task: Table 1 task 1.
//
// Each watched joint must stay in [lower, upper]. Near each hard limit lies
// an activation band of width `activation_margin`; a joint entering it
// becomes a boundary candidate, and stops being one only once it is back
// inside by `hysteresis` more (lower + margin + hysteresis, or
// upper - margin - hysteresis), so a joint hovering at the band's edge does
// not flip in and out.
//
// Only boundary candidates are ever considered (Moe et al. 2016): for each,
// the solver decides whether its row enters the hierarchy (as an equality
// row at the top, sigma_dot_ref = K (edge - q), which holds the joint at the
// band's edge or brings it back to it) or is left out because the solution
// without it already moves the joint back inside. To release a row that was
// in the hierarchy on the previous tick, the solution must move the joint
// inside at `release_velocity` or faster: a velocity hysteresis, so a lower
// task whose wish hovers around zero does not make the row chatter.
//
// A joint in the band is stopped (or turned back) on the tick after it
// enters, so it never gets deeper into the band than its velocity limit
// times the tick period: the band must be wider than that (0.5 rad/s x 10 ms
// = 5 mrad for the Bravo at 100 Hz, against the default 0.1 rad margin). The
// loader checks that the margin is positive and that both bands and their
// hystereses fit inside each joint's range.

#include <array>
#include <cstdint>
#include <vector>

#include "libuvms/tp/task.hpp"

namespace uvms {

/// Which hard limit a joint is a boundary candidate for.
enum class LimitSide : std::int8_t { kNone = 0, kLower = -1, kUpper = 1 };

/// Runtime state of a joint-limit task: candidates and applied rows.
struct JointLimitState {
  std::array<LimitSide, kMaxTaskRows> side{};
  std::array<bool, kMaxTaskRows> applied{};
  /// Rows that entered the hierarchy (not applied -> applied), since start.
  int activations = 0;
};

/// Keeps arm joints inside their limits (set-based task).
class JointLimitTask final : public Task {
 public:
  /// Limit-specific configuration.
  struct Params {
    std::vector<int> joints;         ///< indices into Model::joints, with finite limits
    double activation_margin = 0.0;  ///< band width inside each hard limit
    double hysteresis = 0.0;         ///< extra distance to leave the band
    double release_velocity = 0.0;   ///< inward speed needed to release an applied row
  };

  JointLimitTask(Common common, Params params);

  const std::vector<int>& joints() const noexcept { return params_.joints; }
  const Params& params() const noexcept { return params_; }

  /// Updates the boundary candidates from q, with hysteresis.
  void updateBoundary(const TaskContext& context, JointLimitState& state) const noexcept;
  /// Whether candidate `row` may stay out of the hierarchy given the
  /// solution `zeta` computed without it (it moves the joint back inside).
  bool releases(int row, const Model& model, const JointLimitState& state,
                const VelocityVector& zeta) const noexcept;

  /// Set tasks have no setpoint: nothing to latch.
  void latch(const TaskContext& context, TaskSetpoint& setpoint) const noexcept override;
  /// All rows: J selects every watched joint, error = edge - q inside a
  /// band (0 elsewhere), sigma_dot_ref = K error, within tolerance when no
  /// joint is inside a band.
  void evaluate(const TaskContext& context, const TaskSetpoint& setpoint,
                TaskEvaluation& out) const noexcept override;

 private:
  Params params_;
};

}  // namespace uvms
