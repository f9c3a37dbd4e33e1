# Unit tests of the DEM volume element (GoogleTest, one executable, discovered by ctest).
add_executable(csm_micro_tests
  test_bonded_contact.cpp
  test_condensed_tangent.cpp
  test_consolidation.cpp
  test_gear_oscillator.cpp
  test_lattice.cpp
  test_mixed_control.cpp
  test_neighbour_list.cpp
  test_path_files.cpp
  test_preparation.cpp
  test_serialization.cpp
  test_volume_point.cpp
  test_hold_test.cpp
  test_implicit_increment.cpp
  test_implicit_active_set.cpp
  test_trial_at_rest.cpp
  test_tangent_reuse.cpp
  test_cell_flow.cpp
  test_predicted_start.cpp
  test_memory_budget.cpp
  test_restored_state.cpp)
target_link_libraries(csm_micro_tests PRIVATE csm_micro GTest::gtest_main)
target_include_directories(csm_micro_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(csm_micro_tests PROPERTIES LABELS micro DISCOVERY_TIMEOUT 60)
