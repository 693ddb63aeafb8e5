// The vehicle's control tick (VehicleRuntime::controlTick: devices, FK,
// contact force, task priority with every arm task, controllers, vehicle
// control, allocation) against its 10 ms budget at 100 Hz, on the
// simulator's devices; and a whole lock-step iteration of uvms_mission's
// loop without telemetry (control tick + one 10 ms simulator step).

#include <benchmark/benchmark.h>

#include "drivers/sim/simulator.hpp"
#include "libuvms/config/config_node.hpp"
#include "mission/runtime/runtime_config.hpp"
#include "mission/runtime/vehicle_runtime.hpp"

namespace {

using uvms::drivers::sim::Simulator;

// Localization plays no part in the tick.
class NoLocalizer final : public uvms::mission::StructureLocalizer {
 public:
  void start(double) override {}
  uvms::mission::Progress poll(double, uvms::mission::StructureFix&) override {
    return uvms::mission::Progress::kRunning;
  }
};

struct Stack {
  Stack()
      : config(uvms::mission::loadRuntimeConfig(
            uvms::ConfigNode::loadFile(UVMS_SOURCE_DIR "/apps/config/girona1000.yaml"))),
        model(uvms::buildModel(config.urdf, config.model)),
        plant(uvms::drivers::sim::loadPlantParameters(
            UVMS_SOURCE_DIR "/apps/config/sim/girona1000_plant.yaml", model)),
        sim(model, plant,
            uvms::drivers::sim::loadScenario(
                UVMS_SOURCE_DIR "/apps/config/sim/default_scenario.yaml", model, plant)),
        runtime(config,
                {sim.ecaArm(), sim.bravoArm(), sim.piston(), sim.thrusters(), sim.forceTorque(),
                 sim.navigation()},
                localizer) {
    runtime.start(0.0);
    // The heaviest tick of the mission: station keeping plus both arm
    // end-effector tasks active.
    const Eigen::Isometry3d tip = runtime.data().oMf[model.roleFrame("probe_tip")];
    runtime.setTaskEnabled("eca_ee_pose", true);
    runtime.setTaskTarget("eca_ee_pose", runtime.data().oMf[model.roleFrame("magnet")] *
                                             Eigen::Translation3d(0.0, 0.0, 0.2));
    runtime.setTaskEnabled("bravo_ee_pose", true);
    runtime.setTaskTarget("bravo_ee_pose", tip * Eigen::Translation3d(0.05, 0.0, 0.1));
  }
  uvms::mission::RuntimeConfig config;
  uvms::Model model;
  uvms::drivers::sim::PlantParameters plant;
  Simulator sim;
  NoLocalizer localizer;
  uvms::mission::VehicleRuntime runtime;
};

void BM_ControlTick(benchmark::State& state) {
  Stack stack;
  for (auto _ : state) {
    stack.runtime.controlTick(stack.sim.clock().now());
    benchmark::DoNotOptimize(stack.runtime.state().thruster_setpoints.data());
    // The world moves between ticks (else the devices' watchdogs fire and
    // the tick takes its short hold path); that is not the tick's time.
    state.PauseTiming();
    stack.sim.step(0.01);
    state.ResumeTiming();
    if (stack.runtime.state().status != uvms::mission::TickStatus::kOk) {
      state.SkipWithError("the tick held the vehicle");
      break;
    }
  }
}
BENCHMARK(BM_ControlTick);

void BM_LockStepIteration(benchmark::State& state) {
  Stack stack;
  for (auto _ : state) {
    stack.runtime.controlTick(stack.sim.clock().now());
    stack.sim.step(0.01);
  }
  if (stack.runtime.state().status != uvms::mission::TickStatus::kOk) {
    state.SkipWithError("the tick held the vehicle");
  }
  state.counters["rate"] = benchmark::Counter(0.01 * static_cast<double>(state.iterations()),
                                              benchmark::Counter::kIsRate);
}
BENCHMARK(BM_LockStepIteration);

}  // namespace

BENCHMARK_MAIN();
