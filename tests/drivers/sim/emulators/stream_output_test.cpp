// StreamOutput: whole messages onto the wire as the faults say, a message
// the wire cannot take dropped and counted, never cut.

#include "drivers/sim/emulators/stream_output.hpp"

#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "tests/drivers/serial/memory_transport.hpp"

namespace uvms::drivers::emulators {
namespace {

StreamMessage message(const std::string& text) {
  StreamMessage m;
  std::memcpy(m.bytes.data(), text.data(), text.size());
  m.size = text.size();
  return m;
}

struct Fixture {
  drivers::testing::MemoryPipe pipe;
  drivers::testing::MemoryTransport wire{pipe};
  DeviceFaults faults;
  EmulatorStats stats;
  StreamOutput output{wire, faults, stats};
  std::string written() const { return std::string(pipe.outbound.begin(), pipe.outbound.end()); }
};

TEST(StreamOutput, WritesWholeMessagesAndCountsThem) {
  Fixture f;
  f.output.send(message("$YXDPT,1.000,0.000*40\r\n"), 0.0);
  f.output.send(message("$YXDPT,2.000,0.000*43\r\n"), 0.1);
  EXPECT_EQ(f.written(), "$YXDPT,1.000,0.000*40\r\n$YXDPT,2.000,0.000*43\r\n");
  EXPECT_EQ(f.output.stats().samples, 2U);
  EXPECT_EQ(f.output.stats().bytes, 46U);
  EXPECT_EQ(f.stats.sent, 2U);
}

TEST(StreamOutput, AMessageTheWireRefusesIsDroppedWholeAndCounted) {
  Fixture f;
  f.pipe.refuse_writes = true;
  f.output.send(message("$YXDPT,1.000,0.000*40\r\n"), 0.0);
  f.pipe.refuse_writes = false;
  f.output.send(message("$YXDPT,2.000,0.000*43\r\n"), 0.1);
  EXPECT_EQ(f.written(), "$YXDPT,2.000,0.000*43\r\n");
  EXPECT_EQ(f.output.stats().dropped, 1U);
  EXPECT_EQ(f.output.stats().dropped_bytes, 23U);
  EXPECT_EQ(f.output.stats().samples, 1U);
}

TEST(StreamOutput, SilentSendsNothing) {
  Fixture f;
  f.faults.silent = true;
  f.output.send(message("abc\r\n"), 0.0);
  EXPECT_TRUE(f.pipe.outbound.empty());
  EXPECT_EQ(f.stats.suppressed, 1U);
}

TEST(StreamOutput, CorruptFlipsTheLastChecksumDigitOfASentence) {
  Fixture f;
  f.faults.corrupt = true;
  f.output.send(message("$YXDPT,1.000,0.000*40\r\n"), 0.0);
  EXPECT_EQ(f.written(), "$YXDPT,1.000,0.000*41\r\n");  // '0' ^ 1
  EXPECT_EQ(f.stats.corrupted, 1U);
}

TEST(StreamOutput, LateHoldsMessagesBackByTheDelayInOrder) {
  Fixture f;
  f.faults.delay = 0.25;
  f.output.send(message("a"), 1.0);
  f.output.send(message("b"), 1.125);
  f.output.release(1.2);
  EXPECT_TRUE(f.pipe.outbound.empty());
  f.output.release(1.25);
  EXPECT_EQ(f.written(), "a");
  f.output.release(1.375);
  EXPECT_EQ(f.written(), "ab");
}

}  // namespace
}  // namespace uvms::drivers::emulators
