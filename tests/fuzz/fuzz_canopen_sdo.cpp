// Expedited SDO responses (drivers/can/canopen_sdo.hpp), matched against a
// request as Cia402Joints matches them during configuration. The input is
// a request (index, subindex, read or write, size) followed by response
// frames. Invariants: a frame for another object is never taken as done
// or aborted; an upload's value uses only the bytes the response says it
// carries; the request frame itself goes to 0x600 + node with the object's
// index and subindex.

#include <cstddef>
#include <cstdint>
#include <fuzzer/FuzzedDataProvider.h>
#include <vector>

#include "drivers/can/canopen_sdo.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace {

using namespace uvms::drivers;
using namespace uvms::drivers::canopen;

void checkRequestFrame(std::uint8_t node, const SdoRequest& request) {
  const CanFrame frame = sdoRequestFrame(node, request);
  UVMS_FUZZ_CHECK(frame.id == 0x600U + node && frame.dlc == 8 && !frame.extended);
  UVMS_FUZZ_CHECK((frame.data[1] | (frame.data[2] << 8)) == request.index);
  UVMS_FUZZ_CHECK(frame.data[3] == request.subindex);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider input(data, size);
  SdoRequest request;
  request.index = input.ConsumeIntegral<std::uint16_t>();
  request.subindex = input.ConsumeIntegral<std::uint8_t>();
  request.upload = input.ConsumeBool();
  request.size = input.PickValueInArray<std::uint8_t>({1, 2, 4});
  request.value = input.ConsumeIntegral<std::uint32_t>();
  const auto node = input.ConsumeIntegralInRange<std::uint8_t>(1, 127);
  checkRequestFrame(node, request);
  while (input.remaining_bytes() > 0) {
    CanFrame frame;
    frame.id = 0x580U + node;
    frame.extended = input.ConsumeBool();
    frame.remote = input.ConsumeBool();
    frame.dlc = input.ConsumeIntegralInRange<std::uint8_t>(0, 8);
    const std::vector<std::uint8_t> bytes = input.ConsumeBytes<std::uint8_t>(8);
    std::copy(bytes.begin(), bytes.end(), frame.data.begin());
    std::uint32_t value = 0xA5A5A5A5U;
    const SdoResult result = sdoResponse(frame, request, value);
    const bool ours = frame.dlc == 8 && !frame.extended && !frame.remote &&
                      (frame.data[1] | (frame.data[2] << 8)) == request.index &&
                      frame.data[3] == request.subindex;
    if (!ours) {
      UVMS_FUZZ_CHECK(result == SdoResult::kNotForUs);
      continue;
    }
    const std::uint8_t command = frame.data[0];
    if (result == SdoResult::kAborted) {
      UVMS_FUZZ_CHECK(command == 0x80);
    } else if (result == SdoResult::kDone && !request.upload) {
      UVMS_FUZZ_CHECK(command == 0x60);
    } else if (result == SdoResult::kDone) {
      // Expedited upload: n (bits 2-3) unused bytes when s (bit 0) is set.
      UVMS_FUZZ_CHECK((command & 0xE0) == 0x40 && (command & 0x02) != 0);
      const int unused = (command & 0x01) != 0 ? (command >> 2) & 0x03 : 0;
      UVMS_FUZZ_CHECK(unused == 0 || value >> (8 * (4 - unused)) == 0);
    } else if (result == SdoResult::kUnsupported) {
      UVMS_FUZZ_CHECK(request.upload && (command & 0x02) == 0);
    }
  }
  return 0;
}
