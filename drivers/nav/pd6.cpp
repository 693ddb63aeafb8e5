#include "drivers/nav/pd6.hpp"

#include <charconv>
#include <cmath>
#include <string_view>

namespace uvms::drivers {

namespace {

bool number(std::string_view field, double& out) noexcept {
  while (!field.empty() && field.front() == ' ')
    field.remove_prefix(1);
  if (!field.empty() && field.front() == '+')
    field.remove_prefix(1);
  if (field.empty())
    return false;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), out);
  return ec == std::errc() && end == field.data() + field.size() && std::isfinite(out);
}

// Splits "a,b,c" into at most N fields; returns the count (N + 1 if more).
template <std::size_t N>
std::size_t split(std::string_view s, std::array<std::string_view, N>& out) noexcept {
  std::size_t count = 0;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= s.size(); ++i) {
    if (i < s.size() && s[i] != ',')
      continue;
    if (count == N)
      return N + 1;
    out[count++] = s.substr(start, i - start);
    start = i + 1;
  }
  return count;
}

}  // namespace

std::size_t Pd6Parser::push(const std::uint8_t* data, std::size_t size, Pd6Record& record,
                            bool& complete) noexcept {
  complete = false;
  for (std::size_t i = 0; i < size; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == ':') {
      if (in_line_)
        ++rejects_[static_cast<int>(Pd6Reject::kMalformed)];
      in_line_ = true;
      in_garbage_ = false;
      length_ = 0;
      continue;
    }
    if (!in_line_) {
      if (c != '\r' && c != '\n' && !in_garbage_) {
        in_garbage_ = true;
        ++rejects_[static_cast<int>(Pd6Reject::kGarbage)];
      }
      continue;
    }
    if (c == '\r' || c == '\n') {
      in_line_ = false;
      if (decode(record)) {
        complete = true;
        return i + 1;
      }
      ++rejects_[static_cast<int>(Pd6Reject::kMalformed)];
      continue;
    }
    if (length_ == kMaxLine) {
      ++rejects_[static_cast<int>(Pd6Reject::kTooLong)];
      in_line_ = false;
      in_garbage_ = true;
      continue;
    }
    line_[length_++] = c;
  }
  return size;
}

bool Pd6Parser::decode(Pd6Record& r) noexcept {
  const std::string_view line(line_.data(), length_);
  std::array<std::string_view, 7> f{};
  const std::size_t n = split(line, f);
  if (n == 0 || n > f.size() || f[0].size() != 2)
    return false;
  r = Pd6Record{};
  const std::string_view id = f[0];
  std::size_t axes = 0;
  if (id == "BI") {
    r.kind = Pd6Kind::kBi;
    axes = 4;
  } else if (id == "BS") {
    r.kind = Pd6Kind::kBs;
    axes = 3;
  } else if (id == "BE") {
    r.kind = Pd6Kind::kBe;
    axes = 3;
  } else if (id == "BD") {
    r.kind = Pd6Kind::kBd;
    if (n != 6)
      return false;
    for (std::size_t i = 0; i < 3; ++i) {
      if (!number(f[1 + i], r.distance[i]))
        return false;
    }
    return number(f[4], r.range) && number(f[5], r.time_since_good);
  } else {
    r.kind = Pd6Kind::kOther;
    return true;
  }
  if (n != axes + 2 || f[axes + 1].size() != 1)
    return false;
  const char status = f[axes + 1][0];
  if (status != 'A' && status != 'V')
    return false;
  r.good = status == 'A';
  for (std::size_t i = 0; i < axes; ++i) {
    double mm_s = 0.0;
    // A velocity is a 16-bit count of mm/s (-32768: none): anything beyond
    // it is a damaged line (PD6 has no checksum), not a measurement.
    if (!number(f[1 + i], mm_s) || mm_s < -32768.0 || mm_s > 32767.0)
      return false;
    if (mm_s == -32768.0)
      r.good = false;
    r.velocity[i] = r.good ? 0.001 * mm_s : 0.0;
  }
  return true;
}

}  // namespace uvms::drivers
