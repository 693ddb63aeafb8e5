// The CP meter's line (drivers/cp/cp_line_format.hpp): NMEA-framed
// sentences from a byte stream cut into arbitrary reads, each decoded under
// the default format (XDR, volts) and under a configured millivolt format,
// as CpMeterDriver decodes them. Invariants: a reading is finite and within
// the format's range; encodeCpReading writes a sentence that frames and
// decodes to the same reading within the format's decimals.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fuzzer/FuzzedDataProvider.h>
#include <string_view>

#include "drivers/cp/cp_line_format.hpp"
#include "drivers/nav/nmea_framer.hpp"
#include "libuvms/config/config_node.hpp"
#include "tests/fuzz/fuzz_check.hpp"
#include "tests/fuzz/nmea_chunks.hpp"

namespace {

using namespace uvms;
using namespace uvms::drivers;

const CpLineFormat& millivoltFormat() {
  static const CpLineFormat format = loadCpLineFormat(
      ConfigNode::parse("{address: PDCM, fields: [CP, '{potential}', mV], unit: mV, decimals: 1, "
                        "max_abs_potential: 2.5}",
                        "fuzz_cp_line.yaml"));
  return format;
}

void checkReading(const CpLineFormat& format, const NmeaSentence& sentence) {
  double volts = 0.0;
  if (decodeCpReading(format, sentence, volts) != CpDecode::kOk) {
    return;
  }
  UVMS_FUZZ_CHECK(std::isfinite(volts) && std::abs(volts) <= format.max_abs_potential);
  // The encoder's talker is configuration (two letters): a sentence whose
  // talker holds other bytes (NUL, controls) is not re-encoded.
  const std::string_view talker = sentence.address.substr(0, 2);
  for (const char c : talker) {
    if (c < '!' || c > '~') {
      return;
    }
  }
  char text[NmeaFramer::kMaxLine];
  const std::size_t n = encodeCpReading(format, talker, volts, text, sizeof(text));
  UVMS_FUZZ_CHECK(n > 0);
  NmeaFramer framer;
  NmeaSentence again;
  bool complete = false;
  framer.push(reinterpret_cast<const std::uint8_t*>(text), n, again, complete);
  UVMS_FUZZ_CHECK(complete);
  double decoded = 0.0;
  UVMS_FUZZ_CHECK(decodeCpReading(format, again, decoded) == CpDecode::kOk);
  const double resolution = 0.5 * std::pow(10.0, -format.decimals) * format.volts_per_unit;
  UVMS_FUZZ_CHECK(std::abs(decoded - volts) <= resolution * (1.0 + 1e-9));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const CpLineFormat volts_format;
  FuzzedDataProvider input(data, size);
  NmeaFramer framer;
  fuzz::feedNmeaChunks(input, framer, [&](const NmeaSentence& sentence) {
    checkReading(volts_format, sentence);
    checkReading(millivoltFormat(), sentence);
  });
  return 0;
}
