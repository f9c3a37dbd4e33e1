# Tests of the field writers (C++) and of the post-processing tools (Python, unittest).
# comm/ adds comm/output once its CMakeLists lists it; until then the tests bring it in.
if(NOT TARGET csm_output)
  add_subdirectory(${PROJECT_SOURCE_DIR}/comm/output ${PROJECT_BINARY_DIR}/comm/output)
endif()

add_library(csm_synthetic_band STATIC SyntheticRun.cpp)
target_link_libraries(csm_synthetic_band PUBLIC csm_output)

add_executable(csm_output_tests StrainMeasuresTest.cpp FieldsWriterTest.cpp VtuWriterTest.cpp)
target_link_libraries(csm_output_tests PRIVATE csm_synthetic_band GTest::gtest_main)
gtest_discover_tests(csm_output_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60)

add_executable(csm_synthetic_run SyntheticRunMain.cpp)
target_link_libraries(csm_synthetic_run PRIVATE csm_synthetic_band CLI11::CLI11)

# The synthetic run that the Python tests read: fine mesh for the band angle, paper mesh for VTU.
set(CSM_SYNTHETIC_DIR ${CMAKE_CURRENT_BINARY_DIR}/synthetic)
add_test(NAME tools.synthetic_run.setup
         COMMAND ${CMAKE_COMMAND} -E rm -rf ${CSM_SYNTHETIC_DIR})
add_test(NAME tools.synthetic_run.fine
         COMMAND csm_synthetic_run --out ${CSM_SYNTHETIC_DIR}/fine --nx 20 --ny 40 --angle 51
                 --half-width 0.003)
add_test(NAME tools.synthetic_run.paper_mesh
         COMMAND csm_synthetic_run --out ${CSM_SYNTHETIC_DIR}/paper --nx 5 --ny 10 --angle 51)
set_tests_properties(tools.synthetic_run.setup PROPERTIES FIXTURES_SETUP synthetic_clean)
set_tests_properties(tools.synthetic_run.fine tools.synthetic_run.paper_mesh PROPERTIES
                     FIXTURES_SETUP synthetic_run FIXTURES_REQUIRED synthetic_clean)

file(GLOB CSM_TOOL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test_file ${CSM_TOOL_TESTS})
  get_filename_component(test_module ${test_file} NAME_WE)
  add_test(NAME tools.${test_module}
           COMMAND ${CSM_PYTHON} -m unittest -v ${test_module}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(tools.${test_module} PROPERTIES
                       ENVIRONMENT "CSM_SYNTHETIC_DIR=${CSM_SYNTHETIC_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1"
                       FIXTURES_REQUIRED synthetic_run TIMEOUT 120)
endforeach()
# The halving check on two real runs of the band scene (1 rank, about 10 s each) made by the
# test through jobs/increment-convergence.sh: it needs the csm of this build.
set_property(TEST tools.test_increment_convergence APPEND PROPERTY ENVIRONMENT
             "CSM_BUILD_DIR=${PROJECT_BINARY_DIR}")
set_tests_properties(tools.test_increment_convergence PROPERTIES TIMEOUT 600)
# Tests that make many reports (the job scripts': tradeoffs' 16 variants and the demos; the
# report's own) take 2-5 min on two cores shared with other jobs.
set_tests_properties(tools.test_jobs tools.test_report PROPERTIES TIMEOUT 600)
# Without chromium (tools/setup.sh test installs it) the browser test says so and is skipped.
set_tests_properties(tools.test_report_browser PROPERTIES
                     SKIP_REGULAR_EXPRESSION "chromium is not installed")

csm_scale_time_limits()
