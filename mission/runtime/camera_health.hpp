#pragma once

// The forward camera as a drivers::Device named "camera", whose health is
// the frames' arrival. The camera itself is only a frame source
// (drivers::CameraDevice), grabbed by the structure localizer rather than
// the control tick, so the localizer that takes its frames keeps the
// record: the vision worker's grabs (ThreadedStructureLocalizer, every
// frame, localizing or not) or the simulated camera's newest exposure
// (CameraStructureLocalizer in the simulator, which renders only the
// frames it localizes on). The control thread reads health() every tick:
// it is computed from the newest frame's time and the clock, lock-free.
//
// States: kStarting until the first frame arrived; kOk while the newest
// frame is at most `frame_timeout` old; kFault once it is older. A camera
// that delivers again is kOk again: the mission's health monitor decides
// what a fault means (docs/architecture.md, "mission/nodes,
// mission/runtime, mission/trees").

#include <functional>
#include <string>

#include "drivers/interfaces/device.hpp"
#include "libuvms/common/clock.hpp"

namespace uvms::mission {

/// Frame-arrival watchdog of the forward camera, as a Device ("camera").
class CameraHealth final : public drivers::Device {
 public:
  /// Time [s, on the clock] of the newest frame the camera delivered, or a
  /// negative value while none has. Called by health() on any thread: it
  /// must not throw, allocate or block (an atomic load).
  using NewestFrame = std::function<double()>;

  /// `frame_timeout` [s] > 0 (the camera source's or the simulated
  /// camera's `frame_timeout`); `clock` must outlive the object. Throws
  /// std::invalid_argument on a bad timeout or an empty `newest_frame`.
  CameraHealth(double frame_timeout, const Clock& clock, NewestFrame newest_frame);

  const char* name() const noexcept override { return "camera"; }
  /// The camera is opened and closed by its owner (the hardware world, the
  /// simulator): starting, updating or stopping the watchdog changes nothing.
  void start(double /*now*/) override {}
  void update(double /*now*/) noexcept override {}
  void stop() noexcept override {}
  /// Lock-free and allocation-free; `last_feedback` is the newest frame's time.
  drivers::DeviceHealth health() const noexcept override;

  /// [s]
  [[nodiscard]] double frameTimeout() const noexcept { return frame_timeout_; }
  /// True when no frame arrived within the timeout before `now` [s],
  /// counting from `since` [s] at the earliest: a localization that began
  /// less than a timeout ago has not waited long enough to call the
  /// camera silent, even when no frame ever came.
  [[nodiscard]] bool silent(double since, double now) const noexcept;
  /// Why a localization that began at `since` fails at `now` on a silent
  /// camera; names the camera, the timeout and the newest frame's age.
  [[nodiscard]] std::string silenceReason(double since, double now) const;

 private:
  double frame_timeout_;
  const Clock& clock_;
  NewestFrame newest_frame_;
};

}  // namespace uvms::mission
