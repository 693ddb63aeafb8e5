# End-to-end: uvms_mission runs the CP survey on the simulator (label e2e)
# and on its drivers against the emulated vehicle (label hil).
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

# Hardware in the loop (label hil): uvms_mission --hardware on its drivers
# against uvms_emulator through tools/run_hil.sh, in real time: the whole
# default mission, the Bravo silenced while probing, a CAN bus dropped while
# probing (docs/deployment.md). Run alone: the runs are paced to the wall
# clock, and a loaded machine shows up as control-period overruns.
uvms_pytest(hil_mission FILE test_hil_mission.py LABELS hil)
if(TEST hil_mission)
  set_property(TEST hil_mission APPEND PROPERTY ENVIRONMENT
    "UVMS_LCM_PYTHON=${UVMS_LCM_PYTHON_DIR}")
  set_tests_properties(hil_mission PROPERTIES TIMEOUT 2400 RUN_SERIAL TRUE)
endif()

# Process death on the bench (issue 21's acceptance): uvms_hw jog/spin against
# uvms_emulator, stopped mid-motion by SIGTERM or SIGHUP (zero and disabled
# within 100 ms, judged from the emulator's own event record) or SIGKILL (the
# devices' own watchdogs). Real time: run alone (RUN_SERIAL).
uvms_pytest(hil_bench_signals FILE test_bench_signals.py LABELS hil)
if(TEST hil_bench_signals)
  set_tests_properties(hil_bench_signals PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
endif()

# The fault matrix (issue 21; label faults): every simulated device lost
# 30 % into every phase, one test per cell, two missions at a time
# (docs/reliability.md, "The fault matrix"). tools/fault_matrix.py runs the
# same cells and writes the table. In CI's run; `ctest --preset ci -L faults`
# runs it alone.
uvms_pytest(e2e_fault_matrix FILE test_fault_matrix.py LABELS faults)
if(TEST e2e_fault_matrix)
  set_property(TEST e2e_fault_matrix APPEND PROPERTY ENVIRONMENT
    "UVMS_MISSION=$<TARGET_FILE:uvms_mission_exe>"
    "UVMS_LCM_PYTHON=${UVMS_LCM_PYTHON_DIR}")
  set_tests_properties(e2e_fault_matrix PROPERTIES TIMEOUT 2400 PROCESSORS 2)
endif()
