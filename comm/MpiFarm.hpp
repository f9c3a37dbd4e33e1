#pragma once
/// The MPI farm: rank 0 is the master and the macro side's MaterialPoints; ranks >= 1 are
/// workers that own resident point states and serve the master's commands.
///
/// Use (every rank of `comm` constructs the farm collectively):
///   MpiFarm<P> farm(comm, n_gp, make_point, settings);   // make_point(gp) for owned gps only
///   if (farm.is_master()) { ... macro solve with farm as MaterialPoints ...; farm.stop(); }
///   else farm.serve();                                     // returns when the master stops
/// After a FarmError the workers still serve: the master may roll back and checkpoint first.
/// Restart: open a CheckpointReader on every rank and make points from it (each rank reads
/// only the gps it owns), then close it on every rank:
///   auto ckpt = std::make_unique<CheckpointReader>(comm, path, n_gp);
///   MpiFarm<P> farm(comm, n_gp, [&](std::size_t gp) { return P::unflatten(ckpt->state(gp)); });
///   MacroSection macro = ckpt->macro(); ckpt.reset();
/// Checkpoint: the master calls farm.write_checkpoint(path, header, macro); the workers take
/// part from inside serve(). MPI must be initialised with at least MPI_THREAD_FUNNELED (the
/// watchdog thread only ever calls MPI_Abort). One rank works too: the master evaluates all.
#include "comm/ArchiveBytes.hpp"
#include "comm/Checkpoint.hpp"
#include "comm/FarmError.hpp"
#include "comm/FarmTransport.hpp"
#include "comm/GentleWait.hpp"
#include "comm/GpPartition.hpp"
#include "comm/GuardedEvaluation.hpp"
#include "comm/MpiCheck.hpp"
#include "comm/Watchdog.hpp"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace csm::comm {

/// Settings of the farm's load balancing and failure handling.
struct FarmSettings {
  /// Rebalance after a commit when max/mean of the measured rank loads exceeds this.
  double rebalance_threshold = 1.25;
  /// A wait for workers (one evaluation batch, a migration, a checkpoint) that takes longer
  /// aborts the job (<= 0: never). It must exceed the longest batch of one worker.
  double watchdog_s = 3600.0;
  /// Where rebalances are logged (none if null).
  std::ostream* log = nullptr;
};

/// Message volume of the evaluations so far (master side, worker gps only).
struct FarmTraffic {
  std::int64_t bytes_sent = 0;
  std::int64_t bytes_received = 0;
  std::int64_t remote_gp_evaluations = 0;
  [[nodiscard]] double bytes_per_gp() const {
    return remote_gp_evaluations ? double(bytes_sent + bytes_received) / double(remote_gp_evaluations) : 0.0;
  }
};

/// See the file comment. Results land in gp order whatever the distribution, so they are
/// bitwise independent of the rank count and of migrations.
template <FarmPoint P>
class MpiFarm final : public macro::MaterialPoints {
 public:
  using Factory = std::function<P(std::size_t gp)>;

  /// Collective. The initial partition balances gp counts over the graph (fallback_graph if empty).
  MpiFarm(MPI_Comm comm, std::size_t n_gp, const Factory& make, FarmSettings settings = {}, GpGraph graph = {})
      : duplicate_(comm),
        comm_(duplicate_.get()),
        rank_(rank_of(comm_)),
        ranks_(size_of(comm_)),
        n_gp_(n_gp),
        settings_(settings),
        graph_(graph.empty() ? fallback_graph(n_gp) : std::move(graph)),
        costs_(n_gp, 0.0),
        watchdog_(settings.watchdog_s) {
    if (graph_.size() != n_gp_) throw std::invalid_argument("MpiFarm: the gp graph does not have one entry per gp");
    if (!(settings_.rebalance_threshold >= 1.0))
      throw std::invalid_argument("MpiFarm: rebalance_threshold is a max/mean load ratio and must be >= 1, got " +
                                  std::to_string(settings_.rebalance_threshold));
    if (rank_ == 0) owner_ = partition_gps(graph_, std::vector<double>(n_gp_, 1.0), ranks_);
    owner_.resize(n_gp_);
    check_mpi(MPI_Bcast(owner_.data(), static_cast<int>(n_gp_), MPI_INT, 0, comm_), "MPI_Bcast (owners)");
    create_points(make);
  }

  ~MpiFarm() override {
    if (rank_ == 0 && !stopped_) {
      try {
        stop();
      } catch (...) {  // a destructor must not throw; the job ends anyway
      }
    }
  }
  MpiFarm(const MpiFarm&) = delete;
  MpiFarm& operator=(const MpiFarm&) = delete;

  [[nodiscard]] bool is_master() const { return rank_ == 0; }
  [[nodiscard]] std::size_t size() const override { return n_gp_; }
  [[nodiscard]] const std::vector<int>& owners() const { return owner_; }
  [[nodiscard]] const FarmTraffic& traffic() const { return traffic_; }
  [[nodiscard]] int rebalance_count() const { return rebalances_; }
  /// The load step reported in FarmError messages.
  void set_load_step(std::int64_t step) { step_ = step; }

  /// Master: sends each worker its F_trial (one message), evaluates its own gps meanwhile,
  /// then gathers the workers' records. Throws FarmError if a point raised, once every worker
  /// has answered: the workers still serve, so the master can roll back and write a checkpoint
  /// of the committed states before it stops them. ok == false responses are returned as they are.
  void evaluate(const std::vector<macro::Tensor2>& F_trial, bool want_tangent,
                std::vector<macro::PointResponse>& out) override {
    require_master("evaluate");
    if (F_trial.size() != n_gp_)
      throw std::invalid_argument("MpiFarm::evaluate: " + std::to_string(F_trial.size()) + " F for " +
                                  std::to_string(n_gp_) + " gps");
    out.resize(n_gp_);
    const std::vector<std::vector<std::size_t>> gps = gps_by_rank();
    std::vector<WorkerBatch> batches;
    std::vector<MPI_Request> requests;
    for (int w = 1; w < ranks_; ++w)
      batches.push_back(post_batch(w, gps[std::size_t(w)], F_trial, want_tangent, requests));
    std::map<std::size_t, std::string> raised;
    {
      // The deadline covers the whole batch, the master's own share included.
      WatchdogScope guard(watchdog_, "evaluating the material points of load step " + std::to_string(step_));
      for (std::size_t gp : gps[0])  // the master's own share, while the workers compute theirs
        if (evaluate_guarded(points_.at(gp), F_trial[gp], want_tangent, out[gp]) == PointStatus::raised)
          raised[gp] = out[gp].failure;
      wait_all_gently(static_cast<int>(requests.size()), requests.data());
      for (const WorkerBatch& batch : batches) unpack_batch(batch, want_tangent, out, raised);
    }
    for (std::size_t gp = 0; gp < n_gp_; ++gp) costs_[gp] += out[gp].stats.wall_s;
    if (!raised.empty()) {
      const std::size_t gp = raised.begin()->first;
      throw FarmError(gp, step_, raised.begin()->second, owner_[gp]);
    }
  }

  /// Master: every point commits, then the load is rebalanced if measured imbalance calls for it.
  void commit() override {
    broadcast_command(FarmCommand::commit);
    for (auto& [gp, point] : points_) point.commit();
    const double ratio = imbalance(owner_, costs_, ranks_);
    if (ranks_ > 1 && ratio > settings_.rebalance_threshold) {
      const std::vector<int> target = keep_owners(owner_, partition_gps(graph_, costs_, ranks_), ranks_);
      const double balanced = imbalance(target, costs_, ranks_);
      if (balanced < ratio) log_rebalance(ratio, balanced, migrate(target));
    }
    std::fill(costs_.begin(), costs_.end(), 0.0);
  }

  /// Master: every point discards its trial.
  void rollback() override {
    broadcast_command(FarmCommand::rollback);
    for (auto& [gp, point] : points_) point.rollback();
  }

  /// Master: the rupture pass of every point; the count is an integer sum over the ranks.
  std::int64_t break_overloaded_bonds() override {
    broadcast_command(FarmCommand::rupture_pass);
    return sum_over_ranks(resident_ruptures());
  }

  /// Master, between load steps: moves committed states so that gp is owned by target[gp];
  /// returns the number of gps moved.
  std::size_t migrate(const std::vector<int>& target) {
    require_master("migrate");
    if (target.size() != n_gp_) throw std::invalid_argument("MpiFarm::migrate: one owner per gp expected");
    for (int r : target)
      if (r < 0 || r >= ranks_)
        throw std::invalid_argument("MpiFarm::migrate: owner rank " + std::to_string(r) + " out of range");
    broadcast_command(FarmCommand::migrate, std::vector<double>(target.begin(), target.end()));
    WatchdogScope guard(watchdog_, "migrating point states after load step " + std::to_string(step_));
    return exchange_states(target);
  }

  /// Master: writes a checkpoint collectively with the workers (see write_checkpoint).
  void write_checkpoint(const std::filesystem::path& path, const CheckpointHeader& header, const MacroSection& macro) {
    broadcast_command(FarmCommand::checkpoint);
    WatchdogScope guard(watchdog_, "writing checkpoint " + path.string());
    collective_checkpoint(path, header, macro);
  }

  /// Master: tells every worker to leave serve(). Further commands are refused.
  void stop() {
    if (stopped_) return;
    broadcast_command(FarmCommand::stop);
    stopped_ = true;
  }

  /// Worker: serves commands until the master says stop. An error outside a point's
  /// evaluation (which would leave the master waiting) aborts the job with a message.
  void serve() {
    if (rank_ == 0) throw std::logic_error("MpiFarm::serve is for worker ranks");
    try {
      while (serve_one(receive_command(comm_))) {
      }
    } catch (const std::exception& e) {
      std::cerr << "csm worker rank " << rank_ << ": " << e.what() << "; aborting the MPI job" << std::endl;
      MPI_Abort(MPI_COMM_WORLD, 4);
    }
  }

 private:
  void require_master(const char* what) const {
    if (rank_ != 0) throw std::logic_error(std::string("MpiFarm::") + what + " is for the master rank");
    if (stopped_) throw std::logic_error(std::string("MpiFarm::") + what + ": the farm has been stopped");
  }

  void create_points(const Factory& make) {
    std::string error;
    int damaged_checkpoint = 0;  // a restart's damaged file is bad input, not a crash
    for (std::size_t gp = 0; gp < n_gp_ && error.empty(); ++gp) {
      if (owner_[gp] != rank_) continue;
      try {
        points_.emplace(gp, make(gp));
      } catch (const std::exception& e) {
        damaged_checkpoint = dynamic_cast<const CheckpointError*>(&e) != nullptr;
        error =
            "rank " + std::to_string(rank_) + " cannot create the point of gp " + std::to_string(gp) + ": " + e.what();
      }
    }
    // Every rank learns of any rank's failure, so that none waits for a farm that is not there.
    int mine = error.empty() ? ranks_ : rank_, first = 0;
    check_mpi(MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, comm_), "MPI_Allreduce (creation)");
    if (first == ranks_) return;
    broadcast_bytes(comm_, error, first);
    check_mpi(MPI_Bcast(&damaged_checkpoint, 1, MPI_INT, first, comm_), "MPI_Bcast (creation)");
    if (damaged_checkpoint) throw CheckpointError(error);
    throw std::runtime_error(error);
  }

  [[nodiscard]] std::vector<std::vector<std::size_t>> gps_by_rank() const {
    std::vector<std::vector<std::size_t>> gps(static_cast<std::size_t>(ranks_));
    for (std::size_t gp = 0; gp < n_gp_; ++gp) gps[static_cast<std::size_t>(owner_[gp])].push_back(gp);
    return gps;
  }

  void broadcast_command(FarmCommand command, std::vector<double> payload = {}) {
    require_master("command");
    const std::vector<double> message = command_message(command, 0.0, std::move(payload));
    for (int w = 1; w < ranks_; ++w) send_gently(comm_, w, kCommandTag, message);
  }

  /// One worker's share of an evaluation: its gps (ascending), the message of their F_trial
  /// and the buffer of their response records.
  struct WorkerBatch {
    int rank;
    std::vector<std::size_t> gps;
    std::vector<double> trial, records;
  };

  /// Starts sending a worker its F_trial and receiving its records (two requests).
  WorkerBatch post_batch(int w, const std::vector<std::size_t>& gps, const std::vector<macro::Tensor2>& F_trial,
                        bool want_tangent, std::vector<MPI_Request>& requests) {
    std::vector<double> payload;
    payload.reserve(4 * gps.size());
    for (std::size_t gp : gps) {
      const macro::Tensor2& F = F_trial[gp];
      payload.insert(payload.end(), {F(0, 0), F(0, 1), F(1, 0), F(1, 1)});
    }
    WorkerBatch batch{w, gps, command_message(FarmCommand::evaluate, want_tangent ? 1.0 : 0.0, std::move(payload)),
                      std::vector<double>(record_length(want_tangent) * gps.size())};
    // The requests point into the batch's heap buffers, which survive moves of the batch
    // (a moved vector keeps its storage).
    requests.push_back(post_send(comm_, w, kCommandTag, batch.trial));
    requests.emplace_back();
    check_mpi(MPI_Irecv(batch.records.data(), static_cast<int>(batch.records.size()), MPI_DOUBLE, w, kResultTag, comm_,
                       &requests.back()),
             "MPI_Irecv (results)");
    traffic_.bytes_sent += static_cast<std::int64_t>(sizeof(double) * batch.trial.size());
    traffic_.bytes_received += static_cast<std::int64_t>(sizeof(double) * batch.records.size());
    traffic_.remote_gp_evaluations += static_cast<std::int64_t>(gps.size());
    return batch;
  }

  /// Copies a worker's records into `out` and, if some gp did not end ok, receives the reasons.
  void unpack_batch(const WorkerBatch& batch, bool want_tangent, std::vector<macro::PointResponse>& out,
                   std::map<std::size_t, std::string>& raised) {
    const std::size_t record = record_length(want_tangent);
    std::vector<PointStatus> status(batch.gps.size());
    for (std::size_t i = 0; i < batch.gps.size(); ++i)
      status[i] = unpack_response(batch.records.data() + i * record, want_tangent, out[batch.gps[i]]);
    if (std::all_of(status.begin(), status.end(), [](PointStatus s) { return s == PointStatus::ok; })) return;
    for (auto& [gp, reason] : receive_reasons(comm_, batch.rank)) out.at(gp).failure = reason;
    for (std::size_t i = 0; i < batch.gps.size(); ++i)
      if (status[i] == PointStatus::raised) raised[batch.gps[i]] = out[batch.gps[i]].failure;
  }

  /// The rupture pass of the points resident on this rank; the bonds they broke.
  std::int64_t resident_ruptures() {
    std::int64_t broken = 0;
    for (auto& [gp, point] : points_) broken += point.break_overloaded_bonds();
    return broken;
  }

  /// The sum of `count` over all ranks, at the master (0 elsewhere).
  std::int64_t sum_over_ranks(std::int64_t count) {
    std::int64_t total = 0;
    check_mpi(MPI_Reduce(&count, &total, 1, MPI_INT64_T, MPI_SUM, 0, comm_), "MPI_Reduce");
    return total;
  }

  /// Worker: runs one command; false once told to stop.
  bool serve_one(const std::vector<double>& message) {
    const auto command = static_cast<FarmCommand>(static_cast<int>(message.at(0)));
    switch (command) {
      case FarmCommand::evaluate:
        if (message.size() != 2 + 4 * points_.size())
          throw std::runtime_error("evaluation message with " + std::to_string(message.size() - 2) + " values for " +
                                   std::to_string(points_.size()) + " resident gps");
        worker_evaluate(message[1] != 0.0, message.data() + 2);
        return true;
      case FarmCommand::commit:
        for (auto& [gp, point] : points_) point.commit();
        return true;
      case FarmCommand::rollback:
        for (auto& [gp, point] : points_) point.rollback();
        return true;
      case FarmCommand::migrate:
        exchange_states(std::vector<int>(message.begin() + 2, message.end()));
        return true;
      case FarmCommand::checkpoint:
        try {
          collective_checkpoint({}, {}, {});
        } catch (const CheckpointError&) {  // the master reports it; the workers carry on
        }
        return true;
      case FarmCommand::rupture_pass:
        sum_over_ranks(resident_ruptures());
        return true;
      case FarmCommand::stop:
        return false;
    }
    throw std::runtime_error("unknown farm command " + std::to_string(message[0]));
  }

  void worker_evaluate(bool want_tangent, const double* trials) {
    const std::size_t record = record_length(want_tangent);
    std::vector<double> records(record * points_.size());
    ReasonList reasons;
    std::size_t i = 0;
    for (auto& [gp, point] : points_) {
      macro::Tensor2 F;
      F << trials[4 * i], trials[4 * i + 1], trials[4 * i + 2], trials[4 * i + 3];
      macro::PointResponse response;
      const PointStatus status = evaluate_guarded(point, F, want_tangent, response);
      pack_response(response, status, want_tangent, records.data() + i * record);
      if (status != PointStatus::ok) reasons.emplace_back(gp, response.failure);
      ++i;
    }
    send_gently(comm_, 0, kResultTag, records);
    if (!reasons.empty()) send_reasons(comm_, reasons);
  }

  /// Collective: each rank sends the points it gives away (gp, Boost archive) and adopts those
  /// it receives; returns the number of gps that moved.
  std::size_t exchange_states(const std::vector<int>& target) {
    std::vector<std::vector<std::size_t>> leaving(static_cast<std::size_t>(ranks_));
    for (const auto& [gp, point] : points_)
      if (target[gp] != rank_) leaving[static_cast<std::size_t>(target[gp])].push_back(gp);
    std::vector<std::string> outgoing(static_cast<std::size_t>(ranks_));
    for (std::size_t r = 0; r < leaving.size(); ++r) {
      std::ostringstream stream;
      {
        boost::archive::binary_oarchive archive(stream);
        const std::size_t count = leaving[r].size();
        archive << count;
        for (std::size_t gp : leaving[r]) archive << gp << points_.at(gp);
      }
      if (!leaving[r].empty()) outgoing[r] = std::move(stream).str();
      for (std::size_t gp : leaving[r]) points_.erase(gp);
    }
    for (const std::string& bytes : exchange_bytes(comm_, outgoing)) {
      if (bytes.empty()) continue;
      std::istringstream stream(bytes);
      boost::archive::binary_iarchive archive(stream);
      std::size_t count = 0;
      archive >> count;
      for (std::size_t k = 0; k < count; ++k) {
        std::size_t gp = 0;
        P point;
        archive >> gp >> point;
        points_.emplace(gp, std::move(point));
      }
    }
    std::size_t moved = 0;
    for (std::size_t gp = 0; gp < n_gp_; ++gp) moved += target[gp] != owner_[gp];
    owner_ = target;
    return moved;
  }

  void collective_checkpoint(std::filesystem::path path, const CheckpointHeader& header, const MacroSection& macro) {
    std::string name = path.string();
    broadcast_bytes(comm_, name, 0);
    std::vector<micro::FlatState> flat;
    flat.reserve(points_.size());
    LocalStates states;
    for (const auto& [gp, point] : points_) {
      flat.push_back(point.flatten());
      states.emplace_back(gp, &flat.back());
    }
    comm::write_checkpoint(comm_, name, header, macro, n_gp_, states);
  }

  void log_rebalance(double ratio, double balanced, std::size_t moved) {
    ++rebalances_;
    if (!settings_.log) return;
    *settings_.log << "rebalance after load step " << step_ << ": measured imbalance " << std::setprecision(3) << ratio
                   << " > " << settings_.rebalance_threshold << ", moved " << moved << " of " << n_gp_
                   << " gps, predicted imbalance " << balanced << "\n";
  }

  DuplicateComm duplicate_;  ///< the farm's own communicator
  MPI_Comm comm_;
  int rank_;
  int ranks_;
  std::size_t n_gp_;
  FarmSettings settings_;
  GpGraph graph_;
  std::vector<int> owner_;
  std::map<std::size_t, P> points_;  ///< the resident points of this rank, by gp
  std::vector<double> costs_;        ///< master: measured wall time per gp since the last commit
  Watchdog watchdog_;
  FarmTraffic traffic_;
  std::int64_t step_ = 0;
  int rebalances_ = 0;
  bool stopped_ = false;
};

}  // namespace csm::comm
