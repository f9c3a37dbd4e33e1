#include "comm/FarmLayout.hpp"

#include "comm/ArchiveBytes.hpp"
#include "comm/Checkpoint.hpp"
#include "comm/MpiCheck.hpp"

#include <stdexcept>
#include <utility>

namespace csm::comm {

FarmLayout initial_layout(MPI_Comm comm, std::size_t n_gp, const GpGraph& graph) {
  FarmLayout layout{comm, rank_of(comm), size_of(comm), n_gp, {}};
  if (layout.rank == 0)
    layout.owner = partition_gps(graph, std::vector<double>(n_gp, 1.0), layout.ranks);
  layout.owner.resize(n_gp);
  check_mpi(MPI_Bcast(layout.owner.data(), static_cast<int>(n_gp), MPI_INT, 0, comm),
            "MPI_Bcast (owners)");
  return layout;
}

std::vector<std::vector<std::size_t>> gps_by_rank(const FarmLayout& layout) {
  std::vector<std::vector<std::size_t>> gps(static_cast<std::size_t>(layout.ranks));
  for (std::size_t gp = 0; gp < layout.n_gp; ++gp)
    gps[static_cast<std::size_t>(layout.owner[gp])].push_back(gp);
  return gps;
}

void broadcast_command(const FarmLayout& layout, FarmCommand command, std::vector<double> payload) {
  const std::vector<double> message = command_message(command, 0.0, std::move(payload));
  for (int w = 1; w < layout.ranks; ++w) send_gently(layout.comm, w, kCommandTag, message);
}

std::int64_t sum_over_ranks(const FarmLayout& layout, std::int64_t count) {
  std::int64_t total = 0;
  check_mpi(MPI_Reduce(&count, &total, 1, MPI_INT64_T, MPI_SUM, 0, layout.comm), "MPI_Reduce");
  return total;
}

void agree_on_creation(const FarmLayout& layout, std::string error, bool damaged_checkpoint) {
  int mine = error.empty() ? layout.ranks : layout.rank, first = 0;
  check_mpi(MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, layout.comm),
            "MPI_Allreduce (creation)");
  if (first == layout.ranks) return;
  broadcast_bytes(layout.comm, error, first);
  int damaged = damaged_checkpoint ? 1 : 0;
  check_mpi(MPI_Bcast(&damaged, 1, MPI_INT, first, layout.comm), "MPI_Bcast (creation)");
  if (damaged) throw CheckpointError(error);
  throw std::runtime_error(error);
}

}  // namespace csm::comm
