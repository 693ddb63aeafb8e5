// bt_run: dry-runs a behaviour tree on the simulated clock with the built-in
// ScriptedAction / ScriptedCondition leaves, printing one line per status
// change and per halt (the TraceObserver format). See README.md.

#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>

#include "apps/common/app_main.hpp"
#include "apps/common/cli.hpp"
#include "mission/bt/factory.hpp"
#include "mission/bt/recorder.hpp"
#include "mission/bt/replay.hpp"
#include "mission/bt/scripted_leaves.hpp"
#include "mission/bt/trace_observer.hpp"
#include "mission/bt/tree.hpp"

namespace {

constexpr const char* kUsage =
    "usage: bt_run FILE [--tree ID] [--ticks N] [--dt S] [--record OUT] [--budget S]\n"
    "       bt_run FILE --replay RECORD\n"
    "\n"
    "Ticks tree ID (default: main_tree, or the file's only tree) at t = 0, dt, 2 dt, ...\n"
    "(dt default 0.1 s) until the root finishes or N ticks (default 100) have run, then\n"
    "halts whatever is still RUNNING. Prints '<tick> <path> OLD->NEW' per status change\n"
    "('(halted)' for halts), runtime errors, and at the end 'result <STATUS> after <k>\n"
    "tick(s)' and 'halts <path> <n>' per ScriptedAction. --record writes a replay record;\n"
    "--replay replays one (leaves stubbed) and checks the status changes are identical.\n"
    "--budget S reports nodes whose tick takes longer than S seconds (steady clock).\n"
    "Exit status: 0 ran (or replay identical), 1 invalid tree / replay differs, 2 usage.\n";

// The wall-clock source for --budget: applications inject it, the library
// never reads the wall clock itself.
class SteadyClock final : public uvms::Clock {
 public:
  double now() const noexcept override {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
};

uvms::bt::NodeFactory makeFactory() {
  uvms::bt::NodeFactory factory;
  uvms::bt::registerScriptedLeaves(factory);
  return factory;
}

int parseCount(const std::string& text, const std::string& what) {
  const double value = uvms::apps::parseNumber(text, what);
  if (value < 1 || value != static_cast<double>(static_cast<long>(value)) || value > 1e9) {
    throw uvms::apps::UsageError(what + ": expected a whole number >= 1, got '" + text + "'");
  }
  return static_cast<int>(value);
}

int replayRecord(const uvms::bt::TreeDocument& document, const uvms::bt::NodeFactory& factory,
                 const std::string& path) {
  const uvms::bt::Record record = uvms::bt::readRecordFile(path);
  uvms::bt::TraceObserver trace(std::cout);
  const uvms::bt::ReplayResult result = uvms::bt::replay(record, document, factory, &trace);
  if (!result.identical) {
    std::cout << "replay differs: " << result.mismatch << '\n';
    return 1;
  }
  std::cout << "replay identical: " << result.ticks << " tick(s)\n";
  return 0;
}

int run(int argc, char** argv) {
  const uvms::apps::CommandLine cli(argc, argv,
                                    {{"--tree", 1},
                                     {"--ticks", 1},
                                     {"--dt", 1},
                                     {"--record", 1},
                                     {"--replay", 1},
                                     {"--budget", 1},
                                     {"--help", 0}});
  if (cli.has("--help")) {
    std::cout << kUsage;
    return 0;
  }
  if (cli.positional().size() != 1) {
    throw uvms::apps::UsageError("expected exactly one tree file");
  }
  const int ticks = parseCount(cli.value("--ticks", "100"), "--ticks");
  const double dt = uvms::apps::parseNumber(cli.value("--dt", "0.1"), "--dt");
  if (!(dt > 0.0)) {
    throw uvms::apps::UsageError("--dt must be > 0");
  }
  const uvms::bt::NodeFactory factory = makeFactory();
  const uvms::bt::TreeDocument document = uvms::bt::loadDocument(cli.positional().front());
  if (cli.has("--replay")) {
    return replayRecord(document, factory, cli.value("--replay", ""));
  }

  uvms::ManualClock clock;
  const auto tree = uvms::bt::buildTree(document, factory, clock, cli.value("--tree", ""));
  uvms::bt::TraceObserver trace(std::cout);
  tree->addObserver(trace);
  std::ofstream record_file;
  std::unique_ptr<uvms::bt::Recorder> recorder;
  if (cli.has("--record")) {
    record_file.open(cli.value("--record", ""));
    if (!record_file) {
      std::cerr << "bt_run: cannot write " << cli.value("--record", "") << '\n';
      return 1;
    }
    recorder = std::make_unique<uvms::bt::Recorder>(record_file, *tree);
    tree->addObserver(*recorder);
  }
  SteadyClock steady;
  if (cli.has("--budget")) {
    const double budget = uvms::apps::parseNumber(cli.value("--budget", ""), "--budget");
    if (!(budget > 0.0)) {
      throw uvms::apps::UsageError("--budget must be > 0");
    }
    tree->enableTiming(steady, budget);
  }

  int done = 0;
  uvms::bt::Status result = uvms::bt::Status::Idle;
  for (int k = 0; k < ticks; ++k) {
    clock.set(k * dt);
    result = tree->tick();
    ++done;
    if (uvms::bt::isFinished(result)) {
      break;
    }
  }
  if (result == uvms::bt::Status::Running) {
    tree->halt();
  }
  std::cout << "result " << uvms::bt::toString(result) << " after " << done << " tick(s)\n";
  for (const uvms::bt::Node* node : tree->nodes()) {
    if (const auto* action = dynamic_cast<const uvms::bt::ScriptedAction*>(node)) {
      std::cout << "halts " << node->path() << ' ' << action->halts() << '\n';
    }
  }
  return 0;
}

// A tree's diagnostics already name their files and lines: printed as they are.
int runReportingTreeErrors(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const uvms::bt::TreeError& e) {
    std::cerr << e.what() << '\n';
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  return uvms::apps::runApp({"bt_run", kUsage, 1}, runReportingTreeErrors, argc, argv);
}
