target_sources(uvms_core PRIVATE config_node.cpp config_overrides.cpp)
