#include "libuvms/tp/task_priority_solver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "libuvms/tp/velocity_scaling.hpp"

namespace uvms {
namespace {

const JointLimitTask& asSetTask(const Task& task) noexcept {
  return static_cast<const JointLimitTask&>(task);
}

bool isSetTask(const Task& task) noexcept {
  return task.type() == TaskType::kJointLimits;
}

std::uint64_t enabledAtStart(const TaskHierarchy& hierarchy) noexcept {
  std::uint64_t enabled = 0;
  for (int i = 0; i < hierarchy.size(); ++i) {
    if (hierarchy.task(i).enabledAtStart()) {
      enabled |= std::uint64_t{1} << i;
    }
  }
  return enabled;
}

}  // namespace

TaskPrioritySolver::Runtime::Runtime(const Task& task, int nv) : evaluation(nv) {
  const int m = task.dimension();
  setpoint.value.setZero(m);
  setpoint.feedforward.setZero(m);
  evaluation.jacobian.setZero(m, nv);
  evaluation.error.setZero(m);
  evaluation.sigma_dot_ref.setZero(m);
  report.enabled = task.enabledAtStart();
  report.weight = report.enabled ? 1.0 : 0.0;
  report.error.setZero(m);
  report.sigma_dot_ref.setZero(m);
  report.achieved.setZero(m);
}

TaskPrioritySolver::TaskPrioritySolver(const Model& model, const TaskHierarchy& hierarchy)
    : model_(model),
      hierarchy_(hierarchy),
      transitions_(enabledAtStart(hierarchy), hierarchy.options().max_running_transitions),
      recursion_(model.nv),
      zeta_(Eigen::VectorXd::Zero(model.nv)) {
  if (hierarchy.nv() != model.nv) {
    throw std::invalid_argument("TaskPrioritySolver: the hierarchy was built for another model (" +
                                std::to_string(hierarchy.nv()) + " velocities, model has " +
                                std::to_string(model.nv) + ")");
  }
  std::size_t set_rows = 0;
  tasks_.reserve(static_cast<std::size_t>(hierarchy.size()));
  for (int i = 0; i < hierarchy.size(); ++i) {
    const Task& task = hierarchy.task(i);
    tasks_.emplace_back(task, model.nv);
    ramp_times_.push_back(task.rampTime());
    if (isSetTask(task)) {
      set_rows += static_cast<std::size_t>(task.dimension());
    }
  }
  candidates_.reserve(set_rows);
  for (int c = 0; c < model.nv; ++c) {
    if (!hierarchy.controlledColumns()[static_cast<std::size_t>(c)]) {
      uncontrolled_.push_back(c);
    }
  }
  pass_zeta_.setZero(model.nv);
  solution_.setZero(model.nv);
}

TaskPrioritySolver::Runtime* TaskPrioritySolver::runtime(TaskId task) noexcept {
  if (!task.valid() || task.priority() >= hierarchy_.size()) {
    return nullptr;
  }
  return &tasks_[static_cast<std::size_t>(task.priority())];
}

CommandResult TaskPrioritySolver::setEnabled(TaskId task, bool enabled) noexcept {
  Runtime* runtime = this->runtime(task);
  if (runtime == nullptr) {
    return CommandResult::kUnknownTask;
  }
  const int index = task.priority();
  if (!enabled && transitions_.target(index)) {
    runtime->forget_when_off = true;
  }
  if (enabled) {
    runtime->forget_when_off = false;
  }
  transitions_.request(index, enabled);
  runtime->report.enabled = enabled;
  return CommandResult::kOk;
}

CommandResult TaskPrioritySolver::setSetpoint(TaskId task, const Eigen::Isometry3d& pose) noexcept {
  Runtime* runtime = this->runtime(task);
  if (runtime == nullptr) {
    return CommandResult::kUnknownTask;
  }
  const CommandResult result = hierarchy_.task(task).setPose(pose, runtime->setpoint);
  if (result == CommandResult::kOk) {
    runtime->forget_when_off = false;
  }
  return result;
}

CommandResult TaskPrioritySolver::setSetpoint(
    TaskId task, const Eigen::Ref<const Eigen::VectorXd>& value) noexcept {
  Runtime* runtime = this->runtime(task);
  if (runtime == nullptr) {
    return CommandResult::kUnknownTask;
  }
  const CommandResult result = hierarchy_.task(task).setVector(value, runtime->setpoint);
  if (result == CommandResult::kOk) {
    runtime->forget_when_off = false;
  }
  return result;
}

CommandResult TaskPrioritySolver::setSetpoint(TaskId task, double value) noexcept {
  const Eigen::Matrix<double, 1, 1> vector(value);
  return setSetpoint(task, Eigen::Ref<const Eigen::VectorXd>(vector));
}

CommandResult TaskPrioritySolver::setFeedForward(
    TaskId task, const Eigen::Ref<const Eigen::VectorXd>& value) noexcept {
  Runtime* runtime = this->runtime(task);
  if (runtime == nullptr) {
    return CommandResult::kUnknownTask;
  }
  return hierarchy_.task(task).setFeedForward(value, runtime->setpoint);
}

void TaskPrioritySolver::completeTransitions() noexcept {
  transitions_.complete();
  for (int i = 0; i < hierarchy_.size(); ++i) {
    tasks_[static_cast<std::size_t>(i)].report.weight = transitions_.weight(i);
  }
}

int TaskPrioritySolver::rowsInPass(int task) const noexcept {
  const Task& definition = hierarchy_.task(task);
  if (!isSetTask(definition)) {
    return definition.dimension();
  }
  const Runtime& runtime = tasks_[static_cast<std::size_t>(task)];
  return static_cast<int>(std::count(runtime.pass_applied.begin(),
                                     runtime.pass_applied.begin() + definition.dimension(), true));
}

void TaskPrioritySolver::runPass(std::uint64_t enabled, bool dominant) noexcept {
  const SolverOptions& options = hierarchy_.options();
  int last = -1;
  for (int i = 0; i < hierarchy_.size(); ++i) {
    if (((enabled >> i) & 1U) != 0 && rowsInPass(i) > 0) {
      last = i;
    }
  }
  recursion_.reset();
  for (int i = 0; i < hierarchy_.size(); ++i) {
    Runtime& runtime = tasks_[static_cast<std::size_t>(i)];
    if (dominant) {
      runtime.report.conditioning = Conditioning{};
    }
    const int rows = rowsInPass(i);
    if (((enabled >> i) & 1U) == 0 || rows == 0) {
      continue;
    }
    // Nothing below the lowest task reads its null-space projector.
    const Projector projector = i == last ? Projector::kSkip : Projector::kUpdate;
    const TaskEvaluation& evaluation = runtime.evaluation;
    Conditioning conditioning;
    if (!isSetTask(hierarchy_.task(i))) {
      conditioning = recursion_.addTask(evaluation.jacobian, evaluation.sigma_dot_ref,
                                        options.recursion, options.damping, projector);
    } else {
      set_rows_.resize(rows, model_.nv);
      set_reference_.resize(rows);
      int row = 0;
      for (int r = 0; r < hierarchy_.task(i).dimension(); ++r) {
        if (runtime.pass_applied[static_cast<std::size_t>(r)]) {
          set_rows_.row(row) = evaluation.jacobian.row(r);
          set_reference_[row] = evaluation.sigma_dot_ref[r];
          ++row;
        }
      }
      conditioning = recursion_.addTask(set_rows_, set_reference_, options.recursion,
                                        options.damping, projector);
    }
    if (dominant) {
      runtime.report.conditioning = conditioning;
    }
  }
}

void TaskPrioritySolver::blendPasses() noexcept {
  const TransitionSet::Blend* dominant =
      std::max_element(transitions_.blendsBegin(), transitions_.blendsEnd(),
                       [](const TransitionSet::Blend& a, const TransitionSet::Blend& b) {
                         return a.weight < b.weight;
                       });
  solution_.setZero(model_.nv);
  for (const TransitionSet::Blend* b = transitions_.blendsBegin(); b != transitions_.blendsEnd();
       ++b) {
    runPass(b->enabled, b == dominant);
    ++passes_;
    pass_zeta_ = recursion_.zeta();
    const double scale = scaleIntoLimits(pass_zeta_, hierarchy_.velocityLimits());
    if (b == dominant) {
      scale_ = scale;
    }
    solution_ += b->weight * pass_zeta_;
  }
}

bool TaskPrioritySolver::activateEscapingRows() noexcept {
  bool entered = false;
  for (const Candidate& candidate : candidates_) {
    Runtime& runtime = tasks_[static_cast<std::size_t>(candidate.task)];
    bool& applied = runtime.pass_applied[static_cast<std::size_t>(candidate.row)];
    if (!applied && !asSetTask(hierarchy_.task(candidate.task))
                         .releases(candidate.row, model_, runtime.limits, solution_)) {
      applied = true;
      entered = true;
    }
  }
  return entered;
}

SolveStatus TaskPrioritySolver::solve(const Data& kinematics,
                                      const Eigen::Matrix<double, 6, 1>& vehicle_velocity,
                                      double now) noexcept {
  UVMS_ASSERT(kinematics.q.size() == model_.nq);
  UVMS_ASSERT(kinematics.oMf.size() == model_.frames.size());
  if (!std::isfinite(now) || !kinematics.q.allFinite() || !kinematics.oMf[0].matrix().allFinite() ||
      !vehicle_velocity.allFinite()) {
    zeta_.setZero();
    scale_ = 1.0;
    passes_ = 0;
    status_ = SolveStatus::kNonFiniteInput;
    return status_;
  }
  status_ = SolveStatus::kOk;
  // A clock that stepped back restarts the transitions' time base.
  const double dt = has_time_ ? std::max(0.0, now - last_time_) : 0.0;
  has_time_ = true;
  last_time_ = now;
  transitions_.advance(dt, ramp_times_);

  const TaskContext context{model_, kinematics, vehicle_velocity};
  candidates_.clear();
  for (int i = 0; i < hierarchy_.size(); ++i) {
    const Task& task = hierarchy_.task(i);
    Runtime& runtime = tasks_[static_cast<std::size_t>(i)];
    const bool target = transitions_.target(i);
    runtime.report.weight = transitions_.weight(i);
    if (runtime.forget_when_off && !target && runtime.report.weight == 0.0) {
      runtime.setpoint.set = false;
      runtime.setpoint.feedforward.setZero();
      runtime.forget_when_off = false;
    }
    if (!runtime.setpoint.set) {
      task.latch(context, runtime.setpoint);
      runtime.setpoint.set = target;
    }
    task.evaluate(context, runtime.setpoint, runtime.evaluation);
    for (int column : uncontrolled_) {
      runtime.evaluation.jacobian.col(column).setZero();
    }
    if (isSetTask(task)) {
      const JointLimitTask& set_task = asSetTask(task);
      set_task.updateBoundary(context, runtime.limits);
      runtime.pass_applied.fill(false);
      if (runtime.report.weight > 0.0) {
        for (int r = 0; r < task.dimension(); ++r) {
          if (runtime.limits.side[static_cast<std::size_t>(r)] != LimitSide::kNone) {
            candidates_.push_back({i, r});
          }
        }
      }
    }
  }

  // Joint-limit activation: solve with no boundary row applied, let in every
  // candidate the solution does not move back inside its band, solve again,
  // until the solution releases every candidate left out. Rows only enter,
  // so a tick costs at most one pass per candidate, plus one.
  passes_ = 0;
  do {
    blendPasses();
  } while (activateEscapingRows());
  zeta_ = solution_;
  writeReports();
  return status_;
}

void TaskPrioritySolver::writeReports() noexcept {
  for (int i = 0; i < hierarchy_.size(); ++i) {
    const Task& task = hierarchy_.task(i);
    Runtime& runtime = tasks_[static_cast<std::size_t>(i)];
    TaskReport& report = runtime.report;
    const TaskEvaluation& evaluation = runtime.evaluation;
    report.enabled = transitions_.target(i);
    report.error = evaluation.error;
    report.error_norm = evaluation.error.norm();
    report.within_tolerance = evaluation.within_tolerance;
    report.sigma_dot_ref = evaluation.sigma_dot_ref;
    report.achieved.noalias() = evaluation.jacobian * solution_;
    report.active = report.weight > 0.0;
    if (isSetTask(task)) {
      bool any = false;
      for (int r = 0; r < task.dimension(); ++r) {
        const auto row = static_cast<std::size_t>(r);
        const bool applied = runtime.pass_applied[row] && report.weight > 0.0;
        if (applied && !runtime.limits.applied[row]) {
          ++runtime.limits.activations;
        }
        runtime.limits.applied[row] = applied;
        report.applied[row] = applied;
        if (!applied) {
          report.sigma_dot_ref[r] = 0.0;
        }
        any = any || applied;
      }
      report.active = report.active && any;
      report.activations = runtime.limits.activations;
    }
  }
}

}  // namespace uvms
