#pragma once

// For the tests that run over a live transport (UDP on 127.0.0.1, a real
// camera stream): the steady clock as a uvms::Clock and a free UDP port.

#include <arpa/inet.h>
#include <chrono>
#include <netinet/in.h>
#include <stdexcept>
#include <sys/socket.h>
#include <unistd.h>

#include "libuvms/common/clock.hpp"

namespace uvms::testing {

/// std::chrono::steady_clock [s]: what the vehicle's processes run on.
class SteadyTestClock final : public Clock {
 public:
  double now() const noexcept override {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
};

/// A UDP port on 127.0.0.1 that nobody is bound to now.
inline int freeUdpPort() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof(address);
  const bool ok = fd >= 0 &&
                  ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0 &&
                  ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) == 0;
  if (fd >= 0) {
    ::close(fd);
  }
  if (!ok) {
    throw std::runtime_error("freeUdpPort: cannot bind a UDP socket on 127.0.0.1");
  }
  return ntohs(address.sin_port);
}

}  // namespace uvms::testing
