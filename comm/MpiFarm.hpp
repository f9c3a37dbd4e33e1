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
///
/// The farm's rooms: EvaluationRound (the master's messages of one evaluation), FarmWorker
/// (the worker's serve loop), Rebalancing (load balance and migration), FarmCheckpoint (the
/// collective write), ResidentPoints (all that needs the point type). This class composes
/// them into the MaterialPoints contract.
#include "comm/EvaluationRound.hpp"
#include "comm/FarmCheckpoint.hpp"
#include "comm/FarmError.hpp"
#include "comm/FarmLayout.hpp"
#include "comm/FarmSettings.hpp"
#include "comm/FarmWorker.hpp"
#include "comm/MpiCheck.hpp"
#include "comm/Rebalancing.hpp"
#include "comm/ResidentPoints.hpp"
#include "comm/Watchdog.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace csm::comm {

/// The MaterialPoints of a macro solve spread over the ranks of a communicator; each rank's
/// farm owns the points resident there. Results land in gp order whatever the distribution,
/// so they are bitwise independent of the rank count and of migrations.
template <FarmPoint P>
class MpiFarm final : public macro::MaterialPoints {
 public:
  using Factory = typename ResidentPoints<P>::Factory;

  /// Collective. The initial partition balances gp counts over the graph (fallback_graph if
  /// empty).
  MpiFarm(MPI_Comm comm, std::size_t n_gp, const Factory& make, FarmSettings settings = {},
          GpGraph graph = {})
      : duplicate_(comm),
        balance_(n_gp, std::move(graph), settings),
        layout_(initial_layout(duplicate_.get(), n_gp, balance_.graph())),
        watchdog_(settings.watchdog_s),
        points_(layout_, make) {}

  ~MpiFarm() override {
    if (layout_.rank == 0 && !stopped_) {
      try {
        stop();
      } catch (...) {  // a destructor must not throw; the job ends anyway
      }
    }
  }
  MpiFarm(const MpiFarm&) = delete;
  MpiFarm& operator=(const MpiFarm&) = delete;
  MpiFarm(MpiFarm&&) = delete;
  MpiFarm& operator=(MpiFarm&&) = delete;

  [[nodiscard]] bool is_master() const { return layout_.rank == 0; }
  [[nodiscard]] std::size_t size() const override { return layout_.n_gp; }
  [[nodiscard]] const std::vector<int>& owners() const { return layout_.owner; }
  [[nodiscard]] const FarmTraffic& traffic() const { return traffic_; }
  [[nodiscard]] int rebalance_count() const { return balance_.count(); }
  /// The load step reported in FarmError messages.
  void set_load_step(std::int64_t step) { step_ = step; }

  /// Master: sends each worker its F_trial (one message), evaluates its own gps meanwhile,
  /// then gathers the workers' records. Throws FarmError if a point raised, once every worker
  /// has answered: the workers still serve, so the master can roll back and write a checkpoint
  /// of the committed states before it stops them. ok == false responses are returned as
  /// they are.
  void evaluate(const std::vector<macro::Tensor2>& F_trial, bool want_tangent,
                std::vector<macro::PointResponse>& out) override {
    answer_round(F_trial, FarmCommand::evaluate, want_tangent ? 1.0 : 0.0, out,
                 [want_tangent](P& point, const macro::Tensor2& F, macro::PointResponse& r) {
                   return evaluate_guarded(point, F, want_tangent, r);
                 });
    balance_.add_costs(out);
    throw_if_raised();
  }

  /// Master: the explicit step, as evaluate with each gp's velocity gradient L for dt (one
  /// message per worker, records back in gp order). Measured costs are not kept: the states
  /// stay where they are (an explicit step has no commit to rebalance at).
  void advance(const std::vector<macro::Tensor2>& L, double dt,
               std::vector<macro::PointResponse>& out) override {
    answer_round(L, FarmCommand::advance, dt, out,
                 [dt](P& point, const macro::Tensor2& gradient, macro::PointResponse& r) {
                   return advance_guarded(point, gradient, dt, r);
                 });
    throw_if_raised();
  }

  /// Master: every point commits, then the load is rebalanced if measured imbalance calls
  /// for it.
  void commit() override {
    command(FarmCommand::commit);
    points_.commit();
    if (const std::optional<Rebalance> plan = balance_.plan(layout_.owner, layout_.ranks))
      balance_.record(*plan, migrate(plan->target), step_);
    balance_.forget_costs();
  }

  /// Master: every point discards its trial.
  void rollback() override {
    command(FarmCommand::rollback);
    points_.rollback();
  }

  /// Master: the rupture pass of every point; the count is an integer sum over the ranks.
  std::int64_t break_overloaded_bonds() override {
    command(FarmCommand::rupture_pass);
    return sum_over_ranks(layout_, points_.break_overloaded_bonds());
  }

  /// Master: every point may take avalanches as step starts until the next commit; how many
  /// points that newly allowed, an integer sum over the ranks.
  std::int64_t allow_avalanche_starts() override {
    command(FarmCommand::avalanche_starts);
    return sum_over_ranks(layout_, points_.allow_avalanche_starts());
  }

  /// Master, between load steps: moves committed states so that gp is owned by target[gp];
  /// returns the number of gps moved.
  std::size_t migrate(const std::vector<int>& target) {
    require_master("migrate");
    if (target.size() != layout_.n_gp)
      throw std::invalid_argument("MpiFarm::migrate: one owner per gp expected");
    for (int r : target)
      if (r < 0 || r >= layout_.ranks)
        throw std::invalid_argument("MpiFarm::migrate: owner rank " + std::to_string(r) +
                                    " out of range");
    command(FarmCommand::migrate, std::vector<double>(target.begin(), target.end()));
    WatchdogScope guard(watchdog_,
                        "migrating point states after load step " + std::to_string(step_));
    return exchange_states(layout_, points_, target);
  }

  /// Master: writes a checkpoint collectively with the workers (FarmCheckpoint.hpp).
  void write_checkpoint(const std::filesystem::path& path, const CheckpointHeader& header,
                        const MacroSection& macro) {
    command(FarmCommand::checkpoint);
    WatchdogScope guard(watchdog_, "writing checkpoint " + path.string());
    write_farm_checkpoint(layout_, points_, path, header, macro);
  }

  /// Master: tells every worker to leave serve(). Further commands are refused.
  void stop() {
    if (stopped_) return;
    command(FarmCommand::stop);
    stopped_ = true;
  }

  /// Worker: serves commands until the master says stop (FarmWorker.hpp).
  void serve() {
    if (layout_.rank == 0) throw std::logic_error("MpiFarm::serve is for worker ranks");
    serve_commands(layout_, points_);
  }

 private:
  /// One round of the farm: the workers' inputs out, the master's own gps answered meanwhile
  /// by `answer`, every record in `out` in gp order; the gps that raised are kept for
  /// throw_if_raised.
  template <class Answer>
  void answer_round(const std::vector<macro::Tensor2>& inputs, FarmCommand command, double argument,
                    std::vector<macro::PointResponse>& out, const Answer& answer) {
    require_master("evaluate");
    if (inputs.size() != layout_.n_gp)
      throw std::invalid_argument("MpiFarm::evaluate: " + std::to_string(inputs.size()) +
                                  " F for " + std::to_string(layout_.n_gp) + " gps");
    out.resize(layout_.n_gp);
    const std::vector<std::vector<std::size_t>> gps = gps_by_rank(layout_);
    EvaluationRound round(layout_.comm, gps, inputs, command, argument, traffic_);
    raised_.clear();
    // The deadline covers the whole round, the master's own share included.
    WatchdogScope guard(watchdog_,
                        "evaluating the material points of load step " + std::to_string(step_));
    for (std::size_t gp : gps[0])  // the master's own share, while the workers compute theirs
      if (answer(points_.at(gp), inputs[gp], out[gp]) == PointStatus::raised)
        raised_[gp] = out[gp].failure;
    round.finish(out, raised_);
  }

  void throw_if_raised() const {
    if (raised_.empty()) return;
    const std::size_t gp = raised_.begin()->first;
    throw FarmError(gp, step_, raised_.begin()->second, layout_.owner[gp]);
  }

  void require_master(const char* what) const {
    if (layout_.rank != 0)
      throw std::logic_error(std::string("MpiFarm::") + what + " is for the master rank");
    if (stopped_)
      throw std::logic_error(std::string("MpiFarm::") + what + ": the farm has been stopped");
  }

  void command(FarmCommand command, std::vector<double> payload = {}) {
    require_master("command");
    broadcast_command(layout_, command, std::move(payload));
  }

  DuplicateComm duplicate_;  ///< the farm's own communicator
  LoadBalancer balance_;
  FarmLayout layout_;
  Watchdog watchdog_;
  ResidentPoints<P> points_;
  FarmTraffic traffic_;
  std::int64_t step_ = 0;
  bool stopped_ = false;
  std::map<std::size_t, std::string> raised_;  ///< of the last round: gp → what it raised
};

}  // namespace csm::comm
