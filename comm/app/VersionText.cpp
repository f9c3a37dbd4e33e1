#include "comm/app/VersionText.hpp"

#include "csm/Version.hpp"

#include <hdf5.h>
#include <mpi.h>
#include <petscversion.h>

#include <sstream>

namespace csm::app {
namespace {

std::string hdf5_version() {
  unsigned major = 0, minor = 0, release = 0;
  if (H5get_libversion(&major, &minor, &release) < 0) return "unknown";
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(release);
}

/// The first line of the MPI library's own description, e.g. "Open MPI v4.1.4, ...".
std::string mpi_version() {
  char text[MPI_MAX_LIBRARY_VERSION_STRING];
  int length = 0;
  if (MPI_Get_library_version(text, &length) != MPI_SUCCESS) return "unknown";
  const std::string all(text, static_cast<std::size_t>(length));
  return all.substr(0, all.find('\n'));
}

}  // namespace

std::string version_text() {
  std::ostringstream out;
  out << "csm " << kVersion << " (git " << kGitHash << ")\n"
      << "PETSc " << PETSC_VERSION_MAJOR << '.' << PETSC_VERSION_MINOR << '.'
      << PETSC_VERSION_SUBMINOR << "\n"
      << "HDF5 " << hdf5_version() << " (built against " << H5_VERS_INFO << ")\n"
      << "MPI " << mpi_version();
  return out.str();
}

}  // namespace csm::app
