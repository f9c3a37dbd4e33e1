#pragma once
/// The worker's side of the MPI farm: the loop that serves the master's commands on the
/// points resident on a worker rank (the messages are those of FarmTransport.hpp).
#include "comm/FarmLayout.hpp"
#include "comm/PointHost.hpp"

namespace csm::comm {

/// Worker rank: serves commands until the master says stop. An error outside a point's
/// evaluation (which would leave the master waiting) aborts the job with a message. The farm
/// owns `layout` and `points`; a migration changes both.
void serve_commands(FarmLayout& layout, PointHost& points);

}  // namespace csm::comm
