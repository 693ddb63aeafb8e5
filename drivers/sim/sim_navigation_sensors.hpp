#pragma once

// The navigation sensors of the simulated vehicle: each measures the plant
// at its own rate with its own error model (navigation_sensor_parameters.hpp)
// and its sample reaches the host after the sensor's true latency, exactly
// as the vehicle's drivers would deliver it. The controller sees nothing
// else of the plant's motion: its pose is the navigation filter's estimate
// over these samples (FilteredNavigation), never the truth.
//
//   INS   100 Hz: ImuSample (angular rate, specific force over the last IMU
//         period, at the IMU) and AttitudeSample (sensor frame to NED);
//   DVL     8 Hz: bottom-track velocity of the head in its frame, bottom lock
//         only within its altitude range over a flat seabed;
//   pressure 5 Hz: depth of the sensor;
//   GPS     1 Hz: the antenna's position while it is out of the water, a
//         sample without a fix while it is under (a receiver keeps sending
//         its sentences without a fix).
//
// A dropout cuts a sensor's wire: what it measures meanwhile is lost, so
// the GPS sends nothing at all.

#include <array>
#include <cstddef>
#include <cstdint>

#include "drivers/nav/navigation_sensors.hpp"
#include "drivers/sim/gauss_markov.hpp"
#include "drivers/sim/navigation_sensor_parameters.hpp"
#include "drivers/sim/noise_stream.hpp"
#include "drivers/sim/sampler.hpp"
#include "libuvms/config/config_node.hpp"

namespace uvms::drivers::sim {

struct PlantState;

/// The sensors whose wires a dropout can cut.
enum class NavigationSensor : int { kIns = 0, kDvl, kPressure, kGps, kCount };
inline constexpr int kNavigationSensorCount = static_cast<int>(NavigationSensor::kCount);

/// What the vehicle's drivers are configured with and put into the samples
/// they deliver, which the simulator's sensors cannot know by themselves.
struct DriverSettings {
  /// [s] per sensor: samples are stamped with the time they are read minus
  /// it, as the drivers of drivers/nav stamp theirs (the INS's entry is its
  /// IMU output's).
  std::array<double, kNavigationSensorCount> latency{};
  /// [s] of the INS's attitude output, which the vehicle reads on its own
  /// port (navigation.yaml's `ahrs`).
  double attitude_latency = 0.0;
  /// [m] the one-sigma a GPS fix is reported with (the GPS driver's
  /// fix_stddev at HDOP 1).
  double gps_fix_stddev = 0.25;
  /// True: every sample reaches poll() at its measurement, stamped with its
  /// measurement time, and the latencies (the plant's and the ones above)
  /// are not applied: for the emulator, which puts the samples on their
  /// wires and adds the latency there (drivers/sim/emulators).
  bool at_measurement = false;
};

/// NavigationSensors of the simulator.
class SimNavigationSensors final : public NavigationSensors {
 public:
  /// Samples in flight per sensor (arrival after its latency); more are lost.
  static constexpr std::size_t kInFlight = 8;

  /// Biases, scale factors and misalignments are drawn from `seed` here.
  SimNavigationSensors(const NavigationSensorParameters& parameters,
                       const NavigationSensorErrors& errors, double seabed_depth,
                       std::uint64_t seed);

  /// The vehicle drivers' settings (default: latency 0, stamps at arrival).
  void setDriverSettings(const DriverSettings& settings) noexcept { driver_ = settings; }

  /// The simulator calls this after every physics step with the plant at
  /// time `t`; `links_up[i]` false drops what sensor i measures.
  void measure(double t, const PlantState& state,
               const std::array<bool, kNavigationSensorCount>& links_up) noexcept;

  void start(double) override {}
  void poll(double now, ImuQueue& imu, AidingQueue& aiding) noexcept override;
  void stop() noexcept override {}

  /// Samples lost because more than kInFlight were in flight, since construction.
  std::uint64_t overflows() const noexcept { return overflows_; }

 private:
  /// What a sample came out of: it decides the latency the driver stamps
  /// it with (the INS's attitude output has its own).
  enum class Output : int { kImu, kAttitude, kDvl, kPressure, kGps };
  template <class Sample>
  struct InFlight {
    double arrival = 0.0;
    Output output = Output::kImu;
    Sample sample;
  };
  template <class Sample>
  struct Wire {
    std::array<InFlight<Sample>, kInFlight * kNavigationSensorCount> items{};
    std::size_t size = 0;
  };
  /// Puts a sample measured at `t` in flight for `latency` [s] (none at_measurement).
  template <class Sample>
  void send(Wire<Sample>& wire, Output output, double t, double latency,
            const Sample& sample) noexcept;
  /// Moves what has arrived by `now` into `queue`, stamped as a driver would.
  template <class Sample, class Queue>
  void deliver(Wire<Sample>& wire, double now, Queue& queue) noexcept;
  double driverLatency(Output output) const noexcept;

  void measureIns(double t, const PlantState& state, bool up) noexcept;
  void measureDvl(double t, const PlantState& state, bool up) noexcept;
  void measurePressure(double t, const PlantState& state, bool up) noexcept;
  void measureGps(double t, const PlantState& state, bool up) noexcept;

  const NavigationSensorParameters parameters_;
  const NavigationSensorErrors errors_;
  const double seabed_depth_;
  DriverSettings driver_;

  NoiseStream imu_noise_, attitude_noise_, dvl_noise_, pressure_noise_, gps_noise_;
  // Constants of this run, drawn from the seed.
  Eigen::Vector3d gyro_bias_, accel_bias_;
  double heading_bias_ = 0.0, dvl_scale_ = 1.0, depth_bias_ = 0.0;
  Eigen::Matrix3d dvl_rotation_;  // the true DVL mount (with its misalignment)
  GaussMarkov roll_drift_, pitch_drift_, heading_drift_;

  Sampler imu_sampler_, dvl_sampler_, pressure_sampler_, gps_sampler_;
  // The INS integrates over its period: the previous sample's attitude and
  // IMU velocity (NED).
  bool has_previous_imu_ = false;
  double previous_imu_time_ = 0.0;
  Eigen::Matrix3d previous_rotation_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d previous_imu_velocity_ = Eigen::Vector3d::Zero();

  Wire<navigation::ImuSample> imu_wire_;
  Wire<navigation::AidingSample> aiding_wire_;
  std::uint64_t overflows_ = 0;
};

/// The vehicle drivers' settings from the `sensors` map of a navigation.yaml
/// root (its `imu` and `ahrs` are the INS's two outputs; a sensor it does not
/// list stamps at arrival).
DriverSettings driverSettings(const ConfigNode& navigation);

}  // namespace uvms::drivers::sim
