#include "mission/bt/scripted_leaves.hpp"

#include "mission/bt/factory.hpp"

namespace uvms::bt {

Status scriptedStatus(const StatusList& script, std::uint64_t step) noexcept {
  if (script.empty()) {
    return Status::Failure;
  }
  return step < script.size() ? script[step] : script.back();
}

Status ScriptedAction::next() {
  const StatusList* script = getInput<StatusList>("statuses");
  if (script == nullptr) {
    return Status::Failure;
  }
  if (script->empty()) {
    return fail("empty script");
  }
  return scriptedStatus(*script, step_++);
}

Status ScriptedAction::onStart() {
  ++starts_;
  return next();
}

Status ScriptedAction::onRunning() {
  return next();
}

Status ScriptedCondition::check() {
  const StatusList* script = getInput<StatusList>("statuses");
  if (script == nullptr) {
    return Status::Failure;
  }
  if (script->empty()) {
    return fail("empty script");
  }
  return scriptedStatus(*script, step_++);
}

namespace {

void scriptOutcomes(const LiteralView& literals, Outcomes& outcomes, bool condition) {
  const StatusList* script = literals.get<StatusList>("statuses");
  if (script == nullptr) {
    return;  // bound to a variable: anything may happen
  }
  if (script->empty()) {
    throw PortValueError("statuses", "empty script");
  }
  outcomes.success = outcomes.failure = outcomes.running = false;
  for (const Status status : *script) {
    if (condition && status == Status::Running) {
      throw PortValueError("statuses", "a condition cannot return RUNNING");
    }
    outcomes.success |= status == Status::Success;
    outcomes.failure |= status == Status::Failure;
    outcomes.running |= status == Status::Running;
  }
  // The last entry repeats forever: a script ending in RUNNING never finishes.
  outcomes.may_run_forever = script->back() == Status::Running;
}

}  // namespace

void registerScriptedLeaves(NodeFactory& factory) {
  const auto statuses = inputPort<StatusList>(
      "statuses", "results of the 1st, 2nd, ... tick, comma-separated; the last repeats");
  NodeTypeInfo& action = factory.registerAction<ScriptedAction>(
      "ScriptedAction", {statuses},
      "plays a scripted list of results, one per tick; counts its halts");
  action.check = [](const LiteralView& literals, std::size_t, Outcomes& outcomes) {
    scriptOutcomes(literals, outcomes, false);
  };
  NodeTypeInfo& condition = factory.registerCondition<ScriptedCondition>(
      "ScriptedCondition", {statuses}, "plays a scripted list of SUCCESS/FAILURE, one per tick");
  condition.check = [](const LiteralView& literals, std::size_t, Outcomes& outcomes) {
    scriptOutcomes(literals, outcomes, true);
  };
}

}  // namespace uvms::bt
