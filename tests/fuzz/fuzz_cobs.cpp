// COBS (drivers/serial/cobs.hpp), the framing under every BPL packet. Any
// block the decoder accepts re-encodes to a block that decodes to the same
// bytes (the decoder also accepts a non-canonical final 0xFF block, so the
// encoding itself may differ), and any bytes encode to a zero-free block of
// at most cobsMaxEncodedSize that decodes back to them.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "drivers/serial/cobs.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace {

using uvms::drivers::cobsDecode;
using uvms::drivers::cobsEncode;
using uvms::drivers::cobsMaxEncodedSize;

// Encodes `size` bytes and checks the encoding decodes back to them.
void checkEncoding(const std::uint8_t* bytes, std::size_t size) {
  std::vector<std::uint8_t> encoded(cobsMaxEncodedSize(size));
  const std::size_t n = cobsEncode(bytes, size, encoded.data(), encoded.size());
  UVMS_FUZZ_CHECK(n > 0 && n <= encoded.size());
  UVMS_FUZZ_CHECK(std::memchr(encoded.data(), 0, n) == nullptr);
  std::vector<std::uint8_t> decoded(size + 1);
  std::size_t decoded_size = 0;
  UVMS_FUZZ_CHECK(cobsDecode(encoded.data(), n, decoded.data(), decoded.size(), decoded_size));
  UVMS_FUZZ_CHECK(decoded_size == size);
  UVMS_FUZZ_CHECK(size == 0 || std::memcmp(decoded.data(), bytes, size) == 0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Decoding never grows the data, so `size` bytes of room always suffice.
  std::vector<std::uint8_t> decoded(size);
  std::size_t decoded_size = 0;
  if (cobsDecode(data, size, decoded.data(), decoded.size(), decoded_size)) {
    UVMS_FUZZ_CHECK(decoded_size <= size);
    checkEncoding(decoded.data(), decoded_size);
    // One byte less room than the decoded size must be refused, not overrun.
    if (decoded_size > 0) {
      std::size_t short_size = 0;
      UVMS_FUZZ_CHECK(!cobsDecode(data, size, decoded.data(), decoded_size - 1, short_size));
    }
  }
  checkEncoding(data, size);
  return 0;
}
