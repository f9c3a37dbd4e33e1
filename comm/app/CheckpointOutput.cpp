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
    : farm_(farm),
      dir_(std::move(dir)),
      every_(every),
      header_(std::move(header)),
      last_written_(start_step) {
  farm_.set_load_step(start_step + 1);
}

void CheckpointOutput::on_step(const macro::StepSnapshot& s) {
  last_committed_ = s.state;
  if (every_ > 0 && s.state.step % every_ == 0) write(s.state);
  farm_.set_load_step(s.state.step + 1);
}

void CheckpointOutput::on_stop(const macro::RunStatus& status) {
  // The state as its step committed it, not with the increment the failed cut-backs left:
  // a restart then continues as the uninterrupted run would have (the restart's settings
  // clamp the increment anyway). A run that converged no step since its start has nothing
  // new to restart from.
  const macro::MacroState& state = last_committed_ ? *last_committed_ : status.state;
  if (state.step > last_written_) write(state);
}

std::string CheckpointOutput::save_after_failure() {
  if (!last_committed_) return "no load step converged since step " + std::to_string(last_written_);
  if (last_committed_->step <= last_written_)
    return "the checkpoint of the last committed step " + std::to_string(last_written_) +
           " is written";
  const std::filesystem::path path = checkpoint_path(dir_, last_committed_->step);
  try {
    farm_.rollback();
    write(*last_committed_);
    return "wrote " + path.string() + " of the last committed step";
  } catch (const std::exception& e) {
    return "could not write the checkpoint of the last committed step: " + std::string(e.what());
  }
}

void CheckpointOutput::write(const macro::MacroState& state) {
  farm_.write_checkpoint(checkpoint_path(dir_, state.step), header_, to_macro_section(state));
  last_written_ = state.step;
}

}  // namespace csm::app
