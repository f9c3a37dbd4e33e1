#pragma once
/// The settings of the MPI farm and the counters of its message volume (MpiFarm.hpp).
#include <cstdint>
#include <ostream>

namespace csm::comm {

/// Settings of the farm's load balancing and failure handling (a value the farm copies).
struct FarmSettings {
  /// Rebalance after a commit when max/mean of the measured rank loads exceeds this.
  double rebalance_threshold = 1.25;
  /// A wait for workers (one evaluation batch, a migration, a checkpoint) that takes longer
  /// aborts the job (<= 0: never). It must exceed the longest batch of one worker.
  double watchdog_s = 3600.0;
  /// Where rebalances are logged (none if null; borrowed, it must outlive the farm).
  std::ostream* log = nullptr;
};

/// Message volume of the evaluations so far (master side, worker gps only).
struct FarmTraffic {
  std::int64_t bytes_sent = 0;
  std::int64_t bytes_received = 0;
  std::int64_t remote_gp_evaluations = 0;
  [[nodiscard]] double bytes_per_gp() const {
    return remote_gp_evaluations
               ? double(bytes_sent + bytes_received) / double(remote_gp_evaluations)
               : 0.0;
  }
};

}  // namespace csm::comm
