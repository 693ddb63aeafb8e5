# drivers/common: configuration readers shared by the transports and drivers.
target_sources(uvms_transports PRIVATE config_int.cpp)
