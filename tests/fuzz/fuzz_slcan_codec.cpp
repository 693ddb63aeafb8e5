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
#include <string_view>
#include <vector>

#include "drivers/can/slcan_codec.hpp"
#include "drivers/can/slcan_transport.hpp"
#include "tests/fuzz/datagram_transport.hpp"
#include "tests/fuzz/fuzz_check.hpp"
#include "tests/fuzz/lines.hpp"
#include "tests/fuzz/reads.hpp"

namespace {

using namespace uvms::drivers;

bool validFrame(const CanFrame& frame) {
  return frame.dlc <= 8 && frame.id <= (frame.extended ? 0x1FFFFFFFU : 0x7FFU) && !frame.error;
}

void checkLine(std::string_view line) {
  CanFrame frame;
  if (parseSlcanLine(line.data(), line.size(), frame) != SlcanLine::kFrame) {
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
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  uvms::fuzz::forEachLine(text, '\r', [](std::string_view line) { checkLine(line); });
  const auto line_ends = static_cast<std::size_t>(
      std::count_if(text.begin(), text.end(), [](char c) { return c == '\r' || c == '\a'; }));

  auto owned = std::make_unique<uvms::fuzz::DatagramTransport>();
  uvms::fuzz::DatagramTransport& port = *owned;
  SlcanTransport transport(std::move(owned), 500000);
  FuzzedDataProvider input(data, size);
  std::size_t frames = 0;
  uvms::fuzz::forEachRead(input, 512, [&](const std::vector<std::uint8_t>& bytes) {
    port.deliver(bytes);
    CanFrame frame;
    while (transport.receive(frame)) {
      UVMS_FUZZ_CHECK(validFrame(frame));
      ++frames;
    }
  });
  // The stream view consumes read sizes from the same bytes, so it sees at
  // most as many line ends as the whole input holds.
  UVMS_FUZZ_CHECK(frames <= line_ends);
  UVMS_FUZZ_CHECK(transport.stats().rx_frames == frames);
  return 0;
}
