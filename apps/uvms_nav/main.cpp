// uvms_nav: the navigation filter on a navigation recording, estimates as
// CSV or JSON lines.
//
// A recording (drivers/nav/nav_recording.hpp) holds the navigation sensors'
// bytes in their own formats with their receive times, from a dive or from
// the simulator (uvms_mission --sim --record-nav FILE). `replay` feeds each
// record to the sensors' drivers (NavSensorSuite) at its receive time and
// runs the filter once per IMU sample with the aiding that arrived since the
// previous one, as the vehicle's tick does, so the filter can be tuned on a
// dive offline. docs/navigation.md describes the formats.

#include <array>
#include <cstdint>
#include <iostream>
#include <string>

#include "apps/common/app_main.hpp"
#include "apps/common/cli.hpp"
#include "apps/common/config_paths.hpp"
#include "apps/common/json_writer.hpp"
#include "apps/uvms_nav/estimate_output.hpp"
#include "drivers/nav/nav_recording.hpp"
#include "drivers/nav/nav_sensor_config.hpp"
#include "drivers/nav/nav_sensor_suite.hpp"
#include "libuvms/common/clock.hpp"
#include "libuvms/config/config_node.hpp"
#include "libuvms/navigation/navigation_filter.hpp"

namespace {

using uvms::apps::JsonWriter;
namespace drivers = uvms::drivers;
namespace navigation = uvms::navigation;

constexpr const char* kUsage =
    "usage: uvms_nav replay RECORDING [--config FILE] [--format csv|jsonl] [--every N]\n"
    "\n"
    "Replays a navigation recording (lines '<receive_time_s> <stream> <hex bytes>', streams\n"
    "imu, dvl, ahrs, gps, depth) through the sensors' drivers and the navigation filter\n"
    "configured by FILE's `sensors:` and `filter:` maps (default navigation.yaml in the\n"
    "config directory): one filter update per IMU sample, with the aiding that arrived\n"
    "since the previous one. Prints every N-th estimate (default 1): stamp, NED position,\n"
    "roll/pitch/yaw, NED velocity, position and heading one-sigma, valid, missing sources;\n"
    "as CSV with a header row (default) or as JSON lines. Then the counters of every\n"
    "sensor and of the filter as one JSON object {\"summary\": ...}: the last line of the\n"
    "JSON lines, on stderr with CSV.\n"
    "Exit status: 0 replayed, 1 bad input (a malformed recording line names file:line,\n"
    "a bad configuration file:line:key), 2 usage error.\n";

struct Options {
  std::string recording;
  std::string config;
  uvms::apps::EstimateFormat format = uvms::apps::EstimateFormat::kCsv;
  long every = 1;
};

Options parseOptions(const uvms::apps::CommandLine& cli) {
  using uvms::apps::UsageError;
  const auto& args = cli.positional();
  if (args.empty() || args.front() != "replay")
    throw UsageError(args.empty() ? "a command is required" : "unknown command '" + args[0] + "'");
  if (args.size() != 2)
    throw UsageError("replay takes one RECORDING");
  Options o;
  o.recording = args[1];
  o.config = cli.value("--config", uvms::apps::defaultConfigFile("navigation.yaml"));
  const std::string format = cli.value("--format", "csv");
  if (format == "jsonl") {
    o.format = uvms::apps::EstimateFormat::kJsonl;
  } else if (format != "csv") {
    throw UsageError("--format: expected csv or jsonl, got '" + format + "'");
  }
  const double every = uvms::apps::parseNumber(cli.value("--every", "1"), "--every");
  if (every < 1.0 || every != static_cast<double>(static_cast<long>(every)))
    throw UsageError("--every: expected a whole number >= 1");
  o.every = static_cast<long>(every);
  return o;
}

void counts(JsonWriter& json, const char* name,
            const std::array<std::uint64_t, navigation::kAidingCount>& values) {
  json.key(name).beginObject();
  for (int i = 0; i < navigation::kAidingCount; ++i)
    json.key(navigation::aidingName(static_cast<navigation::Aiding>(i)))
        .value(static_cast<double>(values[i]));
  json.endObject();
}

struct Totals {
  std::uint64_t records = 0;
  std::uint64_t updates = 0;
  std::uint64_t printed = 0;
};

void writeSummary(std::ostream& out, const Totals& totals, const drivers::NavSensorSuite& suite,
                  const drivers::ImuQueue& imu, const drivers::AidingQueue& aiding,
                  const navigation::NavigationFilter& filter) {
  JsonWriter json(out);
  json.beginObject().key("summary").beginObject();
  json.key("records").value(static_cast<double>(totals.records));
  json.key("updates").value(static_cast<double>(totals.updates));
  json.key("estimates").value(static_cast<double>(totals.printed));
  json.key("sensors").beginObject();
  for (int i = 0; i < drivers::kNavStreamCount; ++i) {
    const auto stream = static_cast<drivers::NavStream>(i);
    const drivers::NavCounters c = suite.counters(stream);
    json.key(drivers::navStreamName(stream)).beginObject();
    for (std::size_t k = 0; k < c.size; ++k)
      json.key(c.items[k].name).value(static_cast<double>(c.items[k].value));
    json.endObject();
  }
  json.endObject();
  json.key("queues").beginObject();
  json.key("imu_dropped").value(static_cast<double>(imu.dropped()));
  json.key("aiding_dropped").value(static_cast<double>(aiding.dropped()));
  json.endObject();
  const navigation::NavigationCounters& f = filter.counters();
  json.key("filter").beginObject();
  counts(json, "accepted", f.accepted);
  counts(json, "outliers", f.outliers);
  counts(json, "too_old", f.too_old);
  counts(json, "slot_full", f.slot_full);
  json.key("no_bottom_lock").value(static_cast<double>(f.no_bottom_lock));
  json.key("no_fix").value(static_cast<double>(f.no_fix));
  json.key("imu_out_of_order").value(static_cast<double>(f.imu_out_of_order));
  json.key("imu_gaps").value(static_cast<double>(f.imu_gaps));
  json.key("uninitialized_ticks").value(static_cast<double>(f.uninitialized_ticks));
  json.endObject();
  json.endObject().endObject();
  out << '\n';
}

int run(int argc, char** argv) {
  const uvms::apps::CommandLine cli(
      argc, argv, {{"--config", 1}, {"--format", 1}, {"--every", 1}, {"--help", 0}});
  if (cli.has("--help")) {
    std::cout << kUsage;
    return 0;
  }
  const Options options = parseOptions(cli);
  // The configuration is checked and the recording opened before anything is
  // printed; a malformed line stops the replay where it stands.
  const uvms::ConfigNode root = uvms::ConfigNode::loadFile(options.config);
  const navigation::NavigationFilterConfig filter_config =
      navigation::NavigationFilterConfig::fromConfig(root["filter"]);
  const drivers::NavSensorsConfig sensors = drivers::NavSensorsConfig::fromConfig(root["sensors"]);
  drivers::NavRecordingReader reader(options.recording);

  // Replay never reads the clock: every record brings its receive time.
  const uvms::ManualClock clock;
  drivers::NavSensorSuite suite(sensors, clock);
  navigation::NavigationFilter filter(filter_config);
  drivers::ImuQueue imu;
  drivers::AidingQueue aiding;
  navigation::NavigationEstimate estimate;
  uvms::apps::EstimateOutput output(std::cout, options.format);
  output.header();
  Totals totals;
  drivers::NavRecord record;
  while (reader.next(record)) {
    ++totals.records;
    suite.consume(record.stream, record.bytes.data(), record.bytes.size(), record.receive_time, imu,
                  aiding);
    for (std::size_t i = 0; i < imu.size(); ++i) {
      const bool first = i == 0;
      filter.update({imu[i], first ? aiding.data() : nullptr, first ? aiding.size() : 0}, estimate);
      if (++totals.updates % static_cast<std::uint64_t>(options.every) == 0) {
        output.write(estimate);
        ++totals.printed;
      }
    }
    if (imu.size() > 0)
      aiding.clear();
    imu.clear();
  }
  writeSummary(options.format == uvms::apps::EstimateFormat::kJsonl ? std::cout : std::cerr, totals,
               suite, imu, aiding, filter);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return uvms::apps::runApp({"uvms_nav", kUsage, 1}, run, argc, argv);
}
