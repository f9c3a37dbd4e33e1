# csm_micro: the DEM volume element. Eigen and Boost.Serialization only: no MPI, PETSc or HDF5.
add_library(csm_micro INTERFACE)
target_include_directories(csm_micro INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(csm_micro INTERFACE Eigen3::Eigen Boost::serialization)
