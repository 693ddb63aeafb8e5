#pragma once

// The vehicle's recent navigation, so that an image taken at time t is put
// in NED with the pose the vehicle had at t, not the pose when the image
// finished processing (at 0.5 m/s, 100 ms of latency is 5 cm).

#include <cstddef>
#include <vector>

#include <Eigen/Geometry>

namespace uvms {

/// A fixed-capacity ring of time-stamped body poses with interpolation.
/// push() is allocation-free and noexcept (it may run in the control tick).
/// Not thread-safe: the owner serializes push() and poseAt().
class PoseHistory {
 public:
  /// Keeps the last `capacity` (>= 2) samples; poseAt() does not bridge two
  /// samples more than `max_gap` [s] apart (a navigation dropout).
  PoseHistory(std::size_t capacity, double max_gap);

  /// Appends the body pose in NED at `stamp` [s]. Returns false and ignores
  /// the sample if it is non-finite, its rotation is not orthonormal (1e-6),
  /// or its stamp is not after the newest one.
  [[nodiscard]] bool push(double stamp, const Eigen::Isometry3d& world_T_body) noexcept;

  /// The pose at `stamp`: position interpolated linearly and orientation by
  /// slerp between the two samples around it. False (pose untouched) when
  /// `stamp` is outside the stored span or falls in a gap wider than max_gap.
  [[nodiscard]] bool poseAt(double stamp, Eigen::Isometry3d& world_T_body) const noexcept;

  std::size_t size() const noexcept { return size_; }
  void clear() noexcept { size_ = 0; }

 private:
  struct Sample {
    double stamp;
    Eigen::Vector3d position;
    Eigen::Quaterniond orientation;
  };
  const Sample& at(std::size_t logical) const noexcept;

  std::vector<Sample> ring_;
  std::size_t head_ = 0;  // index of the oldest sample
  std::size_t size_ = 0;
  double max_gap_;
};

}  // namespace uvms
