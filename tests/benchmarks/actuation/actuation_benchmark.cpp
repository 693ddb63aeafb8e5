// Per-tick cost of actuation on the Girona1000 configuration: the vehicle
// velocity controller, thrust allocation with the thrust->setpoint
// polynomials, the simulator's inverse polynomial, and the joint controllers
// (Bravo trajectory, ECA velocity, piston position) behind the controller
// manager. Inputs change every iteration so nothing is constant-folded.

#include <cmath>
#include <stdexcept>

#include <benchmark/benchmark.h>

#include "libuvms/control/controller_manager.hpp"
#include "libuvms/control/joint_group_velocity_controller.hpp"
#include "libuvms/control/joint_position_controller.hpp"
#include "libuvms/control/joint_trajectory_controller.hpp"
#include "libuvms/model/model.hpp"
#include "libuvms/vehicle/thrust_allocator.hpp"
#include "libuvms/vehicle/thruster_layout.hpp"
#include "libuvms/vehicle/vehicle_controller.hpp"

namespace {

constexpr double kDt = 0.01;
const std::string kConfig = UVMS_SOURCE_DIR "/apps/config/";

const uvms::Model& girona1000() {
  static const uvms::Model model =
      uvms::buildModel(kConfig + "girona1000.urdf", kConfig + "girona1000_model.yaml");
  return model;
}

const uvms::ThrusterLayout& layout() {
  static const uvms::ThrusterLayout l =
      uvms::loadThrusterLayout(kConfig + "girona1000_thrusters.yaml");
  return l;
}

// The arms as the hardware layer registers them, with the Bravo following
// its unfold trajectory and its state tracking the spline (ideal servos), so
// that the supervision runs its normal path every tick.
struct Arms {
  Arms() : manager(girona1000(), hardware) {
    const uvms::Model& model = girona1000();
    for (int q : model.q_joints) {
      const uvms::Joint& joint = model.joints[static_cast<std::size_t>(q)];
      if (joint.zeta_index >= 0) {
        hardware.registerJoint(joint.name, {uvms::CommandInterface::kVelocity});
      } else {
        hardware.registerJoint(joint.name, {uvms::CommandInterface::kPosition});
      }
    }
    manager.loadControllers(kConfig + "girona1000_controllers.yaml");
    unfold =
        uvms::loadTrajectories(kConfig + "girona1000_trajectories.yaml", model).at("bravo_unfold");
    for (int j = 0; j < 6; ++j) {
      hardware.setState(hardware.findJoint(unfold.joint_names[static_cast<std::size_t>(j)]),
                        unfold.points.front().positions[j], 0.0, 0.0);
    }
    const uvms::SwitchResult switched = manager.switchControllers(
        {"bravo_trajectory", "eca_velocity", "eca_piston_position"}, {}, now);
    if (!switched) {
      throw std::logic_error("bench_actuation: " + switched.error);
    }
    jtc = &manager.get<uvms::JointTrajectoryController>("bravo_trajectory");
    eca = &manager.get<uvms::JointGroupVelocityController>("eca_velocity");
    piston = &manager.get<uvms::JointPositionController>("eca_piston_position");
    zeta = Eigen::VectorXd::Zero(model.nv);
    if (jtc->follow(unfold, now) != uvms::FollowResult::kAccepted) {
      throw std::logic_error("bench_actuation: bravo_unfold refused");
    }
  }

  void tick() noexcept {
    if (now > jtc->endTime() && jtc->follow(unfold, now) != uvms::FollowResult::kAccepted) {
      ++refused;
    }
    zeta[7] = 0.1 * std::sin(now);
    refused += eca->setCommandFromZeta(zeta) ? 0 : 1;
    refused += piston->setSetpoint(0.04 + 0.03 * std::sin(now)) ? 0 : 1;
    manager.update(now, kDt);
    const auto& p = jtc->desiredPositions();
    const auto& v = jtc->desiredVelocities();
    for (std::size_t j = 0; j < jtc->joints().size(); ++j) {
      hardware.setState(jtc->joints()[j].hardware_index, p[static_cast<Eigen::Index>(j)],
                        v[static_cast<Eigen::Index>(j)], 0.0);
    }
    now += kDt;
  }

  uvms::HardwareInterface hardware;
  uvms::ControllerManager manager;
  uvms::JointTrajectory unfold;
  uvms::JointTrajectoryController* jtc = nullptr;
  uvms::JointGroupVelocityController* eca = nullptr;
  uvms::JointPositionController* piston = nullptr;
  Eigen::VectorXd zeta;
  double now = 0.0;
  int refused = 0;  ///< commands a controller refused (a broken benchmark)
};

void BM_VehicleControllerUpdate(benchmark::State& state) {
  uvms::VehicleController controller(
      uvms::loadVehicleControllerConfig(kConfig + "girona1000_vehicle_controller.yaml"));
  uvms::VehicleControlInput input;
  input.velocity_setpoint << 0.3, -0.1, 0.2, 0.0, 0.0, 0.1;
  double t = 0.0;
  for (auto _ : state) {
    input.velocity[uvms::kSurge] = 0.25 + 0.01 * std::sin(t);
    t += kDt;
    if (controller.update(input, kDt) != uvms::VehicleControlStatus::kOk) {
      state.SkipWithError("vehicle control failed");
      break;
    }
    benchmark::DoNotOptimize(controller.wrench().data());
  }
}
BENCHMARK(BM_VehicleControllerUpdate);

void BM_ThrustAllocationAndSetpoints(benchmark::State& state) {
  const uvms::ThrustAllocator allocator(layout());
  uvms::Allocation result(allocator.thrusterCount());
  Eigen::VectorXd setpoints(allocator.thrusterCount());
  uvms::Vector6d wrench;
  wrench << 120.0, -40.0, 30.0, 0.0, 5.0, 12.0;
  double t = 0.0;
  for (auto _ : state) {
    wrench[uvms::kSurge] = 150.0 * std::sin(t);  // in and out of saturation
    t += kDt;
    const uvms::AllocationStatus status = allocator.allocate(wrench, result);
    if (status != uvms::AllocationStatus::kOk && status != uvms::AllocationStatus::kSaturated) {
      state.SkipWithError(uvms::toString(status));
      break;
    }
    uvms::thrustToSetpoints(layout(), result.thrust, setpoints);
    benchmark::DoNotOptimize(setpoints.data());
  }
}
BENCHMARK(BM_ThrustAllocationAndSetpoints);

void BM_ThrusterSetpointToThrust(benchmark::State& state) {
  const auto& thrusters = layout().thrusters;
  double s = 0.0;
  for (auto _ : state) {
    s = s > 0.95 ? -0.95 : s + 0.0137;
    double sum = 0.0;
    for (const auto& t : thrusters) {
      sum += t.polynomial.thrustForSetpoint(s);
    }
    benchmark::DoNotOptimize(sum);
  }
  state.counters["thrusters"] = static_cast<double>(thrusters.size());
}
BENCHMARK(BM_ThrusterSetpointToThrust);

void BM_JointControllersUpdate(benchmark::State& state) {
  Arms arms;
  for (auto _ : state) {
    arms.tick();
  }
  if (arms.refused > 0) {
    state.SkipWithError("a controller refused a command");
  }
  benchmark::DoNotOptimize(arms.jtc->status().state);
}
BENCHMARK(BM_JointControllersUpdate);

void BM_ActuationTick(benchmark::State& state) {
  Arms arms;
  uvms::VehicleController controller(
      uvms::loadVehicleControllerConfig(kConfig + "girona1000_vehicle_controller.yaml"));
  const uvms::ThrustAllocator allocator(layout());
  uvms::Allocation result(allocator.thrusterCount());
  Eigen::VectorXd setpoints(allocator.thrusterCount());
  uvms::VehicleControlInput input;
  input.velocity_setpoint << 0.3, -0.1, 0.2, 0.0, 0.0, 0.1;
  input.feedforward_wrench << 0.0, 0.0, 0.0, 0.0, 4.0, 0.0;
  for (auto _ : state) {
    input.velocity[uvms::kSurge] = 0.25 + 0.01 * std::sin(arms.now);
    const uvms::VehicleControlStatus control = controller.update(input, kDt);
    const uvms::AllocationStatus allocation = allocator.allocate(controller.wrench(), result);
    if (control != uvms::VehicleControlStatus::kOk ||
        (allocation != uvms::AllocationStatus::kOk &&
         allocation != uvms::AllocationStatus::kSaturated)) {
      state.SkipWithError("vehicle control or allocation failed");
      break;
    }
    uvms::thrustToSetpoints(layout(), result.thrust, setpoints);
    arms.tick();
    benchmark::DoNotOptimize(setpoints.data());
  }
  if (arms.refused > 0) {
    state.SkipWithError("a controller refused a command");
  }
}
BENCHMARK(BM_ActuationTick);

}  // namespace

BENCHMARK_MAIN();
