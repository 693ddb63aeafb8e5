#pragma once

// Cuts a fuzz input into the reads a serial port or a socket hands a stream
// parser: 1..max_read bytes each, the sizes drawn from the input's back
// (FuzzedDataProvider), the bytes from its front.

#include <cstddef>
#include <cstdint>
#include <fuzzer/FuzzedDataProvider.h>
#include <vector>

namespace uvms::fuzz {

template <typename OnRead>
void forEachRead(FuzzedDataProvider& input, std::size_t max_read, OnRead&& on_read) {
  while (input.remaining_bytes() > 0) {
    const std::size_t size = input.ConsumeIntegralInRange<std::size_t>(1, max_read);
    const std::vector<std::uint8_t> bytes = input.ConsumeBytes<std::uint8_t>(size);
    on_read(bytes);
  }
}

}  // namespace uvms::fuzz
