#include "mission/runtime/task_priority_stage.hpp"

#include "libuvms/common/assert.hpp"

namespace uvms::mission {
namespace {

/// The task named at `node`, which must be of `type` (ConfigError there).
uvms::TaskId resolveTask(const TaskHierarchy& hierarchy, const ConfigNode& node, TaskType type,
                         const char* type_name) {
  const uvms::TaskId task = hierarchy.require(node);
  if (hierarchy.task(task).type() != type) {
    node.fail("task '" + node.as<std::string>() + "' is not a " + type_name + " task");
  }
  return task;
}

}  // namespace

TaskPriorityStage::TaskPriorityStage(const Model& model, const RuntimeConfig& config)
    : hierarchy_(parseTaskHierarchy(model, config.task_priority)), solver_(model, hierarchy_) {
  const RuntimeRoles& roles = config.roles;
  roles_.vehicle_position =
      resolveTask(hierarchy_, roles.vehicle_position, TaskType::kPose, "pose");
  roles_.vehicle_heading =
      resolveTask(hierarchy_, roles.vehicle_heading, TaskType::kHeading, "heading");
  roles_.vehicle_velocity = resolveTask(hierarchy_, roles.vehicle_velocity,
                                        TaskType::kVehicleVelocity, "vehicle_velocity");
  roles_.probe_pose = resolveTask(hierarchy_, roles.probe_pose, TaskType::kPose, "pose");
  roles_.probe_compliant_pose =
      resolveTask(hierarchy_, roles.probe_compliant_pose, TaskType::kPose, "pose");
}

SolveStatus TaskPriorityStage::update(const TaskPriorityInput& in) noexcept {
  UVMS_ASSERT(in.kinematics != nullptr && in.contact != nullptr && in.contact->detail != nullptr);
  if (in.contact->touching) {
    // The compliant frame's own velocity as feed-forward: without it the
    // force loop is stable only while TP gain * k_env / K_S * dt < 2
    // (docs/architecture.md, libuvms/force), which stiff steel violates.
    const AdmittanceOutput& admittance = in.contact->detail->admittance;
    const CommandResult setpoint =
        solver_.setSetpoint(roles_.probe_compliant_pose, admittance.compliant_pose);
    const CommandResult feedforward =
        solver_.setFeedForward(roles_.probe_compliant_pose, admittance.compliant_velocity);
    // A pose and a twist are a pose task's own kinds (its type was checked
    // when the role was resolved).
    UVMS_ASSERT(setpoint == CommandResult::kOk && feedforward == CommandResult::kOk);
  }
  return solver_.solve(*in.kinematics, in.vehicle_velocity, in.now);
}

}  // namespace uvms::mission
