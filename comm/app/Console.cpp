#include "comm/app/Console.hpp"

#include <mpi.h>

#include <iostream>

namespace csm::app {

bool is_root() {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank == 0;
}

void print_root(const std::string& text) {
  if (is_root()) std::cout << text << std::flush;
}

void report_error(const std::string& command, const std::string& message) {
  if (is_root()) std::cerr << "csm " << command << ": " << message << std::endl;
}

void report_error_any_rank(const std::string& command, const std::string& message) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  std::cerr << "csm " << command << " (rank " << rank << "): " << message << std::endl;
}

void abort_if_parallel(int status) {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (size > 1) MPI_Abort(MPI_COMM_WORLD, status);
}

}  // namespace csm::app
