#pragma once
/// The extension _csm, one file per concern (Module.cpp composes them): scenes, evaluation
/// results, volume elements, the in-process run. Each binding calls config/, micro/, comm/ and
/// comm/app/ as the command line does; none of them computes anything of its own.
#include "config/Scene.hpp"

#include <pybind11/pybind11.h>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace csm::python {

namespace py = pybind11;

/// A resolved scene and where it came from: the file ("" for a text) and the overrides as
/// (key path, YAML value) pairs, so that csm.run(..., ranks=N) can pass mpirun the same scene.
struct LoadedScene {
  config::Scene scene;
  std::string path;
  std::vector<std::pair<std::string, std::string>> overrides;
};

/// The overrides as `--set` arguments, key.path=value.
std::vector<std::string> set_arguments(const LoadedScene& loaded);

void bind_errors(py::module_& m);   ///< SceneError, InputError, RunError and their translation
void bind_scene(py::module_& m);    ///< Scene
void bind_results(py::module_& m);  ///< Evaluation
void bind_volume(py::module_& m);   ///< VolumeElement
void bind_run(py::module_& m);      ///< the in-process run and its input checks

/// The VE of `loaded` that csm ve drives from the scene (its packing at σ3), as a
/// VolumeElement; `seed` replaces grains.seed when given.
py::object prepare_volume(const LoadedScene& loaded, std::optional<std::int64_t> seed);

}  // namespace csm::python
