#pragma once

// A CAN bus shared by several devices (thrusters and arm drives may sit on
// the same wires): poll() drains the transport and hands every frame to
// every listener, so no device swallows another's frames.

#include <memory>
#include <vector>

#include "drivers/can/can_transport.hpp"

namespace uvms::drivers {

/// Receives the frames of a bus.
class CanListener {
 public:
  virtual ~CanListener() = default;
  /// Called from CanBus::poll for each received data frame; `now` [s].
  virtual void onFrame(const CanFrame& frame, double now) noexcept = 0;
};

/// A transport with a fan-out to its listeners.
class CanBus {
 public:
  explicit CanBus(std::unique_ptr<CanTransport> transport);

  /// Registers a listener (configuration time; not owned).
  void addListener(CanListener* listener);
  void removeListener(CanListener* listener) noexcept;
  /// Drains the transport; error frames update the stats only.
  void poll(double now) noexcept;
  bool send(const CanFrame& frame) noexcept { return transport_->send(frame); }
  const CanBusStats& stats() const noexcept { return transport_->stats(); }
  /// The transport, e.g. "slcan /dev/ttyACM0" (for reports).
  const char* describe() const noexcept { return transport_->describe(); }
  CanTransport& transport() noexcept { return *transport_; }

 private:
  std::unique_ptr<CanTransport> transport_;
  std::vector<CanListener*> listeners_;
};

}  // namespace uvms::drivers
