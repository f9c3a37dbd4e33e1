#pragma once
/// Checked PETSc calls for code that does not return PetscErrorCode (constructors, C++ API).
#include <petscsys.h>

#include <stdexcept>
#include <string>

namespace csm::macro {

/// Throws std::runtime_error naming the call when a PETSc function returned an error.
inline void petsc_check(PetscErrorCode ierr, const char* call) {
  if (ierr != 0) {
    throw std::runtime_error(std::string("PETSc call failed: ") + call + " (error " +
                             std::to_string(static_cast<int>(ierr)) + ")");
  }
}

}  // namespace csm::macro
