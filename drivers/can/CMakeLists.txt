# drivers/can: the CanTransport interface with its SocketCAN and slcan
# implementations, the bus fan-out and candump logs (transports); DroneCAN
# thrusters and CiA 402 drives (drivers).
target_sources(uvms_transports PRIVATE
  can_frame.cpp
  can_bus.cpp
  slcan_codec.cpp
  slcan_transport.cpp
  socketcan_transport.cpp
  candump_log.cpp
  hex_text.cpp
  can_transport_config.cpp)
target_sources(uvms_drivers PRIVATE
  dronecan_bits.cpp
  dronecan_transfer.cpp
  dronecan_messages.cpp
  dronecan_thrusters.cpp
  canopen_sdo.cpp
  cia402.cpp
  cia402_config.cpp
  cia402_joints.cpp)
