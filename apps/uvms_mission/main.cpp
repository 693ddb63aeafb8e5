// uvms_mission: the vehicle binary. Parses its options, validates every
// input, and wires the CP-survey behaviour tree, the control stack and the
// world it flies on (the simulator, SimWorld, or the vehicle's devices,
// HardwareWorld) into mission/runtime's MissionLoop (which owns the
// fixed-rate loop: control tick, tree tick, telemetry, monitor), then writes
// the summary.

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "apps/common/app_main.hpp"
#include "apps/common/cli.hpp"
#include "apps/common/config_paths.hpp"
#include "apps/common/machine_steal.hpp"
#include "apps/common/periodic_timer.hpp"
#include "apps/common/realtime_policy.hpp"
#include "apps/common/stall_witness.hpp"
#include "apps/common/steady_clock.hpp"
#include "apps/common/stop_signals.hpp"
#include "apps/common/thread_census.hpp"
#include "apps/common/thread_cpu_clock.hpp"
#include "apps/telemetry/bt_telemetry_observer.hpp"
#include "apps/telemetry/telemetry_config.hpp"
#include "apps/telemetry/telemetry_publisher.hpp"
#include "apps/uvms_mission/atomic_file.hpp"
#include "apps/uvms_mission/hardware_world.hpp"
#include "apps/uvms_mission/mission_monitor.hpp"
#include "apps/uvms_mission/mission_recorder.hpp"
#include "apps/uvms_mission/mission_summary.hpp"
#include "apps/uvms_mission/mission_telemetry.hpp"
#include "apps/uvms_mission/realtime_report.hpp"
#include "apps/uvms_mission/sim_world.hpp"
#include "drivers/sim/plant_parameters.hpp"
#include "drivers/sim/scenario.hpp"
#include "libuvms/config/config_overrides.hpp"
#include "mission/bt/tree.hpp"
#include "mission/nodes/mission_nodes.hpp"
#include "mission/runtime/cp_probe.hpp"
#include "mission/runtime/mission_loop.hpp"
#include "mission/runtime/mission_progress.hpp"
#include "mission/runtime/runtime_config.hpp"
#include "mission/runtime/vehicle_runtime.hpp"

namespace {

constexpr const char* kUsage =
    "usage: uvms_mission --sim [--scenario FILE] [--seed N] [--record-nav FILE] [OPTIONS]\n"
    "       uvms_mission --hardware FILE [OPTIONS]\n"
    "OPTIONS: [--config FILE] [--tree FILE] [--set KEY.PATH=VALUE ...] [--summary FILE]\n"
    "         [--log FILE] [--max-time S] [--realtime [--rt-priority N] [--rt-cpus LIST]\n"
    "         [--rt-lock-memory] [--rt-witness]] [--quiet] [--help]\n"
    "\n"
    "Runs the cathodic-protection survey: localize the structure, approach, dock with\n"
    "the magnet, probe every point with the force-controlled Bravo and record its CP\n"
    "potential once settled (docs/cp_survey.md), undock, surface.\n"
    "Progress (phase, probe point, mission time) is printed as it happens, the summary\n"
    "at the end. Telemetry goes out over LCM and into the mission log (telemetry.yaml).\n"
    "\n"
    "  --sim              run on the built-in simulator, in lock-step, as fast as the\n"
    "                     machine allows; the controller flies on the navigation filter\n"
    "                     over the simulated sensors\n"
    "  --hardware FILE    run on the vehicle's devices through their drivers, as the\n"
    "                     hardware YAML FILE connects them (girona1000_hw.yaml; on this\n"
    "                     machine girona1000_hw_emulated.yaml against uvms_emulator,\n"
    "                     tools/run_hil.sh): the Bravo and its F/T sensor, the thrusters,\n"
    "                     the ECA drives, the navigation sensors, the CP meter and the\n"
    "                     camera, paced by the vehicle's periodic timer on the steady\n"
    "                     clock; vision runs on a worker thread. Nothing moves before\n"
    "                     every device is ok with fresh feedback and the navigation is\n"
    "                     valid (docs/deployment.md)\n"
    "  --config FILE      vehicle configuration (default: girona1000.yaml of the\n"
    "                     configuration directory, $UVMS_CONFIG_DIR)\n"
    "  --tree FILE        behaviour tree (default: cp_survey.yaml of the tree\n"
    "                     directory, $UVMS_TREE_DIR)\n"
    "  --scenario FILE    simulator scenario (default: the configuration's sim.scenario)\n"
    "  --seed N           the scenario's random seed (noise, rendering)\n"
    "  --set K.PATH=V     override a value without editing files (repeatable; V is YAML).\n"
    "                     K.PATH is a key path of the vehicle configuration, e.g.\n"
    "                     mission.feedforward_factor=0, or starts with a file's scope:\n"
    "                     force, task_priority, controllers, trajectories, thrusters,\n"
    "                     vehicle_controller, camera, localization (keys of `files`),\n"
    "                     telemetry, and with --sim scenario, plant (e.g.\n"
    "                     scenario.current=[0.1,0,0]), with --hardware hardware\n"
    "  --summary FILE     write the end-of-mission summary as JSON (docs/mission.md)\n"
    "  --log FILE         the mission log (default: next free name in telemetry.yaml's\n"
    "                     log directory); must not exist\n"
    "  --record-nav FILE  also write the simulated navigation sensors' streams, in\n"
    "                     their own formats, as a navigation recording for\n"
    "                     `uvms_nav replay` (docs/navigation.md); must not exist\n"
    "  --max-time S       give up after S seconds of mission time (default 1800): the\n"
    "                     tree is halted and the mission fails\n"
    "  --realtime         --sim: pace the simulation to the wall clock with the vehicle's\n"
    "                     periodic timer (--hardware is always paced); both: apply the\n"
    "                     real-time options below; overruns are counted and reported\n"
    "  --rt-priority N    SCHED_FIFO priority of the control thread (with --realtime)\n"
    "  --rt-cpus LIST     CPU affinity, e.g. 2 or 2,3 (with --realtime)\n"
    "  --rt-lock-memory   mlockall the process (with --realtime)\n"
    "  --rt-witness       --hardware with --rt-priority: measure the machine's own\n"
    "                     scheduling latency beside the control thread (one pinned\n"
    "                     SCHED_FIFO thread per CPU, one priority above it, waking\n"
    "                     every 1 ms) and explain each overrun by it in the summary\n"
    "  --quiet            no progress lines, only the summary\n"
    "\n"
    "Exit status: 0 the mission succeeded; 1 it failed (the vehicle was sent to the\n"
    "surface and the log is complete), or a device was not ready at start (nothing\n"
    "moved: the device and its reason are printed); 2 a usage or configuration error;\n"
    "with --hardware, 128 + N after signal N (SIGINT, SIGTERM, SIGHUP) stopped it: the\n"
    "mission failed, its devices stopped, summary and log written.\n";

constexpr int kMissionFailed = 1;
/// Late ticks itemized in the summary; more are counted (a run with that
/// many has one cause to find, not thousands).
constexpr std::size_t kOverrunsKept = 256;
constexpr int kBadInput = 2;

struct Options {
  std::optional<std::string> hardware_path;  ///< --hardware; otherwise --sim
  std::string config_path;
  std::string tree_path;
  std::optional<std::string> scenario_path;
  std::optional<long long> seed;
  std::vector<std::string> overrides;
  std::optional<std::string> summary_path;
  std::optional<std::string> log_path;
  std::optional<std::string> record_nav_path;
  double max_time = 1800.0;
  bool realtime = false;
  uvms::apps::RealtimePolicy realtime_policy;
  bool rt_witness = false;
  bool quiet = false;
};

Options parseOptions(const uvms::apps::CommandLine& cli) {
  using uvms::apps::UsageError;
  if (!cli.positional().empty()) {
    throw UsageError("unexpected argument '" + cli.positional().front() + "'");
  }
  if (cli.has("--sim") == cli.has("--hardware")) {
    throw UsageError("give one of --sim (the built-in simulator) and --hardware FILE");
  }
  Options options;
  if (cli.has("--hardware")) {
    options.hardware_path = cli.value("--hardware", "");
    for (const char* sim_only : {"--scenario", "--seed", "--record-nav"}) {
      if (cli.has(sim_only)) {
        throw UsageError(std::string(sim_only) + " is for --sim only");
      }
    }
  }
  options.config_path = cli.value("--config", uvms::apps::defaultConfigFile("girona1000.yaml"));
  options.tree_path = cli.value("--tree", uvms::apps::defaultTreeFile("cp_survey.yaml"));
  if (cli.has("--scenario")) {
    options.scenario_path = cli.value("--scenario", "");
  }
  if (cli.has("--seed")) {
    const double seed = uvms::apps::parseNumber(cli.value("--seed", ""), "--seed");
    if (seed < 0 || seed != static_cast<double>(static_cast<long long>(seed))) {
      throw UsageError("--seed must be a non-negative integer");
    }
    options.seed = static_cast<long long>(seed);
  }
  options.overrides = cli.values("--set");
  if (cli.has("--summary")) {
    options.summary_path = cli.value("--summary", "");
  }
  if (cli.has("--log")) {
    options.log_path = cli.value("--log", "");
  }
  if (cli.has("--record-nav")) {
    options.record_nav_path = cli.value("--record-nav", "");
  }
  options.max_time = uvms::apps::parseNumber(cli.value("--max-time", "1800"), "--max-time");
  if (options.max_time <= 0.0) {
    throw UsageError("--max-time must be positive");
  }
  options.realtime = cli.has("--realtime");
  const bool rt_options =
      cli.has("--rt-priority") || cli.has("--rt-cpus") || cli.has("--rt-lock-memory");
  if (rt_options && !options.realtime) {
    throw UsageError("--rt-priority, --rt-cpus and --rt-lock-memory need --realtime");
  }
  options.realtime_policy = uvms::apps::parseRealtimePolicy(
      cli.value("--rt-priority", "0"), cli.value("--rt-cpus", ""), cli.has("--rt-lock-memory"));
  options.rt_witness = cli.has("--rt-witness");
  if (options.rt_witness && (!options.hardware_path || options.realtime_policy.fifo_priority == 0 ||
                             options.realtime_policy.fifo_priority >= 99)) {
    // The witness must outrank the control thread to see what it would.
    throw UsageError("--rt-witness needs --hardware and --realtime --rt-priority 1-98");
  }
  options.quiet = cli.has("--quiet");
  return options;
}

std::vector<std::string> overrideScopes(const Options& options) {
  std::vector<std::string> scopes = uvms::mission::runtimeConfigScopes();
  scopes.emplace_back("telemetry");
  if (options.hardware_path) {
    scopes.emplace_back("hardware");
  } else {
    scopes.insert(scopes.end(), {"scenario", "plant"});
  }
  return scopes;
}

uvms::drivers::sim::Scenario loadScenario(const Options& options,
                                          const uvms::ConfigOverrides& overrides,
                                          const std::string& default_path, const uvms::Model& model,
                                          const uvms::drivers::sim::PlantParameters& plant,
                                          std::string& path) {
  path = options.scenario_path.value_or(default_path);
  uvms::ConfigNode scenario = overrides.loadFile(path, "scenario");
  if (options.seed) {
    // The node shares its data with `scenario`: this sets the document's seed.
    YAML::Node root = scenario.yaml();
    root["seed"] = *options.seed;
  }
  return uvms::drivers::sim::loadScenario(scenario, model, plant);
}

int run(int argc, char** argv) {
  const uvms::apps::CommandLine cli(argc, argv,
                                    {{"--sim", 0},
                                     {"--hardware", 1},
                                     {"--config", 1},
                                     {"--tree", 1},
                                     {"--scenario", 1},
                                     {"--seed", 1},
                                     {"--set", -1},
                                     {"--summary", 1},
                                     {"--log", 1},
                                     {"--record-nav", 1},
                                     {"--max-time", 1},
                                     {"--realtime", 0},
                                     {"--rt-priority", 1},
                                     {"--rt-cpus", 1},
                                     {"--rt-lock-memory", 0},
                                     {"--rt-witness", 0},
                                     {"--quiet", 0},
                                     {"--help", 0}});
  if (cli.has("--help")) {
    std::cout << kUsage;
    return 0;
  }
  const Options options = parseOptions(cli);
  std::ostream* progress = options.quiet ? nullptr : &std::cout;

  // Everything is read and validated before anything starts.
  const uvms::ConfigOverrides overrides(options.overrides, overrideScopes(options));
  const uvms::ConfigNode config = overrides.loadFile(options.config_path, "");
  const uvms::mission::RuntimeConfig runtime_config =
      uvms::mission::loadRuntimeConfig(config, overrides);
  const uvms::ConfigNode mission_inputs = config["mission"];
  mission_inputs.expectOnly({"feedforward_factor", "contact_force", "contact_threshold"});
  const double feedforward_factor = mission_inputs.getInRange("feedforward_factor", 0.0, 1.0);
  const double contact_force = mission_inputs.getInRange("contact_force", 1.0, 100.0);
  const double contact_threshold = mission_inputs.getInRange("contact_threshold", -10.0, -1e-3);
  const uvms::ConfigNode sim_files = config["sim"];
  sim_files.expectOnly({"plant", "scenario"});

  const uvms::ConfigNode telemetry_file =
      overrides.loadFile(config["telemetry"].asPath(), "telemetry");
  telemetry_file.expectOnly({"telemetry"});
  uvms::TelemetryLogLocation log_location;
  uvms::TelemetryConfig telemetry_config =
      uvms::loadTelemetryConfig(telemetry_file["telemetry"], &log_location);
  const uvms::mission::LocalizerConfig localizer_config =
      uvms::mission::loadLocalizerConfig(runtime_config.localization, runtime_config.camera);

  // The simulator's plant has its own model: the "true" robot.
  std::optional<uvms::Model> plant_model;
  std::optional<uvms::drivers::sim::PlantParameters> plant;
  std::optional<uvms::drivers::sim::Scenario> scenario;
  std::optional<uvms::ConfigNode> hardware;
  std::string world_description;
  if (options.hardware_path) {
    hardware = overrides.loadFile(*options.hardware_path, "hardware");
    world_description = "hardware " + *options.hardware_path;
  } else {
    plant_model = uvms::buildModel(runtime_config.urdf, runtime_config.model);
    plant = uvms::drivers::sim::loadPlantParameters(
        overrides.loadFile(sim_files["plant"].asPath(), "plant"), *plant_model);
    std::string scenario_path;
    scenario = loadScenario(options, overrides, sim_files["scenario"].asPath(), *plant_model,
                            *plant, scenario_path);
    world_description =
        "scenario " + scenario_path + " (seed " + std::to_string(scenario->seed) + ")";
  }
  if (const auto unused = overrides.unused(); !unused.empty()) {
    throw uvms::ConfigError("--set '" + unused.front() +
                            "': no file of this run has that scope or key");
  }

  const uvms::apps::SteadyClock wall;
  uvms::apps::ClockNanosleepSleeper sleeper(wall);
  std::optional<uvms::apps::PeriodicTimer> timer;
  uvms::apps::TickOverrunLog overrun_log(kOverrunsKept);
  const double control_period = 1.0 / runtime_config.control_rate;
  if (options.realtime || hardware) {
    timer.emplace(wall, sleeper, control_period);
  }
  std::unique_ptr<uvms::apps::MissionWorld> world;
  if (hardware) {
    // Before a device opens: a signal then ends the mission as failed through
    // the loop's stop, with its summary and log (docs/mission.md).
    uvms::apps::installStopSignals();
    world = std::make_unique<uvms::apps::HardwareWorld>(*hardware, runtime_config, localizer_config,
                                                        wall, *timer, overrun_log);
  } else {
    world = std::make_unique<uvms::apps::SimWorld>(runtime_config, localizer_config, *plant_model,
                                                   *plant, *scenario, options.record_nav_path,
                                                   timer ? &*timer : nullptr);
  }

  uvms::mission::VehicleRuntime runtime(runtime_config, world->devices(), world->localizer());
  uvms::mission::MissionProgress mission_progress;
  // The probe tip in structure coordinates comes from the controller's own
  // kinematics and fit, never from the simulator.
  uvms::mission::CpProbe cp_probe(world->cpMeter(), runtime.pipeline().model(),
                                  runtime.pipeline().data(), world->observations().latestFit());

  uvms::bt::NodeFactory factory;
  uvms::mission::registerMissionNodes(factory);
  const uvms::bt::Bindings bindings = uvms::mission::missionBindings(
      {runtime, runtime, runtime, runtime, runtime, runtime, cp_probe, runtime, mission_progress});
  const std::unique_ptr<uvms::bt::Tree> tree =
      uvms::bt::loadTree(options.tree_path, factory, world->clock(), bindings);
  tree->blackboard().set("feedforward_factor", feedforward_factor);
  tree->blackboard().set("contact_force", contact_force);
  tree->blackboard().set("contact_threshold", contact_threshold);

  telemetry_config.log_path = options.log_path.value_or(uvms::nextLogPath(log_location));
  uvms::TelemetryPublisher publisher(telemetry_config);
  const std::string log_path = std::filesystem::absolute(publisher.logPath()).string();
  uvms::BtTelemetryObserver bt_telemetry(publisher);
  tree->addObserver(bt_telemetry);
  uvms::apps::MissionTelemetry telemetry(publisher, runtime, mission_progress,
                                         world->observations(), contact_threshold);
  const uvms::AdmittanceParams& admittance =
      runtime.pipeline().contact().controller().admittance().params();
  uvms::apps::MissionMonitor monitor(admittance.force_tolerance, /*settle_window=*/1.0,
                                     runtime.controlPeriod(), progress);
  tree->addObserver(monitor);
  uvms::apps::MissionRecorder recorder(runtime, mission_progress, telemetry, monitor, publisher,
                                       world->magnetEvents(),
                                       world->timeIsVirtual() ? uvms::apps::LogPace::kWaitForTheLog
                                                              : uvms::apps::LogPace::kNeverWait,
                                       world->trueCpPotential());
  if (progress != nullptr) {
    *progress << "uvms_mission: " << world_description << ", tree " << options.tree_path
              << "\nlog: " << log_path << std::endl;
  }

  const uvms::apps::ThreadCpuClock cpu_clock;
  uvms::mission::MissionLoop loop(runtime, *tree, world->loopDriver(), cpu_clock,
                                  runtime_config.tree_rate, options.max_time,
                                  runtime_config.startup_timeout);
  loop.addObserver(recorder);
  world->observe(loop, runtime, mission_progress);

  // The policy is applied last, once every worker thread exists (the vision
  // worker, the camera's and the telemetry's): threads inherit their
  // creator's scheduling, and a worker at the control thread's SCHED_FIFO
  // priority delays its ticks for as long as it computes.
  if (options.realtime) {
    uvms::apps::applyRealtimePolicy(options.realtime_policy);
  }
  std::optional<uvms::apps::StallWitness> witness;
  if (options.rt_witness) {
    uvms::apps::StallWitnessOptions witness_options;
    witness_options.fifo_priority = options.realtime_policy.fifo_priority + 1;
    witness.emplace(wall, sleeper, witness_options);
  }
  const std::optional<double> steal_at_start = uvms::apps::machineStealTime();
  const double wall_start = wall.now();
  uvms::mission::LoopResult result;
  // A device not ready within the start-up timeout stops everything before
  // anything moved (MissionLoop's pre-start gate): the mission fails, with
  // the device and its reason, and still gets its summary and log.
  std::string not_started;
  try {
    result = loop.run();
  } catch (const std::runtime_error& e) {
    not_started = e.what();
    std::cerr << "uvms_mission: " << not_started << std::endl;
  }
  // The census while every thread of the run still exists (the witness's
  // included); an unreadable /proc is reported, not fatal, after a mission.
  std::vector<uvms::apps::ThreadSchedule> threads_at_end;
  std::string census_error;
  if (hardware) {
    try {
      threads_at_end = uvms::apps::processThreads();
    } catch (const std::runtime_error& e) {
      census_error = e.what();
    }
  }
  if (witness) {
    witness->stop();
  }
  recorder.flushHealthEvents();
  recorder.flushEvents();
  world->afterTree(runtime, progress);
  const double end_time = world->clock().now();
  const bool succeeded = result.status == uvms::bt::Status::Success;

  uvms::apps::MissionSummary& summary = monitor.finish(end_time);
  summary.outcome = succeeded ? "succeeded" : "failed";
  if (!not_started.empty()) {
    summary.reason = not_started;
  } else if (result.timed_out) {
    summary.reason = "mission time limit of " + std::to_string(options.max_time) + " s reached";
  } else if (result.stop_requested) {
    summary.reason =
        std::string("stopped by ") + uvms::apps::stopSignalName(uvms::apps::stopSignal());
  } else if (!succeeded) {
    summary.reason =
        summary.recovered ? "a phase failed and the recovery ran" : "the mission tree failed";
  }
  summary.wall_time = wall.now() - wall_start;
  world->record(runtime, summary);
  if (scenario) {
    summary.scenario = options.scenario_path.value_or(sim_files["scenario"].asPath());
    summary.seed = static_cast<long long>(scenario->seed);
  }
  summary.tick_cpu_median = result.tick_cpu.median;
  summary.tick_cpu_p99 = result.tick_cpu.p99;
  summary.tick_cpu_max = result.tick_cpu.max;
  if (timer) {
    summary.overruns = static_cast<long>(timer->overruns());
    summary.worst_lateness = timer->worstLateness();
    summary.worst_lateness_at = timer->worstLatenessDeadline();
    summary.worst_wakeup_latency = timer->worstWakeupLatency();
  }
  if (hardware) {
    std::vector<uvms::apps::PhaseStart> phases;
    for (const uvms::apps::PhaseRecord& phase : summary.phases) {
      phases.push_back({phase.name, phase.start});
    }
    summary.realtime =
        uvms::apps::makeRealtimeReport(overrun_log, witness ? &*witness : nullptr, steal_at_start,
                                       std::move(threads_at_end), phases, control_period);
    if (!census_error.empty()) {
      summary.errors.push_back(census_error);
    }
  }
  if (publisher.publishMissionEvent(
          end_time, succeeded ? uvms::MissionEventKind::kInfo : uvms::MissionEventKind::kAbort,
          mission_progress.phase(), mission_progress.probePoint(),
          "mission " + summary.outcome) != uvms::PublishStatus::kQueued) {
    summary.errors.push_back("the mission log refused the final mission event");
  }
  if (runtime.refusedPoses() > 0) {
    summary.errors.push_back("the localizer refused the vehicle pose at " +
                             std::to_string(runtime.refusedPoses()) + " control tick(s)");
  }
  if (recorder.lostHealthEvents() > 0) {
    summary.errors.push_back(std::to_string(recorder.lostHealthEvents()) +
                             " device-health transition(s) lost before they were logged");
  }
  if (const std::size_t refused = recorder.refusedEvents() + telemetry.refused(); refused > 0) {
    summary.errors.push_back(std::to_string(refused) +
                             " telemetry sample(s) or event(s) refused by the publisher");
  }
  publisher.stop();
  summary.log_path = log_path;
  summary.log_errors = static_cast<long>(publisher.stats().log_errors);
  summary.log_error = publisher.logError();
  uvms::apps::printSummary(summary, std::cout);
  if (options.summary_path) {
    std::ostringstream json;
    uvms::apps::writeSummaryJson(summary, json);
    uvms::apps::writeFileAtomically(*options.summary_path, json.str());
  }
  if (const int signal = uvms::apps::stopSignal(); signal != 0) {
    return uvms::apps::exitStatusForSignal(signal);
  }
  return succeeded ? 0 : kMissionFailed;
}

}  // namespace

int main(int argc, char** argv) {
  return uvms::apps::runApp({"uvms_mission", kUsage, kBadInput}, run, argc, argv);
}
