// EmulatedVehicle: what a hardware YAML turns into (devices, fault targets,
// wires), and the files it refuses, with the key that is wrong.

#include "apps/uvms_emulator/emulated_vehicle.hpp"

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/drivers/sim/sim_test_support.hpp"
#include "tests/support/allocation_counter.hpp"

namespace uvms::apps {
namespace {

namespace sim = drivers::sim;

class EmulatedVehicleTest : public ::testing::Test {
 protected:
  EmulatedVehicleTest()
      : folder_(std::filesystem::temp_directory_path() / "uvms_emulated_vehicle_test"),
        simulator_(sim::testing::model(), sim::testing::defaultPlant(),
                   sim::testing::quietScenario()) {
    std::filesystem::remove_all(folder_);
  }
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
    try {
      EmulatedVehicle vehicle(ConfigNode::parse(yaml, "hw.yaml"), sim::testing::model(),
                              simulator_);
      FAIL() << "accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("hw.yaml:"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  }

  std::filesystem::path folder_;
  sim::Simulator simulator_;
};

TEST_F(EmulatedVehicleTest, EveryDeviceOfTheFileIsEmulatedAndNamed) {
  EmulatedVehicle vehicle(ConfigNode::parse(hardware(), "hw.yaml"), sim::testing::model(),
                          simulator_);
  std::vector<std::string> names;
  for (const auto& device : vehicle.devices()) {
    names.emplace_back(device->name());
  }
  EXPECT_EQ(names, (std::vector<std::string>{"esc0", "esc1", "esc2", "esc3", "esc4", "esc5",
                                             "drive1", "drive2", "drive3", "drive4", "drive5",
                                             "bravo", "bravo_ft"}));
  const auto& targets = vehicle.faultTargets();
  EXPECT_EQ(targets.at("bus:vehicle").size(), 6U);
  EXPECT_EQ(targets.at("bus:arm").size(), 5U);
  EXPECT_EQ(targets.at("all").size(), 13U);
  EXPECT_EQ(targets.count("bus:bravo"), 0U);
  // The links a driver opens point at the ptys.
  for (const char* bus : {"vehicle_can", "arm_can"}) {
    const auto link = folder_ / bus;
    ASSERT_TRUE(std::filesystem::is_symlink(link)) << link;
    EXPECT_EQ(std::filesystem::read_symlink(link).string().rfind("/dev/pts/", 0), 0U);
  }
  std::ostringstream ports;
  vehicle.writePorts(ports);
  EXPECT_NE(ports.str().find("\"bravo\":\"127.0.0.1:46789\""), std::string::npos) << ports.str();
  EXPECT_NE(ports.str().find((folder_ / "arm_can").string()), std::string::npos);
}

TEST_F(EmulatedVehicleTest, ASerialBravoGetsAPseudoTerminalAtItsDevicePath) {
  const std::string serial = (folder_ / "bravo_tty").string();
  const std::string yaml =
      std::regex_replace(hardware(), std::regex("transport: \\{type: udp[^}]*\\}"),
                         "transport: {type: serial, device: " + serial + ", baud: 115200}");
  ASSERT_NE(yaml.find("type: serial"), std::string::npos);
  EmulatedVehicle vehicle(ConfigNode::parse(yaml, "hw.yaml"), sim::testing::model(), simulator_);
  ASSERT_TRUE(std::filesystem::is_symlink(serial));
  std::ostringstream ports;
  vehicle.writePorts(ports);
  EXPECT_NE(ports.str().find("\"bravo\":\"" + std::filesystem::read_symlink(serial).string()),
            std::string::npos)
      << ports.str();
}

TEST_F(EmulatedVehicleTest, ATickRunsWithoutADriverAndAllocatesNothing) {
  EmulatedVehicle vehicle(ConfigNode::parse(hardware(), "hw.yaml"), sim::testing::model(),
                          simulator_);
  vehicle.update(0.01);  // the first tick boots the drives
  vehicle.push();
  uvms::testing::AllocationCounter allocations;
  for (int i = 2; i <= 50; ++i) {
    vehicle.update(0.01 * i);
    vehicle.push();
  }
  EXPECT_EQ(allocations.count(), 0U);
  for (const auto& device : vehicle.devices()) {
    EXPECT_EQ(device->stats().received, 0U) << device->name();
  }
  // The drives' boot-up and the ESCs' status went out to nobody.
  EXPECT_GT(vehicle.devices().front()->stats().sent, 0U);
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
}

}  // namespace
}  // namespace uvms::apps
