#pragma once

// The mission's behaviour-tree nodes (section VIII of the paper), bound to a
// Robot. Each family registers its node types with their ports; the port
// lists below are the reference for tree authors (docs/behavior-trees.md
// describes the YAML). Times in seconds, lengths in metres, forces in newtons.
//
// Tasks
//   GoToPose(task, target: pose, offset: vector3 = 0, position_tolerance = 0.05,
//            orientation_tolerance = 0.1, timeout = 60)
//       Sets `task`'s target to target * Translation(offset) (offset in the
//       target's frame), enables it, and succeeds when the task's position and
//       orientation errors are within the tolerances; fails at the timeout.
//   GoToCompliantPose(target: pose, force, force_tolerance = 2, position_tolerance = 0.03,
//                     settle_time = 1, timeout = 40)
//       Touches with the adaptive admittance: succeeds when force and position
//       have been within tolerance for settle_time; ends the touch on exit.
//   SwitchTasks(enable: string = "", disable: string = "")  comma-separated names.
//   SetVehicleVelocity(twist: vector = 0 (6), task = "auv_velocity")  feed-forward of task 4.
// Controllers
//   SwitchControllers(start: string = "", stop: string = "")
//   FollowManipulatorTrajectory(arm, trajectory, timeout = 60)
// Magnet
//   ExtendMagnet(tolerance = 0.002, timeout = 20), RetractMagnet(same)
//   MagnetContactDetected(threshold)  condition: filtered surge acceleration < threshold (< 0).
// Vehicle
//   SetVehicleControlMode(velocity_dofs: string)  e.g. "heave"; the rest thrust mode.
//   RecordVehiclePose(pose: output pose)
//   IsAttached(docked_pose: pose, max_drift = 0.1)  condition: vehicle within max_drift.
//   TestAttachment(surge_velocity = -0.1, duration = 3, max_drift = 0.05, task = "auv_velocity")
//       Pushes for `duration`; succeeds if the vehicle moved less than max_drift.
//   Surface(depth = 0.5, tolerance = 0.3, timeout = 120, task = "auv_position")
// Force
//   TareForceSensor(), SetFeedForward(factor)
// Localization and setpoints
//   LocalizeStructure(attach: output pose, probes: output pose_stack, timeout = 60)
//   PopSetpoint(stack: inout pose_stack, setpoint: output pose)  fails when empty.
//   IsSetpointsStackEmpty(stack: pose_stack)  condition.
// Bookkeeping
//   SetPhase(phase: string)  reports the mission phase (progress, summary, telemetry).

#include "mission/bt/bindings.hpp"
#include "mission/bt/factory.hpp"
#include "mission/nodes/robot.hpp"

namespace uvms::mission {

// Registration needs no robot: the node types take their interfaces from
// the bt::Bindings given to buildTree/loadTree (missionBindings below).
void registerTaskNodes(bt::NodeFactory& factory);
void registerControllerNodes(bt::NodeFactory& factory);
void registerMagnetNodes(bt::NodeFactory& factory);
void registerVehicleNodes(bt::NodeFactory& factory);
void registerForceNodes(bt::NodeFactory& factory);
void registerLocalizationNodes(bt::NodeFactory& factory);
void registerBookkeepingNodes(bt::NodeFactory& factory);

/// All of the above.
void registerMissionNodes(bt::NodeFactory& factory);

/// What the mission nodes act on: the robot's interfaces (one object may
/// implement several) and the mission loop's bookkeeping.
struct MissionInterfaces {
  TaskInterface& tasks;
  ArmsInterface& arms;
  VehicleInterface& vehicle;
  ForceInterface& force;
  MagnetInterface& magnet;
  LocalizationInterface& localization;
  MissionBookkeeping& bookkeeping;
};

/// Bindings for buildTree/loadTree that give the mission nodes `interfaces`
/// (which must outlive the trees built with them).
bt::Bindings missionBindings(const MissionInterfaces& interfaces);

}  // namespace uvms::mission
