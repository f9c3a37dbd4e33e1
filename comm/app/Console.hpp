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

/// Writes one line `csm <command> (rank r): <message>` to stderr, whichever rank calls it: for
/// an error only this rank has seen.
void report_error_any_rank(const std::string& command, const std::string& message);

/// With more than one rank, aborts the whole MPI job with `status` (the other ranks may be
/// waiting for this one in a collective call); with one rank it returns.
void abort_if_parallel(int status);

}  // namespace csm::app
