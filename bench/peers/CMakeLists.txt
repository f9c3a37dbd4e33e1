# Side by side with LAMMPS and YADE: run_peers.sh (minutes long, not in ctest) drives this
# program, lmp and yade; figures are recorded in docs/PERFORMANCE.md.
add_executable(csm_peer_dem peer_dem.cpp LammpsDataFile.cpp)
target_link_libraries(csm_peer_dem PRIVATE csm_micro CLI11::CLI11)
target_include_directories(csm_peer_dem PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
