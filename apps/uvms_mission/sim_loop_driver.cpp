#include "apps/uvms_mission/sim_loop_driver.hpp"

namespace uvms::apps {

void SimLoopDriver::waitForTick() noexcept {
  if (timer_ != nullptr) {
    // The nominal release time it returns is the simulator's own clock here;
    // lateness is counted by the timer (overruns(), worstLateness()).
    timer_->waitNextTick();
  }
}

}  // namespace uvms::apps
