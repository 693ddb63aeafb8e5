#pragma once

// The NMEA 0183 sentences navigation sensors emit, decoded from a checked
// NmeaSentence (nmea_framer.hpp) and encoded back (for the simulator's
// recordings and the interop tests). Field layouts follow NMEA 0183 as
// implemented by pynmea2 (types/talker.py; Ashtech and RDI proprietary
// sentences in types/proprietary/ash.py and rdi.py):
//   $--HDT,heading,T                       true heading [deg]
//   $--GGA,utc,lat,N,lon,E,quality,sats,hdop,alt,M,sep,M,age,station
//   $--RMC,utc,A|V,lat,N,lon,E,sog[kn],cog[deg],ddmmyy,var,E,mode
//   $--DPT,depth,offset[,range]            [m]
//   $--XDR,P,value,B|P,id                  pressure transducer [bar|Pa]
//   $PASHR,utc,heading,T,roll,pitch,heave,roll_sd,pitch_sd,heading_sd,aid,imu
//   $PRDID,pitch,roll,heading               RDI attitude [deg]
//   $PSXN,23,roll,pitch,heading,heave       Kongsberg Seapath attitude [deg, m]
//   $PSXN,24,roll_rate,pitch_rate,yaw_rate,vertical_velocity  [deg/s, m/s down]
//   $VNYMR,yaw,pitch,roll,mag_x,mag_y,mag_z,accel_x,accel_y,accel_z,gyro_x,gyro_y,gyro_z
//                                          VectorNav [deg, gauss, m/s^2, rad/s]
// Angles are degrees on the wire; roll positive starboard down, pitch
// positive bow up, heading clockwise from north (the body frame's x
// forward, y starboard, z down).
//
// $VNYMR is VectorNav's ASCII asynchronous output of register 27 ("Yaw,
// Pitch, Roll, Magnetic, Acceleration, and Angular Rates"; VN-100 User
// Manual UM001, rev. 2.22, section 7.2.3); a read of that register answers
// `$VNRRG,27,` and the same twelve fields, decoded alike. NMEA framing and
// checksum (the manual's example responses check with the XOR checksum).
// Yaw, pitch, roll are the 3-2-1 Euler angles of the sensor frame in NED
// (section 7.2.1), the composition of attitudeFromNmea. The acceleration is
// the specific force, our ImuSample convention: the manual's example, nearly
// level (pitch 0.023, roll -1.953 deg), reads (+0.005, +0.344, -9.758) m/s^2.

#include <array>
#include <cstddef>
#include <string_view>

#include "drivers/nav/nmea_framer.hpp"

namespace uvms::drivers {

/// The sentence kinds we decode (by the address's last three letters, or
/// the proprietary address).
enum class NmeaKind {
  kUnknown,
  kHdt,
  kGga,
  kRmc,
  kDpt,
  kXdr,
  kPashr,
  kPrdid,
  kPsxn23,
  kPsxn24,
  kVnymr
};
NmeaKind nmeaKind(const NmeaSentence& sentence) noexcept;

/// Outcome of decoding one sentence.
enum class NmeaDecode { kOk, kMalformed, kNoFix };

struct NmeaHeading {
  double heading_deg = 0.0;
};
struct NmeaGga {
  double utc_seconds = 0.0;  ///< seconds since midnight UTC
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  int quality = 0;  ///< 0 no fix, 1 GPS, 2 DGPS, 4 RTK fixed, 5 RTK float...
  int satellites = 0;
  double hdop = 0.0;
  double altitude = 0.0;  ///< [m] above mean sea level
};
struct NmeaRmc {
  double utc_seconds = 0.0;
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double speed_knots = 0.0;
  double course_deg = 0.0;
};
struct NmeaDepth {
  double depth = 0.0;   ///< [m] field 1
  double offset = 0.0;  ///< [m] field 2 (0 when empty)
};
struct NmeaPressure {
  double pascal = 0.0;
};
struct NmeaAttitude {
  double roll_deg = 0.0;
  double pitch_deg = 0.0;
  double heading_deg = 0.0;
  double heave = 0.0;  ///< [m] PASHR only
  /// One-sigma accuracies [deg] ($PASHR fields 7-9; 0 when absent).
  double roll_sd = 0.0;
  double pitch_sd = 0.0;
  double heading_sd = 0.0;
};

/// Body rates and vertical velocity of an INS ($PSXN,24).
struct NmeaRates {
  double roll_rate_deg_s = 0.0;
  double pitch_rate_deg_s = 0.0;
  double yaw_rate_deg_s = 0.0;
  double vertical_velocity = 0.0;  ///< [m/s] positive down
};

/// VectorNav's attitude and compensated inertial measurements ($VNYMR),
/// all in the sensor frame.
struct NmeaVnymr {
  double yaw_deg = 0.0;
  double pitch_deg = 0.0;
  double roll_deg = 0.0;
  std::array<double, 3> magnetic{};      ///< [gauss]
  std::array<double, 3> acceleration{};  ///< [m/s^2] specific force (z reads -g at rest)
  std::array<double, 3> angular_rate{};  ///< [rad/s]
};

/// A finite decimal number filling the whole field (a leading '+' allowed).
[[nodiscard]] bool nmeaNumber(std::string_view field, double& out) noexcept;

/// Decoders: kMalformed when a field is missing or not a number where one
/// is required; kNoFix for GGA quality 0 (its other fields unread: a
/// receiver without a fix leaves them empty) and RMC status V.
[[nodiscard]] NmeaDecode decodeHdt(const NmeaSentence& s, NmeaHeading& out) noexcept;
[[nodiscard]] NmeaDecode decodeGga(const NmeaSentence& s, NmeaGga& out) noexcept;
[[nodiscard]] NmeaDecode decodeRmc(const NmeaSentence& s, NmeaRmc& out) noexcept;
[[nodiscard]] NmeaDecode decodeDpt(const NmeaSentence& s, NmeaDepth& out) noexcept;
[[nodiscard]] NmeaDecode decodeXdrPressure(const NmeaSentence& s, NmeaPressure& out) noexcept;
[[nodiscard]] NmeaDecode decodePashr(const NmeaSentence& s, NmeaAttitude& out) noexcept;
[[nodiscard]] NmeaDecode decodePrdid(const NmeaSentence& s, NmeaAttitude& out) noexcept;
[[nodiscard]] NmeaDecode decodePsxn23(const NmeaSentence& s, NmeaAttitude& out) noexcept;
[[nodiscard]] NmeaDecode decodePsxn24(const NmeaSentence& s, NmeaRates& out) noexcept;
/// $VNYMR (exactly twelve fields) or $VNRRG,27; |yaw| <= 360, |pitch| <= 90,
/// |roll| <= 180.
[[nodiscard]] NmeaDecode decodeVnymr(const NmeaSentence& s, NmeaVnymr& out) noexcept;
/// Any of the attitude sentences ($PASHR, $PRDID, $PSXN,23); kMalformed
/// for other kinds.
[[nodiscard]] NmeaDecode decodeAttitude(const NmeaSentence& s, NmeaAttitude& out) noexcept;

/// Encoders: write a whole sentence with checksum and "\r\n" into `buffer`
/// and return its length (0 if it does not fit). `talker` is two letters.
/// A GGA of quality 0 (no fix) is written as a receiver without a fix sends
/// it: time, quality and satellites, the position, HDOP and altitude fields
/// empty (NMEA 0183 allows null fields there).
std::size_t encodeHdt(char* buffer, std::size_t capacity, std::string_view talker,
                      const NmeaHeading& m) noexcept;
std::size_t encodeGga(char* buffer, std::size_t capacity, std::string_view talker,
                      const NmeaGga& m) noexcept;
std::size_t encodeRmc(char* buffer, std::size_t capacity, std::string_view talker,
                      const NmeaRmc& m) noexcept;
std::size_t encodeDpt(char* buffer, std::size_t capacity, std::string_view talker,
                      const NmeaDepth& m) noexcept;
std::size_t encodeXdrPressure(char* buffer, std::size_t capacity, std::string_view talker,
                              const NmeaPressure& m) noexcept;
std::size_t encodePashr(char* buffer, std::size_t capacity, double utc_seconds,
                        const NmeaAttitude& m) noexcept;
std::size_t encodePrdid(char* buffer, std::size_t capacity, const NmeaAttitude& m) noexcept;
/// In the field widths a VN-100 writes (%+08.3f angles with yaw in
/// [-180, 180], %+08.4f magnetic, %+07.3f acceleration, %+010.6f rates).
std::size_t encodeVnymr(char* buffer, std::size_t capacity, const NmeaVnymr& m) noexcept;

}  // namespace uvms::drivers
