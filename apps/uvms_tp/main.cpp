// uvms_tp: one solve of the task-priority controller, as JSON.
//
// The seam through which anyone can check the solver against an independent
// implementation (tests/interop does so with numpy and Pinocchio), or ask
// offline what the controller would command in a given configuration. Pose
// and joint conventions are those of uvms_kin; see README.md.

#include <iostream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "apps/common/app_main.hpp"
#include "apps/common/cli.hpp"
#include "apps/common/config_paths.hpp"
#include "apps/common/configuration_args.hpp"
#include "apps/common/json_writer.hpp"
#include "libuvms/config/config_node.hpp"
#include "libuvms/kinematics/forward_kinematics.hpp"
#include "libuvms/model/data.hpp"
#include "libuvms/model/model.hpp"
#include "libuvms/tp/joint_limit_task.hpp"
#include "libuvms/tp/pose_task.hpp"
#include "libuvms/tp/task_hierarchy.hpp"
#include "libuvms/tp/task_priority_solver.hpp"

namespace {

constexpr const char* kUsage =
    "usage: uvms_tp [--urdf FILE] [--config FILE] [--tasks FILE] [--setpoints FILE]\n"
    "               --pose X Y Z QW QX QY QZ --q Q1 ... QN [--piston P]\n"
    "               [--velocity VX VY VZ WX WY WZ]\n"
    "       uvms_tp [--urdf FILE] [--config FILE] [--tasks FILE] --list-tasks\n"
    "\n"
    "Runs one solve of the task hierarchy (--tasks, default girona1000_tp.yaml) at the\n"
    "given configuration, with every enable/disable transition completed, and prints\n"
    "{\"recursion\", \"status\", \"scale\", \"passes\", \"columns\", \"zeta\", \"tasks\": "
    "[{\"name\",\n"
    "\"type\", \"enabled\", \"active\", \"weight\", \"error\", \"error_norm\", "
    "\"within_tolerance\",\n"
    "\"sigma_dot_ref\", \"achieved\", \"rank\", \"damped\"[, \"applied\"]}]}. --pose is the "
    "vehicle\n"
    "body frame in NED (unit quaternion, body to NED); --q the arm joints in zeta order;\n"
    "--piston the auxiliary joint(s), default 0; --velocity the measured body twist,\n"
    "default 0. --setpoints is a YAML map from task name to {enabled, position [x,y,z],\n"
    "quaternion [w,x,y,z], heading, velocity [...], q [...], feedforward [...]} (the keys\n"
    "the task's type takes); tasks not listed keep their start state and hold their\n"
    "current value. Exit status 2 on a usage or configuration error.\n";

using uvms::apps::UsageError;

Eigen::VectorXd vectorAt(const uvms::ConfigNode& entry, const std::string& key, int size) {
  const std::vector<double> values = entry.getNumbers(key, size);
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

void check(uvms::CommandResult result, const uvms::ConfigNode& node) {
  if (result != uvms::CommandResult::kOk) {
    node.fail(uvms::toString(result));
  }
}

// Applies one task's entry of the setpoints file; every key is checked.
void applySetpoints(uvms::TaskPrioritySolver& solver, uvms::TaskId id,
                    const uvms::ConfigNode& entry) {
  const uvms::Task& task = solver.hierarchy().task(id);
  std::vector<std::string> keys = {"enabled"};
  switch (task.type()) {
    case uvms::TaskType::kPose: {
      const auto components = static_cast<const uvms::PoseTask&>(task).components();
      if (components != uvms::PoseComponents::kOrientation) {
        keys.emplace_back("position");
      }
      if (components != uvms::PoseComponents::kPosition) {
        keys.emplace_back("quaternion");
      }
      keys.emplace_back("feedforward");
      break;
    }
    case uvms::TaskType::kHeading:
      keys.insert(keys.end(), {"heading", "feedforward"});
      break;
    case uvms::TaskType::kVehicleVelocity:
      keys.insert(keys.end(), {"velocity", "feedforward"});
      break;
    case uvms::TaskType::kJointPosition:
      keys.insert(keys.end(), {"q", "feedforward"});
      break;
    case uvms::TaskType::kJointLimits:
      break;
  }
  entry.expectOnly(keys);
  if (entry.has("enabled")) {
    check(solver.setEnabled(id, entry.get<bool>("enabled")), entry["enabled"]);
  }
  if (task.type() == uvms::TaskType::kPose && (entry.has("position") || entry.has("quaternion"))) {
    const auto components = static_cast<const uvms::PoseTask&>(task).components();
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    if (components != uvms::PoseComponents::kOrientation) {
      pose.translation() = vectorAt(entry, "position", 3);
    }
    if (components != uvms::PoseComponents::kPosition) {
      const Eigen::VectorXd q = vectorAt(entry, "quaternion", 4);
      const Eigen::Quaterniond rotation(q[0], q[1], q[2], q[3]);
      if (std::abs(rotation.norm() - 1.0) > 1e-3) {
        entry["quaternion"].fail("quaternion is not unit (norm " + std::to_string(rotation.norm()) +
                                 ")");
      }
      pose.linear() = rotation.normalized().toRotationMatrix();
    }
    check(solver.setSetpoint(id, pose), entry);
  }
  if (entry.has("heading")) {
    check(solver.setSetpoint(id, entry.get<double>("heading")), entry["heading"]);
  }
  for (const char* key : {"velocity", "q"}) {
    if (entry.has(key)) {
      check(solver.setSetpoint(id, vectorAt(entry, key, task.dimension())), entry[key]);
    }
  }
  if (entry.has("feedforward")) {
    check(solver.setFeedForward(id, vectorAt(entry, "feedforward", task.dimension())),
          entry["feedforward"]);
  }
}

void writeTask(uvms::apps::JsonWriter& json, const uvms::Model& model, const uvms::Task& task,
               const uvms::TaskReport& report) {
  const int m = task.dimension();
  json.beginObject();
  json.key("name").value(task.name());
  json.key("type").value(uvms::toString(task.type()));
  json.key("enabled").value(report.enabled);
  json.key("active").value(report.active);
  json.key("weight").value(report.weight);
  json.key("error").value(Eigen::VectorXd(report.error.head(m)));
  json.key("error_norm").value(report.error_norm);
  json.key("within_tolerance").value(report.within_tolerance);
  json.key("sigma_dot_ref").value(Eigen::VectorXd(report.sigma_dot_ref.head(m)));
  json.key("achieved").value(Eigen::VectorXd(report.achieved.head(m)));
  json.key("rank").value(report.conditioning.rank);
  json.key("damped").value(report.conditioning.damped);
  if (task.type() == uvms::TaskType::kJointLimits) {
    const auto& joints = static_cast<const uvms::JointLimitTask&>(task).joints();
    std::vector<std::string> applied;
    for (std::size_t r = 0; r < joints.size(); ++r) {
      if (report.applied[r]) {
        applied.push_back(model.joints[static_cast<std::size_t>(joints[r])].name);
      }
    }
    json.key("applied").value(applied);
  }
  json.endObject();
}

int run(int argc, char** argv) {
  const uvms::apps::CommandLine cli(argc, argv,
                                    {{"--urdf", 1},
                                     {"--config", 1},
                                     {"--tasks", 1},
                                     {"--setpoints", 1},
                                     {"--pose", 7},
                                     {"--q", -1},
                                     {"--piston", -1},
                                     {"--velocity", 6},
                                     {"--list-tasks", 0},
                                     {"--help", 0}});
  if (cli.has("--help")) {
    std::cout << kUsage;
    return 0;
  }
  if (!cli.positional().empty()) {
    throw UsageError("unexpected argument '" + cli.positional().front() + "'");
  }
  const uvms::Model model = uvms::apps::loadModel(cli, "--config");
  const uvms::TaskHierarchy hierarchy = uvms::loadTaskHierarchy(
      model, cli.value("--tasks", uvms::apps::defaultConfigFile("girona1000_tp.yaml")));

  if (cli.has("--list-tasks")) {
    for (int i = 0; i < hierarchy.size(); ++i) {
      std::cout << hierarchy.task(i).name() << ' ' << uvms::toString(hierarchy.task(i).type())
                << '\n';
    }
    return 0;
  }

  const uvms::apps::Configuration configuration = uvms::apps::parseConfiguration(cli, model);
  Eigen::Matrix<double, 6, 1> velocity = Eigen::Matrix<double, 6, 1>::Zero();
  if (cli.has("--velocity")) {
    const auto v = cli.numbers("--velocity");
    for (int i = 0; i < 6; ++i) {
      velocity[i] = v[static_cast<std::size_t>(i)];
    }
  }

  uvms::TaskPrioritySolver solver(model, hierarchy);
  if (cli.has("--setpoints")) {
    const uvms::ConfigNode setpoints = uvms::ConfigNode::loadFile(cli.value("--setpoints", ""));
    if (!setpoints.yaml().IsNull()) {
      for (const std::string& name : setpoints.keys()) {
        const uvms::TaskId id = hierarchy.find(name);
        if (!id.valid()) {
          setpoints[name].fail("unknown task '" + name + "' (see --list-tasks)");
        }
        applySetpoints(solver, id, setpoints[name]);
      }
    }
  }
  solver.completeTransitions();

  uvms::Data data(model);
  uvms::forwardKinematics(model, data, configuration.vehicle_pose, configuration.q);
  const uvms::SolveStatus status = solver.solve(data, velocity, 0.0);

  uvms::apps::JsonWriter json(std::cout);
  json.beginObject();
  json.key("recursion").value(uvms::toString(hierarchy.options().recursion));
  json.key("status").value(status == uvms::SolveStatus::kOk ? "ok" : "non_finite_input");
  json.key("scale").value(solver.scale());
  json.key("passes").value(solver.passes());
  json.key("columns").value(model.velocity_names);
  json.key("zeta").value(solver.zeta());
  json.key("tasks").beginArray();
  for (int i = 0; i < hierarchy.size(); ++i) {
    writeTask(json, model, hierarchy.task(i), solver.report(uvms::TaskId(i)));
  }
  json.endArray();
  json.endObject();
  std::cout << '\n';
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return uvms::apps::runApp({"uvms_tp", kUsage, 2}, run, argc, argv);
}
