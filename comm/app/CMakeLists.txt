# The csm executable: command line (CLI11), the subcommands, and the glue that turns a scene
# into VEs, a farm and a biaxial test (library csm_app, so tests can link the subcommands).
add_library(csm_app STATIC
  CommandLine.cpp CheckCommand.cpp PrepareCommand.cpp VeCommand.cpp VeDriver.cpp InputChecks.cpp
  Console.cpp VersionText.cpp SceneModels.cpp VePoint.cpp SceneVolumes.cpp MacroCheckpoint.cpp
  FieldOutput.cpp CheckpointOutput.cpp OutputFolder.cpp RestartChecks.cpp SceneMemory.cpp
  RunCommand.cpp FaultInjection.cpp)
target_link_libraries(csm_app PUBLIC csm_comm csm_output csm_config csm_version CLI11::CLI11
                      PkgConfig::PETSC PkgConfig::HDF5 MPI::MPI_CXX)
add_executable(csm Main.cpp)
target_link_libraries(csm PRIVATE csm_app)
