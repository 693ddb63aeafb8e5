#pragma once

// The UVMS model: a vehicle (floating base) carrying serial arms, built once
// from a URDF and a YAML file and never modified afterwards. Algorithms take a
// `const Model&` and a preallocated `Data&` (see data.hpp), as in Pinocchio.
//
// Two vectors describe the robot's motion:
//  * q, the joint positions: the arm joints in zeta order, then the
//    auxiliary joints (the ECA magnet piston), size nq;
//  * zeta, the system velocity: the vehicle's body-frame twist
//    [v_x v_y v_z w_x w_y w_z] followed by the arm joint velocities, size nv.
// Auxiliary joints move frames but have no zeta column: their own position
// controllers drive them.

#include <array>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

namespace uvms {

enum class JointType { kFixed, kRevolute, kPrismatic };

/// The six vehicle body-velocity components, in zeta order.
enum VehicleDof : int { kSurge = 0, kSway, kHeave, kRoll, kPitch, kYaw };
inline constexpr int kVehicleDofs = 6;

/// A URDF joint: where its child frame sits on the parent frame and how it moves.
struct Joint {
  std::string name;
  JointType type = JointType::kFixed;
  int parent_frame = -1;
  int child_frame = -1;
  /// Child frame in the parent frame at zero joint position.
  Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();
  /// Unit motion axis in the child frame (revolute: rotation, prismatic: slide).
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  /// Index in q, or -1 for fixed joints.
  int q_index = -1;
  /// Column in zeta, or -1 for fixed and auxiliary joints.
  int zeta_index = -1;
  double lower = 0.0;           ///< [rad] or [m]
  double upper = 0.0;           ///< [rad] or [m]
  double velocity_limit = 0.0;  ///< [rad/s] or [m/s]
  double effort_limit = 0.0;    ///< [N m] or [N]
};

/// A URDF link: a frame, its inertial properties and the joint that places it.
struct Frame {
  std::string name;
  int parent = -1;  ///< -1 for the base frame only
  int joint = -1;   ///< joint whose child this frame is; -1 for the base
  /// Movable joints between the base and this frame, base first: the only
  /// columns of this frame's Jacobian (besides the vehicle's) that can be nonzero.
  std::vector<int> supporting_joints;
  double mass = 0.0;                                         ///< [kg]
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();  ///< [m], in this frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();         ///< [kg m^2], about the COM
};

/// A serial arm: its joints in zeta order, from base to tool.
struct Arm {
  std::string name;
  int base_frame = -1;
  int tool_frame = -1;
  std::vector<int> joints;  ///< indices into Model::joints
  int first_zeta = -1;      ///< zeta column of the first joint
};

/// The immutable description of the robot.
struct Model {
  /// All frames, parents before children; frames[0] is the vehicle body frame.
  std::vector<Frame> frames;
  std::vector<Joint> joints;
  std::vector<Arm> arms;
  /// Actuated joints outside zeta (q indices after the arm joints).
  std::vector<int> auxiliary_joints;
  /// Which vehicle body-velocity components the task-priority solver may use.
  std::array<bool, kVehicleDofs> controlled_vehicle_dofs{};
  /// Frames the system refers to by role ("camera", "probe_tip", ...).
  std::vector<std::pair<std::string, int>> frame_roles;
  /// Names of the zeta columns: vx vy vz wx wy wz, then the arm joint names.
  std::vector<std::string> velocity_names;
  int nq = 0;  ///< size of q
  int nv = 0;  ///< size of zeta
  std::string urdf_source;

  /// Index of the frame called `name`, or -1.
  int findFrame(std::string_view name) const noexcept;
  /// Index of the joint called `name`, or -1.
  int findJoint(std::string_view name) const noexcept;
  /// Index of the frame with `role`; throws std::out_of_range naming the role.
  int roleFrame(std::string_view role) const;
  /// The arm called `name`; throws std::out_of_range naming it.
  const Arm& arm(std::string_view name) const;
  /// Joint index of each entry of q.
  std::vector<int> q_joints;
};

/// True when `ancestor` is `frame` or on its path to the base frame (the one
/// frame-ancestry walk of the code base).
bool isAncestor(const Model& model, int ancestor, int frame) noexcept;

/// Thrown when a URDF is malformed or inconsistent with the model YAML; the
/// message names the file and the offending element.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Builds the model from a URDF file and the YAML description of arms, roles
/// and controlled DOFs. Throws uvms::ConfigError (YAML problems, with
/// file:line:col) or uvms::ModelError (URDF problems, naming the file and the
/// offending element). Never returns a partially built model.
Model buildModel(const std::string& urdf_path, const std::string& config_path);

/// Same as buildModel, from in-memory text; the names stand in for file names
/// in error messages.
Model buildModelFromText(const std::string& urdf_xml, const std::string& urdf_name,
                         const std::string& config_yaml, const std::string& config_name);

}  // namespace uvms
