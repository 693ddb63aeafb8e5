#pragma once

// Teledyne RD Instruments PD0 binary ensembles (WorkHorse, Explorer,
// Pathfinder DVLs): the header, fixed leader, variable leader and bottom
// track data types are decoded; any other data type (velocity profile,
// correlation, ...) is skipped by its offset. Layout (byte offsets from
// each data type's ID, little-endian), as read by dolfyn's RDI reader
// (dolfyn/io/rdi.py: read_hdrseg, read_cfgseg, read_var, read_bottom) and
// the Rock dvl_teledyne driver (src/PD0Raw.hpp), both after Teledyne's
// "WorkHorse Commands and Output Data Format"; see docs/navigation.md.
//
//   header    0x7F 0x7F, u16 bytes in ensemble (checksum excluded), spare,
//             u8 data type count n, n x u16 offsets from the ensemble start
//   fixed     ID 0x0000; 2 fw version, 3 fw revision, 4-5 system config
//             (byte 5 bits 0-1: beam angle 15/20/30/other), 8 beams,
//             9 cells, 25 coordinate transform (bits 4-3: beam, instrument,
//             ship, earth), 58 beam angle [deg] (firmware >= 16.27)
//   variable  ID 0x0080; 2-3 ensemble number, 4-10 RTC yy mm dd hh mm ss
//             hundredths, 11 ensemble number MSB, 14-15 sound speed [m/s],
//             16-17 depth [dm], 18-19 heading, 20-21 pitch, 22-23 roll
//             [0.01 deg, pitch/roll signed], 26-27 temperature [0.01 C],
//             48-51 pressure [daPa] (firmware >= 8.13)
//   bottom    ID 0x0600; 16-23 range per beam [cm], 24-31 velocity per
//             beam or axis [mm/s, -32768 = bad], 32-35 correlation,
//             36-39 evaluation amplitude, 40-43 percent good, 77-80 range
//             MSB per beam [x 65536 cm]
//   checksum  u16 sum of all bytes before it, modulo 65536

#include <array>
#include <cstddef>
#include <cstdint>

namespace uvms::drivers {

/// The frame bottom-track velocities are reported in (EX command).
enum class Pd0Coordinates : std::uint8_t { kBeam = 0, kInstrument = 1, kShip = 2, kEarth = 3 };

struct Pd0FixedLeader {
  std::uint8_t firmware_version = 0;
  std::uint8_t firmware_revision = 0;
  std::uint16_t system_configuration = 0;
  std::uint8_t beams = 0;
  std::uint8_t cells = 0;
  std::uint8_t coordinate_transform = 0;  ///< raw EX bits
  double beam_angle_deg = 0.0;            ///< byte 58 if present, else the config bits (0: other)
  Pd0Coordinates coordinates() const noexcept {
    return static_cast<Pd0Coordinates>((coordinate_transform >> 3) & 3);
  }
};

struct Pd0VariableLeader {
  std::uint32_t ensemble_number = 0;
  std::array<std::uint8_t, 7> rtc{};  ///< yy mm dd hh mm ss hundredths
  double sound_speed = 0.0;           ///< [m/s]
  double depth = 0.0;                 ///< [m] of the transducer
  double heading_deg = 0.0;
  double pitch_deg = 0.0;
  double roll_deg = 0.0;
  double temperature_c = 0.0;
  bool has_pressure = false;
  double pressure_pa = 0.0;  ///< gauge pressure at the transducer [Pa]
};

struct Pd0BottomTrack {
  std::array<double, 4> range{};     ///< [m] per beam, 0 = no bottom found
  std::array<double, 4> velocity{};  ///< [m/s] per beam or X, Y, Z, error
  std::array<bool, 4> valid{};       ///< velocity not the -32768 marker
  std::array<std::uint8_t, 4> correlation{};
  std::array<std::uint8_t, 4> amplitude{};
  std::array<std::uint8_t, 4> percent_good{};
};

/// One decoded ensemble; the has_ flags say which data types it carried.
struct Pd0Ensemble {
  bool has_fixed = false;
  bool has_variable = false;
  bool has_bottom = false;
  Pd0FixedLeader fixed;
  Pd0VariableLeader variable;
  Pd0BottomTrack bottom;
  int skipped_types = 0;  ///< data types present but not decoded
};

/// Why an ensemble was rejected, indexing Pd0Framer's counters.
enum class Pd0Reject : int {
  kBadLength = 0,  ///< length field too small or beyond the buffer
  kBadChecksum,    ///< checksum mismatch (also resynchronizes)
  kBadOffsets,     ///< data type offsets outside the ensemble or not increasing
  kTruncatedType,  ///< a decoded data type shorter than its fields
  kGarbageBytes,   ///< bytes dropped while looking for 0x7F 0x7F
  kCount
};
inline constexpr int kPd0RejectCount = static_cast<int>(Pd0Reject::kCount);

/// Decodes a whole ensemble (header to checksum, `size` bytes); returns
/// false and sets `reason` when it is invalid.
[[nodiscard]] bool decodePd0(const std::uint8_t* data, std::size_t size, Pd0Ensemble& out,
                             Pd0Reject& reason) noexcept;

/// Streaming framer: feed() arbitrary chunks, then take ensembles with
/// next(). Bad lengths and checksums drop one byte and resynchronize on
/// the next 0x7F 0x7F. Allocation-free.
class Pd0Framer {
 public:
  /// Largest ensemble kept (bottom track only is ~200 bytes; a 4-beam,
  /// 128-cell profile with every data type is ~3 kB).
  static constexpr std::size_t kCapacity = 4096;

  /// Copies as much of `data` as fits; returns the bytes taken.
  std::size_t feed(const std::uint8_t* data, std::size_t size) noexcept;
  /// The next complete, checked and decoded ensemble, if any.
  [[nodiscard]] bool next(Pd0Ensemble& out) noexcept;

  const std::array<std::uint64_t, kPd0RejectCount>& rejects() const noexcept { return rejects_; }
  std::uint64_t ensembles() const noexcept { return ensembles_; }

 private:
  void dropTo(std::size_t index) noexcept;
  void resynchronize() noexcept;

  std::array<std::uint8_t, kCapacity> buffer_{};
  std::size_t length_ = 0;
  std::array<std::uint64_t, kPd0RejectCount> rejects_{};
  std::uint64_t ensembles_ = 0;
};

}  // namespace uvms::drivers
