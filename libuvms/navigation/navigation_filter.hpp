#pragma once

// The vehicle's navigation filter: an error-state extended Kalman filter in
// NED, run at the IMU (control) rate. The nominal state is position and
// velocity in NED, body attitude, gyro bias and accelerometer bias; the
// 15-dimensional error state [dp, dv, dtheta, dbg, dba] carries the
// covariance, with dtheta a small rotation in NED (R_true = Exp(dtheta) * R).
// The accelerometer bias is a state because an unestimated one leaks into
// the velocity between DVL samples: 1 mg of vertical bias alone held a docked
// vehicle's heave loop pushing against its magnet at 6 mm/s of phantom heave. Prediction integrates
// the IMU's angular rate and specific force; DVL bottom-track velocity (with its lever arm), depth,
// position fixes (GPS, USBL), AHRS attitude and true heading correct it.
//
// Late measurements are fused at their stamp: the filter keeps the last
// `history` seconds of ticks (prior state, covariance, IMU sample and the
// measurements fused there) and, when a sample older than the newest tick
// arrives, re-runs the ticks from its slot forward. Innovations are gated by
// their Mahalanobis distance; rejected, late, lock-less and fix-less samples
// are counted. The design follows cola2's navigator (the Girona1000's
// own stack: EKF over IMU, DVL, pressure, USBL/GPS) and robot_localization's
// ekf_node (per-sensor Mahalanobis thresholds, history re-propagation for
// late measurements); see docs/navigation.md.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "libuvms/navigation/navigation_filter_config.hpp"
#include "libuvms/navigation/navigation_samples.hpp"

namespace uvms::navigation {

inline constexpr int kErrorStateDim = 15;
using ErrorCovariance = Eigen::Matrix<double, kErrorStateDim, kErrorStateDim>;

/// The nominal state: body frame (base_link) in NED.
struct NavigationState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               ///< [m] NED
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();               ///< [m/s] NED
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< body to NED
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();              ///< [rad/s] body frame
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();             ///< [m/s^2] body frame
};

/// Which aiding is missing and whether the estimate may be flown on.
struct NavigationStatus {
  bool initialized = false;
  /// Initialized, attitude or heading aiding present, and the horizontal
  /// position one-sigma within max_position_stddev.
  bool valid = false;
  /// Per Aiding: no sample accepted within that source's timeout.
  std::array<bool, kAidingCount> missing{};
  /// [s] stamp of the newest accepted sample per Aiding (-inf if none).
  std::array<double, kAidingCount> last_accepted{};
};

/// Why samples were not fused, per source, since construction.
struct NavigationCounters {
  std::array<std::uint64_t, kAidingCount> accepted{};
  std::array<std::uint64_t, kAidingCount> outliers{};   ///< failed the Mahalanobis gate
  std::array<std::uint64_t, kAidingCount> too_old{};    ///< older than the history
  std::array<std::uint64_t, kAidingCount> slot_full{};  ///< too many samples in one tick
  std::uint64_t no_bottom_lock = 0;                     ///< DVL samples without bottom track
  std::uint64_t no_fix = 0;                             ///< position samples without a fix
  std::uint64_t imu_out_of_order = 0;                   ///< IMU stamp not after the previous one
  std::uint64_t imu_gaps = 0;                           ///< IMU steps longer than max_imu_gap
  std::uint64_t uninitialized_ticks = 0;                ///< ticks before the first attitude sample
};

/// The filter's output for one tick.
struct NavigationEstimate {
  double stamp = 0.0;  ///< [s] of the newest IMU sample
  NavigationState state;
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();   ///< [m/s] body frame
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  ///< [rad/s] body, bias removed
  ErrorCovariance covariance = ErrorCovariance::Identity();    ///< of [dp, dv, dtheta, dbg, dba]
  NavigationStatus status;
};

/// One tick's input: the new IMU sample and the aiding samples that arrived
/// since the previous tick (any order, any stamp within the history).
struct NavigationInput {
  ImuSample imu;
  const AidingSample* aiding = nullptr;
  std::size_t aiding_count = 0;
};

/// The filter: a const configuration and its preallocated history. Until it
/// is initialized (explicitly, or by the first attitude sample) ticks only
/// report an invalid status.
class NavigationFilter {
 public:
  /// At most this many aiding samples are fused per tick slot.
  static constexpr int kMaxAidingPerSlot = 6;

  explicit NavigationFilter(const NavigationFilterConfig& config);

  /// Starts from `state` with covariance `covariance` at time `stamp`,
  /// dropping the history.
  void initialize(double stamp, const NavigationState& state,
                  const ErrorCovariance& covariance) noexcept;

  /// Integrates the IMU sample, fuses the aiding samples at their stamps and
  /// writes the estimate. Allocates nothing, never throws.
  void update(const NavigationInput& input, NavigationEstimate& out) noexcept;

  const NavigationFilterConfig& config() const noexcept { return config_; }
  const NavigationCounters& counters() const noexcept { return counters_; }

 private:
  struct StoredAiding {
    AidingSample sample;
    bool counted = false;  // accepted/outlier counted once, on its first fusion
  };
  struct Slot {
    double stamp = 0.0;
    double dt = 0.0;                 // IMU step that led to this slot (0: first)
    Eigen::Vector3d angular_rate;    // body frame, bias not removed
    Eigen::Vector3d specific_force;  // body frame
    NavigationState prior;           // before this slot's aiding
    ErrorCovariance prior_covariance;
    std::array<StoredAiding, kMaxAidingPerSlot> aiding;
    int aiding_count = 0;
  };

  void pushSlot(double stamp, double dt, const Eigen::Vector3d& rate,
                const Eigen::Vector3d& force) noexcept;
  Slot& slot(std::size_t logical) noexcept;
  std::size_t nearestSlot(double stamp) const noexcept;
  void predict(double dt, const Eigen::Vector3d& rate, const Eigen::Vector3d& force) noexcept;
  void fuseSlot(Slot& slot) noexcept;
  bool fuse(const AidingSample& sample, const Eigen::Vector3d& angular_rate) noexcept;
  template <int M>
  bool correct(const Eigen::Matrix<double, M, 1>& residual,
               const Eigen::Matrix<double, M, kErrorStateDim>& jacobian,
               const Eigen::Matrix<double, M, M>& noise, double gate) noexcept;
  void writeEstimate(NavigationEstimate& out) const noexcept;

  const NavigationFilterConfig config_;
  // Rotations and noise derived once from the configuration.
  std::array<const AidingConfig*, kAidingCount> aiding_config_{};

  bool initialized_ = false;
  NavigationState state_;
  ErrorCovariance covariance_ = ErrorCovariance::Identity();
  NavigationStatus status_;
  NavigationCounters counters_;

  std::vector<Slot> ring_;  // capacity fixed at construction
  std::size_t head_ = 0;    // physical index of the oldest slot
  std::size_t size_ = 0;
};

}  // namespace uvms::navigation
