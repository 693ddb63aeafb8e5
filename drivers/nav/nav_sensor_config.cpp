#include "drivers/nav/nav_sensor_config.hpp"

#include <utility>
#include <vector>

namespace uvms::drivers {

namespace {

struct FormatName {
  const char* name;
  NavFormat format;
};

// The formats a sensor kind speaks: an IMU $VNYMR, a DVL PD0 or PD6, every
// other sensor NMEA.
NavSensorConfig parseLink(const ConfigNode& node, std::vector<std::string> extra_keys,
                          std::initializer_list<FormatName> formats) {
  extra_keys.insert(extra_keys.end(), {"transport", "format", "latency"});
  node.expectOnly(extra_keys);
  NavSensorConfig link;
  link.transport = parseByteTransportConfig(node["transport"]);
  const std::string format = node.get<std::string>("format");
  std::string expected;
  bool found = false;
  for (const FormatName& f : formats) {
    expected += (expected.empty() ? "" : " or ") + std::string(f.name);
    if (format == f.name) {
      link.format = f.format;
      found = true;
    }
  }
  if (!found)
    node["format"].fail("expected " + expected);
  link.latency = node.getInRange("latency", 0.0, 1.0);
  return link;
}

constexpr std::initializer_list<FormatName> kNmea{{"nmea", NavFormat::kNmea}};

// The local NED frame's origin of GPS fixes and INS positions.
void parseOrigin(const ConfigNode& origin, NmeaDriverConfig& c) {
  origin.expectOnly({"latitude", "longitude"});
  c.origin_latitude = origin.getInRange("latitude", -90.0, 90.0);
  c.origin_longitude = origin.getInRange("longitude", -180.0, 180.0);
}

}  // namespace

const NavSensorConfig* NavSensorsConfig::link(NavStream stream) const noexcept {
  switch (stream) {
    case NavStream::kImu:
      return imu ? &imu->link : nullptr;
    case NavStream::kDvl:
      return dvl ? &dvl->link : nullptr;
    case NavStream::kAhrs:
      return ahrs ? &ahrs->link : nullptr;
    case NavStream::kGps:
      return gps ? &gps->link : nullptr;
    case NavStream::kDepth:
      return depth ? &depth->link : nullptr;
    case NavStream::kCount:
      break;
  }
  return nullptr;
}

NavSensorConfig* NavSensorsConfig::link(NavStream stream) noexcept {
  return const_cast<NavSensorConfig*>(std::as_const(*this).link(stream));
}

NavSensorsConfig NavSensorsConfig::fromConfig(const ConfigNode& node) {
  node.expectOnly({"imu", "dvl", "ahrs", "gps", "depth", "ins"});
  NavSensorsConfig c;
  if (const auto imu = node.optional("imu")) {
    ImuDriverConfig i;
    i.link = parseLink(*imu, {"attitude"}, {{"vnymr", NavFormat::kVnymr}});
    i.attitude = imu->get<bool>("attitude");
    c.imu = i;
  }
  if (const auto dvl = node.optional("dvl")) {
    DvlDriverConfig d;
    d.link = parseLink(*dvl, {"beam_angle"}, {{"pd0", NavFormat::kPd0}, {"pd6", NavFormat::kPd6}});
    d.beam_angle_deg = dvl->getInRange("beam_angle", 1.0, 45.0);
    c.dvl = d;
  }
  if (const auto ahrs = node.optional("ahrs")) {
    NmeaDriverConfig a;
    a.link = parseLink(*ahrs, {}, kNmea);
    c.ahrs = a;
  }
  if (const auto gps = node.optional("gps")) {
    NmeaDriverConfig g;
    g.link = parseLink(*gps, {"origin", "fix_stddev"}, kNmea);
    parseOrigin((*gps)["origin"], g);
    g.fix_stddev = gps->getInRange("fix_stddev", 1e-3, 1000.0);
    c.gps = g;
  }
  if (const auto depth = node.optional("depth")) {
    NmeaDriverConfig p;
    p.link = parseLink(*depth, {"water_density", "atmospheric_pressure"}, kNmea);
    p.water_density = depth->getInRange("water_density", 990.0, 1050.0);
    p.atmospheric_pressure = depth->getInRange("atmospheric_pressure", 8e4, 1.1e5);
    c.depth = p;
  }
  if (const auto ins = node.optional("ins")) {
    NmeaDriverConfig i;
    i.link = parseLink(*ins, {"origin", "timeout"}, kNmea);
    parseOrigin((*ins)["origin"], i);
    i.timeout = ins->getInRange("timeout", 1e-3, 60.0);
    c.ins = i;
  }
  return c;
}

}  // namespace uvms::drivers
