#include "comm/app/CheckpointOutput.hpp"

#include "comm/app/MacroCheckpoint.hpp"

#include <cstdio>

namespace csm::app {

std::filesystem::path checkpoint_path(const std::filesystem::path& dir, int step) {
  char name[32];
  std::snprintf(name, sizeof name, "checkpoint_%04d.h5", step);
  return dir / name;
}

CheckpointOutput::CheckpointOutput(comm::MpiFarm<VePoint>& farm, std::filesystem::path dir,
                                   int every, comm::CheckpointHeader header, int start_step)
    : farm_(farm), dir_(std::move(dir)), every_(every), header_(std::move(header)),
      last_written_(start_step) {
  farm_.setLoadStep(start_step + 1);
}

void CheckpointOutput::on_step(const macro::StepSnapshot& s) {
  if (every_ > 0 && s.state.step % every_ == 0) write(s.state);
  farm_.setLoadStep(s.state.step + 1);
}

void CheckpointOutput::on_stop(const macro::RunStatus& status) {
  // A run that converged no step since its start has nothing new to restart from.
  if (status.state.step > last_written_) write(status.state);
}

void CheckpointOutput::write(const macro::MacroState& state) {
  farm_.writeCheckpoint(checkpoint_path(dir_, state.step), header_, to_macro_section(state));
  last_written_ = state.step;
}

}  // namespace csm::app
