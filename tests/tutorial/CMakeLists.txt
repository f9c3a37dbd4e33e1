# docs/tutorial.md run as written: every command, in order, must print what the tutorial says
# (run_tutorial.py says how output is matched). On the band scene, about 3 minutes on 2 cores.
add_test(NAME tutorial.commands
         COMMAND ${CSM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_tutorial.py
                 ${PROJECT_SOURCE_DIR}/docs/tutorial.md ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(tutorial.commands PROPERTIES TIMEOUT 900 PROCESSORS 2)

csm_scale_time_limits()
