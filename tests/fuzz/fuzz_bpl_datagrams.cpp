// The Bravo's BPL-over-UDP receive path: datagrams into bpl::Link
// (drivers/serial/bpl_link.hpp), its parser, and the two listeners behind
// it, BravoArm (joints 0x02-0x07) and BravoFtSensor (0x0D) configured as
// apps/config/girona1000_hw.yaml configures them, ticked as the control
// loop ticks them. The input is a sequence of ticks, each a few
// datagrams. Invariants: whatever arrives, the joint feedback the mission
// reads is sane (feedback_watch.hpp), the wrench finite, and the link
// delivers no more packets than frames ended.

#include <cstddef>
#include <cstdint>
#include <fuzzer/FuzzedDataProvider.h>
#include <memory>
#include <vector>

#include "drivers/serial/bpl_link.hpp"
#include "drivers/serial/bravo_arm.hpp"
#include "drivers/serial/bravo_config.hpp"
#include "drivers/serial/bravo_ft_sensor.hpp"
#include "libuvms/config/config_node.hpp"
#include "tests/fuzz/datagram_transport.hpp"
#include "tests/fuzz/feedback_watch.hpp"
#include "tests/fuzz/fuzz_check.hpp"
#include "tests/fuzz/girona1000.hpp"

namespace {

using namespace uvms;

const drivers::BravoConfig& bravoConfig() {
  static const drivers::BravoConfig config =
      drivers::parseBravoConfig(fuzz::girona1000Hardware()["bravo"], fuzz::girona1000());
  return config;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider input(data, size);
  auto owned = std::make_unique<fuzz::DatagramTransport>();
  fuzz::DatagramTransport& transport = *owned;
  auto link = std::make_shared<drivers::bpl::Link>(std::move(owned));
  drivers::BravoArm arm(bravoConfig(), link);
  drivers::BravoFtSensor ft(bravoConfig(), link);
  fuzz::FeedbackWatch watch;
  double now = 0.0;
  arm.start(now);
  ft.start(now);
  std::uint64_t terminators = 0;
  while (input.remaining_bytes() > 0) {
    const int datagrams = input.ConsumeIntegralInRange<int>(0, 4);
    for (int i = 0; i < datagrams; ++i) {
      const std::size_t length = input.ConsumeIntegralInRange<std::size_t>(1, 300);
      std::vector<std::uint8_t> datagram = input.ConsumeBytes<std::uint8_t>(length);
      for (const std::uint8_t b : datagram) {
        terminators += b == 0 ? 1 : 0;
      }
      transport.deliver(std::move(datagram));
    }
    now += 0.01 * input.ConsumeIntegralInRange<int>(0, 20);
    arm.update(now);
    ft.update(now);
    watch.check(arm.feedback());
    UVMS_FUZZ_CHECK(ft.sample().wrench.allFinite());
  }
  const drivers::bpl::ParserStats& stats = link->parserStats();
  UVMS_FUZZ_CHECK(stats.packets + stats.rejected() <= terminators);
  arm.stop();
  ft.stop();
  return 0;
}
