# csm_comm: MPI farm, HDF5 checkpoint/restart, and the csm executable's role dispatch.
find_package(Threads REQUIRED)
add_library(csm_comm
  ArchiveBytes.cpp
  CheckpointLayout.cpp
  CheckpointReader.cpp
  CheckpointWriter.cpp
  DurableFile.cpp
  EvaluationRound.cpp
  FarmCheckpoint.cpp
  FarmLayout.cpp
  FarmTransport.cpp
  FarmWorker.cpp
  GentleWait.cpp
  GpPartition.cpp
  MpiCheck.cpp
  Rebalancing.cpp
  ResponseRecord.cpp
  Watchdog.cpp)
target_include_directories(csm_comm PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(csm_comm PUBLIC csm_config csm_micro csm_macro MPI::MPI_CXX PkgConfig::HDF5
                      csm::metis Boost::serialization yaml-cpp Threads::Threads)
add_subdirectory(app)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/output/CMakeLists.txt)
  add_subdirectory(output)
endif()
