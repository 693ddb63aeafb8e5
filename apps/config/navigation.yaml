# Navigation filter of the Girona1000 (libuvms/navigation, docs/navigation.md).
# [SCN] = ../shared/reference/girona1000/scenarios/girona1000_vectorial.scn
# (its sensors "ins", "dvl", "pressure", "gps"). Mounts are in base_link:
# the .scn places sensors on link "Vehicle", the hull origin, which is
# 0.214 m above base_link (girona1000.urdf, joint base_link_to_hull_origin),
# so each .scn z is shifted by -0.214 m. Angles in radians, distances in m,
# every noise figure one-sigma.
filter:
  gravity: 9.81
  # [SCN] ins rate="100.0": the filter ticks with the INS.
  imu_period: 0.01
  # ESTIMATE: four DVL periods (8 Hz, [SCN]) of measurement delay.
  history: 0.5
  # ESTIMATE: ten missed INS samples.
  max_imu_gap: 0.1
  imu:
    # [SCN] ins origin rpy="3.14159 0.0 3.14159" xyz="0.249 0.377 -0.070".
    mount: {xyz: [0.249, 0.377, -0.284], rpy: [3.14159, 0.0, 3.14159]}
    # [SCN] ins noise angular_velocity="0.00001745" linear_acceleration="0.0005".
    gyro_noise: 1.745e-5
    accel_noise: 5.0e-4
    # ESTIMATE: gyro bias instability of a navigation-grade (FOG) INS,
    # ~0.05 deg/h, as a random walk 1e-5 rad/s/sqrt(s) over a dive.
    gyro_bias_walk: 1.0e-5
    # ESTIMATE: an accelerometer bias that wanders by ~0.1 mg (1e-3 m/s^2)
    # over a few hours of dive: 1e-3 / sqrt(1e4 s).
    accel_bias_walk: 1.0e-5
    # ESTIMATE: accelerations the strapdown model misses (vibration,
    # sculling, the lever-arm correction's finite differences): small next
    # to the DVL's 0.01 m/s per 0.125 s.
    velocity_walk: 1.0e-3
  initial_stddev:
    position: 1.0     # ESTIMATE: start at the origin of the dive's frame
    # ESTIMATE: the starting depth is unknown until the first pressure
    # sample; 100 m lets any plausible one through the depth gate.
    depth: 100.0
    velocity: 0.2     # ESTIMATE: a vehicle holding station at start
    attitude: 0.05    # ESTIMATE: replaced by the first AHRS sample at once
    gyro_bias: 1.0e-3 # ESTIMATE: 0.06 deg/s turn-on bias
    accel_bias: 0.01  # ESTIMATE: 1 mg turn-on bias, a tactical-grade accelerometer
  attitude:
    mount: {xyz: [0.249, 0.377, -0.284], rpy: [3.14159, 0.0, 3.14159]}  # the INS
    timeout: 0.2          # ESTIMATE: 20 INS periods
    gate: 16.27           # chi-square 3 dof, p = 0.999 (NIST/SEMATECH e-Handbook 1.3.6.7.4)
    # ESTIMATE, by design: an INS's roll and pitch output is mostly slow
    # error from its own filter (correlated over about a minute). Fused at
    # 100 Hz as white noise at its 0.2 deg accuracy it would be believed
    # about sqrt(100 Hz x 60 s) = 77 times too much, and the filter would
    # put g x that tilt error into its velocity: with 0.0035 rad here the
    # simulated docked vehicle's velocity loop pushed on its magnet at
    # 1 cm/s of phantom velocity until it tipped off (docs/navigation.md).
    # 0.05 rad leaves the tilt to gravity and the DVL, which observe it
    # within seconds; the attitude output only bounds it.
    roll_pitch_stddev: 0.05
    heading_stddev: 0.0175     # ESTIMATE: 1 deg
  heading:
    mount: {xyz: [0.249, 0.377, -0.284], rpy: [3.14159, 0.0, 3.14159]}
    timeout: 1.0          # ESTIMATE
    gate: 10.83           # chi-square 1 dof, p = 0.999
    stddev: 0.0175        # ESTIMATE: 1 deg
  dvl:
    # [SCN] dvl origin rpy="0.0 0.0 3.14159" xyz="-0.655 0.0 0.65".
    mount: {xyz: [-0.655, 0.0, 0.436], rpy: [0.0, 0.0, 3.14159]}
    timeout: 0.5          # ESTIMATE: four periods at 8 Hz ([SCN] dvl rate="8.0")
    gate: 16.27           # chi-square 3 dof, p = 0.999
    # ESTIMATE: [SCN] simulates 0.0015 m/s; 0.01 m/s adds the misalignment
    # and sound-speed scale errors a real installation has.
    velocity_stddev: 0.01
  depth:
    # [SCN] pressure origin xyz="-0.4561 0.35 -0.2073".
    mount: {xyz: [-0.4561, 0.35, -0.4213], rpy: [0.0, 0.0, 0.0]}
    timeout: 1.0          # ESTIMATE: five periods at 5 Hz ([SCN] pressure rate="5.0")
    gate: 10.83           # chi-square 1 dof, p = 0.999
    # ESTIMATE: [SCN] pressure noise="5.0" Pa is 0.5 mm of water; 0.02 m
    # covers waves and the density's uncertainty.
    stddev: 0.02
  position:
    # [SCN] gps origin xyz="-0.455 -0.35 -0.54"; each fix brings its own
    # noise ([SCN] gps noise ned_position="0.25").
    mount: {xyz: [-0.455, -0.35, -0.754], rpy: [0.0, 0.0, 0.0]}
    timeout: 3.0          # ESTIMATE: three periods at 1 Hz ([SCN] gps rate="1.0")
    gate: 16.27           # chi-square 3 dof, p = 0.999 (USBL); GPS fuses 2 dof
  # ESTIMATE: beyond 2 m one-sigma the docking approach cannot find the float.
  max_position_stddev: 2.0

# The navigation device (drivers/nav/filtered_navigation.hpp): the mission
# starts only once the filter is valid and these sources have delivered an
# accepted sample: the attitude (the filter's initialization), the depth (the
# vehicle holds the depth it starts at) and the DVL (velocity aiding).
device:
  require: [attitude, depth, dvl]
  # [s] ESTIMATE: ten INS periods ([SCN] ins rate="100.0") without an IMU
  # sample put the navigation in fault; also the ins link's timeout.
  imu_timeout: 0.1

# How each sensor reaches the host (drivers/nav, nav_sensor_config.hpp).
# The sensors listed are those whose links the navigation device watches
# (its sensors(): imu or ahrs the ins, dvl, depth the pressure, gps), each
# link in fault after its source's timeout above without a message
# (device.imu_timeout, filter.dvl/depth/position.timeout).
# Device paths, rates and latencies: ESTIMATE until read off the vehicle's
# wiring; samples are stamped with the receive time minus `latency`.
sensors:
  imu:
    # The INS's inertial output ([SCN] ins rate="100.0") as VectorNav $VNYMR
    # (docs/navigation.md). ESTIMATE: its own port. A $VNYMR line is 122
    # bytes, 1220 bits on an 8N1 line: 10.6 ms at 115200 baud, more than the
    # 10 ms period, so 460800 (a rate of VectorNav's Serial Baud Rate
    # register, VN-200 User Manual UM004 section 5.6).
    transport: {type: serial, device: /dev/ttyIMU, baud: 460800}
    format: vnymr
    # ESTIMATE: 2.6 ms to send a line at 460800 baud plus half a 10 ms tick
    # waiting for the poll that reads it.
    latency: 0.008
    # Attitude comes from the ahrs sentences: the unit's own yaw is magnetic,
    # useless beside the steel structure and the docking magnet.
    attitude: false
  dvl:
    transport: {type: serial, device: /dev/ttyDVL, baud: 115200}
    format: pd0        # EX set to instrument coordinates (docs/navigation.md)
    latency: 0.05      # ESTIMATE: an ensemble's ping-to-output time at 8 Hz
    beam_angle: 25.0   # [deg] [SCN] dvl specs beam_angle="25.0"
  ahrs:
    transport: {type: serial, device: /dev/ttyINS, baud: 115200}
    format: nmea       # $PASHR attitude, $--HDT heading
    latency: 0.005     # ESTIMATE: half an INS period
  gps:
    transport: {type: serial, device: /dev/ttyGPS, baud: 9600}
    format: nmea       # $--GGA
    latency: 0.1       # ESTIMATE: receiver solution and output at 1 Hz
    origin: {latitude: 41.98, longitude: 2.82}  # ESTIMATE: set to the dive's start
    fix_stddev: 0.25   # [m] per unit HDOP, [SCN] gps noise ned_position="0.25"
  depth:
    transport: {type: serial, device: /dev/ttyDEPTH, baud: 9600}
    format: nmea       # $--XDR pressure or $--DPT depth
    latency: 0.02      # ESTIMATE
    water_density: 1025.0          # [kg/m^3] ESTIMATE: sea water
    atmospheric_pressure: 101325.0 # [Pa] standard atmosphere
