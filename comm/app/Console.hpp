#pragma once
/// Console output of csm under MPI: only rank 0 speaks, so `mpirun -np N csm ...` prints once.
#include <string>

namespace csm::app {

/// True on MPI rank 0 (MPI must be initialised).
bool is_root();

/// Writes `text` to stdout on rank 0, as given.
void print_root(const std::string& text);

/// Writes one line `csm <command>: <message>` to stderr on rank 0.
void report_error(const std::string& command, const std::string& message);

}  // namespace csm::app
