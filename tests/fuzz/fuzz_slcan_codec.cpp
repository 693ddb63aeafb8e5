// slcan (drivers/can/slcan_codec.hpp, slcan_transport.hpp): the Lawicell
// line parser on every CR-delimited line of the input, and the same bytes
// streamed through SlcanTransport in reads of arbitrary size, as a USB
// adapter delivers them. Invariants: a line that parses as a frame is a
// valid frame (identifier within 11 or 29 bits, dlc <= 8) and its
// formatSlcanFrame line parses back to the same frame; the transport
// delivers only valid frames, never more than the lines it received.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <fuzzer/FuzzedDataProvider.h>
#include <memory>
#include <vector>

#include "drivers/can/slcan_codec.hpp"
#include "drivers/can/slcan_transport.hpp"
#include "tests/fuzz/datagram_transport.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace {

using namespace uvms::drivers;

bool validFrame(const CanFrame& frame) {
  return frame.dlc <= 8 && frame.id <= (frame.extended ? 0x1FFFFFFFU : 0x7FFU) && !frame.error;
}

void checkLine(const char* line, std::size_t length) {
  CanFrame frame;
  if (parseSlcanLine(line, length, frame) != SlcanLine::kFrame) {
    return;
  }
  UVMS_FUZZ_CHECK(validFrame(frame));
  char formatted[64];
  const std::size_t n = formatSlcanFrame(frame, formatted, sizeof(formatted));
  UVMS_FUZZ_CHECK(n > 1 && formatted[n - 1] == '\r');
  CanFrame again;
  UVMS_FUZZ_CHECK(parseSlcanLine(formatted, n - 1, again) == SlcanLine::kFrame);
  UVMS_FUZZ_CHECK(sameFrame(frame, again));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const char* text = reinterpret_cast<const char*>(data);
  std::size_t start = 0;
  std::size_t line_ends = 0;
  for (std::size_t i = 0; i <= size; ++i) {
    if (i == size || text[i] == '\r') {
      checkLine(text + start, i - start);
      start = i + 1;
    }
    if (i < size && (text[i] == '\r' || text[i] == '\a')) {
      ++line_ends;
    }
  }

  auto owned = std::make_unique<uvms::fuzz::DatagramTransport>();
  uvms::fuzz::DatagramTransport& port = *owned;
  SlcanTransport transport(std::move(owned), 500000);
  FuzzedDataProvider input(data, size);
  std::size_t frames = 0;
  while (input.remaining_bytes() > 0) {
    const std::size_t chunk = input.ConsumeIntegralInRange<std::size_t>(1, 512);
    port.deliver(input.ConsumeBytes<std::uint8_t>(chunk));
    CanFrame frame;
    while (transport.receive(frame)) {
      UVMS_FUZZ_CHECK(validFrame(frame));
      ++frames;
    }
  }
  // The stream view consumes chunk sizes from the same bytes, so it sees at
  // most as many line ends as the whole input holds.
  UVMS_FUZZ_CHECK(frames <= line_ends);
  UVMS_FUZZ_CHECK(transport.stats().rx_frames == frames);
  return 0;
}
