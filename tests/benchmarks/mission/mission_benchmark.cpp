// The vehicle's control tick, three ways:
//
// * BM_ControlStackReplay: the control stack alone over every phase of the
//   default mission. The mission runs once on the simulator (not timed) and
//   every control tick's measurements are recorded; then the stack runs
//   again on devices that play the recording back, with the real tree
//   deciding (the localizer returns the recorded fix at the recorded tick).
//   With the same inputs and the same tree the replay repeats the mission
//   tick for tick (the benchmark checks it ends as the recording did), and
//   MissionLoop times each control tick on the thread's CPU clock: median,
//   p99 and max are the counters.
// * BM_ControlTick: one tick of the heaviest steady configuration (station
//   keeping plus both arm end-effector tasks) on the simulator's devices.
// * BM_LockStepIteration: a whole lock-step iteration of uvms_mission's loop
//   without telemetry (control tick + one 10 ms simulator step).

#include <memory>
#include <vector>

#include <benchmark/benchmark.h>

#include "apps/common/thread_cpu_clock.hpp"
#include "drivers/nav/filtered_navigation.hpp"
#include "drivers/sim/plant_parameters.hpp"
#include "drivers/sim/scenario.hpp"
#include "drivers/sim/simulator.hpp"
#include "libuvms/config/config_node.hpp"
#include "mission/bt/tree.hpp"
#include "mission/nodes/mission_nodes.hpp"
#include "mission/runtime/camera_health.hpp"
#include "mission/runtime/camera_structure_localizer.hpp"
#include "mission/runtime/cp_probe.hpp"
#include "mission/runtime/localizer_config.hpp"
#include "mission/runtime/mission_loop.hpp"
#include "mission/runtime/mission_progress.hpp"
#include "mission/runtime/runtime_config.hpp"
#include "mission/runtime/vehicle_runtime.hpp"

namespace {

using uvms::mission::SensedState;
using uvms::mission::VehicleDevices;
using uvms::mission::VehicleRuntime;
namespace sim = uvms::drivers::sim;

constexpr const char* kVehicle = UVMS_SOURCE_DIR "/apps/config/girona1000.yaml";
constexpr const char* kTree = UVMS_SOURCE_DIR "/mission/trees/cp_survey.yaml";

uvms::mission::RuntimeConfig vehicleConfig() {
  return uvms::mission::loadRuntimeConfig(uvms::ConfigNode::loadFile(kVehicle));
}

/// The simulated world of the default scenario.
struct World {
  World()
      : config(vehicleConfig()),
        model(uvms::buildModel(config.urdf, config.model)),
        plant(sim::loadPlantParameters(UVMS_SOURCE_DIR "/apps/config/sim/girona1000_plant.yaml",
                                       model)),
        sim(model, plant,
            sim::loadScenario(UVMS_SOURCE_DIR "/apps/config/sim/default_scenario.yaml", model,
                              plant)),
        navigation(sim.navigationSensors(), config.navigation) {
    sim.navigationSensors().setDriverSettings(sim::driverSettings(config.navigation));
  }
  VehicleDevices devices() {
    VehicleDevices out;
    out.joints = {&sim.ecaArm(), &sim.bravoArm(), &sim.piston()};
    out.thrusters = &sim.thrusters();
    out.ft = &sim.forceTorque();
    out.navigation = &navigation;
    out.cp_meter = &sim.cpMeter();
    return out;
  }
  uvms::mission::RuntimeConfig config;
  uvms::Model model;
  sim::PlantParameters plant;
  sim::Simulator sim;
  uvms::drivers::FilteredNavigation navigation;
};

/// The mission's tree over `runtime`, with its inputs from girona1000.yaml.
std::unique_ptr<uvms::bt::Tree> missionTree(VehicleRuntime& runtime,
                                            uvms::mission::CpProbe& cp_probe,
                                            uvms::mission::MissionProgress& progress,
                                            const uvms::Clock& clock) {
  uvms::bt::NodeFactory factory;
  uvms::mission::registerMissionNodes(factory);
  const uvms::bt::Bindings bindings = uvms::mission::missionBindings(
      {runtime, runtime, runtime, runtime, runtime, runtime, cp_probe, runtime, progress});
  std::unique_ptr<uvms::bt::Tree> tree = uvms::bt::loadTree(kTree, factory, clock, bindings);
  const uvms::ConfigNode inputs = uvms::ConfigNode::loadFile(kVehicle)["mission"];
  for (const char* key : {"feedforward_factor", "contact_force", "contact_threshold"}) {
    tree->blackboard().set(key, inputs.get<double>(key));
  }
  return tree;
}

/// What the control stack read at every tick of one mission.
struct Recording {
  std::vector<double> times;
  std::vector<SensedState> ticks;
  std::vector<uvms::drivers::CpReading> cp_readings;  ///< the CP meter's, per tick
  long fix_tick = -1;  ///< control tick at which the localization succeeded
  uvms::mission::StructureFix fix;
  uvms::CylinderFit fit;  ///< the localizer's at the end (the CP probe's tip location)
  uvms::bt::Status status = uvms::bt::Status::Failure;
};

class Recorder final : public uvms::mission::LoopObserver {
 public:
  Recorder(const VehicleRuntime& runtime, const uvms::drivers::CpMeterDevice& cp_meter,
           Recording& out)
      : runtime_(runtime), cp_meter_(cp_meter), out_(out) {}
  void afterControlTick(double now) override {
    out_.times.push_back(now);
    out_.ticks.push_back(runtime_.state().sensed);
    out_.cp_readings.push_back(cp_meter_.reading());
  }
  void afterTreeTick(double) override {
    if (out_.fix_tick < 0 && !runtime_.structureFix().probes.empty()) {
      out_.fix_tick = static_cast<long>(out_.ticks.size()) - 1;
      out_.fix = runtime_.structureFix();
    }
  }

 private:
  const VehicleRuntime& runtime_;
  const uvms::drivers::CpMeterDevice& cp_meter_;
  Recording& out_;
};

class SimDriver final : public uvms::mission::LoopDriver {
 public:
  explicit SimDriver(sim::Simulator& world) : sim_(world) {}
  double now() const noexcept override { return sim_.clock().now(); }
  void waitForTick() noexcept override {}
  void afterTick(double period) noexcept override { sim_.step(period); }

 private:
  sim::Simulator& sim_;
};

Recording recordDefaultMission() {
  World world;
  const uvms::mission::LocalizerConfig localizer_config =
      uvms::mission::loadLocalizerConfig(world.config.localization, world.config.camera);
  uvms::mission::CameraStructureLocalizer localizer(
      localizer_config,
      [&world](uvms::drivers::CameraFrame& frame) { return world.sim.camera().tryGrab(frame); },
      [&world] { return world.sim.camera().newestExposure(); }, world.plant.camera_frame_timeout,
      world.sim.clock());
  VehicleRuntime runtime(world.config, world.devices(), localizer);
  uvms::mission::MissionProgress progress;
  uvms::mission::CpProbe cp_probe(world.sim.cpMeter(), runtime.pipeline().model(),
                                  runtime.pipeline().data(), localizer.latestFit());
  const auto tree = missionTree(runtime, cp_probe, progress, world.sim.clock());
  Recording recording;
  Recorder recorder(runtime, world.sim.cpMeter(), recording);
  SimDriver driver(world.sim);
  const uvms::apps::ThreadCpuClock cpu;
  uvms::mission::MissionLoop loop(runtime, *tree, driver, cpu, world.config.tree_rate, 1800.0,
                                  world.config.startup_timeout);
  loop.addObserver(recorder);
  recording.status = loop.run().status;
  recording.fit = localizer.latestFit();
  return recording;
}

/// Where the replay stands: the recorded tick the devices play.
struct Cursor {
  const Recording* recording = nullptr;
  std::size_t tick = 0;
  const SensedState& sensed() const noexcept { return recording->ticks[tick]; }
};

template <typename Base>
class Replayed : public Base {
 public:
  Replayed(const char* name, const Cursor& cursor) : name_(name), cursor_(cursor) {}
  const char* name() const noexcept override { return name_; }
  void start(double) override {}
  void update(double) noexcept override {}
  void stop() noexcept override {}
  uvms::drivers::DeviceHealth health() const noexcept override {
    return {uvms::drivers::DeviceState::kOk, 0.0, "ok"};
  }

 protected:
  const char* name_;
  const Cursor& cursor_;
};

/// Joints of one device, played from the recording by their q indices.
class ReplayedJoints final : public Replayed<uvms::drivers::JointDevice> {
 public:
  ReplayedJoints(const uvms::drivers::JointDevice& recorded, const uvms::Model& model,
                 const Cursor& cursor)
      : Replayed(recorded.name(), cursor), names_(recorded.jointNames()) {
    for (const std::string& joint : names_) {
      q_.push_back(model.joints[static_cast<std::size_t>(model.findJoint(joint))].q_index);
    }
    const auto n = static_cast<Eigen::Index>(names_.size());
    feedback_.position = Eigen::VectorXd::Zero(n);
    feedback_.velocity = Eigen::VectorXd::Zero(n);
    feedback_.effort = Eigen::VectorXd::Zero(n);
  }
  void update(double now) noexcept override {
    const SensedState& sensed = cursor_.sensed();
    for (std::size_t k = 0; k < q_.size(); ++k) {
      const auto i = static_cast<Eigen::Index>(k);
      feedback_.position[i] = sensed.q[q_[k]];
      feedback_.velocity[i] = sensed.qdot[q_[k]];
      feedback_.effort[i] = sensed.effort[q_[k]];
    }
    feedback_.stamp = now;
  }
  const std::vector<std::string>& jointNames() const noexcept override { return names_; }
  const uvms::drivers::JointFeedback& feedback() const noexcept override { return feedback_; }
  void commandVelocity(const Eigen::Ref<const Eigen::VectorXd>&) noexcept override {}
  bool commandPosition(const Eigen::Ref<const Eigen::VectorXd>&) noexcept override { return true; }

 private:
  std::vector<std::string> names_;
  std::vector<int> q_;
  uvms::drivers::JointFeedback feedback_;
};

class ReplayedNavigation final : public Replayed<uvms::drivers::NavigationDevice> {
 public:
  using Replayed::Replayed;
  void update(double now) noexcept override {
    const SensedState& sensed = cursor_.sensed();
    sample_.stamp = now;
    sample_.position = sensed.vehicle_pose.translation();
    sample_.orientation = Eigen::Quaterniond(sensed.vehicle_pose.linear());
    sample_.linear_velocity = sensed.vehicle_velocity.head<3>();
    sample_.angular_velocity = sensed.vehicle_velocity.tail<3>();
  }
  const uvms::drivers::NavigationSample& sample() const noexcept override { return sample_; }

 private:
  uvms::drivers::NavigationSample sample_;
};

class ReplayedFt final : public Replayed<uvms::drivers::ForceTorqueDevice> {
 public:
  using Replayed::Replayed;
  void update(double now) noexcept override {
    sample_.stamp = now;
    sample_.wrench = cursor_.sensed().ft_raw;
  }
  const uvms::drivers::WrenchSample& sample() const noexcept override { return sample_; }
  // The recording already holds the tared readings.
  void requestTare() noexcept override {}

 private:
  uvms::drivers::WrenchSample sample_;
};

class ReplayedCpMeter final : public Replayed<uvms::drivers::CpMeterDevice> {
 public:
  using Replayed::Replayed;
  const uvms::drivers::CpReading& reading() const noexcept override {
    return cursor_.recording->cp_readings[cursor_.tick];
  }
  const char* referenceElectrode() const noexcept override { return "Ag/AgCl/seawater"; }
};

class ReplayedThrusters final : public Replayed<uvms::drivers::ThrusterDevice> {
 public:
  ReplayedThrusters(int count, const Cursor& cursor)
      : Replayed("thrusters", cursor), count_(count) {}
  int thrusterCount() const noexcept override { return count_; }
  void commandSetpoints(const Eigen::Ref<const Eigen::VectorXd>&) noexcept override {}
  const uvms::drivers::ThrusterFeedback& feedback() const noexcept override { return feedback_; }

 private:
  int count_;
  uvms::drivers::ThrusterFeedback feedback_;
};

/// The recorded fix, from the recorded tick on.
class ReplayedLocalizer final : public uvms::mission::StructureLocalizer {
 public:
  explicit ReplayedLocalizer(const Cursor& cursor) : cursor_(cursor) {}
  bool recordPose(double, const Eigen::Isometry3d&) noexcept override { return true; }
  void start(double) override {}
  uvms::mission::Progress poll(double, uvms::mission::StructureFix& fix) override {
    if (static_cast<long>(cursor_.tick) < cursor_.recording->fix_tick) {
      return uvms::mission::Progress::kRunning;
    }
    fix = cursor_.recording->fix;
    return uvms::mission::Progress::kSucceeded;
  }
  const uvms::drivers::Device& camera() const noexcept override { return camera_; }

 private:
  const Cursor& cursor_;
  uvms::ManualClock clock_;
  uvms::mission::CameraHealth camera_{1.0, clock_, [] { return -1.0; }};
};

/// Time and inputs advance through the recording.
class ReplayDriver final : public uvms::mission::LoopDriver {
 public:
  explicit ReplayDriver(Cursor& cursor) : cursor_(cursor) {}
  double now() const noexcept override {
    const std::vector<double>& times = cursor_.recording->times;
    return times[std::min(cursor_.tick, times.size() - 1)];
  }
  void waitForTick() noexcept override {}
  void afterTick(double) noexcept override { ++cursor_.tick; }

 private:
  Cursor& cursor_;
};

/// The clock the tree reads during the replay: the recorded mission time.
class ReplayClock final : public uvms::Clock {
 public:
  explicit ReplayClock(const ReplayDriver& driver) : driver_(driver) {}
  double now() const noexcept override { return driver_.now(); }

 private:
  const ReplayDriver& driver_;
};

void BM_ControlStackReplay(benchmark::State& state) {
  static const Recording recording = recordDefaultMission();
  if (recording.status != uvms::bt::Status::Success || recording.fix_tick < 0) {
    state.SkipWithError("the recorded default mission did not succeed");
    return;
  }
  uvms::mission::TickTimeSummary tick_cpu;
  for (auto _ : state) {
    state.PauseTiming();
    World world;  // only for the devices' names and counts
    Cursor cursor{&recording, 0};
    ReplayedJoints eca(world.sim.ecaArm(), world.model, cursor);
    ReplayedJoints bravo(world.sim.bravoArm(), world.model, cursor);
    ReplayedJoints piston(world.sim.piston(), world.model, cursor);
    ReplayedNavigation navigation("navigation", cursor);
    ReplayedFt ft("ft", cursor);
    ReplayedThrusters thrusters(world.sim.thrusters().thrusterCount(), cursor);
    ReplayedLocalizer localizer(cursor);
    ReplayedCpMeter cp_meter("cp_meter", cursor);
    VehicleDevices devices;
    devices.joints = {&eca, &bravo, &piston};
    devices.thrusters = &thrusters;
    devices.ft = &ft;
    devices.navigation = &navigation;
    devices.cp_meter = &cp_meter;
    VehicleRuntime runtime(world.config, devices, localizer);
    uvms::mission::MissionProgress progress;
    uvms::mission::CpProbe cp_probe(cp_meter, runtime.pipeline().model(), runtime.pipeline().data(),
                                    recording.fit);
    ReplayDriver driver(cursor);
    const ReplayClock clock(driver);
    const auto tree = missionTree(runtime, cp_probe, progress, clock);
    const uvms::apps::ThreadCpuClock cpu;
    uvms::mission::MissionLoop loop(runtime, *tree, driver, cpu, world.config.tree_rate, 1800.0,
                                    world.config.startup_timeout);
    state.ResumeTiming();
    const uvms::mission::LoopResult result = loop.run();
    state.PauseTiming();
    if (result.status != recording.status ||
        static_cast<std::size_t>(result.control_ticks) != recording.ticks.size()) {
      state.SkipWithError("the replay diverged from the recorded mission");
      return;
    }
    tick_cpu = result.tick_cpu;
    state.ResumeTiming();
  }
  state.counters["ticks"] = static_cast<double>(tick_cpu.ticks);
  state.counters["median_us"] = tick_cpu.median * 1e6;
  state.counters["p99_us"] = tick_cpu.p99 * 1e6;
  state.counters["max_us"] = tick_cpu.max * 1e6;
}
BENCHMARK(BM_ControlStackReplay)->Iterations(1)->Unit(benchmark::kMillisecond);

// Localization plays no part in the tick.
class NoLocalizer final : public uvms::mission::StructureLocalizer {
 public:
  bool recordPose(double, const Eigen::Isometry3d&) noexcept override { return true; }
  void start(double) override {}
  uvms::mission::Progress poll(double, uvms::mission::StructureFix&) override {
    return uvms::mission::Progress::kRunning;
  }
  const uvms::drivers::Device& camera() const noexcept override { return camera_; }

 private:
  uvms::ManualClock clock_;
  uvms::mission::CameraHealth camera_{1.0, clock_, [] { return -1.0; }};
};

/// The heaviest steady tick of the mission: station keeping plus both arm
/// end-effector tasks.
struct Stack {
  Stack() : runtime(world.config, world.devices(), localizer) {
    runtime.startDevices(0.0);
    runtime.start(0.0);
    const uvms::Data& data = runtime.pipeline().data();
    const auto frame = [&](const char* role) {
      return data.oMf[static_cast<std::size_t>(world.model.roleFrame(role))];
    };
    const Eigen::Isometry3d eca_target = frame("magnet") * Eigen::Translation3d(0.0, 0.0, 0.2);
    const Eigen::Isometry3d bravo_target =
        frame("probe_tip") * Eigen::Translation3d(0.05, 0.0, 0.1);
    for (const auto& [name, target] :
         {std::pair{"eca_ee_pose", eca_target}, std::pair{"bravo_ee_pose", bravo_target}}) {
      const uvms::mission::TaskId task = *runtime.findTask(name);
      if (!runtime.setTaskEnabled(task, true) || !runtime.setTaskTarget(task, target)) {
        throw std::runtime_error(std::string("cannot enable ") + name);
      }
    }
  }
  World world;
  NoLocalizer localizer;
  VehicleRuntime runtime;
};

void BM_ControlTick(benchmark::State& state) {
  Stack stack;
  for (auto _ : state) {
    stack.runtime.controlTick(stack.world.sim.clock().now());
    benchmark::DoNotOptimize(stack.runtime.state().commands.thruster_setpoints.data());
    // The world moves between ticks (else the devices' watchdogs fire and
    // the tick takes its short hold path); that is not the tick's time.
    state.PauseTiming();
    stack.world.sim.step(0.01);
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
    stack.runtime.controlTick(stack.world.sim.clock().now());
    stack.world.sim.step(0.01);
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
