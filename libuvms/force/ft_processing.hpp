#pragma once

// Wrist force-torque sensor processing: from the raw reading to the contact
// wrench at the probe tip.
//
// Reading convention (what the driver and the simulator deliver): the
// external loads acting on the tool (everything beyond the sensing element:
// contact at the tip, the tool's weight and buoyancy), as one wrench in the
// sensor frame (role "ft_sensor", URDF bravo_ft_sensor) with the moment about
// the sensor origin, plus the sensor's own offset (bias).
//
// Each tick: reject non-finite input, flag saturation, remove the tool's
// weight and buoyancy for the current orientation (tool_compensation.hpp)
// and the tared bias, low-pass (low_pass_filter.hpp), transport to the tip
// frame (role "probe_tip") and change sign, giving h: the wrench the probe
// applies TO the environment, about the tip. Pressing the probe along its
// pointing axis (tip +z) therefore reads a positive h_z, the sign in which
// the admittance's desired force is written.

#include <cstdint>

#include <Eigen/Geometry>

#include "libuvms/common/nodiscard.hpp"
#include "libuvms/config/config_node.hpp"
#include "libuvms/force/low_pass_filter.hpp"
#include "libuvms/force/tool_compensation.hpp"
#include "libuvms/force/wrench.hpp"

namespace uvms {

/// Health of the last FT sample.
enum class UVMS_NODISCARD FtStatus : std::uint8_t {
  kOk,         ///< processed normally
  kNonFinite,  ///< NaN/Inf in the reading or the frame poses: ignored, output held
  kSaturated,  ///< a component at or beyond its saturation level: processed, but the
               ///< true load may be larger than measured
};

/// "ok", "non_finite", "saturated".
const char* toString(FtStatus status) noexcept;

/// Configuration of FtProcessor (apps/config/force.yaml, key ft_processing).
struct FtProcessingParams {
  double cutoff_frequency = 20.0;  ///< [Hz] of the low-pass filter
  /// Full-scale range per component [N, N, N, N m, N m, N m].
  Wrench range = (Wrench() << 2000, 2000, 2000, 40, 40, 30).finished();
  /// A component is saturated when |reading| >= saturation_fraction x range.
  double saturation_fraction = 0.95;
  int tare_samples = 50;  ///< valid samples averaged by a tare
  ToolParams tool;

  /// Reads {cutoff_frequency, range, saturation_fraction, tare_samples,
  /// tool}; strict (ConfigError with file:line for unknown, missing or
  /// out-of-range keys).
  static FtProcessingParams fromConfig(const ConfigNode& node);
};

/// The processed FT sample.
struct ContactWrench {
  FtStatus status = FtStatus::kOk;
  /// Reading minus bias and tool load, filtered: the contact load on the
  /// tool in the reading convention (sensor frame, about the sensor origin).
  Wrench sensor = Wrench::Zero();
  /// h: the wrench the probe applies to the environment, tip frame, about the tip.
  Wrench tip = Wrench::Zero();
  /// h in NED axes, about the tip.
  Wrench world = Wrench::Zero();
};

/// Tare, tool compensation, filtering and transport of the wrist FT sensor.
///
/// Taring (requestTare) averages the next `tare_samples` valid readings
/// minus the tool load predicted for their orientation: the result is the
/// sensor's own offset, so the tare may be taken at any orientation but
/// must be taken out of contact. A hardware tare of the sensor zeroes it
/// with the tool's weight included; a software tare afterwards absorbs that.
class FtProcessor {
 public:
  /// Throws std::invalid_argument for a non-positive cut-off or tare count.
  explicit FtProcessor(const FtProcessingParams& params);

  /// Starts a new tare over the next `tare_samples` valid samples; the
  /// previous bias stays in use until it completes.
  void requestTare() noexcept;
  bool taring() const noexcept { return taring_; }
  /// True once a tare has completed.
  bool tared() const noexcept { return tared_; }
  /// The sensor offset removed from every reading (reading convention).
  const Wrench& bias() const noexcept { return bias_; }

  /// Processes one raw reading. `world_T_sensor` and `world_T_tip` are the
  /// poses in NED of the sensor and tip frames (forward kinematics), `dt`
  /// [s] the time since the previous sample (the filter holds for dt <= 0).
  /// A non-finite input leaves the output unchanged except for its status.
  [[nodiscard]] const ContactWrench& update(const Wrench& raw,
                                            const Eigen::Isometry3d& world_T_sensor,
                                            const Eigen::Isometry3d& world_T_tip,
                                            double dt) noexcept;
  const ContactWrench& output() const noexcept { return out_; }

  const FtProcessingParams& params() const noexcept { return params_; }

 private:
  FtProcessingParams params_;
  LowPassFilter<6> filter_;
  Wrench bias_ = Wrench::Zero();
  Wrench tare_sum_ = Wrench::Zero();
  int tare_count_ = 0;
  bool taring_ = false;
  bool tared_ = false;
  ContactWrench out_;
};

}  // namespace uvms
