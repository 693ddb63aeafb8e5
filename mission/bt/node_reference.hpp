#pragma once

// The node reference for tree authors, generated from the factory's node
// types (bt_check --node-reference writes docs/nodes.md with it): kind,
// description, children, and every port with its direction, value type,
// default and description. The registrations are the only place ports are
// declared, so the reference cannot drift from what the loader accepts.

#include <ostream>

#include "mission/bt/factory.hpp"

namespace uvms::bt {

/// Writes one Markdown section per node kind (control nodes, decorators,
/// subtrees, actions, conditions), node types sorted by name within each,
/// with "###" headings per node type.
void writeNodeReference(const NodeFactory& factory, std::ostream& out);

}  // namespace uvms::bt
