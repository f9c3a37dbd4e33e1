# csm_output: per-gp field files of a run (fields.h5 and ParaView .pvd/.vtu), written by rank 0.
# Needs only Eigen and HDF5: it takes plain snapshots and includes nothing of micro/ or macro/.
add_library(csm_output STATIC
  FieldSnapshot.cpp
  StrainMeasures.cpp
  GpDerivedFields.cpp
  Hdf5Io.cpp
  FieldsWriter.cpp
  VtkXml.cpp
  VtuWriter.cpp)
target_include_directories(csm_output PUBLIC ${PROJECT_SOURCE_DIR})
# The parallel HDF5 headers include mpi.h, hence MPI even for serial use.
target_link_libraries(csm_output PUBLIC Eigen3::Eigen PkgConfig::HDF5 MPI::MPI_C)
