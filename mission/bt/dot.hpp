#pragma once

// Graphviz view of tree definitions (bt_check --dot): one cluster per tree,
// nodes shaped by kind (action: box, condition: ellipse, control: rounded
// box, decorator: hexagon, SubTree: folder with a dashed edge to the root of
// the tree it runs), port bindings in the label, children left to right in
// tick order (ordering=out). tests/mission/bt/test_bt_dot.py renders it with
// Graphviz and checks the SVG.

#include <ostream>

#include "mission/bt/document.hpp"
#include "mission/bt/factory.hpp"

namespace uvms::bt {

/// Writes every tree of `document` as one Graphviz digraph.
void writeDot(const TreeDocument& document, const NodeFactory& factory, std::ostream& out);

}  // namespace uvms::bt
