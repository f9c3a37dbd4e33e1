# Unit tests of macro/: one GoogleTest program whose main initialises PETSc (serial).
add_executable(csm_macro_tests
  petsc_test_main.cpp
  test_q8_element.cpp
  test_follower_pressure.cpp
  test_materials.cpp
  test_assembly.cpp
  test_biaxial_closed_form.cpp
  test_newton.cpp
  test_load_stepping.cpp
  test_rupture_passes.cpp
  test_path_following.cpp
  test_outputs.cpp
  test_documented_columns.cpp
  test_time_left.cpp
  test_acceptance.cpp
  test_stagnation.cpp
  test_explicit_dynamics.cpp
  test_settled_rows.cpp
)
target_link_libraries(csm_macro_tests PRIVATE csm_macro GTest::gtest)
target_compile_definitions(csm_macro_tests PRIVATE CSM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(csm_macro_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS macro)
