// EmulatedVehicle: what a hardware YAML turns into (devices, fault targets,
// wires), the navigation sensors' samples reaching our drivers with their
// measurement times, and the files it refuses, with the key that is wrong.

#include "apps/uvms_emulator/emulated_vehicle.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sched.h>
#include <sstream>
#include <unistd.h>

#include <gtest/gtest.h>

#include "drivers/hardware/navigation_wiring.hpp"
#include "drivers/nav/nav_sensor_suite.hpp"
#include "drivers/serial/serial_port.hpp"
#include "drivers/sim/emulators/nav_sensor_emulator.hpp"
#include "tests/drivers/sim/sim_test_support.hpp"
#include "tests/support/allocation_counter.hpp"

namespace uvms::apps {
namespace {

namespace sim = drivers::sim;

class EmulatedVehicleTest : public ::testing::Test {
 protected:
  EmulatedVehicleTest()
      // One folder per process: other checkouts on this machine run this test too.
      : folder_(std::filesystem::temp_directory_path() /
                ("uvms_emulated_vehicle_test_" + std::to_string(::getpid()))),
        simulator_(sim::testing::model(), sim::testing::defaultPlant(),
                   sim::testing::quietScenario()) {
    std::filesystem::remove_all(folder_);
  }
  ~EmulatedVehicleTest() override { std::filesystem::remove_all(folder_); }
  // The repository's emulated hardware file, with its links in the test's
  // folder and the Bravo on `port`.
  std::string hardware(int port = 46789) const {
    std::ifstream in(std::string(UVMS_SOURCE_DIR) + "/apps/config/girona1000_hw_emulated.yaml");
    std::stringstream text;
    text << in.rdbuf();
    std::string yaml =
        std::regex_replace(text.str(), std::regex("/tmp/uvms_emulator"), folder_.string());
    return std::regex_replace(yaml, std::regex("port: 6789"), "port: " + std::to_string(port));
  }
  void expectError(const std::string& yaml, const std::string& what) {
    expectError(yaml, navigation_, what);
  }
  void expectError(const std::string& yaml, const ConfigNode& navigation, const std::string& what) {
    try {
      EmulatedVehicle vehicle(ConfigNode::parse(yaml, "hw.yaml"), sim::testing::model(), simulator_,
                              navigation);
      FAIL() << "accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("hw.yaml:"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  }

  std::filesystem::path folder_;
  sim::Simulator simulator_;
  const ConfigNode navigation_ =
      ConfigNode::loadFile(UVMS_SOURCE_DIR "/apps/config/navigation.yaml")["sensors"];
};

TEST_F(EmulatedVehicleTest, EveryDeviceOfTheFileIsEmulatedAndNamed) {
  EmulatedVehicle vehicle(ConfigNode::parse(hardware(), "hw.yaml"), sim::testing::model(),
                          simulator_, navigation_);
  std::vector<std::string> names;
  for (const auto& device : vehicle.devices()) {
    names.emplace_back(device->name());
  }
  EXPECT_EQ(names,
            (std::vector<std::string>{"esc0", "esc1", "esc2", "esc3", "esc4", "esc5", "drive1",
                                      "drive2", "drive3", "drive4", "drive5", "bravo", "bravo_ft",
                                      "imu", "dvl", "ahrs", "gps", "depth", "cp_meter"}));
  const auto& targets = vehicle.faultTargets();
  EXPECT_EQ(targets.at("bus:vehicle").size(), 6U);
  EXPECT_EQ(targets.at("bus:arm").size(), 5U);
  EXPECT_EQ(targets.at("all").size(), 19U);
  EXPECT_EQ(targets.at("dvl").size(), 1U);
  EXPECT_EQ(targets.count("bus:bravo"), 0U);
  // The links a driver opens point at the ptys.
  for (const char* bus :
       {"vehicle_can", "arm_can", "imu", "dvl", "ahrs", "gps", "depth", "cp_meter"}) {
    const auto link = folder_ / bus;
    ASSERT_TRUE(std::filesystem::is_symlink(link)) << link;
    EXPECT_EQ(std::filesystem::read_symlink(link).string().rfind("/dev/pts/", 0), 0U);
  }
  std::ostringstream ports;
  vehicle.writePorts(ports);
  EXPECT_NE(ports.str().find("\"bravo\":\"127.0.0.1:46789\""), std::string::npos) << ports.str();
  EXPECT_NE(ports.str().find((folder_ / "arm_can").string()), std::string::npos);
  EXPECT_NE(ports.str().find("\"dvl\":{\"pty\":\"/dev/pts/"), std::string::npos) << ports.str();
}

// Our drivers (NavSensorSuite over the pty links) on the emulator's clock:
// each sample comes back stamped with its measurement time, which lies on
// its sensor's sampling grid, up to one emulator tick late.
TEST_F(EmulatedVehicleTest, TheNavigationSensorsReachOurDriversWithTheirMeasurementTimes) {
  const ConfigNode hw = ConfigNode::parse(hardware(), "hw.yaml");
  EmulatedVehicle vehicle(hw, sim::testing::model(), simulator_, navigation_);
  std::vector<drivers::SerialPort*> ports;
  ManualClock clock;
  drivers::NavSensorSuite suite(
      drivers::navigationSensorsOnHardware(navigation_, hw), clock,
      [&](const drivers::ByteTransportConfig& c) -> std::unique_ptr<drivers::ByteTransport> {
        auto port = std::make_unique<drivers::SerialPort>(c.device, c.baud);
        ports.push_back(port.get());
        return port;
      });
  suite.start(0.0);
  std::uint64_t written = 0;
  std::uint64_t read = 0;
  drivers::ImuQueue imu;
  drivers::AidingQueue aiding;
  constexpr double kTick = 0.01;
  int dvl = 0, depth = 0;
  for (int i = 0; i < 200; ++i) {
    const double now = simulator_.clock().now();
    clock.set(now);
    for (drivers::Device* d : simulator_.devices()) {
      d->update(now);
    }
    vehicle.update(now);
    written = 0;
    for (const auto& device : vehicle.devices()) {
      if (const auto* sensor =
              dynamic_cast<const drivers::emulators::NavSensorEmulator*>(device.get())) {
        written += sensor->streamStats().bytes;
      }
    }
    // Everything written this tick is read in this tick (bounded wait).
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    imu.clear();
    aiding.clear();
    do {
      suite.poll(now, imu, aiding);
      read = 0;
      for (const drivers::SerialPort* port : ports) {
        read += port->stats().bytes_read;
      }
      sched_yield();
    } while (read < written && std::chrono::steady_clock::now() < deadline);
    ASSERT_EQ(read, written);
    for (std::size_t k = 0; k < aiding.size(); ++k) {
      if (const auto* d = std::get_if<navigation::DvlSample>(&aiding[k])) {
        const double late = d->stamp - std::floor(d->stamp * 8.0 + 1e-6) / 8.0;  // [SCN] 8 Hz
        EXPECT_GE(late, -1e-9);
        EXPECT_LT(late, kTick + 1e-9);
        EXPECT_TRUE(d->bottom_lock);
        ++dvl;
      } else if (const auto* p = std::get_if<navigation::DepthSample>(&aiding[k])) {
        const double late = p->stamp - std::floor(p->stamp * 5.0 + 1e-6) / 5.0;  // [SCN] 5 Hz
        EXPECT_GE(late, -1e-9);
        EXPECT_LT(late, kTick + 1e-9);
        EXPECT_NEAR(p->depth, 2.2 - 0.42, 0.1);  // the scenario's start, the sensor's mount
        ++depth;
      }
    }
    vehicle.push();
    simulator_.step(kTick);
  }
  EXPECT_NEAR(dvl, 16, 1);  // 2 s at 8 Hz
  EXPECT_NEAR(depth, 10, 1);
  EXPECT_GT(written, 0U);
}

TEST_F(EmulatedVehicleTest, ASerialBravoGetsAPseudoTerminalAtItsDevicePath) {
  const std::string serial = (folder_ / "bravo_tty").string();
  const std::string yaml =
      std::regex_replace(hardware(), std::regex("transport: \\{type: udp[^}]*\\}"),
                         "transport: {type: serial, device: " + serial + ", baud: 115200}");
  ASSERT_NE(yaml.find("type: serial"), std::string::npos);
  EmulatedVehicle vehicle(ConfigNode::parse(yaml, "hw.yaml"), sim::testing::model(), simulator_,
                          navigation_);
  ASSERT_TRUE(std::filesystem::is_symlink(serial));
  std::ostringstream ports;
  vehicle.writePorts(ports);
  EXPECT_NE(ports.str().find("\"bravo\":\"" + std::filesystem::read_symlink(serial).string()),
            std::string::npos)
      << ports.str();
}

TEST_F(EmulatedVehicleTest, ATickRunsWithoutADriverAndAllocatesNothing) {
  EmulatedVehicle vehicle(ConfigNode::parse(hardware(), "hw.yaml"), sim::testing::model(),
                          simulator_, navigation_);
  vehicle.update(0.01);  // the first tick boots the drives
  vehicle.push();
  // Navigation samples and CP readings waiting for the ticks below.
  simulator_.step(0.5);
  for (drivers::Device* d : simulator_.devices()) {
    d->update(simulator_.clock().now());
  }
  uvms::testing::AllocationCounter allocations;
  for (int i = 2; i <= 50; ++i) {
    vehicle.update(0.01 * i);
    vehicle.push();
  }
  EXPECT_EQ(allocations.count(), 0U);
  for (const auto& device : vehicle.devices()) {
    EXPECT_EQ(device->stats().received, 0U) << device->name();
  }
  // The drives' boot-up and the ESCs' status went out to nobody, and so did
  // the navigation sensors' samples and the meter's reading.
  EXPECT_GT(vehicle.devices().front()->stats().sent, 0U);
  for (const auto& device : vehicle.devices()) {
    const std::string name = device->name();
    if (name == "imu" || name == "dvl" || name == "ahrs" || name == "depth" || name == "cp_meter") {
      EXPECT_GT(device->stats().sent, 0U) << name;
    }
  }
}

TEST_F(EmulatedVehicleTest, FilesItCannotServeAreRefusedNamingTheKey) {
  expectError("can_buses:\n  vehicle: {type: socketcan, interface: can0}\n",
              "the emulator serves CAN buses as slcan");
  expectError(
      "thrusters:\n  bus: nowhere\n  node_id: 100\n  status_timeout: 0.3\n"
      "  escs: [{esc_index: 0}]\n",
      "no CAN bus 'nowhere'");
  expectError("can_buses:\n  vehicle: {type: slcan, device: " + (folder_ / "v").string() +
                  "}\nthrusters:\n  bus: vehicle\n  node_id: 100\n  status_timeout: 0.3\n"
                  "  escs: [{esc_index: 0}, {esc_index: 1}]\n",
              "the plant has 6 thrusters, the file lists 2 ESCs");
  expectError("sonar: {}\n", "sonar");
  expectError(
      "navigation_sensors:\n  dvl: {type: udp, address: 10.0.0.2, port: 5000, "
      "local_port: 5001}\n",
      "the emulator sends from 127.0.0.1");
  expectError("navigation_sensors:\n  dvl: {type: udp, address: 127.0.0.1, port: 5000}\n",
              "navigation_sensors.dvl: the emulator sends to the driver's local_port");
  expectError(
      "cp_meter:\n  transport: {type: udp, address: 127.0.0.1, port: 5000}\n"
      "  reference_electrode: Ag/AgCl/seawater\n"
      "  line: {address: --XDR, fields: [U, '{potential}', V, CP], unit: V}\n"
      "  watchdog_timeout: 2.0\n  start_timeout: 5.0\n",
      "cp_meter.transport: the emulator sends to the driver's local_port");
  expectError("navigation_sensors:\n  sonar: {type: serial, device: /tmp/x}\n",
              "unknown key 'sonar'");
  const ConfigNode ins = ConfigNode::parse(
      "ins: {transport: {type: serial, device: /dev/ttyINS}, format: nmea, latency: 0.01, "
      "origin: {latitude: 41.98, longitude: 2.82}, timeout: 1.0}\n"
      "dvl: {transport: {type: serial, device: /dev/ttyDVL}, format: pd6, latency: 0.05, "
      "beam_angle: 25.0}\n",
      "navigation.yaml");
  expectError("navigation_sensors:\n  ins: {type: serial, device: /tmp/x}\n", ins,
              "no INS solution");
  try {
    EmulatedVehicle vehicle(
        ConfigNode::parse("navigation_sensors:\n  dvl: {type: serial, device: /tmp/x}\n",
                          "hw.yaml"),
        sim::testing::model(), simulator_, ins);
    FAIL() << "accepted a PD6 DVL";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("navigation.yaml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("as PD0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace uvms::apps
