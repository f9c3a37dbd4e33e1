#pragma once
/// The checks every subcommand makes before computing anything: the scene loads, the input files
/// are readable, and no output already there would be overwritten. Each failing check reports one
/// error line (Console.hpp) and makes the command exit with kBadInput.
#include "comm/app/Commands.hpp"
#include "config/Scene.hpp"

#include <optional>
#include <string>

namespace csm::app {

/// The validated scene with its overrides, or nullopt after reporting why not.
std::optional<config::Scene> load_scene(const SceneOptions& options, const std::string& command);

/// Checks the inputs of `csm run` and resolves its output folder (out/<scene name> by default).
bool check_run_inputs(RunOptions& options, const config::Scene& scene);
/// The same checks, reporting nothing: what is wrong, or "" (the Python module raises it).
std::string run_input_problem(RunOptions& options, const config::Scene& scene);

/// Checks the inputs of `csm prepare`.
bool check_prepare_inputs(const PrepareOptions& options);

/// Checks the inputs of `csm ve`.
bool check_ve_inputs(const VeOptions& options, const config::Scene& scene);

}  // namespace csm::app
