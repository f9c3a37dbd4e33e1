#pragma once
/// Waiting for MPI messages without spinning a core: test, then sleep with a growing backoff.
///
/// Open MPI's blocking calls poll at full speed; on an oversubscribed machine a waiting rank
/// would steal the core of the rank it waits for. These helpers sleep between tests, from
/// 20 µs up to 100 µs in the first 10 ms of a wait and up to 250 µs after it, without timer
/// slack: a reply within a Newton iteration is seen within ~0.1 ms, and a rank that waits long
/// costs ~5 % of a core (11 % at the 100 µs ceiling). A 2 ms ceiling cost the smoke scene's
/// Newton iterations half their parallel gain, a fixed 250 µs one 4 % (docs/PERFORMANCE.md).
#include <mpi.h>

namespace csm::comm {

/// Waits for `request` to complete.
void wait_gently(MPI_Request& request);

/// Waits for all `requests` (in any order) to complete.
void wait_all_gently(int count, MPI_Request* requests);

/// Blocks until a message from `source` with `tag` is pending on `comm`; returns its status.
MPI_Status probe_gently(int source, int tag, MPI_Comm comm);

}  // namespace csm::comm
