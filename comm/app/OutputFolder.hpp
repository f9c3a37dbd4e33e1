#pragma once
/// The output folder of `csm run`: created for a new run; on a restart, the files of the
/// interrupted run that the restart will write again are set aside, never overwritten.
#include <filesystem>

namespace csm::app {

/// Creates `dir`. With `restart_step` >= 0 (a restart from the checkpoint of that step), renames
/// curve.csv to curve.before-restart-N.csv and moves checkpoint_NNNN.h5 of later steps into
/// superseded-N/ (N the first free number), so the restarted run writes them afresh.
void prepare_output_folder(const std::filesystem::path& dir, int restart_step);

}  // namespace csm::app
