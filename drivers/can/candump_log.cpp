#include "drivers/can/candump_log.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "drivers/can/hex_text.hpp"
#include "drivers/serial/transport_error.hpp"

namespace uvms::drivers {
namespace {

constexpr std::uint32_t kErrorFlag = 0x20000000U;  // CAN_ERR_FLAG of linux/can.h

}  // namespace

std::size_t formatCandumpLine(const CanFrame& frame, double stamp, const char* channel, char* out,
                              std::size_t capacity) noexcept {
  if (frame.dlc > 8 || !std::isfinite(stamp)) {
    return 0;
  }
  int n = 0;
  if (frame.error) {
    n = std::snprintf(out, capacity, "(%.6f) %s %08X#", stamp, channel,
                      (frame.id & 0x1FFFFFFFU) | kErrorFlag);
  } else if (frame.extended) {
    n = std::snprintf(out, capacity, "(%.6f) %s %08X#", stamp, channel, frame.id & 0x1FFFFFFFU);
  } else {
    n = std::snprintf(out, capacity, "(%.6f) %s %03X#", stamp, channel, frame.id & 0x7FFU);
  }
  if (n < 0 || static_cast<std::size_t>(n) >= capacity) {
    return 0;
  }
  auto at = static_cast<std::size_t>(n);
  // A remote frame's requested length follows the R ("123#R3", as can-utils
  // and python-can read it); without it a DLC > 0 would not survive the log.
  const std::size_t need = frame.remote ? 4 : 2U * frame.dlc + 2;
  if (capacity - at < need) {
    return 0;
  }
  if (frame.remote) {
    out[at++] = 'R';
    if (frame.dlc > 0) {
      out[at++] = static_cast<char>('0' + frame.dlc);
    }
  } else {
    at = static_cast<std::size_t>(writeHexBytes(frame.data.data(), frame.dlc, out + at) - out);
  }
  out[at++] = '\n';
  out[at] = '\0';
  return at;
}

bool parseCandumpLine(const std::string& line, CandumpRecord& record) {
  std::size_t end = line.size();
  while (end > 0 && (line[end - 1] == '\n' || line[end - 1] == '\r' || line[end - 1] == ' ')) {
    --end;
  }
  if (end < 4 || line[0] != '(') {
    return false;
  }
  const std::size_t close = line.find(')');
  if (close == std::string::npos || close >= end) {
    return false;
  }
  const std::string stamp_text = line.substr(1, close - 1);
  char* stamp_end = nullptr;
  const double stamp = std::strtod(stamp_text.c_str(), &stamp_end);
  if (stamp_text.empty() || *stamp_end != '\0' || !std::isfinite(stamp)) {
    return false;
  }
  const std::size_t channel_begin = line.find_first_not_of(' ', close + 1);
  if (channel_begin == std::string::npos || channel_begin >= end) {
    return false;
  }
  const std::size_t channel_end = line.find(' ', channel_begin);
  if (channel_end == std::string::npos || channel_end >= end) {
    return false;
  }
  const std::size_t frame_begin = line.find_first_not_of(' ', channel_end);
  if (frame_begin == std::string::npos || frame_begin >= end) {
    return false;
  }
  // python-can appends the direction ("R" received, "T" transmitted) after the frame.
  std::size_t frame_end = line.find(' ', frame_begin);
  if (frame_end != std::string::npos && frame_end < end) {
    const std::size_t flag = line.find_first_not_of(' ', frame_end);
    if (flag + 1 != end || (line[flag] != 'R' && line[flag] != 'T')) {
      return false;
    }
  } else {
    frame_end = end;
  }
  const std::string text = line.substr(frame_begin, frame_end - frame_begin);
  const std::size_t hash = text.find('#');
  if (hash == std::string::npos || (hash != 3 && hash != 8)) {
    return false;
  }
  std::uint32_t id = 0;
  if (!parseHex(text.data(), hash, id)) {
    return false;
  }
  CanFrame frame;
  frame.extended = hash == 8;
  frame.error = frame.extended && (id & kErrorFlag) != 0;
  frame.id = frame.error ? id & ~kErrorFlag : id;
  if (!frame.extended && id > 0x7FF) {
    return false;
  }
  // An error frame's class bits are 29 bits too (CAN_ERR_MASK): the
  // writer keeps only those, so more would not survive the log.
  if (frame.extended && frame.id > 0x1FFFFFFF) {
    return false;
  }
  const std::string data = text.substr(hash + 1);
  if (!data.empty() && (data[0] == 'R' || data[0] == 'r')) {
    frame.remote = true;
    if (data.size() == 2 && data[1] >= '0' && data[1] <= '8') {
      frame.dlc = static_cast<std::uint8_t>(data[1] - '0');
    } else if (data.size() != 1) {
      return false;
    }
  } else {
    // "##" marks CAN FD, which these drivers do not use.
    if (data.size() % 2 != 0 || data.size() > 16) {
      return false;
    }
    frame.dlc = static_cast<std::uint8_t>(data.size() / 2);
    if (!parseHexBytes(data.data(), frame.dlc, frame.data.data())) {
      return false;
    }
  }
  frame.stamp = stamp;
  record.stamp = stamp;
  record.channel = line.substr(channel_begin, channel_end - channel_begin);
  record.frame = frame;
  return true;
}

CandumpWriter::CandumpWriter(const std::string& path, std::string channel)
    : channel_(std::move(channel)) {
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) {
    throw TransportError(systemErrorMessage("candump: cannot create " + path, errno), errno);
  }
}

CandumpWriter::~CandumpWriter() {
  if (file_ != nullptr) {
    std::fclose(file_);
  }
}

void CandumpWriter::write(const CanFrame& frame, double stamp) noexcept {
  char line[128];
  const std::size_t n = formatCandumpLine(frame, stamp, channel_.c_str(), line, sizeof(line));
  if (n > 0) {
    std::fwrite(line, 1, n, file_);
  }
}

void CandumpWriter::flush() noexcept {
  std::fflush(file_);
}

CandumpReader::CandumpReader(const std::string& path) {
  file_ = std::fopen(path.c_str(), "r");
  if (file_ == nullptr) {
    throw TransportError(systemErrorMessage("candump: cannot open " + path, errno), errno);
  }
}

CandumpReader::~CandumpReader() {
  if (file_ != nullptr) {
    std::fclose(file_);
  }
}

bool CandumpReader::next(CandumpRecord& record) {
  char buffer[512];
  while (std::fgets(buffer, sizeof(buffer), file_) != nullptr) {
    const std::string line(buffer);
    if (line.find_first_not_of(" \r\n") == std::string::npos) {
      continue;
    }
    if (parseCandumpLine(line, record)) {
      return true;
    }
    ++malformed_;
  }
  return false;
}

}  // namespace uvms::drivers
