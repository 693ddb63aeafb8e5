uvms_executable(uvms_localize SOURCES main.cpp DEPS uvms::mission uvms::vision uvms::core uvms_app_common)
