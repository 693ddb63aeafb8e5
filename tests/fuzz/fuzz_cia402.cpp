// CANopen PDO, EMCY, heartbeat and SDO-response decoding of the ECA drives
// (drivers/can/cia402_joints.hpp, cia402.hpp): frames on the arm's bus into
// Cia402Joints for the ECA arm (velocity mode, nodes 1-4) and the piston
// (position mode, node 5) configured from apps/config/girona1000_hw.yaml,
// ticked as the control loop ticks them. The input is a sequence of ticks,
// each a few standard frames (one of the nodes' COB-IDs or any 11-bit one)
// and a time step. Invariants: the joint feedback is sane
// (feedback_watch.hpp); every
// frame the drivers send is a valid standard frame; the statusword decoding
// is consistent with its inverse.

#include <cstddef>
#include <cstdint>
#include <fuzzer/FuzzedDataProvider.h>
#include <memory>
#include <string>
#include <vector>

#include "drivers/can/can_bus.hpp"
#include "drivers/can/cia402.hpp"
#include "drivers/can/cia402_config.hpp"
#include "drivers/can/cia402_joints.hpp"
#include "libuvms/config/config_node.hpp"
#include "tests/fuzz/feedback_watch.hpp"
#include "tests/fuzz/fuzz_check.hpp"
#include "tests/fuzz/girona1000.hpp"
#include "tests/fuzz/memory_can.hpp"

namespace {

using namespace uvms;
using namespace uvms::drivers;

const Cia402Config& armConfig() {
  static const Cia402Config config =
      parseCia402Config(fuzz::girona1000Hardware()["eca_arm"], fuzz::girona1000(), "eca_arm");
  return config;
}

const Cia402Config& pistonConfig() {
  static const Cia402Config config =
      parseCia402Config(fuzz::girona1000Hardware()["eca_piston"], fuzz::girona1000(), "eca_piston");
  return config;
}

// The COB-ID function codes the drives send (CiA 301): EMCY, TPDO1, TPDO2,
// SDO response, heartbeat.
constexpr std::uint32_t kFunctions[] = {0x080, 0x180, 0x280, 0x580, 0x700};

CanFrame fuzzedFrame(FuzzedDataProvider& input) {
  CanFrame frame;
  if (input.ConsumeBool()) {
    frame.id =
        input.PickValueInArray(kFunctions) + input.ConsumeIntegralInRange<std::uint32_t>(0, 6);
  } else {
    frame.id = input.ConsumeIntegralInRange<std::uint32_t>(0, 0x7FF);
  }
  frame.remote = input.ConsumeProbability<float>() < 0.05F;
  frame.dlc = input.ConsumeIntegralInRange<std::uint8_t>(0, 8);
  const std::vector<std::uint8_t> bytes = input.ConsumeBytes<std::uint8_t>(frame.dlc);
  std::copy(bytes.begin(), bytes.end(), frame.data.begin());
  return frame;
}

void checkStatusword(std::uint16_t statusword) {
  const canopen::DriveState state = canopen::driveState(statusword);
  UVMS_FUZZ_CHECK(canopen::driveState(canopen::statuswordBits(state)) == state);
  UVMS_FUZZ_CHECK(canopen::toString(state) != nullptr);
}

void checkSent(std::vector<CanFrame>& sent) {
  for (const CanFrame& frame : sent) {
    UVMS_FUZZ_CHECK(!frame.extended && frame.id <= 0x7FF && frame.dlc <= 8);
  }
  sent.clear();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider input(data, size);
  auto owned = std::make_unique<fuzz::MemoryCan>();
  fuzz::MemoryCan& can = *owned;
  auto bus = std::make_shared<CanBus>(std::move(owned));
  Cia402Joints arm(armConfig(), bus);
  Cia402Joints piston(pistonConfig(), bus);
  fuzz::FeedbackWatch arm_watch;
  fuzz::FeedbackWatch piston_watch;
  double now = 0.0;
  arm.start(now);
  piston.start(now);
  while (input.remaining_bytes() > 0) {
    const int frames = input.ConsumeIntegralInRange<int>(0, 6);
    for (int i = 0; i < frames; ++i) {
      const CanFrame frame = fuzzedFrame(input);
      checkStatusword(static_cast<std::uint16_t>(frame.data[0] | (frame.data[1] << 8)));
      can.deliver(frame);
    }
    now += 0.005 * input.ConsumeIntegralInRange<int>(0, 40);
    arm.update(now);
    piston.update(now);
    arm_watch.check(arm.feedback());
    piston_watch.check(piston.feedback());
    checkSent(can.sent());
  }
  arm.stop();
  piston.stop();
  checkSent(can.sent());
  return 0;
}
