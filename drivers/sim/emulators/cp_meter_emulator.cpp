#include "drivers/sim/emulators/cp_meter_emulator.hpp"

#include <utility>

namespace uvms::drivers::emulators {

CpMeterEmulator::CpMeterEmulator(const CpLineFormat& format, const CpMeterDevice& meter,
                                 std::unique_ptr<ByteTransport> wire)
    : format_(format), meter_(meter), wire_(std::move(wire)), output_(*wire_, faults_, stats_) {}

void CpMeterEmulator::update(double now) noexcept {
  const CpReading& reading = meter_.reading();
  if (reading.sequence != sequence_) {
    sequence_ = reading.sequence;
    StreamMessage line;
    line.size = encodeCpReading(format_, "YX", reading.potential,
                                reinterpret_cast<char*>(line.bytes.data()), line.bytes.size());
    if (line.size == 0) {
      output_.countDropped(0);
    } else {
      output_.send(line, now);
    }
  }
  output_.release(now);
}

}  // namespace uvms::drivers::emulators
