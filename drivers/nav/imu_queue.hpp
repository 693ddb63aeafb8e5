#pragma once

// The IMU samples of one tick, oldest first. At the Girona1000's rates one
// arrives per 10 ms tick; a late serial burst can bring a few at once, and
// each drives one filter prediction.

#include "drivers/nav/sample_queue.hpp"
#include "libuvms/navigation/navigation_samples.hpp"

namespace uvms::drivers {

/// Up to 16 IMU samples a tick.
using ImuQueue = SampleQueue<navigation::ImuSample, 16>;

}  // namespace uvms::drivers
