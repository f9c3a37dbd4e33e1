#pragma once
/// Waiting for MPI messages without spinning a core: test, then sleep with a growing backoff.
///
/// Open MPI's blocking calls poll at full speed; on an oversubscribed machine a waiting rank
/// would steal the core of the rank it waits for. These helpers sleep between tests, from
/// 20 µs up to 250 µs, so an idle rank costs little CPU and a reply is seen within ~0.25 ms
/// (a 2 ms ceiling cost the smoke scene's 30 ms Newton iterations half their parallel gain).
#include <mpi.h>

namespace csm::comm {

/// Waits for `request` to complete.
void waitGently(MPI_Request& request);

/// Waits for all `requests` (in any order) to complete.
void waitAllGently(int count, MPI_Request* requests);

/// Blocks until a message from `source` with `tag` is pending on `comm`; returns its status.
MPI_Status probeGently(int source, int tag, MPI_Comm comm);

}  // namespace csm::comm
