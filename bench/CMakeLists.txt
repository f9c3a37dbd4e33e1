# Google Benchmark programs; figures are recorded in docs/PERFORMANCE.md.
add_executable(csm_micro_bench micro_bench.cpp)
target_link_libraries(csm_micro_bench PRIVATE csm_micro benchmark::benchmark)
target_include_directories(csm_micro_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_executable(csm_micro_biaxial ve_biaxial.cpp)
target_link_libraries(csm_micro_biaxial PRIVATE csm_micro)
target_include_directories(csm_micro_biaxial PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Benchmarks of other layers live in their own subfolders.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/comm/CMakeLists.txt)
  add_subdirectory(comm)
endif()
add_subdirectory(peers)
