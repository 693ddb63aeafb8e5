#pragma once

// The aiding samples (attitude, heading, DVL, depth, fixes) of one tick, in
// any order; the simulator fills the same queue as the drivers.

#include "drivers/nav/sample_queue.hpp"
#include "libuvms/navigation/navigation_samples.hpp"

namespace uvms::drivers {

/// Up to 32 aiding samples a tick (the busiest tick brings four).
using AidingQueue = SampleQueue<navigation::AidingSample, 32>;

}  // namespace uvms::drivers
