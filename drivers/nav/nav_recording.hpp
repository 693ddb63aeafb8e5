#pragma once

// Navigation recordings: the navigation sensors' bytes as they arrived, in
// the sensors' own formats, with their receive times, so that a dive (or a
// simulation) can be replayed through the very drivers and filter the
// vehicle runs (apps/uvms_nav). One text file, one record a line, in the
// spirit of candump's log (candump_log.hpp):
//   <receive_time_s> <stream> <hex of the bytes as received>
//   1436509052.249713 imu 24564E594D522C2D3039352E3837382C...0D0A
// The receive time [s] is the host clock's (any epoch, six decimals), never
// decreasing; the stream is one of NavStream's names; the bytes are upper-
// or lower-case hex, two digits a byte, at most kMaxRecordBytes. Blank
// lines and lines starting with '#' are comments.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "drivers/nav/nav_stream.hpp"

namespace uvms::drivers {

/// The most bytes one record carries (a PD0 framer's buffer).
inline constexpr std::size_t kMaxRecordBytes = 4096;

/// A recording that cannot be opened, read or written; the message names
/// the file (and line).
class NavRecordingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One record: bytes of one stream as they arrived at `receive_time`.
struct NavRecord {
  double receive_time = 0.0;  ///< [s] host clock
  NavStream stream = NavStream::kImu;
  std::vector<std::uint8_t> bytes;
  std::size_t line = 0;  ///< 1-based line in the file
};

/// Formats one record (with its newline) into `out`; returns the length, or
/// 0 if it does not fit, the time is not finite or there are no bytes or
/// more than kMaxRecordBytes. Allocation-free.
std::size_t formatNavRecord(double receive_time, NavStream stream, const std::uint8_t* data,
                            std::size_t size, char* out, std::size_t capacity) noexcept;

/// Parses one line (no newline) into time, stream and bytes; returns
/// nullptr, or why the line is not a record.
const char* parseNavRecord(std::string_view line, NavRecord& record);

/// Writes a recording; every record is checked to be readable back.
class NavRecordingWriter {
 public:
  /// Creates (truncates) `path` and writes the format's comment line;
  /// throws NavRecordingError naming the path.
  explicit NavRecordingWriter(const std::string& path);
  ~NavRecordingWriter();
  NavRecordingWriter(const NavRecordingWriter&) = delete;
  NavRecordingWriter& operator=(const NavRecordingWriter&) = delete;

  /// Appends one record; false (and counted) when it cannot be (empty or
  /// too long, a time earlier than the previous record's, a write error).
  /// Buffered, allocation-free.
  bool write(double receive_time, NavStream stream, const std::uint8_t* data,
             std::size_t size) noexcept;
  /// Hands the buffered records to the system; false on a write error.
  [[nodiscard]] bool flush() noexcept;
  /// Records refused or not written, since construction.
  std::uint64_t failures() const noexcept { return failures_; }
  const std::string& path() const noexcept { return path_; }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  std::vector<char> buffer_;  // the FILE's, so that writing allocates nothing
  std::vector<char> line_;
  double last_time_;
  std::uint64_t failures_ = 0;
};

/// Reads a recording record by record.
class NavRecordingReader {
 public:
  /// Opens `path`; throws NavRecordingError naming it.
  explicit NavRecordingReader(const std::string& path);

  /// The next record; false at the end of the file. A malformed line (or a
  /// receive time going back) throws NavRecordingError "path:line: why".
  bool next(NavRecord& record);

 private:
  std::string path_;
  std::ifstream in_;
  std::string text_;
  std::size_t line_ = 0;
  double last_time_;
};

}  // namespace uvms::drivers
