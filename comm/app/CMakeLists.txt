# The csm executable: command line (CLI11) and dispatch to the subcommands.
add_executable(csm Main.cpp)
target_link_libraries(csm PRIVATE csm_comm csm_version CLI11::CLI11)
