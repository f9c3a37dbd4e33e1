# csm_micro: the DEM volume element. Eigen, KLU (SuiteSparse) and Boost.Serialization only: no
# MPI, PETSc or HDF5.
add_library(csm_micro
  ContactForces.cpp
  ContactParameters.cpp
  CondensedTangent.cpp
  RelaxedFluctuations.cpp
  ContactLinearisation.cpp
  ContactTangent.cpp
  GrainLu.cpp
  ImplicitIncrement.cpp
  SubIncrement.cpp
  LeftOutGrains.cpp
  IncrementSolver.cpp
  IncrementForces.cpp
  GrainStiffness.cpp
  DemStepper.cpp
  FireRelaxation.cpp
  GearPredictorCorrector.cpp
  Consolidation.cpp
  MixedControl.cpp
  NeighbourList.cpp
  MemoryBudget.cpp
  PathFiles.cpp
  Preparation.cpp
  CellFlow.cpp
  QuasiStaticDriver.cpp
  RestoredState.cpp
  RuptureIndices.cpp
  Settings.cpp
  TouchingPairs.cpp
  VolumeElement.cpp
  VolumeElementFlat.cpp
  VolumePoint.cpp
  VolumePointFlat.cpp)
target_include_directories(csm_micro PUBLIC ${PROJECT_SOURCE_DIR})
# No fused multiply-adds: the vectorised pair kinematics must round as the scalar code does, on
# every target (prepared packings and pinned test values depend on the last bit). No errno from
# sqrt: a libm call kept only to set errno stops GCC from vectorising a loop with a square root;
# sqrt itself is correctly rounded either way.
target_compile_options(csm_micro PRIVATE -ffp-contract=off -fno-math-errno)
target_link_libraries(csm_micro PUBLIC Eigen3::Eigen csm::klu Boost::serialization)
