# The MPI farm's timed program (run it under mpirun at 1 and 2 ranks; see docs/PERFORMANCE.md).
add_executable(comm_farm_bench FarmBenchmark.cpp)
target_link_libraries(comm_farm_bench PRIVATE csm_comm CLI11::CLI11)
