#include "apps/common/thread_cpu_clock.hpp"

#include <ctime>

namespace uvms::apps {

double ThreadCpuClock::now() const noexcept {
  timespec t{};
  // Cannot fail for a valid clock id and pointer (clock_gettime(2)).
  const int status = clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return status == 0 ? static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec) : 0.0;
}

}  // namespace uvms::apps
