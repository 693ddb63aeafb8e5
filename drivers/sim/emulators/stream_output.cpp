#include "drivers/sim/emulators/stream_output.hpp"

namespace uvms::drivers::emulators {

void StreamOutput::send(const StreamMessage& message, double now) noexcept {
  faulty_.send(
      message, now,
      [](StreamMessage& m) noexcept {
        if (m.size >= 3) {
          m.bytes[m.size - 3] ^= 0x01;
        }
      },
      [this](const StreamMessage& m) noexcept { write(m); });
}

void StreamOutput::release(double now) noexcept {
  faulty_.release(now, [this](const StreamMessage& m) noexcept { write(m); });
}

void StreamOutput::countDropped(std::size_t bytes) noexcept {
  ++stats_.dropped;
  stats_.dropped_bytes += bytes;
}

void StreamOutput::write(const StreamMessage& message) noexcept {
  if (!wire_.write(message.bytes.data(), message.size)) {
    countDropped(message.size);
    return;
  }
  ++stats_.samples;
  stats_.bytes += message.size;
}

}  // namespace uvms::drivers::emulators
