#pragma once

// Teledyne RDI PD6 ASCII output, the simple alternative to PD0: one line
// per record, ':' + two letters + comma-separated fields + CR LF, no
// checksum. The bottom-track records (Teledyne "WorkHorse Commands and
// Output Data Format", PD6 output data format; docs/navigation.md):
//   :BI,+XXXXX,+YYYYY,+ZZZZZ,+EEEEE,S   instrument X, Y, Z, error [mm/s]
//   :BS,+TTTTT,+LLLLL,+NNNNN,S          ship transverse, longitudinal, normal [mm/s]
//   :BE,+EEEEE,+NNNNN,+UUUUU,S          earth east, north, up [mm/s]
//   :BD,+EEEEEEEE.EE,+NNNNNNNN.NN,+UUUUUUUU.UU,DDDD.DD,TTT.TT
//                                       distance made good [m], range to bottom [m],
//                                       time since the last good velocity [s]
// S is A (good) or V (bad); -32768 marks a velocity that could not be
// computed. Other records (:SA, :TS, :WI, ...) are recognized and skipped.

#include <array>
#include <cstddef>
#include <cstdint>

namespace uvms::drivers {

enum class Pd6Kind { kBi, kBs, kBe, kBd, kOther };

/// One decoded line.
struct Pd6Record {
  Pd6Kind kind = Pd6Kind::kOther;
  std::array<double, 4> velocity{};  ///< [m/s] BI: X Y Z error; BS/BE: 3 axes
  bool good = false;                 ///< status A and no -32768 marker
  std::array<double, 3> distance{};  ///< [m] BD east, north, up
  double range = 0.0;                ///< [m] BD range to bottom
  double time_since_good = 0.0;      ///< [s] BD
};

/// Why a line was rejected, indexing Pd6Parser's counters.
enum class Pd6Reject : int { kMalformed = 0, kTooLong, kGarbage, kCount };
inline constexpr int kPd6RejectCount = static_cast<int>(Pd6Reject::kCount);

/// Streaming line parser; allocation-free.
class Pd6Parser {
 public:
  static constexpr std::size_t kMaxLine = 96;

  /// Consumes bytes up to the end of the next decoded line; returns the
  /// bytes consumed and sets `complete` when `record` holds one.
  std::size_t push(const std::uint8_t* data, std::size_t size, Pd6Record& record,
                   bool& complete) noexcept;

  const std::array<std::uint64_t, kPd6RejectCount>& rejects() const noexcept { return rejects_; }

 private:
  bool decode(Pd6Record& record) noexcept;

  std::array<char, kMaxLine> line_{};
  std::size_t length_ = 0;
  bool in_line_ = false;
  bool in_garbage_ = false;
  std::array<std::uint64_t, kPd6RejectCount> rejects_{};
};

}  // namespace uvms::drivers
