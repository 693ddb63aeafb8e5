// A seam for the navigation interop tests: exposes our NMEA and PD0 codecs
// to Python peers (pynmea2, dolfyn) on the command line.
//
//   nav_codec_tool nmea-decode FILE   -> one JSON line per decoded sentence, then counters
//   nav_codec_tool nmea-encode FILE   -> sentences from "kind values..." lines, to stdout
//   nav_codec_tool pd0-decode FILE    -> one JSON line per ensemble, then counters
//   nav_codec_tool record SAMPLES CONFIG OUT
//                                     -> a navigation recording of typed samples
//                                        (NavSampleRecorder, CONFIG's `sensors:`)
//
// FILE is read whole and fed to the streaming parsers in 7-byte chunks, so
// the reassembly path is what the peers check.

#include <array>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "drivers/nav/nav_sample_recorder.hpp"
#include "drivers/nav/nav_sensor_config.hpp"
#include "drivers/nav/nmea_framer.hpp"
#include "drivers/nav/nmea_messages.hpp"
#include "drivers/nav/pd0.hpp"
#include "drivers/nav/stream_loops.hpp"
#include "libuvms/config/config_node.hpp"
#include "libuvms/navigation/sensor_mount.hpp"

namespace {

using namespace uvms::drivers;

constexpr std::size_t kChunk = 7;

std::vector<std::uint8_t> readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error("cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  return {s.begin(), s.end()};
}

void printAttitude(const char* kind, const NmeaAttitude& a) {
  std::printf(
      "{\"kind\": \"%s\", \"roll\": %.17g, \"pitch\": %.17g, \"heading\": %.17g, \"heave\": %.17g, "
      "\"roll_sd\": %.17g, \"pitch_sd\": %.17g, \"heading_sd\": %.17g}\n",
      kind, a.roll_deg, a.pitch_deg, a.heading_deg, a.heave, a.roll_sd, a.pitch_sd, a.heading_sd);
}

void printSentence(const NmeaSentence& s) {
  const auto fail = [&](NmeaDecode r) {
    std::printf("{\"kind\": \"error\", \"address\": \"%.*s\", \"result\": \"%s\"}\n",
                static_cast<int>(s.address.size()), s.address.data(),
                r == NmeaDecode::kNoFix ? "no_fix" : "malformed");
  };
  switch (nmeaKind(s)) {
    case NmeaKind::kHdt: {
      NmeaHeading h;
      if (const auto r = decodeHdt(s, h); r != NmeaDecode::kOk)
        return fail(r);
      std::printf("{\"kind\": \"hdt\", \"heading\": %.17g}\n", h.heading_deg);
      return;
    }
    case NmeaKind::kGga: {
      NmeaGga g;
      if (const auto r = decodeGga(s, g); r != NmeaDecode::kOk)
        return fail(r);
      std::printf(
          "{\"kind\": \"gga\", \"utc\": %.17g, \"latitude\": %.17g, \"longitude\": %.17g, "
          "\"quality\": %d, \"satellites\": %d, \"hdop\": %.17g, \"altitude\": %.17g}\n",
          g.utc_seconds, g.latitude_deg, g.longitude_deg, g.quality, g.satellites, g.hdop,
          g.altitude);
      return;
    }
    case NmeaKind::kRmc: {
      NmeaRmc m;
      if (const auto r = decodeRmc(s, m); r != NmeaDecode::kOk)
        return fail(r);
      std::printf(
          "{\"kind\": \"rmc\", \"utc\": %.17g, \"latitude\": %.17g, \"longitude\": %.17g, "
          "\"speed_knots\": %.17g, \"course\": %.17g}\n",
          m.utc_seconds, m.latitude_deg, m.longitude_deg, m.speed_knots, m.course_deg);
      return;
    }
    case NmeaKind::kDpt: {
      NmeaDepth d;
      if (const auto r = decodeDpt(s, d); r != NmeaDecode::kOk)
        return fail(r);
      std::printf("{\"kind\": \"dpt\", \"depth\": %.17g, \"offset\": %.17g}\n", d.depth, d.offset);
      return;
    }
    case NmeaKind::kXdr: {
      NmeaPressure p;
      if (const auto r = decodeXdrPressure(s, p); r != NmeaDecode::kOk)
        return fail(r);
      std::printf("{\"kind\": \"xdr\", \"pascal\": %.17g}\n", p.pascal);
      return;
    }
    case NmeaKind::kPashr:
    case NmeaKind::kPrdid:
    case NmeaKind::kPsxn23: {
      NmeaAttitude a;
      if (const auto r = decodeAttitude(s, a); r != NmeaDecode::kOk)
        return fail(r);
      const NmeaKind kind = nmeaKind(s);
      printAttitude(kind == NmeaKind::kPashr   ? "pashr"
                    : kind == NmeaKind::kPrdid ? "prdid"
                                               : "psxn23",
                    a);
      return;
    }
    case NmeaKind::kPsxn24: {
      NmeaRates m;
      if (const auto r = decodePsxn24(s, m); r != NmeaDecode::kOk)
        return fail(r);
      std::printf(
          "{\"kind\": \"psxn24\", \"roll_rate\": %.17g, \"pitch_rate\": %.17g, \"yaw_rate\": "
          "%.17g, "
          "\"vertical_velocity\": %.17g}\n",
          m.roll_rate_deg_s, m.pitch_rate_deg_s, m.yaw_rate_deg_s, m.vertical_velocity);
      return;
    }
    case NmeaKind::kVnymr: {
      NmeaVnymr m;
      if (const auto r = decodeVnymr(s, m); r != NmeaDecode::kOk)
        return fail(r);
      const auto& g = m.magnetic;
      const auto& a = m.acceleration;
      const auto& w = m.angular_rate;
      std::printf(
          "{\"kind\": \"vnymr\", \"yaw\": %.17g, \"pitch\": %.17g, \"roll\": %.17g, "
          "\"magnetic\": [%.17g, %.17g, %.17g], \"acceleration\": [%.17g, %.17g, %.17g], "
          "\"angular_rate\": [%.17g, %.17g, %.17g]}\n",
          m.yaw_deg, m.pitch_deg, m.roll_deg, g[0], g[1], g[2], a[0], a[1], a[2], w[0], w[1], w[2]);
      return;
    }
    case NmeaKind::kUnknown:
      std::printf("{\"kind\": \"unknown\"}\n");
      return;
  }
}

int nmeaDecode(const std::string& path) {
  const std::vector<std::uint8_t> bytes = readFile(path);
  NmeaFramer framer;
  for (std::size_t at = 0; at < bytes.size(); at += kChunk) {
    const std::size_t n = std::min(kChunk, bytes.size() - at);
    forEachRecord<NmeaSentence>(framer, bytes.data() + at, n, printSentence);
  }
  const auto& r = framer.rejects();
  std::printf(
      "{\"kind\": \"counters\", \"sentences\": %llu, \"no_checksum\": %llu, \"bad_checksum\": "
      "%llu, \"too_long\": %llu, \"garbage\": %llu}\n",
      static_cast<unsigned long long>(framer.sentences()),
      static_cast<unsigned long long>(r[static_cast<int>(NmeaReject::kNoChecksum)]),
      static_cast<unsigned long long>(r[static_cast<int>(NmeaReject::kBadChecksum)]),
      static_cast<unsigned long long>(r[static_cast<int>(NmeaReject::kTooLong)]),
      static_cast<unsigned long long>(r[static_cast<int>(NmeaReject::kGarbage)]));
  return 0;
}

// Lines "kind v1 v2 ..." with the fields of the kind's struct, in order.
int nmeaEncode(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::array<char, 200> buffer{};
  while (std::getline(in, line)) {
    std::istringstream f(line);
    std::string kind;
    f >> kind;
    std::size_t n = 0;
    if (kind == "hdt") {
      NmeaHeading h;
      f >> h.heading_deg;
      n = encodeHdt(buffer.data(), buffer.size(), "HE", h);
    } else if (kind == "gga") {
      NmeaGga g;
      f >> g.utc_seconds >> g.latitude_deg >> g.longitude_deg >> g.quality >> g.satellites >>
          g.hdop >> g.altitude;
      n = encodeGga(buffer.data(), buffer.size(), "GP", g);
    } else if (kind == "rmc") {
      NmeaRmc m;
      f >> m.utc_seconds >> m.latitude_deg >> m.longitude_deg >> m.speed_knots >> m.course_deg;
      n = encodeRmc(buffer.data(), buffer.size(), "GP", m);
    } else if (kind == "dpt") {
      NmeaDepth d;
      f >> d.depth >> d.offset;
      n = encodeDpt(buffer.data(), buffer.size(), "SD", d);
    } else if (kind == "xdr") {
      NmeaPressure p;
      f >> p.pascal;
      n = encodeXdrPressure(buffer.data(), buffer.size(), "YX", p);
    } else if (kind == "pashr" || kind == "prdid") {
      NmeaAttitude a;
      double utc = 0.0;
      f >> utc >> a.roll_deg >> a.pitch_deg >> a.heading_deg >> a.heave >> a.roll_sd >>
          a.pitch_sd >> a.heading_sd;
      n = kind == "pashr" ? encodePashr(buffer.data(), buffer.size(), utc, a)
                          : encodePrdid(buffer.data(), buffer.size(), a);
    }
    if (!f || n == 0) {
      std::cerr << "cannot encode: " << line << "\n";
      return 1;
    }
    std::fwrite(buffer.data(), 1, n, stdout);
  }
  return 0;
}

int pd0Decode(const std::string& path) {
  const std::vector<std::uint8_t> bytes = readFile(path);
  Pd0Framer framer;
  Pd0Ensemble e;
  const auto print = [](const Pd0Ensemble& x) {
    const auto& b = x.bottom;
    const auto& v = x.variable;
    std::printf(
        "{\"ensemble\": %u, \"coordinates\": %d, \"beam_angle\": %.17g, \"beams\": %d, "
        "\"firmware\": [%d, %d], \"heading\": %.17g, \"pitch\": %.17g, \"roll\": %.17g, "
        "\"depth\": %.17g, \"temperature\": %.17g, \"sound_speed\": %.17g, \"pressure_pa\": %.17g, "
        "\"rtc\": [%d, %d, %d, %d, %d, %d, %d], \"has_bottom\": %s, "
        "\"range\": [%.17g, %.17g, %.17g, %.17g], "
        "\"velocity\": [%s, %s, %s, %s], \"correlation\": [%d, %d, %d, %d], "
        "\"percent_good\": [%d, %d, %d, %d], \"skipped\": %d}\n",
        v.ensemble_number, static_cast<int>(x.fixed.coordinates()), x.fixed.beam_angle_deg,
        x.fixed.beams, x.fixed.firmware_version, x.fixed.firmware_revision, v.heading_deg,
        v.pitch_deg, v.roll_deg, v.depth, v.temperature_c, v.sound_speed, v.pressure_pa, v.rtc[0],
        v.rtc[1], v.rtc[2], v.rtc[3], v.rtc[4], v.rtc[5], v.rtc[6], x.has_bottom ? "true" : "false",
        b.range[0], b.range[1], b.range[2], b.range[3],
        b.valid[0] ? std::to_string(b.velocity[0]).c_str() : "null",
        b.valid[1] ? std::to_string(b.velocity[1]).c_str() : "null",
        b.valid[2] ? std::to_string(b.velocity[2]).c_str() : "null",
        b.valid[3] ? std::to_string(b.velocity[3]).c_str() : "null", b.correlation[0],
        b.correlation[1], b.correlation[2], b.correlation[3], b.percent_good[0], b.percent_good[1],
        b.percent_good[2], b.percent_good[3], x.skipped_types);
  };
  for (std::size_t at = 0; at < bytes.size(); at += kChunk) {
    const std::size_t n = std::min(kChunk, bytes.size() - at);
    std::size_t used = 0;
    while (used < n) {
      used += framer.feed(bytes.data() + at + used, n - used);
      while (framer.next(e))
        print(e);
    }
  }
  const auto& r = framer.rejects();
  std::printf(
      "{\"counters\": true, \"ensembles\": %llu, \"bad_checksum\": %llu, \"bad_length\": %llu, "
      "\"garbage_bytes\": %llu}\n",
      static_cast<unsigned long long>(framer.ensembles()),
      static_cast<unsigned long long>(r[static_cast<int>(Pd0Reject::kBadChecksum)]),
      static_cast<unsigned long long>(r[static_cast<int>(Pd0Reject::kBadLength)]),
      static_cast<unsigned long long>(r[static_cast<int>(Pd0Reject::kGarbageBytes)]));
  return 0;
}

Eigen::Quaterniond fromRpy(double roll, double pitch, double yaw) {
  return Eigen::Quaterniond(uvms::navigation::rotationFromRpy(roll, pitch, yaw));
}

// Lines "kind receive_time values...", SI units and radians:
//   imu T wx wy wz fx fy fz roll pitch yaw     attitude T roll pitch yaw
//   heading T h     depth T d     dvl T vx vy vz lock altitude     fix T north east sd
int record(const std::string& samples, const std::string& config, const std::string& out) {
  namespace nav = uvms::navigation;
  const NavSensorsConfig sensors =
      NavSensorsConfig::fromConfig(uvms::ConfigNode::loadFile(config)["sensors"]);
  NavSampleRecorder recorder(out, sensors);
  std::ifstream in(samples);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream f(line);
    std::string kind;
    double t = 0.0;
    f >> kind >> t;
    bool ok = false;
    if (kind == "imu") {
      nav::ImuSample imu;
      double r = 0, p = 0, y = 0;
      f >> imu.angular_velocity.x() >> imu.angular_velocity.y() >> imu.angular_velocity.z() >>
          imu.specific_force.x() >> imu.specific_force.y() >> imu.specific_force.z() >> r >> p >> y;
      ok = f && recorder.recordImu(t, imu, {t, fromRpy(r, p, y)});
    } else if (kind == "attitude") {
      double r = 0, p = 0, y = 0;
      f >> r >> p >> y;
      ok = f && recorder.recordAiding(t, nav::AttitudeSample{t, fromRpy(r, p, y)});
    } else if (kind == "heading") {
      nav::HeadingSample h{t, 0.0};
      f >> h.heading;
      ok = f && recorder.recordAiding(t, h);
    } else if (kind == "depth") {
      nav::DepthSample d{t, 0.0};
      f >> d.depth;
      ok = f && recorder.recordAiding(t, d);
    } else if (kind == "dvl") {
      nav::DvlSample d;
      d.stamp = t;
      int lock = 0;
      f >> d.velocity.x() >> d.velocity.y() >> d.velocity.z() >> lock >> d.altitude;
      d.bottom_lock = lock != 0;
      ok = f && recorder.recordAiding(t, d);
    } else if (kind == "fix") {
      nav::PositionFixSample x;
      x.stamp = t;
      double sd = 0.0;
      f >> x.position.x() >> x.position.y() >> sd;
      x.stddev = Eigen::Vector3d::Constant(sd);
      ok = f && recorder.recordAiding(t, x);
    }
    if (!ok) {
      std::cerr << "cannot record: " << line << "\n";
      return 1;
    }
  }
  return recorder.flush() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.size() == 2 && args[0] == "nmea-decode")
      return nmeaDecode(args[1]);
    if (args.size() == 2 && args[0] == "nmea-encode")
      return nmeaEncode(args[1]);
    if (args.size() == 2 && args[0] == "pd0-decode")
      return pd0Decode(args[1]);
    if (args.size() == 4 && args[0] == "record")
      return record(args[1], args[2], args[3]);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  std::cerr << "usage: nav_codec_tool nmea-decode|nmea-encode|pd0-decode FILE\n"
               "       nav_codec_tool record SAMPLES CONFIG OUT\n";
  return 2;
}
