// fuzz_make_seeds CORPUS_DIR: writes the seed corpora of tests/fuzz/corpus.
// Protocol seeds are valid traffic made by our own encoders (the ones the
// simulator and the emulators put on the wires), laid out for each target's
// reading of its input (fuzz_input_builder.hpp); text seeds are the
// repository's own configuration, trees, URDF and sample recordings.
// Deterministic: rerunning it rewrites the same files.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "drivers/can/candump_log.hpp"
#include "drivers/can/canopen_sdo.hpp"
#include "drivers/can/dronecan_messages.hpp"
#include "drivers/can/dronecan_transfer.hpp"
#include "drivers/can/slcan_codec.hpp"
#include "drivers/cp/cp_line_format.hpp"
#include "drivers/nav/nav_recording.hpp"
#include "drivers/nav/nmea_messages.hpp"
#include "drivers/serial/bpl_codec.hpp"
#include "drivers/serial/cobs.hpp"
#include "libuvms/config/config_node.hpp"
#include "tests/drivers/nav/pd0_test_ensemble.hpp"
#include "tests/fuzz/fuzz_input_builder.hpp"

namespace {

namespace fs = std::filesystem;
using namespace uvms;
using namespace uvms::drivers;
using Bytes = std::vector<std::uint8_t>;

fs::path g_corpus;

void writeSeed(const std::string& target, const std::string& name, const Bytes& bytes) {
  const fs::path dir = g_corpus / target;
  fs::create_directories(dir);
  std::ofstream out(dir / name, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  if (!out) {
    throw std::runtime_error("cannot write " + (dir / name).string());
  }
}

Bytes text(const std::string& s) {
  return Bytes(s.begin(), s.end());
}

Bytes readSource(const std::string& relative) {
  std::ifstream in(fs::path(UVMS_SOURCE_DIR) / relative, std::ios::binary);
  if (!in) {
    throw std::runtime_error("cannot read " + relative);
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  return text(buffer.str());
}

void append(Bytes& to, const Bytes& more) {
  to.insert(to.end(), more.begin(), more.end());
}

// --- BPL -----------------------------------------------------------------

Bytes bplPacket(std::uint8_t device, std::uint8_t id, const Bytes& data) {
  Bytes out(bpl::kMaxEncodedSize);
  out.resize(bpl::encodePacket(device, id, data.data(), data.size(), out.data(), out.size()));
  return out;
}

Bytes bplFloats(std::uint8_t device, std::uint8_t id, const std::vector<float>& values) {
  Bytes data(4 * values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    bpl::writeFloat(values[i], data.data() + 4 * i);
  }
  return bplPacket(device, id, data);
}

// What the Bravo sends after start-up: per joint (0x02-0x07) its mode,
// position and velocity, then the wrist FT sensor's reading.
std::vector<Bytes> bravoTraffic(float phase) {
  std::vector<Bytes> datagrams;
  for (std::uint8_t device = 0x02; device <= 0x07; ++device) {
    Bytes datagram = bplPacket(device, bpl::kMode, {bpl::kModeVelocity});
    append(datagram, bplFloats(device, bpl::kPosition, {3.0F + phase + 0.1F * device}));
    append(datagram, bplFloats(device, bpl::kVelocity, {0.01F * device}));
    datagrams.push_back(datagram);
  }
  datagrams.push_back(bplFloats(bpl::kForceTorqueSensor, bpl::kAtiFtReading,
                                {1.0F, -2.0F, 9.5F, 0.1F, 0.0F, -0.2F}));
  datagrams.push_back(bplPacket(0x02, bpl::kSoftwareVersion, {1, 2, 3}));
  return datagrams;
}

void bplSeeds() {
  // COBS blocks: a packet's frame without its terminator, the vectors of
  // tests/drivers/serial/bpl_codec_test.cpp, and a full 254-byte block.
  Bytes frame = bplFloats(0x03, bpl::kPosition, {1.25F});
  frame.pop_back();
  writeSeed("fuzz_cobs", "position_packet", frame);
  writeSeed("fuzz_cobs", "zero_inside", {0x03, 0x11, 0x22, 0x02, 0x33});
  Bytes block(255, 0x5A);
  block[0] = 0xFF;
  writeSeed("fuzz_cobs", "full_block", block);

  // The stream view: reads of 1..256 bytes (one length byte each at the back).
  for (const float phase : {0.0F, 1.0F}) {
    fuzz::FuzzInputBuilder stream;
    for (const Bytes& datagram : bravoTraffic(phase)) {
      stream.integer<std::size_t>(datagram.size(), 1, 256);
      stream.run(datagram);
    }
    writeSeed("fuzz_bpl_parser", phase == 0.0F ? "bravo_stream" : "bravo_stream_2", stream.bytes());
  }

  // The datagram view: ticks of up to four datagrams and a time step.
  fuzz::FuzzInputBuilder ticks;
  for (int tick = 0; tick < 4; ++tick) {
    const std::vector<Bytes> datagrams = bravoTraffic(0.05F * tick);
    for (std::size_t first = 0; first < datagrams.size(); first += 4) {
      const std::size_t count = std::min<std::size_t>(4, datagrams.size() - first);
      ticks.integer<int>(static_cast<int>(count), 0, 4);
      for (std::size_t i = first; i < first + count; ++i) {
        ticks.integer<std::size_t>(datagrams[i].size(), 1, 300);
        ticks.run(datagrams[i]);
      }
      ticks.integer<int>(1, 0, 20);
    }
  }
  writeSeed("fuzz_bpl_datagrams", "bravo_start", ticks.bytes());
}

// --- CAN -----------------------------------------------------------------

std::vector<CanFrame> dronecanFrames() {
  std::vector<CanFrame> frames;
  auto add = [&](std::uint16_t type, bool service, std::uint64_t signature, const Bytes& payload,
                 std::uint8_t transfer_id) {
    dronecan::TransferHeader header;
    header.data_type_id = type;
    header.service = service;
    header.source_node = 20;
    header.destination_node = service ? 10 : 0;
    header.transfer_id = transfer_id;
    CanFrame out[80];
    const std::size_t n =
        dronecan::splitTransfer(header, signature, payload.data(), payload.size(), out, 80);
    frames.insert(frames.end(), out, out + n);
  };
  dronecan::EscStatus status;
  status.voltage = 48.0F;
  status.current = 3.5F;
  status.temperature = 300.0F;
  status.rpm = 1200;
  status.power_rating_pct = 40;
  status.esc_index = 2;
  Bytes payload(dronecan::kEscStatusSize);
  dronecan::encodeEscStatus(status, payload.data(), payload.size());
  add(dronecan::kEscStatusId, false, dronecan::kEscStatusSignature, payload, 3);
  dronecan::NodeStatus node;
  node.uptime_sec = 77;
  payload.assign(dronecan::kNodeStatusSize, 0);
  dronecan::encodeNodeStatus(node, payload.data(), payload.size());
  add(dronecan::kNodeStatusId, false, dronecan::kNodeStatusSignature, payload, 4);
  const int commands[] = {1000, -2000, 0, 8191, -8192, 5};
  payload.assign(16, 0);
  payload.resize(dronecan::encodeRawCommand(commands, 6, payload.data(), payload.size()));
  add(dronecan::kRawCommandId, false, dronecan::kRawCommandSignature, payload, 5);
  dronecan::NodeInfo info;
  info.status = node;
  info.software_major = 1;
  info.vcs_commit = 0xC0FFEE;
  std::strcpy(info.name.data(), "org.bluerobotics.esc");
  payload.assign(dronecan::kNodeInfoMaxSize, 0);
  payload.resize(dronecan::encodeNodeInfo(info, payload.data(), payload.size()));
  add(dronecan::kGetNodeInfoId, true, dronecan::kGetNodeInfoSignature, payload, 6);
  return frames;
}

void canSeeds() {
  const std::vector<CanFrame> frames = dronecanFrames();
  fuzz::FuzzInputBuilder transfers;
  for (const CanFrame& frame : frames) {
    transfers.integer<std::uint32_t>(frame.id, 0, UINT32_MAX);
    transfers.integer<std::uint8_t>(frame.dlc, 0, 8);
    transfers.run(Bytes(frame.data.begin(), frame.data.begin() + frame.dlc));
    transfers.integer<std::uint8_t>(1, 0, UINT8_MAX);
  }
  writeSeed("fuzz_dronecan_transfer", "esc_traffic", transfers.bytes());

  std::string slcan = "V1013\rS6\rO\rz\rt1238DEADBEEF01020304\rr7FF2\rt0000\a";
  std::string candump;
  double stamp = 1436509052.249713;
  CanFrame remote;
  remote.id = 0x123;
  remote.remote = true;
  remote.dlc = 0;
  CanFrame error;
  error.id = 0x40;
  error.extended = true;
  error.error = true;
  error.dlc = 8;
  std::vector<CanFrame> all = frames;
  all.push_back(remote);
  for (const CanFrame& frame : all) {
    char line[128];
    const std::size_t n = formatSlcanFrame(frame, line, sizeof(line));
    slcan.append(line, n);
  }
  all.push_back(error);
  for (const CanFrame& frame : all) {
    char line[128];
    const std::size_t n = formatCandumpLine(frame, stamp, "can0", line, sizeof(line));
    candump.append(line, n);
    stamp += 0.0125;
  }
  writeSeed("fuzz_slcan_codec", "adapter_session", text(slcan));
  writeSeed("fuzz_candump_log", "dronecan_log", text(candump));
  writeSeed(
      "fuzz_candump_log", "python_can_flags",
      text("(0.000000) vcan0 123#0102 R\n(0.100000) vcan0 12345678#R T\n(1.5) can1 7FF#R8\n"));

  // An SDO upload of the identity object (0x1018:1) and its answers:
  // expedited response, abort, and a segmented-transfer start.
  fuzz::FuzzInputBuilder sdo;
  sdo.integer<std::uint16_t>(0x1018, 0, UINT16_MAX);
  sdo.integer<std::uint8_t>(1, 0, UINT8_MAX);
  sdo.boolean(true);
  sdo.integer<std::size_t>(2, 0, 2);
  sdo.integer<std::uint32_t>(0, 0, UINT32_MAX);
  sdo.integer<std::uint8_t>(3, 1, 127);
  for (const Bytes& response : {Bytes{0x43, 0x18, 0x10, 0x01, 0x9A, 0x02, 0x00, 0x00},
                                Bytes{0x80, 0x18, 0x10, 0x01, 0x00, 0x00, 0x02, 0x06},
                                Bytes{0x41, 0x18, 0x10, 0x01, 0x10, 0x00, 0x00, 0x00},
                                Bytes{0x4F, 0x18, 0x10, 0x01, 0x07, 0x00, 0x00, 0x00}}) {
    sdo.boolean(false);
    sdo.boolean(false);
    sdo.integer<std::uint8_t>(8, 0, 8);
    sdo.run(response);
  }
  writeSeed("fuzz_canopen_sdo", "identity_upload", sdo.bytes());

  // The ECA drives' feedback: per node heartbeat (operational), TPDO1
  // (statusword Operation Enabled + position), TPDO2 (velocity), an EMCY
  // and an SDO download acknowledgement, over a few ticks.
  fuzz::FuzzInputBuilder drives;
  auto frame = [&](std::uint32_t function, std::uint32_t node, const Bytes& data) {
    drives.boolean(true);
    drives.integer<std::size_t>(function, 0, 4);
    drives.integer<std::uint32_t>(node, 0, 6);
    drives.integer<std::uint32_t>(UINT32_MAX, 0, UINT32_MAX);  // not remote
    drives.integer<std::uint8_t>(static_cast<std::uint8_t>(data.size()), 0, 8);
    drives.run(data);
  };
  for (int tick = 0; tick < 3; ++tick) {
    for (std::uint32_t node = 1; node <= 5; ++node) {
      drives.integer<int>(6, 0, 6);
      frame(4, node, {0x05});
      frame(1, node, {0x27, 0x06, static_cast<std::uint8_t>(tick), 0x10, 0x00, 0x00});
      frame(2, node, {0x00, 0x01, 0x00, 0x00});
      frame(0, node, {0x10, 0x32, 0x01, 0, 0, 0, 0, 0});
      frame(3, node, {0x60, 0x17, 0x10, 0x00, 0, 0, 0, 0});
      frame(3, node, {0x43, 0x18, 0x10, 0x01, 0x9A, 0x02, 0x00, 0x00});
      drives.integer<int>(2, 0, 40);
    }
  }
  writeSeed("fuzz_cia402", "operation_enabled", drives.bytes());
}

// --- Navigation and CP ---------------------------------------------------

// One reading per chunk of at most `max_chunk` bytes (a length byte at the back).
Bytes chunked(const std::vector<std::string>& lines, std::size_t max_chunk) {
  fuzz::FuzzInputBuilder builder;
  for (const std::string& line : lines) {
    for (std::size_t at = 0; at < line.size(); at += max_chunk) {
      const std::string piece = line.substr(at, max_chunk);
      builder.integer<std::size_t>(piece.size(), 1, max_chunk);
      builder.run(text(piece));
    }
  }
  return builder.bytes();
}

std::string encoded(std::size_t n, const char* buffer) {
  return std::string(buffer, n);
}

std::vector<std::string> nmeaLines() {
  char b[200];
  std::vector<std::string> lines;
  lines.push_back(encoded(encodeHdt(b, sizeof(b), "HE", NmeaHeading{123.45}), b));
  NmeaGga gga;
  gga.utc_seconds = 45296.5;
  gga.latitude_deg = 41.9712;
  gga.longitude_deg = 3.1934;
  gga.quality = 1;
  gga.satellites = 9;
  gga.hdop = 0.9;
  gga.altitude = 2.5;
  lines.push_back(encoded(encodeGga(b, sizeof(b), "GP", gga), b));
  NmeaRmc rmc;
  rmc.utc_seconds = 45296.5;
  rmc.latitude_deg = -41.9712;
  rmc.longitude_deg = -3.1934;
  rmc.speed_knots = 1.2;
  rmc.course_deg = 270.0;
  lines.push_back(encoded(encodeRmc(b, sizeof(b), "GP", rmc), b));
  lines.push_back(encoded(encodeDpt(b, sizeof(b), "SD", NmeaDepth{12.345, 0.2}), b));
  lines.push_back(encoded(encodeXdrPressure(b, sizeof(b), "YX", NmeaPressure{221325.0}), b));
  NmeaAttitude attitude;
  attitude.roll_deg = 1.5;
  attitude.pitch_deg = -2.25;
  attitude.heading_deg = 359.5;
  attitude.heave = 0.1;
  attitude.roll_sd = attitude.pitch_sd = 0.02;
  attitude.heading_sd = 0.1;
  lines.push_back(encoded(encodePashr(b, sizeof(b), 45296.5, attitude), b));
  lines.push_back(encoded(encodePrdid(b, sizeof(b), attitude), b));
  NmeaVnymr vnymr;
  vnymr.yaw_deg = -95.878;
  vnymr.pitch_deg = 0.023;
  vnymr.roll_deg = -1.953;
  vnymr.magnetic = {0.2, -0.1, 0.4};
  vnymr.acceleration = {0.005, 0.344, -9.758};
  vnymr.angular_rate = {0.001, -0.002, 0.003};
  lines.push_back(encoded(encodeVnymr(b, sizeof(b), vnymr), b));
  // Seapath attitude and rates (no encoder of ours): checksums by finishNmeaSentence.
  for (const char* body : {"$PSXN,23,0.52,-1.10,181.20,0.05", "$PSXN,24,0.10,-0.20,0.50,0.01"}) {
    const int length = std::snprintf(b, sizeof(b), "%s", body);
    lines.push_back(encoded(finishNmeaSentence(b, sizeof(b), length), b));
  }
  return lines;
}

// The ensemble the PD0 tests start from (tests/drivers/nav/pd0_test_ensemble.hpp).
Pd0Ensemble pd0Ensemble(std::uint32_t number) {
  Pd0Ensemble e = testing::testEnsemble();
  e.variable.ensemble_number = number;
  return e;
}

void navSeeds() {
  writeSeed("fuzz_nmea", "sensor_mix", chunked(nmeaLines(), 128));
  writeSeed("fuzz_nmea", "one_byte_reads", chunked({nmeaLines()[1]}, 1));

  const CpLineFormat volts;
  const CpLineFormat millivolts = loadCpLineFormat(
      ConfigNode::parse("{address: PDCM, fields: [CP, '{potential}', mV], unit: mV, decimals: 1, "
                        "max_abs_potential: 2.5}",
                        "seed_cp_line.yaml"));
  std::vector<std::string> cp;
  char b[128];
  for (const double v : {-0.9512, -1.05, -0.61}) {
    cp.push_back(encoded(encodeCpReading(volts, "YX", v, b, sizeof(b)), b));
    cp.push_back(encoded(encodeCpReading(millivolts, "", v, b, sizeof(b)), b));
  }
  writeSeed("fuzz_cp_line", "meter_readings", chunked(cp, 128));

  fuzz::FuzzInputBuilder pd0;
  for (const bool profile : {false, true}) {
    const Bytes ensemble = testing::encoded(pd0Ensemble(profile ? 7 : 6), profile);
    pd0.integer<std::size_t>(ensemble.size(), 1, 1024);
    pd0.run(ensemble);
  }
  writeSeed("fuzz_pd0", "bottom_track", pd0.bytes());
  writeSeed("fuzz_pd0", "one_ensemble", testing::encoded(pd0Ensemble(1), false));

  writeSeed(
      "fuzz_pd6", "bottom_track",
      chunked({":SA,+00.45,-01.20,090.50\r\n", ":TS,26121720150050,35.0,+14.2,0012.3,1500.0,0\r\n",
               ":BI,+00250,-00100,+00002,+00001,A\r\n", ":BS,+00100,+00250,-00002,A\r\n",
               ":BE,-00032768,+00250,-00002,V\r\n",
               ":BD,+00000012.34,-00000001.50,+00000000.10,008.50,000.20\r\n"},
              128));

  std::string recording = "# uvms navigation recording: <receive_time_s> <stream> <hex bytes>\n";
  const std::vector<std::string> nmea = nmeaLines();
  double t = 1436509052.249713;
  auto record = [&](NavStream stream, const Bytes& bytes) {
    std::vector<char> line(2 * bytes.size() + 128);
    const std::size_t n =
        formatNavRecord(t, stream, bytes.data(), bytes.size(), line.data(), line.size());
    recording.append(line.data(), n);
    t += 0.01;
  };
  record(NavStream::kImu, text(nmea[7]));
  record(NavStream::kAhrs, text(nmea[5]));
  record(NavStream::kGps, text(nmea[1]));
  record(NavStream::kDepth, text(nmea[4]));
  record(NavStream::kDvl, testing::encoded(pd0Ensemble(2), false));
  writeSeed("fuzz_nav_recording", "dive", text(recording));
}

// --- Files of the repository ---------------------------------------------

void copySources(const std::string& target, const std::vector<std::string>& files) {
  for (const std::string& file : files) {
    writeSeed(target, fs::path(file).filename().string(), readSource(file));
  }
}

void fileSeeds() {
  copySources("fuzz_yaml_config",
              {"apps/config/girona1000_hw.yaml", "apps/config/girona1000_hw_emulated.yaml",
               "apps/config/navigation.yaml", "apps/config/telemetry.yaml"});
  copySources("fuzz_bt_tree", {"mission/trees/cp_survey.yaml", "mission/trees/arms.yaml",
                               "mission/trees/docking.yaml", "mission/trees/probing.yaml",
                               "mission/trees/undocking.yaml", "tests/mission/bt/data/demo.yaml"});
  copySources("fuzz_camera_yaml", {"apps/config/camera.yaml"});
  writeSeed("fuzz_camera_yaml", "girona1000_camera_sim.yaml",
            readSource("apps/config/sim/girona1000_camera.yaml"));
  copySources("fuzz_urdf", {"apps/config/girona1000.urdf"});
  Bytes with_yaml = readSource("apps/config/girona1000.urdf");
  with_yaml.push_back(0);
  append(with_yaml, readSource("apps/config/girona1000_model.yaml"));
  writeSeed("fuzz_urdf", "girona1000_with_model_yaml", with_yaml);
  writeSeed("fuzz_frames_csv", "FRAMES.csv",
            text("image,t,x,y,z,qw,qx,qy,qz\n"
                 "frame_000000.png,0.000,1.0,2.0,10.0,1,0,0,0\n"
                 "\n"
                 "frame_000001.png,0.100,1.1,2.0,10.0,0.7071068,0,0,0.7071068\n"
                 "/abs/frame_000002.png,0.2,-1e-3,2.5e0,9.9,0.5,0.5,0.5,0.5\n"));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_make_seeds CORPUS_DIR (tests/fuzz/corpus)\n";
    return 2;
  }
  g_corpus = argv[1];
  try {
    bplSeeds();
    canSeeds();
    navSeeds();
    fileSeeds();
  } catch (const std::exception& error) {
    std::cerr << "fuzz_make_seeds: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
