#pragma once
/// The checkpoint choreography of the MPI farm. The master broadcasts FarmCommand::checkpoint
/// and calls write_farm_checkpoint under its watchdog; each worker, told so inside its serve
/// loop, calls it too with an empty path and header (the master's are broadcast). Every rank
/// writes the committed states of its resident points into the one file (Checkpoint.hpp);
/// a failed write throws the same CheckpointError on every rank, which the master reports and
/// the workers drop, still serving.
#include "comm/Checkpoint.hpp"
#include "comm/FarmLayout.hpp"
#include "comm/PointHost.hpp"

#include <filesystem>

namespace csm::comm {

/// Collective: writes the checkpoint at rank 0's `path` with rank 0's `header` and `macro`.
void write_farm_checkpoint(const FarmLayout& layout, const PointHost& points,
                           const std::filesystem::path& path, const CheckpointHeader& header,
                           const MacroSection& macro);

}  // namespace csm::comm
