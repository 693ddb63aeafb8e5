// Behaviour-tree files (mission/bt/document.hpp, check.hpp, tree.hpp), as
// bt_check and uvms_mission read them: the input parsed as a tree file,
// checked against every node type the mission registers (built-ins,
// scripted test leaves, mission nodes), and, when it has no error, built
// with the robot-free node types and ticked. Parsing reports problems as
// diagnostics and never throws; building throws only TreeError. Invariants:
// every diagnostic names the file and a position; a document the checker
// accepts either builds or is refused by buildTree with a TreeError.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "libuvms/common/clock.hpp"
#include "mission/bt/check.hpp"
#include "mission/bt/document.hpp"
#include "mission/bt/factory.hpp"
#include "mission/bt/tree.hpp"
#include "mission/nodes/mission_nodes.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace {

using namespace uvms;

constexpr const char* kSource = "fuzz_tree.yaml";

const bt::NodeFactory& missionFactory() {
  static const bt::NodeFactory factory = [] {
    bt::NodeFactory f;
    bt::registerScriptedLeaves(f);
    mission::registerMissionNodes(f);
    return f;
  }();
  return factory;
}

// The node types a tree can be built with without a robot.
const bt::NodeFactory& robotFreeFactory() {
  static const bt::NodeFactory factory = [] {
    bt::NodeFactory f;
    bt::registerScriptedLeaves(f);
    return f;
  }();
  return factory;
}

// Includes resolve against an empty folder: the input cannot pull in files.
const std::string& includeFolder() {
  static const std::string folder = [] {
    const auto path = std::filesystem::temp_directory_path() / "uvms_fuzz_bt_includes_empty";
    std::filesystem::create_directories(path);
    return path.string();
  }();
  return folder;
}

void checkDiagnostics(const std::vector<bt::Diagnostic>& diagnostics) {
  for (const bt::Diagnostic& diagnostic : diagnostics) {
    UVMS_FUZZ_CHECK(!diagnostic.where.file.empty() && !diagnostic.message.empty());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const bt::TreeDocument document = bt::parseDocument(text, kSource, includeFolder());
  checkDiagnostics(document.diagnostics);
  const std::vector<bt::Diagnostic> problems = bt::checkDocument(document, missionFactory());
  checkDiagnostics(problems);
  if (bt::errorCount(problems) > 0 || document.defaultTree().empty()) {
    return 0;
  }
  ManualClock clock;
  try {
    const std::unique_ptr<bt::Tree> tree = bt::buildTree(document, robotFreeFactory(), clock);
    UVMS_FUZZ_CHECK(tree != nullptr);
    for (int i = 0; i < 20 && tree->tick() == bt::Status::Running; ++i) {
      clock.advance(0.1);
    }
    tree->halt();
  } catch (const bt::TreeError&) {
    // Mission node types need the robot's bindings: the documented refusal.
  }
  return 0;
}
