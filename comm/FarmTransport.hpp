#pragma once
/// The messages between the farm's master (rank 0) and its workers, independent of the point type.
///
/// Every command is one message of doubles from the master: [command, argument, payload...]
/// (an evaluation carries the worker's F_trial, 4 doubles per gp, in ascending gp order; an
/// advance its velocity gradients L the same way, with dt as argument). A worker answers an
/// evaluation or an advance with one message of response records (ResponseRecord.hpp) and,
/// only if some gp did not end ok, one message of failure reasons.
#include "comm/ResponseRecord.hpp"

#include <mpi.h>

#include <cstdint>
#include <string>
#include <vector>

namespace csm::comm {

/// What the master asks of the workers.
enum class FarmCommand : int {
  evaluate = 1,
  commit = 2,
  rollback = 3,
  migrate = 4,
  checkpoint = 5,
  stop = 6,
  rupture_pass = 7,
  avalanche_starts = 8,
  advance = 9  ///< explicit scheme: argument dt, payload L of each gp (4 doubles)
};

/// Message tags of the farm (kept apart from anything else on the communicator).
inline constexpr int kCommandTag = 7101;
inline constexpr int kResultTag = 7102;
inline constexpr int kReasonTag = 7103;

/// A command message: [command, argument, payload...].
[[nodiscard]] std::vector<double> command_message(FarmCommand command, double argument,
                                                  std::vector<double> payload = {});

/// Starts sending `message` to `worker`; the buffer must live until the request completes.
[[nodiscard]] MPI_Request post_send(MPI_Comm comm, int destination, int tag,
                                    const std::vector<double>& message);

/// Sends `message` to `worker` and waits gently for the send to complete.
void send_gently(MPI_Comm comm, int destination, int tag, const std::vector<double>& message);

/// Waits (without spinning) for the next command from rank 0 and returns it.
[[nodiscard]] std::vector<double> receive_command(MPI_Comm comm);

/// Sends the reasons of a worker's non-ok gps to rank 0.
void send_reasons(MPI_Comm comm, const ReasonList& reasons);

/// Receives the reasons message of `worker`.
[[nodiscard]] ReasonList receive_reasons(MPI_Comm comm, int worker);

/// All-to-all exchange of byte strings: outgoing[r] goes to rank r; returns what each rank sent
/// here.
[[nodiscard]] std::vector<std::string> exchange_bytes(MPI_Comm comm,
                                                      const std::vector<std::string>& outgoing);

}  // namespace csm::comm
