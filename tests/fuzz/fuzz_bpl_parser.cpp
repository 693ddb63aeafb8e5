// The BPL stream parser (drivers/serial/bpl_parser.hpp) on a byte stream cut
// into arbitrary reads. Invariants: every frame ends at a 0x00, so packets
// plus rejected frames never exceed the 0x00 bytes fed; every delivered
// packet is valid (size within kMaxDataSize) and, re-encoded by
// encodePacket, parses back to the same packet in a fresh parser.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <fuzzer/FuzzedDataProvider.h>

#include "drivers/serial/bpl_codec.hpp"
#include "drivers/serial/bpl_parser.hpp"
#include "tests/fuzz/fuzz_check.hpp"
#include "tests/fuzz/reads.hpp"

namespace {

using namespace uvms::drivers::bpl;

bool samePacket(const Packet& a, const Packet& b) {
  return a.device_id == b.device_id && a.packet_id == b.packet_id && a.size == b.size &&
         std::memcmp(a.data.data(), b.data.data(), a.size) == 0;
}

void checkRoundTrip(const Packet& packet) {
  UVMS_FUZZ_CHECK(packet.size <= kMaxDataSize);
  std::uint8_t frame[kMaxEncodedSize];
  const std::size_t n = encodePacket(packet.device_id, packet.packet_id, packet.data.data(),
                                     packet.size, frame, sizeof(frame));
  UVMS_FUZZ_CHECK(n > 0 && frame[n - 1] == 0);
  Parser parser;
  std::size_t count = 0;
  parser.feed(frame, n, [&](const Packet& again) {
    UVMS_FUZZ_CHECK(samePacket(packet, again));
    ++count;
  });
  UVMS_FUZZ_CHECK(count == 1 && parser.stats().rejected() == 0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider input(data, size);
  Parser parser;
  std::uint64_t delivered = 0;
  std::uint64_t terminators = 0;
  uvms::fuzz::forEachRead(input, 256, [&](const std::vector<std::uint8_t>& bytes) {
    for (const std::uint8_t b : bytes) {
      terminators += b == 0 ? 1 : 0;
    }
    parser.feed(bytes.data(), bytes.size(), [&](const Packet& packet) {
      ++delivered;
      checkRoundTrip(packet);
    });
  });
  const ParserStats& stats = parser.stats();
  UVMS_FUZZ_CHECK(stats.packets == delivered);
  UVMS_FUZZ_CHECK(stats.packets + stats.rejected() <= terminators);
  return 0;
}
