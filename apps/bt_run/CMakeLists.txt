uvms_executable(bt_run SOURCES main.cpp DEPS uvms::bt uvms_app_cli)
