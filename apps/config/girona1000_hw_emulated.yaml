# The Girona1000's devices as uvms_emulator serves them on this machine
# (docs/emulator.md): the same devices and addresses as girona1000_hw.yaml,
# with each CAN bus an slcan pseudo-terminal that the emulator links at the
# path given here, the Bravo on UDP at 127.0.0.1, and the CP meter and the
# navigation sensors on pseudo-terminals linked here too. uvms_emulator reads
# this file to know what to emulate; uvms_hw and the drivers open it as
# they open the vehicle's. Numbers marked ESTIMATE are as in
# girona1000_hw.yaml, except the watchdog and SDO timeouts, widened here
# (ESTIMATE): the emulator and the drivers run as ordinary processes on a
# shared build machine (two cores, load average 7-8 during the campaign),
# where a process stalled for over 100 ms made uvms_hw fault the Bravo, its
# F/T sensor and the drives at the vehicle's 0.1 s. The vehicle's own
# timeouts stay in girona1000_hw.yaml.

# The forward camera: the emulator streams what the simulated camera sees as
# raw RTP video on UDP to 127.0.0.1:5600 (docs/camera.md, "The emulated
# stream"); the vehicle reads it with the OpenCV driver instead of its GigE
# camera (camera.yaml's `source`, which this section replaces). latency:
# from the exposure to the frame's arrival, measured (docs/camera.md): the
# render, 85 ms of CPU (bench_camera_stream), and the transport, 5 ms on
# average (camera_streamer_test); on a loaded machine the render also waits
# for a core, and the stamps come out late by that wait. frame_timeout:
# ESTIMATE, twice the vehicle's 1 s (camera.yaml), for the same loaded
# machine that widened the timeouts above: a render that waits for a core
# must not fault the camera.
camera: {type: rtp_raw, address: 127.0.0.1, port: 5600, rate: 10.0, latency: 0.09,
         frame_timeout: 2.0}

can_buses:
  vehicle: {type: slcan, device: /tmp/uvms_emulator/vehicle_can, baud: 115200, bitrate: 1000000}
  arm: {type: slcan, device: /tmp/uvms_emulator/arm_can, baud: 115200, bitrate: 1000000}

bravo:
  # The emulated arm listens on 127.0.0.1:6789 and answers whoever writes.
  transport: {type: udp, address: 127.0.0.1, port: 6789, local_port: 0, local_address: 127.0.0.1}
  feedback: heartbeat
  heartbeat_rate: 100  # [Hz] POSITION/VELOCITY/MODE stream, matches the control rate
  watchdog_timeout: 0.5  # [s] widened (header)
  start_timeout: 3.0
  # The arm has no command timeout: a child process of the app that drives
  # it sends zero and Disable if the app dies without stopping it (SIGKILL,
  # a crash). docs/reliability.md, "Watchdogs and process death".
  death_supervisor: true
  # Device IDs of the Bravo 7: 0x07 base rotation ... 0x02 wrist rotation
  # (0x01 is the jaw, replaced here by the CP probe). Offsets and directions:
  # ESTIMATE (zero and +1 until calibrated against the URDF zero pose).
  joints:
    - {name: bravo_joint1, device_id: 0x07}
    - {name: bravo_joint2, device_id: 0x06}
    - {name: bravo_joint3, device_id: 0x05}
    - {name: bravo_joint4, device_id: 0x04}
    - {name: bravo_joint5, device_id: 0x03}
    - {name: bravo_joint6, device_id: 0x02}
  ft_sensor: {device_id: 0x0D, watchdog_timeout: 0.5}

thrusters:
  bus: vehicle
  node_id: 100  # ours
  priority: 8
  status_timeout: 0.5  # [s] widened (header)
  start_timeout: 3.0
  node_status_period: 0.5
  # The ESCs' own command timeout: ArduPilot AP_Periph's ESC_CMD_TIMO
  # default (docs/reliability.md, "Watchdogs and process death"). A firmware
  # setting the driver does not write: check it on the vehicle's ESCs.
  esc_command_timeout: 0.2  # [s]
  # Allocation order of controller_vectorial.yaml (thrusters 1-6). ESC
  # indices and directions: ESTIMATE, to be confirmed on the vehicle.
  escs:
    - {esc_index: 0}
    - {esc_index: 1}
    - {esc_index: 2}
    - {esc_index: 3}
    - {esc_index: 4}
    - {esc_index: 5}

# The ECA 5E Micro as CiA 402 drives (docs/eca_canopen.md). Encoder
# resolution ESTIMATE: 2^17 counts per motor turn through a 100:1 gear,
# 131072 * 100 / (2 pi) = 2086077 counts/rad; velocity in counts/s.
eca_arm:
  bus: arm
  mode: velocity
  heartbeat_period: 0.1
  heartbeat_timeout: 1.0  # [s] widened (header)
  feedback_period: 0.01
  feedback_timeout: 0.5  # [s] widened (header)
  sdo_timeout: 0.5  # [s] widened (header)
  start_timeout: 5.0
  # The drives' watchdog of this process (docs/reliability.md, "Watchdogs
  # and process death"): our heartbeat as node 127 every 50 ms, consumed by
  # every drive (0x1016) for 0.5 s, then 0x6007's reaction.
  master_node_id: 127  # assumed free: no drive on this bus has it (they are 1-5)
  master_heartbeat_period: 0.05  # [s] ESTIMATE: 20 frames/s, negligible at 1 Mbit/s
  consumer_heartbeat_time: 0.5  # [s] widened (header); the vehicle: 0.2
  abort_connection: quick_stop  # stop on the ramp, not coast (disable_voltage)
  acceleration: 0.5  # [rad/s^2]
  joints:
    - {name: eca_joint1, node_id: 1, counts_per_unit: 2086077}
    - {name: eca_joint2, node_id: 2, counts_per_unit: 2086077}
    - {name: eca_joint3, node_id: 3, counts_per_unit: 2086077}
    - {name: eca_joint4, node_id: 4, counts_per_unit: 2086077}

eca_piston:
  bus: arm
  mode: position
  heartbeat_period: 0.1
  heartbeat_timeout: 1.0  # [s] widened (header)
  feedback_period: 0.01
  feedback_timeout: 0.5  # [s] widened (header)
  sdo_timeout: 0.5  # [s] widened (header)
  start_timeout: 5.0
  # The drives' watchdog of this process (docs/reliability.md, "Watchdogs
  # and process death"): our heartbeat as node 127 every 50 ms, consumed by
  # every drive (0x1016) for 0.5 s, then 0x6007's reaction.
  master_node_id: 127  # assumed free: no drive on this bus has it (they are 1-5)
  master_heartbeat_period: 0.05  # [s] ESTIMATE: 20 frames/s, negligible at 1 Mbit/s
  consumer_heartbeat_time: 0.5  # [s] widened (header); the vehicle: 0.2
  abort_connection: quick_stop  # stop on the ramp, not coast (disable_voltage)
  acceleration: 0.05     # [m/s^2]
  profile_velocity: 0.02  # [m/s], the URDF's eca_piston velocity limit
  # ESTIMATE: a 2 mm lead screw with 4096 counts per turn = 2048000 counts/m.
  joints:
    - {name: eca_piston, node_id: 5, counts_per_unit: 2048000}

cp_meter:
  # As girona1000_hw.yaml's, on the emulator's pseudo-terminal.
  transport: {type: serial, device: /tmp/uvms_emulator/cp_meter, baud: 9600}
  reference_electrode: Ag/AgCl/seawater
  line: {address: --XDR, fields: [U, "{potential}", V, CP], unit: V}
  watchdog_timeout: 2.0  # [s] ESTIMATE: twenty readings at the simulator's 10 Hz
  start_timeout: 5.0     # [s]

# Where this set-up's navigation sensors are (drivers/hardware/
# navigation_wiring.hpp): every sensor navigation.yaml configures, at its
# baud there, on the emulator's pseudo-terminals. Format, latency and the
# rest stay navigation.yaml's.
navigation_sensors:
  imu: {type: serial, device: /tmp/uvms_emulator/imu, baud: 460800}
  dvl: {type: serial, device: /tmp/uvms_emulator/dvl, baud: 115200}
  ahrs: {type: serial, device: /tmp/uvms_emulator/ahrs, baud: 115200}
  gps: {type: serial, device: /tmp/uvms_emulator/gps, baud: 9600}
  depth: {type: serial, device: /tmp/uvms_emulator/depth, baud: 9600}
