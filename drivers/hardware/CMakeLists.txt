# uvms::hardware — every real device of the vehicle (Bravo over BPL, DroneCAN
# thrusters and CiA 402 drives over CAN, the CP meter) opened from the
# hardware YAML, and the navigation sensors' wires it names.
uvms_library(uvms_hardware ALIAS hardware SOURCES vehicle_hardware.cpp navigation_wiring.cpp
  DEPS uvms::drivers uvms::cp uvms::nav)
