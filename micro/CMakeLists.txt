# csm_micro: the DEM volume element. Eigen and Boost.Serialization only: no MPI, PETSc or HDF5.
add_library(csm_micro
  ContactForces.cpp
  ContactParameters.cpp
  ContactTangent.cpp
  DemStepper.cpp
  FireRelaxation.cpp
  GearPredictorCorrector.cpp
  Consolidation.cpp
  MixedControl.cpp
  NeighbourList.cpp
  PathFiles.cpp
  Preparation.cpp
  QuasiStaticDriver.cpp
  Settings.cpp
  VolumeElement.cpp
  VolumeElementFlat.cpp
  VolumePoint.cpp
  VolumePointFlat.cpp)
target_include_directories(csm_micro PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(csm_micro PUBLIC Eigen3::Eigen Boost::serialization)
