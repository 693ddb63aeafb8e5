#pragma once

// The simulated physical plant: the vehicle (Fossen model), its thrusters,
// the servoed arm joints and piston, and the contacts of the probe tip, the
// magnet and the vehicle's own collision bodies (hull, arm links) with the
// structure. It knows nothing of devices, sensors or
// time beyond the step it is asked to take (simulator.hpp does that).
//
// Integration: classical fourth-order Runge-Kutta with a fixed step (1 ms by
// default). The fastest dynamics of the plant are the servo and rotor lags
// (time constants >= 50 ms) and the contact oscillation of the vehicle on
// the penalty springs (tens of rad/s), so |lambda h| stays below 0.05, far
// inside RK4's stability region (2.8 on the imaginary axis), where RK4's
// error per step is ~(lambda h)^5 / 120 and, on the undamped oscillations of
// an ideal fluid, its energy error is dissipative (|R(i y)| < 1), never
// growing. Ten steps per 10 ms control tick also place the onset of a
// contact, a discontinuity of the right-hand side, within 1 ms. A
// semi-implicit Euler step would need ~2 kHz for the same contact
// resolution and gives only first-order accuracy on the smooth motion.
//
// Discrete events (magnet attachment and detachment, friction slip, joints
// reaching a limit) are handled between steps, never inside one.

#include <Eigen/Geometry>

#include "drivers/sim/body_contact.hpp"
#include "drivers/sim/cylinder_surface.hpp"
#include "drivers/sim/joint_servo.hpp"
#include "drivers/sim/magnet.hpp"
#include "drivers/sim/mass_properties.hpp"
#include "drivers/sim/plant_parameters.hpp"
#include "drivers/sim/vehicle_dynamics.hpp"
#include "libuvms/kinematics/jacobian.hpp"
#include "libuvms/model/data.hpp"
#include "libuvms/model/model.hpp"

namespace uvms::drivers::sim {

/// The commands that reach the actuators (after devices and link faults).
struct PlantInputs {
  Eigen::VectorXd thruster_setpoints;  ///< normalised, per thruster
  Eigen::VectorXd thruster_health;     ///< per thruster in [0, 1] (1: healthy)
  Eigen::VectorXd joint_velocity;      ///< [rad/s] arm joints in zeta order (nv - 6)
  bool piston_position_mode = true;    ///< position servo (true) or velocity command
  double piston_target = 0.0;          ///< [m] position mode
  double piston_velocity = 0.0;        ///< [m/s] velocity mode
};

/// The plant's continuous state.
struct PlantState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               ///< [m] base_link in NED
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< body to NED
  Vector6d twist = Vector6d::Zero();                                ///< body twist [u v w p q r]
  Eigen::VectorXd rotor;           ///< normalised rotor speeds, per thruster
  Eigen::VectorXd q;               ///< joint positions (q order)
  Eigen::VectorXd joint_velocity;  ///< joint velocities (q order; the piston's is its servo rate)
};

/// Forces at the current state.
struct PlantOutputs {
  Eigen::VectorXd thrust;                                 ///< [N] per thruster
  Vector6d contact_wrench = Vector6d::Zero();             ///< probe + magnet, body
  double probe_penetration = 0.0;                         ///< [m] (> 0: in contact)
  Eigen::Vector3d probe_force = Eigen::Vector3d::Zero();  ///< [N] NED, on the tip
  double magnet_penetration = 0.0;                        ///< [m] of the face centre
  /// [N; N m] NED, on the magnet tool (moment about the face centre).
  Vector6d magnet_wrench = Vector6d::Zero();
  Vector6d magnet_twist = Vector6d::Zero();  ///< NED [v; w] of the face (when in contact)
  /// The hull's and the arm links' contacts with the structure (not in
  /// contact_wrench): their wrench on the vehicle, each body's force
  /// (parameters().collision order) and the largest.
  BodyContactLoads body_contact;
  /// What the wrist FT sensor carries, in its frame: the probe's contact,
  /// the contacts of collision bodies beyond it and the tool's weight in
  /// water (quasi-static), torque about its origin.
  Vector6d ft_wrench = Vector6d::Zero();
};

/// Vehicle, thrusters, servos and contacts, integrated with RK4.
class Plant {
 public:
  /// Throws std::invalid_argument when the model lacks the frames and joints
  /// the plant needs (roles probe_tip, magnet, ft_sensor; arms eca and
  /// bravo; joint eca_piston) or the parameters do not fit it.
  Plant(const Model& model, const PlantParameters& parameters, const MarkedCylinder& structure,
        const MagnetStrength& magnet);

  /// Places the vehicle at `pose` with body twist `twist` and the joints at
  /// `q` (clamped to their limits), at rest otherwise; the magnet is free.
  void reset(const Eigen::Isometry3d& pose, const Vector6d& twist, const Eigen::VectorXd& q);

  /// Sets the sea current [m/s] in NED.
  void setCurrent(const Eigen::Vector3d& current) noexcept;

  /// The actuator commands, to be written before step().
  PlantInputs& inputs() noexcept;
  const PlantInputs& inputs() const noexcept { return inputs_; }

  /// Advances by `h` [s] (one RK4 step) and runs the discrete events;
  /// `time_after` stamps a magnet event, returned through `event` (true if
  /// one happened). Allocation-free.
  bool step(double h, double time_after, MagnetEvent& event) noexcept;

  const PlantState& state() const noexcept { return state_; }
  /// Outputs and frame placements at the current state.
  const PlantOutputs& outputs() const noexcept { return outputs_; }
  const Data& data() const noexcept { return data_; }

  Magnet& magnet() noexcept { return magnet_; }
  const Magnet& magnet() const noexcept { return magnet_; }

  /// [rad] The largest distance of an arm joint from its folded pose (the
  /// buoyancy's trim configuration, which is the trajectories' folded pose).
  double armFoldError() const noexcept;
  /// [m] The piston's extension (0: retracted).
  double pistonExtension() const noexcept { return state_.q[piston_q_]; }

  /// Kinetic (still water) plus potential energy of the vehicle [J].
  double mechanicalEnergy() const noexcept;

  const Model& model() const noexcept { return model_; }
  const PlantParameters& parameters() const noexcept { return parameters_; }
  const Hydrostatics& hydrostatics() const noexcept { return hydrostatics_; }
  const VehicleDynamics& dynamics() const noexcept { return dynamics_; }
  const MarkedCylinder& structure() const noexcept { return structure_; }

 private:
  // Derivative of the flat state; with `record`, also fills outputs_ and data_.
  void evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& dx, bool record) noexcept;
  void refresh() noexcept;  // outputs_ and the cached first RK4 stage at x_
  void unpack() noexcept;   // state_ from x_

  const Model& model_;
  PlantParameters parameters_;
  MarkedCylinder structure_;
  Hydrostatics hydrostatics_;
  VehicleDynamics dynamics_;
  Magnet magnet_;
  ContactParameters magnet_contact_;
  BodyContacts body_contacts_;
  BodyContactLoads body_loads_;               // of the evaluation in progress
  std::vector<JointServoParameters> servos_;  // q order
  std::vector<int> tool_frames_;              // frames carried by the FT sensor
  int probe_frame_ = -1, magnet_frame_ = -1, ft_frame_ = -1, piston_joint_ = -1;
  int piston_q_ = -1;
  int n_thrusters_ = 0, n_arm_ = 0;
  int rotor_index_ = 0, q_index_ = 0, v_index_ = 0;

  Eigen::Vector3d current_ = Eigen::Vector3d::Zero();
  PlantInputs inputs_;
  PlantState state_;
  PlantOutputs outputs_;

  // Work space, sized once.
  Eigen::VectorXd x_, k1_, k2_, k3_, k4_, stage_;
  Eigen::VectorXd thrust_work_, zeta_;
  Jacobian jacobian_;
  Data data_, work_data_;
  bool k1_valid_ = false;
};

}  // namespace uvms::drivers::sim
