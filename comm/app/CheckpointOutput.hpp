#pragma once
/// Writes checkpoint_NNNN.h5 every K converged steps, when the run stops, and after an error
/// while the ranks are alive (rank 0's observer; the workers take part in the collective write
/// from inside their serve loop).
///
/// Borrows the farm. Also tells the farm which load step it is working on, so a failure report
/// names it.
#include "comm/MpiFarm.hpp"
#include "comm/app/VePoint.hpp"
#include "macro/BiaxialObserver.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace csm::app {

/// checkpoint_NNNN.h5 in `dir` for converged step `step`.
std::filesystem::path checkpoint_path(const std::filesystem::path& dir, int step);

/// Rank 0's checkpoint observer of a run; borrows the farm, whose workers write with it.
class CheckpointOutput : public macro::BiaxialObserver {
 public:
  CheckpointOutput(comm::MpiFarm<VePoint>& farm, std::filesystem::path dir, int every,
                   comm::CheckpointHeader header, int start_step);
  void on_step(const macro::StepSnapshot& s) override;
  void on_stop(const macro::RunStatus& status) override;

  /// After a run ended by an exception (a VE that threw, a failed solve) with the farm still
  /// serving: rolls the trials back and checkpoints the last committed step, unless it is
  /// written already. Returns what it did, for the error report; never throws.
  std::string save_after_failure();

 private:
  void write(const macro::MacroState& state);

  comm::MpiFarm<VePoint>& farm_;
  std::filesystem::path dir_;
  int every_;
  comm::CheckpointHeader header_;
  int last_written_;
  std::optional<macro::MacroState> last_committed_;
};

}  // namespace csm::app
