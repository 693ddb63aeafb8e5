uvms_executable(uvms_hw SOURCES main.cpp bringup.cpp DEPS uvms::hardware uvms::core uvms_app_common)
