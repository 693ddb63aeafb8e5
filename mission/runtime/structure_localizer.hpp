#pragma once

// How the runtime obtains the structure's pose: camera frames, marker
// detection, the marker map and the cylinder fit, behind one interface so
// that the vehicle (worker thread) and the simulator (lock-step, for
// reproducible runs) can schedule the image work differently.

#include "drivers/interfaces/device.hpp"
#include "mission/nodes/robot.hpp"

namespace uvms::mission {

/// Localizes the structure from camera observations.
class StructureLocalizer {
 public:
  virtual ~StructureLocalizer() = default;
  /// Records the vehicle pose at `stamp` [s], every control tick, so that
  /// images are placed with the pose of their exposure. Allocation-free.
  /// False when the pose was refused (not finite, not a rotation, or not
  /// after the previous stamp).
  [[nodiscard]] virtual bool recordPose(double stamp,
                                        const Eigen::Isometry3d& world_T_body) noexcept = 0;
  /// Forgets previous observations and starts collecting new ones.
  virtual void start(double now) = 0;
  /// Advances the localization at mission time `now`; when it returns
  /// kSucceeded or kFailed, `fix` holds the result (or the failure reason).
  virtual Progress poll(double now, StructureFix& fix) = 0;
  /// The camera's health as a Device named "camera": its frame arrival
  /// (CameraHealth), watched in every phase, not only while localizing.
  /// Read by the control thread every tick: noexcept, allocation-free,
  /// never blocks.
  [[nodiscard]] virtual const drivers::Device& camera() const noexcept = 0;
};

}  // namespace uvms::mission
