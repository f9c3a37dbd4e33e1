#pragma once
/// The text of `csm --version`: csm's version and git hash, and the PETSc, HDF5 and MPI libraries.
#include <string>

namespace csm::app {

/// Needs MPI initialised (it asks the MPI library for its version).
std::string version_text();

}  // namespace csm::app
