#include "comm/ArchiveBytes.hpp"

#include "comm/MpiCheck.hpp"

#include <cstdint>

namespace csm::comm {

void broadcast_bytes(MPI_Comm comm, std::string& bytes, int root) {
  std::int64_t length = static_cast<std::int64_t>(bytes.size());
  check_mpi(MPI_Bcast(&length, 1, MPI_INT64_T, root, comm), "MPI_Bcast (length)");
  bytes.resize(static_cast<std::size_t>(length));
  check_mpi(MPI_Bcast(bytes.data(), static_cast<int>(length), MPI_BYTE, root, comm),
            "MPI_Bcast (bytes)");
}

}  // namespace csm::comm
