#pragma once
/// Copies between PETSc's sequential vectors and Eigen vectors, for SnesNewton's translation units.
#include "macro/PetscCheck.hpp"

#include <Eigen/Core>
#include <petscvec.h>

namespace csm::macro {

inline Eigen::VectorXd to_eigen(Vec v) {
  PetscInt n = 0;
  petsc_check(VecGetLocalSize(v, &n), "VecGetLocalSize");
  const PetscScalar* a = nullptr;
  petsc_check(VecGetArrayRead(v, &a), "VecGetArrayRead");
  Eigen::VectorXd out = Eigen::Map<const Eigen::VectorXd>(a, n);
  petsc_check(VecRestoreArrayRead(v, &a), "VecRestoreArrayRead");
  return out;
}

inline void copy_to(const Eigen::VectorXd& values, Vec v) {
  PetscScalar* a = nullptr;
  petsc_check(VecGetArray(v, &a), "VecGetArray");
  Eigen::Map<Eigen::VectorXd>(a, values.size()) = values;
  petsc_check(VecRestoreArray(v, &a), "VecRestoreArray");
}

}  // namespace csm::macro
