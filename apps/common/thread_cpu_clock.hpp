#pragma once

// The CPU time the calling thread has used (CLOCK_THREAD_CPUTIME_ID), as a
// uvms::Clock: what a control tick costs, independent of preemption and of
// how fast the simulation runs against the wall clock.

#include "libuvms/common/clock.hpp"

namespace uvms::apps {

/// CPU seconds of the thread that calls now().
class ThreadCpuClock final : public Clock {
 public:
  double now() const noexcept override;
};

}  // namespace uvms::apps
