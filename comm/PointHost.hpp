#pragma once
/// The points resident on one rank, as the farm's rooms that do not need the point type see
/// them (the worker's loop, the migration, the checkpoint).
#include "comm/ResponseRecord.hpp"
#include "micro/FlatState.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace csm::comm {

/// Interface to the material points resident on a rank, by gp; ResidentPoints<P> implements
/// it and owns the points. Every operation visits the gps in ascending order.
class PointHost {
 public:
  PointHost() = default;
  PointHost(const PointHost&) = delete;
  PointHost& operator=(const PointHost&) = delete;
  PointHost(PointHost&&) = delete;
  PointHost& operator=(PointHost&&) = delete;
  virtual ~PointHost() = default;

  /// The number of resident gps.
  [[nodiscard]] virtual std::size_t count() const = 0;
  /// Evaluates resident gp i (in ascending order) at the F in trials[4i..4i+3] (row-major)
  /// into `records` (record_length(want_tangent) doubles each); the gps that did not end ok
  /// are appended to `reasons`.
  virtual void evaluate_all(bool want_tangent, const double* trials, std::vector<double>& records,
                            ReasonList& reasons) = 0;
  /// Advances resident gp i (in ascending order) under the L in gradients[4i..4i+3] for dt
  /// into `records` (record_length(false) doubles each), as evaluate_all.
  virtual void advance_all(double dt, const double* gradients, std::vector<double>& records,
                           ReasonList& reasons) = 0;
  virtual void commit() = 0;
  virtual void rollback() = 0;
  /// The rupture pass of every resident point; the bonds they broke.
  virtual std::int64_t break_overloaded_bonds() = 0;
  /// MaterialPoints::allow_avalanche_starts for every resident point; how many it changes.
  virtual std::int64_t allow_avalanche_starts() = 0;
  /// The flat committed state of every resident gp.
  [[nodiscard]] virtual std::vector<std::pair<std::size_t, micro::FlatState>> flatten() const = 0;
  /// Removes the points that `target` gives to another rank and returns them archived, one
  /// string per destination rank (empty when none goes there).
  virtual std::vector<std::string> give_away(const std::vector<int>& target, int rank,
                                             int ranks) = 0;
  /// Adopts the points archived in one of give_away's strings.
  virtual void adopt(const std::string& bytes) = 0;
};

}  // namespace csm::comm
