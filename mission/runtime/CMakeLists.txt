target_sources(uvms_mission PRIVATE camera_structure_localizer.cpp localizer_config.cpp runtime_config.cpp
                                    vehicle_runtime.cpp)
