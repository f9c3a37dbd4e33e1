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

}  // namespace csm::app
