uvms_executable(bt_check SOURCES main.cpp DEPS uvms::mission_nodes uvms::bt uvms_app_cli)
