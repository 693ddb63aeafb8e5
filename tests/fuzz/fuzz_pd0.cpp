// Teledyne PD0 ensembles (drivers/nav/pd0.hpp): Pd0Framer on a byte stream
// cut into arbitrary reads, as the DVL driver feeds it, and decodePd0 on
// the whole input as one ensemble. Invariants: the framer counts what it
// delivers; a decoded ensemble's numbers are finite; the bottom track and
// ensemble number, encoded again by encodePd0 (the simulator's encoder),
// decode to the same values (both are integers on the wire).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fuzzer/FuzzedDataProvider.h>
#include <vector>

#include "drivers/nav/pd0.hpp"
#include "drivers/nav/pd0_encoder.hpp"
#include "tests/fuzz/fuzz_check.hpp"
#include "tests/fuzz/reads.hpp"

namespace {

using namespace uvms::drivers;

void checkEnsemble(const Pd0Ensemble& ensemble) {
  const Pd0VariableLeader& v = ensemble.variable;
  UVMS_FUZZ_CHECK(std::isfinite(v.sound_speed) && std::isfinite(v.depth) &&
                  std::isfinite(v.heading_deg) && std::isfinite(v.pitch_deg) &&
                  std::isfinite(v.roll_deg) && std::isfinite(v.pressure_pa));
  UVMS_FUZZ_CHECK(uvms::fuzz::allFinite(ensemble.bottom.range) &&
                  uvms::fuzz::allFinite(ensemble.bottom.velocity));
  std::vector<std::uint8_t> encoded(pd0EncodedSize(ensemble, false));
  const std::size_t n = encodePd0(ensemble, false, encoded.data(), encoded.size());
  UVMS_FUZZ_CHECK(n == encoded.size());
  Pd0Ensemble again;
  Pd0Reject reason = Pd0Reject::kBadLength;
  UVMS_FUZZ_CHECK(decodePd0(encoded.data(), n, again, reason));
  UVMS_FUZZ_CHECK(again.has_fixed == ensemble.has_fixed &&
                  again.has_variable == ensemble.has_variable &&
                  again.has_bottom == ensemble.has_bottom);
  if (ensemble.has_variable) {
    UVMS_FUZZ_CHECK(again.variable.ensemble_number == v.ensemble_number);
  }
  if (ensemble.has_bottom) {
    const Pd0BottomTrack& a = ensemble.bottom;
    const Pd0BottomTrack& b = again.bottom;
    for (std::size_t i = 0; i < 4; ++i) {
      UVMS_FUZZ_CHECK(a.valid[i] == b.valid[i]);
      UVMS_FUZZ_CHECK(!a.valid[i] || std::abs(a.velocity[i] - b.velocity[i]) < 1e-9);
      UVMS_FUZZ_CHECK(std::abs(a.range[i] - b.range[i]) < 1e-9);
      UVMS_FUZZ_CHECK(a.correlation[i] == b.correlation[i] && a.amplitude[i] == b.amplitude[i] &&
                      a.percent_good[i] == b.percent_good[i]);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Pd0Ensemble whole;
  Pd0Reject reason = Pd0Reject::kBadLength;
  if (decodePd0(data, size, whole, reason)) {
    checkEnsemble(whole);
  }

  FuzzedDataProvider input(data, size);
  Pd0Framer framer;
  std::uint64_t delivered = 0;
  uvms::fuzz::forEachRead(input, 1024, [&](const std::vector<std::uint8_t>& bytes) {
    std::size_t offset = 0;
    while (offset < bytes.size()) {
      const std::size_t taken = framer.feed(bytes.data() + offset, bytes.size() - offset);
      offset += taken;
      Pd0Ensemble ensemble;
      bool any = false;
      while (framer.next(ensemble)) {
        any = true;
        ++delivered;
        checkEnsemble(ensemble);
      }
      // A full buffer must yield or drop something, or the driver stalls.
      UVMS_FUZZ_CHECK(taken > 0 || any);
    }
  });
  UVMS_FUZZ_CHECK(framer.ensembles() == delivered);
  return 0;
}
