#pragma once
/// Where the farm's gps live, and the few collective steps every room of the farm shares:
/// the master's command broadcast and the agreement on a failed creation of the points.
#include "comm/FarmTransport.hpp"
#include "comm/GpPartition.hpp"

#include <mpi.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace csm::comm {

/// The farm's communicator, this rank, the rank count and the owner rank of every gp. MpiFarm
/// owns it; the rooms that move points or write them (migration, checkpoint, the worker's
/// loop) read it, and the migration alone changes `owner`.
struct FarmLayout {
  MPI_Comm comm = MPI_COMM_NULL;
  int rank = 0;
  int ranks = 1;
  std::size_t n_gp = 0;
  std::vector<int> owner;
};

/// Collective: the layout of a new farm on `comm`, its gps shared by count over `graph` (the
/// partition is rank 0's, broadcast, so that every rank holds the same owners).
[[nodiscard]] FarmLayout initial_layout(MPI_Comm comm, std::size_t n_gp, const GpGraph& graph);

/// The gps of each rank, ascending (the order of the evaluation messages).
[[nodiscard]] std::vector<std::vector<std::size_t>> gps_by_rank(const FarmLayout& layout);

/// Master: sends `command` with `payload` to every worker.
void broadcast_command(const FarmLayout& layout, FarmCommand command,
                       std::vector<double> payload = {});

/// Collective: the sum of `count` over all ranks, at the master (0 elsewhere).
[[nodiscard]] std::int64_t sum_over_ranks(const FarmLayout& layout, std::int64_t count);

/// Collective, after each rank has tried to create its points: every rank learns of any rank's
/// failure (`error` empty when this rank's went well), so that none waits for a farm that is
/// not there. Throws the first failed rank's message on every rank: a CheckpointError if it
/// came from a damaged checkpoint (bad input), a std::runtime_error otherwise.
void agree_on_creation(const FarmLayout& layout, std::string error, bool damaged_checkpoint);

}  // namespace csm::comm
