// The run's side of the module: csm run's own input checks and its whole code path
// (comm/app/RunCommand.cpp) on this process as the one MPI rank, and the scene stored in a
// checkpoint. python/csm/run.py builds csm.run() and csm.Run on these.
#include "comm/Checkpoint.hpp"
#include "comm/app/Commands.hpp"
#include "comm/app/InputChecks.hpp"
#include "python/Bindings.hpp"

#include <mpi.h>
#include <pybind11/stl.h>

namespace csm::python {
namespace {

using namespace pybind11::literals;

app::RunOptions run_options(const LoadedScene& s, const std::string& out,
                            const std::string& restart) {
  app::RunOptions options;
  options.scene.scene_file = s.path;
  options.scene.overrides = set_arguments(s);
  options.out_dir = out;
  options.restart = restart;
  return options;
}

std::string input_problem(const LoadedScene& s, const std::string& out,
                          const std::string& restart) {
  app::RunOptions options = run_options(s, out, restart);
  return app::run_input_problem(options, s.scene);
}

int run_in_process(const LoadedScene& s, const std::string& out, const std::string& restart) {
  int ranks = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  if (ranks != 1)
    throw py::value_error("csm.run(ranks=1) runs on this process alone, which is one of " +
                          std::to_string(ranks) + " MPI ranks; run the script without mpirun");
  const py::gil_scoped_release release;  // a run takes minutes
  return app::run_loaded_scene(run_options(s, out, restart), s.scene);
}

/// The resolved scene a checkpoint (or a csm prepare file) was written with, as YAML text.
std::string checkpoint_scene(const std::string& path) {
  const comm::CheckpointReader reader(MPI_COMM_SELF, path, std::nullopt);
  return reader.header().scene;
}

}  // namespace

void bind_run(py::module_& m) {
  m.def("_run_input_problem", &input_problem, "scene"_a, "out"_a, "restart"_a,
        "What csm run would refuse in these inputs, '' when nothing");
  m.def("_run_in_process", &run_in_process, "scene"_a, "out"_a, "restart"_a,
        "csm run's exit status: 0 completed, 1 stopped, 2 bad input (messages on stderr)");
  m.def("_set_arguments", &set_arguments, "scene"_a, "The scene's overrides as --set arguments");
  m.def("_checkpoint_scene", &checkpoint_scene, "path"_a);
}

}  // namespace csm::python
