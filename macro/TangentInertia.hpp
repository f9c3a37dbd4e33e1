#pragma once
/// The stability indicator of a macro tangent: the inertia of its symmetric part.
#include <petscmat.h>

#include <vector>

namespace csm::macro {

/// The number of negative eigenvalues of (J + Jᵀ)/2 restricted to the dofs 0..n−1 that are not in
/// `fixed` (J may hold more rows, a path-following border, which are left out), from the pivots
/// of its LDLᵀ factorisation with a fill-reducing ordering (Sylvester's law of inertia); −1
/// when that factorisation breaks down (a zero pivot). J must be assembled.
int negative_eigenvalues_of_symmetric_part(Mat J, PetscInt n, const std::vector<PetscInt>& fixed);

}  // namespace csm::macro
