// DroneCAN reception (drivers/can/dronecan_transfer.hpp, dronecan_messages.hpp):
// CAN frames reassembled by TransferAssembler for the types the thruster
// driver accepts, each completed transfer decoded as its type. The input is
// a sequence of frames (identifier, length, data, time step). Invariants:
// the assembler counts exactly the transfers it delivers; a delivered
// transfer, split again by splitTransfer, reassembles to the same payload;
// a decoded ESC status, node status or raw command encodes to a payload
// that decodes to the same values, and a node-info response re-encodes to
// the same fields.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <fuzzer/FuzzedDataProvider.h>
#include <vector>

#include "drivers/can/dronecan_messages.hpp"
#include "drivers/can/dronecan_transfer.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace {

using namespace uvms::drivers;
using namespace uvms::drivers::dronecan;

const KnownType kTypes[] = {
    {kEscStatusId, false, kEscStatusSignature},
    {kNodeStatusId, false, kNodeStatusSignature},
    {kRawCommandId, false, kRawCommandSignature},
    {kGetNodeInfoId, true, kGetNodeInfoSignature},
};

std::uint64_t signatureOf(const TransferHeader& header) {
  for (const KnownType& type : kTypes) {
    if (type.data_type_id == header.data_type_id && type.service == header.service) {
      return type.signature;
    }
  }
  UVMS_FUZZ_CHECK(!"a delivered transfer of an unknown type");
  return 0;
}

// Same value, NaN included (binary16 round trips keep NaN a NaN).
bool sameFloat(float a, float b) {
  return (std::isnan(a) && std::isnan(b)) || a == b;
}

void checkResplit(const ReceivedTransfer& transfer) {
  std::vector<CanFrame> frames(TransferAssembler::kMaxPayload / 7 + 2);
  const std::size_t n =
      splitTransfer(transfer.header, signatureOf(transfer.header), transfer.payload, transfer.size,
                    frames.data(), frames.size());
  UVMS_FUZZ_CHECK(n > 0);
  TransferAssembler assembler(kTypes, std::size(kTypes));
  ReceivedTransfer again;
  std::size_t completed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (assembler.push(frames[i], 0.0, again)) {
      ++completed;
      UVMS_FUZZ_CHECK(i + 1 == n);
    }
  }
  UVMS_FUZZ_CHECK(completed == 1);
  UVMS_FUZZ_CHECK(again.size == transfer.size);
  UVMS_FUZZ_CHECK(transfer.size == 0 ||
                  std::memcmp(again.payload, transfer.payload, transfer.size) == 0);
}

void checkEscStatus(const std::uint8_t* payload, std::size_t size) {
  EscStatus status;
  if (!decodeEscStatus(payload, size, status)) {
    return;
  }
  std::uint8_t encoded[kEscStatusSize];
  UVMS_FUZZ_CHECK(encodeEscStatus(status, encoded, sizeof(encoded)) == kEscStatusSize);
  EscStatus again;
  UVMS_FUZZ_CHECK(decodeEscStatus(encoded, sizeof(encoded), again));
  UVMS_FUZZ_CHECK(again.error_count == status.error_count && again.rpm == status.rpm &&
                  again.power_rating_pct == status.power_rating_pct &&
                  again.esc_index == status.esc_index);
  UVMS_FUZZ_CHECK(sameFloat(again.voltage, status.voltage) &&
                  sameFloat(again.current, status.current) &&
                  sameFloat(again.temperature, status.temperature));
}

bool sameStatus(const NodeStatus& a, const NodeStatus& b) {
  return a.uptime_sec == b.uptime_sec && a.health == b.health && a.mode == b.mode &&
         a.sub_mode == b.sub_mode && a.vendor_specific_status_code == b.vendor_specific_status_code;
}

void checkNodeStatus(const std::uint8_t* payload, std::size_t size) {
  NodeStatus status;
  if (!decodeNodeStatus(payload, size, status)) {
    return;
  }
  std::uint8_t encoded[kNodeStatusSize];
  UVMS_FUZZ_CHECK(encodeNodeStatus(status, encoded, sizeof(encoded)) == kNodeStatusSize);
  NodeStatus again;
  UVMS_FUZZ_CHECK(decodeNodeStatus(encoded, sizeof(encoded), again));
  UVMS_FUZZ_CHECK(sameStatus(status, again));
}

void checkRawCommand(const std::uint8_t* payload, std::size_t size) {
  int commands[kMaxEscs];
  const std::size_t count = decodeRawCommand(payload, size, commands, kMaxEscs);
  UVMS_FUZZ_CHECK(count <= kMaxEscs);
  for (std::size_t i = 0; i < count; ++i) {
    UVMS_FUZZ_CHECK(commands[i] >= kRawCommandMin && commands[i] <= kRawCommandMax);
  }
  std::uint8_t encoded[64];
  const std::size_t n = encodeRawCommand(commands, count, encoded, sizeof(encoded));
  UVMS_FUZZ_CHECK(count == 0 || n > 0);
  int again[kMaxEscs];
  UVMS_FUZZ_CHECK(decodeRawCommand(encoded, n, again, kMaxEscs) == count);
  UVMS_FUZZ_CHECK(count == 0 || std::memcmp(again, commands, count * sizeof(int)) == 0);
}

void checkNodeInfo(const std::uint8_t* payload, std::size_t size) {
  NodeInfo info;
  if (!decodeNodeInfo(payload, size, info)) {
    return;
  }
  UVMS_FUZZ_CHECK(std::memchr(info.name.data(), '\0', info.name.size()) != nullptr);
  std::uint8_t encoded[kNodeInfoMaxSize];
  const std::size_t n = encodeNodeInfo(info, encoded, sizeof(encoded));
  UVMS_FUZZ_CHECK(n > 0);
  NodeInfo again;
  UVMS_FUZZ_CHECK(decodeNodeInfo(encoded, n, again));
  UVMS_FUZZ_CHECK(sameStatus(info.status, again.status));
  UVMS_FUZZ_CHECK(
      again.software_major == info.software_major && again.software_minor == info.software_minor &&
      again.vcs_commit == info.vcs_commit && again.hardware_major == info.hardware_major &&
      again.hardware_minor == info.hardware_minor);
  UVMS_FUZZ_CHECK(std::strcmp(again.name.data(), info.name.data()) == 0);
}

void checkTransfer(const ReceivedTransfer& transfer) {
  UVMS_FUZZ_CHECK(transfer.size <= TransferAssembler::kMaxPayload);
  checkResplit(transfer);
  switch (transfer.header.data_type_id) {
    case kEscStatusId:
      checkEscStatus(transfer.payload, transfer.size);
      break;
    case kNodeStatusId:
      checkNodeStatus(transfer.payload, transfer.size);
      break;
    case kRawCommandId:
      checkRawCommand(transfer.payload, transfer.size);
      break;
    case kGetNodeInfoId:
      checkNodeInfo(transfer.payload, transfer.size);
      break;
    default:
      break;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider input(data, size);
  TransferAssembler assembler(kTypes, std::size(kTypes));
  std::uint64_t delivered = 0;
  double now = 0.0;
  while (input.remaining_bytes() > 0) {
    CanFrame frame;
    frame.id = input.ConsumeIntegral<std::uint32_t>() & 0x1FFFFFFFU;
    frame.extended = true;
    frame.dlc = input.ConsumeIntegralInRange<std::uint8_t>(0, 8);
    const std::vector<std::uint8_t> bytes = input.ConsumeBytes<std::uint8_t>(frame.dlc);
    std::copy(bytes.begin(), bytes.end(), frame.data.begin());
    // Steps of 0-2.55 s reach past the assembler's 2 s transfer timeout.
    now += 0.01 * input.ConsumeIntegral<std::uint8_t>();
    ReceivedTransfer transfer;
    if (assembler.push(frame, now, transfer)) {
      ++delivered;
      checkTransfer(transfer);
    }
  }
  UVMS_FUZZ_CHECK(assembler.stats().transfers == delivered);
  return 0;
}
