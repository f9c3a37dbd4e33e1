# Stability at the extremes (issue 8): micro-level GoogleTest cases on ≤ 50-grain VEs, and whole
# csm runs of tiny scenes with their exit statuses, messages and outputs checked.
add_executable(csm_extremes_tests test_material_extremes.cpp test_numerical_extremes.cpp
  test_size_extremes.cpp)
target_link_libraries(csm_extremes_tests PRIVATE csm_micro GTest::gtest_main)
target_include_directories(csm_extremes_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(csm_extremes_tests PROPERTIES LABELS extremes DISCOVERY_TIMEOUT 60)
