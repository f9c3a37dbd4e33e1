#include "comm/app/InputChecks.hpp"

#include "comm/app/Console.hpp"
#include "comm/app/FaultInjection.hpp"
#include "comm/app/SceneMemory.hpp"
#include "config/SceneError.hpp"
#include "config/SceneFile.hpp"

#include <mpi.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace csm::app {
namespace {

namespace fs = std::filesystem;

// Each check returns what is wrong, "" when nothing is.

std::string unreadable(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return what + " '" + path + "' is a directory, not a file";
  if (!std::ifstream(path, std::ios::binary)) return "cannot read " + what + " '" + path + "'";
  return "";
}

/// An output file must not exist yet: csm never overwrites results silently.
std::string present(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) return "";
  return file.string() +
         " exists already and would be overwritten; move it away or choose another --out";
}

/// An output folder is fine when it is missing (it will be created) or a folder.
std::string unusable_folder(const fs::path& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec) || fs::is_directory(dir, ec)) return "";
  return "--out " + dir.string() + " exists and is not a folder";
}

/// The scene's prepared-VE cache, when it names one, must be readable.
std::string cache_unreadable(const config::Scene& scene) {
  return scene.preparation.cache.empty() ? ""
                                         : unreadable(scene.preparation.cache, "preparation.cache");
}

/// Reports `problem` for `command` when there is one; true when there is none.
bool passes(const std::string& problem, const std::string& command) {
  if (problem.empty()) return true;
  report_error(command, problem);
  return false;
}

}  // namespace

std::optional<config::Scene> load_scene(const SceneOptions& options, const std::string& command) {
  try {
    return config::load_scene_file(options.scene_file, options.overrides);
  } catch (const config::SceneError& e) {
    report_error(command, e.what());
    return std::nullopt;
  }
}

std::string run_input_problem(RunOptions& options, const config::Scene& scene) {
  try {
    (void)injected_ve_fault();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  if (options.out_dir.empty()) options.out_dir = (fs::path("out") / scene.name).string();
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  if (const auto why = scene_beyond_memory(scene, ranks))
    return options.scene.scene_file + ": " + *why;
  std::string problem = options.restart.empty() ? "" : unreadable(options.restart, "checkpoint");
  if (problem.empty()) problem = cache_unreadable(scene);
  if (problem.empty()) problem = unusable_folder(options.out_dir);
  if (problem.empty() && options.restart.empty())
    problem = present(fs::path(options.out_dir) / "curve.csv");
  return problem;
}

bool check_run_inputs(RunOptions& options, const config::Scene& scene) {
  return passes(run_input_problem(options, scene), "run");
}

bool check_prepare_inputs(const PrepareOptions& options) {
  const fs::path parent = fs::path(options.out_file).parent_path();
  std::error_code ec;
  if (!parent.empty() && !fs::is_directory(parent, ec))
    return passes("the folder of --out '" + options.out_file + "' does not exist", "prepare");
  return passes(present(options.out_file), "prepare");
}

bool check_ve_inputs(const VeOptions& options, const config::Scene& scene) {
  std::string problem = unreadable(options.path_csv, "--path");
  if (problem.empty() && !options.ve_file.empty()) problem = unreadable(options.ve_file, "--ve");
  if (problem.empty() && !options.packing_csv.empty())
    problem = unreadable(options.packing_csv, "--packing");
  const bool from_scene = options.ve_file.empty() && options.packing_csv.empty();
  if (problem.empty() && from_scene) problem = cache_unreadable(scene);
  if (problem.empty()) problem = unusable_folder(options.out_dir);
  if (problem.empty()) problem = present(fs::path(options.out_dir) / "ve.csv");
  return passes(problem, "ve");
}

}  // namespace csm::app
