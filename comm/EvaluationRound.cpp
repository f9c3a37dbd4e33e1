#include "comm/EvaluationRound.hpp"

#include "comm/FarmTransport.hpp"
#include "comm/GentleWait.hpp"
#include "comm/MpiCheck.hpp"
#include "comm/ResponseRecord.hpp"

#include <algorithm>
#include <cstdint>
#include <utility>

namespace csm::comm {

EvaluationRound::EvaluationRound(MPI_Comm comm, const std::vector<std::vector<std::size_t>>& gps,
                                 const std::vector<macro::Tensor2>& F_trial, FarmCommand command,
                                 double argument, FarmTraffic& traffic)
    : comm_(comm),
      command_(command),
      argument_(argument),
      want_tangent_(command == FarmCommand::evaluate && argument != 0.0) {
  batches_.reserve(gps.size());
  requests_.reserve(2 * gps.size());
  for (std::size_t w = 1; w < gps.size(); ++w) post(static_cast<int>(w), gps[w], F_trial, traffic);
}

void EvaluationRound::post(int worker, const std::vector<std::size_t>& gps,
                           const std::vector<macro::Tensor2>& F_trial, FarmTraffic& traffic) {
  std::vector<double> payload;
  payload.reserve(4 * gps.size());
  for (std::size_t gp : gps) {
    const macro::Tensor2& F = F_trial[gp];
    payload.insert(payload.end(), {F(0, 0), F(0, 1), F(1, 0), F(1, 1)});
  }
  batches_.push_back(WorkerBatch{worker, gps,
                                 command_message(command_, argument_, std::move(payload)),
                                 std::vector<double>(record_length(want_tangent_) * gps.size())});
  WorkerBatch& batch = batches_.back();
  // The requests point into the batch's heap buffers, which survive the growth of batches_
  // (a moved vector keeps its storage).
  requests_.push_back(post_send(comm_, worker, kCommandTag, batch.trial));
  requests_.emplace_back();
  check_mpi(MPI_Irecv(batch.records.data(), static_cast<int>(batch.records.size()), MPI_DOUBLE,
                      worker, kResultTag, comm_, &requests_.back()),
            "MPI_Irecv (results)");
  traffic.bytes_sent += static_cast<std::int64_t>(sizeof(double) * batch.trial.size());
  traffic.bytes_received += static_cast<std::int64_t>(sizeof(double) * batch.records.size());
  traffic.remote_gp_evaluations += static_cast<std::int64_t>(gps.size());
}

void EvaluationRound::finish(std::vector<macro::PointResponse>& out,
                             std::map<std::size_t, std::string>& raised) {
  wait_all_gently(static_cast<int>(requests_.size()), requests_.data());
  for (const WorkerBatch& batch : batches_) unpack(batch, out, raised);
}

void EvaluationRound::unpack(const WorkerBatch& batch, std::vector<macro::PointResponse>& out,
                             std::map<std::size_t, std::string>& raised) const {
  const std::size_t record = record_length(want_tangent_);
  std::vector<PointStatus> status(batch.gps.size());
  for (std::size_t i = 0; i < batch.gps.size(); ++i)
    status[i] =
        unpack_response(batch.records.data() + i * record, want_tangent_, out[batch.gps[i]]);
  if (std::all_of(status.begin(), status.end(), [](PointStatus s) { return s == PointStatus::ok; }))
    return;
  for (auto& [gp, reason] : receive_reasons(comm_, batch.rank)) out.at(gp).failure = reason;
  for (std::size_t i = 0; i < batch.gps.size(); ++i)
    if (status[i] == PointStatus::raised) raised[batch.gps[i]] = out[batch.gps[i]].failure;
}

}  // namespace csm::comm
