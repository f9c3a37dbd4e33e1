#pragma once
/// The material points resident on one rank: everything of the MPI farm that needs the point
/// type (creation, evaluation, Boost archives for migration, flattening for checkpoints).
#include "comm/Checkpoint.hpp"
#include "comm/FarmLayout.hpp"
#include "comm/GuardedEvaluation.hpp"
#include "comm/PointHost.hpp"

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>

#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

namespace csm::comm {

/// Owns the points of the gps that FarmLayout::owner gives this rank, by gp; MpiFarm<P> owns it.
template <FarmPoint P>
class ResidentPoints final : public PointHost {
 public:
  using Factory = std::function<P(std::size_t gp)>;

  /// Collective: each rank makes the points of the gps it owns; if any rank fails, every rank
  /// throws its message (agree_on_creation).
  ResidentPoints(const FarmLayout& layout, const Factory& make) {
    std::string error;
    bool damaged_checkpoint = false;  // a restart's damaged file is bad input, not a crash
    for (std::size_t gp = 0; gp < layout.n_gp && error.empty(); ++gp) {
      if (layout.owner[gp] != layout.rank) continue;
      try {
        points_.emplace(gp, make(gp));
      } catch (const std::exception& e) {
        damaged_checkpoint = dynamic_cast<const CheckpointError*>(&e) != nullptr;
        error = "rank " + std::to_string(layout.rank) + " cannot create the point of gp " +
                std::to_string(gp) + ": " + e.what();
      }
    }
    agree_on_creation(layout, error, damaged_checkpoint);
  }

  /// The resident point of gp (throws std::out_of_range if gp lives elsewhere).
  [[nodiscard]] P& at(std::size_t gp) { return points_.at(gp); }

  [[nodiscard]] std::size_t count() const override { return points_.size(); }

  void evaluate_all(bool want_tangent, const double* trials, std::vector<double>& records,
                    ReasonList& reasons) override {
    answer_all(want_tangent, trials, records, reasons,
               [want_tangent](P& point, const macro::Tensor2& F, macro::PointResponse& out) {
                 return evaluate_guarded(point, F, want_tangent, out);
               });
  }

  void advance_all(double dt, const double* gradients, std::vector<double>& records,
                   ReasonList& reasons) override {
    answer_all(false, gradients, records, reasons,
               [dt](P& point, const macro::Tensor2& L, macro::PointResponse& out) {
                 return advance_guarded(point, L, dt, out);
               });
  }

  void commit() override {
    for (auto& [gp, point] : points_) point.commit();
  }

  void rollback() override {
    for (auto& [gp, point] : points_) point.rollback();
  }

  std::int64_t break_overloaded_bonds() override {
    std::int64_t broken = 0;
    for (auto& [gp, point] : points_) broken += point.break_overloaded_bonds();
    return broken;
  }

  std::int64_t allow_avalanche_starts() override {
    std::int64_t allowed = 0;
    for (auto& [gp, point] : points_) allowed += point.allow_avalanche_starts();
    return allowed;
  }

  [[nodiscard]] std::vector<std::pair<std::size_t, micro::FlatState>> flatten() const override {
    std::vector<std::pair<std::size_t, micro::FlatState>> flat;
    flat.reserve(points_.size());
    for (const auto& [gp, point] : points_) flat.emplace_back(gp, point.flatten());
    return flat;
  }

  /// Each string holds the count, then (gp, point) pairs in a Boost binary archive.
  std::vector<std::string> give_away(const std::vector<int>& target, int rank, int ranks) override {
    std::vector<std::vector<std::size_t>> leaving(static_cast<std::size_t>(ranks));
    for (const auto& [gp, point] : points_)
      if (target[gp] != rank) leaving[static_cast<std::size_t>(target[gp])].push_back(gp);
    std::vector<std::string> outgoing(static_cast<std::size_t>(ranks));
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
    return outgoing;
  }

  void adopt(const std::string& bytes) override {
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

 private:
  /// Answers every resident gp in ascending order, from its 4 values of `inputs`, by `answer`.
  template <class Answer>
  void answer_all(bool want_tangent, const double* inputs, std::vector<double>& records,
                  ReasonList& reasons, const Answer& answer) {
    const std::size_t record = record_length(want_tangent);
    std::size_t i = 0;
    for (auto& [gp, point] : points_) {
      macro::Tensor2 X;
      X << inputs[4 * i], inputs[4 * i + 1], inputs[4 * i + 2], inputs[4 * i + 3];
      macro::PointResponse response;
      const PointStatus status = answer(point, X, response);
      pack_response(response, status, want_tangent, records.data() + i * record);
      if (status != PointStatus::ok) reasons.emplace_back(gp, response.failure);
      ++i;
    }
  }

  std::map<std::size_t, P> points_;
};

}  // namespace csm::comm
