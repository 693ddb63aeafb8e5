#pragma once

// The CP probe's meter on its wire (a pseudo-terminal or UDP): each new
// reading of the meter model (a CpMeterDevice, the simulator's: the
// potential it would show, open circuit and floating while the tip rests on
// the coating) goes out as one line in the configured layout with its
// checksum (encodeCpReading, drivers/cp/cp_line_format.hpp; talker "YX" for
// a "--" address), so lines leave at the meter's own rate. The meter has no
// fault report on its wire: silent, late and corrupt apply.

#include <cstdint>
#include <memory>

#include "drivers/cp/cp_line_format.hpp"
#include "drivers/interfaces/cp_meter_device.hpp"
#include "drivers/serial/byte_transport.hpp"
#include "drivers/sim/emulators/emulated_device.hpp"
#include "drivers/sim/emulators/stream_output.hpp"

namespace uvms::drivers::emulators {

/// A CP meter's readings as NMEA-framed lines on a byte transport.
class CpMeterEmulator final : public EmulatedDevice {
 public:
  /// `meter` (updated by its owner before each update here) must outlive
  /// the emulator, which owns `wire`.
  CpMeterEmulator(const CpLineFormat& format, const CpMeterDevice& meter,
                  std::unique_ptr<ByteTransport> wire);

  const char* name() const noexcept override { return "cp_meter"; }
  bool reportsFaults() const noexcept override { return false; }
  /// Sends the meter's reading if it is new (one the line cannot carry, not
  /// a finite number, is counted dropped). Never blocks or allocates.
  void update(double now) noexcept override;

  const StreamStats& streamStats() const noexcept { return output_.stats(); }

 private:
  const CpLineFormat format_;
  const CpMeterDevice& meter_;
  std::unique_ptr<ByteTransport> wire_;
  StreamOutput output_;
  std::uint64_t sequence_ = 0;
};

}  // namespace uvms::drivers::emulators
