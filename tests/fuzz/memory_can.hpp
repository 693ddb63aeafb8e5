#pragma once

// A CanTransport the fuzz targets feed: queued frames come out of receive()
// in order; sent frames are kept for the target to inspect, then cleared.

#include <deque>
#include <vector>

#include "drivers/can/can_transport.hpp"

namespace uvms::fuzz {

class MemoryCan final : public drivers::CanTransport {
 public:
  void deliver(const drivers::CanFrame& frame) { inbound_.push_back(frame); }
  std::vector<drivers::CanFrame>& sent() noexcept { return sent_; }
  bool send(const drivers::CanFrame& frame) noexcept override {
    sent_.push_back(frame);
    ++stats_.tx_frames;
    return true;
  }
  bool receive(drivers::CanFrame& frame) noexcept override {
    if (inbound_.empty()) {
      return false;
    }
    frame = inbound_.front();
    inbound_.pop_front();
    ++stats_.rx_frames;
    return true;
  }
  const drivers::CanBusStats& stats() const noexcept override { return stats_; }
  const char* describe() const noexcept override { return "fuzz can"; }

 private:
  std::deque<drivers::CanFrame> inbound_;
  std::vector<drivers::CanFrame> sent_;
  drivers::CanBusStats stats_;
};

}  // namespace uvms::fuzz
