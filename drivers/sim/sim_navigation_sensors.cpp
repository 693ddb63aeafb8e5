#include "drivers/sim/sim_navigation_sensors.hpp"

#include <cmath>

#include "drivers/nav/nav_sensor_config.hpp"
#include "drivers/sim/mass_properties.hpp"
#include "drivers/sim/plant.hpp"

namespace uvms::drivers::sim {
namespace {

// Noise stream numbers (noise_stream.hpp): fixed per sensor, never reused;
// 1 to 3 belong to the simulator's other sensors.
constexpr std::uint64_t kImuStream = 4;
constexpr std::uint64_t kAttitudeStream = 5;
constexpr std::uint64_t kDvlStream = 6;
constexpr std::uint64_t kPressureStream = 7;
constexpr std::uint64_t kGpsStream = 8;
constexpr std::uint64_t kConstantsStream = 9;

Eigen::Vector3d gaussian3(NoiseStream& noise, double sigma) noexcept {
  const double x = noise.gaussian(sigma);
  const double y = noise.gaussian(sigma);
  return {x, y, noise.gaussian(sigma)};
}

/// Position in NED of a point fixed at `lever_arm` in the body.
Eigen::Vector3d pointPosition(const PlantState& state, const Eigen::Vector3d& lever_arm) noexcept {
  return state.position + state.orientation * lever_arm;
}

/// Velocity over ground, in the body frame, of a point at `lever_arm`.
Eigen::Vector3d pointBodyVelocity(const PlantState& state,
                                  const Eigen::Vector3d& lever_arm) noexcept {
  const Eigen::Vector3d v = state.twist.head<3>();
  const Eigen::Vector3d w = state.twist.tail<3>();
  return v + w.cross(lever_arm);
}

double periodOf(const SensorTiming& timing) {
  return 1.0 / timing.rate;
}

}  // namespace

DriverSettings driverSettings(const ConfigNode& navigation) {
  const NavSensorsConfig sensors = NavSensorsConfig::fromConfig(navigation["sensors"]);
  DriverSettings out;
  const auto set = [&out](NavigationSensor sensor, double latency) {
    out.latency[static_cast<std::size_t>(sensor)] = latency;
  };
  if (sensors.imu) {
    set(NavigationSensor::kIns, sensors.imu->link.latency);
  }
  if (sensors.ahrs) {
    out.attitude_latency = sensors.ahrs->link.latency;
  }
  if (sensors.dvl) {
    set(NavigationSensor::kDvl, sensors.dvl->link.latency);
  }
  if (sensors.depth) {
    set(NavigationSensor::kPressure, sensors.depth->link.latency);
  }
  if (sensors.gps) {
    set(NavigationSensor::kGps, sensors.gps->link.latency);
    out.gps_fix_stddev = sensors.gps->fix_stddev;
  }
  return out;
}

SimNavigationSensors::SimNavigationSensors(const NavigationSensorParameters& parameters,
                                           const NavigationSensorErrors& errors,
                                           double seabed_depth, std::uint64_t seed)
    : parameters_(parameters),
      errors_(errors),
      seabed_depth_(seabed_depth),
      imu_noise_(seed, kImuStream),
      attitude_noise_(seed, kAttitudeStream),
      dvl_noise_(seed, kDvlStream),
      pressure_noise_(seed, kPressureStream),
      gps_noise_(seed, kGpsStream),
      roll_drift_(errors.roll_pitch_drift, attitude_noise_),
      pitch_drift_(errors.roll_pitch_drift, attitude_noise_),
      heading_drift_(errors.heading_drift, attitude_noise_),
      imu_sampler_{periodOf(parameters.imu), 0.0},
      dvl_sampler_{periodOf(parameters.dvl), 0.0},
      pressure_sampler_{periodOf(parameters.pressure), 0.0},
      gps_sampler_{periodOf(parameters.gps), 0.0} {
  NoiseStream constants(seed, kConstantsStream);
  gyro_bias_ = gaussian3(constants, errors.gyro_bias);
  accel_bias_ = gaussian3(constants, errors.accel_bias);
  heading_bias_ = constants.gaussian(errors.heading_bias);
  dvl_scale_ = 1.0 + constants.gaussian(errors.dvl_scale_factor);
  depth_bias_ = constants.gaussian(errors.depth_bias);
  dvl_rotation_ =
      parameters.dvl_mount.rotation *
      Eigen::AngleAxisd(constants.gaussian(errors.dvl_misalignment), Eigen::Vector3d::UnitZ())
          .toRotationMatrix();
}

template <class Sample>
void SimNavigationSensors::send(Wire<Sample>& wire, Output output, double t, double latency,
                                const Sample& sample) noexcept {
  if (wire.size == wire.items.size()) {
    ++overflows_;
    return;
  }
  const double arrival = driver_.at_measurement ? t : t + latency;
  wire.items[wire.size++] = InFlight<Sample>{arrival, output, sample};
}

double SimNavigationSensors::driverLatency(Output output) const noexcept {
  switch (output) {
    case Output::kImu:
      return driver_.latency[static_cast<std::size_t>(NavigationSensor::kIns)];
    case Output::kAttitude:
      return driver_.attitude_latency;
    case Output::kDvl:
      return driver_.latency[static_cast<std::size_t>(NavigationSensor::kDvl)];
    case Output::kPressure:
      return driver_.latency[static_cast<std::size_t>(NavigationSensor::kPressure)];
    case Output::kGps:
      return driver_.latency[static_cast<std::size_t>(NavigationSensor::kGps)];
  }
  return 0.0;
}

void SimNavigationSensors::measure(
    double t, const PlantState& state,
    const std::array<bool, kNavigationSensorCount>& links_up) noexcept {
  if (imu_sampler_.due(t)) {
    measureIns(t, state, links_up[static_cast<int>(NavigationSensor::kIns)]);
  }
  if (dvl_sampler_.due(t)) {
    measureDvl(t, state, links_up[static_cast<int>(NavigationSensor::kDvl)]);
  }
  if (pressure_sampler_.due(t)) {
    measurePressure(t, state, links_up[static_cast<int>(NavigationSensor::kPressure)]);
  }
  if (gps_sampler_.due(t)) {
    measureGps(t, state, links_up[static_cast<int>(NavigationSensor::kGps)]);
  }
}

void SimNavigationSensors::measureIns(double t, const PlantState& state, bool up) noexcept {
  const navigation::SensorMount& mount = parameters_.imu_mount;
  const Eigen::Matrix3d rotation = state.orientation.toRotationMatrix();
  const Eigen::Vector3d imu_velocity = rotation * pointBodyVelocity(state, mount.lever_arm);
  const double dt = t - previous_imu_time_;
  const bool integrate = has_previous_imu_ && dt > 0.0;
  // The errors evolve whether or not the wire carries the sample.
  const double roll_error = roll_drift_.step(dt, attitude_noise_);
  const double pitch_error = pitch_drift_.step(dt, attitude_noise_);
  const double heading_error = heading_drift_.step(dt, attitude_noise_);
  if (integrate) {
    gyro_bias_ += gaussian3(imu_noise_, errors_.gyro_bias_walk * std::sqrt(dt));
  }
  if (integrate && up) {
    // What a strapdown IMU reports over its period: the mean specific force
    // (velocity increment minus gravity) in the frame at the period's start,
    // and the rotation increment as a mean rate. The filter integrates
    // exactly these, so only the sensor's own errors separate it from truth.
    const Eigen::Vector3d gravity(0.0, 0.0, kGravity);
    const Eigen::Vector3d force_body =
        previous_rotation_.transpose() * ((imu_velocity - previous_imu_velocity_) / dt - gravity);
    const Eigen::AngleAxisd increment(previous_rotation_.transpose() * rotation);
    const Eigen::Vector3d rate_body = increment.axis() * (increment.angle() / dt);
    navigation::ImuSample imu;
    imu.stamp = t;
    imu.angular_velocity = mount.rotation.transpose() * rate_body + gyro_bias_ +
                           gaussian3(imu_noise_, errors_.gyro_noise);
    imu.specific_force = mount.rotation.transpose() * force_body + accel_bias_ +
                         gaussian3(imu_noise_, errors_.accel_noise);
    send(imu_wire_, Output::kImu, t, parameters_.imu.latency, imu);

    // The INS's attitude output: its error is mostly slow (the INS's own
    // filter), with a heading offset for the run.
    const Eigen::Matrix3d error = navigation::rotationFromRpy(
        roll_error + attitude_noise_.gaussian(errors_.roll_pitch_noise),
        pitch_error + attitude_noise_.gaussian(errors_.roll_pitch_noise),
        heading_bias_ + heading_error + attitude_noise_.gaussian(errors_.heading_noise));
    navigation::AttitudeSample attitude;
    attitude.stamp = t;
    attitude.orientation = Eigen::Quaterniond(error * rotation * mount.rotation).normalized();
    send(aiding_wire_, Output::kAttitude, t, parameters_.imu.latency,
         navigation::AidingSample(attitude));
  }
  has_previous_imu_ = true;
  previous_imu_time_ = t;
  previous_rotation_ = rotation;
  previous_imu_velocity_ = imu_velocity;
}

void SimNavigationSensors::measureDvl(double t, const PlantState& state, bool up) noexcept {
  if (!up) {
    return;
  }
  const Eigen::Vector3d lever_arm = parameters_.dvl_mount.lever_arm;
  navigation::DvlSample dvl;
  dvl.stamp = t;
  const double altitude = seabed_depth_ - pointPosition(state, lever_arm).z();
  dvl.bottom_lock =
      altitude >= parameters_.dvl_altitude_min && altitude <= parameters_.dvl_altitude_max;
  if (dvl.bottom_lock) {
    dvl.velocity = dvl_scale_ * (dvl_rotation_.transpose() * pointBodyVelocity(state, lever_arm)) +
                   gaussian3(dvl_noise_, errors_.dvl_velocity_noise);
    dvl.altitude = altitude + dvl_noise_.gaussian(errors_.dvl_altitude_noise);
  }
  send(aiding_wire_, Output::kDvl, t, parameters_.dvl.latency, navigation::AidingSample(dvl));
}

void SimNavigationSensors::measurePressure(double t, const PlantState& state, bool up) noexcept {
  if (!up) {
    return;
  }
  navigation::DepthSample depth;
  depth.stamp = t;
  depth.depth = pointPosition(state, parameters_.pressure_mount.lever_arm).z() + depth_bias_ +
                pressure_noise_.gaussian(errors_.depth_noise);
  send(aiding_wire_, Output::kPressure, t, parameters_.pressure.latency,
       navigation::AidingSample(depth));
}

void SimNavigationSensors::measureGps(double t, const PlantState& state, bool up) noexcept {
  if (!up) {
    return;
  }
  const Eigen::Vector3d antenna = pointPosition(state, parameters_.gps_mount.lever_arm);
  navigation::PositionFixSample fix;
  fix.stamp = t;
  if (antenna.z() > parameters_.gps_max_antenna_depth) {
    // Submerged: the receiver keeps reporting, without a fix.
    fix.fix = false;
    send(aiding_wire_, Output::kGps, t, parameters_.gps.latency, navigation::AidingSample(fix));
    return;
  }
  fix.position = antenna;
  fix.position.x() += gps_noise_.gaussian(errors_.gps_noise);
  fix.position.y() += gps_noise_.gaussian(errors_.gps_noise);
  fix.stddev = Eigen::Vector3d::Constant(driver_.gps_fix_stddev);
  fix.has_down = false;
  send(aiding_wire_, Output::kGps, t, parameters_.gps.latency, navigation::AidingSample(fix));
}

namespace {

void setStamp(navigation::ImuSample& sample, double stamp) noexcept {
  sample.stamp = stamp;
}

void setStamp(navigation::AidingSample& sample, double stamp) noexcept {
  std::visit([stamp](auto& s) noexcept { s.stamp = stamp; }, sample);
}

}  // namespace

template <class Sample, class Queue>
void SimNavigationSensors::deliver(Wire<Sample>& wire, double now, Queue& queue) noexcept {
  // Arrivals within the simulator's rounding of `now` count as arrived.
  constexpr double kSlack = 1e-9;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < wire.size; ++i) {
    InFlight<Sample>& item = wire.items[i];
    if (item.arrival <= now + kSlack) {
      // A driver stamps with the time it read the sample, minus its latency.
      if (!driver_.at_measurement) {
        setStamp(item.sample, now - driverLatency(item.output));
      }
      (void)queue.push(item.sample);  // a full queue counts the loss itself
    } else {
      wire.items[kept++] = item;
    }
  }
  wire.size = kept;
}

void SimNavigationSensors::poll(double now, ImuQueue& imu, AidingQueue& aiding) noexcept {
  deliver(imu_wire_, now, imu);
  deliver(aiding_wire_, now, aiding);
}

}  // namespace uvms::drivers::sim
