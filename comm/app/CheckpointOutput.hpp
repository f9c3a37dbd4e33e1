#pragma once
/// Writes checkpoint_NNNN.h5 every K converged steps and when the run stops (rank 0's observer;
/// the workers take part in the collective write from inside their serve loop).
///
/// Borrows the farm. Also tells the farm which load step it is working on, so a failure report
/// names it.
#include "comm/MpiFarm.hpp"
#include "comm/app/VePoint.hpp"
#include "macro/BiaxialObserver.hpp"

#include <filesystem>

namespace csm::app {

/// checkpoint_NNNN.h5 in `dir` for converged step `step`.
std::filesystem::path checkpoint_path(const std::filesystem::path& dir, int step);

class CheckpointOutput : public macro::BiaxialObserver {
 public:
  CheckpointOutput(comm::MpiFarm<VePoint>& farm, std::filesystem::path dir, int every,
                   comm::CheckpointHeader header, int start_step);
  void on_step(const macro::StepSnapshot& s) override;
  void on_stop(const macro::RunStatus& status) override;

 private:
  void write(const macro::MacroState& state);

  comm::MpiFarm<VePoint>& farm_;
  std::filesystem::path dir_;
  int every_;
  comm::CheckpointHeader header_;
  int last_written_;
};

}  // namespace csm::app
