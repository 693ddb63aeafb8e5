#pragma once

// The world's truth at the end of an emulated run. In the vehicle mode the
// mission binary has no truth (it sees only its drivers), so the emulator,
// which is the world, reports where the vehicle really ended: depth, the
// magnet, the piston, the arms, and every attachment and detachment. The
// HIL tests and tools/run_hil.sh judge the run's safety on it
// (docs/emulator.md, "Truth").

#include <iosfwd>

#include "drivers/sim/simulator.hpp"

namespace uvms::apps {

/// Writes the simulator's final state and magnet events as one JSON object:
/// {"time", "depth", "velocity" (NED [m/s]), "magnet_attached", "piston", "arm_fold_error",
///  "magnet_events": [{"time", "type", "tension", "moment"}], "detachments"}
/// (SI units; a detachment is an event by force or by moment).
void writeWorldTruth(const drivers::sim::Simulator& sim, std::ostream& out);

}  // namespace uvms::apps
