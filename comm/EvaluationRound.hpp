#pragma once
/// The master's side of one round of the MPI farm, an evaluation or an explicit advance: every
/// worker's F_trial (or L) out in one message, its response records back in one, failure
/// reasons only when some gp failed.
#include "comm/FarmSettings.hpp"
#include "comm/FarmTransport.hpp"
#include "macro/MaterialPoints.hpp"

#include <mpi.h>

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace csm::comm {

/// One round's messages with the workers (the master owns it for the round; it owns their
/// buffers). The constructor posts the sends and receives and returns at once, so the master
/// evaluates its own share meanwhile; finish() waits for them and unpacks the records.
class EvaluationRound {
 public:
  /// `gps[w]` are rank w's gps, ascending (gps[0], the master's own, is not sent); `inputs`
  /// are every gp's F_trial (command evaluate, argument want_tangent as 0 or 1) or L (command
  /// advance, argument dt). Counts the messages in `traffic`.
  EvaluationRound(MPI_Comm comm, const std::vector<std::vector<std::size_t>>& gps,
                  const std::vector<macro::Tensor2>& inputs, FarmCommand command, double argument,
                  FarmTraffic& traffic);
  EvaluationRound(const EvaluationRound&) = delete;
  EvaluationRound& operator=(const EvaluationRound&) = delete;

  /// Waits (gently) for every worker, writes their responses into `out` and, for the gps that
  /// raised, their reasons into `raised`.
  void finish(std::vector<macro::PointResponse>& out, std::map<std::size_t, std::string>& raised);

 private:
  /// One worker's share: its gps (ascending), the message of their F_trial and the buffer of
  /// their response records.
  struct WorkerBatch {
    int rank;
    std::vector<std::size_t> gps;
    std::vector<double> trial, records;
  };

  void post(int worker, const std::vector<std::size_t>& gps,
            const std::vector<macro::Tensor2>& F_trial, FarmTraffic& traffic);
  void unpack(const WorkerBatch& batch, std::vector<macro::PointResponse>& out,
              std::map<std::size_t, std::string>& raised) const;

  MPI_Comm comm_;
  FarmCommand command_;
  double argument_;
  bool want_tangent_;
  std::vector<WorkerBatch> batches_;
  std::vector<MPI_Request> requests_;  ///< two per batch, into the batches' heap buffers
};

}  // namespace csm::comm
