// candump -l log lines (drivers/can/candump_log.hpp), as CandumpReader and
// uvms_hw replay read them: every newline-delimited line of the input.
// Invariants: a parsed record holds a valid frame and a finite stamp, and
// formatCandumpLine writes a line that parses back to the same frame,
// channel and stamp (to the format's microseconds).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "drivers/can/candump_log.hpp"
#include "tests/fuzz/fuzz_check.hpp"
#include "tests/fuzz/lines.hpp"

namespace {

using namespace uvms::drivers;

void checkLine(const std::string& line) {
  CandumpRecord record;
  if (!parseCandumpLine(line, record)) {
    return;
  }
  const CanFrame& frame = record.frame;
  UVMS_FUZZ_CHECK(frame.dlc <= 8 && std::isfinite(record.stamp));
  UVMS_FUZZ_CHECK(frame.id <= (frame.extended ? 0x1FFFFFFFU : 0x7FFU));
  UVMS_FUZZ_CHECK(!record.channel.empty());
  if (record.channel.find('\0') != std::string::npos) {
    return;  // formatCandumpLine takes the channel as a C string: it cannot be written back
  }
  std::string formatted(line.size() + 400, '\0');
  const std::size_t n = formatCandumpLine(frame, record.stamp, record.channel.c_str(),
                                          formatted.data(), formatted.size());
  UVMS_FUZZ_CHECK(n > 0);
  formatted.resize(n);
  CandumpRecord again;
  UVMS_FUZZ_CHECK(parseCandumpLine(formatted, again));
  UVMS_FUZZ_CHECK(sameFrame(frame, again.frame));
  UVMS_FUZZ_CHECK(again.channel == record.channel);
  // One microsecond: the format's resolution (a stamp half-way between two
  // is rounded either way).
  UVMS_FUZZ_CHECK(std::abs(again.stamp - record.stamp) <=
                  1e-6 * std::max(1.0, std::abs(record.stamp)));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  uvms::fuzz::forEachLine(std::string_view(reinterpret_cast<const char*>(data), size), '\n',
                          [](std::string_view line) { checkLine(std::string(line)); });
  return 0;
}
