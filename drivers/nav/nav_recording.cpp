#include "drivers/nav/nav_recording.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

#include "drivers/can/hex_text.hpp"

namespace uvms::drivers {

namespace {

constexpr const char* kComment =
    "# uvms navigation recording: <receive_time_s> <stream> <hex of the bytes as received>\n";
// "%.6f" of a receive time, a stream name, two spaces, the hex, the newline.
constexpr std::size_t kMaxLine = 32 + 8 + 2 + 2 * kMaxRecordBytes + 1;

// The next space- or tab-separated word of `line` from `at`.
std::string_view word(std::string_view line, std::size_t& at) noexcept {
  while (at < line.size() && (line[at] == ' ' || line[at] == '\t'))
    ++at;
  const std::size_t begin = at;
  while (at < line.size() && line[at] != ' ' && line[at] != '\t')
    ++at;
  return line.substr(begin, at - begin);
}

std::string errnoText() {
  return std::strerror(errno);
}

}  // namespace

std::size_t formatNavRecord(double receive_time, NavStream stream, const std::uint8_t* data,
                            std::size_t size, char* out, std::size_t capacity) noexcept {
  if (!std::isfinite(receive_time) || size == 0 || size > kMaxRecordBytes)
    return 0;
  const int n = std::snprintf(out, capacity, "%.6f %s ", receive_time, navStreamName(stream));
  if (n < 0 || static_cast<std::size_t>(n) + 2 * size + 1 >= capacity)
    return 0;
  char* end = writeHexBytes(data, size, out + n);
  *end++ = '\n';
  *end = '\0';
  return static_cast<std::size_t>(end - out);
}

const char* parseNavRecord(std::string_view line, NavRecord& record) {
  std::size_t at = 0;
  const std::string_view time = word(line, at);
  const std::string_view stream = word(line, at);
  const std::string_view hex = word(line, at);
  if (hex.empty() || !word(line, at).empty())
    return "expected <receive_time_s> <stream> <hex bytes>";
  const auto [end, ec] =
      std::from_chars(time.data(), time.data() + time.size(), record.receive_time);
  if (ec != std::errc() || end != time.data() + time.size() || !std::isfinite(record.receive_time))
    return "the receive time is not a number";
  if (!parseNavStream(stream, record.stream))
    return "unknown stream (expected imu, dvl, ahrs, gps or depth)";
  if (hex.size() % 2 != 0)
    return "an odd number of hex digits";
  if (hex.size() > 2 * kMaxRecordBytes)
    return "more bytes than a record carries (4096)";
  record.bytes.resize(hex.size() / 2);
  if (!parseHexBytes(hex.data(), record.bytes.size(), record.bytes.data()))
    return "the bytes are not hex";
  return nullptr;
}

NavRecordingWriter::NavRecordingWriter(const std::string& path)
    : path_(path),
      buffer_(1 << 16),
      line_(kMaxLine),
      last_time_(-std::numeric_limits<double>::infinity()) {
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr)
    throw NavRecordingError("navigation recording: cannot create " + path + ": " + errnoText());
  std::setvbuf(file_, buffer_.data(), _IOFBF, buffer_.size());
  if (std::fputs(kComment, file_) < 0) {
    std::fclose(file_);
    throw NavRecordingError("navigation recording: cannot write " + path + ": " + errnoText());
  }
}

NavRecordingWriter::~NavRecordingWriter() {
  std::fclose(file_);
}

bool NavRecordingWriter::write(double receive_time, NavStream stream, const std::uint8_t* data,
                               std::size_t size) noexcept {
  const std::size_t n =
      receive_time >= last_time_
          ? formatNavRecord(receive_time, stream, data, size, line_.data(), line_.size())
          : 0;
  if (n == 0 || std::fwrite(line_.data(), 1, n, file_) != n) {
    ++failures_;
    return false;
  }
  last_time_ = receive_time;
  return true;
}

bool NavRecordingWriter::flush() noexcept {
  return std::fflush(file_) == 0;
}

NavRecordingReader::NavRecordingReader(const std::string& path)
    : path_(path), in_(path), last_time_(-std::numeric_limits<double>::infinity()) {
  if (!in_)
    throw NavRecordingError("navigation recording: cannot open " + path + ": " + errnoText());
}

bool NavRecordingReader::next(NavRecord& record) {
  while (std::getline(in_, text_)) {
    ++line_;
    std::string_view line(text_);
    if (!line.empty() && line.back() == '\r')
      line.remove_suffix(1);
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos || line[first] == '#')
      continue;
    const char* error = parseNavRecord(line, record);
    if (error == nullptr && record.receive_time < last_time_)
      error = "the receive time goes back";
    if (error != nullptr)
      throw NavRecordingError(path_ + ":" + std::to_string(line_) + ": " + error);
    record.line = line_;
    last_time_ = record.receive_time;
    return true;
  }
  if (in_.bad())
    throw NavRecordingError(path_ + ": read error after line " + std::to_string(line_));
  return false;
}

}  // namespace uvms::drivers
