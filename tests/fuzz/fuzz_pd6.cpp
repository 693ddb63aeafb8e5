// Teledyne PD6 ASCII records (drivers/nav/pd6.hpp) on a byte stream cut
// into arbitrary reads, as the DVL driver in PD6 mode feeds them.
// Invariants: records come only at line ends (never more records than CR
// and LF bytes), their numbers are finite, and a velocity marked good is
// within the 16-bit count of mm/s the format carries (±32.767 m/s).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fuzzer/FuzzedDataProvider.h>
#include <vector>

#include "drivers/nav/pd6.hpp"
#include "tests/fuzz/fuzz_check.hpp"
#include "tests/fuzz/reads.hpp"

namespace {

using namespace uvms::drivers;

void checkRecord(const Pd6Record& record) {
  for (const double v : record.velocity) {
    UVMS_FUZZ_CHECK(std::isfinite(v));
    UVMS_FUZZ_CHECK(!record.good || record.kind == Pd6Kind::kBd || std::abs(v) <= 32.767);
  }
  for (const double d : record.distance) {
    UVMS_FUZZ_CHECK(std::isfinite(d));
  }
  UVMS_FUZZ_CHECK(std::isfinite(record.range) && std::isfinite(record.time_since_good));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::size_t line_ends = 0;
  for (std::size_t i = 0; i < size; ++i) {
    line_ends += data[i] == '\r' || data[i] == '\n' ? 1 : 0;
  }
  FuzzedDataProvider input(data, size);
  Pd6Parser parser;
  std::size_t records = 0;
  uvms::fuzz::forEachRead(input, 128, [&](const std::vector<std::uint8_t>& bytes) {
    std::size_t offset = 0;
    while (offset < bytes.size()) {
      Pd6Record record;
      bool complete = false;
      offset += parser.push(bytes.data() + offset, bytes.size() - offset, record, complete);
      if (complete) {
        ++records;
        checkRecord(record);
      }
    }
  });
  UVMS_FUZZ_CHECK(records <= line_ends);
  return 0;
}
