// Deterministic replay on the mission trees (mission/trees/*.yaml): each
// tree runs with the mission's node types (their ports and analysis, from
// registerMissionNodes) but random leaf results, is recorded, and the record
// replays — every leaf stubbed — into the identical status changes.

#include <filesystem>
#include <sstream>

#include <gtest/gtest.h>

#include "mission/bt/check.hpp"
#include "mission/bt/recorder.hpp"
#include "mission/bt/replay.hpp"
#include "mission/bt/tree.hpp"
#include "mission/nodes/mission_nodes.hpp"
#include "tests/mission/bt/random_trees.hpp"

namespace uvms::bt {
namespace {

std::vector<std::string> missionTreeFiles() {
  std::vector<std::string> files;
  const std::filesystem::path dir = std::filesystem::path(UVMS_SOURCE_DIR) / "mission" / "trees";
  if (std::filesystem::is_directory(dir)) {
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (entry.path().extension() == ".yaml") {
        files.push_back(entry.path().string());
      }
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(MissionReplay, RandomRunsOfTheMissionTreesReplayIdentically) {
  const auto files = missionTreeFiles();
  if (files.empty()) {
    GTEST_SKIP() << "no mission/trees/*.yaml";
  }
  NodeFactory factory;
  mission::registerMissionNodes(factory);
  std::mt19937 rng(4242);
  // Same node types and ports, random results: no robot is driven.
  const NodeFactory random = factory.withLeavesCreatedBy([&rng](const NodeConfig& config) {
    return config.kind == NodeKind::Condition
               ? std::unique_ptr<Node>(std::make_unique<test::RandomCondition>(config, rng))
               : std::unique_ptr<Node>(std::make_unique<test::RandomAction>(config, rng));
  });
  int runs = 0;
  std::size_t changes = 0;
  std::size_t ticks = 0;
  for (const auto& file : files) {
    const TreeDocument document = loadDocument(file);
    for (const auto& id : entryTrees(document)) {
      ASSERT_EQ(errorCount(checkTree(document, factory, id)), 0u) << file << " " << id;
      for (int run = 0; run < 40; ++run) {
        ManualClock clock;
        auto tree = buildTree(document, random, clock, id);
        std::ostringstream record_text;
        Recorder recorder(record_text, *tree);
        tree->addObserver(recorder);
        for (int t = 0; t < 200 && tree->tick() == Status::Running; ++t) {
          clock.advance(0.5);  // long enough for the trees' Timeouts to expire
        }
        tree->halt();
        std::istringstream in(record_text.str());
        const ReplayResult result = replay(readRecord(in, file), document, factory);
        EXPECT_TRUE(result.identical) << file << " " << id << ": " << result.mismatch;
        EXPECT_GT(result.ticks, 1u);
        ++runs;
        ticks += result.ticks;
        const Record record = [&] {
          std::istringstream again(record_text.str());
          return readRecord(again, file);
        }();
        for (const auto& tick : record.ticks) {
          changes += tick.changes.size();
        }
      }
    }
  }
  EXPECT_GT(runs, 0);
  // Coverage guard: random failures often send a run to its abort branch
  // within a few ticks; over all runs the trees must still change a lot.
  EXPECT_GT(ticks, 2u * static_cast<std::size_t>(runs));
  EXPECT_GT(changes, 500u);
}

}  // namespace
}  // namespace uvms::bt
