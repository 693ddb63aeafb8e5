// Navigation recordings (drivers/nav/nav_recording.hpp), what `uvms_nav
// replay` reads: the input as a recording file through NavRecordingReader,
// whose documented error is NavRecordingError, and every line through
// parseNavRecord. Invariants: records come with non-decreasing receive
// times, 1..kMaxRecordBytes bytes and increasing line numbers; a parsed
// line, written again by formatNavRecord, parses to the same record (the
// time to the format's microseconds).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "drivers/nav/nav_recording.hpp"
#include "tests/fuzz/fuzz_check.hpp"
#include "tests/fuzz/lines.hpp"
#include "tests/fuzz/scratch_file.hpp"

namespace {

using namespace uvms::drivers;

void checkLine(std::string_view line) {
  NavRecord record;
  if (parseNavRecord(line, record) != nullptr) {
    return;
  }
  UVMS_FUZZ_CHECK(!record.bytes.empty() && record.bytes.size() <= kMaxRecordBytes);
  UVMS_FUZZ_CHECK(std::isfinite(record.receive_time));
  std::vector<char> text(2 * kMaxRecordBytes + 512);
  const std::size_t n = formatNavRecord(record.receive_time, record.stream, record.bytes.data(),
                                        record.bytes.size(), text.data(), text.size());
  UVMS_FUZZ_CHECK(n > 1 && text[n - 1] == '\n');
  NavRecord again;
  UVMS_FUZZ_CHECK(parseNavRecord(std::string_view(text.data(), n - 1), again) == nullptr);
  UVMS_FUZZ_CHECK(again.stream == record.stream && again.bytes == record.bytes);
  UVMS_FUZZ_CHECK(std::abs(again.receive_time - record.receive_time) <=
                  5e-7 + 1e-15 * std::abs(record.receive_time));
}

void readFile(const std::string& path) {
  try {
    NavRecordingReader reader(path);
    NavRecord record;
    double last_time = -std::numeric_limits<double>::infinity();
    std::size_t last_line = 0;
    while (reader.next(record)) {
      UVMS_FUZZ_CHECK(record.receive_time >= last_time && record.line > last_line);
      UVMS_FUZZ_CHECK(!record.bytes.empty() && record.bytes.size() <= kMaxRecordBytes);
      last_time = record.receive_time;
      last_line = record.line;
    }
  } catch (const NavRecordingError&) {
    // The documented rejection of a malformed recording.
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const uvms::fuzz::ScratchFile file("dive.navrec");
  readFile(file.write(data, size));
  uvms::fuzz::forEachLine(std::string_view(reinterpret_cast<const char*>(data), size), '\n',
                          checkLine);
  return 0;
}
