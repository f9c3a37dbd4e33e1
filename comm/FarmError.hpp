#pragma once
/// The typed error a farm throws when a material point fails for a non-physical reason.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace csm::comm {

/// A material point raised an exception (not a physical non-convergence): which gp, on which
/// rank, at which load step, and why. The workers are still serving when it is thrown, so the
/// master can roll back and checkpoint the committed states before it stops them.
class FarmError : public std::runtime_error {
 public:
  FarmError(std::size_t gp, std::int64_t step, std::string reason, int rank = 0)
      : std::runtime_error("material point gp " + std::to_string(gp) + " (rank " +
                           std::to_string(rank) + ") failed at load step " + std::to_string(step) +
                           ": " + reason),
        gp_(gp),
        step_(step),
        reason_(std::move(reason)),
        rank_(rank) {}

  [[nodiscard]] std::size_t gp() const { return gp_; }
  [[nodiscard]] std::int64_t step() const { return step_; }
  [[nodiscard]] const std::string& reason() const { return reason_; }
  [[nodiscard]] int rank() const { return rank_; }

 private:
  std::size_t gp_;
  std::int64_t step_;
  std::string reason_;
  int rank_;
};

}  // namespace csm::comm
