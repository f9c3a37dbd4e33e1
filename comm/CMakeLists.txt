# csm_comm: MPI farm, HDF5 checkpoint/restart, and the csm executable's role dispatch.
add_library(csm_comm INTERFACE)
target_include_directories(csm_comm INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(csm_comm INTERFACE csm_config csm_micro csm_macro MPI::MPI_CXX PkgConfig::HDF5
                      csm::metis Boost::serialization yaml-cpp)
add_subdirectory(app)
