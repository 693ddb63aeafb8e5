# drivers/common: configuration readers shared by the transports and drivers.
target_sources(uvms_transports PRIVATE config_int.cpp)
target_sources(uvms_drivers PRIVATE device_joint_config.cpp)
