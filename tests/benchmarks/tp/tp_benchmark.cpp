// One control tick of the task-priority solver on the Girona1000: forward
// kinematics, every task's Jacobian and error, the boundary search of the
// joint-limit set task, the recursion, and the final scaling.

#include <algorithm>
#include <random>
#include <stdexcept>
#include <string>
#include <time.h>
#include <vector>

#include <benchmark/benchmark.h>

#include "libuvms/config/config_node.hpp"
#include "libuvms/kinematics/forward_kinematics.hpp"
#include "libuvms/model/model.hpp"
#include "libuvms/tp/task_hierarchy.hpp"
#include "libuvms/tp/task_priority_solver.hpp"

namespace {

using Twist = Eigen::Matrix<double, 6, 1>;

const uvms::Model& girona1000() {
  static const uvms::Model model =
      uvms::buildModel(UVMS_SOURCE_DIR "/apps/config/girona1000.urdf",
                       UVMS_SOURCE_DIR "/apps/config/girona1000_model.yaml");
  return model;
}

uvms::TaskHierarchy hierarchy(const char* recursion) {
  const std::string path = UVMS_SOURCE_DIR "/apps/config/girona1000_tp.yaml";
  YAML::Node yaml = YAML::Clone(uvms::ConfigNode::loadFile(path).yaml());
  yaml["solver"]["recursion"] = recursion;
  return uvms::parseTaskHierarchy(girona1000(), uvms::ConfigNode(yaml, path));
}

// Joint positions in zeta order (ECA 1-4, Bravo 1-6), then the piston. The
// Bravo's elbow (joint 3) at 0.3 rad is well conditioned; at 1.0 rad it is
// next to the elbow singularity near 1.1 rad, where the Bravo pose tasks are
// damped (the eigen-decomposition path of the pseudo-inverse).
Eigen::VectorXd jointsWithBoundaries(int in_band, bool near_singular) {
  const uvms::Model& model = girona1000();
  Eigen::VectorXd q(model.nq);
  q << 0.2, -0.8, 1.0, 0.3, 0.3, 0.5, near_singular ? 1.0 : 0.3, 0.3, -1.0, 0.2, 0.0;
  // Put the first `in_band` arm joints 0.05 rad inside their lower band.
  for (int i = 0; i < in_band; ++i) {
    const uvms::Joint& joint = model.joints[static_cast<std::size_t>(model.q_joints[i])];
    q[i] = joint.lower + 0.05;
  }
  return q;
}

// The default hierarchy's tasks, resolved once.
struct Tasks {
  explicit Tasks(const uvms::TaskHierarchy& h)
      : auv_position(h.require("auv_position", "bench_tp")),
        auv_heading(h.require("auv_heading", "bench_tp")),
        auv_velocity(h.require("auv_velocity", "bench_tp")),
        eca_ee_pose(h.require("eca_ee_pose", "bench_tp")),
        bravo_ee_pose(h.require("bravo_ee_pose", "bench_tp")),
        bravo_ee_compliant_pose(h.require("bravo_ee_compliant_pose", "bench_tp")) {}
  uvms::TaskId auv_position, auv_heading, auv_velocity, eca_ee_pose, bravo_ee_pose,
      bravo_ee_compliant_pose;
};

// A benchmark whose setup fails measures nothing: stop it.
void expectOk(uvms::CommandResult result) {
  if (result != uvms::CommandResult::kOk) {
    throw std::logic_error(std::string("bench_tp: command refused: ") + uvms::toString(result));
  }
}

void expectOk(uvms::SolveStatus status) {
  if (status != uvms::SolveStatus::kOk) {
    throw std::logic_error("bench_tp: solve failed");
  }
}

void setGoals(uvms::TaskPrioritySolver& solver, const Tasks& tasks, const uvms::Data& data) {
  const uvms::Model& model = girona1000();
  const Eigen::Isometry3d& body = data.oMf[0];
  expectOk(solver.setSetpoint(tasks.auv_position,
                              Eigen::Vector3d(body * Eigen::Vector3d(0.5, -0.2, 0.1))));
  expectOk(solver.setSetpoint(tasks.auv_heading, 0.4));
  expectOk(solver.setSetpoint(tasks.auv_velocity, Eigen::Vector4d(0.1, 0.0, 0.0, 0.0)));
  Eigen::Isometry3d magnet = data.oMf[model.roleFrame("magnet")];
  magnet.translation() += Eigen::Vector3d(0.1, 0.05, -0.05);
  expectOk(solver.setSetpoint(tasks.eca_ee_pose, magnet));
  Eigen::Isometry3d tip = data.oMf[model.roleFrame("probe_tip")];
  tip.translation() += Eigen::Vector3d(-0.05, 0.1, 0.05);
  tip.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()) * tip.linear();
  expectOk(solver.setSetpoint(tasks.bravo_ee_pose, tip));
  tip.translation().z() += 0.01;
  expectOk(solver.setSetpoint(tasks.bravo_ee_compliant_pose, tip));
}

// args: recursion (0 projected residual, 1 post-projection), joints in a band,
// whether a swap of the Bravo pose tasks is running (2 blended hierarchies),
// whether the Bravo is near its elbow singularity.
void BM_TpTick(benchmark::State& state) {
  const uvms::Model& model = girona1000();
  const uvms::TaskHierarchy h =
      hierarchy(state.range(0) == 0 ? "projected_residual" : "post_projection");
  const Tasks tasks(h);
  uvms::TaskPrioritySolver solver(model, h);
  uvms::Data data(model);
  const Eigen::VectorXd q =
      jointsWithBoundaries(static_cast<int>(state.range(1)), state.range(3) != 0);
  const Eigen::Isometry3d pose = uvms::vehiclePose(
      {1.0, 2.0, 3.0}, Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ())));
  uvms::forwardKinematics(model, data, pose, q);
  for (int i = 0; i < h.size(); ++i) {
    expectOk(solver.setEnabled(uvms::TaskId(i), true));
  }
  solver.completeTransitions();
  setGoals(solver, tasks, data);
  double now = 0.0;
  if (state.range(2) != 0) {
    // A 1000 s transition: it stays at its start for the whole benchmark.
    expectOk(solver.setEnabled(tasks.bravo_ee_pose, false));
    expectOk(solver.solve(data, Twist::Zero(), now));
  }
  const Twist nu = Twist::Zero();
  int passes = 0;
  for (auto _ : state) {
    uvms::forwardKinematics(model, data, pose, q);
    if (solver.solve(data, nu, now) != uvms::SolveStatus::kOk) {
      state.SkipWithError("solve failed");
      break;
    }
    benchmark::DoNotOptimize(solver.zeta().data());
    passes = solver.passes();
    now += 1e-9;
  }
  state.counters["passes"] = passes;
}

// CPU time of the calling thread [us]: what a tick costs, without the time
// other processes on the shared machine take from it.
double threadCpuMicroseconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) * 1e-3;
}

double maxStatistic(const std::vector<double>& v) {
  return *std::max_element(v.begin(), v.end());
}

BENCHMARK(BM_TpTick)
    ->ArgNames({"post_projection", "joints_in_band", "swap_running", "near_singular"})
    ->Args({0, 0, 0, 0})
    ->Args({1, 0, 0, 0})
    ->Args({0, 0, 0, 1})
    ->Args({0, 1, 0, 0})
    ->Args({0, 0, 1, 0})
    ->Args({0, 4, 0, 0})
    ->Args({0, 4, 1, 1})
    ->ComputeStatistics("max", maxStatistic)
    ->Unit(benchmark::kMicrosecond);

// Per-tick cost along a mission-like closed-loop run (goals out of reach,
// joints driven into their limits, switches at 10 Hz): median, 99th
// percentile and worst single tick, as counters in microseconds.
void BM_TpTickReplay(benchmark::State& state) {
  const uvms::Model& model = girona1000();
  const uvms::TaskHierarchy h = hierarchy("projected_residual");
  const Tasks tasks(h);
  std::vector<double> ticks;
  int worst_passes = 0;
  for (auto _ : state) {
    uvms::TaskPrioritySolver solver(model, h);
    uvms::Data data(model);
    Eigen::VectorXd q = jointsWithBoundaries(0, false);
    Eigen::Isometry3d pose = uvms::vehiclePose({0, 0, 0}, Eigen::Quaterniond::Identity());
    expectOk(solver.setEnabled(tasks.eca_ee_pose, true));
    expectOk(solver.setEnabled(tasks.bravo_ee_pose, true));
    solver.completeTransitions();
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int tick = 0; tick < 3000; ++tick) {
      uvms::forwardKinematics(model, data, pose, q);
      if (tick % 100 == 0) {
        for (const uvms::TaskId task : {tasks.eca_ee_pose, tasks.bravo_ee_pose}) {
          Eigen::Isometry3d goal = Eigen::Isometry3d::Identity();
          goal.translation() = pose * Eigen::Vector3d(u(rng), u(rng), u(rng));
          expectOk(solver.setSetpoint(task, goal));
        }
      }
      if (tick % 300 == 150) {
        const bool compliant = solver.report(tasks.bravo_ee_pose).enabled;
        expectOk(solver.setEnabled(tasks.bravo_ee_pose, !compliant));
        expectOk(solver.setEnabled(tasks.bravo_ee_compliant_pose, compliant));
      }
      const double start = threadCpuMicroseconds();
      uvms::forwardKinematics(model, data, pose, q);
      const uvms::SolveStatus status = solver.solve(data, Twist::Zero(), tick * 0.01);
      ticks.push_back(threadCpuMicroseconds() - start);
      expectOk(status);
      worst_passes = std::max(worst_passes, solver.passes());
      const Eigen::VectorXd& zeta = solver.zeta();
      pose.translation() += pose.linear() * zeta.head<3>() * 0.01;
      if (zeta.segment<3>(3).norm() > 0.0) {
        pose.linear() = pose.linear() * Eigen::AngleAxisd(zeta.segment<3>(3).norm() * 0.01,
                                                          zeta.segment<3>(3).normalized())
                                            .toRotationMatrix();
      }
      q.head(10) += zeta.tail(10) * 0.01;
    }
  }
  std::sort(ticks.begin(), ticks.end());
  state.counters["median_us"] = ticks[ticks.size() / 2];
  state.counters["p99_us"] = ticks[ticks.size() * 99 / 100];
  state.counters["max_us"] = ticks.back();
  state.counters["max_passes"] = worst_passes;
}
BENCHMARK(BM_TpTickReplay)->Iterations(3)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
