uvms_gtest(mission_trees_test BARE SOURCES mission_trees_test.cpp DEPS uvms::mission_nodes)
target_include_directories(mission_trees_test PRIVATE ${PROJECT_SOURCE_DIR})

# bt_check, as CI runs it, on every mission tree file.
file(GLOB mission_tree_files ${PROJECT_SOURCE_DIR}/mission/trees/*.yaml)
add_test(NAME bt_check_mission_trees COMMAND bt_check ${mission_tree_files})
set_tests_properties(bt_check_mission_trees PROPERTIES LABELS unit)
