#pragma once
/// Puts a finished checkpoint under its final name so that a power cut or a full disk cannot
/// lose it: fsync of the file, the rename, fsync of its folder (POSIX calls, rank 0 alone).
#include <cstdint>
#include <filesystem>

namespace csm::comm {

/// fsyncs `tmp`, waits CSM_PAUSE_IN_CHECKPOINT seconds (a window for the fault tests: a kill
/// there must leave only a stale .tmp), renames it to `path` and fsyncs the folder. Throws
/// CheckpointError naming the path and the call that failed.
void publish_durably(const std::filesystem::path& tmp, const std::filesystem::path& path);

/// The seconds of CSM_PAUSE_IN_CHECKPOINT, 0 when unset; throws CheckpointError on a value
/// that is not a non-negative number.
[[nodiscard]] double pause_in_checkpoint();

/// Creates `file` with `bytes` allocated on disk (posix_fallocate), so that a full disk or a
/// file-size limit is met here, before any collective write, and not inside HDF5 (where a
/// failure on one rank can hold the others, and a file whose close failed crashes HDF5 in
/// MPI_Finalize). Throws CheckpointError naming the file and the bytes.
void reserve_bytes(const std::filesystem::path& file, std::uintmax_t bytes);

/// Bytes free for an unprivileged writer in the folder of `path` (UINTMAX_MAX if unknown).
[[nodiscard]] std::uintmax_t free_bytes_beside(const std::filesystem::path& path);

}  // namespace csm::comm
