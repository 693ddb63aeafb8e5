#pragma once

// Writes inputs for the targets that read their input through
// FuzzedDataProvider (byte runs from the front, integers and booleans from
// the back): each call records what the target will consume next, and
// bytes() assembles the input. The seed generator uses it to turn valid
// traffic into inputs the targets read as that traffic.

#include <climits>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace uvms::fuzz {

class FuzzInputBuilder {
 public:
  /// A run of bytes the target takes with ConsumeBytes.
  void run(const std::vector<std::uint8_t>& bytes) {
    front_.insert(front_.end(), bytes.begin(), bytes.end());
  }
  /// A value the target takes with ConsumeIntegralInRange<T>(min, max) (or
  /// ConsumeIntegral<T>: the type's own range): FuzzedDataProvider reads as
  /// many bytes from the back as the range needs, most significant first.
  template <typename T>
  void integer(T value, T min, T max) {
    const auto range = static_cast<unsigned long long>(max) - static_cast<unsigned long long>(min);
    const auto offset =
        static_cast<unsigned long long>(value) - static_cast<unsigned long long>(min);
    std::vector<std::uint8_t> bytes;
    for (std::size_t shift = 0; shift < sizeof(T) * CHAR_BIT && (range >> shift) > 0; shift += 8) {
      bytes.push_back(0);
    }
    for (std::size_t i = 0; i < bytes.size(); ++i) {
      bytes[bytes.size() - 1 - i] = static_cast<std::uint8_t>(offset >> (8 * i));
    }
    back_.insert(back_.end(), bytes.begin(), bytes.end());
  }
  /// ConsumeBool: the low bit of one byte.
  void boolean(bool value) { back_.push_back(value ? 1 : 0); }
  /// The input: the runs in order, then the back bytes in reverse.
  std::vector<std::uint8_t> bytes() const {
    std::vector<std::uint8_t> out = front_;
    out.insert(out.end(), back_.rbegin(), back_.rend());
    return out;
  }

 private:
  std::vector<std::uint8_t> front_;
  std::vector<std::uint8_t> back_;
};

}  // namespace uvms::fuzz
