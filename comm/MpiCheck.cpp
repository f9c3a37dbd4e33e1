#include "comm/MpiCheck.hpp"

namespace csm::comm {

void check_mpi(int rc, const char* what) {
  if (rc == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  // Communicators use MPI_ERRORS_RETURN only if the caller set it; the default aborts before
  // we get here, so this path reports errors from communicators configured to return them.
  if (MPI_Error_string(rc, text, &length) != MPI_SUCCESS) length = 0;
  throw MpiError(std::string(what) +
                 " failed: " + std::string(text, static_cast<std::size_t>(length)));
}

int rank_of(MPI_Comm comm) {
  int rank = 0;
  check_mpi(MPI_Comm_rank(comm, &rank), "MPI_Comm_rank");
  return rank;
}

int size_of(MPI_Comm comm) {
  int size = 0;
  check_mpi(MPI_Comm_size(comm, &size), "MPI_Comm_size");
  return size;
}

DuplicateComm::DuplicateComm(MPI_Comm parent) {
  check_mpi(MPI_Comm_dup(parent, &comm_), "MPI_Comm_dup");
}

DuplicateComm::~DuplicateComm() {
  // Unchecked on purpose: a destructor cannot throw, and a failed free only leaks a handle.
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized && comm_ != MPI_COMM_NULL) MPI_Comm_free(&comm_);
}

}  // namespace csm::comm
