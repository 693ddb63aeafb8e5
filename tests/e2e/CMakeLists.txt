# End-to-end: uvms_mission runs the CP survey on the simulator (label e2e).
# The default scenario with and without the reaction feed-forward, a kill in
# the middle of a run, and the report tool on a real mission log.
uvms_pytest(e2e_cp_survey_mission FILE test_cp_survey_mission.py LABELS e2e)
if(TEST e2e_cp_survey_mission)
  set_property(TEST e2e_cp_survey_mission APPEND PROPERTY ENVIRONMENT
    "UVMS_MISSION=$<TARGET_FILE:uvms_mission_exe>"
    "UVMS_NAV=$<TARGET_FILE:uvms_nav_exe>"
    "UVMS_LCM_PYTHON=${UVMS_LCM_PYTHON_DIR}")
  set_tests_properties(e2e_cp_survey_mission PROPERTIES TIMEOUT 1500)
endif()
