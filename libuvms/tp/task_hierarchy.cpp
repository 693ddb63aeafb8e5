#include "libuvms/tp/task_hierarchy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "libuvms/tp/heading_task.hpp"
#include "libuvms/tp/joint_limit_task.hpp"
#include "libuvms/tp/joint_position_task.hpp"
#include "libuvms/tp/pose_task.hpp"
#include "libuvms/tp/vehicle_velocity_task.hpp"

namespace uvms {
namespace {

constexpr const char* kDofNames[kVehicleDofs] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
// Upper bounds of sanity for configured figures (SI units).
constexpr double kMaxGain = 1e3;
constexpr double kMaxSpeed = 100.0;
constexpr double kMaxTime = 60.0;

int frameIndex(const Model& model, const ConfigNode& entry) {
  const ConfigNode node = entry["frame"];
  const auto name = node.as<std::string>();
  const int frame = model.findFrame(name);
  if (frame < 0) {
    node.fail("unknown frame '" + name + "' (not in " + model.urdf_source + ")");
  }
  return frame;
}

std::vector<int> armJoints(const Model& model) {
  std::vector<int> joints;
  for (const Arm& arm : model.arms) {
    joints.insert(joints.end(), arm.joints.begin(), arm.joints.end());
  }
  return joints;
}

std::vector<int> jointList(const Model& model, const ConfigNode& entry) {
  const ConfigNode list = entry["joints"];
  std::vector<int> joints;
  for (const ConfigNode& item : list.elements()) {
    const auto name = item.as<std::string>();
    const int joint = model.findJoint(name);
    if (joint < 0) {
      item.fail("unknown joint '" + name + "'");
    }
    if (model.joints[joint].zeta_index < 0) {
      item.fail("joint '" + name + "' has no zeta column (not an arm joint)");
    }
    if (std::find(joints.begin(), joints.end(), joint) != joints.end()) {
      item.fail("joint '" + name + "' listed twice");
    }
    joints.push_back(joint);
  }
  if (joints.empty()) {
    list.fail("expected at least one joint");
  }
  if (joints.size() > static_cast<std::size_t>(kMaxTaskRows)) {
    list.fail("at most " + std::to_string(kMaxTaskRows) + " joints per task");
  }
  return joints;
}

TaskVector gains(const ConfigNode& entry, int dimension) {
  const ConfigNode node = entry["gain"];
  TaskVector gain(dimension);
  if (node.isSequence()) {
    const std::vector<double> values = entry.getNumbers("gain", dimension);
    for (int i = 0; i < dimension; ++i) {
      const double k = values[static_cast<std::size_t>(i)];
      if (k < 0.0 || k > kMaxGain) {
        node.fail("gains must be in [0, " + std::to_string(kMaxGain) + "]");
      }
      gain[i] = k;
    }
  } else {
    gain.setConstant(entry.getInRange("gain", 0.0, kMaxGain));
  }
  return gain;
}

Task::Common common(const ConfigNode& entry, int dimension, double default_ramp_time) {
  Task::Common c;
  c.name = entry.get<std::string>("name");
  c.dimension = dimension;
  c.gain = gains(entry, dimension);
  // The solver's ramp_time applies unless the task gives its own.
  c.ramp_time = entry.getInRange("ramp_time", 0.0, kMaxTime, default_ramp_time);
  c.enabled = entry.get<bool>("enabled");
  return c;
}

std::vector<std::string> withCommonKeys(std::vector<std::string> keys) {
  for (const char* key : {"name", "type", "enabled", "gain", "ramp_time"}) {
    keys.emplace_back(key);
  }
  return keys;
}

std::unique_ptr<Task> poseTask(const Model& model, const ConfigNode& entry, double ramp_time) {
  // A pose task regulates the full pose unless `components` says otherwise.
  const std::string components_name = entry.get<std::string>("components", "pose");
  PoseTask::Params params;
  if (components_name == "pose") {
    params.components = PoseComponents::kFull;
  } else if (components_name == "position") {
    params.components = PoseComponents::kPosition;
  } else if (components_name == "orientation") {
    params.components = PoseComponents::kOrientation;
  } else {
    entry["components"].fail("unknown components '" + components_name +
                             "' (expected pose, position or orientation)");
  }
  const bool position = params.components != PoseComponents::kOrientation;
  const bool orientation = params.components != PoseComponents::kPosition;
  std::vector<std::string> keys = {"frame", "components"};
  if (position) {
    keys.insert(keys.end(), {"position_tolerance", "max_linear_velocity"});
  }
  if (orientation) {
    keys.insert(keys.end(), {"orientation_tolerance", "max_angular_velocity"});
  }
  entry.expectOnly(withCommonKeys(keys));
  params.frame = frameIndex(model, entry);
  if (position) {
    params.position_tolerance = entry.getInRange("position_tolerance", 0.0, kMaxSpeed);
    params.max_linear_velocity = entry.getInRange("max_linear_velocity", 1e-6, kMaxSpeed);
  }
  if (orientation) {
    params.orientation_tolerance = entry.getInRange("orientation_tolerance", 0.0, M_PI);
    params.max_angular_velocity = entry.getInRange("max_angular_velocity", 1e-6, kMaxSpeed);
  }
  return std::make_unique<PoseTask>(common(entry, poseTaskDimension(params.components), ramp_time),
                                    params);
}

std::unique_ptr<Task> headingTask(const Model& model, const ConfigNode& entry, double ramp_time) {
  entry.expectOnly(withCommonKeys({"frame", "tolerance", "max_angular_velocity"}));
  HeadingTask::Params params;
  params.frame = frameIndex(model, entry);
  params.tolerance = entry.getInRange("tolerance", 0.0, M_PI);
  params.max_angular_velocity = entry.getInRange("max_angular_velocity", 1e-6, kMaxSpeed);
  return std::make_unique<HeadingTask>(common(entry, 1, ramp_time), params);
}

std::unique_ptr<Task> vehicleVelocityTask(const Model& model, const ConfigNode& entry,
                                          double ramp_time) {
  entry.expectOnly(withCommonKeys({"dofs", "tolerance"}));
  VehicleVelocityTask::Params params;
  const ConfigNode list = entry["dofs"];
  for (const ConfigNode& item : list.elements()) {
    const auto name = item.as<std::string>();
    const auto* found = std::find(std::begin(kDofNames), std::end(kDofNames), name);
    if (found == std::end(kDofNames)) {
      item.fail("unknown DOF '" + name + "' (expected surge, sway, heave, roll, pitch or yaw)");
    }
    const int dof = static_cast<int>(found - std::begin(kDofNames));
    if (!model.controlled_vehicle_dofs[static_cast<std::size_t>(dof)]) {
      item.fail("DOF '" + name +
                "' is not controlled by the solver (model controlled_vehicle_dofs)");
    }
    if (std::find(params.dofs.begin(), params.dofs.end(), dof) != params.dofs.end()) {
      item.fail("DOF '" + name + "' listed twice");
    }
    params.dofs.push_back(dof);
  }
  if (params.dofs.empty()) {
    list.fail("expected at least one DOF");
  }
  params.tolerance = entry.getInRange("tolerance", 0.0, kMaxSpeed);
  const int dimension = static_cast<int>(params.dofs.size());
  return std::make_unique<VehicleVelocityTask>(common(entry, dimension, ramp_time),
                                               std::move(params));
}

std::unique_ptr<Task> jointPositionTask(const Model& model, const ConfigNode& entry,
                                        double ramp_time) {
  entry.expectOnly(withCommonKeys({"joints", "tolerance", "max_velocity"}));
  JointPositionTask::Params params;
  params.joints = jointList(model, entry);
  params.tolerance = entry.getInRange("tolerance", 0.0, kMaxSpeed);
  params.max_velocity = entry.getInRange("max_velocity", 1e-6, kMaxSpeed);
  const int dimension = static_cast<int>(params.joints.size());
  return std::make_unique<JointPositionTask>(common(entry, dimension, ramp_time),
                                             std::move(params));
}

std::unique_ptr<Task> jointLimitTask(const Model& model, const ConfigNode& entry,
                                     double ramp_time) {
  entry.expectOnly(
      withCommonKeys({"joints", "activation_margin", "hysteresis", "release_velocity"}));
  JointLimitTask::Params params;
  // Without a `joints` list the task watches every arm joint.
  params.joints = entry.has("joints") ? jointList(model, entry) : armJoints(model);
  params.activation_margin = entry.getInRange("activation_margin", 1e-6, M_PI);
  params.hysteresis = entry.getInRange("hysteresis", 0.0, M_PI);
  params.release_velocity = entry.getInRange("release_velocity", 0.0, kMaxSpeed);
  for (int j : params.joints) {
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    if (!std::isfinite(joint.lower) || !std::isfinite(joint.upper)) {
      entry.fail("joint '" + joint.name + "' has no finite limits to watch");
    }
    const double needed = 2.0 * (params.activation_margin + params.hysteresis);
    if (joint.upper - joint.lower <= needed) {
      std::ostringstream msg;
      msg << "joint '" << joint.name << "' range " << joint.upper - joint.lower
          << " is not wider than both bands with hysteresis (" << needed << ")";
      entry["activation_margin"].fail(msg.str());
    }
  }
  const int dimension = static_cast<int>(params.joints.size());
  return std::make_unique<JointLimitTask>(common(entry, dimension, ramp_time), std::move(params));
}

SolverOptions solverOptions(const ConfigNode& node, double& ramp_time) {
  node.expectOnly({"recursion", "singular_value_threshold", "max_damping", "ramp_time",
                   "max_running_transitions"});
  SolverOptions options;
  const ConfigNode recursion = node["recursion"];
  const auto name = recursion.as<std::string>();
  if (name == "projected_residual") {
    options.recursion = Recursion::kProjectedResidual;
  } else if (name == "post_projection") {
    options.recursion = Recursion::kPostProjection;
  } else {
    recursion.fail("unknown recursion '" + name +
                   "' (expected projected_residual or post_projection)");
  }
  options.damping.threshold = node.getInRange("singular_value_threshold", 1e-6, 10.0);
  options.damping.max_damping = node.getInRange("max_damping", 1e-6, 10.0);
  ramp_time = node.getInRange("ramp_time", 0.0, kMaxTime);
  const ConfigNode running = node["max_running_transitions"];
  options.max_running_transitions = running.as<int>();
  if (options.max_running_transitions < 1 ||
      options.max_running_transitions > TransitionSet::kMaxRunning) {
    running.fail("expected an integer in [1, " + std::to_string(TransitionSet::kMaxRunning) + "]");
  }
  return options;
}

VelocityVector velocityLimits(const Model& model, const ConfigNode& node) {
  node.expectOnly(
      {kDofNames[0], kDofNames[1], kDofNames[2], kDofNames[3], kDofNames[4], kDofNames[5]});
  VelocityVector limits(model.nv);
  for (int dof = 0; dof < kVehicleDofs; ++dof) {
    const double limit = node.getInRange(kDofNames[dof], 0.0, kMaxSpeed);
    if (!model.controlled_vehicle_dofs[static_cast<std::size_t>(dof)]) {
      limits[dof] = std::numeric_limits<double>::infinity();
    } else if (limit <= 0.0) {
      node[kDofNames[dof]].fail("a controlled DOF needs a positive velocity limit");
    } else {
      limits[dof] = limit;
    }
  }
  for (const Joint& joint : model.joints) {
    if (joint.zeta_index >= 0) {
      limits[joint.zeta_index] = joint.velocity_limit;
    }
  }
  return limits;
}

}  // namespace

TaskHierarchy::TaskHierarchy(const Model& model, const SolverOptions& options,
                             const VelocityVector& velocity_limits,
                             std::vector<std::unique_ptr<Task>> tasks, std::string source)
    : options_(options),
      velocity_limits_(velocity_limits),
      controlled_(static_cast<std::size_t>(model.nv), true),
      tasks_(std::move(tasks)),
      source_(std::move(source)) {
  if (model.nv > kMaxVelocities || tasks_.size() > static_cast<std::size_t>(kMaxTasks) ||
      velocity_limits_.size() != model.nv) {
    throw std::invalid_argument("TaskHierarchy: at most " + std::to_string(kMaxVelocities) +
                                " velocities and " + std::to_string(kMaxTasks) +
                                " tasks, and one velocity limit per zeta column");
  }
  for (int dof = 0; dof < kVehicleDofs; ++dof) {
    controlled_[static_cast<std::size_t>(dof)] =
        model.controlled_vehicle_dofs[static_cast<std::size_t>(dof)];
  }
}

TaskId TaskHierarchy::find(std::string_view name) const noexcept {
  for (std::size_t i = 0; i < tasks_.size(); ++i) {
    if (tasks_[i]->name() == name) {
      return TaskId(static_cast<int>(i));
    }
  }
  return TaskId();
}

std::string TaskHierarchy::missing(std::string_view name) const {
  std::string message = "no task '" + std::string(name) + "' in " + source_ + " (tasks:";
  for (const auto& task : tasks_) {
    message += ' ' + task->name();
  }
  return message + ")";
}

TaskId TaskHierarchy::require(std::string_view name, std::string_view where) const {
  const TaskId id = find(name);
  if (!id.valid()) {
    throw ConfigError(std::string(where) + ": " + missing(name));
  }
  return id;
}

TaskId TaskHierarchy::require(const ConfigNode& node) const {
  const auto name = node.as<std::string>();
  const TaskId id = find(name);
  if (!id.valid()) {
    node.fail(missing(name));
  }
  return id;
}

TaskHierarchy loadTaskHierarchy(const Model& model, const std::string& path) {
  return parseTaskHierarchy(model, ConfigNode::loadFile(path));
}

TaskHierarchy parseTaskHierarchy(const Model& model, const ConfigNode& root) {
  root.expectOnly({"solver", "vehicle_velocity_limits", "tasks"});
  if (model.nv > kMaxVelocities) {
    root.fail("model has " + std::to_string(model.nv) + " velocities; the solver takes at most " +
              std::to_string(kMaxVelocities));
  }
  double ramp_time = 0.0;
  const SolverOptions options = solverOptions(root["solver"], ramp_time);
  const VelocityVector limits = velocityLimits(model, root["vehicle_velocity_limits"]);
  const ConfigNode list = root["tasks"];
  std::vector<std::unique_ptr<Task>> tasks;
  for (const ConfigNode& entry : list.elements()) {
    if (!entry.isMap()) {
      entry.fail("expected a task (a map with name, type, ...)");
    }
    const auto name = entry.get<std::string>("name");
    if (name.empty()) {
      entry["name"].fail("task name must not be empty");
    }
    for (const auto& task : tasks) {
      if (task->name() == name) {
        entry["name"].fail("duplicate task name '" + name + "'");
      }
    }
    const ConfigNode type = entry["type"];
    const auto type_name = type.as<std::string>();
    if (type_name == "pose") {
      tasks.push_back(poseTask(model, entry, ramp_time));
    } else if (type_name == "heading") {
      tasks.push_back(headingTask(model, entry, ramp_time));
    } else if (type_name == "vehicle_velocity") {
      tasks.push_back(vehicleVelocityTask(model, entry, ramp_time));
    } else if (type_name == "joint_position") {
      tasks.push_back(jointPositionTask(model, entry, ramp_time));
    } else if (type_name == "joint_limits") {
      tasks.push_back(jointLimitTask(model, entry, ramp_time));
    } else {
      type.fail("unknown task type '" + type_name +
                "' (expected joint_limits, pose, heading, vehicle_velocity or joint_position)");
    }
  }
  if (tasks.empty()) {
    list.fail("expected at least one task");
  }
  if (tasks.size() > static_cast<std::size_t>(kMaxTasks)) {
    list.fail("at most " + std::to_string(kMaxTasks) + " tasks");
  }
  return TaskHierarchy(model, options, limits, std::move(tasks), root.sourceName());
}

const char* toString(Recursion recursion) noexcept {
  return recursion == Recursion::kProjectedResidual ? "projected_residual" : "post_projection";
}

const char* toString(TaskType type) noexcept {
  switch (type) {
    case TaskType::kPose:
      return "pose";
    case TaskType::kHeading:
      return "heading";
    case TaskType::kVehicleVelocity:
      return "vehicle_velocity";
    case TaskType::kJointPosition:
      return "joint_position";
    case TaskType::kJointLimits:
      return "joint_limits";
  }
  return "unknown";
}

}  // namespace uvms
