#pragma once
/// Checked MPI calls: every MPI return code goes through `check_mpi`, which throws on failure.
#include <mpi.h>

#include <stdexcept>
#include <string>

namespace csm::comm {

/// An MPI call that returned an error code; the message names the call and MPI's reason.
class MpiError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws MpiError naming `what` when `rc` is not MPI_SUCCESS.
void check_mpi(int rc, const char* what);

/// Rank of this process in `comm`.
[[nodiscard]] int rank_of(MPI_Comm comm);

/// Number of ranks in `comm`.
[[nodiscard]] int size_of(MPI_Comm comm);

/// A private duplicate of a communicator, freed on destruction (collectively, like its
/// creation): the farm's messages and collectives never meet the caller's.
class DuplicateComm {
 public:
  explicit DuplicateComm(MPI_Comm parent);
  ~DuplicateComm();
  DuplicateComm(const DuplicateComm&) = delete;
  DuplicateComm& operator=(const DuplicateComm&) = delete;

  [[nodiscard]] MPI_Comm get() const { return comm_; }

 private:
  MPI_Comm comm_ = MPI_COMM_NULL;
};

}  // namespace csm::comm
