#include "libuvms/navigation/navigation_filter.hpp"

#include <cassert>
#include <cmath>
#include <limits>

#include <Eigen/LU>

namespace uvms::navigation {

namespace {

constexpr int kP = 0;  // error-state blocks
constexpr int kV = 3;
constexpr int kTh = 6;
constexpr int kBg = 9;
constexpr int kBa = 12;
constexpr double kPi = 3.14159265358979323846;

Eigen::Matrix3d skew(const Eigen::Vector3d& v) noexcept {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

Eigen::Quaterniond expSo3(const Eigen::Vector3d& rotation_vector) noexcept {
  const double angle = rotation_vector.norm();
  if (angle < 1e-12) {
    return Eigen::Quaterniond(1.0, 0.5 * rotation_vector.x(), 0.5 * rotation_vector.y(),
                              0.5 * rotation_vector.z())
        .normalized();
  }
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotation_vector / angle));
}

Eigen::Vector3d logSo3(const Eigen::Quaterniond& q) noexcept {
  const Eigen::AngleAxisd aa(q.w() < 0.0 ? Eigen::Quaterniond(-q.coeffs()) : q);
  return aa.angle() * aa.axis();
}

double wrapAngle(double a) noexcept {
  return std::remainder(a, 2.0 * kPi);
}

// Index of an aiding sample's source in the status arrays.
int aidingIndex(const AidingSample& sample) noexcept {
  switch (sample.index()) {
    case 0:
      return static_cast<int>(Aiding::kAttitude);
    case 1:
      return static_cast<int>(Aiding::kHeading);
    case 2:
      return static_cast<int>(Aiding::kDvl);
    case 3:
      return static_cast<int>(Aiding::kDepth);
    default:
      return static_cast<int>(Aiding::kPosition);
  }
}

}  // namespace

NavigationFilter::NavigationFilter(const NavigationFilterConfig& config) : config_(config) {
  assert(config_.imu_period > 0.0 && config_.history >= 0.0);
  aiding_config_[static_cast<int>(Aiding::kAttitude)] = &config_.attitude;
  aiding_config_[static_cast<int>(Aiding::kHeading)] = &config_.heading;
  aiding_config_[static_cast<int>(Aiding::kDvl)] = &config_.dvl;
  aiding_config_[static_cast<int>(Aiding::kDepth)] = &config_.depth;
  aiding_config_[static_cast<int>(Aiding::kPosition)] = &config_.position;
  const auto ticks = static_cast<std::size_t>(std::ceil(config_.history / config_.imu_period));
  ring_.resize(ticks + 1);
  status_.last_accepted.fill(-std::numeric_limits<double>::infinity());
  status_.missing.fill(true);
}

void NavigationFilter::initialize(double stamp, const NavigationState& state,
                                  const ErrorCovariance& covariance) noexcept {
  state_ = state;
  state_.orientation.normalize();
  covariance_ = covariance;
  size_ = 0;
  head_ = 0;
  initialized_ = true;
  status_.initialized = true;
  pushSlot(stamp, 0.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
}

NavigationFilter::Slot& NavigationFilter::slot(std::size_t logical) noexcept {
  assert(logical < size_);
  return ring_[(head_ + logical) % ring_.size()];
}

void NavigationFilter::pushSlot(double stamp, double dt, const Eigen::Vector3d& rate,
                                const Eigen::Vector3d& force) noexcept {
  if (size_ == ring_.size()) {
    head_ = (head_ + 1) % ring_.size();
    --size_;
  }
  ++size_;
  Slot& s = slot(size_ - 1);
  s.stamp = stamp;
  s.dt = dt;
  s.angular_rate = rate;
  s.specific_force = force;
  s.prior = state_;
  s.prior_covariance = covariance_;
  s.aiding_count = 0;
}

std::size_t NavigationFilter::nearestSlot(double stamp) const noexcept {
  // Slots are evenly spaced in time most of the time: a linear scan from the
  // newest is short for the common (recent) case.
  std::size_t best = size_ - 1;
  for (std::size_t i = size_; i-- > 0;) {
    const Slot& s = ring_[(head_ + i) % ring_.size()];
    const Slot& b = ring_[(head_ + best) % ring_.size()];
    if (std::abs(s.stamp - stamp) < std::abs(b.stamp - stamp))
      best = i;
    if (s.stamp < stamp)
      break;
  }
  return best;
}

void NavigationFilter::predict(double dt, const Eigen::Vector3d& rate,
                               const Eigen::Vector3d& force) noexcept {
  const Eigen::Matrix3d r = state_.orientation.toRotationMatrix();
  const Eigen::Vector3d omega = rate - state_.gyro_bias;
  const Eigen::Vector3d force_ned = r * (force - state_.accel_bias);
  const Eigen::Vector3d accel = force_ned + Eigen::Vector3d(0.0, 0.0, config_.gravity);

  state_.position += state_.velocity * dt + 0.5 * accel * dt * dt;
  state_.velocity += accel * dt;
  state_.orientation = (state_.orientation * expSo3(omega * dt)).normalized();

  // P <- F P F^T with F = I + E, E nonzero only in the blocks dp/dv = I dt,
  // dp/dtheta = A, dp/dba = D, dv/dtheta = B, dv/dba = C, dtheta/dbg = C.
  // Row blocks first (F P), then column blocks (. F^T); in the order p, v,
  // theta each update reads blocks not yet updated, so both passes run in
  // place.
  const Eigen::Matrix3d force_skew = skew(force_ned);
  const Eigen::Matrix3d a = -0.5 * dt * dt * force_skew;
  const Eigen::Matrix3d b = -dt * force_skew;
  const Eigen::Matrix3d c = -dt * r;
  const Eigen::Matrix3d d = 0.5 * dt * c;
  ErrorCovariance& p = covariance_;
  p.middleRows<3>(kP) +=
      dt * p.middleRows<3>(kV) + a * p.middleRows<3>(kTh) + d * p.middleRows<3>(kBa);
  p.middleRows<3>(kV) += b * p.middleRows<3>(kTh) + c * p.middleRows<3>(kBa);
  p.middleRows<3>(kTh) += c * p.middleRows<3>(kBg);
  p.middleCols<3>(kP) += dt * p.middleCols<3>(kV) + p.middleCols<3>(kTh) * a.transpose() +
                         p.middleCols<3>(kBa) * d.transpose();
  p.middleCols<3>(kV) +=
      p.middleCols<3>(kTh) * b.transpose() + p.middleCols<3>(kBa) * c.transpose();
  p.middleCols<3>(kTh) += p.middleCols<3>(kBg) * c.transpose();

  // Accelerometer white noise enters velocity and position together; the
  // gyro's enters attitude; biases and unmodelled acceleration are walks.
  const double qa = config_.accel_noise * config_.accel_noise;
  const double qg = config_.gyro_noise * config_.gyro_noise;
  const double qvw = config_.velocity_walk * config_.velocity_walk;
  const double qb = config_.gyro_bias_walk * config_.gyro_bias_walk;
  const double qba = config_.accel_bias_walk * config_.accel_bias_walk;
  const double dt2 = dt * dt;
  covariance_.block<3, 3>(kP, kP).diagonal().array() += 0.25 * qa * dt2 * dt2;
  covariance_.block<3, 3>(kP, kV).diagonal().array() += 0.5 * qa * dt2 * dt;
  covariance_.block<3, 3>(kV, kP).diagonal().array() += 0.5 * qa * dt2 * dt;
  covariance_.block<3, 3>(kV, kV).diagonal().array() += qa * dt2 + qvw * dt;
  covariance_.block<3, 3>(kTh, kTh).diagonal().array() += qg * dt2;
  covariance_.block<3, 3>(kBg, kBg).diagonal().array() += qb * dt;
  covariance_.block<3, 3>(kBa, kBa).diagonal().array() += qba * dt;
}

template <int M>
bool NavigationFilter::correct(const Eigen::Matrix<double, M, 1>& residual,
                               const Eigen::Matrix<double, M, kErrorStateDim>& h,
                               const Eigen::Matrix<double, M, M>& noise, double gate) noexcept {
  // Coefficient-based products: at 15 x 15 by 15 x M Eigen would otherwise
  // take its general (packing, cache-blocking) matrix product, which cost
  // half of the tick's time.
  const Eigen::Matrix<double, kErrorStateDim, M> pht = covariance_.lazyProduct(h.transpose());
  const Eigen::Matrix<double, M, M> s = h.lazyProduct(pht) + noise;
  // M <= 3: Eigen inverts fixed-size matrices that small in closed form.
  const Eigen::Matrix<double, M, M> s_inverse = s.inverse();
  const double d2 = residual.dot(s_inverse * residual);
  if (!(d2 <= gate))
    return false;  // also rejects NaN
  const Eigen::Matrix<double, kErrorStateDim, M> k = pht.lazyProduct(s_inverse);
  const Eigen::Matrix<double, kErrorStateDim, 1> dx = k * residual;
  // P - K S K^T (= (I - K H) P for the optimal gain), symmetrized: a
  // twelfth of the Joseph form's cost, and in double precision at these
  // condition numbers as accurate (the NEES test would show otherwise).
  covariance_.noalias() -= k.lazyProduct(pht.transpose());
  covariance_ = (0.5 * (covariance_ + covariance_.transpose())).eval();

  state_.position += dx.template segment<3>(kP);
  state_.velocity += dx.template segment<3>(kV);
  state_.orientation = (expSo3(dx.template segment<3>(kTh)) * state_.orientation).normalized();
  state_.gyro_bias += dx.template segment<3>(kBg);
  state_.accel_bias += dx.template segment<3>(kBa);
  return true;
}

bool NavigationFilter::fuse(const AidingSample& sample,
                            const Eigen::Vector3d& angular_rate) noexcept {
  const Eigen::Matrix3d r = state_.orientation.toRotationMatrix();
  if (const auto* att = std::get_if<AttitudeSample>(&sample)) {
    // Body attitude measured = sensor attitude * (sensor to body)^T.
    const Eigen::Quaterniond measured =
        att->orientation * Eigen::Quaterniond(config_.attitude.mount.rotation).conjugate();
    const Eigen::Vector3d residual = logSo3(measured * state_.orientation.conjugate());
    Eigen::Matrix<double, 3, kErrorStateDim> h = Eigen::Matrix<double, 3, kErrorStateDim>::Zero();
    h.block<3, 3>(0, kTh).setIdentity();
    const double rp = config_.roll_pitch_stddev * config_.roll_pitch_stddev;
    const double hd = config_.attitude_heading_stddev * config_.attitude_heading_stddev;
    const Eigen::Matrix3d noise = Eigen::Vector3d(rp, rp, hd).asDiagonal();
    return correct<3>(residual, h, noise, config_.attitude.gate);
  }
  if (const auto* hdg = std::get_if<HeadingSample>(&sample)) {
    const Eigen::Vector3d x_axis = r * config_.heading.mount.rotation.col(0);
    const double n = x_axis.head<2>().squaredNorm();
    if (n < 1e-6)
      return false;  // sensor x axis vertical: heading undefined
    const double predicted = std::atan2(x_axis.y(), x_axis.x());
    Eigen::Matrix<double, 1, 1> residual(wrapAngle(hdg->heading - predicted));
    Eigen::Matrix<double, 1, kErrorStateDim> h = Eigen::Matrix<double, 1, kErrorStateDim>::Zero();
    h(0, kTh) = -x_axis.x() * x_axis.z() / n;
    h(0, kTh + 1) = -x_axis.y() * x_axis.z() / n;
    h(0, kTh + 2) = 1.0;
    const Eigen::Matrix<double, 1, 1> noise(config_.heading_stddev * config_.heading_stddev);
    return correct<1>(residual, h, noise, config_.heading.gate);
  }
  if (const auto* dvl = std::get_if<DvlSample>(&sample)) {
    const SensorMount& m = config_.dvl.mount;
    const Eigen::Vector3d omega = angular_rate - state_.gyro_bias;
    const Eigen::Vector3d body_velocity = r.transpose() * state_.velocity;
    const Eigen::Vector3d predicted =
        m.rotation.transpose() * (body_velocity + omega.cross(m.lever_arm));
    const Eigen::Vector3d residual = dvl->velocity - predicted;
    Eigen::Matrix<double, 3, kErrorStateDim> h = Eigen::Matrix<double, 3, kErrorStateDim>::Zero();
    const Eigen::Matrix3d sensor_from_ned = m.rotation.transpose() * r.transpose();
    h.block<3, 3>(0, kV) = sensor_from_ned;
    h.block<3, 3>(0, kTh) = sensor_from_ned * skew(state_.velocity);
    h.block<3, 3>(0, kBg) = m.rotation.transpose() * skew(m.lever_arm);
    const double v = config_.dvl_velocity_stddev * config_.dvl_velocity_stddev;
    const Eigen::Matrix3d noise = Eigen::Matrix3d::Identity() * v;
    return correct<3>(residual, h, noise, config_.dvl.gate);
  }
  if (const auto* depth = std::get_if<DepthSample>(&sample)) {
    const Eigen::Vector3d arm = r * config_.depth.mount.lever_arm;
    Eigen::Matrix<double, 1, 1> residual(depth->depth - (state_.position.z() + arm.z()));
    Eigen::Matrix<double, 1, kErrorStateDim> h = Eigen::Matrix<double, 1, kErrorStateDim>::Zero();
    h(0, kP + 2) = 1.0;
    h.block<1, 3>(0, kTh) = -skew(arm).row(2);
    const Eigen::Matrix<double, 1, 1> noise(config_.depth_stddev * config_.depth_stddev);
    return correct<1>(residual, h, noise, config_.depth.gate);
  }
  const auto& fix = std::get<PositionFixSample>(sample);
  const Eigen::Vector3d arm = r * config_.position.mount.lever_arm;
  const Eigen::Vector3d residual = fix.position - (state_.position + arm);
  Eigen::Matrix<double, 3, kErrorStateDim> h = Eigen::Matrix<double, 3, kErrorStateDim>::Zero();
  h.block<3, 3>(0, kP).setIdentity();
  h.block<3, 3>(0, kTh) = -skew(arm);
  const Eigen::Matrix3d noise = fix.stddev.cwiseProduct(fix.stddev).asDiagonal();
  if (fix.has_down)
    return correct<3>(residual, h, noise, config_.position.gate);
  return correct<2>(residual.head<2>(), h.topRows<2>(), noise.topLeftCorner<2, 2>(),
                    config_.position.gate);
}

void NavigationFilter::fuseSlot(Slot& s) noexcept {
  for (int i = 0; i < s.aiding_count; ++i) {
    StoredAiding& stored = s.aiding[static_cast<std::size_t>(i)];
    const int source = aidingIndex(stored.sample);
    const bool accepted = fuse(stored.sample, s.angular_rate);
    if (accepted) {
      const double stamp = stampOf(stored.sample);
      double& last = status_.last_accepted[static_cast<std::size_t>(source)];
      if (stamp > last)
        last = stamp;
    }
    if (!stored.counted) {
      stored.counted = true;
      ++(accepted ? counters_.accepted : counters_.outliers)[static_cast<std::size_t>(source)];
    }
  }
}

void NavigationFilter::update(const NavigationInput& input, NavigationEstimate& out) noexcept {
  if (!initialized_) {
    for (std::size_t i = 0; i < input.aiding_count; ++i) {
      if (const auto* att = std::get_if<AttitudeSample>(&input.aiding[i])) {
        NavigationState start;
        start.orientation =
            att->orientation * Eigen::Quaterniond(config_.attitude.mount.rotation).conjugate();
        ErrorCovariance p = ErrorCovariance::Zero();
        const auto square = [](double x) { return x * x; };
        p.block<3, 3>(kP, kP).diagonal().setConstant(square(config_.initial_position_stddev));
        p(kP + 2, kP + 2) = square(config_.initial_depth_stddev);
        p.block<3, 3>(kV, kV).diagonal().setConstant(square(config_.initial_velocity_stddev));
        p.block<3, 3>(kTh, kTh).diagonal().setConstant(square(config_.initial_attitude_stddev));
        p.block<3, 3>(kBg, kBg).diagonal().setConstant(square(config_.initial_gyro_bias_stddev));
        p.block<3, 3>(kBa, kBa).diagonal().setConstant(square(config_.initial_accel_bias_stddev));
        initialize(input.imu.stamp, start, p);
        slot(0).angular_rate = config_.imu_mount.rotation * input.imu.angular_velocity;
        slot(0).specific_force = config_.imu_mount.rotation * input.imu.specific_force;
        break;
      }
    }
    if (!initialized_) {
      ++counters_.uninitialized_ticks;
      writeEstimate(out);
      out.stamp = input.imu.stamp;
      return;
    }
  } else {
    const double dt = input.imu.stamp - slot(size_ - 1).stamp;
    const Eigen::Vector3d rate = config_.imu_mount.rotation * input.imu.angular_velocity;
    // The IMU sits off base_link: its specific force carries the tangential
    // and centripetal accelerations of its lever arm l, removed here once
    // (f_body = f_imu - alpha x l - w x (w x l), alpha from consecutive
    // rates). A docked vehicle rocking on its magnet at 1-2 rad/s^2 would
    // otherwise put centimetres per second of error into the velocity.
    const Eigen::Vector3d& lever = config_.imu_mount.lever_arm;
    const Eigen::Vector3d alpha = dt > 0.0
                                      ? Eigen::Vector3d((rate - slot(size_ - 1).angular_rate) / dt)
                                      : Eigen::Vector3d::Zero();
    const Eigen::Vector3d force = config_.imu_mount.rotation * input.imu.specific_force -
                                  alpha.cross(lever) - rate.cross(rate.cross(lever));
    if (!(dt > 0.0)) {
      ++counters_.imu_out_of_order;
    } else if (dt > config_.max_imu_gap) {
      // Not integrated: the history restarts at the new sample.
      ++counters_.imu_gaps;
      size_ = 0;
      pushSlot(input.imu.stamp, 0.0, rate, force);
    } else {
      predict(dt, rate, force);
      pushSlot(input.imu.stamp, dt, rate, force);
    }
  }

  // Queue each aiding sample in the tick nearest its stamp, then re-run the
  // ticks from the oldest one touched.
  std::size_t rerun_from = size_;
  const double oldest = slot(0).stamp - 0.5 * config_.imu_period;
  for (std::size_t i = 0; i < input.aiding_count; ++i) {
    const AidingSample& sample = input.aiding[i];
    const auto source = static_cast<std::size_t>(aidingIndex(sample));
    if (const auto* dvl = std::get_if<DvlSample>(&sample); dvl && !dvl->bottom_lock) {
      ++counters_.no_bottom_lock;
      continue;
    }
    if (const auto* fix = std::get_if<PositionFixSample>(&sample); fix && !fix->fix) {
      ++counters_.no_fix;
      continue;
    }
    const double stamp = stampOf(sample);
    if (!(stamp >= oldest)) {
      ++counters_.too_old[source];
      continue;
    }
    const std::size_t k = nearestSlot(stamp);
    Slot& s = slot(k);
    if (s.aiding_count == kMaxAidingPerSlot) {
      ++counters_.slot_full[source];
      continue;
    }
    s.aiding[static_cast<std::size_t>(s.aiding_count++)] = StoredAiding{sample, false};
    if (k < rerun_from)
      rerun_from = k;
  }
  if (rerun_from < size_) {
    Slot& first = slot(rerun_from);
    state_ = first.prior;
    covariance_ = first.prior_covariance;
    fuseSlot(first);
    for (std::size_t k = rerun_from + 1; k < size_; ++k) {
      Slot& s = slot(k);
      predict(s.dt, s.angular_rate, s.specific_force);
      s.prior = state_;
      s.prior_covariance = covariance_;
      fuseSlot(s);
    }
  }

  writeEstimate(out);
}

void NavigationFilter::writeEstimate(NavigationEstimate& out) const noexcept {
  out.state = state_;
  out.covariance = covariance_;
  out.status = status_;
  out.status.initialized = initialized_;
  if (!initialized_) {
    out.status.valid = false;
    out.status.missing.fill(true);
    return;
  }
  const Slot& newest = ring_[(head_ + size_ - 1) % ring_.size()];
  out.stamp = newest.stamp;
  const Eigen::Matrix3d r = state_.orientation.toRotationMatrix();
  out.linear_velocity = r.transpose() * state_.velocity;
  out.angular_velocity = newest.angular_rate - state_.gyro_bias;
  for (int i = 0; i < kAidingCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    out.status.missing[k] =
        !(newest.stamp - status_.last_accepted[k] <= aiding_config_[k]->timeout);
  }
  const bool attitude_aided = !out.status.missing[static_cast<int>(Aiding::kAttitude)] ||
                              !out.status.missing[static_cast<int>(Aiding::kHeading)];
  const double horizontal = std::sqrt(covariance_(0, 0) + covariance_(1, 1));
  out.status.valid = attitude_aided && horizontal <= config_.max_position_stddev;
}

}  // namespace uvms::navigation
