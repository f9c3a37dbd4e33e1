#pragma once
/// The one-process farm: every material point lives here and is evaluated in a loop.
#include "comm/Checkpoint.hpp"
#include "comm/FarmError.hpp"
#include "comm/GuardedEvaluation.hpp"

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <vector>

namespace csm::comm {

/// Implements macro::MaterialPoints for one rank; owns the points (one per gp). A point that
/// throws makes evaluate() throw FarmError; ok == false is passed through to the caller.
template <FarmPoint P>
class LocalFarm final : public macro::MaterialPoints {
 public:
  /// Point gp is make(gp), for gp = 0..n_gp-1.
  LocalFarm(std::size_t n_gp, const std::function<P(std::size_t)>& make) {
    points_.reserve(n_gp);
    for (std::size_t gp = 0; gp < n_gp; ++gp) points_.push_back(make(gp));
  }

  [[nodiscard]] std::size_t size() const override { return points_.size(); }

  void evaluate(const std::vector<macro::Tensor2>& F_trial, bool want_tangent,
                std::vector<macro::PointResponse>& out) override {
    if (F_trial.size() != points_.size())
      throw std::invalid_argument("LocalFarm::evaluate: " + std::to_string(F_trial.size()) +
                                  " F for " + std::to_string(points_.size()) + " gps");
    out.resize(points_.size());
    for (std::size_t gp = 0; gp < points_.size(); ++gp)
      if (evaluate_guarded(points_[gp], F_trial[gp], want_tangent, out[gp]) == PointStatus::raised)
        throw FarmError(gp, step_, out[gp].failure);
  }

  void advance(const std::vector<macro::Tensor2>& L, double dt,
               std::vector<macro::PointResponse>& out) override {
    if (L.size() != points_.size())
      throw std::invalid_argument("LocalFarm::advance: " + std::to_string(L.size()) + " L for " +
                                  std::to_string(points_.size()) + " gps");
    out.resize(points_.size());
    for (std::size_t gp = 0; gp < points_.size(); ++gp)
      if (advance_guarded(points_[gp], L[gp], dt, out[gp]) == PointStatus::raised)
        throw FarmError(gp, step_, out[gp].failure);
  }

  void commit() override {
    for (P& p : points_) p.commit();
  }

  void rollback() override {
    for (P& p : points_) p.rollback();
  }

  std::int64_t break_overloaded_bonds() override {
    std::int64_t broken = 0;
    for (P& p : points_) broken += p.break_overloaded_bonds();
    return broken;
  }

  std::int64_t allow_avalanche_starts() override {
    std::int64_t allowed = 0;
    for (P& p : points_) allowed += p.allow_avalanche_starts();
    return allowed;
  }

  /// The load step reported in FarmError messages.
  void set_load_step(std::int64_t step) { step_ = step; }

  [[nodiscard]] const P& point(std::size_t gp) const { return points_.at(gp); }

  /// Writes every committed state and `macro` to `path` (serial HDF5 through MPI_COMM_SELF).
  void write_checkpoint(const std::filesystem::path& path, const CheckpointHeader& header,
                        const MacroSection& macro) const {
    std::vector<micro::FlatState> flat;
    flat.reserve(points_.size());
    for (const P& p : points_) flat.push_back(p.flatten());
    LocalStates states;
    for (std::size_t gp = 0; gp < flat.size(); ++gp) states.emplace_back(gp, &flat[gp]);
    comm::write_checkpoint(MPI_COMM_SELF, path, header, macro, points_.size(), states);
  }

 private:
  std::vector<P> points_;
  std::int64_t step_ = 0;
};

}  // namespace csm::comm
