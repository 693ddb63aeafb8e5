#include "apps/uvms_mission/hardware_world.hpp"

#include <string>
#include <utility>
#include <vector>

#include "drivers/camera/camera_source_config.hpp"
#include "drivers/camera/open_camera.hpp"
#include "drivers/hardware/navigation_wiring.hpp"

namespace uvms::apps {
namespace {

/// The hardware file's sections the survey cannot fly without.
const ConfigNode& requireDevices(const ConfigNode& hardware) {
  for (const char* section : {"bravo", "thrusters", "eca_arm", "eca_piston", "cp_meter"}) {
    if (!hardware.has(section)) {
      throw ConfigError(hardware.where() + ": the mission needs the '" + std::string(section) +
                        "' section (a bench file may leave it out for uvms_hw, not for a mission)");
    }
  }
  if (!hardware["bravo"].has("ft_sensor")) {
    throw ConfigError(hardware["bravo"].where() +
                      ": the mission needs the Bravo's 'ft_sensor' (the probe's force)");
  }
  return hardware;
}

/// Sums a navigation stream's reject counters: every counter but those of
/// accepted or deliberately ignored input.
double navigationRejects(const drivers::NavCounters& counters) {
  double rejected = 0.0;
  for (std::size_t i = 0; i < counters.size; ++i) {
    const std::string name = counters.items[i].name;
    if (name != "samples" && name != "sentences" && name != "ensembles" && name != "ignored" &&
        name != "no_fix" && name != "no_bottom_track") {
      rejected += static_cast<double>(counters.items[i].value);
    }
  }
  return rejected;
}

double counter(const drivers::NavCounters& counters, const std::string& name) {
  for (std::size_t i = 0; i < counters.size; ++i) {
    if (name == counters.items[i].name) {
      return static_cast<double>(counters.items[i].value);
    }
  }
  return 0.0;
}

/// The count of samples the stream's driver delivered (null: not configured).
const std::uint64_t* deliveredSamples(const drivers::NavSensorSuite& sensors,
                                      drivers::NavStream stream) {
  switch (stream) {
    case drivers::NavStream::kImu:
      return sensors.imu() != nullptr ? &sensors.imu()->stats().samples : nullptr;
    case drivers::NavStream::kDvl:
      return sensors.dvl() != nullptr ? &sensors.dvl()->stats().samples : nullptr;
    case drivers::NavStream::kAhrs:
      return sensors.ahrs() != nullptr ? &sensors.ahrs()->stats().samples : nullptr;
    case drivers::NavStream::kGps:
      return sensors.gps() != nullptr ? &sensors.gps()->stats().samples : nullptr;
    case drivers::NavStream::kDepth:
      return sensors.depth() != nullptr ? &sensors.depth()->stats().samples : nullptr;
    case drivers::NavStream::kCount:
      break;
  }
  return nullptr;
}

}  // namespace

HardwareWorld::HardwareWorld(const ConfigNode& hardware, const mission::RuntimeConfig& config,
                             const mission::LocalizerConfig& localizer, const SteadyClock& clock,
                             PeriodicTimer& timer, TickOverrunLog& overruns)
    : clock_(clock),
      model_(buildModel(config.urdf, config.model)),
      bravo_supervisor_(startBravoDeathSupervisor(hardware, model_, "uvms_mission")),
      hw_(drivers::openVehicleHardware(requireDevices(hardware), model_)),
      sensors_(drivers::navigationSensorsOnHardware(config.navigation["sensors"], hardware), clock),
      navigation_(sensors_, config.navigation),
      camera_(drivers::openCamera(
          drivers::selectCameraSource(hardware, config.camera),
          cv::Size(localizer.camera.model.width, localizer.camera.model.height), clock)),
      localizer_(std::make_unique<mission::ThreadedStructureLocalizer>(
          localizer, *camera_,
          drivers::loadCameraSourceConfig(drivers::selectCameraSource(hardware, config.camera))
              .frame_timeout,
          clock)),
      driver_(clock, timer, overruns),
      thruster_bus_(hardware["thrusters"]["bus"].as<std::string>()),
      arm_bus_(hardware["eca_arm"]["bus"].as<std::string>()),
      piston_bus_(hardware["eca_piston"]["bus"].as<std::string>()) {
  devices_.joints = {hw_.eca_arm.get(), hw_.bravo.get(), hw_.eca_piston.get()};
  devices_.thrusters = hw_.thrusters.get();
  devices_.ft = hw_.bravo_ft.get();
  devices_.navigation = &navigation_;
  devices_.cp_meter = hw_.cp_meter.get();
}

void HardwareWorld::observe(mission::MissionLoop& loop, const mission::VehicleRuntime& /*runtime*/,
                            const mission::MissionProgress& /*progress*/) {
  std::vector<LinkMonitor::Source> sources;
  for (const drivers::Device* device : hw_.devices()) {
    sources.push_back({device->name(), device, nullptr});
  }
  for (int i = 0; i < drivers::kNavStreamCount; ++i) {
    const auto stream = static_cast<drivers::NavStream>(i);
    if (const std::uint64_t* samples = deliveredSamples(sensors_, stream)) {
      sources.push_back({drivers::navStreamName(stream), nullptr, samples});
    }
  }
  links_ = std::make_unique<LinkMonitor>(std::move(sources));
  loop.addObserver(*links_);
}

void HardwareWorld::record(const mission::VehicleRuntime& runtime, MissionSummary& summary) {
  summary.world = "hardware";
  // No truth here: the navigation's depth (the emulator or the vehicle's
  // own record is the judge of where it really ended).
  summary.final_depth = runtime.state().sensed.vehicle_pose.translation().z();
  summary.surfaced = summary.final_depth <= kSurfacedDepth;
  for (std::size_t i = 0; i < links_->size(); ++i) {
    LinkRecord link;
    links_->fill(i, link);
    summary.links.push_back(std::move(link));
  }
  fillLinkCounters(summary.links);
  if (const auto dropped = localizer_->droppedPoses(); dropped > 0) {
    summary.errors.push_back("the vision worker's pose queue dropped " + std::to_string(dropped) +
                             " pose(s)");
  }
  if (const auto refused = localizer_->refusedPoses(); refused > 0) {
    summary.errors.push_back("the vision worker refused " + std::to_string(refused) + " pose(s)");
  }
}

void HardwareWorld::fillLinkCounters(std::vector<LinkRecord>& links) const {
  const auto bus = [this](const std::string& name, LinkRecord& link) {
    const drivers::CanBus& can = *hw_.can_buses.at(name);
    link.wire = "CAN bus " + name + " (" + can.describe() + ")";
    return can.stats();
  };
  for (LinkRecord& link : links) {
    if (link.name == "bravo" || link.name == "bravo_ft") {
      const auto& parser = hw_.bravo_link->parserStats();
      const auto& transport = hw_.bravo_link->transport().stats();
      link.wire = std::string(hw_.bravo_link->transport().describe());
      if (link.name == "bravo") {
        link.packets = static_cast<double>(parser.packets);
        link.rejected = static_cast<double>(parser.rejected());
        link.foreign = static_cast<double>(transport.foreign_datagrams);
        link.dropped = static_cast<double>(transport.dropped_datagrams);
      } else {
        link.wire += " (the Bravo's link: its packets are counted there)";
      }
    } else if (link.name == "thrusters") {
      const drivers::CanBusStats stats = bus(thruster_bus_, link);
      const auto& reception = hw_.thrusters->receptionStats();
      link.packets = static_cast<double>(reception.transfers);
      link.rejected = static_cast<double>(reception.crc_errors + reception.sequence_errors +
                                          reception.oversize + stats.rx_malformed);
    } else if (link.name == hw_.eca_arm->name() || link.name == hw_.eca_piston->name()) {
      const drivers::CanBusStats stats =
          bus(link.name == hw_.eca_arm->name() ? arm_bus_ : piston_bus_, link);
      link.wire += ", frames of every drive on it";
      link.packets = static_cast<double>(stats.rx_frames);
      link.rejected = static_cast<double>(stats.rx_malformed + stats.rx_overflow);
    } else if (link.name == "cp_meter") {
      const drivers::CpMeterStats& stats = hw_.cp_meter->stats();
      link.wire = std::string(hw_.cp_transport->describe());
      link.packets = static_cast<double>(stats.readings);
      link.rejected = static_cast<double>(stats.wrong_layout + stats.bad_value);
    } else if (drivers::NavStream stream; drivers::parseNavStream(link.name, stream)) {
      const drivers::NavCounters counters = sensors_.counters(stream);
      link.wire = "navigation sensor " + link.name;
      link.packets = counter(counters, "samples");
      link.rejected = navigationRejects(counters);
    }
  }
}

}  // namespace uvms::apps
