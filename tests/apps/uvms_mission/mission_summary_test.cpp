#include "apps/uvms_mission/mission_summary.hpp"

#include <cmath>
#include <sstream>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

namespace uvms::apps {
namespace {

MissionSummary example() {
  MissionSummary s;
  s.outcome = "failed";
  s.reason = "a phase failed and the recovery ran";
  s.mission_time = 143.5;
  s.recovered = true;
  s.abort_cause = "phase probe failed";
  s.phases = {{"localize", 0.0, 3.1}, {"abort", 3.1, 50.0}};
  ProbePointRecord p;
  p.index = 1;
  p.attempts = 2;
  p.probed = true;
  p.desired_force = 20.0;
  p.force_tolerance = 2.0;
  p.settled_min = 18.5;
  p.settled_max = 21.25;
  p.cp_window_force_error = 0.75;
  s.probe_points = {p};
  mission::CpPointReading r;
  r.point = 1;
  r.time = 70.5;
  r.window_start = 69.5;
  r.potential = -0.7421;
  r.spread = 0.0012;
  r.samples = 10;
  r.force_mean = 20.0;
  r.force_min = 19.5;
  r.force_max = 20.5;
  r.location = {0.09, -0.75};
  r.reference_electrode = "Ag/AgCl/seawater";
  s.cp_readings = {{r, std::nan("")}};
  s.probe_points_planned = 6;
  s.magnet_events = {{81.6, "detached (moment)", "probe", 5, 21.25, 10.0}};
  s.detachments = 1;
  s.body_contacts = {{"bravo_link2", 2, 48.5, 0.3, 95.4, "probe", 3}};
  s.errors = {"a \"quoted\" message"};
  s.faults = {{"bravo", "feedback timeout", 70.5, "probe", 72.0, 80.25},
              {"magnet_release", "attempt 1: failed", 81.0, "abort", -1.0, -1.0},
              {"dvl", "no dvl message within its timeout", 44.5, "dock", -1.0, -1.0, false, 44.0}};
  s.magnet_peak_moment = 5.125;
  s.log_path = "logs/uvms_mission_0001.lcmlog";
  s.log_errors = 3;
  s.log_error = "telemetry: cannot write the log x.lcmlog: No space left on device (errno 28)";
  LinkRecord bravo;
  bravo.name = "bravo";
  bravo.wire = "192.168.2.4:6789 from 192.168.2.1:40000";
  bravo.packets = 1000;
  bravo.foreign = 2;
  bravo.dropped = 7;
  s.links = {bravo};
  s.tree_end = {143.5, 7.5, false, true, 0.07, 0.8, false};
  s.after_tree = {true, 120.0};
  return s;
}

// The schema of docs/mission.md, read back with yaml-cpp (JSON is YAML).
TEST(MissionSummaryTest, JsonCarriesTheDocumentedFields) {
  std::ostringstream out;
  writeSummaryJson(example(), out);
  const YAML::Node json = YAML::Load(out.str());
  EXPECT_EQ(json["outcome"].as<std::string>(), "failed");
  EXPECT_EQ(json["abort_cause"].as<std::string>(), "phase probe failed");
  EXPECT_TRUE(json["recovered"].as<bool>());
  EXPECT_DOUBLE_EQ(json["mission_time"].as<double>(), 143.5);
  ASSERT_EQ(json["phases"].size(), 2u);
  EXPECT_EQ(json["phases"][1]["name"].as<std::string>(), "abort");
  EXPECT_DOUBLE_EQ(json["phases"][1]["duration"].as<double>(), 50.0);
  EXPECT_EQ(json["probe_points_planned"].as<int>(), 6);
  EXPECT_EQ(json["probe_points"][0]["attempts"].as<int>(), 2);
  EXPECT_DOUBLE_EQ(json["probe_points"][0]["settled_max"].as<double>(), 21.25);
  EXPECT_DOUBLE_EQ(json["probe_points"][0]["cp_window_force_error"].as<double>(), 0.75);
  ASSERT_EQ(json["cp_readings"].size(), 1u);
  const YAML::Node cp = json["cp_readings"][0];
  EXPECT_EQ(cp["point"].as<int>(), 1);
  EXPECT_DOUBLE_EQ(cp["potential"].as<double>(), -0.7421);
  EXPECT_DOUBLE_EQ(cp["window_start"].as<double>(), 69.5);
  EXPECT_EQ(cp["samples"].as<int>(), 10);
  EXPECT_DOUBLE_EQ(cp["force_max"].as<double>(), 20.5);
  EXPECT_DOUBLE_EQ(cp["height"].as<double>(), -0.75);
  EXPECT_EQ(cp["reference_electrode"].as<std::string>(), "Ag/AgCl/seawater");
  EXPECT_TRUE(cp["true_potential"].IsNull());  // no simulator: JSON null
  EXPECT_EQ(json["detachments"].as<int>(), 1);
  EXPECT_EQ(json["magnet_events"][0]["type"].as<std::string>(), "detached (moment)");
  EXPECT_EQ(json["magnet_events"][0]["probe_point"].as<int>(), 5);
  ASSERT_EQ(json["body_contacts"].size(), 1u);
  EXPECT_EQ(json["body_contacts"][0]["body"].as<std::string>(), "bravo_link2");
  EXPECT_EQ(json["body_contacts"][0]["episodes"].as<int>(), 2);
  EXPECT_DOUBLE_EQ(json["body_contacts"][0]["max_force"].as<double>(), 48.5);
  EXPECT_DOUBLE_EQ(json["body_contacts"][0]["first_time"].as<double>(), 95.4);
  EXPECT_EQ(json["body_contacts"][0]["first_phase"].as<std::string>(), "probe");
  EXPECT_EQ(json["body_contacts"][0]["first_probe_point"].as<int>(), 3);
  EXPECT_EQ(json["errors"][0].as<std::string>(), "a \"quoted\" message");
  ASSERT_EQ(json["faults"].size(), 3u);
  EXPECT_TRUE(json["faults"][0]["latched"].as<bool>());
  EXPECT_EQ(json["faults"][2]["device"].as<std::string>(), "dvl");
  EXPECT_FALSE(json["faults"][2]["latched"].as<bool>());
  EXPECT_DOUBLE_EQ(json["faults"][2]["start"].as<double>(), 44.0);
  EXPECT_DOUBLE_EQ(json["faults"][0]["start"].as<double>(), 70.5);  // unknown: its time
  EXPECT_EQ(json["faults"][0]["device"].as<std::string>(), "bravo");
  EXPECT_EQ(json["faults"][0]["reason"].as<std::string>(), "feedback timeout");
  EXPECT_DOUBLE_EQ(json["faults"][0]["time"].as<double>(), 70.5);
  EXPECT_EQ(json["faults"][0]["phase"].as<std::string>(), "probe");
  EXPECT_DOUBLE_EQ(json["faults"][0]["recovered"].as<double>(), 72.0);
  EXPECT_DOUBLE_EQ(json["faults"][0]["cleared"].as<double>(), 80.25);
  EXPECT_EQ(json["faults"][1]["device"].as<std::string>(), "magnet_release");
  EXPECT_DOUBLE_EQ(json["faults"][1]["cleared"].as<double>(), -1.0);
  EXPECT_DOUBLE_EQ(json["magnet_peak_moment"].as<double>(), 5.125);
  EXPECT_EQ(json["log_path"].as<std::string>(), "logs/uvms_mission_0001.lcmlog");
  EXPECT_EQ(json["log_errors"].as<int>(), 3);
  EXPECT_EQ(json["log_error"].as<std::string>(),
            "telemetry: cannot write the log x.lcmlog: No space left on device (errno 28)");
  ASSERT_EQ(json["links"].size(), 1u);
  EXPECT_EQ(json["links"][0]["foreign"].as<int>(), 2);
  EXPECT_EQ(json["links"][0]["dropped"].as<int>(), 7);
  // What the tree left, apart from what followed it.
  EXPECT_DOUBLE_EQ(json["tree_end"]["depth"].as<double>(), 7.5);
  EXPECT_FALSE(json["tree_end"]["surfaced"].as<bool>());
  EXPECT_TRUE(json["tree_end"]["magnet_attached"].as<bool>());
  EXPECT_DOUBLE_EQ(json["tree_end"]["arm_fold_error"].as<double>(), 0.8);
  EXPECT_FALSE(json["tree_end"]["arms_folded"].as<bool>());
  EXPECT_TRUE(json["after_tree"]["floated_up"].as<bool>());
  EXPECT_DOUBLE_EQ(json["after_tree"]["duration"].as<double>(), 120.0);
}

TEST(MissionSummaryTest, PrintedSummaryNamesOutcomeCauseAndLog) {
  std::ostringstream out;
  printSummary(example(), out);
  const std::string text = out.str();
  for (const char* expected :
       {"localize", "probe points: 1 of 6", "#1  probed", "1 detachment(s)",
        "detached (moment) during probe (point 5)", "outcome: failed",
        "recovery: phase probe failed", "log: logs/uvms_mission_0001.lcmlog",
        "log errors: 3 (the first: telemetry: cannot write the log x.lcmlog: No space left on "
        "device (errno 28))",
        "link bravo (192.168.2.4:6789 from 192.168.2.1:40000): 1000 packets, 0 rejected, 2 "
        "foreign, 7 dropped",
        "tree ended at 143.5 s: depth 7.50 m (below the surface), magnet ATTACHED",
        "after the tree: thrusters off, floated up for 120.0 s",
        "vehicle on the structure: 1 of its bodies touched it",
        "bravo_link2: 2 contact(s), 0.3 s in all, max 48.5 N; first at 95.4 s during probe "
        "(point 3)",
        "force error during the CP reading 0.75 N", "CP readings: 1",
        "#1  -0.7421 V vs Ag/AgCl/seawater (spread 1.2 mV, 10 readings; force 20.0 N [19.5, "
        "20.5]) at 0.090 rad, -0.750 m\n"}) {
    EXPECT_NE(text.find(expected), std::string::npos) << expected << "\n" << text;
  }
}

}  // namespace
}  // namespace uvms::apps
