// A seam for the emulator's interop test: the vehicle's navigation on the
// wires of a hardware file, on the command line. navigation.yaml's sensors
// rewired by the file (navigationSensorsOnHardware), the real drivers
// (NavSensorSuite over serial ports or UDP) and the navigation device
// (FilteredNavigation, the filter the mission flies on), polled at 100 Hz on
// the steady clock for SECONDS:
//
//   nav_wire_tool HARDWARE NAVIGATION SECONDS
//       -> one JSON object: the device's state and reason, when it first was
//          ok, the last estimate (position, roll/pitch/heading, body
//          velocity), every stream's driver counters and every sensor
//          link's state (the device's sensors()).

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <thread>

#include "apps/common/steady_clock.hpp"
#include "drivers/hardware/navigation_wiring.hpp"
#include "drivers/nav/filtered_navigation.hpp"
#include "drivers/nav/nav_sensor_suite.hpp"
#include "libuvms/navigation/sensor_mount.hpp"

namespace {

using namespace uvms::drivers;

int run(const std::string& hardware, const std::string& navigation_file, double seconds) {
  const uvms::ConfigNode navigation = uvms::ConfigNode::loadFile(navigation_file);
  const NavSensorsConfig sensors =
      navigationSensorsOnHardware(navigation["sensors"], uvms::ConfigNode::loadFile(hardware));
  uvms::apps::SteadyClock clock;
  NavSensorSuite suite(sensors, clock);
  FilteredNavigation device(suite, navigation);
  device.start(clock.now());
  double ok_at = -1.0;
  while (clock.now() < seconds) {
    device.update(clock.now());
    if (ok_at < 0.0 && device.health().state == DeviceState::kOk) {
      ok_at = clock.now();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const NavigationSample& s = device.sample();
  const Eigen::Vector3d rpy = uvms::navigation::rpyFromRotation(s.orientation.toRotationMatrix());
  std::printf(
      "{\"state\": \"%s\", \"reason\": \"%s\", \"ok_at\": %.3f, \"stamp\": %.3f, "
      "\"position\": [%.4f, %.4f, %.4f], \"rpy\": [%.5f, %.5f, %.5f], "
      "\"velocity\": [%.4f, %.4f, %.4f], \"missing_aiding\": %u, \"streams\": {",
      toString(device.health().state), device.health().reason ? device.health().reason : "", ok_at,
      s.stamp, s.position.x(), s.position.y(), s.position.z(), rpy.x(), rpy.y(), rpy.z(),
      s.linear_velocity.x(), s.linear_velocity.y(), s.linear_velocity.z(), s.missing_aiding);
  bool first = true;
  for (int i = 0; i < kNavStreamCount; ++i) {
    const auto stream = static_cast<NavStream>(i);
    if (!suite.configured(stream)) {
      continue;
    }
    std::printf("%s\"%s\": {", first ? "" : ", ", navStreamName(stream));
    first = false;
    const NavCounters counters = suite.counters(stream);
    for (std::size_t k = 0; k < counters.size; ++k) {
      std::printf("%s\"%s\": %llu", k == 0 ? "" : ", ", counters.items[k].name,
                  static_cast<unsigned long long>(counters.items[k].value));
    }
    std::printf("}");
  }
  std::printf("}, \"sensors\": {");
  first = true;
  for (const Device* link : device.sensors()) {
    std::printf("%s\"%s\": \"%s\"", first ? "" : ", ", link->name(),
                toString(link->health().state));
    first = false;
  }
  std::printf("}}\n");
  device.stop();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: nav_wire_tool HARDWARE NAVIGATION SECONDS\n";
    return 2;
  }
  try {
    return run(argv[1], argv[2], std::stod(argv[3]));
  } catch (const std::exception& e) {
    std::cerr << "nav_wire_tool: " << e.what() << '\n';
    return 1;
  }
}
