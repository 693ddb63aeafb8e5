// NMEA 0183 (drivers/nav/nmea_framer.hpp, nmea_messages.hpp): the framer on
// a byte stream cut into arbitrary reads, and every checked sentence
// decoded as its kind, as the AHRS, GPS, depth, INS and IMU drivers decode
// them. Invariants: a delivered sentence, written back as
// `$address,fields*hh`, frames again to the same address and fields; the
// framer counts what it delivers; a decoded message holds finite numbers;
// heading, depth and RDI attitude messages encode (nmea_messages.hpp) to
// sentences that decode to the same values within the encoding's decimals.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fuzzer/FuzzedDataProvider.h>
#include <string>

#include "drivers/nav/nmea_framer.hpp"
#include "drivers/nav/nmea_messages.hpp"
#include "tests/fuzz/fuzz_check.hpp"
#include "tests/fuzz/nmea_chunks.hpp"

namespace {

using namespace uvms::drivers;

// The sentence in `text` (one sentence and its line end), framed again.
bool reframe(const char* text, std::size_t length, NmeaFramer& framer, NmeaSentence& sentence) {
  bool complete = false;
  framer.push(reinterpret_cast<const std::uint8_t*>(text), length, sentence, complete);
  return complete;
}

void checkRebuilt(const NmeaSentence& sentence) {
  std::string body(sentence.address);
  for (std::size_t i = 0; i < sentence.field_count; ++i) {
    body += ',';
    body += sentence.fields[i];
  }
  char tail[8];
  std::snprintf(tail, sizeof(tail), "*%02X\r\n", nmeaChecksum(body));
  const std::string text = "$" + body + tail;
  NmeaFramer framer;
  NmeaSentence again;
  UVMS_FUZZ_CHECK(reframe(text.data(), text.size(), framer, again));
  UVMS_FUZZ_CHECK(again.address == sentence.address);
  UVMS_FUZZ_CHECK(again.field_count == sentence.field_count);
  for (std::size_t i = 0; i < sentence.field_count; ++i) {
    UVMS_FUZZ_CHECK(again.fields[i] == sentence.fields[i]);
  }
}

bool near(double a, double b, double tolerance) {
  return std::abs(a - b) <= tolerance * (1.0 + 1e-12 * std::abs(a)) + 1e-9 * std::abs(a);
}

void checkHeading(const NmeaSentence& sentence) {
  NmeaHeading heading;
  if (decodeHdt(sentence, heading) != NmeaDecode::kOk) {
    return;
  }
  UVMS_FUZZ_CHECK(std::isfinite(heading.heading_deg));
  char text[NmeaFramer::kMaxLine];
  const std::size_t n = encodeHdt(text, sizeof(text), "HE", heading);
  UVMS_FUZZ_CHECK(n > 0);
  NmeaFramer framer;
  NmeaSentence again;
  NmeaHeading decoded;
  UVMS_FUZZ_CHECK(reframe(text, n, framer, again) && decodeHdt(again, decoded) == NmeaDecode::kOk);
  UVMS_FUZZ_CHECK(near(decoded.heading_deg, heading.heading_deg, 0.005));
}

void checkDepth(const NmeaSentence& sentence) {
  NmeaDepth depth;
  if (decodeDpt(sentence, depth) != NmeaDecode::kOk) {
    return;
  }
  UVMS_FUZZ_CHECK(std::isfinite(depth.depth) && std::isfinite(depth.offset));
  char text[NmeaFramer::kMaxLine];
  const std::size_t n = encodeDpt(text, sizeof(text), "SD", depth);
  if (n == 0) {
    return;  // too many digits for one sentence: the encoder refuses, as documented
  }
  NmeaFramer framer;
  NmeaSentence again;
  NmeaDepth decoded;
  UVMS_FUZZ_CHECK(reframe(text, n, framer, again) && decodeDpt(again, decoded) == NmeaDecode::kOk);
  UVMS_FUZZ_CHECK(near(decoded.depth, depth.depth, 0.0005) &&
                  near(decoded.offset, depth.offset, 0.0005));
}

void checkRdiAttitude(const NmeaSentence& sentence) {
  NmeaAttitude attitude;
  if (decodePrdid(sentence, attitude) != NmeaDecode::kOk) {
    return;
  }
  char text[NmeaFramer::kMaxLine];
  const std::size_t n = encodePrdid(text, sizeof(text), attitude);
  if (n == 0) {
    return;
  }
  NmeaFramer framer;
  NmeaSentence again;
  NmeaAttitude decoded;
  UVMS_FUZZ_CHECK(reframe(text, n, framer, again) &&
                  decodePrdid(again, decoded) == NmeaDecode::kOk);
  UVMS_FUZZ_CHECK(near(decoded.roll_deg, attitude.roll_deg, 0.005) &&
                  near(decoded.pitch_deg, attitude.pitch_deg, 0.005) &&
                  near(decoded.heading_deg, attitude.heading_deg, 0.005));
}

bool finite(const NmeaAttitude& a) {
  return std::isfinite(a.roll_deg) && std::isfinite(a.pitch_deg) && std::isfinite(a.heading_deg) &&
         std::isfinite(a.heave) && std::isfinite(a.roll_sd) && std::isfinite(a.pitch_sd) &&
         std::isfinite(a.heading_sd);
}

void decodeAll(const NmeaSentence& sentence) {
  NmeaGga gga;
  if (decodeGga(sentence, gga) == NmeaDecode::kOk) {
    UVMS_FUZZ_CHECK(std::isfinite(gga.latitude_deg) && std::isfinite(gga.longitude_deg) &&
                    std::isfinite(gga.altitude) && std::abs(gga.latitude_deg) <= 90.0 &&
                    std::abs(gga.longitude_deg) <= 180.0);
  }
  NmeaRmc rmc;
  if (decodeRmc(sentence, rmc) == NmeaDecode::kOk) {
    UVMS_FUZZ_CHECK(std::isfinite(rmc.speed_knots) && std::isfinite(rmc.course_deg) &&
                    std::abs(rmc.latitude_deg) <= 90.0 && std::abs(rmc.longitude_deg) <= 180.0);
  }
  NmeaPressure pressure;
  if (decodeXdrPressure(sentence, pressure) == NmeaDecode::kOk) {
    UVMS_FUZZ_CHECK(std::isfinite(pressure.pascal));
  }
  NmeaAttitude attitude;
  for (const auto decode : {decodePashr, decodePsxn23, decodeAttitude}) {
    if (decode(sentence, attitude) == NmeaDecode::kOk) {
      UVMS_FUZZ_CHECK(finite(attitude));
    }
  }
  NmeaRates rates;
  if (decodePsxn24(sentence, rates) == NmeaDecode::kOk) {
    UVMS_FUZZ_CHECK(std::isfinite(rates.roll_rate_deg_s) && std::isfinite(rates.yaw_rate_deg_s));
  }
  NmeaVnymr vnymr;
  if (decodeVnymr(sentence, vnymr) == NmeaDecode::kOk) {
    UVMS_FUZZ_CHECK(std::isfinite(vnymr.yaw_deg) && uvms::fuzz::allFinite(vnymr.acceleration) &&
                    uvms::fuzz::allFinite(vnymr.angular_rate) &&
                    uvms::fuzz::allFinite(vnymr.magnetic));
  }
  checkHeading(sentence);
  checkDepth(sentence);
  checkRdiAttitude(sentence);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider input(data, size);
  NmeaFramer framer;
  std::uint64_t delivered = 0;
  uvms::fuzz::feedNmeaChunks(input, framer, [&](const NmeaSentence& sentence) {
    ++delivered;
    UVMS_FUZZ_CHECK(nmeaKind(sentence) <= NmeaKind::kVnymr);
    checkRebuilt(sentence);
    decodeAll(sentence);
  });
  UVMS_FUZZ_CHECK(framer.sentences() == delivered);
  return 0;
}
