// End to end: a simulated dive's typed samples are written by
// NavSampleRecorder as a recording in the sensors' own formats, uvms_nav
// replays it through the drivers and the filter, and its estimates must be
// the ones the same samples give fed straight to the filter.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "drivers/nav/nav_sample_recorder.hpp"
#include "drivers/nav/nav_sensor_config.hpp"
#include "libuvms/config/config_node.hpp"
#include "libuvms/navigation/navigation_filter.hpp"
#include "libuvms/navigation/sensor_mount.hpp"
#include "tests/libuvms/navigation/simulated_dive.hpp"

namespace uvms {
namespace {

namespace fs = std::filesystem;
using navigation::AidingSample;

const std::string kConfig = std::string(UVMS_SOURCE_DIR) + "/apps/config/navigation.yaml";

struct Outcome {
  int status;
  std::string out;
  std::string err;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    out.push_back(line);
  return out;
}

// One sample of the dive, in the order the host received it.
struct Event {
  double receive_time = 0.0;
  bool is_imu = false;
  navigation::ImuSample imu;
  navigation::AttitudeSample unit_attitude;  // the IMU line's own attitude
  AidingSample aiding;
};

class UvmsNavTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = fs::path(::testing::TempDir()) /
                 ("uvms_nav_" +
                  std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }

  // The first `count` events as NavSampleRecorder writes them.
  fs::path record(const std::vector<Event>& events, std::size_t count) {
    const fs::path recording = directory_ / "dive.nav";
    drivers::NavSampleRecorder recorder(recording.string(), sensors_);
    for (std::size_t i = 0; i < count; ++i) {
      const Event& e = events[i];
      const bool ok = e.is_imu ? recorder.recordImu(e.receive_time, e.imu, e.unit_attitude)
                               : recorder.recordAiding(e.receive_time, e.aiding);
      EXPECT_TRUE(ok) << i;
    }
    return recording;
  }

  Outcome nav(const std::string& arguments) {
    const fs::path out = directory_ / "out.txt";
    const fs::path err = directory_ / "err.txt";
    const std::string command =
        std::string(UVMS_NAV) + " " + arguments + " > " + out.string() + " 2> " + err.string();
    const int raw = std::system(command.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
  }

  // 30 s of a dive at the Girona1000's rates: IMU 100 Hz, AHRS attitude
  // 10 Hz, DVL 8.3 Hz, depth 5 Hz, GPS 1 Hz (north and east, as GGA carries
  // them), each received its sensor's latency after its stamp.
  std::vector<Event> dive() {
    const navigation::NavigationFilterConfig& filter = filter_config_;
    const drivers::NavSensorsConfig& sensors = sensors_;
    navigation::testing::SimulatedDive d(filter, 11);
    d.truth.position = {0.3, -0.2, 0.5};
    std::vector<Event> events;
    const auto add = [&](double latency, const AidingSample& s) {
      Event e;
      e.receive_time = navigation::stampOf(s) + latency;
      e.aiding = s;
      events.push_back(e);
    };
    for (int k = 1; k <= 3000; ++k) {
      Event e;
      e.is_imu = true;
      e.imu = d.step(0.01);
      e.receive_time = e.imu.stamp + sensors.imu->link.latency;
      e.unit_attitude = {d.t, d.truth.orientation * Eigen::Quaterniond(filter.imu_mount.rotation)};
      events.push_back(e);
      if (k % 10 == 0)
        add(sensors.ahrs->link.latency, d.attitude());
      if (k % 12 == 0)
        add(sensors.dvl->link.latency, d.dvl());
      if (k % 20 == 0)
        add(sensors.depth->link.latency, d.depth());
      if (k % 100 == 0) {
        navigation::PositionFixSample fix = d.fix(sensors.gps->fix_stddev);
        fix.position.z() = 0.0;
        fix.has_down = false;
        add(sensors.gps->link.latency, fix);
      }
    }
    std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) {
      return a.receive_time < b.receive_time;
    });
    return events;
  }

  fs::path directory_;
  const ConfigNode root_ = ConfigNode::loadFile(kConfig);
  const navigation::NavigationFilterConfig filter_config_ =
      navigation::NavigationFilterConfig::fromConfig(root_["filter"]);
  const drivers::NavSensorsConfig sensors_ =
      drivers::NavSensorsConfig::fromConfig(root_["sensors"]);
};

// What the wire keeps of a sample: specific force to 1e-3 m/s^2 and rate to
// 1e-6 rad/s ($VNYMR), attitude angles to 1e-3 deg ($PASHR), DVL velocity to
// mm/s (PD0), depth to mm (DPT). Fixes are left as they are (GGA rounds
// latitude and longitude, not north and east).
double rounded(double value, double unit) {
  return std::round(value / unit) * unit;
}
Event roundedToTheWire(Event e) {
  for (int i = 0; i < 3; ++i) {
    e.imu.specific_force[i] = rounded(e.imu.specific_force[i], 1e-3);
    e.imu.angular_velocity[i] = rounded(e.imu.angular_velocity[i], 1e-6);
  }
  if (auto* a = std::get_if<navigation::AttitudeSample>(&e.aiding)) {
    const Eigen::Vector3d rpy = navigation::rpyFromRotation(a->orientation.toRotationMatrix());
    const double deg = M_PI / 180.0;
    a->orientation = navigation::rotationFromRpy(
        rounded(rpy[0], 1e-3 * deg), rounded(rpy[1], 1e-3 * deg), rounded(rpy[2], 1e-3 * deg));
  }
  if (auto* d = std::get_if<navigation::DvlSample>(&e.aiding)) {
    for (int i = 0; i < 3; ++i)
      d->velocity[i] = rounded(d->velocity[i], 1e-3);
  }
  if (auto* d = std::get_if<navigation::DepthSample>(&e.aiding))
    d->depth = rounded(d->depth, 1e-3);
  return e;
}

// The samples straight into the filter, grouped as the tick groups them:
// each IMU sample with the aiding received since the previous one.
std::vector<navigation::NavigationEstimate> filtered(const std::vector<Event>& events,
                                                     navigation::NavigationFilter& filter) {
  std::vector<navigation::NavigationEstimate> out;
  std::vector<AidingSample> pending;
  for (const Event& ev : events) {
    if (!ev.is_imu) {
      pending.push_back(ev.aiding);
      continue;
    }
    out.emplace_back();
    filter.update({ev.imu, pending.data(), pending.size()}, out.back());
    pending.clear();
  }
  return out;
}

// The largest differences between the replay's estimates and the filter's.
struct Difference {
  double position = 0.0;  // [m]
  double velocity = 0.0;  // [m/s]
  double angle = 0.0;     // [rad] roll, pitch or yaw
  double sigma = 0.0;     // relative, of the position and heading one-sigmas
  int valid = 0;          // estimates whose valid flag or missing count differ
};

Difference compare(const std::vector<YAML::Node>& replay,
                   const std::vector<navigation::NavigationEstimate>& direct) {
  Difference d;
  const auto relative = [](double a, double b) { return std::abs(a - b) / std::max(b, 1e-12); };
  for (std::size_t k = 0; k < direct.size(); ++k) {
    const YAML::Node& j = replay[k];
    const navigation::NavigationEstimate& e = direct[k];
    EXPECT_NEAR(j["stamp"].as<double>(), e.stamp, 1e-6);
    const Eigen::Vector3d rpy = navigation::rpyFromRotation(e.state.orientation.toRotationMatrix());
    for (int i = 0; i < 3; ++i) {
      d.position =
          std::max(d.position, std::abs(j["position"][i].as<double>() - e.state.position[i]));
      d.velocity =
          std::max(d.velocity, std::abs(j["velocity"][i].as<double>() - e.state.velocity[i]));
      d.angle =
          std::max(d.angle, std::abs(std::remainder(j["rpy"][i].as<double>() - rpy[i], 2 * M_PI)));
      d.sigma = std::max(d.sigma,
                         relative(j["position_sd"][i].as<double>(), std::sqrt(e.covariance(i, i))));
    }
    d.sigma =
        std::max(d.sigma, relative(j["heading_sd"].as<double>(), std::sqrt(e.covariance(8, 8))));
    const auto missing = std::count(e.status.missing.begin(), e.status.missing.end(), true);
    if (j["valid"].as<bool>() != e.status.valid ||
        j["missing"].size() != static_cast<std::size_t>(missing)) {
      ++d.valid;
    }
  }
  return d;
}

TEST_F(UvmsNavTest, ReplayOfARecordedDiveEqualsTheFilterFedTheSamples) {
  const std::vector<Event> events = dive();
  const fs::path recording = record(events, events.size());
  const Outcome run =
      nav("replay " + recording.string() + " --config " + kConfig + " --format jsonl");
  ASSERT_EQ(run.status, 0) << run.err;
  const std::vector<std::string> out = lines(run.out);
  ASSERT_EQ(out.size(), 3000u + 1);  // an estimate per IMU sample, the summary
  std::vector<YAML::Node> replay;
  for (std::size_t k = 0; k + 1 < out.size(); ++k)
    replay.push_back(YAML::Load(out[k]));

  navigation::NavigationFilter filter(filter_config_);
  const std::vector<navigation::NavigationEstimate> direct = filtered(events, filter);
  ASSERT_EQ(direct.size(), 3000u);
  EXPECT_TRUE(direct.back().status.valid);
  // The wire rounds what the samples said; the estimates differ by the
  // filtered effect of that (measured: 0.5 mm, 0.5 mm/s, 1.3e-4 rad of yaw
  // early on, when the DVL's mm/s still moves the heading; 5.6e-4 rad of
  // tilt since navigation.yaml leaves roll and pitch to the accelerometers,
  // whose $VNYMR resolution of 0.001 m/s^2 is 1e-4 rad of tilt), far below
  // the sensors' noise.
  const Difference raw = compare(replay, direct);
  EXPECT_LT(raw.position, 5e-3);
  EXPECT_LT(raw.velocity, 2e-3);
  EXPECT_LT(raw.angle, 1e-3);
  EXPECT_LT(raw.sigma, 1e-3);
  EXPECT_EQ(raw.valid, 0);
  // Rounded as the wire rounds them, the samples give the replay's
  // estimates to what the fixes' rounding leaves (measured: 0.4 mm, 4.5e-7
  // m/s, 5.4e-7 rad).
  std::vector<Event> wire;
  for (const Event& e : events)
    wire.push_back(roundedToTheWire(e));
  navigation::NavigationFilter rounded_filter(filter_config_);
  const Difference tight = compare(replay, filtered(wire, rounded_filter));
  EXPECT_LT(tight.position, 1e-3);
  EXPECT_LT(tight.velocity, 1e-5);
  EXPECT_LT(tight.angle, 1e-5);
  EXPECT_LT(tight.sigma, 1e-5);

  const YAML::Node summary = YAML::Load(out.back())["summary"];
  ASSERT_TRUE(summary) << out.back();
  EXPECT_EQ(summary["updates"].as<std::size_t>(), 3000u);
  EXPECT_EQ(summary["records"].as<std::size_t>(), events.size());
  EXPECT_EQ(summary["sensors"]["imu"]["samples"].as<int>(), 3000);
  EXPECT_EQ(summary["sensors"]["dvl"]["samples"].as<int>(), 250);
  EXPECT_EQ(summary["sensors"]["gps"]["samples"].as<int>(), 30);
  for (int i = 0; i < navigation::kAidingCount; ++i) {
    const char* name = navigation::aidingName(static_cast<navigation::Aiding>(i));
    EXPECT_EQ(summary["filter"]["accepted"][name].as<std::uint64_t>(),
              filter.counters().accepted[i])
        << name;
    EXPECT_EQ(summary["filter"]["outliers"][name].as<std::uint64_t>(),
              filter.counters().outliers[i])
        << name;
  }
  EXPECT_GT(filter.counters().accepted[static_cast<int>(navigation::Aiding::kDvl)], 200u);
}

TEST_F(UvmsNavTest, CsvEveryNthEstimateWithCountersOnStderr) {
  const std::vector<Event> events = dive();
  const fs::path recording = record(events, 1000);
  const Outcome run = nav("replay " + recording.string() + " --config " + kConfig + " --every 50");
  ASSERT_EQ(run.status, 0) << run.err;
  const std::vector<std::string> out = lines(run.out);
  ASSERT_GE(out.size(), 2u);
  EXPECT_EQ(out[0],
            "stamp,north,east,down,roll,pitch,yaw,v_north,v_east,v_down,sd_north,sd_east,"
            "sd_down,sd_heading,valid,missing");
  const auto imu_records = static_cast<std::size_t>(std::count_if(
      events.begin(), events.begin() + 1000, [](const Event& e) { return e.is_imu; }));
  EXPECT_EQ(out.size(), 1 + imu_records / 50);
  for (std::size_t i = 1; i < out.size(); ++i)
    EXPECT_EQ(std::count(out[i].begin(), out[i].end(), ','), 15) << out[i];
  const YAML::Node summary = YAML::Load(run.err)["summary"];
  ASSERT_TRUE(summary) << run.err;
  EXPECT_EQ(summary["estimates"].as<std::size_t>(), imu_records / 50);
}

TEST_F(UvmsNavTest, MalformedRecordingsAndUsageErrorsExitNonZero) {
  const fs::path recording = directory_ / "bad.nav";
  std::ofstream(recording) << "# a dive\n1.000000 imu 2456\n1.010000 imu 24 56\n";
  Outcome run = nav("replay " + recording.string() + " --config " + kConfig);
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find(recording.string() + ":3: "), std::string::npos) << run.err;

  run = nav("replay " + (directory_ / "missing.nav").string());
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("missing.nav"), std::string::npos) << run.err;

  for (const std::string& args :
       {std::string(""), std::string("play x"), std::string("replay"), std::string("replay a b"),
        "replay " + recording.string() + " --format xml",
        "replay " + recording.string() + " --every 0", std::string("replay x --bogus")}) {
    run = nav(args);
    EXPECT_EQ(run.status, 2) << args;
    EXPECT_NE(run.err.find("usage: uvms_nav replay"), std::string::npos) << args;
  }
  run = nav("--help");
  EXPECT_EQ(run.status, 0);
  EXPECT_NE(run.out.find("usage: uvms_nav replay"), std::string::npos);
}

}  // namespace
}  // namespace uvms
