#include "macro/TangentInertia.hpp"

#include "macro/PetscCheck.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

namespace csm::macro {

int negative_eigenvalues_of_symmetric_part(Mat J, PetscInt n, const std::vector<PetscInt>& fixed) {
  std::vector<Eigen::Index> free_index(static_cast<std::size_t>(n), 0);
  for (const PetscInt d : fixed) free_index[static_cast<std::size_t>(d)] = -1;
  Eigen::Index free_count = 0;
  for (Eigen::Index& i : free_index) i = i < 0 ? -1 : free_count++;
  std::vector<Eigen::Triplet<double>> entries;
  for (PetscInt i = 0; i < n; ++i) {
    const Eigen::Index fi = free_index[static_cast<std::size_t>(i)];
    if (fi < 0) continue;
    PetscInt count = 0;
    const PetscInt* columns = nullptr;
    const PetscScalar* values = nullptr;
    petsc_check(MatGetRow(J, i, &count, &columns, &values), "MatGetRow");
    for (PetscInt k = 0; k < count; ++k) {
      if (columns[k] >= n) continue;
      const Eigen::Index fj = free_index[static_cast<std::size_t>(columns[k])];
      if (fj < 0) continue;
      entries.emplace_back(fi, fj, 0.5 * values[k]);
      entries.emplace_back(fj, fi, 0.5 * values[k]);
    }
    petsc_check(MatRestoreRow(J, i, &count, &columns, &values), "MatRestoreRow");
  }
  Eigen::SparseMatrix<double> symmetric(free_count, free_count);
  symmetric.setFromTriplets(entries.begin(), entries.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(symmetric);
  if (ldlt.info() != Eigen::Success || !ldlt.vectorD().allFinite()) return -1;
  return static_cast<int>((ldlt.vectorD().array() < 0.0).count());
}

}  // namespace csm::macro
