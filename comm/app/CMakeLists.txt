# The csm executable: command line (CLI11) and dispatch to the subcommands.
add_executable(csm Main.cpp CommandLine.cpp CheckCommand.cpp NotBuilt.cpp InputChecks.cpp
                   Console.cpp VersionText.cpp)
target_link_libraries(csm PRIVATE csm_comm csm_config csm_version CLI11::CLI11 PkgConfig::PETSC
                      PkgConfig::HDF5 MPI::MPI_CXX)
