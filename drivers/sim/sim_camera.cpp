#include "drivers/sim/sim_camera.hpp"

namespace uvms::drivers::sim {

SimCamera::SimCamera(const CameraModel& camera, const MarkedCylinder& structure,
                     const RenderOptions& options)
    : renderer_(camera, structure, options) {}

bool SimCamera::grab(CameraFrame& frame) {
  std::unique_lock<std::mutex> lock(mutex_);
  exposed_.wait(lock, [this] { return closed_ || exposure_count_ > delivered_; });
  if (closed_) {
    return false;
  }
  return deliver(lock, frame);
}

bool SimCamera::tryGrab(CameraFrame& frame) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (closed_ || exposure_count_ == delivered_) {
    return false;
  }
  return deliver(lock, frame);
}

bool SimCamera::deliver(std::unique_lock<std::mutex>& lock, CameraFrame& frame) {
  delivered_ = exposure_count_;
  const double stamp = stamp_;
  const Eigen::Isometry3d pose = world_T_camera_;
  lock.unlock();
  const std::lock_guard<std::mutex> render_lock(render_mutex_);
  renderer_.render(pose, frame.image);
  frame.stamp = stamp;
  return true;
}

void SimCamera::expose(double stamp, const Eigen::Isometry3d& world_T_camera) noexcept {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stamp_ = stamp;
    world_T_camera_ = world_T_camera;
    ++exposure_count_;
  }
  newest_stamp_.store(stamp, std::memory_order_release);
  exposed_.notify_all();
}

void SimCamera::close() noexcept {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }
  exposed_.notify_all();
}

std::uint64_t SimCamera::exposures() const noexcept {
  const std::lock_guard<std::mutex> lock(mutex_);
  return exposure_count_;
}

}  // namespace uvms::drivers::sim
