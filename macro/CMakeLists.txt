# csm_macro: plane-strain Q8 FEM, PETSc SNES, load stepping. Never includes micro/, comm/, config/.
add_library(csm_macro
  AnalyticalPoints.cpp
  BiaxialSettings.cpp
  BiaxialStep.cpp
  BiaxialTest.cpp
  ExplicitDynamics.cpp
  LocalDamping.cpp
  LumpedMass.cpp
  ControlMeasure.cpp
  CurveCsvWriter.cpp
  EquilibriumProblem.cpp
  FailingPointWrapper.cpp
  FollowerPressure.cpp
  LinearElasticPoints.cpp
  NeoHookeanPoints.cpp
  OutOfBalance.cpp
  ProgressLine.cpp
  TimeLeft.cpp
  Q8Element.cpp
  SnesNewton.cpp
  SnesNewtonControl.cpp
  SnesNewtonEarlyStop.cpp
  SpecimenMeasures.cpp
  StructuredMesh.cpp
  TangentInertia.cpp
)
target_include_directories(csm_macro PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(csm_macro PUBLIC Eigen3::Eigen PkgConfig::PETSC MPI::MPI_C)
