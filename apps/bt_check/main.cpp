// bt_check: validates and lints behaviour-tree files without running them.
//
// Prints every problem as "file:line:col: error|warning: message" (all of
// them, sorted), then a summary; exit status 1 when there is any error, 2 on
// a usage error. --dot writes a Graphviz view of every tree. See README.md.

#include <fstream>
#include <iostream>
#include <set>

#include "apps/common/app_main.hpp"
#include "apps/common/cli.hpp"
#include "mission/bt/check.hpp"
#include "mission/bt/dot.hpp"
#include "mission/bt/factory.hpp"
#include "mission/nodes/mission_nodes.hpp"

namespace {

constexpr const char* kUsage =
    "usage: bt_check FILE... [--dot OUT]\n"
    "\n"
    "Checks behaviour-tree YAML files (docs/behavior-trees.md) against the registered node\n"
    "types: structure, ports, literals, subtrees, variable types, write-before-read, nodes\n"
    "that can never run; warns about actions that may run forever without a Timeout.\n"
    "Each FILE is checked with the files it includes. --dot writes Graphviz of all trees.\n"
    "Exit status: 0 no errors, 1 errors, 2 usage error.\n";

// The node types bt_check knows: the built-ins, the scripted test leaves and
// the mission's node types (registered as the mission registers them; they
// need a robot only when a tree is built, which checking never does).
uvms::bt::NodeFactory makeFactory() {
  uvms::bt::NodeFactory factory;
  uvms::bt::registerScriptedLeaves(factory);
  uvms::mission::registerMissionNodes(factory);
  return factory;
}

int run(int argc, char** argv) {
  const uvms::apps::CommandLine cli(argc, argv, {{"--dot", 1}, {"--help", 0}});
  if (cli.has("--help")) {
    std::cout << kUsage;
    return 0;
  }
  if (cli.positional().empty()) {
    throw uvms::apps::UsageError("no tree file given");
  }
  const uvms::bt::NodeFactory factory = makeFactory();
  std::set<std::string> printed;
  std::size_t errors = 0;
  std::size_t warnings = 0;
  std::size_t trees = 0;
  uvms::bt::TreeDocument all;
  std::set<std::string> ids;
  for (const std::string& file : cli.positional()) {
    const uvms::bt::TreeDocument document = uvms::bt::loadDocument(file);
    for (const auto& diagnostic : uvms::bt::checkDocument(document, factory)) {
      if (!printed.insert(diagnostic.str()).second) {
        continue;  // an included file shared by two FILEs
      }
      std::cout << diagnostic.str() << '\n';
      (diagnostic.severity == uvms::bt::Diagnostic::Severity::Error ? errors : warnings) += 1;
    }
    for (const auto& tree : document.trees) {
      if (ids.insert(tree.id).second) {
        all.trees.push_back(tree);
        ++trees;
      }
    }
  }
  if (cli.has("--dot")) {
    const std::string path = cli.value("--dot", "");
    std::ofstream out(path);
    if (!out) {
      std::cerr << "bt_check: cannot write " << path << '\n';
      return 1;
    }
    uvms::bt::writeDot(all, factory, out);
  }
  std::cout << "bt_check: " << cli.positional().size() << " file(s), " << trees
            << " tree(s): " << errors << " error(s), " << warnings << " warning(s)\n";
  return errors > 0 ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  return uvms::apps::runApp({"bt_check", kUsage, 1}, run, argc, argv);
}
