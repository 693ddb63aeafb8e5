#pragma once

// Feeds a fuzz input to an NMEA framer in the reads a serial port or a
// datagram socket hands it (reads.hpp), calling on_sentence for every
// checked sentence: the NMEA and CP meter targets share it.

#include <cstddef>
#include <cstdint>
#include <fuzzer/FuzzedDataProvider.h>
#include <vector>

#include "drivers/nav/nmea_framer.hpp"
#include "tests/fuzz/reads.hpp"

namespace uvms::fuzz {

template <typename OnSentence>
void feedNmeaChunks(FuzzedDataProvider& input, drivers::NmeaFramer& framer,
                    OnSentence&& on_sentence) {
  forEachRead(input, 128, [&](const std::vector<std::uint8_t>& bytes) {
    std::size_t offset = 0;
    while (offset < bytes.size()) {
      drivers::NmeaSentence sentence;
      bool complete = false;
      offset += framer.push(bytes.data() + offset, bytes.size() - offset, sentence, complete);
      if (complete) {
        on_sentence(sentence);
      }
    }
  });
}

}  // namespace uvms::fuzz
