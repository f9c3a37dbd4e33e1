# Unit tests of the scene loader (csm_config): acceptance, defaults, rejection, overrides, round trip.
add_executable(csm_config_tests SceneAcceptanceTest.cpp SceneDefaultsTest.cpp
                                SceneRejectionTest.cpp SceneOverrideTest.cpp
                                SceneRoundTripTest.cpp SceneReferenceDocTest.cpp)
target_link_libraries(csm_config_tests PRIVATE csm_config GTest::gtest_main)
target_compile_definitions(csm_config_tests PRIVATE CSM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(csm_config_tests DISCOVERY_TIMEOUT 60)
