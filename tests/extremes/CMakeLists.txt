# Stability at the extremes (issue 8; docs/EXTREMES.md): micro-level GoogleTest cases on ≤ 50-grain
# VEs (about 7 s together), and whole csm runs of the smoke scene made tiny with --set, one ctest
# test per case, each asserting its exit status, message, checkpoint and finite outputs (about
# 50 s together on 2 cores).
add_executable(csm_extremes_tests test_material_extremes.cpp test_numerical_extremes.cpp
  test_size_extremes.cpp)
target_link_libraries(csm_extremes_tests PRIVATE csm_micro GTest::gtest_main)
target_include_directories(csm_extremes_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(csm_extremes_tests PROPERTIES LABELS extremes DISCOVERY_TIMEOUT 60)

set(python /usr/bin/python3)
add_test(NAME extremes.check_finite_sees_nan
         COMMAND ${python} ${CMAKE_CURRENT_SOURCE_DIR}/test_check_finite.py)
set_tests_properties(extremes.check_finite_sees_nan PROPERTIES LABELS extremes)

foreach(case pressure_0.5MPa pressure_50MPa kappa_1e2 kappa_1e5 time_step_beyond_limit
             time_step_beyond_limit_cached increment_1e-6 increment_1e-2 ten_grains zero_cohesion
             frictionless_unjammed_refused frictionless softening_15_percent)
  add_test(NAME extremes.run.${case}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/extreme_runs.sh ${CSM_MPIEXEC} -- $<TARGET_FILE:csm>
                   ${PROJECT_SOURCE_DIR}/config/scenes/smoke.yaml ${CMAKE_CURRENT_BINARY_DIR}/runs
                   ${case})
  set_tests_properties(extremes.run.${case} PROPERTIES LABELS extremes TIMEOUT 120 PROCESSORS 2)
endforeach()

csm_scale_time_limits()
