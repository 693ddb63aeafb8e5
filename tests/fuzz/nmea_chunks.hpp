#pragma once

// Cuts a fuzz input into the reads a serial port or a datagram socket hands
// a line framer (1..max_chunk bytes each) and feeds them to an NMEA framer,
// calling on_sentence for every checked sentence: the NMEA and CP meter
// targets share it.

#include <cstddef>
#include <cstdint>
#include <fuzzer/FuzzedDataProvider.h>
#include <vector>

#include "drivers/nav/nmea_framer.hpp"

namespace uvms::fuzz {

template <typename OnSentence>
void feedNmeaChunks(FuzzedDataProvider& input, drivers::NmeaFramer& framer,
                    OnSentence&& on_sentence) {
  while (input.remaining_bytes() > 0) {
    const std::size_t chunk = input.ConsumeIntegralInRange<std::size_t>(1, 128);
    const std::vector<std::uint8_t> bytes = input.ConsumeBytes<std::uint8_t>(chunk);
    std::size_t offset = 0;
    while (offset < bytes.size()) {
      drivers::NmeaSentence sentence;
      bool complete = false;
      offset += framer.push(bytes.data() + offset, bytes.size() - offset, sentence, complete);
      if (complete) {
        on_sentence(sentence);
      }
    }
  }
}

}  // namespace uvms::fuzz
