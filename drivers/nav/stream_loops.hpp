#pragma once

// The two loops every navigation driver runs: poll() takes what has arrived
// on the transport in chunks, each with the host time it was read (the
// receive time samples are stamped from); consume() runs a streaming
// parser over a chunk, record by record.

#include <array>
#include <cstddef>
#include <cstdint>

#include "drivers/serial/byte_transport.hpp"
#include "libuvms/common/clock.hpp"

namespace uvms::drivers {

/// Calls consume(data, size, now) for each chunk pending on `transport`
/// until it has nothing more. Allocation-free; `consume` must not throw.
template <typename Consume>
void drainTransport(ByteTransport& transport, const Clock& clock, Consume&& consume) noexcept {
  std::array<std::uint8_t, 512> chunk;
  for (;;) {
    const std::size_t n = transport.read(chunk.data(), chunk.size());
    if (n == 0)
      return;
    consume(chunk.data(), n, clock.now());
  }
}

/// Runs `parser` (push(data, size, Record&, bool& complete) -> consumed, as
/// NmeaFramer and Pd6Parser have) over all of `data`, calling
/// on_record(const Record&) for each complete record.
template <typename Record, typename Parser, typename OnRecord>
void forEachRecord(Parser& parser, const std::uint8_t* data, std::size_t size,
                   OnRecord&& on_record) noexcept {
  std::size_t offset = 0;
  while (offset < size) {
    Record record;
    bool complete = false;
    offset += parser.push(data + offset, size - offset, record, complete);
    if (complete)
      on_record(static_cast<const Record&>(record));
  }
}

}  // namespace uvms::drivers
