#include "comm/app/InputChecks.hpp"

#include "comm/app/Console.hpp"
#include "comm/app/FaultInjection.hpp"
#include "config/SceneError.hpp"
#include "config/SceneFile.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace csm::app {
namespace {

namespace fs = std::filesystem;

bool readable(const std::string& path, const std::string& what, const std::string& command) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    report_error(command, what + " '" + path + "' is a directory, not a file");
    return false;
  }
  if (!std::ifstream(path, std::ios::binary)) {
    report_error(command, "cannot read " + what + " '" + path + "'");
    return false;
  }
  return true;
}

/// An output file must not exist yet: csm never overwrites results silently.
bool absent(const fs::path& file, const std::string& command) {
  std::error_code ec;
  if (!fs::exists(file, ec)) return true;
  const std::string name = file.string();
  report_error(command, name +
                            " exists already and would be overwritten; move it away or choose "
                            "another --out");
  return false;
}

/// An output folder is fine when it is missing (it will be created) or a folder.
bool usable_folder(const fs::path& dir, const std::string& command) {
  std::error_code ec;
  if (!fs::exists(dir, ec) || fs::is_directory(dir, ec)) return true;
  const std::string name = dir.string();
  report_error(command, "--out " + name + " exists and is not a folder");
  return false;
}

/// The scene's prepared-VE cache, when it names one, must be readable.
bool cache_readable(const config::Scene& scene, const std::string& command) {
  return scene.preparation.cache.empty() ||
         readable(scene.preparation.cache, "preparation.cache", command);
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

bool check_run_inputs(RunOptions& options, const config::Scene& scene) {
  try {
    (void)injected_ve_fault();
  } catch (const std::invalid_argument& e) {
    report_error("run", e.what());
    return false;
  }
  if (options.out_dir.empty()) options.out_dir = (fs::path("out") / scene.name).string();
  if (!options.restart.empty() && !readable(options.restart, "checkpoint", "run")) return false;
  if (!cache_readable(scene, "run") || !usable_folder(options.out_dir, "run")) return false;
  return !options.restart.empty() || absent(fs::path(options.out_dir) / "curve.csv", "run");
}

bool check_prepare_inputs(const PrepareOptions& options) {
  const fs::path parent = fs::path(options.out_file).parent_path();
  std::error_code ec;
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    report_error("prepare", "the folder of --out '" + options.out_file + "' does not exist");
    return false;
  }
  return absent(options.out_file, "prepare");
}

bool check_ve_inputs(const VeOptions& options, const config::Scene& scene) {
  if (!readable(options.path_csv, "--path", "ve")) return false;
  if (!options.ve_file.empty() && !readable(options.ve_file, "--ve", "ve")) return false;
  if (!options.packing_csv.empty() && !readable(options.packing_csv, "--packing", "ve"))
    return false;
  const bool from_scene = options.ve_file.empty() && options.packing_csv.empty();
  if (from_scene && !cache_readable(scene, "ve")) return false;
  return usable_folder(options.out_dir, "ve") && absent(fs::path(options.out_dir) / "ve.csv", "ve");
}

}  // namespace csm::app
