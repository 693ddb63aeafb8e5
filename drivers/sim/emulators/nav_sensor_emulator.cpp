#include "drivers/sim/emulators/nav_sensor_emulator.hpp"

#include <algorithm>
#include <utility>

namespace uvms::drivers::emulators {

static_assert(StreamMessage::kCapacity >= EncodedNavSample::kCapacity,
              "a stream message holds any encoded sample");

NavSensorEmulator::NavSensorEmulator(NavStream stream, double latency,
                                     std::unique_ptr<ByteTransport> wire)
    : stream_(stream),
      latency_(latency),
      wire_(std::move(wire)),
      output_(*wire_, faults_, stats_) {}

void NavSensorEmulator::queue(const EncodedNavSample& sample, double measurement_time) noexcept {
  StreamMessage message;
  message.size = sample.size;
  std::copy_n(sample.bytes.begin(), sample.size, message.bytes.begin());
  if (!in_flight_.push(message, measurement_time + latency_)) {
    output_.countDropped(message.size);
  }
}

void NavSensorEmulator::update(double now) noexcept {
  StreamMessage message;
  while (in_flight_.pop(now, message)) {
    output_.send(message, now);
  }
  output_.release(now);
}

}  // namespace uvms::drivers::emulators
